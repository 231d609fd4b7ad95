/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Exact marginal points by Pruefer-angle shooting (GSL odeiv2 rk8pd + Brent), and the mode shape.
 */
#include <math.h>
#include <stdlib.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <gsl/gsl_roots.h>

#include "stability_impl.h"

#define PRUEFER_EPSABS 1e-11

/*
 * Pruefer angle: phi = rho sin w, dphi/dxi = rho cos w, so that
 * dw/dxi = cos^2 w + f sin^2 w. We integrate in u = xi* - xi from u = 0
 * (phi = 1, phi' = 0: w = pi/2) to u = xi* (xi = 0). By Sturm comparison
 * w(xi = 0; k) increases strictly with k (f decreases with k), so each
 * boundary condition at xi = 0 has exactly one root per branch w = w_T - n pi;
 * the nodeless (ground-state) mode, largest k, is w = w_T:
 *   vibrating: phi'/phi = tanh xi*, phi > 0 -> w_T = atan(1 / tanh xi*) in (0, pi/2);
 *   thermal:   phi = 0, phi' > 0       -> w_T = 0.
 */
static int pruefer_rhs(double u, const double y[], double dydu[], void *vp)
{
    const stab_prm *p = vp;
    double sw = sin(y[0]), cw = cos(y[0]);
    dydu[0] = -(cw * cw + stab_f(p, u) * sw * sw);
    return GSL_SUCCESS;
}

static vg_status pruefer_end(const stab_prm *p, gsl_odeiv2_driver *d, double *w_end)
{
    double u = 0.0, y[1] = {0.5 * 3.14159265358979323846};
    gsl_odeiv2_driver_reset(d);
    gsl_odeiv2_driver_reset_hstart(d, 1e-3 * p->lu);
    int rc = gsl_odeiv2_driver_apply(d, &u, p->lu, y);
    if (rc != GSL_SUCCESS)
        return VG_FAIL(VG_EGSL, "Pruefer shooting at xi* = %g, k = %g: %s", p->xs, p->k,
                       gsl_strerror(rc));
    *w_end = y[0];
    return VG_OK;
}

static double target(vg_stability_wall wall, double xs)
{
    return wall == VG_STABILITY_THERMAL ? 0.0 : atan(1.0 / tanh(xs));
}

typedef struct shoot {
    stab_prm p;
    vg_stability_wall wall;
    gsl_odeiv2_system sys;
    gsl_odeiv2_driver *d;
    vg_status st;
} shoot;

static vg_status shoot_init(shoot *s, vg_stability_wall wall, double xs)
{
    stab_prm_init(&s->p, xs, 0.0);
    s->wall = wall;
    s->st = VG_OK;
    s->sys = (gsl_odeiv2_system){pruefer_rhs, NULL, 1, &s->p};
    s->d = gsl_odeiv2_driver_alloc_y_new(&s->sys, gsl_odeiv2_step_rk8pd, 1e-3 * xs, PRUEFER_EPSABS,
                                         0.0);
    if (!s->d) return VG_FAIL(VG_ENOMEM, "allocating an ODE driver");
    gsl_odeiv2_driver_set_nmax(s->d, 1000000);
    return VG_OK;
}

static vg_status shoot_res(shoot *s, double k, double *res)
{
    stab_prm_init(&s->p, s->p.xs, k);
    double w = NAN;
    vg_status st = pruefer_end(&s->p, s->d, &w);
    if (st != VG_OK) return st;
    *res = w - target(s->wall, s->p.xs);
    return VG_OK;
}

static double shoot_gsl(double k, void *vp)
{
    shoot *s = vp;
    double r = NAN;
    if (s->st == VG_OK) s->st = shoot_res(s, k, &r);
    return r;
}

vg_status stab_pruefer_residual(vg_stability_wall wall, double xs, double k, double *res)
{
    shoot s;
    vg_status st = shoot_init(&s, wall, xs);
    if (st != VG_OK) return st;
    st = shoot_res(&s, k, res);
    gsl_odeiv2_driver_free(s.d);
    return st;
}

vg_status stab_exact_point(vg_stability_wall wall, double xs, vg_stability_point *out)
{
    shoot s;
    vg_status st = shoot_init(&s, wall, xs);
    if (st != VG_OK) return st;
    /* No root for k >= k1 (docs/stability.md, item 1): bracket [0, k1]. */
    double lo = 0.0, hi = vg_stability_k1(xs), rlo, rhi;
    if ((st = shoot_res(&s, lo, &rlo)) != VG_OK || (st = shoot_res(&s, hi, &rhi)) != VG_OK)
        goto done;
    if (!(rhi > 0.0)) {
        st = VG_FAIL(VG_EPHYS, "Pruefer residual not positive at k1 (xi* = %g): %g", xs, rhi);
        goto done;
    }
    if (rlo >= 0.0) { /* the ground state has k^2 <= 0: no neutral mode */
        stab_point_set(out, xs, 0.0, VG_STABILITY_NONE);
        goto done;
    }
    gsl_function F = {shoot_gsl, &s};
    gsl_root_fsolver *rs = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    if (!rs) {
        st = VG_FAIL(VG_ENOMEM, "allocating the root solver");
        goto done;
    }
    int rc = gsl_root_fsolver_set(rs, &F, lo, hi), it = 0;
    while (rc == GSL_SUCCESS && s.st == VG_OK) {
        rc = gsl_root_fsolver_iterate(rs);
        if (rc != GSL_SUCCESS || s.st != VG_OK) break;
        if (gsl_root_test_interval(gsl_root_fsolver_x_lower(rs), gsl_root_fsolver_x_upper(rs), 0.0,
                                   1e-13) == GSL_SUCCESS)
            break;
        if (++it > 200) rc = GSL_EMAXITER;
    }
    double k = gsl_root_fsolver_root(rs);
    gsl_root_fsolver_free(rs);
    if (s.st != VG_OK)
        st = s.st;
    else if (rc != GSL_SUCCESS)
        st = VG_FAIL(VG_ENOCONV, "exact root in k at xi* = %g: %s", xs, gsl_strerror(rc));
    else
        stab_point_set(out, xs, k, VG_STABILITY_CASE_EXACT);
done:
    gsl_odeiv2_driver_free(s.d);
    return st;
}

/* Linear ODE in u: y = (phi, dphi/du), phi_uu = -f phi (forward part, oscillatory side). */
static int mode_rhs(double u, const double y[], double dydu[], void *vp)
{
    const stab_prm *p = vp;
    dydu[0] = y[1];
    dydu[1] = -stab_f(p, u) * y[0];
    return GSL_SUCCESS;
}

/* Log-Pruefer ODE in u: y = (w, ln rho), phi = rho sin w, dphi/dxi = rho cos w. Used from the
 * driving wall inwards, where the mode grows by exp(int h): ln rho cannot overflow. */
static int logpruefer_rhs(double u, const double y[], double dydu[], void *vp)
{
    const stab_prm *p = vp;
    double f = stab_f(p, u), sw = sin(y[0]), cw = cos(y[0]);
    dydu[0] = -(cw * cw + f * sw * sw);
    dydu[1] = -(1.0 - f) * sw * cw;
    return GSL_SUCCESS;
}

vg_status vg_stability_mode(vg_stability_wall wall, double xi_star, double k, size_t n,
                            const double *xi, double *phi, double *dphi, double *mismatch)
{
    if (!(xi_star > 0.0 && xi_star <= 20.0) || !(k >= 0.0 && isfinite(k)) || (n && (!xi || !phi)) ||
        (wall != VG_STABILITY_VIBRATING && wall != VG_STABILITY_THERMAL))
        return VG_FAIL(VG_EINVAL, "mode needs a wall, 0 < xi* <= 20, k >= 0 and arrays, got %g, %g",
                       xi_star, k);
    for (size_t i = 0; i < n; ++i)
        if (!(xi[i] >= 0.0 && xi[i] <= xi_star))
            return VG_FAIL(VG_EINVAL, "mode point xi = %g outside [0, %g]", xi[i], xi_star);
    size_t *idx = malloc((n ? n : 1) * sizeof *idx);
    if (!idx) return VG_FAIL(VG_ENOMEM, "mode: %zu points", n);
    /* Insertion sort by ascending u = xi* - xi. */
    for (size_t i = 0; i < n; ++i) {
        size_t j = i;
        while (j > 0 && xi[idx[j - 1]] < xi[i]) {
            idx[j] = idx[j - 1];
            --j;
        }
        idx[j] = i;
    }
    stab_prm p;
    stab_prm_init(&p, xi_star, k);
    /* Matching point: the turning point (clamped), where the mode is O(1) and nodeless. */
    double um = p.kc2 > 0.0 ? pow(2.0 / p.kc2, 1.0 / 6.0) : INFINITY;
    um = um <= 1.0 ? 0.0 : fmin(acosh(um), p.lu);
    gsl_odeiv2_system fs = {mode_rhs, NULL, 2, &p}, bs = {logpruefer_rhs, NULL, 2, &p};
    gsl_odeiv2_driver *df =
        gsl_odeiv2_driver_alloc_y_new(&fs, gsl_odeiv2_step_rk8pd, 1e-3 * p.lu, 1e-14, 1e-12);
    gsl_odeiv2_driver *db =
        gsl_odeiv2_driver_alloc_y_new(&bs, gsl_odeiv2_step_rk8pd, -1e-3 * p.lu, 1e-13, 1e-13);
    vg_status st = VG_OK;
    if (!df || !db) {
        st = VG_FAIL(VG_ENOMEM, "allocating an ODE driver");
        goto done;
    }
    gsl_odeiv2_driver_set_nmax(df, 1000000);
    gsl_odeiv2_driver_set_nmax(db, 1000000);
    /* Forward part from the elastic wall: phi = 1, phi' = 0, up to u_m. */
    double u = 0.0, y[2] = {1.0, 0.0};
    size_t m = 0;
    for (; m < n && xi_star - xi[idx[m]] <= um; ++m) {
        double ui = xi_star - xi[idx[m]];
        int rc = ui > u ? gsl_odeiv2_driver_apply(df, &u, ui, y) : GSL_SUCCESS;
        if (rc != GSL_SUCCESS) {
            st = VG_FAIL(VG_EGSL, "mode (forward) at xi* = %g, k = %g: %s", xi_star, k,
                         gsl_strerror(rc));
            goto done;
        }
        phi[idx[m]] = y[0];
        if (dphi) dphi[idx[m]] = -y[1]; /* d/dxi = -d/du */
    }
    if (um > u) {
        int rc = gsl_odeiv2_driver_apply(df, &u, um, y);
        if (rc != GSL_SUCCESS) {
            st = VG_FAIL(VG_EGSL, "mode (forward) at xi* = %g, k = %g: %s", xi_star, k,
                         gsl_strerror(rc));
            goto done;
        }
    }
    /* Backward part from the driving wall (or from the cut u = lu, where the mode is below
     * exp(-29) of its maximum and any condition gives the same solution, see stability_impl.h),
     * inwards to u_m: the mode grows in this direction, so the integration is stable. The tail
     * points (u > u_m) are visited in descending u; their (w, ln rho) go to phi/dphi for now. */
    double w0 = wall == VG_STABILITY_THERMAL ? 0.0 : atan(1.0 / p.t);
    double ub = p.lu, yb[2] = {w0, 0.0};
    double *lr = malloc((n - m + 1) * sizeof *lr); /* ln rho of the tail points */
    if (!lr) {
        st = VG_FAIL(VG_ENOMEM, "mode: %zu points", n);
        goto done;
    }
    for (size_t q = n; q-- > m;) {
        size_t i = idx[q];
        double ui = xi_star - xi[i];
        if (ui > p.lu) { /* beyond the cut: the mode is negligible there */
            lr[q - m] = -INFINITY;
            phi[i] = 0.0;
            continue;
        }
        int rc = ui < ub ? gsl_odeiv2_driver_apply(db, &ub, ui, yb) : GSL_SUCCESS;
        if (rc != GSL_SUCCESS) {
            free(lr);
            st = VG_FAIL(VG_EGSL, "mode (backward) at xi* = %g, k = %g: %s", xi_star, k,
                         gsl_strerror(rc));
            goto done;
        }
        lr[q - m] = yb[1];
        phi[i] = yb[0]; /* the angle, converted below */
    }
    if (um < ub) {
        int rc = gsl_odeiv2_driver_apply(db, &ub, um, yb);
        if (rc != GSL_SUCCESS) {
            free(lr);
            st = VG_FAIL(VG_EGSL, "mode (backward) at xi* = %g, k = %g: %s", xi_star, k,
                         gsl_strerror(rc));
            goto done;
        }
    }
    /* Scale the backward solution to phi(u_m) of the forward one. */
    double sb = sin(yb[0]), cb = cos(yb[0]);
    double lnS = log(fabs(y[0])) - yb[1] - log(fabs(sb));
    double sgn = (y[0] < 0.0) != (sb < 0.0) ? -1.0 : 1.0;
    if (mismatch) /* jump of the log-derivative (dphi/dxi) / phi at u_m, relative */
        *mismatch = fabs(-y[1] / y[0] - cb / sb) / fmax(1.0, fabs(cb / sb));
    for (size_t q = m; q < n; ++q) {
        size_t i = idx[q];
        double r = sgn * exp(lr[q - m] + lnS), w = phi[i];
        phi[i] = isfinite(lr[q - m]) ? r * sin(w) : 0.0;
        if (dphi) dphi[i] = isfinite(lr[q - m]) ? r * cos(w) : 0.0;
    }
    free(lr);
done:
    gsl_odeiv2_driver_free(df);
    gsl_odeiv2_driver_free(db);
    free(idx);
    return st;
}
