/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Internal layout of the hydrostatic solver (src/hydro/hydro.c). */
#ifndef VIBROGAS_HYDRO_IMPL_H
#define VIBROGAS_HYDRO_IMPL_H

#include <stddef.h>

#include "vibrogas/hydro.h"

/** Longest finite-difference stencil. */
#define HY_ST 6

/* One direction of the tensor grid: nodes on [0, 1] with both walls, stencils, weights. */
typedef struct hy_dir {
    size_t m;                  /* nodes */
    double *x;                 /* positions, x[0] = 0, x[m-1] = 1 */
    double *w;                 /* quadrature weights (sum 1) */
    size_t *d2_start, *d2_len; /* second-derivative stencil of each interior node */
    double *d2;                /* its weights, HY_ST per node */
    double *d1;                /* first-derivative weights on the same stencils */
    double d1_lo[5], d1_hi[5]; /* first derivative at x = 0 (nodes 0..4), x = 1 (m-5..m-1) */
} hy_dir;

/* A sparse matrix assembled as triplets in a fixed order, compressed once (map). */
typedef struct hy_mat {
    int dim, nz, recording;
    int *ti, *tj, *map, *ap, *ai;
    double *tx, *ax;
    void *sym, *num;
    double control[20]; /* UMFPACK_CONTROL */
} hy_mat;

struct vg_hydro {
    vg_hydro_params p;
    double sqrt_a, tscale;
    size_t n;
    hy_dir gx, gy;
    double *W;           /* 2D quadrature weights */
    double *u, L, delta; /* current state */
    double *u1d, L1d;    /* discrete 1D state */
    double *mw;          /* W / u1d^2: the continuation's metric on u (relative changes) */
    double dscale;       /* scale of Delta in the continuation metric */
    int its;
    double last_res;
    hy_mat J, K, E;    /* (u, L) Jacobian; J - shift B; extended with Delta and the arclength row */
    const double *u_b; /* the state the last pencil was assembled at (for B = 1/u) */
    double *r, *dz, *v, *fd, *wk;
    /* The Enskog gas (p.enskog_nu > 0): nu p*(nu) = cnu L u^(-2/3); k0 = dilute kappa* - mu*;
     * loc holds HY_NLOC local values per node (dense_local); bad is set where a node's area
     * fraction would pass 0.8. */
    double cnu, k0;
    double *loc;
    int bad;
};

/** Local values of the Enskog gas per node: k, k_w, k_ww, s, s_w, ip, ip_w (w = L u^(-2/3)). */
#define HY_NLOC 7

#endif
