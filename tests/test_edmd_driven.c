/* SPDX-License-Identifier: GPL-3.0-or-later */
/* MD driven steady state at the paper's MD conditions against DSMC, exact balances and the
 * reference state. */
#include <math.h>
#include <stdlib.h>

#include "vg_test.h"
#include "vibrogas/dsmc.h"
#include "vibrogas/edmd.h"
#include "vibrogas/refstate.h"
#include "vibrogas/sample.h"

enum { MX = 10 };

/* x-profiles (bins of L_x/10, averaged over y) of n/n_bar, T and n Tx. */
typedef struct profile {
    double n[MX], T[MX], nTx[MX];
} profile;

static void fill(const vg_sample *s, profile *p)
{
    vg_fields f = {p->n, p->T, p->nTx, NULL, NULL, NULL};
    vg_test_int(vg_sample_fields(s, &f), VG_OK, "fields");
    for (int b = 0; b < MX; ++b)
        p->nTx[b] *= p->n[b];
}

/*
 * alpha = 0.925, nu = 0.01, L_x = 100 sigma, Delta = 2 (N = 255; L_x/lambda_bar = 3.60,
 * xi_x* = 0.457; docs/theory.md), sawtooth wall v_b = 1, t = 1e5 sigma/v_b after a transient
 * of 1e4 (relaxation ~ 1e3). DSMC of the Boltzmann equation in the same box (3.60 x 7.20
 * lambda_bar, 2e4 particles). Checks:
 *  1. steady state: mean wall power = mean dissipation within 1 %;
 *  2. the sawtooth identity Q = v_b P (energy = v_b x momentum delivered), to round-off;
 *  3. momentum balance: the kinetic pressure n Tx is uniform across the bulk bins within 3 %
 *     (MD adds a collisional part 2 nu chi ~ 2 % that varies by < 1 % with the local density);
 *  4. MD against DSMC in the bulk (bins 2..9 of 10, i.e. 0.1 < x/L_x < 0.9; the edge bins of
 *     MD hold a sigma/2 strip no disk centre can reach): n within 4 %, T within 4 % (noise ~1 %
 *     per bin, Enskog corrections at nu = 0.01 ~2 %);
 *  5. against the closed-form Navier-Stokes reference state, shapes relative to the mid bin
 *     over 0.2 < x/L_x < 0.9: T within 7 %, n within 12 %. At L_x = 3.6 mean free paths NS is
 *     only a first approximation (both particle methods agree with each other and deviate
 *     from it by up to 4 % in T and 9 % in n; docs/validation-md.md).
 */
int main(void)
{
    gsl_set_error_handler_off();
    vg_edmd_config c = vg_edmd_config_default();
    c.ly = 200;
    c.seed = 17;
    vg_edmd *md = NULL;
    vg_test_int(vg_edmd_new(&c, &md), VG_OK, "MD new");
    if (!md) return vg_test_summary("test_edmd_driven");
    size_t n = vg_edmd_n_particles(md);
    double lam = 1.0 / (2.0 * sqrt(2.0) * n / (c.lx * c.ly));
    vg_sample_config sc = {MX, 1, c.lx, c.ly, 1.0, 0.0};
    vg_sample *smd = NULL;
    vg_sample_new(&sc, &smd);
    double *buf = malloc(4 * n * sizeof *buf);
    vg_test_int(vg_edmd_run_until(md, 1e4), VG_OK, "MD transient");
    vg_edmd_stats s0 = vg_edmd_stats_get(md);
    const double t_end = 1e5 + 1e4;
    for (double t = 1e4; t <= t_end; t += 0.5 * lam) {
        if (vg_edmd_run_until(md, t) != VG_OK) break;
        vg_edmd_state(md, buf, buf + n, buf + 2 * n, buf + 3 * n);
        vg_sample_add(smd, n, buf, buf + n, buf + 2 * n, buf + 3 * n);
    }
    vg_edmd_stats s1 = vg_edmd_stats_get(md);
    double win = vg_edmd_time(md) - 1e4;
    double power = (s1.drive.energy - s0.drive.energy) / win,
           diss = (s1.dissipated - s0.dissipated) / win;
    vg_test_rel(power, diss, 0.01, "MD steady state: wall power = dissipation");
    vg_test_rel(s1.drive.energy, c.wall.v_b * s1.drive.momentum, 1e-10,
                "sawtooth: energy = v_b x momentum");
    profile pm, pd;
    fill(smd, &pm);
    double mean = 0;
    for (int b = 1; b < MX - 1; ++b)
        mean += pm.nTx[b] / (MX - 2);
    int flat = 1;
    for (int b = 1; b < MX - 1; ++b)
        flat &= fabs(pm.nTx[b] / mean - 1) < 0.03;
    vg_test(flat, "MD: n Tx uniform in the bulk within 3 %%");

    /* DSMC in lambda_bar units, same box and alpha. */
    vg_dsmc_config dc = vg_dsmc_config_default();
    dc.alpha = c.alpha;
    dc.lx = c.lx / lam;
    dc.ly = c.ly / lam;
    dc.n_particles = 20000;
    dc.seed = 5;
    dc.n_threads = 1;
    vg_dsmc *ds = NULL;
    vg_test_int(vg_dsmc_new(&dc, &ds), VG_OK, "DSMC new (%s)", vg_errmsg());
    if (ds) {
        vg_sample_config sd = {MX, 1, dc.lx, dc.ly, 1.0, 0.0};
        vg_sample *sds = NULL;
        vg_sample_new(&sd, &sds);
        vg_dsmc_run_until(ds, 300.0);
        for (double t = 300.0; t <= 900.0; t += 0.5) {
            if (vg_dsmc_run_until(ds, t) != VG_OK) break;
            const double *x, *y, *vx, *vy;
            vg_dsmc_particles(ds, &x, &y, &vx, &vy);
            vg_sample_add(sds, vg_dsmc_n_particles(ds), x, y, vx, vy);
        }
        fill(sds, &pd);
        double wn = 0, wt = 0;
        for (int b = 1; b < MX - 1; ++b) {
            wn = fmax(wn, fabs(pm.n[b] / pd.n[b] - 1));
            wt = fmax(wt, fabs(pm.T[b] / pd.T[b] - 1));
        }
        vg_test(wn < 0.04, "MD vs DSMC: n/n_bar in the bulk within 4 %% (worst %.2g%%)", 100 * wn);
        vg_test(wt < 0.04, "MD vs DSMC: T in the bulk within 4 %% (worst %.2g%%)", 100 * wt);
        vg_sample_free(sds);
        vg_dsmc_free(ds);
    }

    /* Reference state: shapes relative to the bin at x/L_x = 0.55. */
    vg_dimless_params dl;
    vg_phys_params pp = {c.alpha, (double)n,        1.0,           1.0, c.lx, c.ly, 1.0,
                         1.0,     VG_WALL_SAWTOOTH, VG_SONINE_FULL};
    vg_test_int(vg_params_to_dimless(&pp, &dl), VG_OK, "xi_x*");
    double xs = dl.xi_x, wn = 0, wt = 0;
    int mid = 5;
    double xi_mid = vg_ref_xi_of_x(xs, (mid + 0.5) / MX);
    for (int b = 2; b < MX - 1; ++b) {
        double xi = vg_ref_xi_of_x(xs, (b + 0.5) / MX);
        double tr = vg_ref_T_over_T0(xs, xi) / vg_ref_T_over_T0(xs, xi_mid);
        double nr = vg_ref_n_over_nbar(xs, xi) / vg_ref_n_over_nbar(xs, xi_mid);
        wt = fmax(wt, fabs((pm.T[b] / pm.T[mid]) / tr - 1));
        wn = fmax(wn, fabs((pm.n[b] / pm.n[mid]) / nr - 1));
    }
    vg_test(wt < 0.07,
            "MD vs reference state: T shape in 0.2 < x/L_x < 0.9 within 7 %% (worst %.2g%%)",
            100 * wt);
    vg_test(wn < 0.12,
            "MD vs reference state: n shape in 0.2 < x/L_x < 0.9 within 12 %% (worst %.2g%%)",
            100 * wn);
    free(buf);
    vg_sample_free(smd);
    vg_edmd_free(md);
    return vg_test_summary("test_edmd_driven");
}
