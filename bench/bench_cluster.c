/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Cost of a clustered DSMC case against a homogeneous one of the same box (issue of the
 * sweeps across the transition; docs/validation-dsmc.md): alpha = 0.9, xi_x* = 1.3, ppc 8.
 * The homogeneous case is the box at Delta = 1.0 (below the threshold); the clustered one at
 * Delta = 2.8, started from the hydrostatic cluster (vibrogas/hydro.h) at 1.02 Delta_b
 * stretched to the box (VG_DSMC_INIT_FIELDS), so that the timing window sees a cluster
 * without waiting for it to form. Each case relaxes for T_RELAX and is timed over T_RUN
 * (lambda_bar/v_b; CPU time of one thread). Reports particle-time per CPU second, the ratio,
 * and how much of it is physics (accepted collisions per particle and unit time) and how
 * much is method (candidates per accepted collision).
 *
 * --subcells runs both cases with transient sub-cells (vg_dsmc_config.subcells),
 * --no-dt-follow with plain steps instead of the default sub-steps where the state needs them
 * (dt_follow; --dt-follow, the default, is accepted), --dt F with dt_frac F (default 0.2).
 *
 *   bench_cluster [--relax T] [--run T] [--runs R] [--subcells] [--no-dt-follow] [--dt F]
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "vibrogas/dsmc.h"
#include "vibrogas/hydro.h"

static double cpu(void)
{
    struct timespec t;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

typedef struct meas {
    double cost; /* CPU s per particle per unit time */
    double coll; /* accepted collisions per particle per unit time */
    double cand; /* candidates per accepted collision */
    double sub;  /* largest number of sub-steps per step (dt_follow) */
} meas;

static int subcells = 0, dt_follow = 1;
static double dt_frac = 0.2;

static int run_case(double delta, const vg_hydro *h, double t_relax, double t_run, meas *m)
{
    const double alpha = 0.9, xi = 1.3, lx = xi / sqrt(vg_transport_a(alpha, VG_SONINE_FULL));
    vg_dsmc_config c = vg_dsmc_config_default();
    c.alpha = alpha;
    c.lx = lx;
    c.ly = delta * lx;
    c.ppc = 8.0;
    c.seed = 5;
    c.n_threads = 1;
    c.subcells = subcells;
    c.dt_follow = dt_follow;
    c.dt_frac = dt_frac;
    size_t mx = 0, my = 0;
    double *n = NULL, *T = NULL;
    if (h) {
        mx = (size_t)lround(2.0 * lx);
        my = (size_t)lround(2.0 * c.ly);
        n = malloc(mx * my * sizeof *n);
        T = malloc(mx * my * sizeof *T);
        if (!n || !T || vg_hydro_bins(h, mx, my, n, T) != VG_OK) return -1;
        c.init = VG_DSMC_INIT_FIELDS;
        c.init_n = n;
        c.init_T = T;
        c.init_mx = mx;
        c.init_my = my;
    }
    vg_dsmc *s = NULL;
    int rc = vg_dsmc_new(&c, &s) == VG_OK ? 0 : -1;
    free(n);
    free(T);
    if (rc) return -1;
    if (vg_dsmc_run_until(s, t_relax) != VG_OK) return -1;
    uint64_t c0 = vg_dsmc_collisions(s), k0 = vg_dsmc_candidates(s);
    double t0 = cpu();
    if (vg_dsmc_run_until(s, t_relax + t_run) != VG_OK) return -1;
    double dt = cpu() - t0;
    double np = (double)vg_dsmc_n_particles(s);
    uint64_t dc = vg_dsmc_collisions(s) - c0, dk = vg_dsmc_candidates(s) - k0;
    m->cost = dt / (np * t_run);
    m->coll = (double)dc / (np * t_run);
    m->cand = dc ? (double)dk / (double)dc : NAN;
    m->sub = (double)vg_dsmc_substeps_max(s);
    vg_dsmc_free(s);
    return 0;
}

int main(int argc, char **argv)
{
    double t_relax = 50.0, t_run = 100.0;
    int runs = 1;
    for (int i = 1; i < argc; i += 2) {
        if (!strcmp(argv[i], "--subcells")) {
            subcells = 1;
            --i;
        } else if (!strcmp(argv[i], "--dt-follow") || !strcmp(argv[i], "--no-dt-follow")) {
            dt_follow = argv[i][2] != 'n';
            --i;
        } else if (i + 1 >= argc) {
            fprintf(stderr, "usage: bench_cluster [--relax T] [--run T] [--runs R] [--subcells] "
                            "[--no-dt-follow] [--dt F]\n");
            return 2;
        } else if (!strcmp(argv[i], "--dt"))
            dt_frac = atof(argv[i + 1]);
        else if (!strcmp(argv[i], "--relax"))
            t_relax = atof(argv[i + 1]);
        else if (!strcmp(argv[i], "--run"))
            t_run = atof(argv[i + 1]);
        else if (!strcmp(argv[i], "--runs"))
            runs = atoi(argv[i + 1]);
        else {
            fprintf(stderr, "usage: bench_cluster [--relax T] [--run T] [--runs R] [--subcells] "
                            "[--dt-follow] [--dt F]\n");
            return 2;
        }
    }
    if (!(t_run > 0.0) || !(t_relax >= 0.0) || runs < 1 || runs > 9 || !(dt_frac > 0.0)) return 2;
    vg_hydro_params p = vg_hydro_params_default();
    p.alpha = 0.9;
    p.xi_star = 1.3;
    p.nx = 48;
    p.ny = 48;
    p.stretch_x = 3.0;
    p.stretch_y = 2.0;
    vg_hydro *h = NULL;
    vg_hydro_cont ct = vg_hydro_cont_default(1.5, 3.0);
    ct.points_1d = 2;
    ct.max_n_over_nbar = 30.0;
    vg_hydro_summary sm;
    if (vg_hydro_new(&p, &h) != VG_OK || vg_hydro_bifurcation(h, &ct, NULL, NULL, &sm) != VG_OK) {
        fprintf(stderr, "bench_cluster: hydro: %s\n", vg_errmsg());
        return 1;
    }
    vg_hydro_obs o;
    vg_hydro_observe(h, &o); /* the last state of the branch: the cluster */
    printf("bench_cluster: alpha 0.9, xi* 1.3, ppc 8; start of the clustered case: hydrostatic "
           "state |f1| %.2f, max n/n_bar %.0f (Delta %.3f, stretched to 2.8)%s, dt_frac %g\n",
           o.f1, o.max_n_over_nbar, o.delta, subcells ? ", sub-cells" : "", dt_frac);
    printf("  %s\n", dt_follow ? "with sub-steps that follow the state (dt_follow, the default)"
                               : "with plain steps (--no-dt-follow)");
    for (int r = 0; r < runs; ++r) {
        meas hom, clu;
        if (run_case(1.0, NULL, t_relax, t_run, &hom) || run_case(2.8, h, t_relax, t_run, &clu)) {
            fprintf(stderr, "bench_cluster: %s\n", vg_errmsg());
            vg_hydro_free(h);
            return 1;
        }
        printf("  homogeneous (Delta 1.0): %.3g particle-time/CPU s, %.3f collisions per "
               "particle-time, %.2f candidates per collision\n",
               1.0 / hom.cost, hom.coll, hom.cand);
        printf("  clustered   (Delta 2.8): %.3g particle-time/CPU s, %.3f collisions per "
               "particle-time, %.2f candidates per collision, sub-steps up to %.0f\n",
               1.0 / clu.cost, clu.coll, clu.cand, clu.sub);
        printf("  cost ratio %.1f = collisions %.1fx (physics) x the rest %.1fx (candidates "
               "%.1fx)\n",
               clu.cost / hom.cost, clu.coll / hom.coll,
               clu.cost / hom.cost / (clu.coll / hom.coll), clu.cand / hom.cand);
    }
    vg_hydro_free(h);
    return 0;
}
