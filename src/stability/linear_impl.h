/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Private interface of the linearized-hydrodynamics solver (linear.c): the discretisation of
 * one base state at one Chebyshev degree, usable with any steady flow-free base state (the
 * public API uses the reference state; the tests also use a uniform gas).
 */
#ifndef VG_LINEAR_IMPL_H
#define VG_LINEAR_IMPL_H

#include <stddef.h>

#include "vibrogas/linear.h"

/* Condition on the heat flux or temperature at x = 0. */
typedef enum lin_wall {
    LIN_WALL_SAWTOOTH = 0, /* dq_x = v_b dp (or v_b dP_xx) */
    LIN_WALL_THERMAL = 1,  /* dT = 0 */
    LIN_WALL_ADIABATIC = 2 /* dq_x = 0 (tests: a closed box) */
} lin_wall;

/*
 * Base state at coordinate s in [0, S] (s = 0 is x = 0): out[0] = ds/dx, out[1] = n,
 * out[2] = T, out[3] = dn/dx, out[4] = dT/dx. The pressure n T must be uniform.
 */
typedef void (*lin_base_fn)(void *ctx, double s, double out[5]);

typedef struct lin_problem {
    double S;                            /* length of the collocation coordinate */
    lin_base_fn base;                    /* base state */
    void *ctx;                           /* its parameters */
    double p;                            /* uniform pressure n T */
    double sigma;                        /* disk diameter (with m = 1) */
    double v_b;                          /* sawtooth wall speed */
    double kappa_s, mu_s, eta_s, zeta_s; /* reduced coefficients kappa*, mu*, eta*, zeta* */
    lin_wall wall;
    vg_linear_power power;
} lin_problem;

typedef struct lin_disc lin_disc;

/* Discretisation at degree N (N + 1 nodes); NULL if out of memory. */
lin_disc *lin_disc_new(const lin_problem *pb, size_t N);
void lin_disc_free(lin_disc *d);

/*
 * The leading resolved spectrum at transverse wavenumber @p k (physical, 1/length): the
 * eigenvalues of @p hi that @p lo (a lower degree) reproduces to 1e-7 (|s| + |edge|), with the
 * continuum [@p cmin, @p cmax] folded into one entry at cmax. As vg_linear_spectrum().
 */
vg_status lin_spectrum(lin_disc *hi, lin_disc *lo, double k, double cmin, double cmax,
                       size_t max_modes, vg_linear_mode *modes, size_t *n_modes);
/* The same, with @p vectors: the eigenvectors of @p hi are kept for lin_vector's picking. */
vg_status lin_spectrum_v(lin_disc *hi, lin_disc *lo, double k, double cmin, double cmax,
                         int vectors, size_t max_modes, vg_linear_mode *modes, size_t *n_modes);

/*
 * The eigenvector of @p d at k whose eigenvalue is closest to (re, im), as node values
 * (arrays of N + 1, ordered as the nodes: j = 0 is s = S): dn, dT, du_x, du_y, real and
 * imaginary parts, normalised as vg_linear_eigenfunction(). *re, *im get the eigenvalue.
 */
vg_status lin_vector(lin_disc *d, double k, double *re, double *im, double *out[8]);

/* Node coordinate s_j (j = 0..N; s_0 = S). */
double lin_disc_node(const lin_disc *d, size_t j);

#endif
