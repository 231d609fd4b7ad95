/* SPDX-License-Identifier: GPL-3.0-or-later */
/* WKB marginal points (paper Eqs. 3.14-3.30): phase integrals, pole-free conditions, largest k. */
#include <math.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_roots.h>

#include "stability_impl.h"

#define WKB_LIMIT  128
#define WKB_EPSREL 1e-12
#define N_SCAN_C   32 /* sign-change scan of case c, k from k1 down to k0 */
#define N_SCAN_A   16 /* sign-change scan of case a (vibrating), k from k0 down to 0 */

typedef struct wkb_ctx {
    stab_prm p;
    double ut; /* turning point in u = xi* - xi (case c) */
    gsl_integration_workspace *ws;
} wkb_ctx;

/* Integrands after the substitutions that make them smooth: u = base + sgn v^2. */
static double ig_a(double v, void *vp) /* I: u = xi* - v^2, sqrt(f) */
{
    const wkb_ctx *w = vp;
    double f = stab_f(&w->p, w->p.xs - v * v);
    return f > 0.0 ? 2.0 * v * sqrt(f) : 0.0;
}
static double ig_b(double v, void *vp) /* J: u = v^2, sqrt(-f) */
{
    const wkb_ctx *w = vp;
    double f = stab_f(&w->p, v * v);
    return f < 0.0 ? 2.0 * v * sqrt(-f) : 0.0;
}
static double ig_theta(double v, void *vp) /* theta: u = u_t - v^2, sqrt(f) */
{
    const wkb_ctx *w = vp;
    double f = stab_f(&w->p, w->ut - v * v);
    return f > 0.0 ? 2.0 * v * sqrt(f) : 0.0;
}
static double ig_j0(double v, void *vp) /* J0: u = u_t + v^2, sqrt(-f) */
{
    const wkb_ctx *w = vp;
    double f = stab_f(&w->p, w->ut + v * v);
    return f < 0.0 ? 2.0 * v * sqrt(-f) : 0.0;
}

static vg_status integrate(wkb_ctx *w, double (*fn)(double, void *), double vmax, double *res)
{
    if (!(vmax > 0.0)) {
        *res = 0.0;
        return VG_OK;
    }
    gsl_function F = {fn, w};
    double err;
    int rc = gsl_integration_qag(&F, 0.0, vmax, 0.0, WKB_EPSREL, WKB_LIMIT, GSL_INTEG_GAUSS21,
                                 w->ws, res, &err);
    /* GSL_EROUND: the requested tolerance is below round-off; the result is still good. */
    if (rc != GSL_SUCCESS && rc != GSL_EROUND)
        return VG_FAIL(VG_EGSL, "WKB quadrature at xi* = %g, k = %g: %s", w->p.xs, w->p.k,
                       gsl_strerror(rc));
    return VG_OK;
}

/* Turning point: f(u_t) = 0  <=>  cosh^6 u_t = 2 / (k c)^2 (closed form). */
static double turning_point(const stab_prm *p)
{
    double ch = pow(2.0 / p->kc2, 1.0 / 6.0);
    return ch <= 1.0 ? 0.0 : acosh(ch);
}

static void set_k(wkb_ctx *w, double k)
{
    stab_prm_init(&w->p, w->p.xs, k);
}

/* Classification of k (docs/stability.md, corrected Eq. 3.26). */
static vg_stability_case classify(double xs, double k)
{
    if (k <= vg_stability_k0(xs)) return VG_STABILITY_CASE_A;
    if (k >= vg_stability_k1(xs)) return VG_STABILITY_CASE_B;
    return VG_STABILITY_CASE_C;
}

/* Residual of the WKB condition of case @p kase (pole-free forms of docs/stability.md). */
typedef struct wkb_root {
    wkb_ctx *w;
    vg_stability_wall wall;
    vg_stability_case kase;
    double target; /* thermal case a: I = target */
    vg_status st;
} wkb_root;

static vg_status residual(wkb_root *r, double k, double *res)
{
    wkb_ctx *w = r->w;
    vg_status st;
    set_k(w, k);
    const stab_prm *p = &w->p;
    double f0 = stab_f(p, p->xs); /* f at xi = 0 */
    switch (r->kase) {
    case VG_STABILITY_CASE_A: { /* Eqs. 3.18 (vibrating), 3.19-3.20 (thermal) */
        double I;
        if ((st = integrate(w, ig_a, sqrt(p->xs), &I)) != VG_OK) return st;
        if (r->wall == VG_STABILITY_THERMAL) {
            *res = I - r->target;
        } else {
            double g0 = sqrt(fmax(f0, 0.0));
            *res = g0 * g0 * g0 * sin(I) - p->s * cos(I);
        }
        return VG_OK;
    }
    case VG_STABILITY_CASE_B: { /* Eq. 3.24 (vibrating only) */
        double J;
        if ((st = integrate(w, ig_b, sqrt(p->xs), &J)) != VG_OK) return st;
        double h0 = sqrt(fmax(-f0, 0.0));
        *res = h0 * h0 * h0 * tanh(J) - p->s;
        return VG_OK;
    }
    case VG_STABILITY_CASE_C: { /* Eqs. 3.27 (vibrating), 3.29 (thermal) */
        double th, j0;
        w->ut = fmin(turning_point(p), p->xs);
        if ((st = integrate(w, ig_theta, sqrt(w->ut), &th)) != VG_OK) return st;
        if ((st = integrate(w, ig_j0, sqrt(p->xs - w->ut), &j0)) != VG_OK) return st;
        double B = th - 0.25 * 3.14159265358979323846;
        double e = 0.5 * exp(-2.0 * j0);
        if (r->wall == VG_STABILITY_THERMAL) {
            *res = sin(B) - e * cos(B);
        } else {
            double h0 = sqrt(fmax(-f0, 0.0)), h03 = h0 * h0 * h0;
            *res = sin(B) * (p->s - h03) - e * cos(B) * (p->s + h03);
        }
        return VG_OK;
    }
    default:
        return VG_FAIL(VG_EINVAL, "bad WKB case %d", (int)r->kase);
    }
}

static double residual_gsl(double k, void *vp)
{
    wkb_root *r = vp;
    double res = NAN;
    if (r->st == VG_OK) r->st = residual(r, k, &res);
    return res;
}

/* Brent on [lo, hi] (a sign change is known). */
static vg_status brent(wkb_root *r, double lo, double hi, double *root)
{
    gsl_function F = {residual_gsl, r};
    gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    if (!s) return VG_FAIL(VG_ENOMEM, "allocating the root solver");
    int rc = gsl_root_fsolver_set(s, &F, lo, hi);
    int it = 0;
    while (rc == GSL_SUCCESS && it++ < 200) {
        rc = gsl_root_fsolver_iterate(s);
        if (rc != GSL_SUCCESS || r->st != VG_OK) break;
        rc = gsl_root_test_interval(gsl_root_fsolver_x_lower(s), gsl_root_fsolver_x_upper(s), 0.0,
                                    1e-14);
        if (rc == GSL_SUCCESS) break;
        rc = GSL_SUCCESS; /* GSL_CONTINUE */
        if (it >= 200) rc = GSL_EMAXITER;
    }
    *root = gsl_root_fsolver_root(s);
    gsl_root_fsolver_free(s);
    if (r->st != VG_OK) return r->st;
    if (rc != GSL_SUCCESS)
        return VG_FAIL(VG_ENOCONV, "WKB root in k in [%g, %g] at xi* = %g: %s", lo, hi, r->w->p.xs,
                       gsl_strerror(rc));
    return VG_OK;
}

/*
 * Largest root of the residual on [lo, hi]: scan from hi downwards on n
 * intervals and refine the first sign change. *found = 0 if none.
 */
static vg_status largest_root(wkb_root *r, double lo, double hi, int n, int *found, double *k)
{
    vg_status st;
    double kh = hi, rh;
    *found = 0;
    if ((st = residual(r, kh, &rh)) != VG_OK) return st;
    if (rh == 0.0) {
        *found = 1;
        *k = kh;
        return VG_OK;
    }
    for (int j = 1; j <= n; ++j) {
        double kl = j == n ? lo : hi - (hi - lo) * (double)j / (double)n, rl;
        if ((st = residual(r, kl, &rl)) != VG_OK) return st;
        if (rl == 0.0) {
            *found = 1;
            *k = kl;
            return VG_OK;
        }
        if ((rl < 0.0) != (rh < 0.0)) {
            *found = 1;
            return brent(r, kl, kh, k);
        }
        kh = kl;
        rh = rl;
    }
    return VG_OK;
}

/* Case b (vibrating): residual increases with k (h and J do), so one root at most. */
static vg_status case_b(wkb_root *r, double k1, int *found, double *k)
{
    vg_status st;
    double r1, hi = k1, rh;
    *found = 0;
    if ((st = residual(r, k1, &r1)) != VG_OK) return st;
    if (r1 > 0.0) /* Eq. (3.30) violated: no case-b solution */
        return VG_OK;
    if (r1 == 0.0) {
        *found = 1;
        *k = k1;
        return VG_OK;
    }
    do { /* residual -> +inf as k -> inf (h0^3 grows like k^3) */
        hi *= 2.0;
        if ((st = residual(r, hi, &rh)) != VG_OK) return st;
    } while (rh <= 0.0 && hi < 1e6 * k1);
    if (rh <= 0.0)
        return VG_FAIL(VG_ENOCONV, "no upper bracket for the case-b root at xi* = %g", r->w->p.xs);
    *found = 1;
    return brent(r, k1, hi, k);
}

/* Thermal case a: I(k) decreases with k; the largest root has the smallest (2q+1) pi/2 >= I(k0). */
static vg_status case_a_thermal(wkb_root *r, double k0, int *found, double *k)
{
    vg_status st;
    double pi = 3.14159265358979323846, i0, ik0;
    *found = 0;
    r->target = 0.0;
    if ((st = residual(r, k0, &ik0)) != VG_OK || (st = residual(r, 0.0, &i0)) != VG_OK) return st;
    double q = ceil((ik0 - 0.5 * pi) / pi);
    r->target = (q + 0.5) * pi;
    if (r->target > i0) /* I(0) = sqrt2 gd(xi*) is below the first admissible phase */
        return VG_OK;
    *found = 1;
    if (r->target == ik0) {
        *k = k0;
        return VG_OK;
    }
    return brent(r, 0.0, k0, k);
}

/* Largest root in one case (the search of stab_wkb_point restricted to @p kase). */
vg_status stab_wkb_case_root(vg_stability_wall wall, vg_stability_case kase, double xs, int *found,
                             double *k)
{
    wkb_ctx w;
    stab_prm_init(&w.p, xs, 0.0);
    w.ut = 0.0;
    w.ws = gsl_integration_workspace_alloc(WKB_LIMIT);
    if (!w.ws) return VG_FAIL(VG_ENOMEM, "allocating a quadrature workspace");
    wkb_root r = {&w, wall, kase, 0.0, VG_OK};
    double k0 = vg_stability_k0(xs), k1 = vg_stability_k1(xs);
    vg_status st = VG_OK;
    *found = 0;
    *k = NAN;
    switch (kase) {
    case VG_STABILITY_CASE_B: /* Eq. 3.25: never for the thermal wall */
        if (wall == VG_STABILITY_VIBRATING) st = case_b(&r, k1, found, k);
        break;
    case VG_STABILITY_CASE_C:
        st = largest_root(&r, k0, k1, N_SCAN_C, found, k);
        break;
    case VG_STABILITY_CASE_A:
        if (wall == VG_STABILITY_THERMAL)
            st = case_a_thermal(&r, k0, found, k);
        else
            st = largest_root(&r, 0.0, k0, N_SCAN_A, found, k);
        break;
    default:
        st = VG_FAIL(VG_EINVAL, "bad WKB case %d", (int)kase);
    }
    gsl_integration_workspace_free(w.ws);
    return st;
}

vg_status stab_wkb_residual(vg_stability_wall wall, vg_stability_case kase, double xs, double k,
                            double target, double *res)
{
    wkb_ctx w;
    stab_prm_init(&w.p, xs, k);
    w.ut = 0.0;
    w.ws = gsl_integration_workspace_alloc(WKB_LIMIT);
    if (!w.ws) return VG_FAIL(VG_ENOMEM, "allocating a quadrature workspace");
    wkb_root r = {&w, wall, kase, target, VG_OK};
    vg_status st = residual(&r, k, res);
    gsl_integration_workspace_free(w.ws);
    return st;
}

vg_status stab_wkb_point(vg_stability_wall wall, double xs, vg_stability_point *out)
{
    /* Paper's order (Sec. 3, after Eq. 3.29): case b (vibrating only), then c, then a,
     * i.e. descending k; the first solution found is the largest k. */
    static const vg_stability_case order[3] = {VG_STABILITY_CASE_B, VG_STABILITY_CASE_C,
                                               VG_STABILITY_CASE_A};
    for (int i = 0; i < 3; ++i) {
        int found = 0;
        double k = NAN;
        vg_status st = stab_wkb_case_root(wall, order[i], xs, &found, &k);
        if (st != VG_OK) return st;
        if (found) {
            stab_point_set(out, xs, k, order[i]);
            return VG_OK;
        }
    }
    stab_point_set(out, xs, 0.0, VG_STABILITY_NONE);
    return VG_OK;
}

/* ---- integrals for the public API (and the qaws cross-check) ---- */

/* -df/du at the turning point: the limit of f / (u_t - u) as u -> u_t (f' from Eq. 3.13). */
static double slope_at_turning_point(const wkb_ctx *w)
{
    double ch = cosh(w->ut);
    return 4.0 * tanh(w->ut) * (1.0 / (ch * ch) + w->p.kc2 * ch * ch * ch * ch);
}
static double w_theta(double u, void *vp) /* sqrt f = sqrt(u_t - u) * w(u) */
{
    const wkb_ctx *w = vp;
    double d = w->ut - u;
    return sqrt(d > 0.0 ? fmax(stab_f(&w->p, u), 0.0) / d : slope_at_turning_point(w));
}
static double w_j0(double u, void *vp) /* sqrt(-f) = sqrt(u - u_t) * w(u) */
{
    const wkb_ctx *w = vp;
    double d = u - w->ut;
    return sqrt(d > 0.0 ? fmax(-stab_f(&w->p, u), 0.0) / d : slope_at_turning_point(w));
}
static double w_plain_g(double u, void *vp)
{
    return sqrt(fmax(stab_f(&((const wkb_ctx *)vp)->p, u), 0.0));
}
static double w_plain_h(double u, void *vp)
{
    return sqrt(fmax(-stab_f(&((const wkb_ctx *)vp)->p, u), 0.0));
}

static vg_status qaws_int(wkb_ctx *w, double (*fn)(double, void *), double a, double b,
                          double alpha, double beta, double *res)
{
    if (!(b > a)) {
        *res = 0.0;
        return VG_OK;
    }
    gsl_function F = {fn, w};
    double err;
    int rc;
    if (alpha == 0.0 && beta == 0.0) {
        rc = gsl_integration_qags(&F, a, b, 0.0, 1e-11, WKB_LIMIT, w->ws, res, &err);
    } else {
        gsl_integration_qaws_table *t = gsl_integration_qaws_table_alloc(alpha, beta, 0, 0);
        if (!t) return VG_FAIL(VG_ENOMEM, "allocating a qaws table");
        rc = gsl_integration_qaws(&F, a, b, t, 0.0, 1e-11, WKB_LIMIT, w->ws, res, &err);
        gsl_integration_qaws_table_free(t);
    }
    if (rc != GSL_SUCCESS && rc != GSL_EROUND)
        return VG_FAIL(VG_EGSL, "qaws at xi* = %g, k = %g: %s", w->p.xs, w->p.k, gsl_strerror(rc));
    return VG_OK;
}

vg_status vg_stability_wkb_integrals_eval(double xi_star, double k, int use_qaws,
                                          vg_stability_wkb_integrals *out)
{
    if (!out || !(xi_star > 0.0 && xi_star <= 20.0) || !(k >= 0.0 && isfinite(k)))
        return VG_FAIL(VG_EINVAL, "WKB integrals need 0 < xi* <= 20 and k >= 0, got %g, %g",
                       xi_star, k);
    wkb_ctx w;
    stab_prm_init(&w.p, xi_star, k);
    w.ut = 0.0;
    w.ws = gsl_integration_workspace_alloc(WKB_LIMIT);
    if (!w.ws) return VG_FAIL(VG_ENOMEM, "allocating a quadrature workspace");
    vg_stability_wkb_integrals r = {classify(xi_star, k), NAN, NAN, NAN, NAN, NAN, NAN};
    double f0 = stab_f(&w.p, xi_star);
    vg_status st = VG_OK;
    r.g0h0 = sqrt(fabs(f0));
    switch (r.kase) {
    case VG_STABILITY_CASE_A:
        st = use_qaws ? qaws_int(&w, w_plain_g, 0.0, xi_star, 0.0, 0.0, &r.I)
                      : integrate(&w, ig_a, sqrt(xi_star), &r.I);
        break;
    case VG_STABILITY_CASE_B:
        st = use_qaws ? qaws_int(&w, w_plain_h, 0.0, xi_star, 0.0, 0.0, &r.J)
                      : integrate(&w, ig_b, sqrt(xi_star), &r.J);
        break;
    default:
        w.ut = fmin(turning_point(&w.p), xi_star);
        r.xi_t = xi_star - w.ut;
        if (use_qaws) {
            st = qaws_int(&w, w_theta, 0.0, w.ut, 0.0, 0.5, &r.theta);
            if (st == VG_OK) st = qaws_int(&w, w_j0, w.ut, xi_star, 0.5, 0.0, &r.J0);
        } else {
            st = integrate(&w, ig_theta, sqrt(w.ut), &r.theta);
            if (st == VG_OK) st = integrate(&w, ig_j0, sqrt(xi_star - w.ut), &r.J0);
        }
        break;
    }
    gsl_integration_workspace_free(w.ws);
    if (st == VG_OK) *out = r;
    return st;
}
