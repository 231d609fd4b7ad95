/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The Enskog (dense-gas) coefficients and the dense driven 1D state (docs/theory.md "Dense gas"):
 * against the dilute coefficients, Enskog's elastic results for disks and spheres, Garzo and
 * Dufty's 3D expressions written out separately below, the closed-form dilute reference state,
 * and the particle-number and energy balances of the dense state. */
#include <math.h>
#include <stdlib.h>

#include "vg_test.h"
#include "vibrogas/refstate.h"
#include "vibrogas/transport.h"

/* Garzo and Dufty, PRE 59, 5895 (1999), d = 3, in their variables (c = 2 a2, Carnahan-Starling
 * chi), written out in their 3D form (as MFiX's gt_pde_gd evaluates them): p*, zeta*, kappa*
 * and, with c = 0, mu* (the a2 term of that mu_k differs by a factor 2 from the dilute limit of
 * Brey et al. that docs/theory.md uses; see there). */
static void gd99(double a, double phi, double c, double *p, double *zeta, double *kappa, double *mu)
{
    const double chi = (1 - phi / 2) / pow(1 - phi, 3);
    const double dchi = (2.5 - phi) / pow(1 - phi, 4);
    *p = 1 + 2 * (1 + a) * phi * chi;
    const double z0 = 5.0 / 12 * chi * (1 - a * a) * (1 + 3 * c / 32);
    const double nk = chi / 3 * (1 + a) * (1 + 33.0 / 16 * (1 - a) + (19 - 3 * a) / 1024 * c);
    const double kk = 2.0 / 3 *
                      (1 + 0.5 * (1 + *p) * c +
                       0.6 * phi * chi * (1 + a) * (1 + a) *
                           (2 * a - 1 + (0.5 * (1 + a) - 5 / (3 * (1 + a))) * c)) /
                      (nk - 2 * z0);
    *kappa = kk * (1 + 1.2 * phi * chi * (1 + a)) +
             256.0 / 25 * phi * phi / VG_PI * chi * (1 + a) * (1 + 7.0 / 32 * c);
    const double dl = phi * dchi / chi;
    const double mk =
        2 * ((1 + dl) * z0 * kk - 0.8 * phi * chi * (1 + 0.5 * dl) * (1 + a) * (a * (1 - a))) /
        (2 * nk - 3 * z0);
    *mu = mk * (1 + 1.2 * phi * chi * (1 + a));
    *zeta = z0;
}

int main(void)
{
    gsl_set_error_handler_off();
    vg_enskog e;
    vg_transport t;

    /* 1. nu = 0 is the dilute gas of vg_transport_eval_dim, d = 2 and 3. */
    const double alphas[] = {0.5, 0.8, 0.925, 0.99};
    for (int d = 2; d <= 3; ++d)
        for (size_t i = 0; i < 4; ++i) {
            vg_test_int(vg_transport_enskog(alphas[i], 0.0, d, VG_SONINE_FULL, &e), VG_OK,
                        "enskog nu = 0");
            vg_transport_eval_dim(alphas[i], d, VG_SONINE_FULL, &t);
            vg_test_rel(e.zeta_star, t.zeta_star, 1e-14, "d %d alpha %g: zeta* dilute", d,
                        alphas[i]);
            vg_test_rel(e.kappa_star, t.kappa_star, 1e-14, "d %d alpha %g: kappa* dilute", d,
                        alphas[i]);
            vg_test_rel(e.mu_star, t.mu_star, 1e-14, "d %d alpha %g: mu* dilute", d, alphas[i]);
            vg_test(e.p_star == 1.0 && e.z == 1.0 && e.chi == 1.0, "d %d: p* = z = chi = 1", d);
        }

    /* 2. Elastic disks: Enskog's kappa/kappa0 = 1/chi + 3 nu + (9/4 + 4/pi) chi nu^2 (Gass 1971;
     * Garcia-Rojo, Luding and Brey, PRE 74, 061305 (2006)), p* = 1 + 2 nu chi (Henderson's
     * equation of state), mu = zeta = 0. */
    const double nus[] = {0.05, 0.2, 0.4, 0.6, 0.75};
    for (size_t i = 0; i < 5; ++i) {
        const double nu = nus[i];
        vg_transport_enskog(1.0, nu, 2, VG_SONINE_FULL, &e);
        const double chi = vg_transport_chi(nu, NULL);
        vg_test_rel(e.kappa_star, 1 / chi + 3 * nu + (2.25 + 4 / VG_PI) * chi * nu * nu, 1e-13,
                    "elastic disks nu %g: Enskog kappa", nu);
        vg_test_rel(e.p_star, 1 + 2 * nu * chi, 1e-14, "elastic disks nu %g: p*", nu);
        vg_test_abs(e.mu_star, 0.0, 1e-15, "elastic disks nu %g: mu = 0", nu);
        vg_test_abs(e.zeta_star, 0.0, 0.0, "elastic disks nu %g: zeta = 0", nu);
        /* z = d ln(n p*)/d ln n, against a central difference of p*. */
        vg_enskog lo, hi;
        const double h = 1e-6 * nu;
        vg_transport_enskog(1.0, nu - h, 2, VG_SONINE_FULL, &lo);
        vg_transport_enskog(1.0, nu + h, 2, VG_SONINE_FULL, &hi);
        const double zfd = ((nu + h) * hi.p_star - (nu - h) * lo.p_star) / (2 * h) / e.p_star;
        vg_test_rel(e.z, zfd, 1e-8, "nu %g: z against a difference quotient of p*", nu);
    }
    /* Henderson's chi below the freezing point. */
    vg_test_rel(vg_transport_chi(0.3, NULL), (1 - 0.3 * 7 / 16) / (0.7 * 0.7), 1e-15,
                "Henderson chi(0.3)");
    {
        double dchi;
        vg_transport_chi(0.72, &dchi);
        const double fd =
            (vg_transport_chi(0.72 + 1e-7, NULL) - vg_transport_chi(0.72 - 1e-7, NULL)) / 2e-7;
        vg_test_rel(dchi, fd, 1e-6, "chi' on Torquato's branch");
    }

    /* 3. Elastic spheres: Enskog's kappa/kappa0 = 1/chi + (6/5) b rho + (9/25 + 32/(25 pi))
     * (b rho)^2 chi with b rho = 4 phi (Chapman and Cowling 16.52, first Sonine approximation). */
    {
        const double phi = 0.2, br = 4 * phi;
        vg_transport_enskog(1.0, phi, 3, VG_SONINE_FULL, &e);
        const double chi = (1 - phi / 2) / pow(1 - phi, 3);
        vg_test_rel(e.kappa_star,
                    1 / chi + 1.2 * br + (9.0 / 25 + 32 / (25 * VG_PI)) * br * br * chi, 1e-13,
                    "elastic spheres: Enskog kappa");
        vg_test_rel(e.p_star, 1 + br * chi, 1e-14, "elastic spheres: Carnahan-Starling p*");
    }

    /* 4. Inelastic spheres: Garzo-Dufty's 3D expressions. */
    const double cases[][2] = {{0.8, 0.1}, {0.6, 0.3}, {0.95, 0.45}};
    for (size_t i = 0; i < 3; ++i) {
        const double a = cases[i][0], phi = cases[i][1];
        double p, z, k, m;
        vg_transport_enskog(a, phi, 3, VG_SONINE_FULL, &e);
        gd99(a, phi, 2 * e.a2, &p, &z, &k, &m);
        vg_test_rel(e.p_star, p, 1e-14, "GD99 alpha %g phi %g: p*", a, phi);
        vg_test_rel(e.zeta_star, z, 1e-14, "GD99 alpha %g phi %g: zeta*", a, phi);
        vg_test_rel(e.kappa_star, k, 1e-13, "GD99 alpha %g phi %g: kappa*", a, phi);
        vg_transport_enskog(a, phi, 3, VG_SONINE_MAXWELL, &e);
        gd99(a, phi, 0.0, &p, &z, &k, &m);
        vg_test_rel(e.mu_star, m, 1e-13, "GD99 alpha %g phi %g, c = 0: mu*", a, phi);
    }

    /* 5. The dense 1D state at nu = 0 is the closed form (Eqs. 2.14, 2.19, 2.20). */
    enum { M = 2001 };
    double *T = malloc(M * sizeof *T), *n = malloc(M * sizeof *n);
    vg_dense1d s;
    {
        vg_dense1d_params p = {0.925, 3.6518932, 0.0, VG_SONINE_FULL};
        vg_test_int(vg_dense1d_solve(&p, M, T, n, &s), VG_OK, "dilute dense1d solves");
        const double xs = sqrt(vg_transport_a(0.925, VG_SONINE_FULL)) * p.lx;
        const double e0 = vg_transport_e(0.925, VG_SONINE_FULL, 1, 1), t0 = pow(e0 / tanh(xs), 2);
        for (size_t i = 0; i < M; i += 250) {
            const double xi = vg_ref_xi_of_x(xs, (double)i / (M - 1));
            vg_test_rel(T[i], t0 * vg_ref_T_over_T0(xs, xi), 1e-9, "dilute T at x/L = %g",
                        (double)i / (M - 1));
            vg_test_rel(n[i], vg_ref_n_over_nbar(xs, xi), 1e-9, "dilute n at x/L = %g",
                        (double)i / (M - 1));
        }
        vg_test_rel(s.p, n[M - 1] * T[M - 1], 1e-12, "dilute p = n T");
    }

    /* 6. Dense states: the particle number and the global energy balance p v_b = int zeta n T dx
     * by Simpson's rule over the profile (the shooting fixes them at the wall only). */
    const double dn[][3] = {
        {0.925, 3.6518932, 0.0533715}, {0.99, 23.8135316, 0.105}, {0.9, 6.0, 0.3}};
    for (size_t c = 0; c < 3; ++c) {
        vg_dense1d_params p = {dn[c][0], dn[c][1], dn[c][2], VG_SONINE_FULL};
        vg_test_int(vg_dense1d_solve(&p, M, T, n, &s), VG_OK, "dense1d alpha %g nu %g solves",
                    p.alpha, p.nu);
        double mass = 0.0, diss = 0.0, hx = p.lx / (M - 1), dev = 0.0;
        for (size_t i = 0; i < M; ++i) {
            const double w = (i == 0 || i == M - 1) ? 1.0 : (i % 2 ? 4.0 : 2.0);
            vg_transport_enskog(p.alpha, p.nu * n[i], 2, VG_SONINE_FULL, &e);
            /* zeta n T / n_bar = zeta* (n T)^2 / (n_bar eta0), eta0 = sqrt 2 n_bar sqrt(T/pi). */
            const double nt = n[i] * T[i];
            mass += w * n[i];
            diss += w * e.zeta_star * nt * nt / (sqrt(2.0) * sqrt(T[i] / VG_PI));
            dev = fmax(dev, fabs(nt * e.p_star / s.p - 1.0));
        }
        vg_test_rel(mass * hx / 3, p.lx, 1e-9, "alpha %g nu %g: int n dx = N/L_y", p.alpha, p.nu);
        vg_test_rel(diss * hx / 3, s.p, 1e-8, "alpha %g nu %g: p v_b = int zeta n T dx", p.alpha,
                    p.nu);
        vg_test(dev < 1e-10, "alpha %g nu %g: n T p* = p everywhere (%.2g)", p.alpha, p.nu, dev);
        vg_test_rel(s.t0, T[0], 1e-12, "t0 is the profile's first value");
        vg_test_rel(s.nu_max, p.nu * n[M - 1], 1e-10, "nu_max at x = L_x");
        vg_test(T[0] > T[M - 1] && n[0] < n[M - 1], "hot and dilute at the vibrating wall");
    }
    /* At the same box the dense gas is hotter than the dilute one and its pressure larger. */
    {
        vg_dense1d_params p0 = {0.925, 3.6518932, 0.0, VG_SONINE_FULL}, p1 = p0;
        p1.nu = 0.0533715;
        vg_dense1d s0, s1;
        vg_dense1d_solve(&p0, 0, NULL, NULL, &s0);
        vg_dense1d_solve(&p1, 0, NULL, NULL, &s1);
        vg_test(s1.t0 > s0.t0 && s1.p > 1.1 * s0.p, "dense: T(0) %g > %g, p %g > 1.1 x %g", s1.t0,
                s0.t0, s1.p, s0.p);
    }

    /* 7. Bad input. */
    vg_test_int(vg_transport_enskog(0.9, 0.8, 2, VG_SONINE_FULL, &e), VG_EINVAL, "nu = 0.8");
    vg_test_int(vg_transport_enskog(0.9, -0.1, 2, VG_SONINE_FULL, &e), VG_EINVAL, "nu < 0");
    vg_test_int(vg_transport_enskog(0.9, 0.5, 3, VG_SONINE_FULL, &e), VG_EINVAL, "phi = 0.5, d 3");
    vg_test_int(vg_transport_enskog(1.2, 0.1, 2, VG_SONINE_FULL, &e), VG_EINVAL, "alpha 1.2");
    vg_test_int(vg_transport_enskog(0.9, NAN, 2, VG_SONINE_FULL, &e), VG_EINVAL, "nu NaN");
    {
        vg_dense1d_params p = {1.0, 3.0, 0.1, VG_SONINE_FULL};
        vg_test_int(vg_dense1d_solve(&p, 0, NULL, NULL, &s), VG_EINVAL, "dense1d alpha = 1");
        p.alpha = 0.9;
        p.nu = 0.85;
        vg_test_int(vg_dense1d_solve(&p, 0, NULL, NULL, &s), VG_EINVAL, "dense1d nu = 0.85");
        p.nu = 0.1;
        p.lx = -1;
        vg_test_int(vg_dense1d_solve(&p, 0, NULL, NULL, &s), VG_EINVAL, "dense1d L_x < 0");
        /* A box whose dense end would pass nu = 0.8: no state. */
        p.lx = 60.0;
        p.nu = 0.6;
        p.alpha = 0.7;
        vg_test_int(vg_dense1d_solve(&p, 0, NULL, NULL, &s), VG_ENOCONV,
                    "dense1d: no state past nu = 0.8");
    }
    free(T);
    free(n);
    return vg_test_summary("test_enskog");
}
