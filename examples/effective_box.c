/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The effective Navier-Stokes box of a DSMC state (docs/stability.md 9): a y-homogeneous box
 * at alpha = 0.9, xi* = 1.0221 (L_x = 6.9 lambda_bar), sampled on 40 bins along x; the bulk
 * (x > 0.4 L_x) fixes an NS box whose driving wall sits inside the gas, past the Knudsen
 * layer, and whose exact marginal point predicts the threshold. Exit status 1 unless the
 * effective wall is inside the box and the prediction lies between 0.9 and 1 of the exact
 * threshold of the real box (docs/stability.md 9 measures 0.94 here).
 */
#include <math.h>
#include <stdio.h>

#include <vibrogas/vibrogas.h>

#define MX 40

int main(void)
{
    const double alpha = 0.9, xi = 1.0221;
    vg_dsmc_config cfg = vg_dsmc_config_default();
    cfg.alpha = alpha;
    cfg.lx = xi / sqrt(vg_transport_a(alpha, VG_SONINE_FULL));
    cfg.ly = 0.5 * cfg.lx; /* far below the threshold: y-homogeneous */
    cfg.init = VG_DSMC_INIT_REFSTATE;
    cfg.seed = 7;
    vg_dsmc *sim = NULL;
    vg_sample *smp = NULL;
    const vg_sample_config sc = {.mx = MX, .my = 1, .lx = cfg.lx, .ly = cfg.ly, .mass = 1.0};
    if (vg_dsmc_new(&cfg, &sim) != VG_OK || vg_sample_new(&sc, &smp) != VG_OK ||
        vg_dsmc_run_until(sim, 100.0) != VG_OK)
        goto fail;
    for (int k = 1; k <= 600; ++k) { /* one snapshot per lambda_bar / v_b */
        if (vg_dsmc_run_until(sim, 100.0 + k) != VG_OK) goto fail;
        const double *x, *y, *vx, *vy;
        vg_dsmc_particles(sim, &x, &y, &vx, &vy);
        vg_sample_add(smp, vg_dsmc_n_particles(sim), x, y, vx, vy);
    }
    double n[MX], T[MX], tx[MX], ty[MX], r[MX];
    const vg_fields f = {.n = n, .T = T, .Tx = tx, .Ty = ty};
    if (vg_sample_fields(smp, &f) != VG_OK) goto fail;
    for (int i = 0; i < MX; ++i)
        r[i] = tx[i] / ty[i];
    const vg_effective_input in = {.alpha = alpha,
                                   .sonine = VG_SONINE_FULL,
                                   .wall = VG_STABILITY_VIBRATING,
                                   .lx = cfg.lx,
                                   .m = MX,
                                   .n = n,
                                   .T = T,
                                   .tx_ty = r};
    vg_effective e;
    if (vg_effective_eval(&in, &e) != VG_OK) goto fail;
    printf("%zu particles: bulk sqrt T = %.4f cosh u (rms %.3f), T_x/T_y = %.3f\n"
           "effective box: xi_eff = %.4f, wall at x = %.3f lambda_bar, L_eff = %.3f\n"
           "threshold: exact NS %.4f, effective box %.4f +- %.4f (ratio %.3f)\n",
           vg_dsmc_n_particles(sim), e.amp, e.fit_rms, e.tx_ty_bulk, e.xi_eff, e.x_wall, e.lx_eff,
           e.delta_exact, e.delta_pred, e.delta_pred_err, e.delta_pred / e.delta_exact);
    vg_sample_free(smp);
    vg_dsmc_free(sim);
    const double ratio = e.delta_pred / e.delta_exact;
    return e.x_wall > 0.0 && ratio > 0.9 && ratio < 1.0 ? 0 : 1;
fail:
    fprintf(stderr, "error: %s\n", vg_errmsg());
    vg_sample_free(smp);
    vg_dsmc_free(sim);
    return 1;
}
