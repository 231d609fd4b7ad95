/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The driven 1D state of the Enskog gas (include/vibrogas/refstate.h, docs/theory.md "Dense
 * gas"): shooting on (p, T(L_x)) from the elastic wall to the vibrating one.
 *
 * Units m = v_b = 1, lengths lambda_bar = 1/(2 sqrt 2 n_bar sigma), densities r = n/n_bar,
 * pressure P = p/n_bar, heat flux Q = q/n_bar. With 1/sigma = 2 sqrt 2 n_bar:
 *   kappa0 = (2/sigma) sqrt(T/pi) = 4 sqrt 2 n_bar sqrt(T/pi)            (Eq. 2.6)
 *   eta0   = (1/(2 sigma)) sqrt(T/pi) = sqrt 2 n_bar sqrt(T/pi)           (Eq. 2.8)
 *   dT/dx  = -Q / (4 sqrt 2 sqrt(T/pi) k_eff)        (q = -k_eff kappa0 dT/dx at uniform p)
 *   dQ/dx  = -zeta* (n T)^2 / (n_bar eta0) = -zeta* (P/p*)^2 sqrt(pi) / (sqrt 2 sqrt T)
 *   dM/dx  = -r,  M(x) = int_x^L_x r dx'
 * with r p*(nu_bar r) = P/T, Q(L_x) = 0, and at x = 0 Q = P (sawtooth input p v_b, Eq. 2.12:
 * the work of the wall's normal stress, which is p whatever the density) and M = L_x. */
#include <math.h>
#include <stdlib.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_multiroots.h>
#include <gsl/gsl_odeiv2.h>

#include "vibrogas/refstate.h"

#define SQRT2 1.41421356237309504880168872420969808

typedef struct d1 {
    double alpha, lx, nu;
    vg_sonine sonine;
    double P; /* current pressure */
} d1;

/* Local density r = n/n_bar at pressure P and temperature T: r p*(nu r) = P/T. Returns 0 and the
 * coefficients at that density, or -1 past the end of the equation of state's range. */
static int local(const d1 *c, double T, double *r, vg_enskog *e)
{
    const double target = c->P / T;
    if (!(target > 0.0) || !isfinite(target)) return -1;
    if (vg_transport_enskog_at(c->alpha, c->sonine, c->nu * target, e) != VG_OK) return -1;
    *r = c->nu > 0.0 ? e->nu / c->nu : target;
    return 0;
}

/* y = (T, Q, M) as functions of s = L_x - x. */
static int rhs(double s, const double *y, double *f, void *vp)
{
    (void)s;
    const d1 *c = vp;
    const double T = y[0];
    if (!(T > 0.0)) return GSL_EBADFUNC;
    double r;
    vg_enskog e;
    if (local(c, T, &r, &e) != 0 || !(e.k_eff > 0.0)) return GSL_EBADFUNC;
    const double st = sqrt(T);
    const double pn = c->P / e.p_star; /* n T / n_bar */
    f[0] = y[1] / (4.0 * SQRT2 * st / sqrt(VG_PI) * e.k_eff);
    f[1] = e.zeta_star * pn * pn * sqrt(VG_PI) / (SQRT2 * st);
    f[2] = r;
    return GSL_SUCCESS;
}

/* Integrates from s = 0 (x = L_x) with T(L_x) = t1 to the given s values (ascending),
 * storing y there (3 per point). */
static int shoot(d1 *c, double t1, size_t k, const double *s_out, double *y_out)
{
    gsl_odeiv2_system sys = {rhs, NULL, 3, c};
    gsl_odeiv2_driver *d =
        gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-3 * c->lx, 1e-13, 1e-12);
    if (!d) return GSL_ENOMEM;
    gsl_odeiv2_driver_set_nmax(d, 200000);
    double y[3] = {t1, 0.0, 0.0}, s = 0.0;
    int rc = GSL_SUCCESS;
    for (size_t i = 0; i < k && rc == GSL_SUCCESS; ++i) {
        if (s_out[i] > s) rc = gsl_odeiv2_driver_apply(d, &s, s_out[i], y);
        for (int j = 0; j < 3; ++j)
            y_out[3 * i + j] = y[j];
    }
    gsl_odeiv2_driver_free(d);
    return rc;
}

/* Shooting residuals of (ln P, ln T(L_x)): Q(0) = P, M(0) = L_x. */
static int resid(const gsl_vector *u, void *vp, gsl_vector *f)
{
    d1 *c = vp;
    c->P = exp(gsl_vector_get(u, 0));
    const double t1 = exp(gsl_vector_get(u, 1));
    double y[3];
    if (!isfinite(c->P) || !isfinite(t1) || shoot(c, t1, 1, &c->lx, y) != GSL_SUCCESS)
        return GSL_EBADFUNC;
    gsl_vector_set(f, 0, y[1] / c->P - 1.0);
    gsl_vector_set(f, 1, y[2] / c->lx - 1.0);
    return GSL_SUCCESS;
}

/* Newton-type solve (GSL's hybrid method) from the guess u[2]; 0 on convergence. */
static int solve_at(d1 *c, double u[2])
{
    gsl_multiroot_function fn = {resid, 2, c};
    gsl_vector *x = gsl_vector_alloc(2);
    gsl_multiroot_fsolver *sv = gsl_multiroot_fsolver_alloc(gsl_multiroot_fsolver_hybrids, 2);
    if (!x || !sv) {
        gsl_vector_free(x);
        gsl_multiroot_fsolver_free(sv);
        return -1;
    }
    gsl_vector_set(x, 0, u[0]);
    gsl_vector_set(x, 1, u[1]);
    int ok = -1;
    if (gsl_multiroot_fsolver_set(sv, &fn, x) == GSL_SUCCESS) {
        for (int it = 0; it < 200; ++it) {
            if (gsl_multiroot_fsolver_iterate(sv) != GSL_SUCCESS) break;
            if (gsl_multiroot_test_residual(sv->f, 1e-12) == GSL_SUCCESS) {
                ok = 0;
                break;
            }
        }
    }
    if (ok == 0) {
        u[0] = gsl_vector_get(sv->x, 0);
        u[1] = gsl_vector_get(sv->x, 1);
        c->P = exp(u[0]);
    }
    gsl_multiroot_fsolver_free(sv);
    gsl_vector_free(x);
    return ok;
}

vg_status vg_dense1d_solve(const vg_dense1d_params *p, size_t m, double *T, double *n,
                           vg_dense1d *out)
{
    if (!p || !out) return VG_FAIL(VG_EINVAL, "dense1d: NULL argument");
    if (!(p->alpha > 0.0 && p->alpha < 1.0))
        return VG_FAIL(VG_EINVAL, "dense1d: alpha = %g, need 0 < alpha < 1", p->alpha);
    if (!(p->lx > 0.0 && p->lx <= 1e4))
        return VG_FAIL(VG_EINVAL, "dense1d: L_x/lambda_bar = %g, need (0, 1e4]", p->lx);
    if (!(p->nu >= 0.0 && p->nu < 0.8))
        return VG_FAIL(VG_EINVAL, "dense1d: area fraction %g outside [0, 0.8)", p->nu);
    if (p->sonine != VG_SONINE_FULL && p->sonine != VG_SONINE_MAXWELL)
        return VG_FAIL(VG_EINVAL, "dense1d: unknown Sonine variant %d", (int)p->sonine);
    const double a = vg_transport_a(p->alpha, p->sonine);
    if (!(a > 0.0)) return VG_FAIL(VG_EINVAL, "dense1d: a(alpha = %g) <= 0", p->alpha);
    const double xs = sqrt(a) * p->lx;
    if (!(xs <= 50.0))
        return VG_FAIL(VG_EINVAL, "dense1d: xi_x* = %g too large for shooting (at most 50)", xs);

    /* Guess: the closed-form dilute state (Eqs. 2.14, 2.19, 2.20). */
    const double e = vg_transport_e(p->alpha, p->sonine, 1.0, 1.0);
    const double t0r = (e / tanh(xs)) * (e / tanh(xs));
    const double t1 = t0r * vg_ref_T_over_T0(xs, xs);
    double u[2] = {log(vg_ref_n_over_nbar(xs, xs) * t1), log(t1)};

    gsl_error_handler_t *old = gsl_set_error_handler_off();
    d1 c = {p->alpha, p->lx, 0.0, p->sonine, 0.0};
    int rc = -1, steps = 0;
    /* Continuation in nu from the dilute state: the step doubled after a success, quartered
     * after a failure. */
    double nu_done = 0.0, step = p->nu;
    c.nu = 0.0;
    rc = solve_at(&c, u);
    while (rc == 0 && nu_done < p->nu) {
        double ut[2] = {u[0], u[1]};
        c.nu = fmin(p->nu, nu_done + step);
        if (solve_at(&c, ut) == 0) {
            u[0] = ut[0];
            u[1] = ut[1];
            nu_done = c.nu;
            ++steps;
            step *= 2.0;
        } else if ((step *= 0.25) < 1e-6 * p->nu) {
            rc = -1;
        }
    }
    if (rc != 0) {
        gsl_set_error_handler(old);
        return VG_FAIL(VG_ENOCONV,
                       "dense1d: no steady state found at alpha = %g, L_x = %g lambda_bar, nu = %g "
                       "(reached nu = %g)",
                       p->alpha, p->lx, p->nu, nu_done);
    }
    c.nu = p->nu;
    c.P = exp(u[0]);
    out->p = c.P;
    out->t1 = exp(u[1]);
    out->xi_star = xs;
    out->steps = steps;
    double y[3];
    int sr = shoot(&c, out->t1, 1, &c.lx, y);
    out->t0 = y[0];
    double r1;
    vg_enskog en;
    local(&c, out->t1, &r1, &en);
    out->nu_max = c.nu * r1;
    if (sr == GSL_SUCCESS && m >= 2 && T && n) {
        double *s = malloc(m * sizeof *s), *yy = malloc(3 * m * sizeof *yy);
        if (!s || !yy) {
            free(s);
            free(yy);
            gsl_set_error_handler(old);
            return VG_FAIL(VG_ENOMEM, "dense1d: out of memory");
        }
        for (size_t i = 0; i < m; ++i) /* s ascending = x descending */
            s[i] = p->lx * (double)i / (double)(m - 1);
        sr = shoot(&c, out->t1, m, s, yy);
        for (size_t i = 0; sr == GSL_SUCCESS && i < m; ++i) {
            size_t k = m - 1 - i;
            T[k] = yy[3 * i];
            double r;
            if (local(&c, T[k], &r, &en) != 0) sr = GSL_EBADFUNC;
            n[k] = r;
        }
        free(s);
        free(yy);
    }
    gsl_set_error_handler(old);
    if (sr != GSL_SUCCESS) return VG_FAIL(VG_ENOCONV, "dense1d: profile integration failed");
    return VG_OK;
}
