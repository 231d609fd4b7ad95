/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file linear.h
 * Linear dynamics of the 1D reference state: the spectrum of the full time-dependent 2D
 * granular Navier-Stokes equations linearized about it (docs/stability.md, "Growth rates").
 *
 * The dilute-gas equations (d = 2, no bulk viscosity; paper Eqs. 2.1-2.8 with the shear
 * viscosity eta = eta* eta0) are linearized about the closed-form reference state (Eqs. 2.14,
 * 2.19, 2.20). A perturbation
 *
 *     dn, dT, du_x ~ cos(k y),   du_y ~ sin(k y),   k = q pi / L_y,   all ~ exp(s t),
 *
 * obeys at x = L_x: u_x = 0, du_y/dx = 0 (perfect slip), q_x = 0; and at x = 0: u_x = 0,
 * du_y/dx = 0 and the linearized wall condition: sawtooth wall dq_x = v_b dp (or v_b dP_xx,
 * VG_LINEAR_POWER_PXX), thermal wall dT = 0. The x dependence is discretised by Chebyshev
 * collocation in xi = xi_x (paper Eq. 2.15), where the reference state is a cosh profile.
 * The density perturbation lives on the interior nodes only (a polynomial two degrees lower
 * than the other fields), which removes the spurious pressure mode that collocating
 * continuity at every node creates.
 *
 * Units are those of the DSMC engine: lambda_bar = m = 1 and v_b = 1 (sawtooth wall) or
 * T_w = 1 (thermal wall); rates s are in v_b / lambda_bar (or sqrt(T_w/m) / lambda_bar).
 *
 * Besides its discrete modes the operator has a continuous spectrum on the real axis, from the
 * density branch at short wavelengths: s = -(p / eta(x)) (1 - mu* / kappa*) for x in [0, L_x].
 * Its upper end is reported as an entry with continuum = 1, not as a mode.
 *
 * A workspace is not thread-safe; use one per thread.
 */
#ifndef VIBROGAS_LINEAR_H
#define VIBROGAS_LINEAR_H

#include <stddef.h>

#include "vibrogas/core.h"
#include "vibrogas/stability.h"
#include "vibrogas/transport.h"

#ifdef __cplusplus
extern "C" {
#endif

/** What the sawtooth wall's perturbed power is proportional to. */
typedef enum vg_linear_power {
    VG_LINEAR_POWER_P = 0,  /**< dq_x(0) = v_b dp: the NS form of Eq. 2.13 (default). */
    VG_LINEAR_POWER_PXX = 1 /**< dq_x(0) = v_b dP_xx: the wall's power is v_b times the normal
                                 momentum flux, viscous normal stress included. */
} vg_linear_power;

/** The problem: one box, any aspect ratio. */
typedef struct vg_linear_params {
    double alpha;           /**< Restitution, 0 < alpha < 1 with a(alpha) > 0. */
    vg_sonine sonine;       /**< Transport coefficients (vg_transport_eval). */
    double xi_star;         /**< xi_x*, in (0, 5]; L_x = xi_x* / sqrt(a) lambda_bar. */
    vg_stability_wall wall; /**< Driving wall at x = 0. */
    vg_linear_power power;  /**< Sawtooth wall only. */
    size_t points;          /**< Chebyshev degree N (N + 1 nodes), 16..400; 0 = the default
                                 vg_linear_default_points(xi_star). */
} vg_linear_params;

/** One entry of a spectrum. */
typedef struct vg_linear_mode {
    double re_s;         /**< Growth rate Re s. */
    double im_s;         /**< Frequency Im s >= 0 (a complex pair is reported once). */
    double max_u_over_n; /**< max |du| / (max |dn| / n_bar), in the velocity unit: the flow a
                              mode carries; NaN for the continuum entry. */
    int continuum;       /**< 1: the upper end of the continuous spectrum, not a mode. */
} vg_linear_mode;

typedef struct vg_linear vg_linear;

/**
 * Default Chebyshev degree at @p xi_star: 24 + 8 xi*^2, at least 32 and at most 400 (the
 * leading modes then agree with twice the degree to about 1e-10 for xi* <= 3,
 * docs/stability.md).
 */
VG_API size_t vg_linear_default_points(double xi_star);

/**
 * Builds a workspace for @p p: the reference state at the nodes and the eigen-solver buffers.
 * VG_EINVAL for parameters outside their domain, VG_ENOMEM.
 */
VG_API vg_status vg_linear_new(const vg_linear_params *p, vg_linear **out);
/** Frees @p w (NULL is a no-op). */
VG_API void vg_linear_free(vg_linear *w);

/** L_x / lambda_bar of the box. */
VG_API double vg_linear_lx(const vg_linear *w);
/** Upper end of the continuous spectrum, -(p/eta(0)) (1 - mu* / kappa*) (eta largest at x = 0). */
VG_API double vg_linear_continuum_edge(const vg_linear *w);
/** Number of collocation nodes (N + 1). */
VG_API size_t vg_linear_nodes(const vg_linear *w);

/**
 * The leading part of the spectrum at aspect ratio @p delta = L_y / L_x and transverse mode
 * @p q >= 1, in decreasing Re s: at most @p max_modes entries into @p modes, their number in
 * *@p n_modes. Only eigenvalues that the collocation resolves are reported: each must agree,
 * to 1e-7 of |s| + |continuum edge|, with the same problem solved at about 3/4 of the degree
 * (the next degree up from 3N/4 that shares no interior node with N);
 * the rest (the discrete image of the continuous spectrum, and under-resolved short waves)
 * are left out, and the continuum is one entry at its upper end. VG_EINVAL for a bad
 * @p delta (must be in (0, 1e4]) or @p q, VG_EGSL if the eigen-solver fails.
 */
VG_API vg_status vg_linear_spectrum(vg_linear *w, double delta, int q, size_t max_modes,
                                    vg_linear_mode *modes, size_t *n_modes);

/** An eigenfunction at the collocation nodes (arrays of vg_linear_nodes() entries). */
typedef struct vg_linear_efun {
    double *x;             /**< Node positions x / lambda_bar, increasing from 0 to L_x. */
    double *xi;            /**< The same nodes as xi_x (Eq. 2.15); may be NULL. */
    double *n_re, *n_im;   /**< dn / n_bar. */
    double *T_re, *T_im;   /**< dT, in the temperature unit (m v_b^2 or T_w). */
    double *ux_re, *ux_im; /**< du_x (coefficient of cos k y). */
    double *uy_re, *uy_im; /**< du_y (coefficient of sin k y). */
} vg_linear_efun;

/**
 * The eigenfunction of the @p rank -th mode (1 = largest Re s) of vg_linear_spectrum() at
 * (@p delta, @p q), normalised to max |dn| / n_bar = 1 with dn real and positive there. Its
 * eigenvalue goes to *@p mode (may be NULL). VG_EINVAL if there is no such resolved mode.
 */
VG_API vg_status vg_linear_eigenfunction(vg_linear *w, double delta, int q, size_t rank,
                                         const vg_linear_efun *out, vg_linear_mode *mode);

/**
 * The aspect ratio where the leading transverse-mode-@p q growth rate crosses zero (linear
 * threshold): Delta is scanned upwards from 0.05 by factors of 1.25 for the first sign change
 * of the leading Re s, then refined with Brent's method to 1e-12 relative. *@p slope gets
 * d(Re s)/dDelta there (may be NULL), *@p mode the mode at the crossing (may be NULL). With no
 * crossing up to Delta = 1e4 (thermal wall below its threshold xi*) *@p delta_lin is NaN and
 * VG_OK is returned.
 */
VG_API vg_status vg_linear_threshold(vg_linear *w, int q, double *delta_lin, double *slope,
                                     vg_linear_mode *mode);

#ifdef __cplusplus
}
#endif
#endif
