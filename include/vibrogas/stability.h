/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file stability.h
 * Marginal (neutral) stability of the 1D reference state against transversal
 * modes (paper Sec. 3, Eqs. 3.12-3.31; docs/stability.md).
 *
 * For a separation constant k the x-part of the perturbation solves
 *
 *     phi'' + f(xi) phi = 0 on [0, xi*],
 *     f(xi) = 2 / cosh^2(xi* - xi) - k^2 K(xi)^2,
 *     K(xi) = 4 xi* cosh^2(xi* - xi) / (2 xi* + sinh 2 xi*),
 *
 * with phi'(xi*) = 0 and, at xi = 0, phi'(0) = tanh(xi*) phi(0) (vibrating
 * wall, Eqs. 3.6-3.7) or phi(0) = 0 (thermal wall). xi is the paper's xi_x,
 * xi* = xi_x*, and k is measured in units of 1/xi_y (dimensionless). The
 * critical aspect ratio is Delta_c = xi_y* / xi* with xi_y* = pi / k_c, k_c the
 * largest k for which a solution exists (the q = 1 transverse mode).
 *
 * All functions are pure (no global state) and thread-safe.
 */
#ifndef VIBROGAS_STABILITY_H
#define VIBROGAS_STABILITY_H

#include "vibrogas/core.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Condition at the driving wall xi = 0. */
typedef enum vg_stability_wall {
    VG_STABILITY_VIBRATING = 0, /**< phi'(0) = tanh(xi*) phi(0) (Eq. 3.7). */
    VG_STABILITY_THERMAL = 1    /**< phi(0) = 0. */
} vg_stability_wall;

/** How the eigenproblem is solved. */
typedef enum vg_stability_method {
    VG_STABILITY_WKB = 0,   /**< Paper's WKB conditions, cases a, b, c (Eqs. 3.14-3.29). */
    VG_STABILITY_EXACT = 1, /**< Exact: Pruefer-angle shooting (GSL odeiv2 rk8pd) + Brent in k. */
    VG_STABILITY_CHEBYSHEV = 2 /**< Exact, second method: Chebyshev collocation of the weighted
                                    Sturm-Liouville problem, k^2 = -(lowest eigenvalue). */
} vg_stability_method;

/** Where a marginal point came from. */
typedef enum vg_stability_case {
    VG_STABILITY_NONE = 0,      /**< No neutral mode with k > 0: no instability at this xi*. */
    VG_STABILITY_CASE_A = 1,    /**< WKB case a: f > 0 on [0, xi*] (k <= k0). */
    VG_STABILITY_CASE_B = 2,    /**< WKB case b: f <= 0 on [0, xi*] (k >= k1). */
    VG_STABILITY_CASE_C = 3,    /**< WKB case c: one turning point (k0 < k < k1). */
    VG_STABILITY_CASE_EXACT = 4 /**< Exact method (either of the two). */
} vg_stability_case;

/** One point of the marginal curve. Numeric fields are NaN when kase is VG_STABILITY_NONE. */
typedef struct vg_stability_point {
    double xi_star;         /**< xi_x*, input. */
    double k_c;             /**< Largest separation constant with a neutral mode (1/xi_y units). */
    double xi_y;            /**< xi_y* = pi / k_c. */
    double delta_c;         /**< Critical aspect ratio Delta_c = xi_y* / xi_x* = L_y / L_x. */
    vg_stability_case kase; /**< Origin of the point. */
} vg_stability_point;

/** k0(xi*) of Eq. (3.14): f(0) = 0. NaN unless xi* > 0. */
VG_API double vg_stability_k0(double xi_star);
/** k1(xi*) of Eq. (3.21): f(xi*) = 0. NaN unless xi* > 0. */
VG_API double vg_stability_k1(double xi_star);
/** f(xi) of Eq. (3.13) at separation constant k. NaN unless xi* > 0. */
VG_API double vg_stability_f(double xi_star, double k, double xi);

/** Short name of a case: "a", "b", "c", "exact" or "none". Never NULL. */
VG_API const char *vg_stability_case_name(vg_stability_case kase);

/**
 * Marginal point at @p xi_star for @p wall with @p method. A point without a
 * neutral mode is not an error: it returns VG_OK with kase = VG_STABILITY_NONE.
 * VG_EINVAL unless 0 < xi_star <= 20 or for a bad enum; VG_EGSL / VG_ENOCONV
 * if a GSL routine fails (message in vg_errmsg()).
 */
VG_API vg_status vg_stability_point_eval(vg_stability_wall wall, vg_stability_method method,
                                         double xi_star, vg_stability_point *out);

/**
 * Exact eigenfunction for @p wall at separation constant @p k, stored at the
 * @p n points @p xi (any order, each in [0, xi*]) as phi and dphi/dxi
 * (@p dphi may be NULL), normalised to phi(xi*) = 1. Two-sided shooting with
 * GSL's rk8pd: phi'' = -f phi from xi* (phi = 1, phi' = 0) to the turning
 * point, and a log-Pruefer form from the driving wall (its boundary condition)
 * inwards, scaled to match phi there; beyond u = xi* - xi = 3.5 the mode is
 * below exp(-29) of its maximum and is returned as 0. At an eigenvalue
 * (k = k_c of an exact point) phi'/phi is continuous: @p mismatch (may be
 * NULL) receives its relative jump at the matching point, ~0 at k_c and
 * O(1) elsewhere. VG_EINVAL for bad arguments.
 */
VG_API vg_status vg_stability_mode(vg_stability_wall wall, double xi_star, double k, size_t n,
                                   const double *xi, double *phi, double *dphi, double *mismatch);

/** WKB phase integrals at (xi*, k), in the paper's notation (NaN where not defined). */
typedef struct vg_stability_wkb_integrals {
    vg_stability_case kase; /**< Which case k falls in. */
    double xi_t;            /**< Turning point xi_t (paper's a), case c; f(xi_t) = 0. */
    double I;               /**< Case a: int_0^xi* g, g = sqrt f. */
    double J;               /**< Case b: int_0^xi* h, h = sqrt(-f). */
    double theta;           /**< Case c: int_xi_t^xi* g (Eq. 3.28). */
    double J0;              /**< Case c: int_0^xi_t h. */
    double g0h0;            /**< sqrt|f(0)|: g(0) in case a, h(0) in cases b and c. */
} vg_stability_wkb_integrals;

/**
 * WKB integrals at (@p xi_star, @p k), computed with the substitutions
 * xi = xi_t -+ v^2 that remove the square-root end points and GSL qag.
 * @p use_qaws = 1 computes them instead with GSL qaws (algebraic end-point
 * weight), for cross-checks. VG_EINVAL for bad arguments.
 */
VG_API vg_status vg_stability_wkb_integrals_eval(double xi_star, double k, int use_qaws,
                                                 vg_stability_wkb_integrals *out);

/** Landmarks of the marginal curves (docs/stability.md). */
typedef struct vg_stability_landmarks {
    double xi_bc;          /**< WKB vibrating: xi* where cases b and c meet (Eq. 3.30 equality). */
    double delta_b_at_bc;  /**< WKB Delta_c at xi_bc from case b (k = k1). */
    double delta_c_at_bc;  /**< WKB Delta_c at xi_bc from case c. */
    double xi_th_wkb;      /**< WKB thermal: smallest xi* with a solution (case c). */
    double k_th_wkb;       /**< k_c at xi_th_wkb (approached from above). */
    double xi_th_wkb_a;    /**< WKB thermal: smallest xi* with a case-a solution (k -> 0). */
    double xi_th_exact;    /**< Exact thermal threshold (Delta_c -> inf), from the solver. */
    double xi_exact_ac;    /**< Exact vibrating: xi* where k_c = k0 (mode leaves case a). */
    double wkb_small_xi;   /**< WKB Delta_c xi* at xi* = 1e-3 (limit pi/sqrt(2+sqrt 3)). */
    double exact_small_xi; /**< Exact Delta_c xi* at xi* = 1e-3 (limit pi). */
} vg_stability_landmarks;

/** Computes every landmark by root finding on the solvers above. */
VG_API vg_status vg_stability_landmarks_eval(vg_stability_landmarks *out);

#ifdef __cplusplus
}
#endif
#endif
