/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * One event-driven MD run of the paper's box (alpha = 0.925, nu = 0.01, L_x = 100 sigma,
 * Delta = 2): the power of the sawtooth wall balances the dissipation in steady state, and the
 * wall delivers exactly v_b times the momentum it gives (docs/md.md). Exit status 1 if the
 * balance is off by more than 5 % or the ratio is not v_b to 1e-9.
 */
#include <math.h>
#include <stdio.h>

#include <vibrogas/vibrogas.h>

int main(void)
{
    vg_edmd_config cfg = vg_edmd_config_default();
    cfg.lx = 100.0;
    cfg.ly = 200.0;
    cfg.seed = 7;
    vg_edmd *sim;
    /* times in sigma / v_b; lambda_bar is about 28 sigma here */
    if (vg_edmd_new(&cfg, &sim) != VG_OK || vg_edmd_run_until(sim, 2e4) != VG_OK) {
        fprintf(stderr, "error: %s\n", vg_errmsg());
        return 1;
    }
    vg_edmd_stats a = vg_edmd_stats_get(sim);
    double k0 = vg_edmd_kinetic_energy(sim);
    if (vg_edmd_run_until(sim, 1e5) != VG_OK) {
        fprintf(stderr, "error: %s\n", vg_errmsg());
        vg_edmd_free(sim);
        return 1;
    }
    vg_edmd_stats b = vg_edmd_stats_get(sim);
    double in = b.drive.energy - a.drive.energy, out = b.dissipated - a.dissipated;
    double dp = b.drive.momentum - a.drive.momentum;
    printf("MD, %zu disks, %llu collisions: wall power / dissipation = %.4f, wall energy / "
           "momentum = %.12f v_b, kinetic energy change %.3g\n",
           vg_edmd_n_particles(sim), (unsigned long long)(b.collisions - a.collisions), in / out,
           in / dp, vg_edmd_kinetic_energy(sim) - k0);
    vg_edmd_free(sim);
    return fabs(in / out - 1.0) < 0.05 && fabs(in / dp - 1.0) < 1e-9 ? 0 : 1;
}
