/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file refstate.h
 * The closed-form one-dimensional reference state of the paper (Eqs. 2.14,
 * 2.19, 2.20) for the vibrating (sawtooth) or thermal wall, the x <-> xi
 * mapping, and the conversions between physical and dimensionless parameters.
 *
 * Notation: xi_star = xi_x*, the scaled length of the box (Eq. 2.18);
 * Delta = L_y / L_x; lambda_bar = 1/(2 sqrt(2) sigma n_bar) (Eq. 3.4).
 */
#ifndef VIBROGAS_REFSTATE_H
#define VIBROGAS_REFSTATE_H

#include "vibrogas/core.h"
#include "vibrogas/transport.h"
#include "vibrogas/walls.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Physical parameters of a box (any consistent units). */
typedef struct vg_phys_params {
    double alpha;  /**< Restitution, 0 < alpha <= 1. */
    double n_part; /**< Number of (real) particles N (may be non-integer in theory). */
    double sigma;  /**< Disk diameter. */
    double m;      /**< Particle mass. */
    double lx, ly; /**< Box lengths. */
    double v_b;    /**< Sawtooth wall speed (sawtooth wall). */
    double t_wall; /**< Wall temperature (thermal wall). */
    vg_wall_kind wall;
    vg_sonine sonine;
} vg_phys_params;

/** The paper's dimensionless set. */
typedef struct vg_dimless_params {
    double alpha;
    double xi_x;           /**< xi_x* = sqrt(a) L_x / lambda_bar (Eq. 2.18). */
    double xi_y;           /**< xi_y* = sqrt(a) L_y / lambda_bar (Eq. 3.7a). */
    double delta;          /**< L_y / L_x. */
    double lx_over_lambda; /**< L_x / lambda_bar. */
} vg_dimless_params;

/**
 * Physical -> dimensionless (uses alpha, sonine, n_part, sigma, lx, ly of @p p). VG_EINVAL on
 * non-positive lengths, N, sigma, a bad alpha, or an alpha where a(alpha) < 0 (kappa* < mu*:
 * alpha below about 0.3186 with the full Sonine coefficients, 0.2 with a2 = 0). alpha = 1 is
 * accepted and gives xi_x* = xi_y* = 0.
 */
VG_API vg_status vg_params_to_dimless(const vg_phys_params *p, vg_dimless_params *out);

/**
 * Dimensionless -> physical lengths: given alpha, xi_x, delta (in @p d; xi_y and
 * lx_over_lambda are recomputed into @p d as well) and sigma, n_part in @p p,
 * sets p->lx and p->ly (and p->alpha = d->alpha; p->sonine selects a(alpha)). Round trip with
 * vg_params_to_dimless is exact to ~1e-15. VG_EINVAL also for alpha = 1 (a = 0: xi_x* carries
 * no information on L_x).
 */
VG_API vg_status vg_params_from_dimless(vg_dimless_params *d, vg_phys_params *p);

/**
 * L_x / lambda_bar for MD variables: (8 sqrt 2 / pi) nu L_x / sigma (docs/theory.md), with the
 * area fraction nu = N pi sigma^2/(4 L_x L_y). NaN unless both arguments are > 0.
 */
VG_API double vg_lx_over_lambda_md(double nu, double lx_over_sigma);

/** The reference state for one box. */
typedef struct vg_refstate {
    double xi_star; /**< xi_x*. */
    double t0;      /**< T_0R, temperature at the wall x = 0. */
    double p;       /**< p_R, uniform pressure. */
    double n_bar;   /**< Mean density N/(L_x L_y). */
    double lx;      /**< L_x. */
    double sigma;   /**< sigma. */
    double sqrt_a;  /**< sqrt(a(alpha)). */
    vg_wall_kind wall;
} vg_refstate;

/**
 * Builds the reference state of @p p (wall sawtooth: T_0R = (e/tanh xi*)^2 with
 * e = vg_transport_e(alpha, sonine, m, v_b), so T_0R is in units of m v_b^2; thermal:
 * T_0R = T_w, m and v_b unused). VG_EINVAL for alpha = 1 (sawtooth: no steady state; thermal:
 * the state is uniform and xi_x* = 0), for a(alpha) <= 0, xi_x* > 300, a periodic wall, or
 * invalid parameters (as vg_params_to_dimless, plus m, v_b > 0 or T_w > 0).
 */
VG_API vg_status vg_refstate_new(const vg_phys_params *p, vg_refstate *out);

/** T_R(xi) (Eq. 2.14). */
VG_API double vg_refstate_T(const vg_refstate *r, double xi);
/** n_R(xi) = p_R / T_R. */
VG_API double vg_refstate_n(const vg_refstate *r, double xi);
/** lambda_R(xi) = T_R / (2 sqrt 2 sigma p_R). */
VG_API double vg_refstate_lambda(const vg_refstate *r, double xi);
/** x(xi) in physical length units (closed form, docs/theory.md). */
VG_API double vg_refstate_x(const vg_refstate *r, double xi);
/**
 * xi(x), inverse of vg_refstate_x for 0 <= x <= L_x (GSL Newton from xi* x/L_x, Brent on
 * [0, xi*] as a safeguard); NaN outside. |error| < 1e-14 xi* for xi* <= 3; for larger xi* the
 * error grows like (2 xi* + sinh 2 xi*) DBL_EPSILON near x = L_x, where dx/dxi is small.
 */
VG_API double vg_refstate_xi(const vg_refstate *r, double x);

/*
 * Shape functions that depend on xi* only (no physical scales). Each returns NaN unless
 * 0 < xi_star <= 300 and its other argument is finite (x_over_lx in [0, 1]).
 */
/** x/L_x = [2 xi + sinh 2xi* - sinh 2(xi* - xi)] / (2 xi* + sinh 2xi*) (docs/theory.md). */
VG_API double vg_ref_x_over_lx(double xi_star, double xi);
/** Inverse of vg_ref_x_over_lx. */
VG_API double vg_ref_xi_of_x(double xi_star, double x_over_lx);
/** n_R(xi)/n_bar = (2xi* + sinh 2xi*) / (4 xi* cosh^2(xi* - xi)). */
VG_API double vg_ref_n_over_nbar(double xi_star, double xi);
/** T_R(xi)/T_0R = [cosh(xi* - xi)/cosh xi*]^2. */
VG_API double vg_ref_T_over_T0(double xi_star, double xi);

/* ------------------------------------------------------------------ dense (Enskog) 1D state */

/** The driven 1D state of the Enskog gas (docs/theory.md "Dense gas"): parameters. */
typedef struct vg_dense1d_params {
    double alpha; /**< Restitution, 0 < alpha < 1. */
    double lx; /**< L_x / lambda_bar, lambda_bar = 1/(2 sqrt 2 n_bar sigma) of the mean density. */
    double nu; /**< Mean area fraction pi n_bar sigma^2 / 4 (0: the dilute gas, Eq. 2.14). */
    vg_sonine sonine;
} vg_dense1d_params;

/** Its solution (units: m = v_b = 1, lengths lambda_bar, densities n_bar). */
typedef struct vg_dense1d {
    double p;       /**< Uniform pressure / (n_bar m v_b^2). */
    double t0, t1;  /**< T at the vibrating wall x = 0 and at x = L_x. */
    double nu_max;  /**< Largest local area fraction (at x = L_x). */
    double xi_star; /**< sqrt(a(alpha)) L_x / lambda_bar, the dilute state's xi_x*. */
    int steps;      /**< Steps of the continuation in nu from the dilute state it needed. */
} vg_dense1d;

/**
 * Solves the steady flow-free 1D Navier-Stokes equations of the Enskog gas between the
 * sawtooth wall (x = 0, energy input p v_b) and the elastic wall x = L_x, with the particle
 * number fixed: uniform p = n T p*(nu), d/dx(k_eff kappa0 dT/dx) = zeta n T
 * (vg_transport_enskog()). Shooting from x = L_x (zero flux) on (p, T(L_x)) with an adaptive
 * Runge-Kutta integrator; at nu = 0 it is the closed-form reference state. If @p m >= 2 and
 * @p T, @p n are not NULL they receive T and n/n_bar at x_i = i L_x/(m - 1). VG_EINVAL for bad
 * parameters, VG_ENOCONV if no state is found (for example where the local area fraction would
 * pass 0.8, the end of the equation of state's range).
 */
VG_API vg_status vg_dense1d_solve(const vg_dense1d_params *p, size_t m, double *T, double *n,
                                  vg_dense1d *out);

#ifdef __cplusplus
}
#endif
#endif
