/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Steady 2D hydrostatic states, their stability and the bifurcation diagram
 * (include/vibrogas/hydro.h, docs/hydro.md).
 *
 * Unknowns: z = (u_0 .. u_{n-1}, L) with u on the nodes, b = j*nx + i. Rows b < n: the PDE on
 * interior nodes, the boundary conditions on the wall nodes (x walls own the corners); row
 * n: particle number. The continuation appends Delta as unknown n + 1 and one row (the
 * arclength or branch-switching condition). Both Jacobians keep one sparsity pattern for the
 * whole run, so UMFPACK's symbolic analysis is done once and each Newton step costs one
 * numeric factorisation.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>
#include <suitesparse/umfpack.h>

#include "hydro_impl.h"
#include "vibrogas/order.h"
#include "vibrogas/refstate.h"

/* ---------------------------------------------------------------------- grid, stencils */

/* Fornberg's recursion (Math. Comp. 51, 699 (1988)): weights c[k*3 + d] of the derivative of
 * order d <= 2 at z from the values at the m nodes x[0..m-1] (m <= HY_ST). */
static void fornberg(const double *x, int m, double z, double *c)
{
    double c1 = 1.0, c4 = x[0] - z;
    memset(c, 0, (size_t)m * 3 * sizeof *c);
    c[0] = 1.0;
    for (int i = 1; i < m; ++i) {
        int mn = i < 2 ? i : 2;
        double c2 = 1.0, c5 = c4;
        c4 = x[i] - z;
        for (int j = 0; j < i; ++j) {
            double c3 = x[i] - x[j];
            c2 *= c3;
            if (j == i - 1) {
                for (int k = mn; k >= 1; --k)
                    c[i * 3 + k] = c1 * (k * c[(i - 1) * 3 + k - 1] - c5 * c[(i - 1) * 3 + k]) / c2;
                c[i * 3] = -c1 * c5 * c[(i - 1) * 3] / c2;
            }
            for (int k = mn; k >= 1; --k)
                c[j * 3 + k] = (c4 * c[j * 3 + k] - k * c[j * 3 + k - 1]) / c3;
            c[j * 3] = c4 * c[j * 3] / c3;
        }
        c1 = c2;
    }
}

/* Stencils of one direction: second derivative at interior nodes (5 central, 6 one-sided next
 * to a wall), first derivative at both walls (5 one-sided); fourth-order quadrature weights
 * (local cubic interpolants integrated by 3-point Gauss-Legendre). */
static int build_dir(hy_dir *d, size_t m, double stretch, int both_ends)
{
    d->m = m;
    d->x = malloc(m * sizeof *d->x);
    d->w = calloc(m, sizeof *d->w);
    d->d2_start = malloc(m * sizeof *d->d2_start);
    d->d2_len = malloc(m * sizeof *d->d2_len);
    d->d2 = calloc(m * HY_ST, sizeof *d->d2);
    d->d1 = calloc(m * HY_ST, sizeof *d->d1);
    if (!d->x || !d->w || !d->d2_start || !d->d2_len || !d->d2 || !d->d1) return -1;
    for (size_t i = 0; i < m; ++i) {
        double s = (double)i / (double)(m - 1), x;
        if (stretch <= 0.0)
            x = s;
        else if (!both_ends)
            x = 1.0 - sinh(stretch * (1.0 - s)) / sinh(stretch);
        else
            x = 0.5 + 0.5 * tanh(stretch * (2.0 * s - 1.0)) / tanh(stretch);
        d->x[i] = x;
    }
    d->x[0] = 0.0;
    d->x[m - 1] = 1.0;
    double c[HY_ST * 3];
    for (size_t i = 1; i + 1 < m; ++i) {
        size_t s0, len;
        if (i == 1) {
            s0 = 0;
            len = 6;
        } else if (i + 2 == m) {
            s0 = m - 6;
            len = 6;
        } else {
            s0 = i - 2;
            len = 5;
        }
        fornberg(d->x + s0, (int)len, d->x[i], c);
        d->d2_start[i] = s0;
        d->d2_len[i] = len;
        for (size_t k = 0; k < len; ++k) {
            d->d2[i * HY_ST + k] = c[k * 3 + 2];
            d->d1[i * HY_ST + k] = c[k * 3 + 1];
        }
    }
    fornberg(d->x, 5, 0.0, c);
    for (int k = 0; k < 5; ++k)
        d->d1_lo[k] = c[k * 3 + 1];
    fornberg(d->x + m - 5, 5, 1.0, c);
    for (int k = 0; k < 5; ++k)
        d->d1_hi[k] = c[k * 3 + 1];
    static const double gx[3] = {-0.7745966692414834, 0.0, 0.7745966692414834};
    static const double gw[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
    for (size_t k = 0; k + 1 < m; ++k) {
        size_t s0 = k == 0 ? 0 : (k + 3 > m ? m - 4 : k - 1);
        if (s0 + 4 > m) s0 = m - 4;
        double a = d->x[k], b = d->x[k + 1];
        for (int g = 0; g < 3; ++g) {
            double t = 0.5 * (a + b) + 0.5 * (b - a) * gx[g], wt = 0.5 * (b - a) * gw[g];
            for (size_t p = 0; p < 4; ++p) {
                double l = 1.0;
                for (size_t q = 0; q < 4; ++q)
                    if (q != p) l *= (t - d->x[s0 + q]) / (d->x[s0 + p] - d->x[s0 + q]);
                d->w[s0 + p] += wt * l;
            }
        }
    }
    return 0;
}

static void free_dir(hy_dir *d)
{
    free(d->x);
    free(d->w);
    free(d->d2_start);
    free(d->d2_len);
    free(d->d2);
    free(d->d1);
}

/* Local cubic (4-node) interpolation weights at t; *s0 receives the first node. */
static void interp4(const hy_dir *d, double t, size_t *s0, double l[4])
{
    size_t m = d->m, k = 0, hi = m - 1;
    while (hi - k > 1) { /* bisection for x[k] <= t < x[k+1] */
        size_t mid = (k + hi) / 2;
        if (d->x[mid] <= t)
            k = mid;
        else
            hi = mid;
    }
    size_t s = k == 0 ? 0 : k - 1;
    if (s + 4 > m) s = m - 4;
    *s0 = s;
    for (size_t p = 0; p < 4; ++p) {
        l[p] = 1.0;
        for (size_t q = 0; q < 4; ++q)
            if (q != p) l[p] *= (t - d->x[s + q]) / (d->x[s + p] - d->x[s + q]);
    }
}

/* ---------------------------------------------------------------------- assembly */

/* Appends one Jacobian entry. The first assembly records the pattern; later ones only the
 * values, in the same order. */
static inline void put(hy_mat *A, int row, int col, double v)
{
    if (A->recording) {
        A->ti[A->nz] = row;
        A->tj[A->nz] = col;
    }
    A->tx[A->nz++] = v;
}

static inline int is_pde(const vg_hydro *h, size_t i, size_t j)
{
    return i > 0 && i + 1 < h->gx.m && j > 0 && j + 1 < h->gy.m;
}

/* Zero normal derivative at a wall node (i, j) that is not on x = 0 (x walls own the corners):
 * five-point one-sided first derivative; the row's residual, its entries into A. */
static double neumann_row(const vg_hydro *h, const double *u, size_t i, size_t j, hy_mat *A)
{
    const size_t nx = h->gx.m, ny = h->gy.m;
    const int b = (int)(j * nx + i);
    double res = 0.0;
    if (i + 1 == nx) {
        for (size_t k = 0; k < 5; ++k) {
            res += h->gx.d1_hi[k] * u[j * nx + nx - 5 + k];
            if (A) put(A, b, (int)(j * nx + nx - 5 + k), h->gx.d1_hi[k]);
        }
        return res;
    }
    const double *w = j == 0 ? h->gy.d1_lo : h->gy.d1_hi;
    const size_t s0 = j == 0 ? 0 : ny - 5;
    for (size_t k = 0; k < 5; ++k) {
        res += w[k] * u[(s0 + k) * nx + i];
        if (A) put(A, b, (int)((s0 + k) * nx + i), w[k]);
    }
    return res;
}

/* Residual F(u, L; delta) into r (n + 1 values) and, if A != NULL, the Jacobian dF/d(u, L)
 * minus shift * B (B = 1/u on the PDE rows, see bmass) and dF/ddelta into fd when
 * fd != NULL. */
static void assemble_dilute(const vg_hydro *h, const double *u, double L, double delta, double *r,
                            hy_mat *A, double *fd, double shift)
{
    const size_t nx = h->gx.m, ny = h->gy.m, n = h->n;
    const double id2 = 1.0 / (delta * delta);
    const int vib = h->p.wall == VG_STABILITY_VIBRATING;
    for (size_t j = 0; j < ny; ++j)
        for (size_t i = 0; i < nx; ++i) {
            size_t b = j * nx + i;
            double res = 0.0, dL = 0.0;
            if (i == 0) {
                if (vib) {
                    for (size_t k = 0; k < 5; ++k) {
                        res += h->gx.d1_lo[k] * u[j * nx + k];
                        if (A) put(A, (int)b, (int)(j * nx + k), h->gx.d1_lo[k]);
                    }
                    res += 3.0 * L;
                    dL = 3.0;
                } else {
                    res = u[b] - 1.0;
                    if (A) put(A, (int)b, (int)b, 1.0);
                }
                if (fd) fd[b] = 0.0;
            } else if (i + 1 == nx || j == 0 || j + 1 == ny) {
                res = neumann_row(h, u, i, j, A);
                if (fd) fd[b] = 0.0;
            } else {
                const double *wx = h->gx.d2 + i * HY_ST, *wy = h->gy.d2 + j * HY_ST;
                size_t sx = h->gx.d2_start[i], lx = h->gx.d2_len[i];
                size_t sy = h->gy.d2_start[j], ly = h->gy.d2_len[j];
                double yy = 0.0;
                for (size_t k = 0; k < lx; ++k)
                    res += wx[k] * u[j * nx + sx + k];
                for (size_t k = 0; k < ly; ++k)
                    yy += wy[k] * u[(sy + k) * nx + i];
                double c = cbrt(u[b]), src = 3.0 * L * L / c;
                res += id2 * yy - src;
                dL = -6.0 * L / c;
                if (A) {
                    for (size_t k = 0; k < lx; ++k)
                        put(A, (int)b, (int)(j * nx + sx + k), wx[k]);
                    for (size_t k = 0; k < ly; ++k)
                        put(A, (int)b, (int)((sy + k) * nx + i), id2 * wy[k]);
                    put(A, (int)b, (int)b, L * L / (c * c * c * c) - shift / u[b]);
                }
                if (fd) fd[b] = -2.0 * id2 / delta * yy;
            }
            if (A) put(A, (int)b, (int)n, dL);
            r[b] = res;
        }
    double m = 0.0;
    for (size_t b = 0; b < n; ++b) {
        double c = cbrt(u[b]), wgt = h->W[b];
        m += wgt / (c * c);
        if (A) put(A, (int)n, (int)b, -(2.0 / 3.0) * L * wgt / (c * c * c * c * c));
    }
    if (A) put(A, (int)n, (int)n, m);
    r[n] = L * m - h->p.xi_star;
    if (fd) fd[n] = 0.0;
}

/* ------------------------------------------------------------------- the Enskog gas */

/*
 * The Enskog gas (docs/hydro.md 7). With p uniform, n = p/(T p*) and the heat flux
 * q = -k_eff kappa0 grad T, the energy balance in the variables of the dilute problem reads
 *     div(k grad u) = 3 L^2 s u^(-1/3),  k = k_eff(nu)/k_eff(0),  s = chi/p*^2
 * (the cooling rate chi zeta* (nT)^2/eta0 over the dilute zeta* p^2/eta0), the vibrating wall
 * k du/dx = -3L, and the particle number L mean(u^(-2/3)/p*) = xi*. The local area fraction
 * solves nu p*(nu) = cnu w with w = L u^(-2/3) (proportional to T_s/T x p), cnu = nu_bar/xi*.
 * All local functions depend on w only; their w-derivatives are central differences in ln w.
 */
static int dense_fn(const vg_hydro *h, double w, double f[3])
{
    vg_enskog e;
    if (vg_transport_enskog_at(h->p.alpha, h->p.sonine, h->cnu * w, &e) != VG_OK) return -1;
    f[0] = e.k_eff / h->k0;
    f[1] = e.chi / (e.p_star * e.p_star);
    f[2] = 1.0 / e.p_star;
    return 0;
}

/* Fills h->loc for the state u, L (HY_NLOC values per node); sets h->bad on failure. */
static void dense_local(vg_hydro *h, const double *u, double L)
{
    const double eps = 1e-5;
    h->bad = 0;
    for (size_t b = 0; b < h->n; ++b) {
        const double c = cbrt(u[b]), w = L / (c * c);
        double f0[3], fp[3], fm[3], *o = h->loc + HY_NLOC * b;
        if (!(w > 0.0) || dense_fn(h, w, f0) || dense_fn(h, w * exp(eps), fp) ||
            dense_fn(h, w * exp(-eps), fm)) {
            h->bad = 1;
            for (int k = 0; k < HY_NLOC; ++k)
                o[k] = NAN;
            continue;
        }
        /* d/dw = (1/w) d/dln w; d2/dw2 = (1/w^2)(d2/dln w^2 - d/dln w). */
        const double d1k = (fp[0] - fm[0]) / (2 * eps),
                     d2k = (fp[0] - 2 * f0[0] + fm[0]) / (eps * eps);
        o[0] = f0[0];
        o[1] = d1k / w;
        o[2] = (d2k - d1k) / (w * w);
        o[3] = f0[1];
        o[4] = (fp[1] - fm[1]) / (2 * eps * w);
        o[5] = f0[2];
        o[6] = (fp[2] - fm[2]) / (2 * eps * w);
    }
}

static void assemble_dense(vg_hydro *h, const double *u, double L, double delta, double *r,
                           hy_mat *A, double *fd, double shift)
{
    const size_t nx = h->gx.m, ny = h->gy.m, n = h->n;
    const double id2 = 1.0 / (delta * delta);
    dense_local(h, u, L);
    for (size_t j = 0; j < ny; ++j)
        for (size_t i = 0; i < nx; ++i) {
            const size_t b = j * nx + i;
            const double *o = h->loc + HY_NLOC * b;
            const double c = cbrt(u[b]), w = L / (c * c);
            const double k = o[0], k_u = o[1] * (-2.0 / 3.0) * w / u[b], k_L = o[1] * w / L;
            double res = 0.0, dL = 0.0;
            if (i == 0) { /* the vibrating wall (the only one of the Enskog option) */
                double D = 0.0;
                for (size_t q = 0; q < 5; ++q) {
                    D += h->gx.d1_lo[q] * u[j * nx + q];
                    if (A) put(A, (int)b, (int)(j * nx + q), k * h->gx.d1_lo[q]);
                }
                if (A) put(A, (int)b, (int)b, k_u * D);
                res = k * D + 3.0 * L;
                dL = k_L * D + 3.0;
                if (fd) fd[b] = 0.0;
            } else if (i + 1 == nx || j == 0 || j + 1 == ny) {
                res = neumann_row(h, u, i, j, A);
                if (fd) fd[b] = 0.0;
            } else {
                const double *wx = h->gx.d2 + i * HY_ST, *wy = h->gy.d2 + j * HY_ST;
                const double *vx = h->gx.d1 + i * HY_ST, *vy = h->gy.d1 + j * HY_ST;
                const size_t sx = h->gx.d2_start[i], lx = h->gx.d2_len[i];
                const size_t sy = h->gy.d2_start[j], ly = h->gy.d2_len[j];
                double xx = 0.0, yy = 0.0, dx = 0.0, dy = 0.0;
                for (size_t q = 0; q < lx; ++q) {
                    xx += wx[q] * u[j * nx + sx + q];
                    dx += vx[q] * u[j * nx + sx + q];
                }
                for (size_t q = 0; q < ly; ++q) {
                    yy += wy[q] * u[(sy + q) * nx + i];
                    dy += vy[q] * u[(sy + q) * nx + i];
                }
                const double lap = xx + id2 * yy, g2 = dx * dx + id2 * dy * dy;
                /* g = dk/du at fixed L; its derivatives from k(w), w = L u^(-2/3). */
                const double g = k_u;
                const double g_u = o[2] * (4.0 / 9.0) * w * w / (u[b] * u[b]) +
                                   o[1] * (10.0 / 9.0) * w / (u[b] * u[b]);
                const double g_L = -(2.0 / 3.0) * w / (u[b] * L) * (o[2] * w + o[1]);
                const double sv = o[3], s_u = o[4] * (-2.0 / 3.0) * w / u[b], s_L = o[4] * w / L;
                res = k * lap + g * g2 - 3.0 * L * L * sv / c;
                dL = k_L * lap + g_L * g2 - 6.0 * L * sv / c - 3.0 * L * L * s_L / c;
                if (A) {
                    for (size_t q = 0; q < lx; ++q)
                        put(A, (int)b, (int)(j * nx + sx + q), k * wx[q] + 2.0 * g * dx * vx[q]);
                    for (size_t q = 0; q < ly; ++q)
                        put(A, (int)b, (int)((sy + q) * nx + i),
                            id2 * (k * wy[q] + 2.0 * g * dy * vy[q]));
                    put(A, (int)b, (int)b,
                        k_u * lap + g_u * g2 -
                            3.0 * L * L * (s_u / c - sv / (3.0 * c * c * c * c)) - shift / u[b]);
                }
                if (fd) fd[b] = -2.0 * id2 / delta * (k * yy + g * dy * dy);
            }
            if (A) put(A, (int)b, (int)n, dL);
            r[b] = res;
        }
    double m = 0.0, mL = 0.0;
    for (size_t b = 0; b < n; ++b) {
        const double *o = h->loc + HY_NLOC * b;
        const double c = cbrt(u[b]), w = L / (c * c), wgt = h->W[b];
        const double ip = o[5], ip_u = o[6] * (-2.0 / 3.0) * w / u[b], ip_L = o[6] * w / L;
        m += wgt * ip / (c * c);
        mL += wgt * ip_L / (c * c);
        if (A)
            put(A, (int)n, (int)b,
                L * wgt * (-(2.0 / 3.0) * ip / (c * c * c * c * c) + ip_u / (c * c)));
    }
    if (A) put(A, (int)n, (int)n, m + L * mL);
    r[n] = L * m - h->p.xi_star;
    if (fd) fd[n] = 0.0;
}

static void assemble_s(vg_hydro *h, const double *u, double L, double delta, double *r, hy_mat *A,
                       double *fd, double shift)
{
    if (h->loc) /* the Enskog gas, also at the dilute start of its continuation */
        assemble_dense(h, u, L, delta, r, A, fd, shift);
    else
        assemble_dilute(h, u, L, delta, r, A, fd, shift);
}

static void assemble(vg_hydro *h, const double *u, double L, double delta, double *r, hy_mat *A,
                     double *fd)
{
    assemble_s(h, u, L, delta, r, A, fd, 0.0);
}

/* Factorises A (values in A->tx) with the pattern's symbolic analysis (made on first use). */
static vg_status factor(hy_mat *A)
{
    if (A->recording) {
        A->recording = 0;
        int status = umfpack_di_triplet_to_col(A->dim, A->dim, A->nz, A->ti, A->tj, A->tx, A->ap,
                                               A->ai, A->ax, A->map);
        if (status != UMFPACK_OK) return VG_FAIL(VG_ENOMEM, "UMFPACK triplet_to_col: %d", status);
        status =
            umfpack_di_symbolic(A->dim, A->dim, A->ap, A->ai, A->ax, &A->sym, A->control, NULL);
        if (status != UMFPACK_OK) return VG_FAIL(VG_ENOMEM, "UMFPACK symbolic: %d", status);
    } else {
        memset(A->ax, 0, (size_t)A->ap[A->dim] * sizeof *A->ax);
        for (int k = 0; k < A->nz; ++k)
            A->ax[A->map[k]] += A->tx[k];
    }
    if (A->num) umfpack_di_free_numeric(&A->num);
    int status = umfpack_di_numeric(A->ap, A->ai, A->ax, A->sym, &A->num, A->control, NULL);
    if (status != UMFPACK_OK) {
        if (A->num) umfpack_di_free_numeric(&A->num);
        return VG_FAIL(VG_ENOCONV, "singular Jacobian (UMFPACK numeric: %d)", status);
    }
    return VG_OK;
}

static vg_status solve(hy_mat *A, double *x, const double *b)
{
    int status = umfpack_di_solve(UMFPACK_A, A->ap, A->ai, A->ax, x, b, A->num, A->control, NULL);
    if (status != UMFPACK_OK) return VG_FAIL(VG_ENOCONV, "UMFPACK solve: %d", status);
    return VG_OK;
}

static int det_sign(const hy_mat *A)
{
    double mx, ex;
    if (umfpack_di_get_determinant(&mx, &ex, A->num, NULL) != UMFPACK_OK) return 0;
    return mx > 0.0 ? 1 : (mx < 0.0 ? -1 : 0);
}

static int mat_init(hy_mat *A, int dim, int nz_max)
{
    A->dim = dim;
    A->recording = 1;
    A->nz = 0;
    A->ti = malloc((size_t)nz_max * sizeof *A->ti);
    A->tj = malloc((size_t)nz_max * sizeof *A->tj);
    A->tx = malloc((size_t)nz_max * sizeof *A->tx);
    A->map = malloc((size_t)nz_max * sizeof *A->map);
    A->ap = malloc((size_t)(dim + 1) * sizeof *A->ap);
    A->ai = malloc((size_t)nz_max * sizeof *A->ai);
    A->ax = malloc((size_t)nz_max * sizeof *A->ax);
    umfpack_di_defaults(A->control);
    /* No iterative refinement: Newton corrects itself, and the inverse iterations only need
     * the direction of each solve. */
    A->control[UMFPACK_IRSTEP] = 0;
    /* METIS nested dissection: a third less fill than AMD on these 2D stencils. */
    A->control[UMFPACK_ORDERING] = UMFPACK_ORDERING_METIS;
    return A->ti && A->tj && A->tx && A->map && A->ap && A->ai && A->ax ? 0 : -1;
}

static void mat_free(hy_mat *A)
{
    if (A->num) umfpack_di_free_numeric(&A->num);
    if (A->sym) umfpack_di_free_symbolic(&A->sym);
    free(A->ti);
    free(A->tj);
    free(A->tx);
    free(A->map);
    free(A->ap);
    free(A->ai);
    free(A->ax);
}

/* Jacobian of the (u, L) system at (u, L, delta), factorised; residual into h->r. */
static vg_status jac(vg_hydro *h, const double *u, double L, double delta)
{
    h->u_b = u;
    h->J.nz = 0;
    assemble(h, u, L, delta, h->r, &h->J, NULL);
    if (h->bad) return VG_FAIL(VG_EPHYS, "the state's area fraction would pass 0.8 somewhere");
    return factor(&h->J);
}

static double max_abs(const double *v, size_t n)
{
    double m = 0.0;
    for (size_t k = 0; k < n; ++k)
        if (fabs(v[k]) > m) m = fabs(v[k]);
    return m;
}

/* Largest step fraction in (0, 1] that keeps every u above a fifth of its value. */
static double positive_step(const double *u, const double *du, size_t n)
{
    double lam = 1.0;
    for (size_t b = 0; b < n; ++b)
        if (u[b] + lam * du[b] < 0.2 * u[b]) lam = 0.8 * u[b] / -du[b];
    return lam;
}

/* Newton for F(u, L; delta) = 0 from (u, *L); in place. */
static vg_status newton(vg_hydro *h, double *u, double *L, double delta, int max_it, int *its)
{
    const size_t n = h->n;
    double prev = HUGE_VAL;
    for (int it = 0; it < max_it; ++it) {
        vg_status st = jac(h, u, *L, delta);
        if (st != VG_OK) return st;
        for (size_t k = 0; k <= n; ++k)
            h->r[k] = -h->r[k];
        if ((st = solve(&h->J, h->dz, h->r)) != VG_OK) return st;
        double lam = positive_step(u, h->dz, n);
        for (size_t b = 0; b < n; ++b)
            u[b] += lam * h->dz[b];
        *L += lam * h->dz[n];
        double rel = max_abs(h->dz, n) / max_abs(u, n);
        /* converged, or stalled at the rounding level of a stiff grid */
        if (lam == 1.0 && (rel < 1e-11 || (rel < 1e-8 && rel > 0.3 * prev))) {
            assemble(h, u, *L, delta, h->r, NULL, NULL);
            h->last_res = max_abs(h->r, n + 1);
            *its = it + 1;
            return VG_OK;
        }
        prev = rel;
    }
    return VG_FAIL(VG_ENOCONV, "Newton did not converge in %d iterations at Delta = %g", max_it,
                   delta);
}

/* ---------------------------------------------------------------------- public: setup */

vg_hydro_params vg_hydro_params_default(void)
{
    vg_hydro_params p = {0.95, VG_SONINE_FULL, 1.0, VG_STABILITY_VIBRATING, 64, 64, 2.0, 1.5, 0.0};
    return p;
}

static vg_status check_params(const vg_hydro_params *p)
{
    if (!p) return VG_FAIL(VG_EINVAL, "NULL parameters");
    if (!(p->alpha > 0.0 && p->alpha < 1.0))
        return VG_FAIL(VG_EINVAL, "alpha = %g outside (0, 1)", p->alpha);
    if (!(vg_transport_a(p->alpha, p->sonine) > 0.0))
        return VG_FAIL(VG_EINVAL, "a(alpha) <= 0 at alpha = %g: no reference state", p->alpha);
    if (!(p->xi_star > 0.0 && p->xi_star <= 5.0))
        return VG_FAIL(VG_EINVAL, "xi_x* = %g outside (0, 5]", p->xi_star);
    if (p->wall != VG_STABILITY_VIBRATING && p->wall != VG_STABILITY_THERMAL)
        return VG_FAIL(VG_EINVAL, "unknown wall %d", (int)p->wall);
    if (p->nx < 8 || p->nx > 4000 || p->ny < 8 || p->ny > 4000)
        return VG_FAIL(VG_EINVAL, "grid %zu x %zu outside 8..4000 nodes per direction", p->nx,
                       p->ny);
    if (p->nx * p->ny > 4000000)
        return VG_FAIL(VG_EINVAL, "grid %zu x %zu above 4e6 nodes", p->nx, p->ny);
    if (!(p->stretch_x >= 0.0 && p->stretch_x <= 8.0 && p->stretch_y >= 0.0 && p->stretch_y <= 8.0))
        return VG_FAIL(VG_EINVAL, "stretch factors (%g, %g) outside [0, 8]", p->stretch_x,
                       p->stretch_y);
    if (!(p->enskog_nu >= 0.0 && p->enskog_nu < 0.8))
        return VG_FAIL(VG_EINVAL, "Enskog area fraction %g outside [0, 0.8)", p->enskog_nu);
    if (p->enskog_nu > 0.0 && p->wall != VG_STABILITY_VIBRATING)
        return VG_FAIL(VG_EINVAL, "the Enskog gas is implemented for the vibrating wall only");
    return VG_OK;
}

vg_status vg_hydro_new(const vg_hydro_params *p, vg_hydro **out)
{
    if (!out) return VG_FAIL(VG_EINVAL, "NULL output");
    *out = NULL;
    vg_status st = check_params(p);
    if (st != VG_OK) return st;
    vg_hydro *h = calloc(1, sizeof *h);
    if (!h) return VG_FAIL(VG_ENOMEM, "hydro solver");
    h->p = *p;
    const double xi = p->xi_star;
    h->sqrt_a = sqrt(vg_transport_a(p->alpha, p->sonine));
    double e = vg_transport_e(p->alpha, p->sonine, 1.0, 1.0);
    h->tscale = p->wall == VG_STABILITY_VIBRATING ? e * e : 1.0;
    h->n = p->nx * p->ny;
    const size_t n = h->n;
    int nz_j = (int)(n * (HY_ST + HY_ST + 2) + 2 * n + 2);
    int nz_e = nz_j + (int)(2 * n + 4);
    if (build_dir(&h->gx, p->nx, p->stretch_x, 0) || build_dir(&h->gy, p->ny, p->stretch_y, 1) ||
        mat_init(&h->J, (int)n + 1, nz_j) || mat_init(&h->K, (int)n + 1, nz_j) ||
        mat_init(&h->E, (int)n + 2, nz_e) || !(h->W = malloc(n * sizeof *h->W)) ||
        !(h->mw = malloc(n * sizeof *h->mw)) || !(h->u = malloc(n * sizeof *h->u)) ||
        !(h->u1d = malloc(n * sizeof *h->u1d)) || !(h->r = malloc((n + 2) * sizeof *h->r)) ||
        !(h->dz = malloc((n + 2) * sizeof *h->dz)) || !(h->v = malloc((n + 2) * sizeof *h->v)) ||
        !(h->fd = malloc((n + 2) * sizeof *h->fd)) || !(h->wk = malloc((n + 2) * sizeof *h->wk)) ||
        (p->enskog_nu > 0.0 && !(h->loc = malloc(HY_NLOC * n * sizeof *h->loc)))) {
        vg_hydro_free(h);
        return VG_FAIL(VG_ENOMEM, "hydro solver (%zu x %zu nodes)", p->nx, p->ny);
    }
    for (size_t j = 0; j < p->ny; ++j)
        for (size_t i = 0; i < p->nx; ++i)
            h->W[j * p->nx + i] = h->gx.w[i] * h->gy.w[j];
    /* The closed form (Eq. 2.14) on the nodes, then Newton for the discrete 1D state. */
    const double sh = sinh(xi), ch = cosh(xi), s2 = 2.0 * xi + sinh(2.0 * xi);
    const double c0 = p->wall == VG_STABILITY_VIBRATING ? sh * sh : ch * ch;
    for (size_t i = 0; i < p->nx; ++i) {
        double z = vg_ref_xi_of_x(xi, h->gx.x[i]), c = cosh(xi - z), th = c * c / c0;
        double ui = th * sqrt(th);
        for (size_t j = 0; j < p->ny; ++j)
            h->u[j * p->nx + i] = ui;
    }
    h->L = s2 / (4.0 * c0);
    h->delta = 1.0;
    int its;
    /* Any Delta will do for the y-independent state; a small one keeps every q >= 1 mode far
     * from zero, so J is well conditioned. The Enskog gas: continuation in nu_bar from the
     * dilute state, the step halved where Newton fails. */
    const double nu_bar = p->enskog_nu;
    vg_transport tr;
    vg_transport_eval(p->alpha, p->sonine, &tr);
    h->k0 = tr.kappa_star - tr.mu_star;
    h->p.enskog_nu = 0.0;
    st = newton(h, h->u, &h->L, 0.2, 30, &its);
    double done = 0.0, step = nu_bar;
    while (st == VG_OK && done < nu_bar) {
        memcpy(h->wk, h->u, n * sizeof *h->u);
        double Lt = h->L;
        h->p.enskog_nu = fmin(nu_bar, done + step);
        h->cnu = h->p.enskog_nu / xi;
        if (newton(h, h->wk, &Lt, 0.2, 30, &its) == VG_OK) {
            memcpy(h->u, h->wk, n * sizeof *h->u);
            h->L = Lt;
            done = h->p.enskog_nu;
            step *= 2.0;
        } else if ((step *= 0.25) < 1e-4 * nu_bar) {
            st = VG_FAIL(VG_ENOCONV, "no 1D state of the Enskog gas at nu = %g (reached %g)",
                         nu_bar, done);
        }
    }
    h->p.enskog_nu = nu_bar;
    h->cnu = nu_bar / xi;
    if (st != VG_OK) {
        vg_hydro_free(h);
        return st;
    }
    memcpy(h->u1d, h->u, n * sizeof *h->u);
    h->L1d = h->L;
    h->its = its;
    for (size_t b = 0; b < n; ++b)
        h->mw[b] = h->W[b] / (h->u[b] * h->u[b]);
    *out = h;
    return VG_OK;
}

void vg_hydro_free(vg_hydro *h)
{
    if (!h) return;
    free_dir(&h->gx);
    free_dir(&h->gy);
    mat_free(&h->J);
    mat_free(&h->E);
    mat_free(&h->K);
    free(h->W);
    free(h->mw);
    free(h->u);
    free(h->u1d);
    free(h->r);
    free(h->dz);
    free(h->v);
    free(h->fd);
    free(h->wk);
    free(h->loc);
    free(h);
}

size_t vg_hydro_size(const vg_hydro *h)
{
    return h->n;
}
const double *vg_hydro_xnodes(const vg_hydro *h)
{
    return h->gx.x;
}
const double *vg_hydro_ynodes(const vg_hydro *h)
{
    return h->gy.x;
}
const double *vg_hydro_u(const vg_hydro *h)
{
    return h->u;
}
double vg_hydro_L(const vg_hydro *h)
{
    return h->L;
}
double vg_hydro_delta(const vg_hydro *h)
{
    return h->delta;
}
size_t vg_hydro_ny(const vg_hydro *h)
{
    return h->gy.m;
}

double vg_hydro_mean_inv_theta(const vg_hydro *h)
{
    double m = 0.0;
    for (size_t b = 0; b < h->n; ++b) {
        double c = cbrt(h->u[b]);
        m += h->W[b] / (c * c);
    }
    return m;
}
vg_status vg_hydro_n_over_nbar(const vg_hydro *h, double *n)
{
    if (!h || !n) return VG_FAIL(VG_EINVAL, "NULL argument");
    if (!(h->p.enskog_nu > 0.0)) {
        const double mean = vg_hydro_mean_inv_theta(h);
        for (size_t b = 0; b < h->n; ++b)
            n[b] = 1.0 / (pow(h->u[b], 2.0 / 3.0) * mean);
        return VG_OK;
    }
    for (size_t b = 0; b < h->n; ++b) {
        vg_enskog e;
        const double c = cbrt(h->u[b]);
        vg_status st = vg_transport_enskog_at(h->p.alpha, h->p.sonine, h->cnu * h->L / (c * c), &e);
        if (st != VG_OK) return st;
        n[b] = e.nu / h->p.enskog_nu;
    }
    return VG_OK;
}

double vg_hydro_lx(const vg_hydro *h)
{
    return h->p.xi_star / h->sqrt_a;
}
double vg_hydro_tscale(const vg_hydro *h)
{
    return h->tscale;
}

vg_status vg_hydro_reset_1d(vg_hydro *h, double delta)
{
    if (!h || !(delta > 0.0)) return VG_FAIL(VG_EINVAL, "Delta = %g must be positive", delta);
    memcpy(h->u, h->u1d, h->n * sizeof *h->u);
    h->L = h->L1d;
    h->delta = delta;
    return VG_OK;
}

vg_status vg_hydro_set_state(vg_hydro *h, const double *u, double L, double delta)
{
    if (!h || !u) return VG_FAIL(VG_EINVAL, "NULL argument");
    if (!(delta > 0.0 && delta <= 1e4) || !(L > 0.0))
        return VG_FAIL(VG_EINVAL, "state with Delta = %g, L = %g", delta, L);
    for (size_t b = 0; b < h->n; ++b)
        if (!(u[b] > 0.0)) return VG_FAIL(VG_EINVAL, "u[%zu] = %g is not positive", b, u[b]);
    memcpy(h->u, u, h->n * sizeof *u);
    h->L = L;
    h->delta = delta;
    return VG_OK;
}

vg_status vg_hydro_solve(vg_hydro *h, double delta)
{
    if (!h || !(delta > 0.0 && delta <= 1e4))
        return VG_FAIL(VG_EINVAL, "Delta = %g outside (0, 1e4]", delta);
    double *u = h->wk, L = h->L; /* wk has n + 2 entries; newton leaves dz, r, J */
    memcpy(u, h->u, h->n * sizeof *u);
    int its;
    vg_status st = newton(h, u, &L, delta, 40, &its);
    if (st != VG_OK) return st;
    memcpy(h->u, u, h->n * sizeof *u);
    h->L = L;
    h->delta = delta;
    h->its = its;
    return VG_OK;
}

/* ---------------------------------------------------------------------- stability */

/*
 * The pencil J v = s B v of the pseudo-dynamics. B is the heat capacity of the energy
 * equation at fixed pressure: n dT/dt is proportional to (1/u) du/dt, so B = 1/u on the rows
 * of the PDE and 0 on the boundary and particle-number rows (docs/hydro.md 3). Any positive B
 * gives the same signs; this one keeps the eigenvalues of a dense cluster moderate.
 */
static double bmass(const vg_hydro *h, size_t b)
{
    return is_pde(h, b % h->gx.m, b / h->gx.m) ? 1.0 / h->u_b[b] : 0.0;
}

/* Eigenvalue of the pencil nearest @p shift, by inverse iteration with the factorised
 * A = J - shift B, from @p start (n + 1 values; NULL: a fixed vector with every symmetry).
 * The eigenvector is left in h->v. NaN if it does not settle. */
static double eig_near(vg_hydro *h, hy_mat *A, double shift, const double *start, int max_it)
{
    const size_t n = h->n;
    double *v = h->v, *w = h->dz, *bv = h->fd;
    for (size_t b = 0; b <= n; ++b) {
        if (start) {
            v[b] = start[b];
        } else {
            double t = sin((double)b * 12.9898 + 0.5) * 43758.5453;
            v[b] = b < n ? t - floor(t) - 0.5 : 0.0;
        }
    }
    double s = NAN, prev = NAN;
    for (int it = 0; it < max_it; ++it) {
        double bb = 0.0;
        for (size_t b = 0; b < n; ++b) {
            bv[b] = bmass(h, b) * v[b];
            bb += bv[b] * bv[b];
        }
        bv[n] = 0.0;
        if (solve(A, w, bv) != VG_OK) return NAN;
        double bw = 0.0, ww = 0.0;
        for (size_t b = 0; b < n; ++b) {
            bw += bv[b] * bmass(h, b) * w[b];
            ww += w[b] * w[b];
        }
        if (!(ww > 0.0) || bw == 0.0) return NAN;
        s = shift + bb / bw;
        double nw = 1.0 / sqrt(ww);
        for (size_t b = 0; b <= n; ++b)
            v[b] = w[b] * nw;
        if (it > 2 && fabs(s - prev) <= 1e-10 * fabs(s) + 1e-14) return s;
        prev = s;
    }
    return fabs(s - prev) <= 1e-6 * fabs(s) ? s : NAN;
}

/* The eigenvalue of the current state nearest @p shift, from @p start (NULL: fixed vector):
 * one factorisation of J - shift B. Eigenvector in h->v. */
static double eig_track(vg_hydro *h, double shift, const double *start)
{
    h->u_b = h->u;
    h->K.nz = 0;
    assemble_s(h, h->u, h->L, h->delta, h->r, &h->K, NULL, shift);
    if (factor(&h->K) != VG_OK) return NAN;
    return eig_near(h, &h->K, shift, start, 60);
}

/* Eigenvalue nearest zero at the factorised h->J (state in h->u_b). */
static double sigma0(vg_hydro *h, int max_it)
{
    return eig_near(h, &h->J, 0.0, NULL, max_it);
}

/* ---------------------------------------------------------------------- observables */

static double lnn_at(const vg_hydro *h, const double *lnn, double x, double eta)
{
    size_t sx, sy;
    double lx[4], ly[4], v = 0.0;
    interp4(&h->gx, x, &sx, lx);
    interp4(&h->gy, eta, &sy, ly);
    for (size_t q = 0; q < 4; ++q)
        for (size_t p = 0; p < 4; ++p)
            v += ly[q] * lx[p] * lnn[(sy + q) * h->gx.m + sx + p];
    return v;
}

vg_status vg_hydro_bins(const vg_hydro *h, size_t mx, size_t my, double *nb, double *Tb)
{
    if (!h || mx < 1 || my < 1) return VG_FAIL(VG_EINVAL, "empty bin grid");
    const size_t n = h->n;
    double *lnn = malloc(2 * n * sizeof *lnn);
    if (!lnn) return VG_FAIL(VG_ENOMEM, "bins");
    const double mean = vg_hydro_mean_inv_theta(h);
    if (h->p.enskog_nu > 0.0) {
        /* ln(n / n_bar) and ln(n T / (n_bar T_s)) = ln(n/n_bar) + (2/3) ln u, interpolated
         * separately; T of a bin is the density-weighted mean, as the engines measure it. */
        vg_status st = vg_hydro_n_over_nbar(h, lnn);
        if (st != VG_OK) {
            free(lnn);
            return st;
        }
        for (size_t b = 0; b < n; ++b) {
            lnn[b] = log(lnn[b]);
            lnn[n + b] = lnn[b] + (2.0 / 3.0) * log(h->u[b]);
        }
    } else {
        for (size_t b = 0; b < n; ++b)
            lnn[b] = -(2.0 / 3.0) * log(h->u[b]) - log(mean); /* ln(n / n_bar) */
    }
    static const double gx[3] = {-0.7745966692414834, 0.0, 0.7745966692414834};
    static const double gw[3] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};
    for (size_t iy = 0; iy < my; ++iy)
        for (size_t ix = 0; ix < mx; ++ix) {
            double sn = 0.0, sinv = 0.0, snt = 0.0; /* bin means of n, 1/theta, n T */
            for (int a = 0; a < 3; ++a)
                for (int c = 0; c < 3; ++c) {
                    double x = ((double)ix + 0.5 + 0.5 * gx[a]) / (double)mx;
                    double e = ((double)iy + 0.5 + 0.5 * gx[c]) / (double)my;
                    double nv = exp(lnn_at(h, lnn, x, e));
                    sn += gw[a] * gw[c] * nv;
                    sinv += gw[a] * gw[c] * nv * mean;
                    if (h->p.enskog_nu > 0.0) snt += gw[a] * gw[c] * exp(lnn_at(h, lnn + n, x, e));
                }
            if (nb) nb[iy * mx + ix] = sn;
            /* T of a bin as the engines measure it: kinetic energy per particle, i.e. the
             * density-weighted mean; with n T = p uniform that is T_s / mean(1/theta). */
            if (Tb)
                Tb[iy * mx + ix] = h->p.enskog_nu > 0.0 ? h->tscale * snt / sn : h->tscale / sinv;
        }
    free(lnn);
    return VG_OK;
}

/* Nodes from the peak (b) along one direction until n falls to half its peak value; with
 * @p nn (n on the nodes, the Enskog gas) from n itself, else from u (n ~ u^(-2/3)). */
static double half_width_nodes(const vg_hydro *h, const double *nn, size_t b, int dir)
{
    const size_t nx = h->gx.m, ny = h->gy.m;
    size_t i = b % nx, j = b / nx, best = 0;
    const double u_half = h->u[b] * pow(2.0, 1.5); /* n ~ u^(-2/3): n/2 at u * 2^(3/2) */
    for (int sgn = -1; sgn <= 1; sgn += 2) {
        size_t k = 0;
        long ii = (long)i, jj = (long)j;
        for (;;) {
            if (dir == 0)
                ii += sgn;
            else
                jj += sgn;
            if (ii < 0 || jj < 0 || ii >= (long)nx || jj >= (long)ny) {
                k = (size_t)-1;
                break;
            }
            ++k;
            if (nn ? nn[(size_t)jj * nx + (size_t)ii] <= 0.5 * nn[b]
                   : h->u[(size_t)jj * nx + (size_t)ii] >= u_half)
                break;
        }
        if (k != (size_t)-1 && (best == 0 || k < best)) best = k;
    }
    return best == 0 ? HUGE_VAL : (double)best;
}

static vg_status observe(vg_hydro *h, vg_hydro_obs *o, int with_sigma)
{
    const size_t n = h->n;
    memset(o, 0, sizeof *o);
    o->delta = h->delta;
    o->L = h->L;
    double umin = HUGE_VAL;
    size_t bmin = 0;
    for (size_t b = 0; b < n; ++b) {
        if (h->u[b] < umin) {
            umin = h->u[b];
            bmin = b;
        }
    }
    double cmin = cbrt(umin);
    o->min_T = h->tscale * cmin * cmin;
    double *nn = NULL;
    if (h->p.enskog_nu > 0.0) {
        /* n = p/(T p*): still largest where T is smallest; p/(n_bar T_s) = L/xi*. */
        if (!(nn = malloc(n * sizeof *nn))) return VG_FAIL(VG_ENOMEM, "observe");
        vg_status st = vg_hydro_n_over_nbar(h, nn);
        if (st != VG_OK) {
            free(nn);
            return st;
        }
        o->p = h->tscale * h->L / h->p.xi_star;
        o->max_n_over_nbar = nn[bmin];
    } else {
        const double mean = vg_hydro_mean_inv_theta(h);
        o->p = h->tscale / mean;
        o->max_n_over_nbar = 1.0 / (cmin * cmin * mean);
    }
    double wx = half_width_nodes(h, nn, bmin, 0), wy = half_width_nodes(h, nn, bmin, 1);
    free(nn);
    o->nodes_per_half_width = wx < wy ? wx : wy;
    /* |f1| on the engines' default bins (about lambda_bar/2). */
    double lx = vg_hydro_lx(h);
    size_t mx = (size_t)lround(2.0 * lx), my = (size_t)lround(2.0 * lx * h->delta);
    if (mx < 4) mx = 4;
    if (my < 2) my = 2;
    double *nb = malloc(mx * my * sizeof *nb), *rb = malloc(my * sizeof *rb);
    if (!nb || !rb) {
        free(nb);
        free(rb);
        return VG_FAIL(VG_ENOMEM, "bins");
    }
    vg_status st = vg_hydro_bins(h, mx, my, nb, NULL);
    if (st == VG_OK) st = vg_order_rho_bar(nb, mx, my, 0.75, 1.0, rb, NULL);
    o->f1 = st == VG_OK ? fabs(vg_order_fq(rb, my, 1)) : NAN;
    free(nb);
    free(rb);
    if (st != VG_OK) return st;
    o->newton_iterations = h->its;
    o->residual = h->last_res;
    o->n_unstable = -1;
    o->sigma_c = NAN;
    if (with_sigma) {
        if ((st = jac(h, h->u, h->L, h->delta)) != VG_OK) return st;
        o->sigma_c = sigma0(h, 200);
    }
    return VG_OK;
}

vg_status vg_hydro_observe(vg_hydro *h, vg_hydro_obs *o)
{
    if (!h || !o) return VG_FAIL(VG_EINVAL, "NULL argument");
    return observe(h, o, 1);
}

/* ---------------------------------------------------------------------- continuation */

vg_hydro_cont vg_hydro_cont_default(double delta_min, double delta_max)
{
    vg_hydro_cont c = {delta_min, delta_max, 41, 200, 0.02, 0.1, 200.0, 0};
    return c;
}

/* Weighted inner product of extended vectors (u, L, delta), each part relative to its size:
 * sum W (du/u1d)^2 + (dL/L1d)^2 + (dDelta/Delta_b)^2, so that a step ds is a relative change. */
static double dot_ext(const vg_hydro *h, const double *a, const double *b)
{
    double s = 0.0;
    for (size_t k = 0; k < h->n; ++k)
        s += h->mw[k] * a[k] * b[k];
    s += a[h->n] * b[h->n] / (h->L1d * h->L1d);
    s += a[h->n + 1] * b[h->n + 1] / (h->dscale * h->dscale);
    return s;
}

/* Corrector: F(z) = 0 and <t, z - z0> = ds, unknowns z = (u, L, delta), from the prediction
 * in z (in place). */
/* Assembles the extended Jacobian at z with the arclength row t and factorises it. */
static vg_status build_E(vg_hydro *h, const double *z, const double *t)
{
    const size_t n = h->n;
    h->E.nz = 0;
    assemble(h, z, z[n], z[n + 1], h->r, &h->E, h->fd);
    if (h->bad) return VG_FAIL(VG_EPHYS, "the state's area fraction would pass 0.8 somewhere");
    for (size_t b = 0; b <= n; ++b)
        put(&h->E, (int)b, (int)n + 1, h->fd[b]);
    for (size_t k = 0; k < n; ++k)
        put(&h->E, (int)n + 1, (int)k, h->mw[k] * t[k]);
    put(&h->E, (int)n + 1, (int)n, t[n] / (h->L1d * h->L1d));
    put(&h->E, (int)n + 1, (int)n + 1, t[n + 1] / (h->dscale * h->dscale));
    return factor(&h->E);
}

/* Sign of det J from the factorised E = [[J, f], [c^T, d]]: det E = det J (d - c^T J^-1 f)
 * and (E^-1)_{last, last} = 1 / (d - c^T J^-1 f). */
static int det_sign_J_from_E(vg_hydro *h)
{
    const size_t n = h->n;
    memset(h->r, 0, (n + 2) * sizeof *h->r);
    h->r[n + 1] = 1.0;
    if (solve(&h->E, h->dz, h->r) != VG_OK || h->dz[n + 1] == 0.0) return 0;
    return det_sign(&h->E) * (h->dz[n + 1] > 0.0 ? 1 : -1);
}

/*
 * Corrector: F(z) = 0 and <t, z - z0> = ds, unknowns z = (u, L, delta), from the prediction
 * in z (in place). Chord iterations: the extended Jacobian is refactorised only when the
 * contraction slows; with @p reuse the factorisation left by the last state starts them.
 */
static vg_status corrector(vg_hydro *h, double *z, const double *z0, const double *t, double ds,
                           int max_it, int *its, int reuse)
{
    const size_t n = h->n;
    double *rhs = h->r, *dz = h->dz, prev = HUGE_VAL;
    int refactor = !reuse || !h->E.num;
    for (int it = 0; it < max_it; ++it) {
        double delta = z[n + 1];
        if (!(delta > 0.0)) return VG_FAIL(VG_ENOCONV, "continuation reached Delta <= 0");
        vg_status st;
        if (refactor) {
            if ((st = build_E(h, z, t)) != VG_OK) return st;
            refactor = 0;
        } else {
            assemble(h, z, z[n], delta, rhs, NULL, NULL);
        }
        for (size_t k = 0; k < n + 2; ++k)
            h->wk[k] = z[k] - z0[k];
        rhs[n + 1] = dot_ext(h, t, h->wk) - ds;
        for (size_t k = 0; k < n + 2; ++k)
            rhs[k] = -rhs[k];
        if ((st = solve(&h->E, dz, rhs)) != VG_OK) return st;
        double lam = positive_step(z, dz, n);
        for (size_t k = 0; k < n + 2; ++k)
            z[k] += lam * dz[k];
        double rel = max_abs(dz, n) / max_abs(z, n);
        if (lam == 1.0 && rel < 1e-10 && fabs(dz[n + 1]) < 1e-10 * z[n + 1]) {
            assemble(h, z, z[n], z[n + 1], h->r, NULL, NULL);
            h->last_res = max_abs(h->r, n + 1);
            *its = it + 1;
            return VG_OK;
        }
        if (!(rel < 0.4 * prev) || lam < 1.0) refactor = 1;
        prev = rel;
    }
    return VG_FAIL(VG_ENOCONV, "continuation corrector did not converge");
}

typedef struct bp_ctx {
    vg_hydro *h;
    int fail;
} bp_ctx;

static double bp_fn(double d, void *vp)
{
    bp_ctx *c = vp;
    if (jac(c->h, c->h->u1d, c->h->L1d, d) != VG_OK) {
        c->fail = 1;
        return NAN;
    }
    double s = sigma0(c->h, 400);
    if (!isfinite(s)) c->fail = 1;
    return s;
}

/* Branch point between d_lo (det sign s_lo) and d_hi: bisection on the sign of det J to 2 %,
 * then Brent's method on the eigenvalue nearest zero (which is then the crossing one). NaN on
 * failure. */
static double locate_branch(vg_hydro *h, double d_lo, double d_hi, int s_lo)
{
    for (int it = 0; it < 60 && d_hi - d_lo > 2e-2 * d_lo; ++it) {
        double mid = 0.5 * (d_lo + d_hi);
        if (jac(h, h->u1d, h->L1d, mid) != VG_OK) return NAN;
        if (det_sign(&h->J) == s_lo)
            d_lo = mid;
        else
            d_hi = mid;
    }
    bp_ctx c = {h, 0};
    double f_lo = bp_fn(d_lo, &c), f_hi = bp_fn(d_hi, &c);
    if (c.fail || !(f_lo * f_hi < 0.0)) return 0.5 * (d_lo + d_hi);
    gsl_function F = {bp_fn, &c};
    gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    if (!s) return NAN;
    double root = NAN;
    if (gsl_root_fsolver_set(s, &F, d_lo, d_hi) == GSL_SUCCESS) {
        for (int it = 0; it < 100 && !c.fail; ++it) {
            gsl_root_fsolver_iterate(s);
            double lo = gsl_root_fsolver_x_lower(s), hi = gsl_root_fsolver_x_upper(s);
            root = gsl_root_fsolver_root(s);
            if (gsl_root_test_interval(lo, hi, 0.0, 1e-12) == GSL_SUCCESS) break;
        }
    }
    gsl_root_fsolver_free(s);
    return c.fail ? NAN : root;
}

static vg_status report(vg_hydro *h, vg_hydro_point_fn fn, void *ctx, int branch,
                        vg_hydro_kind kind, vg_hydro_obs *o)
{
    if (fn && fn(ctx, branch, kind, o, h)) return VG_FAIL(VG_EINTR, "continuation stopped");
    return VG_OK;
}

/* Branch 0: the 1D state at points_1d values of Delta; its unstable count from det sign
 * changes, started from a Delta small enough that every q >= 1 mode is damped. Returns the
 * first branch point in range (NaN if none) and the count just below it. */
static vg_status branch0(vg_hydro *h, const vg_hydro_cont *c, vg_hydro_point_fn fn, void *ctx,
                         double *d_branch, int *n_below, int *sign_below)
{
    *d_branch = NAN;
    *n_below = 0;
    *sign_below = 0;
    double d = c->delta_min < 0.05 ? c->delta_min : 0.05;
    vg_status st = jac(h, h->u1d, h->L1d, d);
    if (st != VG_OK) return st;
    int sgn = det_sign(&h->J), count = 0;
    /* steps between det evaluations: the q-th crossing is near q times the first, so a
     * ratio below 2 sees each of them */
    const double ratio = 1.5;
    size_t k = 0;
    while (k < c->points_1d) {
        double target = c->points_1d == 1
                            ? c->delta_min
                            : c->delta_min + (c->delta_max - c->delta_min) * (double)k /
                                                 (double)(c->points_1d - 1);
        /* below the range only the crossings' parity and count matter: larger steps */
        double r = d < c->delta_min ? 1.9 : ratio;
        double next = d * r < target ? d * r : target;
        if (!(next > d)) next = target;
        if ((st = jac(h, h->u1d, h->L1d, next)) != VG_OK) return st;
        int s2 = det_sign(&h->J);
        if (s2 != sgn) {
            ++count;
            /* only the first crossing (the q = 1 mode) is located; it must lie in range */
            double db = count == 1 ? locate_branch(h, d, next, sgn) : NAN;
            if (count == 1 && !isfinite(db))
                return VG_FAIL(VG_ENOCONV, "branch point near Delta = %g", next);
            if (count == 1 && db >= c->delta_min && db <= c->delta_max) {
                *d_branch = db;
                *n_below = count - 1;
                *sign_below = sgn;
                memcpy(h->u, h->u1d, h->n * sizeof *h->u);
                h->L = h->L1d;
                h->delta = db;
                vg_hydro_obs o;
                if ((st = observe(h, &o, 0)) != VG_OK) return st;
                o.sigma_c = 0.0;
                o.n_unstable = count - 1;
                if ((st = report(h, fn, ctx, 0, VG_HYDRO_BRANCH_POINT, &o)) != VG_OK) return st;
            }
            sgn = s2;
        }
        d = next;
        if (next == target) {
            memcpy(h->u, h->u1d, h->n * sizeof *h->u);
            h->L = h->L1d;
            h->delta = target;
            h->its = 0;
            vg_hydro_obs o;
            if ((st = observe(h, &o, 0)) != VG_OK) return st;
            o.n_unstable = count;
            if ((st = report(h, fn, ctx, 0, VG_HYDRO_REGULAR, &o)) != VG_OK) return st;
            ++k;
        }
    }
    return VG_OK;
}

/* Work space of branch 1. */
typedef struct br1 {
    double *z0, *zp, *tp, *z, *t, *vc, lam_c;
} br1;

/* Puts the solver's state to z and reports it with its observables. */
static vg_status state_obs(vg_hydro *h, const double *z, int its, vg_hydro_obs *o)
{
    memcpy(h->u, z, h->n * sizeof *z);
    h->L = z[h->n];
    h->delta = z[h->n + 1];
    h->its = its;
    return observe(h, o, 0);
}

/*
 * det J changed sign between zp (sign s_prev) and the state at arclength ds from it along tp:
 * bisection in the arclength (each a corrector from zp) to 1e-4 of ds. The located state is
 * left in b->z and reported: a fold if Delta has an extremum there (the tangent's Delta
 * component changes sign), else a branch point on branch 1.
 */
static vg_status refine_crossing(vg_hydro *h, br1 *b, double ds, int s_prev, vg_hydro_kind *kind)
{
    const size_t n = h->n, ne = n + 2;
    double lo = 0.0, hi = ds;
    int its;
    for (int it = 0; it < 14; ++it) {
        double mid = 0.5 * (lo + hi);
        for (size_t k = 0; k < ne; ++k)
            b->z[k] = b->zp[k] + mid * b->tp[k];
        vg_status st = corrector(h, b->z, b->zp, b->tp, mid, 30, &its, 0);
        if (st != VG_OK) return st;
        if ((st = build_E(h, b->z, b->tp)) != VG_OK) return st;
        if (det_sign_J_from_E(h) == s_prev)
            lo = mid;
        else
            hi = mid;
    }
    /* tangent's Delta component at the ends of the bracket: the fold test */
    double dlo = 0.0, dhi = 0.0;
    for (int e = 0; e < 2; ++e) {
        double sa = e == 0 ? lo : hi;
        for (size_t k = 0; k < ne; ++k)
            b->z[k] = b->zp[k] + sa * b->tp[k];
        vg_status st = corrector(h, b->z, b->zp, b->tp, sa, 30, &its, 0);
        if (st != VG_OK) return st;
        if (e == 0)
            dlo = b->z[n + 1];
        else
            dhi = b->z[n + 1];
    }
    /* dDelta/ds at the crossing, against the direction of travel before it */
    double before = b->tp[n + 1];
    *kind = ((dhi - dlo) * before < 0.0 || fabs(dhi - dlo) < 1e-3 * fabs(before) * (hi - lo))
                ? VG_HYDRO_FOLD
                : VG_HYDRO_BRANCH_POINT;
    return VG_OK;
}

vg_status vg_hydro_bifurcation(vg_hydro *h, const vg_hydro_cont *c, vg_hydro_point_fn fn, void *ctx,
                               vg_hydro_summary *out)
{
    if (!h || !c || !out) return VG_FAIL(VG_EINVAL, "NULL argument");
    vg_hydro_summary sm = {NAN, NAN, NAN, -1, NAN, 0, "no branch point in range"};
    *out = sm;
    if (!(c->delta_min > 0.0 && c->delta_max > c->delta_min && c->delta_max <= 1e4))
        return VG_FAIL(VG_EINVAL, "Delta range [%g, %g] is not an interval in (0, 1e4]",
                       c->delta_min, c->delta_max);
    if (c->points_1d < 2 || c->max_points < 2 || !(c->ds > 0.0) || !(c->ds_max >= c->ds) ||
        !(c->max_n_over_nbar > 1.0))
        return VG_FAIL(VG_EINVAL, "bad continuation settings");
    const size_t n = h->n, ne = n + 2;
    double db;
    int n_below, sign_below;
    vg_status st = branch0(h, c, fn, ctx, &db, &n_below, &sign_below);
    if (st != VG_OK || !isfinite(db)) {
        out->delta_branch = db;
        return st;
    }
    sm.delta_branch = db;
    h->dscale = db;
    /* Null vector at the branch point: inverse iteration converges to it. */
    if ((st = jac(h, h->u1d, h->L1d, db)) != VG_OK) return st;
    (void)sigma0(h, 400);
    br1 b = {0};
    double *blk = malloc((6 * ne) * sizeof *blk);
    if (!blk) return VG_FAIL(VG_ENOMEM, "continuation");
    b.z0 = blk;
    b.zp = blk + ne;
    b.tp = blk + 2 * ne;
    b.z = blk + 3 * ne;
    b.t = blk + 4 * ne;
    b.vc = blk + 5 * ne;
    memcpy(b.vc, h->v, (n + 1) * sizeof *b.vc);
    memcpy(b.z0, h->u1d, n * sizeof *b.z0);
    b.z0[n] = h->L1d;
    b.z0[n + 1] = db;
    for (size_t k = 0; k <= n; ++k)
        b.t[k] = h->v[k];
    b.t[n + 1] = 0.0;
    double tn = sqrt(dot_ext(h, b.t, b.t));
    /* Orientation: the cluster at y = 0 (u smallest at the corner x = L_x, y = 0). */
    double sign = b.t[h->gx.m - 1] < 0.0 ? 1.0 : -1.0;
    for (size_t k = 0; k < ne; ++k)
        b.t[k] *= sign / tn;
    /* First state: F = 0 with <t, z - z_b> = eps, Delta free. */
    const double eps = 0.01;
    for (size_t k = 0; k < ne; ++k)
        b.z[k] = b.z0[k] + eps * b.t[k];
    int its, prev_sign = sign_below;
    double ds = c->ds, f1sq_num = 0.0, f1sq_den = 0.0;
    for (size_t pt = 0; pt < c->max_points; ++pt) {
        double step = eps;
        if (pt == 0) {
            memcpy(b.zp, b.z0, ne * sizeof *b.zp);
            memcpy(b.tp, b.t, ne * sizeof *b.tp);
            if ((st = corrector(h, b.z, b.z0, b.t, eps, 30, &its, 0)) != VG_OK) {
                sm.stop = "could not leave the branch point";
                break;
            }
        } else {
            /* predictor along the secant, corrector with step control */
            memcpy(b.tp, b.t, ne * sizeof *b.tp);
            for (;;) {
                for (size_t k = 0; k < ne; ++k)
                    b.z[k] = b.zp[k] + ds * b.t[k];
                st = corrector(h, b.z, b.zp, b.t, ds, 16, &its, 1);
                if (st == VG_OK) {
                    /* keep going forward, and do not jump across a fold onto another part
                     * of the branch */
                    for (size_t k = 0; k < ne; ++k)
                        h->wk[k] = b.z[k] - b.zp[k];
                    double cs = dot_ext(h, h->wk, b.t) / sqrt(dot_ext(h, h->wk, h->wk));
                    double jump = 0.0;
                    for (size_t k = 0; k < n; ++k)
                        if (fabs(h->wk[k]) > jump * b.zp[k]) jump = fabs(h->wk[k]) / b.zp[k];
                    if (cs > 0.5 && jump < 0.3) break;
                    st = VG_FAIL(VG_ENOCONV, "continuation turned back or jumped");
                }
                ds *= 0.5;
                if (ds < 1e-6) break;
            }
            if (st != VG_OK) {
                sm.stop = "step fell below 1e-6 (Newton failed)";
                st = VG_OK;
                break;
            }
            step = ds;
            if (its <= 8 && ds * 1.5 <= c->ds_max) ds *= 1.5;
            if (its >= 13) ds *= 0.7;
        }
        /* new secant */
        for (size_t k = 0; k < ne; ++k)
            h->wk[k] = b.z[k] - b.zp[k];
        double sn = sqrt(dot_ext(h, h->wk, h->wk));
        for (size_t k = 0; k < ne; ++k)
            b.t[k] = h->wk[k] / sn;
        vg_hydro_obs o;
        /* E at the new state and tangent: the sign of det J, and the next chord matrix */
        if ((st = state_obs(h, b.z, its, &o)) != VG_OK || (st = build_E(h, b.z, b.t)) != VG_OK)
            break;
        int dsg = det_sign_J_from_E(h);
        if (pt == 0) sm.subcritical = h->delta < db ? 1 : 0;
        if (pt > 0 && dsg != prev_sign) {
            /* a fold or a branch point between the last state and this one: locate it */
            double *keep = malloc(ne * sizeof *keep);
            if (!keep) {
                st = VG_FAIL(VG_ENOMEM, "continuation");
                break;
            }
            memcpy(keep, b.z, ne * sizeof *keep);
            vg_hydro_kind kind;
            st = refine_crossing(h, &b, step, prev_sign, &kind);
            vg_hydro_obs of;
            if (st == VG_OK) st = state_obs(h, b.z, its, &of);
            if (st == VG_OK) {
                of.n_unstable = -1;
                of.sigma_c = 0.0;
                if (kind == VG_HYDRO_FOLD && sm.subcritical == 1 && !isfinite(sm.delta_fold)) {
                    sm.delta_fold = of.delta;
                    sm.f1_fold = of.f1;
                }
                st = report(h, fn, ctx, 1, kind, &of);
            }
            memcpy(b.z, keep, ne * sizeof *keep);
            free(keep);
            if (st == VG_OK) st = state_obs(h, b.z, its, &o);
            if (st == VG_OK) st = build_E(h, b.z, b.t);
            if (st != VG_OK) break;
        }
        prev_sign = dsg;
        /* the critical mode's eigenvalue, followed from the last state (optional) */
        double lam = NAN;
        if (c->eigen) {
            lam = eig_track(h, b.lam_c, b.vc);
            if (!isfinite(lam)) lam = eig_track(h, b.lam_c, NULL);
            if (isfinite(lam)) {
                b.lam_c = lam;
                memcpy(b.vc, h->v, (n + 1) * sizeof *b.vc);
            }
            if ((st = build_E(h, b.z, b.t)) != VG_OK) break; /* eig_track used K, not E */
        }
        /* Stability from the sign of det J: it is the parity of the number of real positive
         * eigenvalues (complex pairs do not change it), relative to the 1D state just below
         * the branch point, which has n_below of them. */
        o.sigma_c = lam;
        o.n_unstable = n_below + (dsg != sign_below ? 1 : 0);
        if (pt < 3 && h->delta != db) {
            f1sq_num += o.f1 * o.f1 * (h->delta - db);
            f1sq_den += (h->delta - db) * (h->delta - db);
        }
        memcpy(b.zp, b.z, ne * sizeof *b.zp);
        sm.points = pt + 1;
        if ((st = report(h, fn, ctx, 1, VG_HYDRO_REGULAR, &o)) != VG_OK) break;
        if (h->delta < c->delta_min || h->delta > c->delta_max) {
            sm.stop = "left the Delta range";
            break;
        }
        if (o.max_n_over_nbar > c->max_n_over_nbar) {
            sm.stop = "max n/n_bar passed the limit";
            break;
        }
        if (pt + 1 == c->max_points) sm.stop = "reached the most states";
    }
    if (f1sq_den > 0.0) sm.f1sq_slope = f1sq_num / f1sq_den;
    free(blk);
    *out = sm;
    return st;
}
