/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Closed-form 1D reference state (docs/theory.md: Eqs. 2.14, 2.19, 2.20), the x <-> xi
 * mapping and the conversions between physical and dimensionless box parameters. */
#include <float.h>
#include <math.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include "vibrogas/refstate.h"

#define SQRT2 1.41421356237309504880168872420969808
/* Largest xi* accepted by the shape functions: cosh^2(xi*) stays far from overflow. */
#define XI_STAR_MAX 300.0

static int pos_finite(double v)
{
    return v > 0.0 && isfinite(v); /* rejects NaN */
}

static int xi_star_ok(double xi_star)
{
    return xi_star > 0.0 && xi_star <= XI_STAR_MAX;
}

/* ------------------------------------------------------------------------------------------ */
/* Shape functions (depend on xi* only).                                                       */

/* 2 xi + sinh 2xi* - sinh 2(xi* - xi), written as 2 xi + 2 cosh(2 xi* - xi) sinh(xi) so that
 * nothing cancels for small xi or xi* (sinh A - sinh B = 2 cosh((A+B)/2) sinh((A-B)/2)). */
static double map_numer(double xi_star, double xi)
{
    return 2.0 * xi + 2.0 * cosh(2.0 * xi_star - xi) * sinh(xi);
}

static double map_denom(double xi_star)
{
    return 2.0 * xi_star + sinh(2.0 * xi_star);
}

double vg_ref_x_over_lx(double xi_star, double xi)
{
    if (!xi_star_ok(xi_star) || !isfinite(xi)) return NAN;
    return map_numer(xi_star, xi) / map_denom(xi_star);
}

double vg_ref_n_over_nbar(double xi_star, double xi)
{
    if (!xi_star_ok(xi_star) || !isfinite(xi)) return NAN;
    const double c = cosh(xi_star - xi);
    return map_denom(xi_star) / (4.0 * xi_star * c * c);
}

double vg_ref_T_over_T0(double xi_star, double xi)
{
    if (!xi_star_ok(xi_star) || !isfinite(xi)) return NAN;
    const double r = cosh(xi_star - xi) / cosh(xi_star);
    return r * r;
}

/* f(xi) = x/Lx(xi) - target and its derivative 4 cosh^2(xi* - xi)/(2 xi* + sinh 2 xi*) > 0. */
typedef struct map_params {
    double xi_star, target, denom;
} map_params;

static double map_f(double xi, void *vp)
{
    const map_params *mp = vp;
    return map_numer(mp->xi_star, xi) / mp->denom - mp->target;
}

static double map_df(double xi, void *vp)
{
    const map_params *mp = vp;
    const double c = cosh(mp->xi_star - xi);
    return 4.0 * c * c / mp->denom;
}

static void map_fdf(double xi, void *vp, double *f, double *df)
{
    *f = map_f(xi, vp);
    *df = map_df(xi, vp);
}

/* Brent on [0, xi*] (the mapping is increasing with x/Lx = 0 and 1 at the ends). */
static double xi_of_x_brent(map_params *mp)
{
    gsl_function fn = {map_f, mp};
    gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    double root = NAN;
    if (!s || gsl_root_fsolver_set(s, &fn, 0.0, mp->xi_star) != GSL_SUCCESS) {
        gsl_root_fsolver_free(s);
        return NAN;
    }
    for (int it = 0; it < 200; ++it) {
        if (gsl_root_fsolver_iterate(s) != GSL_SUCCESS) break;
        const double lo = gsl_root_fsolver_x_lower(s), hi = gsl_root_fsolver_x_upper(s);
        root = gsl_root_fsolver_root(s);
        if (gsl_root_test_interval(lo, hi, 2.0 * DBL_EPSILON * mp->xi_star, 0.0) == GSL_SUCCESS)
            break;
    }
    gsl_root_fsolver_free(s);
    return root;
}

double vg_ref_xi_of_x(double xi_star, double x_over_lx)
{
    if (!xi_star_ok(xi_star) || !(x_over_lx >= 0.0 && x_over_lx <= 1.0)) return NAN;
    if (x_over_lx == 0.0) return 0.0;
    if (x_over_lx == 1.0) return xi_star;
    map_params mp = {xi_star, x_over_lx, map_denom(xi_star)};
    /* Newton from the chord value xi* x/Lx: the map is increasing and concave on [0, xi*], so
     * the iterates approach the root monotonically after the first step. */
    gsl_function_fdf fdf = {map_f, map_df, map_fdf, &mp};
    gsl_root_fdfsolver *s = gsl_root_fdfsolver_alloc(gsl_root_fdfsolver_newton);
    double xi = xi_star * x_over_lx;
    int converged = 0;
    if (s && gsl_root_fdfsolver_set(s, &fdf, xi) == GSL_SUCCESS) {
        for (int it = 0; it < 100; ++it) {
            const double prev = xi;
            if (gsl_root_fdfsolver_iterate(s) != GSL_SUCCESS) break;
            xi = gsl_root_fdfsolver_root(s);
            if (!isfinite(xi)) break;
            if (gsl_root_test_delta(xi, prev, 0.5 * DBL_EPSILON * xi_star, 0.0) == GSL_SUCCESS) {
                converged = 1;
                break;
            }
        }
    }
    gsl_root_fdfsolver_free(s);
    if (!converged || !(xi >= 0.0 && xi <= xi_star))
        xi = xi_of_x_brent(&mp); /* bracketing safeguard */
    return xi;
}

/* ------------------------------------------------------------------------------------------ */
/* Parameter conversions.                                                                      */

static vg_status check_alpha_sonine(double alpha, vg_sonine sonine)
{
    if (!(alpha > 0.0 && alpha <= 1.0))
        return VG_FAIL(VG_EINVAL, "alpha = %g, need 0 < alpha <= 1", alpha);
    if (sonine != VG_SONINE_FULL && sonine != VG_SONINE_MAXWELL)
        return VG_FAIL(VG_EINVAL, "unknown Sonine variant %d", (int)sonine);
    return VG_OK;
}

/* a(alpha) >= 0 or a failure: below alpha_c (about 0.3186 full, 0.2 with a2 = 0) kappa* - mu* < 0.
 */
static vg_status positive_a(double alpha, vg_sonine sonine, double *a)
{
    vg_status st = check_alpha_sonine(alpha, sonine);
    if (st != VG_OK) return st;
    *a = vg_transport_a(alpha, sonine);
    if (!(*a >= 0.0) || !isfinite(*a))
        return VG_FAIL(VG_EINVAL,
                       "a(alpha = %g) = %g: kappa* - mu* <= 0, so the xi scaling and the reference "
                       "state do not exist at this alpha",
                       alpha, *a);
    return VG_OK;
}

vg_status vg_params_to_dimless(const vg_phys_params *p, vg_dimless_params *out)
{
    if (!p || !out) return VG_FAIL(VG_EINVAL, "params_to_dimless: NULL argument");
    double a;
    vg_status st = positive_a(p->alpha, p->sonine, &a);
    if (st != VG_OK) return st;
    if (!pos_finite(p->n_part) || !pos_finite(p->sigma) || !pos_finite(p->lx) || !pos_finite(p->ly))
        return VG_FAIL(VG_EINVAL,
                       "need N, sigma, L_x, L_y > 0 and finite (N = %g, sigma = %g, "
                       "L_x = %g, L_y = %g)",
                       p->n_part, p->sigma, p->lx, p->ly);
    const double n_bar = p->n_part / (p->lx * p->ly);
    const double lambda_bar = 1.0 / (2.0 * SQRT2 * p->sigma * n_bar); /* Eq. (3.4) */
    const double sqrt_a = sqrt(a);
    out->alpha = p->alpha;
    out->lx_over_lambda = p->lx / lambda_bar;
    out->xi_x = sqrt_a * p->lx / lambda_bar; /* Eq. (2.18) */
    out->xi_y = sqrt_a * p->ly / lambda_bar; /* Eq. (3.7a) */
    out->delta = p->ly / p->lx;
    return VG_OK;
}

vg_status vg_params_from_dimless(vg_dimless_params *d, vg_phys_params *p)
{
    if (!p || !d) return VG_FAIL(VG_EINVAL, "params_from_dimless: NULL argument");
    double a;
    vg_status st = positive_a(d->alpha, p->sonine, &a);
    if (st != VG_OK) return st;
    if (!(a > 0.0))
        return VG_FAIL(VG_EINVAL, "alpha = 1 gives a = 0: xi_x* = 0 for every box, so L_x cannot "
                                  "be recovered from xi_x*");
    if (!pos_finite(d->xi_x) || !pos_finite(d->delta))
        return VG_FAIL(VG_EINVAL, "need xi_x* > 0 and Delta > 0 (got %g, %g)", d->xi_x, d->delta);
    if (!pos_finite(p->n_part) || !pos_finite(p->sigma))
        return VG_FAIL(VG_EINVAL, "need N > 0 and sigma > 0 (got %g, %g)", p->n_part, p->sigma);
    const double lx_over_lambda = d->xi_x / sqrt(a);
    /* L_x / lambda_bar = 2 sqrt2 sigma N / L_y (docs/theory.md) fixes L_y; Delta fixes L_x. */
    p->ly = 2.0 * SQRT2 * p->sigma * p->n_part / lx_over_lambda;
    p->lx = p->ly / d->delta;
    p->alpha = d->alpha;
    d->lx_over_lambda = lx_over_lambda;
    d->xi_y = d->xi_x * d->delta;
    return VG_OK;
}

double vg_lx_over_lambda_md(double nu, double lx_over_sigma)
{
    if (!pos_finite(nu) || !pos_finite(lx_over_sigma)) return NAN;
    /* n_bar sigma^2 = 4 nu/pi and L_x/lambda_bar = 2 sqrt2 sigma n_bar L_x (docs/theory.md). */
    return 8.0 * SQRT2 / VG_PI * nu * lx_over_sigma;
}

/* ------------------------------------------------------------------------------------------ */
/* Physical reference state.                                                                    */

vg_status vg_refstate_new(const vg_phys_params *p, vg_refstate *out)
{
    if (!p || !out) return VG_FAIL(VG_EINVAL, "refstate_new: NULL argument");
    vg_dimless_params d;
    vg_status st = vg_params_to_dimless(p, &d);
    if (st != VG_OK) return st;
    if (p->alpha == 1.0)
        return VG_FAIL(VG_EINVAL,
                       p->wall == VG_WALL_SAWTOOTH
                           ? "alpha = 1 with a sawtooth wall: zeta* = 0, no steady state"
                           : "alpha = 1: a = 0, the steady state is uniform and the xi scaling "
                             "degenerates (xi_x* = 0)");
    if (!xi_star_ok(d.xi_x))
        return VG_FAIL(VG_EINVAL, "xi_x* = %g outside (0, %g]", d.xi_x, XI_STAR_MAX);
    double t0;
    switch (p->wall) {
    case VG_WALL_SAWTOOTH: {
        if (!pos_finite(p->m) || !pos_finite(p->v_b))
            return VG_FAIL(VG_EINVAL, "sawtooth wall needs m > 0 and v_b > 0 (got %g, %g)", p->m,
                           p->v_b);
        /* Eq. (2.20): T_0R = (e / tanh xi*)^2 with e = sqrt(2 a m/pi) v_b / zeta*. */
        const double e = vg_transport_e(p->alpha, p->sonine, p->m, p->v_b);
        const double r = e / tanh(d.xi_x);
        t0 = r * r;
        break;
    }
    case VG_WALL_THERMAL:
        if (!pos_finite(p->t_wall))
            return VG_FAIL(VG_EINVAL, "thermal wall needs T_w > 0 (got %g)", p->t_wall);
        t0 = p->t_wall; /* NS approximation: no temperature jump at the wall. */
        break;
    default:
        return VG_FAIL(VG_EINVAL, "the reference state needs a sawtooth or thermal wall at x = 0");
    }
    const double xs = d.xi_x, ch = cosh(xs);
    out->xi_star = xs;
    out->t0 = t0;
    out->n_bar = p->n_part / (p->lx * p->ly);
    /* Eq. (2.19) in its n_bar form, p_R = n_bar T_0R (2xi* + sinh 2xi*)/(4 xi* cosh^2 xi*). */
    out->p = out->n_bar * t0 * map_denom(xs) / (4.0 * xs * ch * ch);
    out->lx = p->lx;
    out->sigma = p->sigma;
    out->sqrt_a = sqrt(vg_transport_a(p->alpha, p->sonine));
    out->wall = p->wall;
    return VG_OK;
}

double vg_refstate_T(const vg_refstate *r, double xi)
{
    return r->t0 * vg_ref_T_over_T0(r->xi_star, xi); /* Eq. (2.14) */
}

double vg_refstate_n(const vg_refstate *r, double xi)
{
    return r->p / vg_refstate_T(r, xi);
}

double vg_refstate_lambda(const vg_refstate *r, double xi)
{
    return vg_refstate_T(r, xi) / (2.0 * SQRT2 * r->sigma * r->p); /* Eq. (2.16) */
}

double vg_refstate_x(const vg_refstate *r, double xi)
{
    if (!isfinite(xi)) return NAN;
    /* docs/theory.md: x = T_0R [2xi + sinh 2xi* - sinh 2(xi* - xi)]/(8 sqrt2 sigma sqrt(a) p_R
     * cosh^2 xi*); uses p_R itself, so x(xi*) = L_x checks Eq. (2.19). */
    const double ch = cosh(r->xi_star);
    return r->t0 * map_numer(r->xi_star, xi) /
           (8.0 * SQRT2 * r->sigma * r->sqrt_a * r->p * ch * ch);
}

double vg_refstate_xi(const vg_refstate *r, double x)
{
    return vg_ref_xi_of_x(r->xi_star, x / r->lx);
}
