/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file hydro.h
 * Steady 2D hydrostatic states of the granular Navier-Stokes equations, their
 * stability within the hydrostatic problem, and the bifurcation diagram in Delta
 * (docs/hydro.md).
 *
 * Model (paper Eqs. 2.1-2.4, 2.10, 2.12-2.13). Without macroscopic flow the momentum
 * balance makes the pressure p = n T uniform, and the energy balance is
 * (kappa* - mu*) div(kappa0(T) grad T) = zeta* p^2 / eta0(T) with zero heat flux on the
 * walls x = L_x, y = 0, y = L_y, the sawtooth flux -(kappa*-mu*) kappa0 dT/dx = p v_b
 * (or a thermal wall T = T_w) at x = 0, and N = int n dA fixed. With kappa0, eta0
 * proportional to sqrt(T) the problem is parameter free in these variables
 * (docs/hydro.md 1):
 *
 *   theta = T / T_s   (T_s = e(alpha)^2 m v_b^2 for the sawtooth wall, T_w for the thermal
 *                      wall),  u = theta^(3/2),
 *   X = (2 sqrt(2a) sigma p / T_s) x,  L = X(L_x),  x^ = x / L_x in [0, 1],
 *   y^ = y / L_x in [0, Delta], eta = y / L_y in [0, 1]:
 *
 *   d2u/dx^2 + Delta^-2 d2u/deta^2 = 3 L^2 u^(-1/3)
 *   du/dx^(0) = -3 L (sawtooth) or u(0) = 1 (thermal);  du/dn = 0 on the other walls;
 *   L * int_0^1 int_0^1 u^(-2/3) dx^ deta = xi_x*                       (particle number)
 *
 * The unknowns are u on the nodes and the scalar L (which carries p). The 1D
 * reference state (Eq. 2.14) solves it for every Delta. The shape depends on
 * (xi_x*, Delta, wall) only; alpha enters through the length unit
 * (L_x = xi_x* / sqrt(a) lambda_bar) and the temperature unit e^2.
 *
 * The Enskog gas (enskog_nu > 0, docs/hydro.md 7): p = n T p*(nu), and in the same variables
 * div(k grad u) = 3 L^2 s u^(-1/3), k du/dx^(0) = -3 L, L int u^(-2/3)/p* = xi_x*, with
 * k = k_eff(nu)/k_eff(0), s = chi/p*^2 (vg_transport_enskog) and the local area fraction from
 * nu p*(nu) = (nu_bar/xi_x*) L u^(-2/3); nu_bar and alpha are then parameters of the shape.
 *
 * Discretisation: nodes x^_i = 1 - sinh(b_x (1 - s))/sinh(b_x) (refined toward the dense
 * wall x = L_x), eta_j uniform or refined symmetrically toward both side walls (b_y), so
 * that the discrete problem keeps the reflection y -> L_y - y of the box; fourth-order
 * finite differences on the nonuniform nodes (Fornberg's weights), the boundary
 * conditions as one-sided fourth-order rows, the particle-number integral with
 * fourth-order weights. Newton's method with the Jacobian assembled sparse and factorised
 * by UMFPACK (SuiteSparse).
 *
 * Stability within the hydrostatic problem: the generalized eigenproblem J v = s B v
 * (B = 1/u on the rows of the PDE, the heat capacity at fixed pressure; 0 on the boundary and
 * particle-number rows), i.e. the pseudo-dynamics B du/dt = (PDE residual) at fixed particle
 * number and uniform pressure. The number of
 * unstable eigenvalues is followed along a branch: on the 1D branch through the sign changes
 * of det J; on the bifurcating branch through the sign of the critical mode's eigenvalue,
 * followed from the branch point by shifted inverse iteration.
 */
#ifndef VIBROGAS_HYDRO_H
#define VIBROGAS_HYDRO_H

#include <stddef.h>

#include "vibrogas/core.h"
#include "vibrogas/stability.h"
#include "vibrogas/transport.h"

#ifdef __cplusplus
extern "C" {
#endif

/** The problem and its grid. */
typedef struct vg_hydro_params {
    double alpha;           /**< Restitution (units only), a(alpha) > 0. */
    vg_sonine sonine;       /**< Transport coefficients for a(alpha), e(alpha). */
    double xi_star;         /**< xi_x*, in (0, 5]. */
    vg_stability_wall wall; /**< Driving wall at x = 0. */
    size_t nx, ny;          /**< Nodes in x (8..4000) and y (8..4000), walls included. */
    double stretch_x;       /**< b_x >= 0 (0 = uniform); default 2 (spacing at x = L_x is
                                 b_x/sinh(b_x) of the mean). */
    double stretch_y;       /**< b_y >= 0 (0 = uniform); refinement toward y = 0 and y = L_y:
                                 eta = (1 + tanh(b_y (2s - 1))/tanh(b_y))/2, end spacing
                                 b_y/(tanh(b_y) cosh^2(b_y)) of the mean. */
    double enskog_nu;       /**< 0: the dilute gas. > 0: the Enskog gas (docs/hydro.md 7) at this
                                 mean area fraction (equation of state, cooling rate and heat
                                 flux of vg_transport_enskog(); lengths still in lambda_bar of
                                 the mean density); below 0.8. Vibrating wall only. */
} vg_hydro_params;

/** Defaults: nx = 64, ny = 64, stretch_x = 2, stretch_y = 1.5, enskog_nu = 0 (caller sets alpha,
 * xi, wall). */
VG_API vg_hydro_params vg_hydro_params_default(void);

/** Observables of one state. */
typedef struct vg_hydro_obs {
    double delta;           /**< L_y / L_x. */
    double L;               /**< X(L_x) (see above); 1D state: (2 xi* + sinh 2 xi*)/(4 sinh^2 xi*)
                                 (sawtooth) or /(4 cosh^2 xi*) (thermal). */
    double p;               /**< p / (n_bar T_unit), T_unit = m v_b^2 or T_w. */
    double f1;              /**< |f_1| of the density field on the engines' bins (order.h). */
    double max_n_over_nbar; /**< Largest n / n_bar on the nodes. */
    double min_T;           /**< Smallest T / T_unit on the nodes. */
    double sigma_c;         /**< vg_hydro_observe: eigenvalue of J v = s B v nearest zero. In
                                 the continuation: branch 1, the critical mode's eigenvalue
                                 followed from the branch point; branch 0, NaN (0 at the
                                 branch point). NaN if the inverse iteration did not settle. */
    int n_unstable;         /**< Unstable eigenvalues (-1: unknown); set by the continuation. */
    int newton_iterations;  /**< Of the last solve. */
    double residual;        /**< Max-norm of the residual after the last solve. */
    double nodes_per_half_width; /**< Nodes across the densest region's half-width in each
                                 direction (smaller of the two); resolution measure. */
} vg_hydro_obs;

typedef struct vg_hydro vg_hydro;

/**
 * Creates a solver holding one state, initialised to the discrete 1D state (Newton from the
 * closed form). VG_EINVAL for bad parameters, VG_ENOMEM, VG_ENOCONV if Newton fails.
 */
VG_API vg_status vg_hydro_new(const vg_hydro_params *p, vg_hydro **out);
/** Frees (NULL is a no-op). */
VG_API void vg_hydro_free(vg_hydro *h);

/** Number of unknowns on the grid (nx * ny). */
VG_API size_t vg_hydro_size(const vg_hydro *h);
/** The x^ nodes (nx values, 0 to 1) and eta nodes (ny values, 0 to 1), borrowed. */
VG_API const double *vg_hydro_xnodes(const vg_hydro *h);
VG_API const double *vg_hydro_ynodes(const vg_hydro *h);
/** The state: u = theta^(3/2) on the nodes (b = j*nx + i), borrowed; and L. */
VG_API const double *vg_hydro_u(const vg_hydro *h);
VG_API double vg_hydro_L(const vg_hydro *h);
/** Nodes in y (vg_hydro_size() / ny in x). */
VG_API size_t vg_hydro_ny(const vg_hydro *h);
/** mean(1/theta) = mean(n)/(p/T_s) over the box (fourth-order quadrature): n/n_bar at a node
 * is 1/(theta mean) for the dilute gas (not for the Enskog gas: use vg_hydro_n_over_nbar). */
VG_API double vg_hydro_mean_inv_theta(const vg_hydro *h);
/** n / n_bar on the nodes of the current state into @p n (vg_hydro_size() values), for the
 * dilute and the Enskog gas. */
VG_API vg_status vg_hydro_n_over_nbar(const vg_hydro *h, double *n);
/** The current aspect ratio. */
VG_API double vg_hydro_delta(const vg_hydro *h);

/** Resets the state to the discrete 1D state (which holds at every Delta) at @p delta. */
VG_API vg_status vg_hydro_reset_1d(vg_hydro *h, double delta);

/** Sets the state (u on the nodes, L, Delta), e.g. one kept from the continuation. */
VG_API vg_status vg_hydro_set_state(vg_hydro *h, const double *u, double L, double delta);

/**
 * Solves F = 0 at @p delta by Newton's method from the current state (states past the
 * branch point come from vg_hydro_bifurcation, or from a nearby solved state).
 * VG_ENOCONV if Newton fails; the state is then left as it was.
 */
VG_API vg_status vg_hydro_solve(vg_hydro *h, double delta);

/** Observables of the current state (sigma0 computed here: one factorisation). */
VG_API vg_status vg_hydro_observe(vg_hydro *h, vg_hydro_obs *o);

/**
 * The current state on a uniform grid of mx x my bins (row-major, b = iy*mx + ix, as the
 * engines' fields): n / n_bar and T / T_unit at the bin centres (interpolated, fourth
 * order). Either array may be NULL.
 */
VG_API vg_status vg_hydro_bins(const vg_hydro *h, size_t mx, size_t my, double *n, double *T);

/** L_x / lambda_bar = xi_x* / sqrt(a) and T_s / T_unit (e^2, or 1 for the thermal wall). */
VG_API double vg_hydro_lx(const vg_hydro *h);
VG_API double vg_hydro_tscale(const vg_hydro *h);

/** Where a branch point or fold was found. */
typedef enum vg_hydro_kind {
    VG_HYDRO_REGULAR = 0,
    VG_HYDRO_BRANCH_POINT = 1, /**< On branch 0, where the q = 1 mode's eigenvalue is zero. */
    VG_HYDRO_FOLD = 2          /**< Turning point of Delta along branch 1. */
} vg_hydro_kind;

/** Continuation settings. */
typedef struct vg_hydro_cont {
    double delta_min, delta_max; /**< Range followed (0 < min < max). */
    size_t points_1d;            /**< States reported on branch 0 (>= 2), evenly in Delta. */
    size_t max_points;           /**< Most states on branch 1 (default 200). */
    double ds;                   /**< Initial arclength step (default 0.02); steps are rms
                                      relative changes of u, L and Delta. */
    double ds_max;               /**< Largest step (default 0.1). */
    double max_n_over_nbar;      /**< Stop branch 1 once max n/n_bar exceeds this (default
                                      200). */
    int eigen;                   /**< 1: follow the critical mode's eigenvalue along branch 1
                                      (sigma_c; one more factorisation per state). Default 0. */
} vg_hydro_cont;

/** Defaults for a range of Delta. */
VG_API vg_hydro_cont vg_hydro_cont_default(double delta_min, double delta_max);

/** One reported state. @p kind marks branch points and folds (interpolated states). */
typedef int (*vg_hydro_point_fn)(void *ctx, int branch, vg_hydro_kind kind, const vg_hydro_obs *o,
                                 const vg_hydro *h);

/** What the continuation found. */
typedef struct vg_hydro_summary {
    double delta_branch; /**< Branch point of the q = 1 mode on branch 0 (NaN if none in range). */
    double delta_fold;   /**< Smallest Delta of branch 1 if it turns (subcritical), else NaN. */
    double f1_fold;      /**< |f1| there. */
    int subcritical;     /**< 1: branch 1 leaves toward Delta < Delta_branch; 0: toward
                              larger Delta; -1: not determined. */
    double f1sq_slope;   /**< d|f1|^2/dDelta at the branch point (from the first states of
                              branch 1; negative when subcritical). */
    size_t points;       /**< States on branch 1. */
    const char *stop;    /**< Why branch 1 ended (static string). */
} vg_hydro_summary;

/**
 * Follows branch 0 (the 1D state, reported at points_1d values of Delta with its
 * stability), locates the q = 1 branch point (eigenvalue zero, Brent's method), switches
 * onto branch 1 along the null vector and follows it by pseudo-arclength continuation
 * through folds until it leaves [delta_min, delta_max], max n/n_bar passes the limit,
 * max_points are reached or the step falls below 1e-6. @p fn (may be NULL) sees every
 * state; a non-zero return stops the continuation with VG_EINTR. The solver holds
 * the last state afterwards.
 */
VG_API vg_status vg_hydro_bifurcation(vg_hydro *h, const vg_hydro_cont *c, vg_hydro_point_fn fn,
                                      void *ctx, vg_hydro_summary *out);

#ifdef __cplusplus
}
#endif
#endif
