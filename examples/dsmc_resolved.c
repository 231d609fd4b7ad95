/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * DSMC whose resolution follows the state (docs/dsmc.md, "Resolution that follows the state"):
 * a periodic elastic gas with a dense blob (2 x 2 of 8 x 8 bins, 2/3 of the particles at
 * 10.7 n_bar), run with transient sub-cells and sub-steps. Prints the partner-region side in
 * the blob and in the gas around it, the sub-steps the blob needed, and checks that the
 * elastic collisions conserved the kinetic energy (exit status 1 if not, to 1e-9).
 */
#include <math.h>
#include <stdio.h>

#include <vibrogas/vibrogas.h>

int main(void)
{
    double n[64], t[64];
    for (int b = 0; b < 64; ++b) {
        int blob = b % 8 >= 5 && b % 8 < 7 && b / 8 >= 3 && b / 8 < 5;
        n[b] = blob ? 30.0 : 1.0;
        t[b] = 1.0;
    }
    vg_dsmc_config cfg = vg_dsmc_config_default();
    cfg.wall.kind = VG_WALL_PERIODIC;
    cfg.alpha = 1.0;
    cfg.lx = cfg.ly = 6.0;
    cfg.ppc = 10.0;
    cfg.init = VG_DSMC_INIT_FIELDS;
    cfg.init_n = n;
    cfg.init_T = t;
    cfg.init_mx = cfg.init_my = 8;
    cfg.subcells = 1;  /* partners from sub-cells where a cell is wider than lambda/2 */
    cfg.dt_follow = 1; /* sub-steps where a cell collides more than 0.5 times per step (default) */
    cfg.seed = 11;
    vg_dsmc *sim;
    if (vg_dsmc_new(&cfg, &sim) != VG_OK) {
        fprintf(stderr, "error: %s\n", vg_errmsg());
        return 1;
    }
    const double e0 = vg_dsmc_kinetic_energy(sim);
    const double side_gas = vg_dsmc_partner_side(sim, 0.5),
                 side_blob = vg_dsmc_partner_side(sim, 10.7);
    if (vg_dsmc_run_until(sim, 5.0) != VG_OK) {
        fprintf(stderr, "error: %s\n", vg_errmsg());
        vg_dsmc_free(sim);
        return 1;
    }
    const double e1 = vg_dsmc_kinetic_energy(sim);
    printf("partners within %.3g lambda_bar in the gas, %.3g in the blob (local lambda %.3g); "
           "up to %llu sub-steps per step; %llu collisions; energy drift %.2g\n",
           side_gas, side_blob, 1.0 / 10.7, (unsigned long long)vg_dsmc_substeps_max(sim),
           (unsigned long long)vg_dsmc_collisions(sim), e1 / e0 - 1.0);
    vg_dsmc_free(sim);
    return fabs(e1 / e0 - 1.0) < 1e-9 ? 0 : 1;
}
