/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * One DSMC run of the vibrated box (alpha = 0.9, 5 x 5 lambda_bar, sawtooth wall): after a
 * transient, the power the wall injects balances what the collisions dissipate (the steady
 * state of docs/theory.md). Exit status 1 if they differ by more than 5 %.
 */
#include <math.h>
#include <stdio.h>

#include <vibrogas/vibrogas.h>

int main(void)
{
    vg_dsmc_config cfg = vg_dsmc_config_default();
    cfg.alpha = 0.9;
    cfg.lx = 5.0;
    cfg.ly = 5.0;
    cfg.init = VG_DSMC_INIT_REFSTATE; /* start from the NS reference state */
    cfg.seed = 42;
    vg_dsmc *sim;
    if (vg_dsmc_new(&cfg, &sim) != VG_OK || vg_dsmc_run_until(sim, 50.0) != VG_OK) {
        fprintf(stderr, "error: %s\n", vg_errmsg());
        return 1;
    }
    double w0 = vg_dsmc_wall_ledger(sim).energy, d0 = vg_dsmc_dissipated(sim);
    double k0 = vg_dsmc_kinetic_energy(sim);
    if (vg_dsmc_run_until(sim, 250.0) != VG_OK) {
        fprintf(stderr, "error: %s\n", vg_errmsg());
        vg_dsmc_free(sim);
        return 1;
    }
    double in = vg_dsmc_wall_ledger(sim).energy - w0, out = vg_dsmc_dissipated(sim) - d0;
    double dk = vg_dsmc_kinetic_energy(sim) - k0;
    size_t n = vg_dsmc_n_particles(sim);
    printf("DSMC, %zu particles, t = 50..250 lambda_bar/v_b: wall power %.4g, dissipation %.4g "
           "(ratio %.4f), change of kinetic energy %.3g, T = %.4f m v_b^2\n",
           n, in / 200.0, out / 200.0, in / out, dk, vg_dsmc_kinetic_energy(sim) / (double)n);
    vg_dsmc_free(sim);
    return fabs(in / out - 1.0) < 0.05 ? 0 : 1;
}
