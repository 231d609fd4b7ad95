/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The Enskog option of the DSMC engine (docs/dsmc.md "Excluded volume"): chi against
 * Henderson's closed form and Torquato's continuation; in an elastic periodic gas the
 * collision rate (chi times the Boltzmann rate, 2 sigma n sqrt(pi T/m)) and the collisional
 * pressure (the Henderson equation of state p/(nT) = 1 + 2 nu chi) at nu = 0.1 and 0.3; the
 * cooling rate of the homogeneous cooling state (chi times Boltzmann's); the dilute limit;
 * energy conservation; one thread whatever is asked; exact restarts; bad input. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vg_test.h"
#include "vibrogas/dsmc.h"

static double henderson(double nu)
{
    return (1.0 - 7.0 * nu / 16.0) / ((1.0 - nu) * (1.0 - nu));
}

static vg_dsmc *periodic_gas(double nu, double l, double alpha, uint64_t seed, int threads)
{
    vg_dsmc_config c = vg_dsmc_config_default();
    c.wall.kind = VG_WALL_PERIODIC;
    c.alpha = alpha;
    c.lx = c.ly = l;
    c.enskog_nu = nu;
    c.seed = seed;
    c.n_threads = threads;
    vg_dsmc *s = NULL;
    if (vg_dsmc_new(&c, &s) != VG_OK) fprintf(stderr, "%s\n", vg_errmsg());
    return s;
}

/* Elastic gas: collisions per particle and unit time over the Enskog rate, and p_c over
 * Henderson's, over a run of length t (the temperature stays at its initial value). */
static void eos(double nu, double l, double t, double *rate, double *pc)
{
    vg_dsmc *s = periodic_gas(nu, l, 1.0, 11, 0);
    *rate = *pc = NAN;
    if (!s) return;
    const double n = (double)vg_dsmc_n_particles(s), T = vg_dsmc_kinetic_energy(s) / n;
    if (vg_dsmc_run_until(s, t) == VG_OK) {
        const vg_dsmc_stats st = vg_dsmc_stats_get(s);
        const double tt = vg_dsmc_time(s);
        *rate = 2.0 * (double)st.collisions / n / tt /
                (henderson(nu) * sqrt(VG_PI * T / 2.0)); /* lambda_bar = 1: 2 sigma n = 1/sqrt 2 */
        *pc = st.virial / (2.0 * tt * n) / T / (2.0 * nu * henderson(nu));
        vg_test_rel(vg_dsmc_kinetic_energy(s) / n, T, 1e-12, "nu = %g: elastic, T conserved", nu);
    }
    vg_dsmc_free(s);
}

int main(void)
{
    /* chi: Henderson below freezing, Torquato's continuation above, capped at 0.8. */
    vg_test_rel(vg_dsmc_chi(0.1), 0.95625 / 0.81, 1e-15, "chi(0.1) = Henderson 1.18056");
    vg_test_rel(vg_dsmc_chi(0.3), 0.86875 / 0.49, 1e-15, "chi(0.3) = Henderson 1.77296");
    vg_test_rel(vg_dsmc_chi(0.69 + 1e-9), vg_dsmc_chi(0.69 - 1e-9), 1e-6, "chi continuous at 0.69");
    vg_test_rel(vg_dsmc_chi(0.8), henderson(0.69) * 0.13 / 0.02, 1e-12, "chi(0.8) = chi_f 6.5");
    vg_test(vg_dsmc_chi(0.95) == vg_dsmc_chi(0.8), "chi capped at nu = 0.8");
    vg_test(vg_dsmc_chi(0.0) == 1.0 && vg_dsmc_chi(-1.0) == 1.0, "chi(0) = 1");

    /* Elastic periodic gas at nu = 0.1 and 0.3: rate and equation of state. */
    double rate, pc;
    eos(0.1, 8.0, 10.0, &rate, &pc);
    vg_test_rel(rate, 1.0, 0.02, "nu = 0.1: collision rate = chi x Boltzmann (%.4f)", rate);
    vg_test_rel(pc, 1.0, 0.02, "nu = 0.1: p_c = 2 nu chi n T, Henderson (%.4f)", pc);
    eos(0.3, 6.0, 5.0, &rate, &pc);
    vg_test_rel(rate, 1.0, 0.02, "nu = 0.3: collision rate = chi x Boltzmann (%.4f)", rate);
    vg_test_rel(pc, 1.0, 0.02, "nu = 0.3: p_c = 2 nu chi n T, Henderson (%.4f)", pc);
    eos(0.001, 8.0, 10.0, &rate, &pc);
    vg_test_rel(rate, 1.0, 0.02, "nu = 0.001: the Boltzmann rate (%.4f)", rate);

    /* A periodic box narrower than the contact window (12 cells across, a window of 13): the
     * window is the whole row, and the rate is still chi times Boltzmann's. */
    {
        vg_dsmc_config c = vg_dsmc_config_default();
        c.wall.kind = VG_WALL_PERIODIC;
        c.alpha = 1.0;
        c.lx = 6.0;
        c.ly = 2.2;
        c.enskog_nu = 0.3;
        c.seed = 17;
        vg_dsmc *s = NULL;
        int ok = vg_dsmc_new(&c, &s) == VG_OK;
        const double n = ok ? (double)vg_dsmc_n_particles(s) : 1.0;
        const double T = ok ? vg_dsmc_kinetic_energy(s) / n : 1.0;
        ok = ok && vg_dsmc_info_get(s).n_cy == 12 && vg_dsmc_run_until(s, 10.0) == VG_OK;
        vg_test(ok, "narrow periodic box: 12 cells across, runs");
        if (ok) {
            const double r = 2.0 * (double)vg_dsmc_collisions(s) / n / vg_dsmc_time(s) /
                             (henderson(0.3) * sqrt(VG_PI * T / 2.0));
            vg_test_rel(r, 1.0, 0.02, "narrow periodic box: collision rate (%.4f)", r);
        }
        vg_dsmc_free(s);
    }

    /* Homogeneous cooling at alpha = 0.9: Haff's law T = T0 / (1 + zeta0 t / 2)^2 gives zeta0
     * from T(1); the Enskog gas's over the Boltzmann gas's (the same T0) is chi(0.1). One run
     * gives it to about 1.5 % (seed to seed); the mean of four pairs to about 0.8 %. */
    {
        double sum = 0.0;
        int ok = 1;
        for (uint64_t seed = 5; seed < 9; ++seed) {
            vg_dsmc *e = periodic_gas(0.1, 12.0, 0.9, seed, 0);
            vg_dsmc *b = periodic_gas(0.0, 12.0, 0.9, seed, 0);
            double z[2] = {NAN, NAN};
            vg_dsmc *g[2] = {e, b};
            for (int k = 0; k < 2; ++k) {
                if (!g[k]) continue;
                const double t0 = vg_dsmc_kinetic_energy(g[k]);
                if (vg_dsmc_run_until(g[k], 1.0) == VG_OK)
                    z[k] =
                        2.0 * (sqrt(t0 / vg_dsmc_kinetic_energy(g[k])) - 1.0) / vg_dsmc_time(g[k]);
            }
            ok = ok && isfinite(z[0]) && isfinite(z[1]);
            sum += z[0] / z[1];
            vg_dsmc_free(e);
            vg_dsmc_free(b);
        }
        vg_test(ok, "HCS: eight runs");
        vg_test_rel(sum / 4.0, henderson(0.1), 0.03,
                    "HCS: cooling rate chi(0.1) x Boltzmann, mean of 4 (%.4f)", sum / 4.0);
    }

    /* One thread whatever is asked; the same bytes; exact restart in the middle. */
    {
        vg_dsmc *a = periodic_gas(0.2, 5.0, 0.9, 9, 1), *b = periodic_gas(0.2, 5.0, 0.9, 9, 2);
        vg_test(a && b && vg_dsmc_info_get(b).n_threads == 1, "enskog: one thread");
        const char *dir = vg_test_tmpdir("dsmc_enskog");
        char path[1024];
        snprintf(path, sizeof path, "%s/half.vgck", dir);
        vg_dsmc *c = NULL;
        int ok = a && b && vg_dsmc_advance(a, 40) == VG_OK && vg_dsmc_advance(b, 20) == VG_OK &&
                 vg_dsmc_save(b, path) == VG_OK && vg_dsmc_load(path, &c) == VG_OK &&
                 vg_dsmc_advance(c, 20) == VG_OK;
        vg_test(ok, "enskog: save, load, continue");
        if (ok) {
            const size_t n = vg_dsmc_n_particles(a);
            const double *ax, *avx, *cx, *cvx;
            vg_dsmc_particles(a, &ax, NULL, &avx, NULL);
            vg_dsmc_particles(c, &cx, NULL, &cvx, NULL);
            vg_test(vg_dsmc_n_particles(c) == n && !memcmp(ax, cx, n * sizeof *ax) &&
                        !memcmp(avx, cvx, n * sizeof *avx),
                    "enskog: restart in the middle gives the same bytes");
            vg_test(vg_dsmc_stats_get(a).virial == vg_dsmc_stats_get(c).virial &&
                        vg_dsmc_stats_get(a).collisions == vg_dsmc_stats_get(c).collisions,
                    "enskog: virial and counters continue");
        }
        vg_dsmc_free(a);
        vg_dsmc_free(b);
        vg_dsmc_free(c);
    }

    /* A closed box (thermal wall at x = 0, T_w = 1, specular elsewhere), elastic, nu = 0.2:
     * in equilibrium the wall's pressure, which is kinetic only (points reach the wall, and a
     * particle next to it has no partner beyond it), equals the bulk's kinetic plus collisional
     * pressure of the virial theorem, p A = E_kin + virial / (2 t): momentum balance across the
     * contact distance. */
    {
        vg_dsmc_config c = vg_dsmc_config_default();
        c.wall.kind = VG_WALL_THERMAL;
        c.alpha = 1.0;
        c.lx = c.ly = 6.0;
        c.enskog_nu = 0.2;
        c.seed = 13;
        vg_dsmc *s = NULL;
        int ok = vg_dsmc_new(&c, &s) == VG_OK && vg_dsmc_run_until(s, 10.0) == VG_OK;
        const double m0 = ok ? vg_dsmc_wall_ledger(s).momentum : 0.0;
        const double v0 = ok ? vg_dsmc_stats_get(s).virial : 0.0, t0 = ok ? vg_dsmc_time(s) : 0.0;
        double ek = 0.0;
        for (int k = 1; ok && k <= 30; ++k) {
            ok = vg_dsmc_run_until(s, 10.0 + k) == VG_OK;
            ek += ok ? vg_dsmc_kinetic_energy(s) / 30.0 : 0.0;
        }
        vg_test(ok, "closed Enskog box runs");
        if (ok) {
            const double dt = vg_dsmc_time(s) - t0;
            const double pw = (vg_dsmc_wall_ledger(s).momentum - m0) / (c.ly * dt);
            const double pb =
                (ek + (vg_dsmc_stats_get(s).virial - v0) / (2.0 * dt)) / (c.lx * c.ly);
            vg_test_rel(pw, pb, 0.015, "closed box: wall pressure = virial pressure (%.4f, %.4f)",
                        pw, pb);
            vg_test(pb > 1.3 * ek / (c.lx * c.ly), "closed box: the collisional part is a third");
        }
        vg_dsmc_free(s);
    }

    /* The driven box: the wall's energy goes into the gas and the collisions (balance). */
    {
        vg_dsmc_config c = vg_dsmc_config_default();
        c.alpha = 0.925;
        c.lx = 3.6;
        c.ly = 7.2;
        c.enskog_nu = 0.01;
        c.seed = 3;
        vg_dsmc *s = NULL;
        int ok = vg_dsmc_new(&c, &s) == VG_OK;
        const double k0 = ok ? vg_dsmc_kinetic_energy(s) : 0.0;
        ok = ok && vg_dsmc_run_until(s, 50.0) == VG_OK;
        if (ok) {
            const double res = vg_dsmc_kinetic_energy(s) - k0 -
                               (vg_dsmc_wall_ledger(s).energy - vg_dsmc_dissipated(s));
            vg_test(fabs(res) < 1e-9 * vg_dsmc_wall_ledger(s).energy,
                    "driven box: energy balance closes (%.2e)", res);
            vg_test(vg_dsmc_info_get(s).sigma > 0.035 && vg_dsmc_info_get(s).sigma < 0.037,
                    "sigma = 8 sqrt 2 nu / pi lambda_bar");
        }
        vg_test(ok, "driven box runs");
        vg_dsmc_free(s);
    }

    /* Bad input. */
    vg_dsmc_config c = vg_dsmc_config_default();
    vg_dsmc *s = NULL;
    c.enskog_nu = 0.7;
    vg_test(vg_dsmc_new(&c, &s) == VG_EINVAL && !s, "enskog_nu = 0.7 refused");
    c.enskog_nu = -0.1;
    vg_test(vg_dsmc_new(&c, &s) == VG_EINVAL && !s, "enskog_nu < 0 refused");
    c.enskog_nu = 0.5; /* sigma = 1.8 lambda_bar */
    c.ly = 3.0;
    vg_test(vg_dsmc_new(&c, &s) == VG_EINVAL && !s, "a box narrower than two diameters refused");
    c.ly = 5.0;
    c.enskog_nu = 0.1;
    c.subcells = 1;
    vg_test(vg_dsmc_new(&c, &s) == VG_EINVAL && !s, "enskog with subcells refused");
    return vg_test_summary("test_dsmc_enskog");
}
