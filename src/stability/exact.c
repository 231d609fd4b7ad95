/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Exact marginal points by Pruefer-angle shooting (GSL odeiv2 rk8pd + Brent), and the mode shape. */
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
    gsl_odeiv2_driver_reset_hstart(d, 1e-3 * p->xs);
    int rc = gsl_odeiv2_driver_apply(d, &u, p->xs, y);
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
    s->d = gsl_odeiv2_driver_alloc_y_new(&s->sys, gsl_odeiv2_step_rk8pd, 1e-3 * xs,
                                         PRUEFER_EPSABS, 0.0);
    if (!s->d)
        return VG_FAIL(VG_ENOMEM, "allocating an ODE driver");
    gsl_odeiv2_driver_set_nmax(s->d, 1000000);
    return VG_OK;
}

static vg_status shoot_res(shoot *s, double k, double *res)
{
    stab_prm_init(&s->p, s->p.xs, k);
    double w = NAN;
    vg_status st = pruefer_end(&s->p, s->d, &w);
    if (st != VG_OK)
        return st;
    *res = w - target(s->wall, s->p.xs);
    return VG_OK;
}

static double shoot_gsl(double k, void *vp)
{
    shoot *s = vp;
    double r = NAN;
    if (s->st == VG_OK)
        s->st = shoot_res(s, k, &r);
    return r;
}

vg_status stab_pruefer_residual(vg_stability_wall wall, double xs, double k, double *res)
{
    shoot s;
    vg_status st = shoot_init(&s, wall, xs);
    if (st != VG_OK)
        return st;
    st = shoot_res(&s, k, res);
    gsl_odeiv2_driver_free(s.d);
    return st;
}

vg_status stab_exact_point(vg_stability_wall wall, double xs, vg_stability_point *out)
{
    shoot s;
    vg_status st = shoot_init(&s, wall, xs);
    if (st != VG_OK)
        return st;
    /* No root for k >= k1 (physics.md 4.5, item 1): bracket [0, k1]. */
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
        if (rc != GSL_SUCCESS || s.st != VG_OK)
            break;
        if (gsl_root_test_interval(gsl_root_fsolver_x_lower(rs), gsl_root_fsolver_x_upper(rs),
                                   0.0, 1e-13) == GSL_SUCCESS)
            break;
        if (++it > 200)
            rc = GSL_EMAXITER;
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

/* Linear ODE in u: y = (phi, dphi/du), phi_uu = -f phi. */
static int mode_rhs(double u, const double y[], double dydu[], void *vp)
{
    const stab_prm *p = vp;
    dydu[0] = y[1];
    dydu[1] = -stab_f(p, u) * y[0];
    return GSL_SUCCESS;
}

vg_status vg_stability_mode(double xi_star, double k, size_t n, const double *xi, double *phi,
                            double *dphi)
{
    if (!(xi_star > 0.0 && xi_star <= 20.0) || !(k >= 0.0 && isfinite(k)) || (n && (!xi || !phi)))
        return VG_FAIL(VG_EINVAL, "mode needs 0 < xi* <= 20, k >= 0 and arrays, got %g, %g",
                       xi_star, k);
    for (size_t i = 0; i < n; ++i)
        if (!(xi[i] >= 0.0 && xi[i] <= xi_star))
            return VG_FAIL(VG_EINVAL, "mode point xi = %g outside [0, %g]", xi[i], xi_star);
    size_t *idx = malloc((n ? n : 1) * sizeof *idx);
    if (!idx)
        return VG_FAIL(VG_ENOMEM, "mode: %zu points", n);
    /* Insertion sort by descending xi (no global state: thread-safe). */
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
    gsl_odeiv2_system sys = {mode_rhs, NULL, 2, &p};
    gsl_odeiv2_driver *d =
        gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-3 * xi_star, 1e-14, 1e-12);
    if (!d) {
        free(idx);
        return VG_FAIL(VG_ENOMEM, "allocating an ODE driver");
    }
    gsl_odeiv2_driver_set_nmax(d, 1000000);
    double u = 0.0, y[2] = {1.0, 0.0};
    vg_status st = VG_OK;
    for (size_t m = 0; m < n; ++m) {
        size_t i = idx[m];
        double ui = xi_star - xi[i];
        if (ui > u) {
            int rc = gsl_odeiv2_driver_apply(d, &u, ui, y);
            if (rc != GSL_SUCCESS) {
                st = VG_FAIL(VG_EGSL, "mode integration at xi* = %g, k = %g: %s", xi_star, k,
                             gsl_strerror(rc));
                break;
            }
        }
        phi[i] = y[0];
        if (dphi)
            dphi[i] = -y[1]; /* d/dxi = -d/du */
    }
    gsl_odeiv2_driver_free(d);
    free(idx);
    return st;
}
