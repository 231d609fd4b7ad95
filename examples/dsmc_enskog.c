/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Excluded volume in DSMC (docs/dsmc.md "Excluded volume"): an elastic periodic gas of disks
 * at area fraction nu = 0.25 by the Enskog option. The collisions carry momentum across the
 * contact distance sigma, so the pressure exceeds the ideal n T by the collisional part; its
 * ratio to n T follows Henderson's equation of state p/(nT) = 1 + 2 nu chi(nu). Exit status 1
 * if the measured p/(nT) differs from it by more than 2 %.
 */
#include <math.h>
#include <stdio.h>

#include <vibrogas/vibrogas.h>

int main(void)
{
    const double nu = 0.25;
    vg_dsmc_config cfg = vg_dsmc_config_default();
    cfg.wall.kind = VG_WALL_PERIODIC;
    cfg.alpha = 1.0;
    cfg.lx = cfg.ly = 8.0;
    cfg.enskog_nu = nu;
    cfg.seed = 21;
    vg_dsmc *sim;
    if (vg_dsmc_new(&cfg, &sim) != VG_OK || vg_dsmc_run_until(sim, 10.0) != VG_OK) {
        fprintf(stderr, "error: %s\n", vg_errmsg());
        return 1;
    }
    const double n = (double)vg_dsmc_n_particles(sim), ekin = vg_dsmc_kinetic_energy(sim);
    const vg_dsmc_stats st = vg_dsmc_stats_get(sim);
    /* p A = E_kin + virial / (2 t): per particle, over n T = E_kin / N */
    const double z = 1.0 + st.virial / (2.0 * vg_dsmc_time(sim)) / ekin;
    const double henderson = 1.0 + 2.0 * nu * vg_dsmc_chi(nu);
    printf("Enskog DSMC, nu = %.2f, sigma = %.3f lambda_bar, %.0f particles: p/(nT) = %.4f, "
           "Henderson %.4f; %.1f collisions per particle (chi = %.4f)\n",
           nu, vg_dsmc_info_get(sim).sigma, n, z, henderson, 2.0 * (double)st.collisions / n,
           vg_dsmc_chi(nu));
    vg_dsmc_free(sim);
    return fabs(z / henderson - 1.0) < 0.02 ? 0 : 1;
}
