/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private helpers of the stability module: the coefficient f of Eq. (3.13) in u = xi* - xi. */
#ifndef VG_STABILITY_IMPL_H
#define VG_STABILITY_IMPL_H

#include <math.h>

#include "vibrogas/stability.h"

/*
 * Parameters of one (xi*, k) problem. We work in u = xi* - xi (u = 0 is the
 * elastic wall, u = xi* the driving wall), where
 *   K(u) = c cosh^2 u,  c = 4 xi* / (2 xi* + sinh 2 xi*)          (Eq. 3.13)
 *   f(u) = 2 / cosh^2 u - k^2 c^2 cosh^4 u,
 * f decreases in u, so in xi it increases (paper, below Eq. 3.13).
 */
typedef struct stab_prm {
    double xs;  /* xi* */
    double c;   /* K(u) / cosh^2 u */
    double k;   /* separation constant */
    double kc2; /* (k c)^2 */
    double t;   /* tanh xi* (Robin coefficient of Eq. 3.7) */
    double s;   /* 3 tanh xi* / cosh^2 xi*: WKB amplitude term at xi = 0 (docs/stability.md) */
    double lu;  /* length in u the exact solvers integrate over: min(xi*, STAB_U_TRUNC) */
} stab_prm;

/*
 * Exact solvers cut the domain at u = STAB_U_TRUNC when xi* is larger. In
 * u, f depends on xi* only through k c, and for xi* >= 3 the neutral mode is
 * evanescent beyond u ~ 0.8 with int h > 29 up to u = 3.5 (k c -> 0.5656):
 * the driving-wall condition then changes k c by a relative amount of order
 * exp(-2 int h) < 1e-60, far below round-off (docs/stability.md).
 */
#define STAB_U_TRUNC 3.5

static inline void stab_prm_init(stab_prm *p, double xs, double k)
{
    double ch = cosh(xs);
    p->xs = xs;
    p->c = 4.0 * xs / (2.0 * xs + sinh(2.0 * xs));
    p->k = k;
    p->kc2 = (k * p->c) * (k * p->c);
    p->t = tanh(xs);
    p->s = 3.0 * p->t / (ch * ch);
    p->lu = xs < STAB_U_TRUNC ? xs : STAB_U_TRUNC;
}

/* f at u = xi* - xi. */
static inline double stab_f(const stab_prm *p, double u)
{
    double ch2 = cosh(u);
    ch2 *= ch2;
    return 2.0 / ch2 - p->kc2 * ch2 * ch2;
}

/*
 * Chebyshev differentiation matrix (Trefethen, Spectral Methods in MATLAB, cheb.m) on the N + 1
 * Gauss-Lobatto nodes s_j = len (1 + cos(pi j / N)) / 2 of [0, len] (j = 0 is s = len), as
 * d/ds, row-major (N + 1)^2 in @p D; the diagonal is the negative row sum.
 */
void stab_cheb_diff(size_t N, double len, double *D);

/* Solvers, one per file (wkb.c, exact.c, chebyshev.c). xs is validated by the caller. */
vg_status stab_wkb_point(vg_stability_wall wall, double xs, vg_stability_point *out);
vg_status stab_exact_point(vg_stability_wall wall, double xs, vg_stability_point *out);
vg_status stab_cheb_point(vg_stability_wall wall, double xs, vg_stability_point *out);
/* Largest WKB root restricted to one case; *found = 0 if none. */
vg_status stab_wkb_case_root(vg_stability_wall wall, vg_stability_case kase, double xs, int *found,
                             double *k);
/* WKB residual of @p kase at (xs, k); @p target is the phase for the thermal case a. */
vg_status stab_wkb_residual(vg_stability_wall wall, vg_stability_case kase, double xs, double k,
                            double target, double *res);
/* Exact (Pruefer) residual omega(xi = 0; k) - target; increasing in k. */
vg_status stab_pruefer_residual(vg_stability_wall wall, double xs, double k, double *res);

/* Fills a finite point from k (k > 0) or a "none" point. */
static inline void stab_point_set(vg_stability_point *out, double xs, double k,
                                  vg_stability_case kase)
{
    out->xi_star = xs;
    if (kase == VG_STABILITY_NONE || !(k > 0.0)) {
        out->k_c = out->xi_y = out->delta_c = NAN;
        out->kase = VG_STABILITY_NONE;
        return;
    }
    out->k_c = k;
    out->xi_y = 3.14159265358979323846264338327950288 / k;
    out->delta_c = out->xi_y / xs;
    out->kase = kase;
}

#endif
