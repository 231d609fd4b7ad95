/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Public entry points of the stability module: k0, k1, f, point dispatch and the curve landmarks.
 */
#include <math.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include "stability_impl.h"

double vg_stability_k0(double xi_star)
{
    if (!(xi_star > 0.0)) return NAN;
    double ch = cosh(xi_star);
    /* Eq. (3.14) = Eq. (3.26) lower bound with cosh^3 xi* (the paper prints cosh^3 2 xi*). */
    return (2.0 * xi_star + sinh(2.0 * xi_star)) / (2.0 * sqrt(2.0) * xi_star * ch * ch * ch);
}

double vg_stability_k1(double xi_star)
{
    if (!(xi_star > 0.0)) return NAN;
    return (2.0 * xi_star + sinh(2.0 * xi_star)) / (2.0 * sqrt(2.0) * xi_star); /* Eq. (3.21) */
}

double vg_stability_f(double xi_star, double k, double xi)
{
    if (!(xi_star > 0.0)) return NAN;
    stab_prm p;
    stab_prm_init(&p, xi_star, k);
    return stab_f(&p, xi_star - xi);
}

const char *vg_stability_case_name(vg_stability_case kase)
{
    switch (kase) {
    case VG_STABILITY_CASE_A:
        return "a";
    case VG_STABILITY_CASE_B:
        return "b";
    case VG_STABILITY_CASE_C:
        return "c";
    case VG_STABILITY_CASE_EXACT:
        return "exact";
    default:
        return "none";
    }
}

vg_status vg_stability_point_eval(vg_stability_wall wall, vg_stability_method method,
                                  double xi_star, vg_stability_point *out)
{
    if (!out) return VG_FAIL(VG_EINVAL, "NULL result");
    if (!(xi_star > 0.0 && xi_star <= 20.0)) /* also rejects NaN */
        return VG_FAIL(VG_EINVAL, "xi* = %g, need 0 < xi* <= 20", xi_star);
    if (wall != VG_STABILITY_VIBRATING && wall != VG_STABILITY_THERMAL)
        return VG_FAIL(VG_EINVAL, "unknown wall %d", (int)wall);
    switch (method) {
    case VG_STABILITY_WKB:
        return stab_wkb_point(wall, xi_star, out);
    case VG_STABILITY_EXACT:
        return stab_exact_point(wall, xi_star, out);
    case VG_STABILITY_CHEBYSHEV:
        return stab_cheb_point(wall, xi_star, out);
    default:
        return VG_FAIL(VG_EINVAL, "unknown method %d", (int)method);
    }
}

/* ---- landmarks: Brent in xi* on scalar functions of xi* ---- */

typedef enum lm_fn { LM_BC, LM_TH_A, LM_TH_EXACT, LM_EXACT_AC } lm_fn;

typedef struct lm_ctx {
    lm_fn fn;
    vg_status st;
} lm_ctx;

static vg_status lm_eval(lm_fn fn, double xs, double *v)
{
    vg_status st;
    switch (fn) {
    case LM_BC: /* Eq. (3.30) with equality: case-b residual at k = k1 */
        return stab_wkb_residual(VG_STABILITY_VIBRATING, VG_STABILITY_CASE_B, xs,
                                 vg_stability_k1(xs), 0.0, v);
    case LM_TH_A: /* thermal case a at k -> 0: I(0) = pi / 2 (Eq. 3.20, q = 0) */
        return stab_wkb_residual(VG_STABILITY_THERMAL, VG_STABILITY_CASE_A, xs, 0.0,
                                 0.5 * 3.14159265358979323846, v);
    case LM_TH_EXACT: /* exact thermal: ground state at k = 0 */
        return stab_pruefer_residual(VG_STABILITY_THERMAL, xs, 0.0, v);
    case LM_EXACT_AC: { /* exact vibrating k_c = k0 */
        vg_stability_point p;
        if ((st = stab_exact_point(VG_STABILITY_VIBRATING, xs, &p)) != VG_OK) return st;
        *v = p.k_c - vg_stability_k0(xs);
        return VG_OK;
    }
    }
    return VG_FAIL(VG_EINVAL, "bad landmark function");
}

static double lm_gsl(double xs, void *vp)
{
    lm_ctx *c = vp;
    double v = NAN;
    if (c->st == VG_OK) c->st = lm_eval(c->fn, xs, &v);
    return v;
}

static vg_status lm_root(lm_fn fn, double lo, double hi, double *root)
{
    lm_ctx c = {fn, VG_OK};
    gsl_function F = {lm_gsl, &c};
    gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    if (!s) return VG_FAIL(VG_ENOMEM, "allocating the root solver");
    int rc = gsl_root_fsolver_set(s, &F, lo, hi), it = 0;
    while (rc == GSL_SUCCESS && c.st == VG_OK) {
        rc = gsl_root_fsolver_iterate(s);
        if (rc != GSL_SUCCESS || c.st != VG_OK) break;
        if (gsl_root_test_interval(gsl_root_fsolver_x_lower(s), gsl_root_fsolver_x_upper(s), 0.0,
                                   1e-12) == GSL_SUCCESS)
            break;
        if (++it > 200) rc = GSL_EMAXITER;
    }
    *root = gsl_root_fsolver_root(s);
    gsl_root_fsolver_free(s);
    if (c.st != VG_OK) return c.st;
    if (rc != GSL_SUCCESS)
        return VG_FAIL(VG_ENOCONV, "landmark %d in [%g, %g]: %s", (int)fn, lo, hi,
                       gsl_strerror(rc));
    return VG_OK;
}

/* Smallest xi* in [lo, hi] with a WKB thermal solution, by bisection on existence. */
static vg_status wkb_thermal_threshold(double lo, double hi, double *xi, double *k)
{
    vg_stability_point p;
    vg_status st;
    if ((st = stab_wkb_point(VG_STABILITY_THERMAL, lo, &p)) != VG_OK) return st;
    if (p.kase != VG_STABILITY_NONE)
        return VG_FAIL(VG_ENOCONV, "WKB thermal solution already at xi* = %g", lo);
    if ((st = stab_wkb_point(VG_STABILITY_THERMAL, hi, &p)) != VG_OK) return st;
    if (p.kase == VG_STABILITY_NONE)
        return VG_FAIL(VG_ENOCONV, "no WKB thermal solution at xi* = %g", hi);
    while (hi - lo > 1e-11) {
        double mid = 0.5 * (lo + hi);
        if ((st = stab_wkb_point(VG_STABILITY_THERMAL, mid, &p)) != VG_OK) return st;
        if (p.kase == VG_STABILITY_NONE)
            lo = mid;
        else
            hi = mid;
    }
    if ((st = stab_wkb_point(VG_STABILITY_THERMAL, hi, &p)) != VG_OK) return st;
    *xi = hi;
    *k = p.k_c;
    return VG_OK;
}

vg_status vg_stability_landmarks_eval(vg_stability_landmarks *out)
{
    if (!out) return VG_FAIL(VG_EINVAL, "NULL result");
    vg_stability_landmarks L;
    vg_status st;
    vg_stability_point p;
    int found;
    double k;
    if ((st = lm_root(LM_BC, 0.3, 0.9, &L.xi_bc)) != VG_OK) return st;
    L.delta_b_at_bc = 3.14159265358979323846 / (vg_stability_k1(L.xi_bc) * L.xi_bc);
    if ((st = stab_wkb_case_root(VG_STABILITY_VIBRATING, VG_STABILITY_CASE_C, L.xi_bc, &found,
                                 &k)) != VG_OK)
        return st;
    L.delta_c_at_bc = found ? 3.14159265358979323846 / (k * L.xi_bc) : NAN;
    if ((st = wkb_thermal_threshold(0.8, 1.4, &L.xi_th_wkb, &L.k_th_wkb)) != VG_OK) return st;
    if ((st = lm_root(LM_TH_A, 1.2, 2.0, &L.xi_th_wkb_a)) != VG_OK) return st;
    if ((st = lm_root(LM_TH_EXACT, 1.0, 1.5, &L.xi_th_exact)) != VG_OK) return st;
    if ((st = lm_root(LM_EXACT_AC, 0.4, 0.8, &L.xi_exact_ac)) != VG_OK) return st;
    const double xs = 1e-3;
    if ((st = stab_wkb_point(VG_STABILITY_VIBRATING, xs, &p)) != VG_OK) return st;
    L.wkb_small_xi = p.delta_c * xs;
    if ((st = stab_exact_point(VG_STABILITY_VIBRATING, xs, &p)) != VG_OK) return st;
    L.exact_small_xi = p.delta_c * xs;
    *out = L;
    return VG_OK;
}
