/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file effective.h
 * The effective Navier-Stokes box of a measured 1D state (docs/stability.md 9).
 *
 * A kinetic (DSMC, MD) y-homogeneous state obeys the Navier-Stokes reference state only away
 * from the driving wall, where a Knudsen layer a few mean free paths thick separates the bulk
 * from the wall. In the bulk, NS with uniform pressure gives sqrt T = A cosh u (paper Eq. 2.14
 * with u = xi* - xi_x), where u(x) = sqrt(a) int_x^{L_x} dx'/lambda(x') is the scaled distance
 * from the elastic wall, computed here from the measured density alone. The one bulk constant A
 * fixes where an NS box with the same bulk would have its driving wall:
 *
 *     sawtooth wall (q_x = p v_b, Eq. 2.13):  sinh u_w = e / A       (e of Eq. 2.20, v_b = 1)
 *     thermal wall  (T = T_w = 1):            cosh u_w = 1 / A
 *
 * That box has xi_eff = u_w and, from the bulk pressure p and the NS map x(u),
 * L_eff / lambda_bar = A^2 (2 u_w + sinh 2 u_w) / (4 sqrt(a) p / n_bar). Its transversal
 * instability sets in at L_y = Delta_c(xi_eff) L_eff (the exact marginal curve of the same
 * wall), i.e. at Delta_pred = Delta_c(xi_eff) L_eff / L_x in the real box. For an NS profile
 * xi_eff = xi*, L_eff = L_x and Delta_pred = Delta_c(xi*). Nothing is fitted to a threshold.
 */
#ifndef VIBROGAS_EFFECTIVE_H
#define VIBROGAS_EFFECTIVE_H

#include <stddef.h>

#include "vibrogas/core.h"
#include "vibrogas/stability.h"
#include "vibrogas/transport.h"

#ifdef __cplusplus
extern "C" {
#endif

/** A measured y-averaged profile: m equal bins along x, bin i centred at (i + 1/2) L_x / m. */
typedef struct vg_effective_input {
    double alpha;           /**< Restitution, 0 < alpha < 1 with a(alpha) > 0. */
    vg_sonine sonine;       /**< Transport coefficients of a(alpha), e(alpha). */
    vg_stability_wall wall; /**< Driving wall at x = 0: sawtooth (v_b = 1) or thermal (T_w = 1). */
    double lx;              /**< L_x / lambda_bar, lambda_bar of the mean density. */
    size_t m;               /**< Number of bins, at least 8. */
    const double *n;        /**< n / n_bar per bin (its mean over the bins is 1). */
    const double *T;        /**< Temperature per bin, m v_b^2 (sawtooth) or T_w (thermal). */
    const double *tx_ty;    /**< T_x / T_y per bin, or NULL (then tx_ty_bulk is NaN). */
    double lo, hi;          /**< Bulk window in x / L_x, 0 <= lo < hi <= 1; both 0: 0.4 and 1. */
} vg_effective_input;

/** The effective box, and the measured profile's distance from the NS one. */
typedef struct vg_effective {
    double xi_star;     /**< sqrt(a) L_x / lambda_bar of the real box. */
    size_t n_fit;       /**< Bins in the bulk window. */
    double amp;         /**< A of sqrt T = A cosh u, least squares over the window. */
    double amp_err;     /**< Its standard error from the residuals (bins taken as independent). */
    double fit_rms;     /**< rms of (sqrt T - A cosh u) / sqrt T over the window. */
    double pressure;    /**< p / n_bar = mean of (n / n_bar) T over the window. */
    double xi_eff;      /**< u_w, the effective box's xi*. */
    double xi_eff_err;  /**< From amp_err. */
    double lx_eff;      /**< L_eff / lambda_bar. */
    double x_wall;      /**< Effective driving-wall position L_x - L_eff, in lambda_bar. */
    double delta_exact; /**< Exact marginal Delta_c(xi*) of the real box (NaN: none). */
    double delta_eff;   /**< Exact marginal Delta_c(xi_eff) (NaN: none). */
    double delta_pred;  /**< delta_eff L_eff / L_x. */
    double delta_pred_err; /**< From amp_err (half the spread of A +- amp_err). */
    double n_dev_max;      /**< max over the window of |n / n_R - 1|, n_R the closed form of xi*. */
    double tx_ty_bulk;     /**< Density-weighted mean T_x / T_y over the window. */
} vg_effective;

/**
 * The effective box of the profile @p in. VG_EINVAL for bad parameters (alpha, lx, m, a bin
 * with n <= 0 or T <= 0 or non-finite, an empty window). A bulk with no matching NS wall (a
 * thermal wall with A >= 1) gives VG_OK with xi_eff and everything after it NaN.
 */
VG_API vg_status vg_effective_eval(const vg_effective_input *in, vg_effective *out);

#ifdef __cplusplus
}
#endif
#endif
