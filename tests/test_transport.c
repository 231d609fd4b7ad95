/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Transport coefficients against the check tables of docs/theory.md, the exact elastic limit,
 * the near-elastic expansions of docs/theory.md and the d = 3 sanity values. */
#include <math.h>
#include <stdio.h>

#include "vg_test.h"
#include "vibrogas/transport.h"

/* docs/theory.md, full first Sonine: alpha, a2, zeta*, kappa*, mu*, kappa*-mu*, eta*, a, sqrt(a),
 * e. Values from the independent Python reference implementation quoted there. */
static const double full[][10] = {
    {0.50, 0.082902, 0.380829, 1.834161, 1.415196, 0.418965, 1.193084, 1.784770e-1, 0.422465,
     0.88512},
    {0.70, 0.002186, 0.255105, 1.277985, 0.627405, 0.650581, 1.094539, 7.699221e-2, 0.277475,
     0.86785},
    {0.80, -0.021939, 0.179260, 1.115333, 0.375199, 0.740133, 1.056993, 4.755565e-2, 0.218073,
     0.97064},
    {0.90, -0.026862, 0.094522, 1.020457, 0.175646, 0.844812, 1.025803, 2.196851e-2, 0.148218,
     1.25115},
    {0.925, -0.023841, 0.071865, 1.007759, 0.130722, 0.877037, 1.018884, 1.608896e-2, 0.126842,
     1.40828},
    {0.95, -0.018611, 0.048580, 0.999869, 0.086844, 0.913025, 1.012288, 1.044729e-2, 0.102212,
     1.67875},
    {0.97, -0.012598, 0.029480, 0.997246, 0.052135, 0.945111, 1.007233, 6.124596e-3, 0.078260,
     2.11811},
    {0.99, -0.004721, 0.009941, 0.998145, 0.017444, 0.980700, 1.002366, 1.990362e-3, 0.044613,
     3.58070},
};
/* docs/theory.md, a2 = 0: alpha, zeta*, kappa*, mu*, a, sqrt(a), e. */
static const double maxw[][7] = {
    {0.50, 0.375000, 1.523810, 1.108225, 1.771748e-1, 0.420921, 0.89559},
    {0.70, 0.255000, 1.271860, 0.622952, 7.715904e-2, 0.277775, 0.86915},
    {0.80, 0.180000, 1.169591, 0.406814, 4.633456e-2, 0.215255, 0.95416},
    {0.90, 0.095000, 1.079622, 0.200860, 2.122668e-2, 0.145694, 1.22365},
    {0.925, 0.072187, 1.058814, 0.150364, 1.560239e-2, 0.124910, 1.38062},
    {0.95, 0.048750, 1.038624, 0.100108, 1.019913e-2, 0.100991, 1.65290},
    {0.97, 0.029550, 1.022900, 0.060023, 6.025828e-3, 0.077626, 2.09600},
    {0.99, 0.009950, 1.007544, 0.020001, 1.978322e-3, 0.044478, 3.56669},
};

/* A table entry printed with 6 decimals (or 7 significant digits, or 5 decimals for e) is
 * matched when |x - x_table| <= half a unit of its last digit; tol_abs is that half unit. */
static void check_digits(double got, double want, double half_unit, const char *what, double alpha)
{
    vg_test_abs(got, want, half_unit * (1.0 + 1e-9), "%s(%g) = %.9g vs table %.9g", what, alpha,
                got, want);
}

static double half_unit_sig7(double x)
{
    /* 7 significant digits, as in a(alpha) = 1.784770e-1. */
    return 0.5 * pow(10.0, floor(log10(fabs(x))) - 6.0);
}

int main(void)
{
    gsl_set_error_handler_off();
    vg_transport t;

    /* Table 1.6, full Sonine, to the 6 decimals printed (half a unit of the 6th decimal). */
    for (size_t i = 0; i < sizeof full / sizeof full[0]; ++i) {
        const double *r = full[i];
        vg_test_int(vg_transport_eval(r[0], VG_SONINE_FULL, &t), VG_OK, "eval(%g) ok", r[0]);
        check_digits(t.a2, r[1], 5e-7, "a2", r[0]);
        check_digits(t.zeta_star, r[2], 5e-7, "zeta*", r[0]);
        check_digits(t.kappa_star, r[3], 5e-7, "kappa*", r[0]);
        check_digits(t.mu_star, r[4], 5e-7, "mu*", r[0]);
        check_digits(t.kappa_star - t.mu_star, r[5], 5e-7, "kappa*-mu*", r[0]);
        check_digits(t.eta_star, r[6], 5e-7, "eta*", r[0]);
        check_digits(t.a, r[7], half_unit_sig7(r[7]), "a", r[0]);
        check_digits(sqrt(t.a), r[8], 5e-7, "sqrt(a)", r[0]);
        check_digits(t.e, r[9], 5e-6, "e", r[0]);
        vg_test_rel(vg_transport_a2(r[0]), t.a2, 0.0, "vg_transport_a2(%g) = eval", r[0]);
        vg_test_rel(vg_transport_a(r[0], VG_SONINE_FULL), t.a, 0.0, "vg_transport_a(%g) = eval",
                    r[0]);
        /* e scales as sqrt(m) v_b (Eq. 2.20). */
        vg_test_rel(vg_transport_e(r[0], VG_SONINE_FULL, 2.3, 0.37), t.e * sqrt(2.3) * 0.37, 1e-15,
                    "e(%g; m = 2.3, v_b = 0.37) = sqrt(m) v_b e(1, 1)", r[0]);
    }
    /* Table 1.6, a2 = 0. */
    for (size_t i = 0; i < sizeof maxw / sizeof maxw[0]; ++i) {
        const double *r = maxw[i];
        vg_test_int(vg_transport_eval(r[0], VG_SONINE_MAXWELL, &t), VG_OK, "eval_M(%g) ok", r[0]);
        vg_test_abs(t.a2, 0.0, 0.0, "a2 = 0 in the Maxwellian variant at %g", r[0]);
        check_digits(t.zeta_star, r[1], 5e-7, "zeta*_M", r[0]);
        check_digits(t.kappa_star, r[2], 5e-7, "kappa*_M", r[0]);
        check_digits(t.mu_star, r[3], 5e-7, "mu*_M", r[0]);
        check_digits(t.a, r[4], half_unit_sig7(r[4]), "a_M", r[0]);
        check_digits(sqrt(t.a), r[5], 5e-7, "sqrt(a)_M", r[0]);
        check_digits(t.e, r[6], 5e-6, "e_M", r[0]);
        vg_test_rel(vg_transport_a(r[0], VG_SONINE_MAXWELL), t.a, 0.0, "a_M(%g) = eval", r[0]);
        /* Maxwellian closed forms: zeta* = (1 - alpha^2)/2 exactly (docs/theory.md with a2 = 0). */
        vg_test_rel(t.zeta_star, 0.5 * (1.0 - r[0] * r[0]), 1e-14, "zeta*_M(%g) closed form", r[0]);
    }

    /* Elastic limit alpha = 1 is exact (docs/theory.md item 1). */
    for (int s = 0; s < 2; ++s) {
        vg_test_int(vg_transport_eval(1.0, (vg_sonine)s, &t), VG_OK, "eval(1) ok");
        vg_test_abs(t.kappa_star, 1.0, 1e-15, "kappa*(1) = 1 (sonine %d)", s);
        vg_test_abs(t.mu_star, 0.0, 0.0, "mu*(1) = 0 (sonine %d)", s);
        vg_test_abs(t.zeta_star, 0.0, 0.0, "zeta*(1) = 0 (sonine %d)", s);
        vg_test_abs(t.eta_star, 1.0, 1e-15, "eta*(1) = 1 (sonine %d)", s);
        vg_test_abs(t.a2, 0.0, 0.0, "a2(1) = 0 (sonine %d)", s);
        vg_test_abs(t.a, 0.0, 0.0, "a(1) = 0 (sonine %d)", s);
        vg_test(isinf(t.e) && t.e > 0, "e(1) = +inf (sonine %d)", s);
    }

    /* Near-elastic expansions at eps = 1e-4, derived by hand from the d = 2 formulas of
     * docs/theory.md to first order in eps (alpha = 1 - eps):
     *   a2 = 16 eps (1 - 2 alpha^2)/(57 - 25 alpha + ...) = -eps/2,   zeta* = eps,
     *   nu_kappa* = (1 - eps/2)(1/2 + 15 eps/8 - eps/128) = 1/2 + 207 eps/128,
     *   kappa* = (1 - eps)/(1 - 49 eps/64) = 1 - 15 eps/64,
     *   mu* = (2 eps - eps/4)/1 = 7 eps/4.
     * docs/theory.md rounds these to 1 - eps/4 and 3 eps/2; the table there (mu*(0.99) = 0.017444,
     * kappa*(0.99) = 0.998145) follows 7/4 and 15/64, not 3/2 and 1/4. Each is checked with an
     * O(eps^2) remainder bound of 10 eps^2. */
    {
        const double eps = 1e-4, tol = 10.0 * eps * eps;
        vg_transport_eval(1.0 - eps, VG_SONINE_FULL, &t);
        vg_test_abs(t.a2, -eps / 2.0, tol, "a2(1-eps) = -eps/2 + O(eps^2)");
        vg_test_abs(t.zeta_star, eps, tol, "zeta*(1-eps) = eps + O(eps^2)");
        vg_test_abs(t.kappa_star, 1.0 - 15.0 * eps / 64.0, tol,
                    "kappa*(1-eps) = 1 - 15 eps/64 + O(eps^2)");
        vg_test_abs(t.mu_star, 1.75 * eps, tol, "mu*(1-eps) = 7 eps/4 + O(eps^2)");
        vg_test(t.kappa_star < 1.0, "kappa* < 1 for weak inelasticity with a2 (docs/theory.md)");
        /* Leading order a = pi eps/16 (Eq. 2.17 with kappa* - mu* = 1 + O(eps)). */
        vg_test_rel(t.a, VG_PI * eps / 16.0, 10.0 * eps, "a(1-eps) = pi eps/16 (1 + O(eps))");
        /* Without a2, kappa* ~ 1 + 3 eps/4 (docs/theory.md). */
        vg_transport_eval(1.0 - eps, VG_SONINE_MAXWELL, &t);
        vg_test_abs(t.kappa_star, 1.0 + 0.75 * eps, tol, "kappa*_M(1-eps) = 1 + 3eps/4");
    }
    /* a(0.99) = 1.990e-3 vs pi 0.01/16 = 1.963e-3 (docs/theory.md): the relative gap is O(eps),
     * here 1.4 %; require it below 3 eps and above 0.5 eps (it is a genuine first-order term). */
    {
        const double a99 = vg_transport_a(0.99, VG_SONINE_FULL), lo = VG_PI * 0.01 / 16.0;
        vg_test(fabs(a99 / lo - 1.0) < 3.0 * 0.01 && fabs(a99 / lo - 1.0) > 0.5 * 0.01,
                "a(0.99)/(pi eps/16) - 1 = %.4g is O(eps)", a99 / lo - 1.0);
    }

    /* kappa* - mu* > 0, so a(alpha) > 0 and the reference state exists, only above a threshold
     * alpha_c: docs/theory.md says "for all alpha in (0, 1]", which these formulas do not give.
     * With a2 = 0 the threshold is exact: kappa* - mu* = kappa* (2 nu_kappa* - 5 zeta*)/(2
     * nu_kappa*
     * - 3 zeta*) and 2 nu_kappa* - 5 zeta* = (1 + alpha)(1/2 - 5(1 - alpha)/8) vanishes at
     * alpha = 1/5. With the full a2 it is alpha_c = 0.31857 (found here by bisection). */
    {
        int ok = 1;
        double worst = 0.0;
        for (int i = 35000; i <= 100000; ++i) {
            const double alpha = i / 100000.0;
            vg_transport_eval(alpha, VG_SONINE_FULL, &t);
            if (!(t.kappa_star - t.mu_star > 0.0) || !(t.a > 0.0 || alpha == 1.0) ||
                !isfinite(t.eta_star) || !(t.eta_star > 0.0))
                ok = 0, worst = alpha;
        }
        vg_test(ok, "full: kappa* - mu* > 0 on a 1e-5 grid of [0.35, 1] (first bad: %g)", worst);
        ok = 1;
        for (int i = 20001; i <= 100000; ++i) {
            const double alpha = i / 100000.0;
            vg_transport_eval(alpha, VG_SONINE_MAXWELL, &t);
            if (!(t.kappa_star - t.mu_star > 0.0)) ok = 0, worst = alpha;
        }
        vg_test(ok, "a2 = 0: kappa* - mu* > 0 on (0.2, 1] (first bad: %g)", worst);
        vg_transport_eval(0.2, VG_SONINE_MAXWELL, &t);
        vg_test_abs(t.kappa_star - t.mu_star, 0.0, 1e-14,
                    "a2 = 0: kappa* - mu* = 0 at alpha = 1/5");
        vg_transport_eval(0.19, VG_SONINE_MAXWELL, &t);
        vg_test(t.kappa_star - t.mu_star < 0.0 && t.a < 0.0, "a2 = 0: a < 0 below alpha = 1/5");
        /* Bisection for the full-Sonine threshold. */
        double lo = 0.2, hi = 0.5;
        for (int it = 0; it < 60; ++it) {
            const double mid = 0.5 * (lo + hi);
            vg_transport_eval(mid, VG_SONINE_FULL, &t);
            if (t.kappa_star - t.mu_star > 0.0)
                hi = mid;
            else
                lo = mid;
        }
        printf("full Sonine: kappa* - mu* changes sign at alpha_c = %.10f\n", hi);
        vg_test(hi > 0.31 && hi < 0.33, "full: threshold alpha_c = %.6f lies in (0.31, 0.33)", hi);
    }

    /* d = 3 sanity values at alpha = 0.9 (docs/theory.md; BDKS structure), to 6 decimals. */
    vg_test_int(vg_transport_eval_dim(0.9, 3, VG_SONINE_FULL, &t), VG_OK, "eval_dim(0.9, 3) ok");
    check_digits(t.a2, -0.014560, 5e-7, "a2_3d", 0.9);
    check_digits(t.zeta_star, 0.078951, 5e-7, "zeta*_3d", 0.9);
    check_digits(t.kappa_star, 1.068491, 5e-7, "kappa*_3d", 0.9);
    check_digits(t.mu_star, 0.123217, 5e-7, "mu*_3d", 0.9);
    check_digits(t.eta_star, 1.043320, 5e-7, "eta*_3d", 0.9);
    vg_test(isnan(t.a) && isnan(t.e), "a, e are NaN for d = 3");
    /* d = 3 elastic limit and the van Noije-Ernst a2 in 3D, 16(1-a)(1-2a^2)/(81-17a+30a^2(1-a)). */
    vg_transport_eval_dim(1.0, 3, VG_SONINE_FULL, &t);
    vg_test(t.kappa_star == 1.0 && t.eta_star == 1.0 && t.mu_star == 0.0, "d = 3 elastic limit");
    vg_transport_eval_dim(0.83, 3, VG_SONINE_FULL, &t);
    vg_test_rel(t.a2,
                16 * 0.17 * (1 - 2 * 0.83 * 0.83) / (81 - 17 * 0.83 + 30 * 0.83 * 0.83 * 0.17),
                1e-14, "d = 3 a2(0.83) = van Noije-Ernst closed form");

    /* Invalid input. */
    const double bad[] = {0.0, -0.5, 1.0 + 1e-12, 1.5, NAN, INFINITY};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
        vg_transport u = {.alpha = 42.0};
        vg_test_int(vg_transport_eval(bad[i], VG_SONINE_FULL, &u), VG_EINVAL, "alpha = %g rejected",
                    bad[i]);
        vg_test(u.alpha == 42.0, "output untouched on failure (alpha = %g)", bad[i]);
        vg_test(isnan(vg_transport_a2(bad[i])), "a2(%g) is NaN", bad[i]);
        vg_test(isnan(vg_transport_a(bad[i], VG_SONINE_FULL)), "a(%g) is NaN", bad[i]);
        vg_test(isnan(vg_transport_e(bad[i], VG_SONINE_FULL, 1, 1)), "e(%g) is NaN", bad[i]);
    }
    vg_test_int(vg_transport_eval(0.9, (vg_sonine)7, &t), VG_EINVAL, "unknown sonine rejected");
    vg_test_int(vg_transport_eval_dim(0.9, 4, VG_SONINE_FULL, &t), VG_EINVAL, "d = 4 rejected");
    vg_test_int(vg_transport_eval(0.9, VG_SONINE_FULL, NULL), VG_EINVAL, "NULL out rejected");
    vg_test(isnan(vg_transport_e(0.9, VG_SONINE_FULL, 0.0, 1.0)), "e with m = 0 is NaN");
    vg_test(isnan(vg_transport_e(0.9, VG_SONINE_FULL, 1.0, -1.0)), "e with v_b < 0 is NaN");
    return vg_test_summary("test_transport");
}
