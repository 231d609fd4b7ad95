/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Reference state: the closed form against the NS balance equation and boundary conditions
 * (finite differences in physical x), particle-number conservation (GSL quadrature), the x <-> xi
 * mapping, parameter round trips and the check values of docs/theory.md. */
#include <math.h>
#include <stdio.h>

#include <gsl/gsl_integration.h>

#include "vg_test.h"
#include "vibrogas/refstate.h"

#define SQRT2 1.41421356237309504880168872420969808

/* d = 2 elastic coefficients (Eqs. 2.6, 2.8; docs/theory.md), written out here independently. */
static double eta0(double T, double m, double sigma)
{
    return sqrt(m * T / VG_PI) / (2.0 * sigma);
}
static double kappa0(double T, double m, double sigma)
{
    return 2.0 / sigma * sqrt(T / (VG_PI * m));
}

static const vg_refstate *g_ref; /* state the helpers below differentiate */
static double g_m;

static double T_of_x(double x)
{
    return vg_refstate_T(g_ref, vg_refstate_xi(g_ref, x));
}
static double n_of_x(double x, void *unused)
{
    (void)unused;
    return vg_refstate_n(g_ref, vg_refstate_xi(g_ref, x));
}

/* Fourth-order central first derivative. */
static double d1(double (*f)(double), double x, double h)
{
    return (f(x - 2 * h) - 8 * f(x - h) + 8 * f(x + h) - f(x + 2 * h)) / (12 * h);
}
static double g_h;
/* kappa0(T) dT/dx, the (reduced) heat-flux factor. */
static double flux_factor(double x)
{
    return kappa0(T_of_x(x), g_m, g_ref->sigma) * d1(T_of_x, x, g_h);
}
/* Fourth-order one-sided first derivatives (forward at the left end, backward at the right). */
static double d1_forward(double (*f)(double), double x, double h)
{
    return (-25 * f(x) + 48 * f(x + h) - 36 * f(x + 2 * h) + 16 * f(x + 3 * h) - 3 * f(x + 4 * h)) /
           (12 * h);
}
static double d1_backward(double (*f)(double), double x, double h)
{
    return -d1_forward(f, x, -h);
}

/* A box with "high-entropy" physical parameters at the given xi_x* and Delta. */
static vg_phys_params box(double alpha, double xi_x, double delta, vg_wall_kind wall)
{
    vg_phys_params p = {.alpha = alpha,
                        .n_part = 1234.5,
                        .sigma = 1.3,
                        .m = 0.7,
                        .v_b = 2.1,
                        .t_wall = 3.7,
                        .wall = wall,
                        .sonine = VG_SONINE_FULL};
    vg_dimless_params d = {.alpha = alpha, .xi_x = xi_x, .delta = delta};
    vg_status st = vg_params_from_dimless(&d, &p);
    vg_test_int(st, VG_OK, "box(alpha = %g, xi = %g, Delta = %g) built", alpha, xi_x, delta);
    return p;
}

static void check_physics(double alpha, double xi_x, vg_wall_kind wall)
{
    vg_phys_params p = box(alpha, xi_x, 2.5, wall);
    vg_refstate r;
    vg_transport t;
    vg_test_int(vg_refstate_new(&p, &r), VG_OK, "refstate_new(alpha %g, xi %g, %s)", alpha, xi_x,
                vg_wall_kind_name(wall));
    vg_transport_eval(alpha, p.sonine, &t);
    vg_test_rel(r.xi_star, xi_x, 1e-13, "xi_x* of the built box = %g", xi_x);
    g_ref = &r;
    g_m = p.m;
    const double kmu = t.kappa_star - t.mu_star, L = r.lx;

    /* Eq. (2.10) in physical x: (kappa*-mu*) d/dx(kappa0 dT/dx) = zeta* p^2/eta0(T), by nested
     * fourth-order differences. h is 1e-3 of the local hydrodynamic length lambda_R/sqrt(a) =
     * dx/dxi = 4 L_x cosh^2(xi* - xi)/(2 xi* + sinh 2 xi*) (truncation ~1e-11, rounding ~1e-10;
     * fourth-order convergence observed). */
    const double denom = 2.0 * r.xi_star + sinh(2.0 * r.xi_star);
    const double ell = 4.0 * L / denom; /* its value at x = L_x, the shortest */
    double worst = 0.0;
    for (int i = 1; i < 100; ++i) {
        const double x = 0.005 * L + 0.99 * L * i / 100.0;
        const double c = cosh(r.xi_star - vg_refstate_xi(&r, x));
        g_h = 1e-3 * ell * c * c;
        const double lhs = kmu * d1(flux_factor, x, g_h);
        const double rhs = t.zeta_star * r.p * r.p / eta0(T_of_x(x), p.m, p.sigma);
        worst = fmax(worst, fabs(lhs / rhs - 1.0));
    }
    vg_test(worst < 1e-6, "Eq. (2.10) residual %.2e < 1e-6 (alpha %g, xi* %g, %s)", worst, alpha,
            xi_x, vg_wall_kind_name(wall));

    /* Eq. (2.11): no heat flux through the elastic wall at x = L_x; scale p v_b (or p sqrt(T0/m)).
     */
    const double h = 1e-4 * ell; /* smaller than the local length at both ends */
    const double qscale = r.p * sqrt(r.t0 / p.m);
    const double q_end = -kmu *
                         kappa0(r.t0 * vg_ref_T_over_T0(r.xi_star, r.xi_star), p.m, p.sigma) *
                         d1_backward(T_of_x, L, h);
    vg_test_abs(q_end / qscale, 0.0, 1e-8, "q_x(L_x) = 0 (Eq. 2.11), %s", vg_wall_kind_name(wall));
    const double q0 = -kmu * kappa0(T_of_x(0.0), p.m, p.sigma) * d1_forward(T_of_x, 0.0, h);
    if (wall == VG_WALL_SAWTOOTH)
        /* Eq. (2.12)-(2.13): heat flux into the gas at x = 0 equals p v_b. */
        vg_test_rel(q0, r.p * p.v_b, 1e-8, "q_x(0) = p v_b (Eq. 2.12), alpha %g xi* %g", alpha,
                    xi_x);
    else
        vg_test_rel(T_of_x(0.0), p.t_wall, 1e-15, "thermal wall: T(0) = T_w");
    vg_test(q0 > 0.0, "heat flows into the gas at x = 0");

    /* Particle number: integral of n_R over [0, L_x] = N/L_y (GSL QAG, 1e-10 relative). */
    gsl_integration_workspace *w = gsl_integration_workspace_alloc(200);
    gsl_function fn = {n_of_x, NULL};
    double res, err;
    gsl_integration_qag(&fn, 0.0, L, 0.0, 1e-13, 200, GSL_INTEG_GAUSS41, w, &res, &err);
    gsl_integration_workspace_free(w);
    vg_test_rel(res, p.n_part / p.ly, 1e-10, "int n_R dx = N/L_y (%s, xi* %g)",
                vg_wall_kind_name(wall), xi_x);

    /* Eq. (2.19) (p_R from n_bar) against the closed x(xi) of docs/theory.md: x(xi*) = L_x. */
    vg_test_rel(vg_refstate_x(&r, r.xi_star), L, 1e-13, "x(xi*) = L_x (Eq. 2.19 consistency)");
    vg_test_abs(vg_refstate_x(&r, 0.0), 0.0, 0.0, "x(0) = 0");
    /* dx/dxi = lambda_R/sqrt(a) (definition of xi, Eq. 2.15), by central differences. */
    const double xi1 = 0.37 * r.xi_star, dh = 1e-4;
    const double dxdxi = (vg_refstate_x(&r, xi1 + dh) - vg_refstate_x(&r, xi1 - dh)) / (2 * dh);
    vg_test_rel(dxdxi, vg_refstate_lambda(&r, xi1) / r.sqrt_a, 1e-7, "dx/dxi = lambda_R/sqrt(a)");
    /* Equation of state and lambda_R = 1/(2 sqrt2 sigma n_R). */
    vg_test_rel(vg_refstate_n(&r, xi1) * vg_refstate_T(&r, xi1), r.p, 1e-15, "n_R T_R = p_R");
    vg_test_rel(vg_refstate_lambda(&r, xi1), 1.0 / (2 * SQRT2 * r.sigma * vg_refstate_n(&r, xi1)),
                1e-15, "lambda_R = 1/(2 sqrt2 sigma n_R)");
    vg_test_rel(vg_refstate_n(&r, xi1) / r.n_bar, vg_ref_n_over_nbar(r.xi_star, xi1), 1e-14,
                "n_R/n_bar equals the shape function");
}

int main(void)
{
    gsl_set_error_handler_off();

    /* Balance equation, boundary conditions, normalisation for both walls. */
    check_physics(0.83, 1.2, VG_WALL_SAWTOOTH);
    check_physics(0.95, 1.015, VG_WALL_SAWTOOTH);
    check_physics(0.7, 2.7, VG_WALL_SAWTOOTH);
    check_physics(0.9, 0.31, VG_WALL_THERMAL);

    /* Check value (docs/theory.md): cosh^2(1.015) = 2.4364 = n_R(L_x)/n_R(0), to the 4 decimals
     * given. */
    const double xs = 1.015;
    vg_test_abs(vg_ref_n_over_nbar(xs, xs) / vg_ref_n_over_nbar(xs, 0.0), 2.4364, 5e-5,
                "n_R(L_x)/n_R(0) = 2.4364 at xi* = 1.015");
    vg_test_rel(vg_ref_T_over_T0(xs, 0.0) / vg_ref_T_over_T0(xs, xs), cosh(xs) * cosh(xs), 1e-15,
                "T_R(0)/T_R(L_x) = cosh^2 xi*");
    vg_test_abs(vg_ref_T_over_T0(xs, 0.0), 1.0, 0.0, "T_R(0)/T_0R = 1");
    /* [CHECK] n_R/n_bar at x/L_x = 0, 1/4, 1/2, 3/4, 7/8, 1 and xi there (docs/theory.md). */
    const double xl[] = {0.0, 0.25, 0.5, 0.75, 0.875, 1.0};
    const double n_chk[] = {0.5835, 0.7449, 0.9779, 1.2636, 1.3772, 1.4215};
    const double xi_chk[] = {0.0, 0.1672, 0.3842, 0.6685, 0.8366, 1.015};
    for (int i = 0; i < 6; ++i) {
        const double xi = vg_ref_xi_of_x(xs, xl[i]);
        vg_test_abs(xi, xi_chk[i], 5e-5, "xi(x/L_x = %g) = %.4f", xl[i], xi_chk[i]);
        vg_test_abs(vg_ref_n_over_nbar(xs, xi), n_chk[i], 5e-5, "n_R/n_bar(x/L_x = %g) = %.4f",
                    xl[i], n_chk[i]);
    }
    /* Mean of n_R/n_bar over x/L_x is 1 (quadrature of the shape function against the map). */
    {
        const double dx = 1.0 / 2000;
        double s = 0.0; /* Simpson in x/L_x */
        for (int i = 0; i <= 2000; ++i) {
            const double wgt = (i == 0 || i == 2000) ? 1.0 : (i % 2 ? 4.0 : 2.0);
            s += wgt * vg_ref_n_over_nbar(xs, vg_ref_xi_of_x(xs, i * dx));
        }
        vg_test_rel(s * dx / 3.0, 1.0, 1e-10, "mean n_R/n_bar over x/L_x = 1 (Simpson)");
    }
    /* Inverse mapping: xi(x(xi)) = xi to 1e-14 xi* for xi* = 0.05, 1.015, 3. */
    const double xstars[] = {0.05, 1.015, 3.0};
    for (int k = 0; k < 3; ++k) {
        double worst = 0.0;
        int mono = 1;
        double prev = -1.0;
        for (int i = 0; i <= 1000; ++i) {
            const double xi = xstars[k] * i / 1000.0;
            const double X = vg_ref_x_over_lx(xstars[k], xi);
            worst = fmax(worst, fabs(vg_ref_xi_of_x(xstars[k], X) - xi) / xstars[k]);
            mono = mono && X > prev;
            prev = X;
        }
        vg_test(worst < 1e-14, "xi(x(xi)) round trip %.2e < 1e-14 xi* (xi* = %g)", worst,
                xstars[k]);
        vg_test(mono, "x/L_x increases with xi (xi* = %g)", xstars[k]);
        vg_test_abs(vg_ref_x_over_lx(xstars[k], xstars[k]), 1.0, 1e-15, "x(xi*)/L_x = 1");
    }

    /* Check value (docs/theory.md): alpha = 0.95, m = v_b = 1: e = 1.67875; T_0R = 4.780 at xi*
     * = 1.015 (the value of e of alpha = 0.95 with xi* = 1.015 inserted, i.e. not self-consistent),
     * and 4.744 at the self-consistent xi* = 1.0221 of L_x = 10 lambda_bar (docs/theory.md). */
    vg_test_abs(vg_transport_e(0.95, VG_SONINE_FULL, 1.0, 1.0), 1.67875, 5e-6, "e(0.95) = 1.67875");
    {
        vg_phys_params p = box(0.95, 1.015, 3.0, VG_WALL_SAWTOOTH);
        vg_refstate r;
        p.m = 1.0;
        p.v_b = 1.0;
        vg_refstate_new(&p, &r);
        vg_test_abs(r.t0, 4.780, 5e-4, "T_0R(0.95, xi* = 1.015) = 4.780 (m = v_b = 1)");
        /* Scaling T_0R ~ m v_b^2 (Eq. 2.20). */
        vg_refstate r2;
        p.m = 0.7;
        p.v_b = 2.1;
        vg_refstate_new(&p, &r2);
        vg_test_rel(r2.t0, r.t0 * 0.7 * 2.1 * 2.1, 1e-14, "T_0R scales as m v_b^2");
        vg_test_rel(r2.p / r2.t0, r.p / r.t0, 1e-14, "p_R/T_0R independent of m, v_b");
    }
    {
        /* L_x = 10 lambda_bar at alpha = 0.95: sigma = 1, N = 1000, L_y = 2 sqrt2 sigma N / 10. */
        vg_phys_params p = {.alpha = 0.95,
                            .n_part = 1000,
                            .sigma = 1,
                            .m = 1,
                            .v_b = 1,
                            .wall = VG_WALL_SAWTOOTH,
                            .sonine = VG_SONINE_FULL};
        p.ly = 2 * SQRT2 * 1000 / 10.0;
        p.lx = p.ly / 4.0;
        vg_dimless_params d;
        vg_refstate r;
        vg_test_int(vg_params_to_dimless(&p, &d), VG_OK, "to_dimless ok");
        vg_test_rel(d.lx_over_lambda, 10.0, 1e-14, "L_x = 10 lambda_bar");
        vg_test_abs(d.xi_x, 1.0221, 5e-5, "xi_x*(0.95, 10 lambda_bar) = 1.0221 (docs/theory.md)");
        vg_test_rel(d.xi_y, 4.0 * d.xi_x, 1e-14, "xi_y* = Delta xi_x*");
        vg_refstate_new(&p, &r);
        vg_test_abs(r.t0, 4.744, 5e-4, "T_0R at the self-consistent xi* = 4.744");
        p.sonine = VG_SONINE_MAXWELL;
        vg_params_to_dimless(&p, &d);
        vg_test_abs(d.xi_x, 1.0099, 5e-5, "a2 = 0: xi_x* = 1.0099 (docs/theory.md)");
    }

    /* Check value (docs/theory.md, docs/reproduction.md): MD alpha = 0.925, nu = 0.01, L_x = 100
     * sigma. */
    {
        const double L = vg_lx_over_lambda_md(0.01, 100.0);
        vg_test_abs(L, 3.6013, 5e-5, "L_x/lambda_bar(nu 0.01, 100 sigma) = 3.6013");
        vg_test_abs(sqrt(vg_transport_a(0.925, VG_SONINE_FULL)) * L, 0.4568, 5e-5, "xi* = 0.4568");
        vg_test_abs(sqrt(vg_transport_a(0.925, VG_SONINE_MAXWELL)) * L, 0.4498, 5e-5,
                    "a2 = 0: xi* = 0.4498");
        /* Same box through vg_params_to_dimless with N = 4 nu L_x L_y/(pi sigma^2) (Delta = 6.4).
         */
        vg_phys_params p = {.alpha = 0.925,
                            .sigma = 1,
                            .lx = 100,
                            .ly = 640,
                            .m = 1,
                            .v_b = 1,
                            .wall = VG_WALL_SAWTOOTH,
                            .sonine = VG_SONINE_FULL};
        vg_dimless_params d;
        p.n_part = 4 * 0.01 * p.lx * p.ly / VG_PI;
        vg_params_to_dimless(&p, &d);
        vg_test_rel(d.lx_over_lambda, L, 1e-14, "MD formula = general conversion");
        vg_test_rel(d.delta, 6.4, 1e-15, "Delta = L_y/L_x");
        /* The paper's 0.281 is reproduced by the inverted factor n_bar sigma^2 = pi nu/4. */
        p.n_part = VG_PI * 0.01 / 4 * p.lx * p.ly;
        vg_params_to_dimless(&p, &d);
        vg_test_abs(d.lx_over_lambda, 2.2214, 5e-5, "n_bar sigma^2 = pi nu/4: L_x/lambda = 2.2214");
        vg_test_abs(d.xi_x, 0.2818, 5e-5, "n_bar sigma^2 = pi nu/4: xi* = 0.2818");
        p.sonine = VG_SONINE_MAXWELL;
        vg_params_to_dimless(&p, &d);
        vg_test_abs(d.xi_x, 0.2775, 5e-5, "a2 = 0, pi nu/4: xi* = 0.2775");
    }

    /* Round trips of the conversions, exact to 1e-12. */
    {
        vg_phys_params p = {.alpha = 0.83,
                            .n_part = 4321.7,
                            .sigma = 0.37,
                            .lx = 23.9,
                            .ly = 71.3,
                            .sonine = VG_SONINE_FULL};
        vg_dimless_params d;
        vg_test_int(vg_params_to_dimless(&p, &d), VG_OK, "to_dimless");
        vg_phys_params q = p;
        q.lx = q.ly = 0.0;
        vg_dimless_params d2 = {.alpha = d.alpha, .xi_x = d.xi_x, .delta = d.delta};
        vg_test_int(vg_params_from_dimless(&d2, &q), VG_OK, "from_dimless");
        vg_test_rel(q.lx, p.lx, 1e-12, "round trip L_x");
        vg_test_rel(q.ly, p.ly, 1e-12, "round trip L_y");
        vg_test_rel(d2.xi_y, d.xi_y, 1e-12, "round trip xi_y*");
        vg_test_rel(d2.lx_over_lambda, d.lx_over_lambda, 1e-12, "round trip L_x/lambda_bar");
        vg_dimless_params d3;
        vg_params_to_dimless(&q, &d3);
        vg_test_rel(d3.xi_x, d.xi_x, 1e-12, "dimless -> phys -> dimless xi_x*");
        vg_test_rel(d3.delta, d.delta, 1e-12, "dimless -> phys -> dimless Delta");
        /* Independent: xi_x* = 2 sqrt(2a) sigma N/L_y (Eq. 2.18). */
        vg_test_rel(d.xi_x,
                    2 * sqrt(2 * vg_transport_a(0.83, VG_SONINE_FULL)) * p.sigma * p.n_part / p.ly,
                    1e-14, "Eq. (2.18): xi_x* = 2 sqrt(2a) sigma N/L_y");
        vg_test_rel(d.xi_y,
                    2 * sqrt(2 * vg_transport_a(0.83, VG_SONINE_FULL)) * p.sigma * p.n_part / p.lx,
                    1e-14, "Eq. (3.7a): xi_y* = 2 sqrt(2a) sigma N/L_x");
    }

    /* Shape identical for both walls. */
    {
        vg_phys_params p = box(0.9, 0.8, 1.5, VG_WALL_SAWTOOTH);
        vg_refstate rs, rt;
        vg_refstate_new(&p, &rs);
        p.wall = VG_WALL_THERMAL;
        vg_refstate_new(&p, &rt);
        vg_test_rel(vg_refstate_n(&rs, 0.3) / rs.n_bar, vg_refstate_n(&rt, 0.3) / rt.n_bar, 1e-15,
                    "n_R/n_bar identical for sawtooth and thermal walls");
        vg_test_rel(vg_refstate_xi(&rs, 0.4 * rs.lx), vg_refstate_xi(&rt, 0.4 * rt.lx), 1e-15,
                    "xi(x) identical for both walls");
    }

    /* Error paths. */
    {
        vg_phys_params p = box(0.9, 0.8, 1.5, VG_WALL_SAWTOOTH);
        vg_refstate r;
        vg_dimless_params d;
        p.alpha = 1.0;
        vg_test_int(vg_refstate_new(&p, &r), VG_EINVAL, "alpha = 1, sawtooth: no steady state");
        vg_test_int(vg_params_to_dimless(&p, &d), VG_OK, "alpha = 1 converts (xi* = 0)");
        vg_test_abs(d.xi_x, 0.0, 0.0, "alpha = 1: xi_x* = 0");
        d.xi_x = 1.0;
        vg_test_int(vg_params_from_dimless(&d, &p), VG_EINVAL, "alpha = 1 cannot be inverted");
        p.alpha = 0.25; /* below alpha_c = 0.3186: kappa* - mu* < 0 */
        vg_test_int(vg_refstate_new(&p, &r), VG_EINVAL, "alpha = 0.25: a < 0 rejected");
        p.alpha = 1.5;
        vg_test_int(vg_params_to_dimless(&p, &d), VG_EINVAL, "alpha = 1.5 rejected");
        p.alpha = 0.9;
        p.lx = -1.0;
        vg_test_int(vg_params_to_dimless(&p, &d), VG_EINVAL, "L_x < 0 rejected");
        p = box(0.9, 0.8, 1.5, VG_WALL_SAWTOOTH);
        p.v_b = 0.0;
        vg_test_int(vg_refstate_new(&p, &r), VG_EINVAL, "v_b = 0 rejected");
        p.wall = VG_WALL_THERMAL;
        p.t_wall = NAN;
        vg_test_int(vg_refstate_new(&p, &r), VG_EINVAL, "T_w = NaN rejected");
        p.wall = VG_WALL_PERIODIC;
        vg_test_int(vg_refstate_new(&p, &r), VG_EINVAL, "periodic box has no reference state");
        d = (vg_dimless_params){.alpha = 0.9, .xi_x = -1.0, .delta = 2.0};
        vg_test_int(vg_params_from_dimless(&d, &p), VG_EINVAL, "xi_x* < 0 rejected");
        vg_test(isnan(vg_ref_xi_of_x(1.0, 1.5)) && isnan(vg_ref_xi_of_x(1.0, -0.1)),
                "xi_of_x outside [0, 1] is NaN");
        vg_test(isnan(vg_ref_n_over_nbar(0.0, 0.1)) && isnan(vg_ref_T_over_T0(-1.0, 0.1)) &&
                    isnan(vg_ref_x_over_lx(NAN, 0.1)),
                "shape functions NaN for xi* <= 0");
        vg_test(isnan(vg_lx_over_lambda_md(0.0, 100.0)) && isnan(vg_lx_over_lambda_md(0.01, -1)),
                "lx_over_lambda_md NaN for non-positive input");
    }
    return vg_test_summary("test_refstate");
}
