/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * DSMC of the vibrated box against the reference state and conservation laws: the paper's
 * narrow box (Delta = 0.5, alpha = 0.95, xi_x* = 1.015, sawtooth wall).
 *  - bulk profiles n(x)/n_bar and T(x)/T(x_ref) against the closed form of refstate;
 *  - steady-state energy balance: wall input = collisional dissipation;
 *  - momentum balance: the wall's momentum flux equals P_xx = n T_x everywhere;
 *  - exact energy bookkeeping and particle number.
 */
#include <math.h>
#include <stdlib.h>

#include "vg_test.h"
#include "vibrogas/dsmc.h"
#include "vibrogas/refstate.h"
#include "vibrogas/sample.h"
#include "vibrogas/transport.h"

int main(void)
{
    gsl_set_error_handler_off();
    const double alpha = 0.95, xi_star = 1.015, delta = 0.5;
    vg_dsmc_config cfg = vg_dsmc_config_default();
    cfg.alpha = alpha;
    cfg.lx = xi_star / sqrt(vg_transport_a(alpha, VG_SONINE_FULL));
    cfg.ly = delta * cfg.lx;
    cfg.seed = 20020601;
    cfg.n_threads = 1;
    vg_dsmc *sim = NULL;
    vg_test_int(vg_dsmc_new(&cfg, &sim), VG_OK, "narrow sawtooth box");
    if (!sim) return vg_test_summary("test_dsmc_wall");
    const vg_dsmc_info in = vg_dsmc_info_get(sim);
    vg_test_rel(in.xi_star, xi_star, 1e-14, "xi_x* = 1.015");
    const size_t n = vg_dsmc_n_particles(sim), mx = 20;
    vg_sample_config sc = {mx, 1, cfg.lx, cfg.ly, 1.0, 0.0};
    vg_sample *smp = NULL;
    vg_test_int(vg_sample_new(&sc, &smp), VG_OK, "sampler of %zu columns", mx);
    if (!smp) return vg_test_summary("test_dsmc_wall");

    /* Transient: the temperature profile relaxes in a heat-diffusion time, about
     * (L_x/lambda)^2 = 100 collision times (docs/validation-dsmc.md), i.e. about 30 time units
     * here. */
    const double t_trans = 40.0, t_end = 120.0;
    const double e0 = vg_dsmc_kinetic_energy(sim);
    vg_dsmc_run_until(sim, t_trans);
    const double ta = vg_dsmc_time(sim);
    const vg_wall_ledger wa = vg_dsmc_wall_ledger(sim);
    const double da = vg_dsmc_dissipated(sim);
    for (uint64_t k = 0; vg_dsmc_time(sim) + 0.5 * in.dt < t_end; ++k) {
        vg_dsmc_step(sim);
        if (k % 5 == 0) {
            const double *x, *y, *vx, *vy;
            vg_dsmc_particles(sim, &x, &y, &vx, &vy);
            vg_sample_add(smp, n, x, y, vx, vy);
        }
    }
    const double tb = vg_dsmc_time(sim);
    const vg_wall_ledger wb = vg_dsmc_wall_ledger(sim);
    const double db = vg_dsmc_dissipated(sim), e1 = vg_dsmc_kinetic_energy(sim);

    /* Exact bookkeeping and invariants. */
    vg_test_abs(e1 - e0, wb.energy - db, 1e-10 * e1, "E(t) - E(0) = wall input - dissipation");
    vg_test_int((long long)vg_dsmc_n_particles(sim), (long long)n, "particle number conserved");
    vg_test_int(vg_dsmc_check(sim), VG_OK, "invariants after the run");

    /* Test 4. Steady state: mean wall power = mean dissipation. Their difference over the
     * window is (E(tb) - E(ta)) / (tb - ta), a bounded fluctuation of the total energy
     * (relative size ~ 1/sqrt(N) = 0.7%) divided by about 10 energy turnover times, so
     * 1% is several times the statistical error. */
    const double pw = (wb.energy - wa.energy) / (tb - ta), pd = (db - da) / (tb - ta);
    vg_test_rel(pw, pd, 0.01, "steady state: wall power %.6g = dissipation %.6g", pw, pd);

    /* Momentum balance: in a flowless steady state d P_xx / dx = 0, and P_xx at x = 0 is the
     * wall's momentum flux (docs/dsmc.md), so n T_x in every column equals it. Sampled
     * kinetic P_xx carries the DSMC nonlocal-collision error O(cell/lambda) (measured 0.7% at
     * cells of lambda/3, 0.35% at lambda/6, docs/validation-dsmc.md): tolerance 2%. */
    double *nn = malloc(mx * sizeof *nn), *tt = malloc(mx * sizeof *tt),
           *tx = malloc(mx * sizeof *tx);
    vg_fields f = {nn, tt, tx, NULL, NULL, NULL};
    vg_test_int(vg_sample_fields(smp, &f), VG_OK, "fields");
    const double nbar = (double)n / (cfg.lx * cfg.ly);
    const double pxx_wall = (wb.momentum - wa.momentum) / (tb - ta) / cfg.ly / nbar;
    double worst_p = 0;
    for (size_t b = 0; b < mx; ++b)
        worst_p = fmax(worst_p, fabs(nn[b] * tx[b] / pxx_wall - 1.0));
    vg_test(worst_p < 0.02,
            "P_xx = n T_x equals the wall momentum flux in every column "
            "(worst %.4f)",
            worst_p);

    /* Test 3. Bulk profiles against the NS reference state (refstate closed form). The bulk
     * is x in [L_x/2, L_x]: more than 3 wall-side mean free paths (lambda(0) = 1.7 lambda_bar
     * in NS, about 2 measured) from the driving wall, whose Knudsen layer depletes the
     * density by up to 30% near x = 0. That deficit raises n/n_bar in the bulk, and with
     * Kn = lambda/L_T of about 0.1-0.2 the Burnett-order corrections to NS are a few percent.
     * A long converged run (1e5 particles, 500 time units; unchanged to 0.3% with cells and
     * dt halved; docs/validation-dsmc.md) deviates in this region by at most 4.6% in
     * n/n_bar and 3.6% in T(x)/T(x_ref) with x_ref = L_x/2. Tolerances: 6% and 5%, the
     * systematic deviation plus about 3 sd of this short run's sampling noise (0.5% per
     * column of 0.5 lambda_bar, 80 time units, 19000 particles). */
    const double x_ref = 0.5 * cfg.lx;
    const size_t b_ref = (size_t)(x_ref / (cfg.lx / (double)mx));
    const double xc_ref = ((double)b_ref + 0.5) * cfg.lx / (double)mx;
    const double tr_ref = vg_ref_T_over_T0(xi_star, vg_ref_xi_of_x(xi_star, xc_ref / cfg.lx));
    double worst_n = 0, worst_t = 0;
    for (size_t b = b_ref; b < mx; ++b) {
        double xc = ((double)b + 0.5) * cfg.lx / (double)mx;
        double xi = vg_ref_xi_of_x(xi_star, xc / cfg.lx);
        worst_n = fmax(worst_n, fabs(nn[b] / vg_ref_n_over_nbar(xi_star, xi) - 1.0));
        worst_t = fmax(worst_t,
                       fabs((tt[b] / tt[b_ref]) / (vg_ref_T_over_T0(xi_star, xi) / tr_ref) - 1.0));
    }
    vg_test(worst_n < 0.06, "bulk n/n_bar matches refstate within 6%% (worst %.4f)", worst_n);
    vg_test(worst_t < 0.05, "bulk T(x)/T(x_ref) matches refstate within 5%% (worst %.4f)", worst_t);
    /* The Knudsen layer itself: density at the wall well below NS (physics, not error). */
    vg_test(nn[0] < vg_ref_n_over_nbar(xi_star, vg_ref_xi_of_x(xi_star, 0.5 / (double)mx)),
            "Knudsen layer: n at the driving wall below the NS value");
    free(nn);
    free(tt);
    free(tx);
    vg_sample_free(smp);
    vg_dsmc_free(sim);
    return vg_test_summary("test_dsmc_wall");
}
