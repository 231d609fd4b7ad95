/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Marginal stability: closed forms, the docs/stability.md, landmarks, two exact methods, mode
 * shape. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_roots.h>

#include "vg_test.h"
#include "vibrogas/stability.h"

#define VIB VG_STABILITY_VIBRATING
#define THE VG_STABILITY_THERMAL
#define WKB VG_STABILITY_WKB
#define EXA VG_STABILITY_EXACT
#define CHE VG_STABILITY_CHEBYSHEV

static vg_stability_point pt(vg_stability_wall w, vg_stability_method m, double xs)
{
    vg_stability_point p;
    memset(&p, 0, sizeof p);
    vg_status st = vg_stability_point_eval(w, m, xs, &p);
    if (st != VG_OK) vg_test(0, "point (%d, %d, %g) failed: %s", (int)w, (int)m, xs, vg_errmsg());
    return p;
}

/* Tolerance = half a unit in the last printed digit of a table entry. */
static double half_ulp(const char *s)
{
    const char *dot = strchr(s, '.');
    int dec = dot ? (int)strlen(dot + 1) : 0;
    return 0.5 * pow(10.0, -dec);
}

static void check_entry(vg_stability_wall w, vg_stability_method m, double xs, const char *want,
                        const char *label)
{
    vg_stability_point p = pt(w, m, xs);
    if (!strcmp(want, "-")) {
        vg_test(p.kase == VG_STABILITY_NONE && isnan(p.delta_c), "%s xi* = %g: no instability",
                label, xs);
        return;
    }
    double v = atof(want);
    vg_test_abs(p.delta_c, v, half_ulp(want) * (1.0 + 1e-9), "%s xi* = %g: Delta_c = %s", label, xs,
                want);
}

/* docs/stability.md [CHECK]: computed there independently (Python); "-" = no instability. */
static void table_47(void)
{
    static const struct {
        double xs;
        const char *wv, *wt, *ev, *et;
    } T[] = {
        {0.02, "81.34", "-", "157.08", "-"},
        {0.05, "32.59", "-", "62.83", "-"},
        {0.10, "16.39", "-", "31.42", "-"},
        {0.20, "8.396", "-", "15.71", "-"},
        {0.25, "6.836", "-", "12.56", "-"},
        {0.281, "6.160", "-", "11.18", "-"},
        {0.30, "5.819", "-", "10.47", "-"},
        {0.35, "5.110", "-", "8.970", "-"},
        {0.40, "4.594", "-", "7.845", "-"},
        {0.45, "4.203", "-", "6.968", "-"},
        {0.457, "4.156", "-", "6.861", "-"},
        {0.50, "3.896", "-", "6.265", "-"},
        {0.555, "3.819", "-", "5.636", "-"},
        {0.60, "3.614", "-", "5.205", "-"},
        {0.70, "3.267", "-", "4.438", "-"},
        {0.80, "3.006", "-", "3.852", "-"},
        {0.90, "2.784", "-", "3.384", "-"},
        {1.00, "2.572", "-", "2.994", "-"},
        {1.015, "2.540", "-", "2.941", "-"},
        {1.10, "2.358", "-", "2.659", "-"},
        {1.20, "2.140", "6.364", "2.363", "69.84"},
        {1.25, "2.031", "5.474", "2.225", "5.416"},
        {1.30, "1.921", "4.286", "2.093", "3.719"},
        {1.40, "1.705", "2.367", "1.844", "2.464"},
        {1.50, "1.494", "1.729", "1.611", "1.874"},
        {1.60, "1.292", "1.379", "1.393", "1.501"},
        {1.75, "1.016", "1.032", "1.098", "1.120"},
        {2.00, "0.6556", "0.6559", "0.7097", "0.7104"},
        {2.50, "0.2591", "0.2591", "0.2805", "0.2805"},
        {3.00, "0.09879", "0.09879", "0.1070", "0.1070"},
    };
    for (size_t i = 0; i < sizeof T / sizeof T[0]; ++i) {
        check_entry(VIB, WKB, T[i].xs, T[i].wv, "WKB vibrating");
        check_entry(THE, WKB, T[i].xs, T[i].wt, "WKB thermal");
        check_entry(VIB, EXA, T[i].xs, T[i].ev, "exact vibrating");
        check_entry(THE, EXA, T[i].xs, T[i].et, "exact thermal");
    }
    /* The two rows around the b/c junction, with their cases. */
    vg_stability_point b = pt(VIB, WKB, 0.554), c = pt(VIB, WKB, 0.555);
    vg_test_abs(b.delta_c, 3.615, 5e-4, "WKB 0.554 (case b) = 3.615");
    vg_test_int(b.kase, VG_STABILITY_CASE_B, "xi* = 0.554 is case b");
    vg_test_int(c.kase, VG_STABILITY_CASE_C, "xi* = 0.555 is case c");
}

static void closed_forms(void)
{
    const double xs[] = {0.137, 0.555, 1.015, 2.385};
    for (size_t i = 0; i < 4; ++i) {
        /* k0 makes f vanish at the driving wall, k1 at the elastic wall (Eqs. 3.14, 3.21). */
        double k0 = vg_stability_k0(xs[i]), k1 = vg_stability_k1(xs[i]);
        vg_test_abs(vg_stability_f(xs[i], k0, 0.0), 0.0, 1e-13, "f(0; k0) = 0 at xi* = %g", xs[i]);
        vg_test_abs(vg_stability_f(xs[i], k1, xs[i]), 0.0, 1e-13, "f(xi*; k1) = 0 at xi* = %g",
                    xs[i]);
        vg_test(k0 < k1, "k0 < k1 at xi* = %g (cases partition the k axis)", xs[i]);
        /* At k = 0, I = int sqrt2 sech(u) du = sqrt2 gd(xi*) (gd = 2 atan tanh(x/2)). */
        vg_stability_wkb_integrals I;
        vg_test_int(vg_stability_wkb_integrals_eval(xs[i], 0.0, 0, &I), VG_OK, "integrals k = 0");
        vg_test_rel(I.I, sqrt(2.0) * 2.0 * atan(tanh(0.5 * xs[i])), 1e-11,
                    "I(k = 0) = sqrt2 gd(xi*) at xi* = %g", xs[i]);
        /* Substitution + qag against GSL qaws (algebraic end-point weight), one k per case. */
        double ks[3] = {0.6 * k0, 0.5 * (k0 + k1), 1.3 * k1};
        for (int j = 0; j < 3; ++j) {
            vg_stability_wkb_integrals a, q;
            vg_test_int(vg_stability_wkb_integrals_eval(xs[i], ks[j], 0, &a), VG_OK, "qag");
            vg_test_int(vg_stability_wkb_integrals_eval(xs[i], ks[j], 1, &q), VG_OK, "qaws");
            vg_test_int(a.kase,
                        j == 0   ? VG_STABILITY_CASE_A
                        : j == 1 ? VG_STABILITY_CASE_C
                                 : VG_STABILITY_CASE_B,
                        "case of k = %g at xi* = %g", ks[j], xs[i]);
            if (j == 0) vg_test_rel(a.I, q.I, 1e-9, "I: qag(subst) = qags at xi* = %g", xs[i]);
            if (j == 2) vg_test_rel(a.J, q.J, 1e-9, "J: qag(subst) = qags at xi* = %g", xs[i]);
            if (j == 1) {
                vg_test_rel(a.theta, q.theta, 1e-9, "theta: qag(subst) = qaws at xi* = %g", xs[i]);
                vg_test_rel(a.J0, q.J0, 1e-9, "J0: qag(subst) = qaws at xi* = %g", xs[i]);
                vg_test_abs(vg_stability_f(xs[i], ks[j], a.xi_t), 0.0, 1e-12,
                            "f(xi_t) = 0 at xi* = %g", xs[i]);
            }
        }
    }
    /* Small xi*: k0, k1 -> sqrt 2 (docs/stability.md). */
    vg_test_rel(vg_stability_k0(1e-4), sqrt(2.0), 1e-7, "k0 -> sqrt2");
    vg_test_rel(vg_stability_k1(1e-4), sqrt(2.0), 1e-7, "k1 -> sqrt2");
}

static double xtanhx(double x, void *p)
{
    (void)p;
    return x * tanh(x) - 1.0;
}

static double root_xtanhx(void)
{
    gsl_function F = {xtanhx, NULL};
    gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    gsl_root_fsolver_set(s, &F, 1.0, 1.5);
    for (int i = 0; i < 100; ++i) {
        gsl_root_fsolver_iterate(s);
        if (gsl_root_test_interval(gsl_root_fsolver_x_lower(s), gsl_root_fsolver_x_upper(s), 0.0,
                                   1e-15) == GSL_SUCCESS)
            break;
    }
    double r = gsl_root_fsolver_root(s);
    gsl_root_fsolver_free(s);
    return r;
}

static void landmarks(void)
{
    vg_stability_landmarks L;
    vg_test_int(vg_stability_landmarks_eval(&L), VG_OK, "landmarks computed");
    /* Paper, after Eq. 3.30: 0.555; docs/stability.md: 0.5547. */
    vg_test_abs(L.xi_bc, 0.555, 0.01, "b/c junction within 0.01 of the paper's 0.555");
    vg_test_abs(L.xi_bc, 0.5547, 5e-5, "b/c junction = 0.5547 (docs/stability.md)");
    /* Case b at the junction has k = k1 exactly; case c there gives 3.821 (docs/stability.md). */
    vg_test_rel(L.delta_b_at_bc, VG_PI / (vg_stability_k1(L.xi_bc) * L.xi_bc), 1e-12,
                "case b at the junction: k = k1");
    vg_test_abs(L.delta_c_at_bc, 3.821, 5e-4, "case c at the junction = 3.821");
    vg_test(L.delta_c_at_bc > L.delta_b_at_bc * 1.05,
            "WKB curve steps up by > 5%% at the junction");
    /* Paper, end of Sec. 3: thermal WKB threshold 1.181; docs/theory.md: 1.182, k = 0.402. */
    vg_test_abs(L.xi_th_wkb, 1.181, 0.01, "thermal WKB threshold within 0.01 of 1.181");
    vg_test_abs(L.xi_th_wkb, 1.182, 5e-4, "thermal WKB threshold = 1.182 (docs/theory.md)");
    vg_test_abs(L.k_th_wkb, 0.402, 5e-4, "k at the thermal WKB threshold = 0.402");
    /* The first thermal solution appears at the c/a border: k = k0 there. */
    vg_test_rel(L.k_th_wkb, vg_stability_k0(L.xi_th_wkb), 1e-6, "threshold k = k0(xi*)");
    /* Case a: sqrt2 gd(xi*) = pi/2  <=>  xi* = atanh(sin(pi / (2 sqrt2))). */
    vg_test_rel(L.xi_th_wkb_a, atanh(sin(VG_PI / (2.0 * sqrt(2.0)))), 1e-9,
                "thermal case-a onset = atanh(sin(pi/(2 sqrt2))) = 1.4517");
    /* Exact thermal threshold: k = 0 mode u tanh u - 1 vanishes at the wall: xi tanh xi = 1. */
    vg_test_rel(L.xi_th_exact, root_xtanhx(), 1e-9, "exact thermal threshold: xi tanh xi = 1");
    vg_test_abs(L.xi_th_exact, 1.199679, 5e-7, "exact thermal threshold = 1.199679");
    /* docs/stability.md item 4: the exact vibrating mode leaves case a at 0.560. */
    vg_test_abs(L.xi_exact_ac, 0.560, 5e-4, "exact vibrating a -> c at 0.560");
    /* Small xi*: WKB 1.63 (paper), pi/sqrt(2+sqrt3) (h^4 = 3); exact pi (f = 1). */
    vg_test_abs(L.wkb_small_xi, 1.63, 0.005, "WKB Delta_c xi* -> 1.63 (two digits)");
    vg_test_rel(L.wkb_small_xi, VG_PI / sqrt(2.0 + sqrt(3.0)), 1e-5,
                "WKB Delta_c xi* -> pi/sqrt(2+sqrt3)");
    vg_test_rel(L.exact_small_xi, VG_PI, 1e-5, "exact Delta_c xi* -> pi");
}

/* Delta_c decreases along each branch; thresholds handled (none below, finite and large above). */
static void monotone_and_thresholds(void)
{
    for (int w = 0; w < 2; ++w)
        for (int m = 0; m < 2; ++m) {
            double prev = INFINITY;
            int prev_case = -1, ok = 1, bad_i = -1;
            for (int i = 0; i < 200; ++i) {
                double xs = 0.2 + 2.8 * i / 199.0;
                vg_stability_point p = pt((vg_stability_wall)w, (vg_stability_method)m, xs);
                if (p.kase == VG_STABILITY_NONE) continue;
                if ((int)p.kase == prev_case && !(p.delta_c < prev)) {
                    ok = 0;
                    bad_i = i;
                }
                prev = p.delta_c;
                prev_case = (int)p.kase;
            }
            vg_test(ok, "Delta_c decreasing on each branch (wall %d, method %d; bad at %d)", w, m,
                    bad_i);
        }
    /* Vibrating wall, exact: no threshold. Rayleigh quotient with phi = 1 gives
     * E0 <= -(int 2 sech^2 + tanh xi*) / int K^2 < 0 for every xi* > 0 (docs/stability.md). */
    int all = 1;
    for (double xs = 0.001; xs < 20.0; xs *= 1.5)
        if (pt(VIB, EXA, xs).kase != VG_STABILITY_CASE_EXACT) all = 0;
    vg_test(all, "exact vibrating: a neutral mode at every xi* in [0.001, 20]");
    vg_test_int(pt(THE, EXA, 1.1996).kase, VG_STABILITY_NONE, "exact thermal: none at 1.1996");
    vg_stability_point p = pt(THE, EXA, 1.19970);
    vg_test(p.kase == VG_STABILITY_CASE_EXACT && p.delta_c > 100.0,
            "exact thermal just above threshold: finite, Delta_c = %g > 100", p.delta_c);
    vg_test_int(pt(THE, WKB, 1.181).kase, VG_STABILITY_NONE, "WKB thermal: none at 1.181");
    vg_test_int(pt(THE, WKB, 1.183).kase, VG_STABILITY_CASE_C, "WKB thermal: case c at 1.183");
    vg_test_int(pt(THE, WKB, 2.0).kase, VG_STABILITY_CASE_C, "WKB thermal: case c at 2.0");
}

/* Shooting and Chebyshev collocation agree over the curve; both find the same "none" points. */
static void two_exact_methods(void)
{
    for (int w = 0; w < 2; ++w) {
        double worst = 0.0, at = 0.0;
        int same = 1;
        for (int i = 0; i < 60; ++i) {
            double xs = 0.05 + 3.45 * i / 59.0;
            vg_stability_point a = pt((vg_stability_wall)w, EXA, xs);
            vg_stability_point b = pt((vg_stability_wall)w, CHE, xs);
            if (a.kase != b.kase) same = 0;
            if (a.kase == VG_STABILITY_NONE || b.kase == VG_STABILITY_NONE) continue;
            double r = fabs(a.delta_c / b.delta_c - 1.0);
            if (r > worst) {
                worst = r;
                at = xs;
            }
        }
        vg_test(same, "wall %d: shooting and Chebyshev agree on existence", w);
        vg_test(worst < 1e-6, "wall %d: shooting vs Chebyshev max rel diff %.3g (at %g) < 1e-6", w,
                worst, at);
        /* Large xi*: both methods on the cut domain (u <= 3.5), k c on its plateau. */
        for (double xs = 5.0; xs <= 20.0; xs += 7.5) {
            vg_stability_point a = pt((vg_stability_wall)w, EXA, xs);
            vg_stability_point b = pt((vg_stability_wall)w, CHE, xs);
            vg_test_rel(a.k_c, b.k_c, 1e-6, "wall %d, xi* = %g: shooting = Chebyshev", w, xs);
            double c = 4.0 * xs / (2.0 * xs + sinh(2.0 * xs)), c3 = 12.0 / (6.0 + sinh(6.0));
            vg_test_rel(a.k_c * c, pt((vg_stability_wall)w, EXA, 3.0).k_c * c3, 1e-9,
                        "wall %d: k c at xi* = %g equals k c at xi* = 3 (plateau)", w, xs);
        }
    }
}

/*
 * WKB vs exact (docs/stability.md): the gap shrinks from ~48% at small xi*
 * (1.626 vs pi) to a plateau of 7.64% for xi* >= 2.5 (both walls), with the
 * closest approach 7.24% near xi* = 1.55 (vibrating). It does not close: the
 * oscillatory phase theta of the ground mode stays below sqrt2 pi/2.
 */
static void wkb_vs_exact(void)
{
    double r_small = pt(VIB, WKB, 0.02).delta_c / pt(VIB, EXA, 0.02).delta_c - 1.0;
    vg_test_abs(r_small, 1.6262 / VG_PI - 1.0, 2e-3, "small xi*: WKB/exact - 1 = %.4f", r_small);
    double prev = -1.0;
    int shrinking = 1;
    for (double xs = 0.6; xs <= 1.5; xs += 0.1) {
        double r = fabs(pt(VIB, WKB, xs).delta_c / pt(VIB, EXA, xs).delta_c - 1.0);
        if (prev >= 0.0 && !(r < prev)) shrinking = 0;
        prev = r;
    }
    vg_test(shrinking, "vibrating: |WKB/exact - 1| shrinks on [0.6, 1.5]");
    for (int w = 0; w < 2; ++w)
        for (double xs = 2.0; xs <= 4.01; xs += 0.5) {
            double r = pt((vg_stability_wall)w, WKB, xs).delta_c /
                           pt((vg_stability_wall)w, EXA, xs).delta_c -
                       1.0;
            vg_test(r < 0.0 && fabs(r) < 0.08,
                    "wall %d, xi* = %g: WKB within 8%% below exact (%.4f)", w, xs, r);
        }
    double r3 = pt(VIB, WKB, 3.0).delta_c / pt(VIB, EXA, 3.0).delta_c - 1.0;
    double r4 = pt(VIB, WKB, 4.0).delta_c / pt(VIB, EXA, 4.0).delta_c - 1.0;
    vg_test_abs(r3, -0.0764, 5e-4, "plateau of WKB/exact - 1 at xi* = 3: %.5f", r3);
    vg_test_abs(r4, r3, 1e-6, "plateau: same at xi* = 4");
}

/* x/Lx = [2 xi + sinh 2xi* - sinh 2(xi* - xi)] / (2 xi* + sinh 2 xi*), inverted by bisection. */
static double xi_of_x(double xs, double xl)
{
    double lo = 0.0, hi = xs;
    for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) {
        double m = 0.5 * (lo + hi);
        double v = (2 * m + sinh(2 * xs) - sinh(2 * (xs - m))) / (2 * xs + sinh(2 * xs));
        if (v < xl)
            lo = m;
        else
            hi = m;
    }
    return xl >= 1.0 ? xs : 0.5 * (lo + hi);
}

/* Mode at xi* = 1.015 (docs/stability.md) plus ODE and boundary residuals and node structure. */
static void mode_shape(void)
{
    vg_stability_point p = pt(VIB, EXA, 1.015);
    vg_test_abs(p.k_c, 1.05245, 5e-6, "k_max(1.015) = 1.05245");
    vg_test_abs(p.delta_c, 2.9409, 5e-5, "Delta_c(1.015) = 2.9409");
    const double xs = 1.015;
    /* The table's xi column is rounded: recompute xi from x/Lx (docs/theory.md mapping). */
    const double xl[6] = {0.0, 0.25, 0.5, 0.75, 0.875, 1.0};
    double xi[6];
    for (int i = 0; i < 6; ++i)
        xi[i] = xi_of_x(xs, xl[i]);
    vg_test_abs(xi[1], 0.1672, 5e-5, "xi(x = Lx/4) = 0.1672");
    const double phi_ref[6] = {0.5432, 0.6279, 0.7603, 0.9177, 0.9772, 1.0};
    const double rho_ref[6] = {0.2230, 0.3290, 0.5230, 0.8157, 0.9468, 1.0};
    double phi[6], dphi[6];
    double mm = 1.0;
    vg_test_int(vg_stability_mode(VIB, xs, p.k_c, 6, xi, phi, dphi, &mm), VG_OK, "mode computed");
    vg_test(mm < 1e-8, "log-derivative continuous at the matching point (%.2g)", mm);
    for (int i = 0; i < 6; ++i) {
        double ch = cosh(xs - xi[i]);
        vg_test_abs(phi[i], phi_ref[i], 5e-5, "phi(%g) = %g", xi[i], phi_ref[i]);
        vg_test_abs(phi[i] / (ch * ch), rho_ref[i], 5e-5, "rho amplitude at xi = %g", xi[i]);
    }
    /* Residuals on a uniform grid: ODE by 4th-order central differences, both BCs. */
    const struct {
        vg_stability_wall w;
        double xs;
    } cs[5] = {{VIB, 1.015}, {VIB, 0.457}, {THE, 1.6}, {VIB, 3.0}, {THE, 5.0}};
    for (int c = 0; c < 5; ++c) {
        vg_stability_point q = pt(cs[c].w, EXA, cs[c].xs);
        enum { N = 2001 };
        double *x = malloc(N * sizeof *x), *f = malloc(N * sizeof *f), *df = malloc(N * sizeof *df);
        double h = cs[c].xs / (N - 1), worst = 0.0, scale = 0.0;
        for (int i = 0; i < N; ++i)
            x[i] = i * h;
        x[N - 1] = cs[c].xs;
        double mis = 1.0, mis_off = 0.0, one = 0.0;
        vg_test_int(vg_stability_mode(cs[c].w, cs[c].xs, q.k_c, N, x, f, df, &mis), VG_OK,
                    "mode on a grid");
        vg_test(mis < 1e-7, "matching residual %.2g at case %d", mis, c);
        /* The same construction away from the eigenvalue must show a jump (the check can fail). */
        vg_stability_mode(cs[c].w, cs[c].xs, 1.02 * q.k_c, 1, &one, &one, NULL, &mis_off);
        vg_test(mis_off > 1e-3, "matching residual %.2g at 1.02 k_c, case %d", mis_off, c);
        for (int i = 2; i < N - 2; ++i) {
            double d2 =
                (-f[i + 2] + 16 * f[i + 1] - 30 * f[i] + 16 * f[i - 1] - f[i - 2]) / (12 * h * h);
            double rhs = -vg_stability_f(cs[c].xs, q.k_c, x[i]) * f[i];
            worst = fmax(worst, fabs(d2 - rhs));
            scale = fmax(scale, fabs(rhs));
        }
        vg_test(worst < 1e-7 * scale, "ODE residual %.2g (scale %.2g) at case %d", worst, scale, c);
        /* phi'(xi*) = 0 from a one-sided 4th-order difference of phi. */
        int n = N - 1;
        double dend =
            (25 * f[n] - 48 * f[n - 1] + 36 * f[n - 2] - 16 * f[n - 3] + 3 * f[n - 4]) / (12 * h);
        vg_test_abs(dend, 0.0, 1e-9, "phi'(xi*) = 0 at case %d", c);
        /* Driving-wall condition from a one-sided difference of the returned phi values. */
        double d0 = (-25 * f[0] + 48 * f[1] - 36 * f[2] + 16 * f[3] - 3 * f[4]) / (12 * h);
        double bc = cs[c].w == THE ? f[0] : d0 - tanh(cs[c].xs) * f[0];
        vg_test_abs(bc, 0.0, 1e-8, "driving-wall condition holds at case %d (%.2g)", c, bc);
        vg_test_abs(df[0], d0, 1e-8, "returned dphi(0) = difference of phi at case %d", c);
        /* Node structure: the physical branch is nodeless (ground state). */
        int nodes = 0;
        for (int i = 1; i < N; ++i)
            if (f[i] < 0.0 || (f[i] == 0.0 && cs[c].xs - x[i] < 3.5)) nodes++;
        vg_test_int(nodes, 0, "no zero of phi in (0, xi*] at case %d", c);
        if (cs[c].w == VIB && cs[c].xs < 3.5)
            vg_test(f[0] > 0.0, "vibrating: phi(0) = %.3g > 0", f[0]);
        free(x);
        free(f);
        free(df);
    }
}

static void errors(void)
{
    vg_stability_point p;
    vg_test_int(vg_stability_point_eval(VIB, WKB, 0.0, &p), VG_EINVAL, "xi* = 0 rejected");
    vg_test_int(vg_stability_point_eval(VIB, WKB, NAN, &p), VG_EINVAL, "xi* = NaN rejected");
    vg_test_int(vg_stability_point_eval(VIB, WKB, 25.0, &p), VG_EINVAL, "xi* = 25 rejected");
    vg_test_int(vg_stability_point_eval((vg_stability_wall)7, WKB, 1.0, &p), VG_EINVAL,
                "bad wall rejected");
    vg_test_int(vg_stability_point_eval(VIB, (vg_stability_method)9, 1.0, &p), VG_EINVAL,
                "bad method rejected");
    vg_test(strlen(vg_errmsg()) > 0, "error message set");
    double x = 2.0, f;
    vg_test_int(vg_stability_mode(VIB, 1.0, 0.5, 1, &x, &f, NULL, NULL), VG_EINVAL,
                "mode point outside");
    vg_test(isnan(vg_stability_k0(-1.0)) && isnan(vg_stability_k1(0.0)), "k0, k1 NaN outside");
    vg_test(!strcmp(vg_stability_case_name(VG_STABILITY_CASE_B), "b") &&
                !strcmp(vg_stability_case_name(VG_STABILITY_NONE), "none"),
            "case names");
}

int main(void)
{
    gsl_set_error_handler_off();
    errors();
    closed_forms();
    table_47();
    landmarks();
    monotone_and_thresholds();
    two_exact_methods();
    wkb_vs_exact();
    mode_shape();
    return vg_test_summary("test_stability");
}
