/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Spectrum of the 2D granular Navier-Stokes equations linearized about a steady flow-free
 * state (docs/stability.md, "Growth rates"). Chebyshev collocation in x (or in xi), GSL's
 * nonsymmetric eigen-solver on the problem reduced to standard form.
 *
 * Amplitudes (dn, dT, du_x ~ cos k y, du_y ~ sin k y) = (N, Th, U, V)(x) exp(s t), m = 1,
 * with the base state n(x), T(x), p = n T uniform, eta = eta* eta0, kappa = kappa* kappa0,
 * mu = mu* T kappa0 / n, cooling zeta n T = zeta* p^2 / eta0, eta0 = sqrt(T/pi)/(2 sigma),
 * kappa0 = 4 eta0:
 *   continuity  s N       = -(n U)' - k n V
 *   momentum x  n s U     = -(P_xx)' + k S,     P_xx = dp - eta (U' - k V),  S = eta (V' - k U)
 *   momentum y  n s V     = S' + k P_yy,        P_yy = dp - eta (k V - U'),  dp = T N + n Th
 *   energy      n s Th    = -[n T' U + p (U' + k V) + Q' + k^2 (kappa Th + mu N)
 *                             + zeta* p / eta0 (2 dp - p Th / (2 T))]
 *   heat flux   Q = dq_x  = -kappa Th' - kappa T' Th / (2 T) - mu N' - mu n' (3 Th/(2T) - N/n)
 * (dkappa = kappa Th/(2T), dmu = mu (3 Th/(2T) - N/n), deta0 = eta0 Th/(2T)). Boundary rows
 * replace the energy and momentum equations at the two end nodes: U = 0, V' = 0, and Q = 0 at
 * x = L_x; Q = v_b dp (or v_b P_xx), Th = 0 or Q = 0 at x = 0. N is carried on the interior
 * nodes and extended to the ends by the interpolating polynomial of degree N - 2, and
 * continuity is collocated on the interior nodes only.
 *
 * The six end values of Th, U, V are eliminated through the boundary rows; the interior rows
 * then read B s z = A z with B diagonal (n, n, n, 1), solved as s z = B^-1 A z.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_permutation.h>
#include <gsl/gsl_roots.h>
#include <gsl/gsl_vector.h>

#include "linear_impl.h"
#include "stability_impl.h"
#include "vibrogas/refstate.h"

/* Last: lapacke.h brings <complex.h>, whose macro I is a field name in stability.h. */
#include <lapacke.h>
#undef I

#define NB           6    /* eliminated end values */
#define LIN_RESOLVED 1e-7 /* agreement between the two degrees that makes a mode resolved */

struct lin_disc {
    lin_problem pb;
    size_t N, np, M, MI;
    double *s;                   /* nodes in the collocation coordinate */
    double *Dx;                  /* d/dx at the nodes, np x np */
    double *E;                   /* interior -> all nodes interpolation of N, np x (N-1) */
    double *DE;                  /* Dx E, np x (N-1) */
    double *n, *T, *nx, *Tx;     /* base state */
    double *eta, *kap, *mu, *cz; /* eta, kappa, mu, zeta* p / eta0 at the nodes */
    double *R;                   /* assembled rows, M x M */
    double *Q;                   /* scratch: node-wise linear forms, 3 x np x M */
    double *P;                   /* end values from interior ones, NB x MI */
    size_t bcol[NB], brow[NB];   /* eliminated columns and their rows */
    size_t *icol, *irow;         /* the others, MI each */
    double *Bd;                  /* diagonal of B on the interior rows */
    double *A;                   /* MI x MI standard-form matrix, row-major */
    double *wr, *wi;             /* its eigenvalues */
    double *vr;                  /* right eigenvectors (LAPACK dgeev layout), MI x MI */
};

/* Column of each unknown. */
static size_t cT(const lin_disc *d, size_t j)
{
    (void)d;
    return j;
}
static size_t cU(const lin_disc *d, size_t j)
{
    return d->np + j;
}
static size_t cV(const lin_disc *d, size_t j)
{
    return 2 * d->np + j;
}
static size_t cN(const lin_disc *d, size_t m)
{
    return 3 * d->np + m;
} /* node m + 1 */

double lin_disc_node(const lin_disc *d, size_t j)
{
    return d->s[j];
}

void lin_disc_free(lin_disc *d)
{
    if (!d) return;
    free(d->s);
    free(d->Dx);
    free(d->E);
    free(d->DE);
    free(d->n);
    free(d->R);
    free(d->Q);
    free(d->P);
    free(d->icol);
    free(d->Bd);
    free(d->A);
    free(d->wr);
    free(d->vr);
    free(d);
}

lin_disc *lin_disc_new(const lin_problem *pb, size_t N)
{
    lin_disc *d = calloc(1, sizeof *d);
    if (!d) return NULL;
    d->pb = *pb;
    d->N = N;
    d->np = N + 1;
    d->M = 4 * N + 2;
    d->MI = d->M - NB;
    size_t np = d->np, ni = N - 1, M = d->M, MI = d->MI;
    d->s = malloc(np * sizeof *d->s);
    d->Dx = malloc(np * np * sizeof *d->Dx);
    d->E = calloc(np * ni, sizeof *d->E);
    d->DE = malloc(np * ni * sizeof *d->DE);
    d->n = malloc(8 * np * sizeof *d->n);
    d->R = malloc(M * M * sizeof *d->R);
    d->Q = malloc(3 * np * M * sizeof *d->Q);
    d->P = malloc(NB * MI * sizeof *d->P);
    d->icol = malloc(2 * MI * sizeof *d->icol);
    d->Bd = malloc(MI * sizeof *d->Bd);
    d->A = malloc(MI * MI * sizeof *d->A);
    d->wr = malloc(2 * MI * sizeof *d->wr);
    if (!d->s || !d->Dx || !d->E || !d->DE || !d->n || !d->R || !d->Q || !d->P || !d->icol ||
        !d->Bd || !d->A || !d->wr) {
        lin_disc_free(d);
        return NULL;
    }
    d->irow = d->icol + MI;
    d->wi = d->wr + MI;
    d->T = d->n + np;
    d->nx = d->n + 2 * np;
    d->Tx = d->n + 3 * np;
    d->eta = d->n + 4 * np;
    d->kap = d->n + 5 * np;
    d->mu = d->n + 6 * np;
    d->cz = d->n + 7 * np;

    stab_cheb_diff(N, pb->S, d->Dx); /* d/ds */
    const double sigma = pb->sigma;
    for (size_t j = 0; j < np; ++j) {
        double b[5];
        d->s[j] = 0.5 * pb->S * (1.0 + cos(VG_PI * (double)j / (double)N));
        pb->base(pb->ctx, d->s[j], b);
        for (size_t l = 0; l < np; ++l)
            d->Dx[j * np + l] *= b[0];
        d->n[j] = b[1];
        d->T[j] = b[2];
        d->nx[j] = b[3];
        d->Tx[j] = b[4];
        double eta0 = sqrt(b[2] / VG_PI) / (2.0 * sigma), kap0 = 4.0 * eta0;
        d->eta[j] = pb->eta_s * eta0;
        d->kap[j] = pb->kappa_s * kap0;
        d->mu[j] = pb->mu_s * b[2] * kap0 / b[1];
        d->cz[j] = pb->zeta_s * pb->p / eta0;
    }
    /* Barycentric interpolation through the interior nodes cos(pi j / N), j = 1..N-1 (the
     * zeros of U_{N-1}; weights (-1)^j sin^2(pi j / N), Berrut & Trefethen, SIAM Rev. 46,
     * 501, 2004), evaluated at the two end nodes; identity inside. */
    for (size_t m = 0; m < ni; ++m)
        d->E[(m + 1) * ni + m] = 1.0;
    for (size_t e = 0; e < 2; ++e) {
        size_t row = e ? N : 0;
        double xe = e ? -1.0 : 1.0, den = 0.0;
        for (size_t m = 0; m < ni; ++m) {
            double th = VG_PI * (double)(m + 1) / (double)N, sn = sin(th);
            double w = ((m + 1) % 2 ? -1.0 : 1.0) * sn * sn / (xe - cos(th));
            d->E[row * ni + m] = w;
            den += w;
        }
        for (size_t m = 0; m < ni; ++m)
            d->E[row * ni + m] /= den;
    }
    for (size_t j = 0; j < np; ++j)
        for (size_t m = 0; m < ni; ++m) {
            double a = 0.0;
            for (size_t l = 0; l < np; ++l)
                a += d->Dx[j * np + l] * d->E[l * ni + m];
            d->DE[j * ni + m] = a;
        }
    /* End values eliminated, and the rows that fix them: energy rows hold the heat-flux
     * conditions, momentum rows U = 0 and V' = 0. Rows are ordered like the columns. */
    d->bcol[0] = cT(d, 0);
    d->bcol[1] = cT(d, N);
    d->bcol[2] = cU(d, 0);
    d->bcol[3] = cU(d, N);
    d->bcol[4] = cV(d, 0);
    d->bcol[5] = cV(d, N);
    memcpy(d->brow, d->bcol, sizeof d->brow);
    size_t k = 0;
    for (size_t c = 0; c < M; ++c) {
        int is_b = 0;
        for (size_t b = 0; b < NB; ++b)
            is_b |= d->bcol[b] == c;
        if (is_b) continue;
        d->icol[k] = d->irow[k] = c;
        d->Bd[k] = c < 3 * np ? d->n[c % np] : 1.0;
        ++k;
    }
    return d;
}

/* Linear forms: row += c * (quantity at node j). */
static void add_T(const lin_disc *d, double *row, size_t j, double c)
{
    row[cT(d, j)] += c;
}
static void add_U(const lin_disc *d, double *row, size_t j, double c)
{
    row[cU(d, j)] += c;
}
static void add_V(const lin_disc *d, double *row, size_t j, double c)
{
    row[cV(d, j)] += c;
}
static void add_N(const lin_disc *d, double *row, size_t j, double c)
{
    for (size_t m = 0; m + 1 < d->N; ++m)
        row[cN(d, m)] += c * d->E[j * (d->N - 1) + m];
}
/* Derivatives: c * d/dx of the field at node j. */
static void add_D(const lin_disc *d, double *row, size_t col0, size_t j, double c)
{
    for (size_t l = 0; l < d->np; ++l)
        row[col0 + l] += c * d->Dx[j * d->np + l];
}
static void add_DN(const lin_disc *d, double *row, size_t j, double c)
{
    for (size_t m = 0; m + 1 < d->N; ++m)
        row[cN(d, m)] += c * d->DE[j * (d->N - 1) + m];
}
static void add_dp(const lin_disc *d, double *row, size_t j, double c)
{
    add_N(d, row, j, c * d->T[j]);
    add_T(d, row, j, c * d->n[j]);
}
/* row += c * sum_l Dx[j][l] F_l, F the node-wise forms in @p F (np x M). */
static void add_DF(const lin_disc *d, double *row, const double *F, size_t j, double c)
{
    for (size_t l = 0; l < d->np; ++l) {
        double w = c * d->Dx[j * d->np + l];
        const double *f = F + l * d->M;
        for (size_t q = 0; q < d->M; ++q)
            row[q] += w * f[q];
    }
}

/* Assembles R at wavenumber k and reduces it to the standard matrix A. */
static vg_status lin_assemble(lin_disc *d, double k)
{
    const size_t np = d->np, N = d->N, M = d->M, MI = d->MI;
    const lin_problem *pb = &d->pb;
    double *Q = d->Q, *Pxx = d->Q + np * M, *S = d->Q + 2 * np * M;
    memset(d->R, 0, M * M * sizeof *d->R);
    memset(d->Q, 0, 3 * np * M * sizeof *d->Q);
    for (size_t j = 0; j < np; ++j) {
        double *q = Q + j * M, *px = Pxx + j * M, *sx = S + j * M;
        double T = d->T[j], n = d->n[j], kap = d->kap[j], mu = d->mu[j], eta = d->eta[j];
        add_D(d, q, cT(d, 0), j, -kap);
        add_T(d, q, j, -kap * d->Tx[j] / (2.0 * T) - 1.5 * mu * d->nx[j] / T);
        add_DN(d, q, j, -mu);
        add_N(d, q, j, mu * d->nx[j] / n);
        add_dp(d, px, j, 1.0);
        add_D(d, px, cU(d, 0), j, -eta);
        add_V(d, px, j, eta * k);
        add_D(d, sx, cV(d, 0), j, eta);
        add_U(d, sx, j, -eta * k);
    }
    for (size_t j = 0; j < np; ++j) {
        double *re = d->R + cT(d, j) * M, *rx = d->R + cU(d, j) * M, *ry = d->R + cV(d, j) * M;
        if (j == 0 || j == N) {
            /* boundary rows */
            add_U(d, rx, j, 1.0);
            add_D(d, ry, cV(d, 0), j, 1.0);
            if (j == 0 || pb->wall == LIN_WALL_ADIABATIC) {
                memcpy(re, Q + j * M, M * sizeof *re);
            } else if (pb->wall == LIN_WALL_THERMAL) {
                add_T(d, re, j, 1.0);
            } else {
                memcpy(re, Q + j * M, M * sizeof *re);
                const double *w = pb->power == VG_LINEAR_POWER_PXX ? Pxx + j * M : NULL;
                if (w) {
                    for (size_t c = 0; c < M; ++c)
                        re[c] -= pb->v_b * w[c];
                } else {
                    add_dp(d, re, j, -pb->v_b);
                }
            }
            continue;
        }
        double T = d->T[j], n = d->n[j], p = pb->p;
        /* energy: n s Th = -[...] */
        add_U(d, re, j, -n * d->Tx[j]);
        add_D(d, re, cU(d, 0), j, -p);
        add_V(d, re, j, -p * k);
        add_DF(d, re, Q, j, -1.0);
        add_T(d, re, j, -k * k * d->kap[j] + d->cz[j] * p / (2.0 * T));
        add_N(d, re, j, -k * k * d->mu[j]);
        add_dp(d, re, j, -2.0 * d->cz[j]);
        /* momentum x: n s U = -P_xx' + k S */
        add_DF(d, rx, Pxx, j, -1.0);
        for (size_t c = 0; c < M; ++c)
            rx[c] += k * S[j * M + c];
        /* momentum y: n s V = S' + k P_yy, P_yy = dp - eta (k V - U') */
        add_DF(d, ry, S, j, 1.0);
        add_dp(d, ry, j, k);
        add_V(d, ry, j, -k * k * d->eta[j]);
        add_D(d, ry, cU(d, 0), j, k * d->eta[j]);
        /* continuity (interior node j = m + 1): s N = -(n U)' - k n V */
        double *rc = d->R + cN(d, j - 1) * M;
        for (size_t l = 0; l < np; ++l)
            rc[cU(d, l)] -= d->Dx[j * np + l] * d->n[l];
        add_V(d, rc, j, -k * n);
    }
    /* End values: C_bb b + C_bi z = 0, b = P z with P = -C_bb^-1 C_bi. */
    double cbb[NB * NB];
    for (size_t a = 0; a < NB; ++a)
        for (size_t b = 0; b < NB; ++b)
            cbb[a * NB + b] = d->R[d->brow[a] * M + d->bcol[b]];
    gsl_matrix_view Cv = gsl_matrix_view_array(cbb, NB, NB);
    gsl_permutation *perm = gsl_permutation_alloc(NB);
    if (!perm) return VG_FAIL(VG_ENOMEM, "linear operator: permutation");
    int sgn;
    int rc = gsl_linalg_LU_decomp(&Cv.matrix, perm, &sgn);
    double umin = INFINITY, umax = 0.0; /* pivots of U: a crude condition estimate */
    for (size_t a = 0; a < NB; ++a) {
        umin = fmin(umin, fabs(cbb[a * NB + a]));
        umax = fmax(umax, fabs(cbb[a * NB + a]));
    }
    if (rc != GSL_SUCCESS || !(umin > 1e-13 * umax)) {
        gsl_permutation_free(perm);
        return VG_FAIL(VG_EGSL, "linear operator: singular boundary conditions (k = %g)", k);
    }
    double rhs[NB];
    gsl_vector_view rv = gsl_vector_view_array(rhs, NB);
    for (size_t c = 0; c < MI; ++c) {
        for (size_t a = 0; a < NB; ++a)
            rhs[a] = -d->R[d->brow[a] * M + d->icol[c]];
        gsl_linalg_LU_svx(&Cv.matrix, perm, &rv.vector);
        for (size_t a = 0; a < NB; ++a)
            d->P[a * MI + c] = rhs[a];
    }
    gsl_permutation_free(perm);
    for (size_t r = 0; r < MI; ++r) {
        const double *row = d->R + d->irow[r] * M;
        double inv = 1.0 / d->Bd[r];
        for (size_t c = 0; c < MI; ++c) {
            double a = row[d->icol[c]];
            for (size_t b = 0; b < NB; ++b)
                a += row[d->bcol[b]] * d->P[b * MI + c];
            d->A[r * MI + c] = a * inv;
        }
    }
    return VG_OK;
}

/* Eigenvalues (and with @p vectors the right eigenvectors) of the standard matrix at k, by
 * LAPACK's dgeev (balancing, Hessenberg QR with aggressive early deflation), into d->wr,
 * d->wi (and d->vr). */
static vg_status lin_eigen(lin_disc *d, double k, int vectors)
{
    vg_status st = lin_assemble(d, k);
    if (st != VG_OK) return st;
    const lapack_int n = (lapack_int)d->MI;
    if (vectors && !d->vr) {
        d->vr = malloc(d->MI * d->MI * sizeof *d->vr);
        if (!d->vr) return VG_FAIL(VG_ENOMEM, "linear operator: eigenvectors");
    }
    lapack_int info = LAPACKE_dgeev(LAPACK_ROW_MAJOR, 'N', vectors ? 'V' : 'N', n, d->A, n, d->wr,
                                    d->wi, NULL, n, vectors ? d->vr : NULL, n);
    if (info != 0)
        return VG_FAIL(VG_EGSL, "linear operator eigenvalues (k = %g): LAPACK dgeev info %d", k,
                       (int)info);
    return VG_OK;
}

typedef struct cand {
    double re, im;
} cand;

static int cand_cmp(const void *a, const void *b)
{
    const cand *x = a, *y = b;
    return (x->re < y->re) - (x->re > y->re); /* decreasing Re */
}

vg_status lin_spectrum(lin_disc *hi, lin_disc *lo, double k, double cmin, double cmax,
                       size_t max_modes, vg_linear_mode *modes, size_t *n_modes)
{
    return lin_spectrum_v(hi, lo, k, cmin, cmax, 0, max_modes, modes, n_modes);
}

vg_status lin_spectrum_v(lin_disc *hi, lin_disc *lo, double k, double cmin, double cmax,
                         int vectors, size_t max_modes, vg_linear_mode *modes, size_t *n_modes)
{
    *n_modes = 0;
    vg_status st = lin_eigen(lo, k, 0);
    if (st != VG_OK) return st;
    size_t nlo = lo->MI;
    cand *cl = malloc((nlo + hi->MI) * sizeof *cl);
    if (!cl) return VG_FAIL(VG_ENOMEM, "linear spectrum");
    for (size_t i = 0; i < nlo; ++i) {
        cl[i].re = lo->wr[i];
        cl[i].im = fabs(lo->wi[i]);
    }
    st = lin_eigen(hi, k, vectors);
    if (st != VG_OK) {
        free(cl);
        return st;
    }
    cand *ch = cl + nlo;
    size_t nh = 0;
    const double scale = fabs(cmax);
    for (size_t i = 0; i < hi->MI; ++i) {
        double re = hi->wr[i], im = hi->wi[i];
        if (im < -1e-12 * (fabs(re) + scale)) continue; /* one of each complex pair */
        ch[nh].re = re;
        ch[nh].im = fabs(im);
        ++nh;
    }
    qsort(ch, nh, sizeof *ch, cand_cmp);
    int edge_done = 0;
    for (size_t i = 0; i < nh && *n_modes < max_modes; ++i) {
        double tol = LIN_RESOLVED * (hypot(ch[i].re, ch[i].im) + scale), best = INFINITY;
        for (size_t m = 0; m < nlo; ++m)
            best = fmin(best, hypot(ch[i].re - cl[m].re, ch[i].im - cl[m].im));
        if (!(best <= tol)) continue; /* not resolved */
        int real = ch[i].im <= tol;
        if (real && ch[i].re >= cmin - tol && ch[i].re <= cmax + tol) continue; /* continuum */
        if (!edge_done && ch[i].re < cmax) {
            modes[(*n_modes)++] = (vg_linear_mode){cmax, 0.0, NAN, 1};
            edge_done = 1;
            if (*n_modes == max_modes) break;
        }
        modes[(*n_modes)++] = (vg_linear_mode){ch[i].re, real ? 0.0 : ch[i].im, NAN, 0};
    }
    if (!edge_done && *n_modes < max_modes)
        modes[(*n_modes)++] = (vg_linear_mode){cmax, 0.0, NAN, 1};
    free(cl);
    return VG_OK;
}

/* As lin_vector() on the eigenpairs that lin_eigen(d, k, 1) left in d. */
static vg_status pick_vector(lin_disc *d, double *re, double *im, double *out[8])
{
    size_t best = 0;
    double dist = INFINITY;
    for (size_t i = 0; i < d->MI; ++i) {
        double dd = hypot(d->wr[i] - *re, d->wi[i] - *im);
        if (dd < dist) {
            dist = dd;
            best = i;
        }
    }
    *re = d->wr[best];
    *im = d->wi[best];
    const size_t np = d->np, MI = d->MI, ni = d->N - 1;
    double *zr = calloc(2 * d->M, sizeof *zr);
    if (!zr) return VG_FAIL(VG_ENOMEM, "linear eigenfunction");
    double *zi = zr + d->M;
    /* dgeev: a real eigenvalue's vector is column best; a pair (best, best + 1) with
     * wi[best] > 0 has v = col(best) + i col(best + 1), its conjugate the other one */
    size_t c0 = best, c1 = best;
    double sg = 0.0;
    if (d->wi[best] != 0.0) {
        if (d->wi[best] > 0.0) {
            c1 = best + 1;
            sg = 1.0;
        } else {
            c0 = best - 1;
            c1 = best;
            sg = -1.0;
        }
    }
    for (size_t c = 0; c < MI; ++c) {
        zr[d->icol[c]] = d->vr[c * MI + c0];
        zi[d->icol[c]] = sg * d->vr[c * MI + c1];
    }
    for (size_t b = 0; b < NB; ++b) {
        double ar = 0.0, ai = 0.0;
        for (size_t c = 0; c < MI; ++c) {
            ar += d->P[b * MI + c] * zr[d->icol[c]];
            ai += d->P[b * MI + c] * zi[d->icol[c]];
        }
        zr[d->bcol[b]] = ar;
        zi[d->bcol[b]] = ai;
    }
    /* node values: dn / n_bar (n_bar = 1 in the public units), dT, du_x, du_y */
    for (size_t j = 0; j < np; ++j) {
        double nr = 0.0, nim = 0.0;
        for (size_t m = 0; m < ni; ++m) {
            nr += d->E[j * ni + m] * zr[cN(d, m)];
            nim += d->E[j * ni + m] * zi[cN(d, m)];
        }
        out[0][j] = nr;
        out[1][j] = nim;
        out[2][j] = zr[cT(d, j)];
        out[3][j] = zi[cT(d, j)];
        out[4][j] = zr[cU(d, j)];
        out[5][j] = zi[cU(d, j)];
        out[6][j] = zr[cV(d, j)];
        out[7][j] = zi[cV(d, j)];
    }
    free(zr);
    /* normalise: max |dn| = 1, dn real and positive there */
    size_t jm = 0;
    double amax = -1.0;
    for (size_t j = 0; j < np; ++j) {
        double a = hypot(out[0][j], out[1][j]);
        if (a > amax) {
            amax = a;
            jm = j;
        }
    }
    if (!(amax > 0.0)) return VG_FAIL(VG_ENOCONV, "linear eigenfunction without density");
    double cr = out[0][jm] / (amax * amax), ci = -out[1][jm] / (amax * amax); /* 1 / dn(jm) */
    for (size_t f = 0; f < 8; f += 2)
        for (size_t j = 0; j < np; ++j) {
            double a = out[f][j], b = out[f + 1][j];
            out[f][j] = a * cr - b * ci;
            out[f + 1][j] = a * ci + b * cr;
        }
    return VG_OK;
}

vg_status lin_vector(lin_disc *d, double k, double *re, double *im, double *out[8])
{
    vg_status st = lin_eigen(d, k, 1);
    return st != VG_OK ? st : pick_vector(d, re, im, out);
}

/* ------------------------------------------------------------------------------------------ */
/* The public problem: the reference state in xi, units lambda_bar = m = n_bar = 1.            */

struct vg_linear {
    vg_linear_params prm;
    vg_transport tr;
    double lx, sqrt_a, t0, p, cmin, cmax;
    lin_disc *hi, *lo;
    double *buf; /* eigenfunction scratch, 8 x np */
};

static void ref_base(void *ctx, double xi, double out[5])
{
    const vg_linear *w = ctx;
    double xs = w->prm.xi_star, u = xs - xi, cu = cosh(u), cs = cosh(xs);
    double n = (2.0 * xs + sinh(2.0 * xs)) / (4.0 * xs * cu * cu);
    double T = w->t0 * (cu / cs) * (cu / cs);
    double g = w->sqrt_a * n; /* dxi/dx = sqrt(a) / lambda_R, lambda_R = 1 / n */
    out[0] = g;
    out[1] = n;
    out[2] = T;
    out[4] = -2.0 * tanh(u) * T * g;
    out[3] = -n * out[4] / T;
}

static size_t coprime_lower(size_t N)
{
    size_t m = (3 * N) / 4;
    for (;; ++m) {
        size_t a = N, b = m;
        while (b) {
            size_t t = a % b;
            a = b;
            b = t;
        }
        if (a == 1) return m;
    }
}

size_t vg_linear_default_points(double xi_star)
{
    if (!(xi_star > 0.0)) return 32;
    double n = ceil(24.0 + 8.0 * xi_star * xi_star);
    return n < 32.0 ? 32 : n > 400.0 ? 400 : (size_t)n;
}

vg_status vg_linear_new(const vg_linear_params *p, vg_linear **out)
{
    *out = NULL;
    if (!p) return VG_FAIL(VG_EINVAL, "linear: no parameters");
    size_t N = p->points ? p->points : vg_linear_default_points(p->xi_star);
    if (!(p->xi_star > 0.0 && p->xi_star <= 5.0))
        return VG_FAIL(VG_EINVAL, "linear: xi* must be in (0, 5], got %g", p->xi_star);
    if (N < 16 || N > 400)
        return VG_FAIL(VG_EINVAL, "linear: points must be in 16..400, got %zu", N);
    if (p->wall != VG_STABILITY_VIBRATING && p->wall != VG_STABILITY_THERMAL)
        return VG_FAIL(VG_EINVAL, "linear: bad wall");
    if (p->power != VG_LINEAR_POWER_P && p->power != VG_LINEAR_POWER_PXX)
        return VG_FAIL(VG_EINVAL, "linear: bad wall power model");
    if (!(p->alpha > 0.0 && p->alpha < 1.0))
        return VG_FAIL(VG_EINVAL, "linear: alpha must be in (0, 1), got %g", p->alpha);
    vg_linear *w = calloc(1, sizeof *w);
    if (!w) return VG_FAIL(VG_ENOMEM, "linear workspace");
    w->prm = *p;
    w->prm.points = N;
    vg_status st = vg_transport_eval(p->alpha, p->sonine, &w->tr);
    if (st != VG_OK) {
        free(w);
        return st;
    }
    if (!(w->tr.a > 0.0)) {
        free(w);
        return VG_FAIL(VG_EINVAL, "linear: a(alpha) <= 0 at alpha = %g (kappa* <= mu*)", p->alpha);
    }
    const double xs = p->xi_star;
    w->sqrt_a = sqrt(w->tr.a);
    w->lx = xs / w->sqrt_a;
    if (p->wall == VG_STABILITY_VIBRATING) {
        double e = vg_transport_e(p->alpha, p->sonine, 1.0, 1.0) / tanh(xs);
        w->t0 = e * e; /* Eq. 2.20 with m = v_b = 1 */
    } else {
        w->t0 = 1.0;
    }
    w->p = w->t0 * (2.0 * xs + sinh(2.0 * xs)) / (4.0 * xs * cosh(xs) * cosh(xs)); /* Eq. 2.19 */
    const double sigma = 1.0 / (2.0 * sqrt(2.0)); /* lambda_bar = 1 at n_bar = 1 */
    /* continuum: -(p / eta(x)) (1 - mu* / kappa*), eta ~ sqrt(T), T from T_0R (x = 0) down to
     * T_0R / cosh^2 xi* (x = L_x) */
    double eta_w = w->tr.eta_star * sqrt(w->t0 / VG_PI) / (2.0 * sigma);
    double f = 1.0 - w->tr.mu_star / w->tr.kappa_star;
    w->cmax = -(w->p / eta_w) * f;
    w->cmin = w->cmax * cosh(xs);
    lin_problem pb = {.S = xs,
                      .base = ref_base,
                      .ctx = w,
                      .p = w->p,
                      .sigma = sigma,
                      .v_b = 1.0,
                      .kappa_s = w->tr.kappa_star,
                      .mu_s = w->tr.mu_star,
                      .eta_s = w->tr.eta_star,
                      .zeta_s = w->tr.zeta_star,
                      .wall =
                          p->wall == VG_STABILITY_THERMAL ? LIN_WALL_THERMAL : LIN_WALL_SAWTOOTH,
                      .power = p->power};
    w->hi = lin_disc_new(&pb, N);
    w->lo = lin_disc_new(&pb, coprime_lower(N));
    w->buf = malloc(8 * (N + 1) * sizeof *w->buf);
    if (!w->hi || !w->lo || !w->buf) {
        vg_linear_free(w);
        return VG_FAIL(VG_ENOMEM, "linear workspace at N = %zu", N);
    }
    *out = w;
    return VG_OK;
}

void vg_linear_free(vg_linear *w)
{
    if (!w) return;
    lin_disc_free(w->hi);
    lin_disc_free(w->lo);
    free(w->buf);
    free(w);
}

double vg_linear_lx(const vg_linear *w)
{
    return w->lx;
}
double vg_linear_continuum_edge(const vg_linear *w)
{
    return w->cmax;
}
size_t vg_linear_nodes(const vg_linear *w)
{
    return w->prm.points + 1;
}

static vg_status wavenumber(const vg_linear *w, double delta, int q, double *k)
{
    if (!(delta > 0.0 && delta <= 1e4))
        return VG_FAIL(VG_EINVAL, "linear: Delta must be in (0, 1e4], got %g", delta);
    if (q < 1 || q > 1000) return VG_FAIL(VG_EINVAL, "linear: q must be in 1..1000, got %d", q);
    *k = (double)q * VG_PI / (delta * w->lx);
    return VG_OK;
}

/* max |du| / max |dn| of node values (dn already relative to n_bar = 1). */
static double flow_of(const double *const f[8], size_t np)
{
    double un = 0.0, nn = 0.0;
    for (size_t j = 0; j < np; ++j) {
        nn = fmax(nn, hypot(f[0][j], f[1][j]));
        un = fmax(un, fmax(hypot(f[4][j], f[5][j]), hypot(f[6][j], f[7][j])));
    }
    return un / nn;
}

static vg_status fill_flow(vg_linear *w, double k, vg_linear_mode *m)
{
    if (m->continuum) return VG_OK;
    size_t np = w->prm.points + 1;
    double *f[8];
    for (size_t i = 0; i < 8; ++i)
        f[i] = w->buf + i * np;
    double re = m->re_s, im = m->im_s;
    vg_status st = lin_vector(w->hi, k, &re, &im, f);
    if (st != VG_OK) return st;
    m->max_u_over_n = flow_of((const double *const *)f, np);
    return VG_OK;
}

vg_status vg_linear_spectrum(vg_linear *w, double delta, int q, size_t max_modes,
                             vg_linear_mode *modes, size_t *n_modes)
{
    double k;
    *n_modes = 0;
    vg_status st = wavenumber(w, delta, q, &k);
    if (st != VG_OK) return st;
    /* the flow each mode carries needs its eigenvector: the fine solve keeps them */
    st = lin_spectrum_v(w->hi, w->lo, k, w->cmin, w->cmax, 1, max_modes, modes, n_modes);
    if (st != VG_OK || *n_modes == 0) return st;
    size_t np = w->prm.points + 1;
    for (size_t i = 0; i < *n_modes; ++i) {
        if (modes[i].continuum) continue;
        double *f[8];
        for (size_t c = 0; c < 8; ++c)
            f[c] = w->buf + c * np;
        double re = modes[i].re_s, im = modes[i].im_s;
        st = pick_vector(w->hi, &re, &im, f);
        if (st != VG_OK) return st;
        modes[i].max_u_over_n = flow_of((const double *const *)f, np);
    }
    return VG_OK;
}

vg_status vg_linear_eigenfunction(vg_linear *w, double delta, int q, size_t rank,
                                  const vg_linear_efun *out, vg_linear_mode *mode)
{
    double k;
    vg_status st = wavenumber(w, delta, q, &k);
    if (st != VG_OK) return st;
    if (rank < 1 || rank > 64) return VG_FAIL(VG_EINVAL, "linear: rank must be in 1..64");
    vg_linear_mode modes[65];
    size_t nm = 0, seen = 0, pick = SIZE_MAX;
    st = lin_spectrum_v(w->hi, w->lo, k, w->cmin, w->cmax, 1, rank + 1, modes, &nm);
    if (st != VG_OK) return st;
    for (size_t i = 0; i < nm && pick == SIZE_MAX; ++i)
        if (!modes[i].continuum && ++seen == rank) pick = i;
    if (pick == SIZE_MAX)
        return VG_FAIL(VG_EINVAL, "linear: no resolved mode of rank %zu at Delta = %g, q = %d",
                       rank, delta, q);
    double re = modes[pick].re_s, im = modes[pick].im_s;
    double *f[8] = {out->n_re,  out->n_im,  out->T_re,  out->T_im,
                    out->ux_re, out->ux_im, out->uy_re, out->uy_im};
    st = pick_vector(w->hi, &re, &im, f); /* the fine solve above kept its eigenvectors */
    if (st != VG_OK) return st;
    const size_t np = w->prm.points + 1;
    for (size_t j = 0; j < np; ++j) {
        /* nodes run from xi* down to 0; report x increasing */
        double xi = lin_disc_node(w->hi, np - 1 - j);
        out->x[j] = w->lx * vg_ref_x_over_lx(w->prm.xi_star, xi);
        if (out->xi) out->xi[j] = xi;
    }
    for (size_t c = 0; c < 8; ++c)
        for (size_t j = 0; j < np / 2; ++j) {
            double t = f[c][j];
            f[c][j] = f[c][np - 1 - j];
            f[c][np - 1 - j] = t;
        }
    /* dn is relative to n_bar = 1 already */
    if (mode) {
        *mode = modes[pick];
        mode->max_u_over_n = flow_of((const double *const *)f, np);
    }
    return VG_OK;
}

/* Leading Re s at Delta (the continuum edge if no mode lies above it). */
typedef struct thr_ctx {
    vg_linear *w;
    int q;
    vg_status st;
    vg_linear_mode m;
} thr_ctx;

static double lead_re(double delta, void *vctx)
{
    thr_ctx *c = vctx;
    double k;
    size_t nm = 0;
    if (c->st != VG_OK) return NAN;
    c->st = wavenumber(c->w, delta, c->q, &k);
    if (c->st == VG_OK)
        c->st = lin_spectrum(c->w->hi, c->w->lo, k, c->w->cmin, c->w->cmax, 1, &c->m, &nm);
    if (c->st != VG_OK || nm == 0) return NAN;
    return c->m.re_s;
}

vg_status vg_linear_threshold(vg_linear *w, int q, double *delta_lin, double *slope,
                              vg_linear_mode *mode)
{
    thr_ctx c = {w, q, VG_OK, {0.0, 0.0, 0.0, 0}};
    *delta_lin = NAN;
    if (slope) *slope = NAN;
    double a = 0.05, fa = lead_re(a, &c), b = a, fb = fa;
    while (c.st == VG_OK && fb < 0.0 && b < 1e4) {
        a = b;
        fa = fb;
        b = fmin(1e4, b * 1.25);
        fb = lead_re(b, &c);
    }
    if (c.st != VG_OK) return c.st;
    if (!(fb >= 0.0)) return VG_OK; /* no crossing */
    if (fa >= 0.0) return VG_FAIL(VG_ENOCONV, "linear: unstable already at Delta = %g", a);
    gsl_function F = {lead_re, &c};
    gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    if (!s) return VG_FAIL(VG_ENOMEM, "linear threshold");
    gsl_root_fsolver_set(s, &F, a, b);
    int rc = GSL_CONTINUE;
    double r = NAN;
    for (int it = 0; it < 200 && rc == GSL_CONTINUE; ++it) {
        rc = gsl_root_fsolver_iterate(s);
        if (rc != GSL_SUCCESS || c.st != VG_OK) break;
        r = gsl_root_fsolver_root(s);
        rc = gsl_root_test_interval(gsl_root_fsolver_x_lower(s), gsl_root_fsolver_x_upper(s), 0.0,
                                    1e-12);
    }
    gsl_root_fsolver_free(s);
    if (c.st != VG_OK) return c.st;
    if (rc != GSL_SUCCESS) return VG_FAIL(VG_ENOCONV, "linear threshold: Brent did not converge");
    *delta_lin = r;
    if (slope) {
        double h = 1e-4 * r, sp = lead_re(r + h, &c), sm = lead_re(r - h, &c);
        if (c.st != VG_OK) return c.st;
        *slope = (sp - sm) / (2.0 * h);
    }
    if (mode) {
        double k;
        lead_re(r, &c);
        if (c.st != VG_OK) return c.st;
        *mode = c.m;
        wavenumber(w, r, q, &k);
        vg_status st = fill_flow(w, k, mode);
        if (st != VG_OK) return st;
    }
    return VG_OK;
}
