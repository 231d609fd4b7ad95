/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The reproduction of the paper (include/vibrogas/repro.h): series, plans, figure data, table. */
#include "vibrogas/repro.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vibrogas/hydro.h"
#include "vibrogas/io.h"
#include "vibrogas/linear.h"
#include "vibrogas/order.h"
#include "vibrogas/refstate.h"
#include "vibrogas/stability.h"

/* --quick: main DSMC series, MD at the paper's nu = 0.01 and at 0.00617, the measured rates. */
static const vg_repro_series quick_series[] = {
    {.name = "dsmc_a0.95_lx10",
     .label = "DSMC alpha=0.95 Lx=10",
     .engine = VG_SWEEP_DSMC,
     .alpha = 0.95,
     .lx = 10.0,
     .nu = 0,
     .xi_target = 0,
     .deltas = {2.0, 2.3, 2.5, 2.65, 2.8, 3.0},
     .n_deltas = 6,
     .grid_points = 0,
     .bisect = 0,
     .role = VG_REPRO_MAIN,
     .seeds = 0,
     .t_max = 0,
     .fig_delta = {2.0, 2.65}},
    {.name = "md_nu0.01",
     .label = "MD alpha=0.925 nu=0.01 Lx=100",
     .engine = VG_SWEEP_MD,
     .alpha = 0.925,
     .lx = 100.0,
     .nu = 0.01,
     .xi_target = 0,
     .deltas = {4.0, 5.5, 6.4, 7.0, 8.0},
     .n_deltas = 5,
     .grid_points = 0,
     .bisect = 0,
     .role = VG_REPRO_MD,
     .seeds = 0,
     .t_max = 0,
     .fig_delta = {6.4, 7.0}},
    {.name = "md_nu0.00617",
     .label = "MD alpha=0.925 nu=0.00617 Lx=100",
     .engine = VG_SWEEP_MD,
     .alpha = 0.925,
     .lx = 100.0,
     .nu = 0.00617,
     .xi_target = 0,
     .deltas = {5.0, 6.4, 8.0, 10.0, 12.0},
     .n_deltas = 5,
     .grid_points = 0,
     .bisect = 0,
     .role = VG_REPRO_MD_OTHER,
     .seeds = 0,
     .t_max = 0,
     .fig_delta = {0, 0}},
    {.name = "dsmc_rates",
     .label = "DSMC rates alpha=0.95 Lx=10",
     .engine = VG_SWEEP_DSMC,
     .alpha = 0.95,
     .lx = 10.0,
     .nu = 0,
     .xi_target = 0,
     .deltas = {3.4, 4.2, 5.0},
     .n_deltas = 3,
     .grid_points = 0,
     .bisect = 0,
     .role = VG_REPRO_RATES,
     .seeds = 2,
     .t_max = 1500.0,
     .fig_delta = {0, 0}},
};

/* --full: Fig. 1 DSMC points at 6 xi values between 0.5 and 1.6, incl. three (alpha, Lx)
 * pairs at xi = 1.022 (the paper's scaling claim), the main series with two seeds and a
 * refinement round, both MD densities with two seeds. About 1 hour on 2 cores
 * (docs/reproduction.md gives the measured wall-clock). */
static const vg_repro_series full_series[] = {
    {.name = "dsmc_a0.95_lx10",
     .label = "DSMC alpha=0.95 Lx=10",
     .engine = VG_SWEEP_DSMC,
     .alpha = 0.95,
     .lx = 10.0,
     .nu = 0,
     .xi_target = 0,
     .deltas = {2.0, 2.2, 2.3, 2.4, 2.5, 2.6, 2.65, 2.7, 2.8, 2.9, 3.0, 3.2},
     .n_deltas = 12,
     .grid_points = 0,
     .bisect = 1,
     .role = VG_REPRO_MAIN,
     .seeds = 2,
     .t_max = 0,
     .fig_delta = {2.0, 2.65}},
    {.name = "dsmc_a0.90_xi1.022",
     .label = "DSMC alpha=0.90 (same xi)",
     .engine = VG_SWEEP_DSMC,
     .alpha = 0.90,
     .lx = 0,
     .nu = 0,
     .xi_target = 1.0221,
     .deltas = {0},
     .n_deltas = 0,
     .grid_points = 7,
     .bisect = 1,
     .role = VG_REPRO_POINT,
     .seeds = 1,
     .t_max = 2000.0,
     .fig_delta = {0, 0}},
    {.name = "dsmc_a0.97_xi1.022",
     .label = "DSMC alpha=0.97 (same xi)",
     .engine = VG_SWEEP_DSMC,
     .alpha = 0.97,
     .lx = 0,
     .nu = 0,
     .xi_target = 1.0221,
     .deltas = {0},
     .n_deltas = 0,
     .grid_points = 7,
     .bisect = 1,
     .role = VG_REPRO_POINT,
     .seeds = 1,
     .t_max = 2000.0,
     .fig_delta = {0, 0}},
    {.name = "dsmc_a0.95_xi0.5",
     .label = "DSMC alpha=0.95 xi=0.5",
     .engine = VG_SWEEP_DSMC,
     .alpha = 0.95,
     .lx = 0,
     .nu = 0,
     .xi_target = 0.5,
     .deltas = {0},
     .n_deltas = 0,
     .grid_points = 7,
     .bisect = 1,
     .role = VG_REPRO_POINT,
     .seeds = 1,
     .t_max = 2000.0,
     .fig_delta = {0, 0}},
    {.name = "dsmc_a0.95_xi0.75",
     .label = "DSMC alpha=0.95 xi=0.75",
     .engine = VG_SWEEP_DSMC,
     .alpha = 0.95,
     .lx = 0,
     .nu = 0,
     .xi_target = 0.75,
     .deltas = {0},
     .n_deltas = 0,
     .grid_points = 7,
     .bisect = 1,
     .role = VG_REPRO_POINT,
     .seeds = 1,
     .t_max = 2000.0,
     .fig_delta = {0, 0}},
    {.name = "dsmc_a0.95_xi1.3",
     .label = "DSMC alpha=0.95 xi=1.3",
     .engine = VG_SWEEP_DSMC,
     .alpha = 0.95,
     .lx = 0,
     .nu = 0,
     .xi_target = 1.3,
     .deltas = {0},
     .n_deltas = 0,
     .grid_points = 7,
     .bisect = 1,
     .role = VG_REPRO_POINT,
     .seeds = 1,
     .t_max = 2000.0,
     .fig_delta = {0, 0}},
    {.name = "dsmc_a0.95_xi1.6",
     .label = "DSMC alpha=0.95 xi=1.6",
     .engine = VG_SWEEP_DSMC,
     .alpha = 0.95,
     .lx = 0,
     .nu = 0,
     .xi_target = 1.6,
     .deltas = {0},
     .n_deltas = 0,
     .grid_points = 7,
     .bisect = 1,
     .role = VG_REPRO_POINT,
     .seeds = 1,
     .t_max = 2000.0,
     .fig_delta = {0, 0}},
    {.name = "md_nu0.01",
     .label = "MD alpha=0.925 nu=0.01 Lx=100",
     .engine = VG_SWEEP_MD,
     .alpha = 0.925,
     .lx = 100.0,
     .nu = 0.01,
     .xi_target = 0,
     .deltas = {4.0, 5.0, 5.5, 6.0, 6.4, 7.0, 7.5, 8.0, 9.0},
     .n_deltas = 9,
     .grid_points = 0,
     .bisect = 0,
     .role = VG_REPRO_MD,
     .seeds = 2,
     .t_max = 0,
     .fig_delta = {6.4, 7.0}},
    {.name = "md_nu0.00617",
     .label = "MD alpha=0.925 nu=0.00617 Lx=100",
     .engine = VG_SWEEP_MD,
     .alpha = 0.925,
     .lx = 100.0,
     .nu = 0.00617,
     .xi_target = 0,
     .deltas = {4.0, 5.0, 6.0, 6.4, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0},
     .n_deltas = 10,
     .grid_points = 0,
     .bisect = 0,
     .role = VG_REPRO_MD_OTHER,
     .seeds = 2,
     .t_max = 0,
     .fig_delta = {0, 0}},
    {.name = "dsmc_rates",
     .label = "DSMC rates alpha=0.95 Lx=10",
     .engine = VG_SWEEP_DSMC,
     .alpha = 0.95,
     .lx = 10.0,
     .nu = 0,
     .xi_target = 0,
     .deltas = {1.6, 2.0, 2.4, 3.0, 3.4, 3.8, 4.2, 5.0},
     .n_deltas = 8,
     .grid_points = 0,
     .bisect = 0,
     .role = VG_REPRO_RATES,
     .seeds = 3,
     .t_max = 10000.0,
     .fig_delta = {0, 0}},
};

static const vg_repro_profile profiles[] = {
    {"quick", 1, 5.0, 1500.0, 20.0, 0.5, 3e-3, 2000.0, 20.0, 0.5, 5e-3, 30, quick_series,
     sizeof quick_series / sizeof quick_series[0]},
    {"full", 1, 10.0, 3000.0, 25.0, 0.5, 1e-3, 8000.0, 25.0, 0.5, 2e-3, 40, full_series,
     sizeof full_series / sizeof full_series[0]},
};

const vg_repro_profile *vg_repro_profile_get(const char *name)
{
    for (size_t i = 0; name && i < sizeof profiles / sizeof profiles[0]; ++i)
        if (!strcmp(name, profiles[i].name)) return &profiles[i];
    return NULL;
}

static int has_delta(const vg_repro_series *se, double d)
{
    for (size_t k = 0; k < se->n_deltas; ++k)
        if (se->deltas[k] == d) return 1;
    return 0;
}

vg_status vg_repro_profile_check(const vg_repro_profile *p)
{
    if (!p || !p->series || p->n_series == 0)
        return VG_FAIL(VG_EINVAL, "repro: a profile needs series");
    for (size_t i = 0; i < p->n_series; ++i) {
        const vg_repro_series *se = &p->series[i];
        if (!se->name || !se->label)
            return VG_FAIL(VG_EINVAL, "repro: series %zu of '%s' has no name", i, p->name);
        for (size_t j = 0; j < i; ++j)
            if (!strcmp(se->name, p->series[j].name))
                return VG_FAIL(VG_EINVAL, "repro: two series named '%s'", se->name);
        if (se->n_deltas > VG_REPRO_MAX_DELTAS || (se->n_deltas == 0 && se->grid_points < 2))
            return VG_FAIL(VG_EINVAL, "repro: series '%s' needs 1 to %d Delta values or a grid",
                           se->name, VG_REPRO_MAX_DELTAS);
        const int fields = se->role == VG_REPRO_MAIN || se->role == VG_REPRO_MD;
        for (int k = 0; k < 2; ++k) {
            if (fields && !(se->fig_delta[k] > 0.0))
                return VG_FAIL(VG_EINVAL, "repro: series '%s' needs its two figure Deltas",
                               se->name);
            if (se->fig_delta[k] > 0.0 && !has_delta(se, se->fig_delta[k]))
                return VG_FAIL(VG_EINVAL,
                               "repro: figure Delta %g of series '%s' is not one of its Delta "
                               "values",
                               se->fig_delta[k], se->name);
        }
    }
    return VG_OK;
}

vg_repro_options vg_repro_options_default(void)
{
    vg_repro_options o = {1, 1.0, 0, 1};
    return o;
}

vg_status vg_repro_plan(const vg_repro_profile *pr, size_t i, const vg_repro_options *o,
                        const char *dir, double grid[VG_REPRO_MAX_DELTAS], vg_sweep_plan *p)
{
    if (!pr || i >= pr->n_series || !o || !(o->time_factor > 0.0))
        return VG_FAIL(VG_EINVAL, "repro: no series %zu, or a time factor <= 0", i);
    const vg_repro_series *se = &pr->series[i];
    *p = vg_sweep_plan_default();
    vg_sweep_case *c = &p->base;
    const int md = se->engine == VG_SWEEP_MD;
    c->engine = se->engine;
    c->alpha = se->alpha;
    c->nu = se->nu;
    c->lx = se->xi_target > 0.0 ? vg_sweep_lx_for_xi(se->engine, se->alpha, se->xi_target, se->nu)
                                : se->lx;
    if (!(c->lx > 0.0))
        return VG_FAIL(VG_EINVAL, "repro: series '%s': no box at alpha = %g", se->name, se->alpha);
    const double t_cap = se->t_max > 0.0 ? se->t_max : md ? pr->md_t_max : pr->dsmc_t_max;
    c->t_max = fmax(o->time_factor * t_cap, md ? pr->md_t_block : pr->dsmc_t_block);
    c->t_block = md ? pr->md_t_block : pr->dsmc_t_block;
    c->t_sample = md ? pr->md_t_sample : pr->dsmc_t_sample;
    c->target_err = md ? pr->md_target : pr->dsmc_target;
    c->ppc = md ? 0.0 : pr->dsmc_ppc;
    c->mx = md ? 10 : 20; /* MD: bins of 10 sigma (about 800 disks per case) */
    c->until_steady = 1;
    c->resume = o->resume;
    c->dt_follow = o->dt_follow;
    c->min_blocks = pr->min_blocks;
    if (o->time_factor < 1.0)
        c->min_blocks = (size_t)fmax(2.0, floor(o->time_factor * (double)pr->min_blocks));
    if (se->role == VG_REPRO_RATES) {
        /* growth from the reference state until |f1| = 0.2, else autocorrelation damping over
         * the whole (fixed-length) run */
        c->init_refstate = 1;
        c->stop_f1 = 0.2; /* below about 0.1 the fit sees the mode's fluctuations at ppc 5 */
        c->rates = 1;
        c->t_block = 2.0;
        c->until_steady = 0;
    }
    p->n_seeds = se->seeds ? se->seeds : pr->seeds;
    p->seed = o->seed + i;
    p->bisect_rounds = se->bisect;
    p->case_dirs = 1;
    p->dir = dir;
    if (se->n_deltas) {
        p->deltas = se->deltas;
        p->n_deltas = se->n_deltas;
        return VG_OK;
    }
    /* Planning only: span the theory from 0.8 WKB to 1.05 exact (every DSMC series measured so
     * far clusters below the exact NS threshold; points deep in the cluster regime cost the
     * most: the candidate count grows with the square of the local density). */
    const double xi = vg_sweep_case_xi(c);
    vg_stability_point w, e;
    if (vg_stability_point_eval(VG_STABILITY_VIBRATING, VG_STABILITY_WKB, xi, &w) != VG_OK ||
        vg_stability_point_eval(VG_STABILITY_VIBRATING, VG_STABILITY_EXACT, xi, &e) != VG_OK)
        return VG_FAIL(VG_EINVAL, "repro: series '%s': theory at xi = %g: %s", se->name, xi,
                       vg_errmsg());
    const size_t ng = se->grid_points > VG_REPRO_MAX_DELTAS ? VG_REPRO_MAX_DELTAS : se->grid_points;
    double lo = 0.8 * fmin(w.delta_c, e.delta_c), hi = 1.05 * fmax(w.delta_c, e.delta_c);
    for (size_t k = 0; k < ng; ++k)
        grid[k] = lo + (hi - lo) * (double)k / (double)(ng - 1);
    p->deltas = grid;
    p->n_deltas = ng;
    return VG_OK;
}

/* --- files -------------------------------------------------------------------------------- */

/* DIR/NAME opened atomically; VG_OK or the error (message set). */
static vg_status open_in(const char *dir, const char *name, vg_afile **af)
{
    char path[4096];
    vg_status st = vg_io_join(path, sizeof path, dir, name);
    return st == VG_OK ? vg_afile_open(path, af) : st;
}

/* Commits @p af unless an earlier step failed (then aborts it); returns the first error. */
static vg_status finish(vg_afile *af, vg_status st)
{
    if (st != VG_OK) {
        vg_afile_abort(af);
        return st;
    }
    if (ferror(vg_afile_stream(af))) {
        vg_afile_abort(af);
        return VG_FAIL(VG_EIO, "writing a figure file failed");
    }
    return vg_afile_commit(af);
}

vg_status vg_repro_theory(const char *data)
{
    vg_afile *af = NULL;
    vg_status st = open_in(data, "fig01_theory.csv", &af);
    if (st != VG_OK) return st;
    FILE *fp = vg_afile_stream(af);
    fprintf(fp, "xi,wkb_vibrating,wkb_thermal,exact_vibrating,exact_thermal,wkb_small_xi,"
                "exact_small_xi,lms_quoted,wkb_vibrating_b,wkb_vibrating_c\n");
    for (int i = 0; i <= 400; ++i) {
        double xi = 0.2 + 0.005 * i;
        double v[4];
        int k = 0, kase_b = 0;
        for (int m = 0; m < 2; ++m)
            for (int w = 0; w < 2; ++w) {
                vg_stability_point sp;
                vg_status s2 =
                    vg_stability_point_eval(w ? VG_STABILITY_THERMAL : VG_STABILITY_VIBRATING,
                                            m ? VG_STABILITY_EXACT : VG_STABILITY_WKB, xi, &sp);
                v[k++] = (s2 == VG_OK && sp.kase != VG_STABILITY_NONE) ? sp.delta_c : NAN;
                if (k == 1) kase_b = s2 == VG_OK && sp.kase == VG_STABILITY_CASE_B;
            }
        fprintf(fp, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", xi, v[0], v[1],
                v[2], v[3], VG_PI / sqrt(2.0 + sqrt(3.0)) / xi, VG_PI / xi, 1.6 / (xi * xi),
                kase_b ? v[0] : NAN, kase_b ? NAN : v[0]);
    }
    return finish(af, VG_OK);
}

vg_status vg_repro_read_density(const char *path, size_t mx, size_t my, double *n)
{
    FILE *fp = fopen(path, "r");
    if (!fp) return VG_FAIL(VG_EIO, "cannot read %s", path);
    char line[1024];
    size_t b = 0;
    int ok = fgets(line, sizeof line, fp) && !strncmp(line, "x,y,n,", 6);
    while (ok && fgets(line, sizeof line, fp)) {
        double x, y, v;
        if (b == mx * my || sscanf(line, "%lf,%lf,%lf", &x, &y, &v) != 3) {
            ok = 0;
            break;
        }
        n[b++] = v;
    }
    fclose(fp);
    if (!ok || b != mx * my)
        return VG_FAIL(VG_EFORMAT, "%s: not a fields.csv of %zu x %zu bins", path, mx, my);
    return VG_OK;
}

vg_status vg_repro_profiles_csv(FILE *fp, const double *n, size_t mx, size_t my, double ly,
                                double xi)
{
    if (mx != 20 || my < 1) return VG_FAIL(VG_EINVAL, "repro: profiles need 20 bins along x");
    const size_t ia[4] = {4, 9, 14, 19}, ib[4] = {5, 10, 15, 19};
    const double xs[4] = {0.25, 0.5, 0.75, 0.975};
    double ref[4];
    for (int k = 0; k < 4; ++k)
        ref[k] = vg_ref_n_over_nbar(xi, vg_ref_xi_of_x(xi, xs[k]));
    fprintf(fp, "y,n_lx4,n_lx2,n_3lx4,n_lx,ns_lx4,ns_lx2,ns_3lx4,ns_lx\n");
    for (size_t iy = 0; iy < my; ++iy) {
        fprintf(fp, "%.17g", ((double)iy + 0.5) * ly / (double)my);
        for (int k = 0; k < 4; ++k)
            fprintf(fp, ",%.17g", 0.5 * (n[iy * mx + ia[k]] + n[iy * mx + ib[k]]));
        for (int k = 0; k < 4; ++k)
            fprintf(fp, ",%.17g", ref[k]);
        fprintf(fp, "\n");
    }
    return VG_OK;
}

/* Copies SRC_DIR/SRC to DATA/DST. */
static vg_status copy_file(const char *src_dir, const char *src, const char *data, const char *dst)
{
    char path[4096];
    vg_status st = vg_io_join(path, sizeof path, src_dir, src);
    if (st != VG_OK) return st;
    FILE *in = fopen(path, "r");
    if (!in) return VG_FAIL(VG_EIO, "cannot read %s", path);
    vg_afile *af = NULL;
    if ((st = open_in(data, dst, &af)) != VG_OK) {
        fclose(in);
        return st;
    }
    char buf[65536];
    size_t k;
    while ((k = fread(buf, 1, sizeof buf, in)) > 0)
        fwrite(buf, 1, k, vg_afile_stream(af));
    st = ferror(in) ? VG_FAIL(VG_EIO, "reading %s failed", path) : VG_OK;
    fclose(in);
    return finish(af, st);
}

/* A series' first-seed case at @p delta: its directory, bins and box width in lambda_bar. */
typedef struct repro_case {
    char dir[4096];
    size_t mx, my;
    double ly; /* lambda_bar */
} repro_case;

static vg_status find_case(const vg_sweep_plan *p, const vg_sweep_summary *s, double delta,
                           repro_case *rc)
{
    vg_status st = vg_sweep_case_dir(rc->dir, sizeof rc->dir, p->dir, delta, 0);
    if (st != VG_OK) return st;
    for (size_t i = 0; i < s->n_cases; ++i) {
        const vg_sweep_case *c = &s->cases[i];
        if (c->delta != delta) continue;
        rc->mx = c->mx;
        rc->my = vg_sweep_case_my(c);
        const double lam = s->results[i].lambda_bar > 0.0 ? s->results[i].lambda_bar : 1.0;
        rc->ly = c->delta * c->lx / lam;
        return VG_OK;
    }
    return VG_FAIL(VG_EINVAL, "repro: no case at Delta = %g in the series", delta);
}

/* Figs. 3/5 of the case at @p delta into DATA/NAME. */
static vg_status profiles_file(const vg_sweep_plan *p, const vg_sweep_summary *s, double delta,
                               const char *data, const char *name)
{
    repro_case rc;
    vg_status st = find_case(p, s, delta, &rc);
    if (st != VG_OK) return st;
    double *n = malloc(rc.mx * rc.my * sizeof *n);
    char path[4200];
    snprintf(path, sizeof path, "%s/fields.csv", rc.dir);
    if (!n) return VG_FAIL(VG_ENOMEM, "repro: allocation");
    if ((st = vg_repro_read_density(path, rc.mx, rc.my, n)) == VG_OK) {
        vg_afile *af = NULL;
        if ((st = open_in(data, name, &af)) == VG_OK)
            st = finish(
                af, vg_repro_profiles_csv(vg_afile_stream(af), n, rc.mx, rc.my, rc.ly, s->xi_star));
    }
    free(n);
    return st;
}

/* Fig. 12: the exact neutral mode phi/cosh^2 against the measured amplitude f1 of rho_x per
 * column of the field at @p delta. */
static vg_status mode_files(const vg_sweep_plan *p, const vg_sweep_summary *s, double delta,
                            const char *data)
{
    vg_stability_point e;
    vg_status st =
        vg_stability_point_eval(VG_STABILITY_VIBRATING, VG_STABILITY_EXACT, s->xi_star, &e);
    if (st != VG_OK) return st;
    double xs[41], xiv[41], phi[41];
    for (int k = 0; k <= 40; ++k) {
        xs[k] = k / 40.0;
        xiv[k] = vg_ref_xi_of_x(s->xi_star, xs[k]);
    }
    if ((st = vg_stability_mode(VG_STABILITY_VIBRATING, s->xi_star, e.k_c, 41, xiv, phi, NULL,
                                NULL)) != VG_OK)
        return st;
    vg_afile *af = NULL;
    if ((st = open_in(data, "fig12_mode_theory.csv", &af)) != VG_OK) return st;
    fprintf(vg_afile_stream(af), "x_over_lx,rho_amp\n");
    for (int k = 0; k <= 40; ++k) {
        double ch = cosh(s->xi_star - xiv[k]);
        fprintf(vg_afile_stream(af), "%.17g,%.17g\n", xs[k], phi[k] / (ch * ch));
    }
    if ((st = finish(af, VG_OK)) != VG_OK) return st;
    repro_case rc;
    if ((st = find_case(p, s, delta, &rc)) != VG_OK) return st;
    double *nf = malloc(rc.mx * rc.my * sizeof *nf), *col = malloc(rc.my * sizeof *col);
    char path[4200];
    snprintf(path, sizeof path, "%s/fields.csv", rc.dir);
    if (!nf || !col)
        st = VG_FAIL(VG_ENOMEM, "repro: allocation");
    else
        st = vg_repro_read_density(path, rc.mx, rc.my, nf);
    if (st == VG_OK && (st = open_in(data, "fig12_mode_dsmc.csv", &af)) == VG_OK) {
        fprintf(vg_afile_stream(af), "x_over_lx,f1\n");
        for (size_t ix = 0; ix < rc.mx && st == VG_OK; ++ix) {
            size_t nc;
            double ctr = ((double)ix + 0.5) / (double)rc.mx;
            st = vg_order_rho_bar(nf, rc.mx, rc.my, ctr - 0.01, ctr + 0.01, col, &nc);
            if (st == VG_OK)
                fprintf(vg_afile_stream(af), "%.17g,%.17g\n", ctr, vg_order_fq(col, rc.my, 1));
        }
        st = finish(af, st);
    }
    free(nf);
    free(col);
    return st;
}

/* Fig. 10: rho_bar(y) of every Delta of an MD series, long format (y in lambda_bar). */
static vg_status rhobar_long(const vg_sweep_plan *p, const vg_sweep_summary *s, const char *data)
{
    vg_afile *af = NULL;
    vg_status st = open_in(data, "fig10_rhobar.csv", &af);
    if (st != VG_OK) return st;
    FILE *fp = vg_afile_stream(af);
    fprintf(fp, "delta,y,y_over_ly,rho_bar\n");
    for (size_t i = 0; i < s->n_points && st == VG_OK; ++i) {
        repro_case rc;
        if ((st = find_case(p, s, s->points[i].delta, &rc)) != VG_OK) break;
        char f[4200], line[4096];
        snprintf(f, sizeof f, "%s/rhobar.csv", rc.dir);
        FILE *in = fopen(f, "r");
        if (!in) {
            st = VG_FAIL(VG_EIO, "cannot read %s", f);
            break;
        }
        int ok = fgets(line, sizeof line, in) != NULL;
        double y, rho;
        while (ok && fgets(line, sizeof line, in))
            if (sscanf(line, "%lf,%lf", &y, &rho) == 2)
                fprintf(fp, "%.17g,%.17g,%.17g,%.17g\n", s->points[i].delta, y, y / rc.ly, rho);
        fclose(in);
    }
    return finish(af, st);
}

/* Fig. 13: the q = 1 rate of the linearized hydrodynamics (both wall-power closures) and the
 * measured DSMC rates of the series (per Delta and per case). */
static vg_status rates_files(const vg_sweep_plan *plan, const vg_sweep_summary *s, const char *data)
{
    vg_linear *w[2] = {NULL, NULL};
    vg_status st = VG_OK;
    for (int k = 0; k < 2 && st == VG_OK; ++k) {
        vg_linear_params lp = {plan->base.alpha,
                               VG_SONINE_FULL,
                               s->xi_star,
                               VG_STABILITY_VIBRATING,
                               k ? VG_LINEAR_POWER_PXX : VG_LINEAR_POWER_P,
                               0};
        st = vg_linear_new(&lp, &w[k]);
    }
    vg_afile *af = NULL;
    if (st == VG_OK && (st = open_in(data, "fig13_rates_theory.csv", &af)) == VG_OK) {
        FILE *fp = vg_afile_stream(af);
        fprintf(fp, "delta,s_p,s_pxx\n");
        for (int i = 0; i <= 210 && st == VG_OK; ++i) {
            double d = 1.0 + 0.02 * i, v[2];
            for (int k = 0; k < 2 && st == VG_OK; ++k) {
                vg_linear_mode m;
                size_t n = 0;
                st = vg_linear_spectrum(w[k], d, 1, 1, &m, &n);
                if (st == VG_OK && n == 0) st = VG_FAIL(VG_ENOCONV, "repro: no q = 1 mode");
                v[k] = m.re_s;
            }
            if (st == VG_OK) fprintf(fp, "%.17g,%.17g,%.17g\n", d, v[0], v[1]);
        }
        st = finish(af, st);
    }
    vg_linear_free(w[0]);
    vg_linear_free(w[1]);
    if (st != VG_OK) return st;
    if ((st = open_in(data, "fig13_rates_dsmc.csv", &af)) != VG_OK) return st;
    fprintf(vg_afile_stream(af), "delta,rate,rate_err,n_rate\n");
    for (size_t i = 0; i < s->n_points; ++i)
        fprintf(vg_afile_stream(af), "%.17g,%.17g,%.17g,%d\n", s->points[i].delta, s->rate[i],
                s->rate_err[i], s->n_rate[i]);
    if ((st = finish(af, VG_OK)) != VG_OK) return st;
    if ((st = open_in(data, "fig13_rates_cases.csv", &af)) != VG_OK) return st;
    fprintf(vg_afile_stream(af), "delta,kind,rate,rate_err\n");
    for (size_t i = 0; i < s->n_cases; ++i) {
        const vg_order_rate *q = &s->results[i].rate;
        fprintf(vg_afile_stream(af), "%.17g,%s,%.17g,%.17g\n", s->cases[i].delta,
                q->kind == VG_RATE_GROWTH    ? "growth"
                : q->kind == VG_RATE_DAMPING ? "damping"
                                             : "none",
                q->s, q->s_err);
    }
    return finish(af, VG_OK);
}

/* Fig. 14: the hydrostatic branch (docs/hydro.md) at the series' xi_x* and its |f1|(Delta). */
typedef struct hy_rows {
    FILE *fp;
    double db, xi;
} hy_rows;

static int hydro_row(void *ctx, int branch, vg_hydro_kind kind, const vg_hydro_obs *o,
                     const vg_hydro *h)
{
    (void)h;
    hy_rows *r = ctx;
    if (branch == 1 && kind == VG_HYDRO_REGULAR)
        fprintf(r->fp, "%.8g,%.6g,%d,%.6g,%.8g\n", o->delta / r->db, o->f1, o->n_unstable == 0,
                r->xi, o->delta);
    return 0;
}

static vg_status hydro_files(const char *name, const vg_sweep_summary *s, const char *data)
{
    if (!(s->exact > 0.0)) return VG_FAIL(VG_EINVAL, "figure 14, %s: no exact threshold", name);
    vg_hydro_params hp = vg_hydro_params_default();
    hp.xi_star = s->xi_star;
    hp.nx = 48;
    hp.ny = 40;
    hp.stretch_x = 3.0;
    hp.stretch_y = 2.0;
    vg_hydro *h = NULL;
    vg_status st = vg_hydro_new(&hp, &h);
    if (st != VG_OK) return st;
    char file[512];
    snprintf(file, sizeof file, "fig14_hydro_%s.csv", name);
    vg_afile *af = NULL;
    vg_hydro_cont c = vg_hydro_cont_default(0.8 * s->exact, 1.3 * s->exact);
    c.points_1d = 2;
    c.max_n_over_nbar = 100.0;
    vg_hydro_summary sm;
    hy_rows r = {NULL, s->exact, s->xi_star};
    if ((st = open_in(data, file, &af)) == VG_OK) {
        r.fp = vg_afile_stream(af);
        fprintf(r.fp, "delta_over_db,f1,stable,xi,delta\n");
        st = vg_hydro_bifurcation(h, &c, hydro_row, &r, &sm);
        if (st == VG_OK && !isfinite(sm.delta_branch))
            st = VG_FAIL(VG_ENOCONV, "figure 14, %s: no branch point found", name);
        st = finish(af, st);
    }
    vg_hydro_free(h);
    if (st != VG_OK) return st;
    snprintf(file, sizeof file, "fig14_dsmc_%s.csv", name);
    if ((st = open_in(data, file, &af)) != VG_OK) return st;
    FILE *fp = vg_afile_stream(af);
    fprintf(fp, "delta_over_dexact,f1,f1_err,xi,delta\n");
    for (size_t i = 0; i < s->n_points; ++i)
        fprintf(fp, "%.8g,%.6g,%.6g,%.6g,%.8g\n", s->points[i].delta / s->exact, s->points[i].f1,
                s->points[i].f1_err, s->xi_star, s->points[i].delta);
    return finish(af, VG_OK);
}

/* Counts a failed figure step, keeping the first reason. */
static void count(vg_status st, int *missing, char *why, size_t cap)
{
    if (st == VG_OK) return;
    if (*missing == 0) snprintf(why, cap, "%s", vg_errmsg());
    ++*missing;
}

vg_status vg_repro_figures(const vg_repro_profile *pr, size_t i, const vg_sweep_plan *plan,
                           const vg_sweep_summary *s, const char *data, int *missing)
{
    int dummy = 0, *m = missing ? missing : &dummy;
    if (!pr || i >= pr->n_series || !plan || !plan->dir || !s || !data)
        return VG_FAIL(VG_EINVAL, "repro: figures need a series, its plan, summary and data");
    if (!vg_io_exists(data)) return VG_FAIL(VG_EIO, "repro: no data directory %s", data);
    const vg_repro_series *se = &pr->series[i];
    const char *dir = plan->dir;
    char why[1024] = "";
    int before = *m;
    char cd[4096];
    switch (se->role) {
    case VG_REPRO_RATES:
        count(rates_files(plan, s, data), m, why, sizeof why);
        break;
    case VG_REPRO_MAIN:
        count(vg_sweep_case_dir(cd, sizeof cd, dir, se->fig_delta[0], 0) == VG_OK
                  ? copy_file(cd, "fields.csv", data, "fig02_fields.csv")
                  : VG_EINVAL,
              m, why, sizeof why);
        count(profiles_file(plan, s, se->fig_delta[0], data, "fig03_profiles.csv"), m, why,
              sizeof why);
        count(vg_sweep_case_dir(cd, sizeof cd, dir, se->fig_delta[1], 0) == VG_OK
                  ? copy_file(cd, "fields.csv", data, "fig04_fields.csv")
                  : VG_EINVAL,
              m, why, sizeof why);
        count(profiles_file(plan, s, se->fig_delta[1], data, "fig05_profiles.csv"), m, why,
              sizeof why);
        count(copy_file(cd, "rhobar.csv", data, "fig06_rhox.csv"), m, why, sizeof why);
        count(copy_file(dir, "sweep.csv", data, "fig07_f1.csv"), m, why, sizeof why);
        count(mode_files(plan, s, se->fig_delta[1], data), m, why, sizeof why);
        count(hydro_files(se->name, s, data), m, why, sizeof why);
        break;
    case VG_REPRO_POINT:
        if (se->engine == VG_SWEEP_DSMC) count(hydro_files(se->name, s, data), m, why, sizeof why);
        break;
    case VG_REPRO_MD:
    case VG_REPRO_MD_OTHER: {
        char name[64];
        snprintf(name, sizeof name, "fig11_md_f1_%s.csv",
                 se->role == VG_REPRO_MD ? "nu0.01" : "nu0.00617");
        count(copy_file(dir, "sweep.csv", data, name), m, why, sizeof why);
        if (se->role == VG_REPRO_MD) {
            count(vg_sweep_case_dir(cd, sizeof cd, dir, se->fig_delta[0], 0) == VG_OK
                      ? copy_file(cd, "fields.csv", data, "fig08_fields.csv")
                      : VG_EINVAL,
                  m, why, sizeof why);
            count(vg_sweep_case_dir(cd, sizeof cd, dir, se->fig_delta[1], 0) == VG_OK
                      ? copy_file(cd, "fields.csv", data, "fig09_fields.csv")
                      : VG_EINVAL,
                  m, why, sizeof why);
            count(rhobar_long(plan, s, data), m, why, sizeof why);
        }
        break;
    }
    }
    if (*m > before) return VG_FAIL(VG_EIO, "%s", why);
    return VG_OK;
}

/* --- the table ---------------------------------------------------------------------------- */

vg_repro_row vg_repro_row_of(const vg_repro_series *se, const vg_sweep_plan *plan,
                             const vg_sweep_summary *s, double wall)
{
    vg_repro_row r;
    memset(&r, 0, sizeof r);
    r.label = se->label;
    r.engine = se->engine;
    r.alpha = plan->base.alpha;
    r.lx = plan->base.lx;
    r.nu = se->engine == VG_SWEEP_MD ? plan->base.nu : NAN;
    r.role = se->role;
    r.xi = s->xi_star;
    r.wkb = s->wkb;
    r.exact = s->exact;
    r.thr5 = s->thr[0];
    r.thr10 = s->thr[1];
    r.thr20 = s->thr[2];
    r.fit = s->pitchfork;
    r.wall = wall;
    return r;
}

vg_status vg_repro_points_write(const char *path, const vg_repro_row *rows, size_t n)
{
    vg_afile *af = NULL;
    vg_status st = vg_afile_open(path, &af);
    if (st != VG_OK) return st;
    FILE *fp = vg_afile_stream(af);
    fprintf(fp, "engine,alpha,lx,nu,xi,delta_c,err,delta_c_fit,fit_err,role\n");
    for (size_t i = 0; i < n; ++i) {
        const vg_repro_row *r = &rows[i];
        fprintf(fp, "%s,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d\n",
                r->engine == VG_SWEEP_MD ? "md" : "dsmc", r->alpha, r->lx, r->nu, r->xi,
                r->thr10.value, r->thr10.err, r->fit.value, r->fit.err, (int)r->role);
    }
    return finish(af, VG_OK);
}

vg_status vg_repro_table_write(const char *path, const vg_repro_row *rows, size_t n)
{
    vg_afile *af = NULL;
    vg_status st = vg_afile_open(path, &af);
    if (st != VG_OK) return st;
    FILE *fp = vg_afile_stream(af);
    fprintf(fp, "series,xi_star,delta_c_wkb,delta_c_exact,delta_c_10x,err_10x,delta_c_5x,err_5x,"
                "delta_c_20x,err_20x,delta_c_fit,err_fit,wall_seconds\n");
    for (size_t i = 0; i < n; ++i) {
        const vg_repro_row *r = &rows[i];
        fprintf(fp,
                "\"%s\",%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n",
                r->label, r->xi, r->wkb, r->exact, r->thr10.value, r->thr10.err, r->thr5.value,
                r->thr5.err, r->thr20.value, r->thr20.err, r->fit.value, r->fit.err, r->wall);
    }
    return finish(af, VG_OK);
}

void vg_repro_table_print(FILE *fp, const vg_repro_row *rows, size_t n)
{
    fprintf(fp, "\n%-34s %7s %7s %7s %17s %17s %17s %17s\n", "series", "xi_x*", "WKB", "exact",
            "sim 10x floor", "sim 5x", "sim 20x", "pitchfork fit");
    for (size_t i = 0; i < n; ++i) {
        const vg_repro_row *r = &rows[i];
        char b[4][32];
        const vg_sweep_dc *d[4] = {&r->thr10, &r->thr5, &r->thr20, &r->fit};
        for (int k = 0; k < 4; ++k) {
            if (d[k]->found)
                snprintf(b[k], sizeof b[k], "%.3f +- %.3f", d[k]->value, d[k]->err);
            else /* the fit: too few points above 3x floor, or none the data support */
                snprintf(b[k], sizeof b[k], "%s", k < 3 ? "not bracketed" : "no estimate");
        }
        fprintf(fp, "%-34s %7.4f %7.3f %7.3f %17s %17s %17s %17s\n", r->label, r->xi, r->wkb,
                r->exact, b[0], b[1], b[2], b[3]);
    }
}
