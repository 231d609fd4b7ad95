/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Exact marginal points by Chebyshev collocation of the weighted Sturm-Liouville problem (GSL
 * eigen). */
#include <math.h>
#include <stdlib.h>

#include <gsl/gsl_eigen.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_vector.h>

#include "stability_impl.h"

/*
 * -phi'' - 2 sech^2(xi* - xi) phi = E K(xi)^2 phi, E = -k^2 (docs/stability.md):
 * f is affine in k^2, so k^2 is minus an eigenvalue of this weighted problem.
 * Collocation at the N + 1 Chebyshev-Gauss-Lobatto points of [0, xi*]; the two
 * boundary rows are used to eliminate the two end values, leaving a dense
 * (N - 1)-square standard problem W^{-1} L_r phi_I = E phi_I (nonsymmetric;
 * GSL's Francis QR). The physical branch is the lowest eigenvalue E0 (largest
 * k, nodeless mode); a neutral mode exists iff E0 < 0.
 */

/* N grows with xi*: the mode decays like exp(-int h) towards the driving wall. */
static size_t cheb_order(double xs)
{
    double n = 20.0 + 10.0 * xs * xs;
    return n > 160.0 ? 160 : (size_t)n;
}

void stab_cheb_diff(size_t N, double len, double *D)
{
    const double pi = 3.14159265358979323846;
    const size_t np = N + 1;
    const double scale = 2.0 / len;
    for (size_t i = 0; i < np; ++i) {
        double ci = (i == 0 || i == N) ? 2.0 : 1.0, rs = 0.0;
        for (size_t j = 0; j < np; ++j) {
            if (i == j) continue;
            double cj = (j == 0 || j == N) ? 2.0 : 1.0;
            double sg = ((i + j) % 2) ? -1.0 : 1.0;
            /* x_i - x_j = -2 sin((i+j) pi / 2N) sin((i-j) pi / 2N), accurate near the ends */
            double dx = -2.0 * sin(pi * (double)(i + j) / (2.0 * (double)N)) *
                        sin(pi * ((double)i - (double)j) / (2.0 * (double)N));
            double v = ci / cj * sg / dx * scale;
            D[i * np + j] = v;
            rs += v;
        }
        D[i * np + i] = -rs;
    }
}

vg_status stab_cheb_point(vg_stability_wall wall, double xs, vg_stability_point *out)
{
    /* Domain u in [0, lu], lu = min(xi*, STAB_U_TRUNC) (see stability_impl.h). */
    const double lu = xs < STAB_U_TRUNC ? xs : STAB_U_TRUNC;
    size_t N = cheb_order(lu), np = N + 1, ni = N - 1;
    double pi = 3.14159265358979323846;
    double *x = malloc(np * sizeof *x), *D = malloc(np * np * sizeof *D),
           *D2 = malloc(np * np * sizeof *D2);
    gsl_matrix *A = gsl_matrix_alloc(ni, ni);
    gsl_vector_complex *ev = gsl_vector_complex_alloc(ni);
    gsl_eigen_nonsymm_workspace *ws = gsl_eigen_nonsymm_alloc(ni);
    vg_status st = VG_OK;
    if (!x || !D || !D2 || !A || !ev || !ws) {
        st = VG_FAIL(VG_ENOMEM, "Chebyshev collocation with N = %zu", N);
        goto done;
    }
    /* Nodes x_j = cos(pi j / N) on [-1, 1]; u = lu (1 - x) / 2, so j = 0 is u = 0 (xi = xi*). */
    for (size_t j = 0; j < np; ++j)
        x[j] = cos(pi * (double)j / (double)N);
    stab_cheb_diff(N, lu, D); /* d/dxi */
    for (size_t i = 0; i < np; ++i)
        for (size_t j = 0; j < np; ++j) {
            double a = 0.0;
            for (size_t m = 0; m < np; ++m)
                a += D[i * np + m] * D[m * np + j];
            D2[i * np + j] = a;
        }
    /* Boundary rows: row a at xi* (j = 0): phi' = 0; row b at xi = 0 (j = N). */
    double t = tanh(xs);
    double Ba0 = D[0], BaN = D[N], Bb0, BbN;
    if (wall == VG_STABILITY_THERMAL) {
        Bb0 = 0.0;
        BbN = 1.0;
    } else {
        Bb0 = D[N * np + 0];
        BbN = D[N * np + N] - t;
    }
    double det = Ba0 * BbN - BaN * Bb0;
    /* phi_b = P phi_I with P = -Bbb^{-1} B_bI (2 x ni). */
    double *P0 = malloc(ni * sizeof *P0), *PN = malloc(ni * sizeof *PN);
    if (!P0 || !PN) {
        free(P0);
        free(PN);
        st = VG_FAIL(VG_ENOMEM, "Chebyshev collocation with N = %zu", N);
        goto done;
    }
    for (size_t m = 0; m < ni; ++m) {
        size_t j = m + 1;
        double ba = D[j], bb = wall == VG_STABILITY_THERMAL ? 0.0 : D[N * np + j];
        P0[m] = -(BbN * ba - BaN * bb) / det;
        PN[m] = -(-Bb0 * ba + Ba0 * bb) / det;
    }
    double c = 4.0 * xs / (2.0 * xs + sinh(2.0 * xs));
    for (size_t r = 0; r < ni; ++r) {
        size_t i = r + 1;
        double u = lu - 0.5 * lu * (x[i] + 1.0), chu = cosh(u);
        double K = c * chu * chu, w = 1.0 / (K * K);
        for (size_t m = 0; m < ni; ++m) {
            size_t j = m + 1;
            double L = -D2[i * np + j] - D2[i * np + 0] * P0[m] - D2[i * np + N] * PN[m];
            if (i == j) L -= 2.0 / (chu * chu);
            gsl_matrix_set(A, r, m, w * L);
        }
    }
    free(P0);
    free(PN);
    gsl_eigen_nonsymm_params(0, 1, ws); /* eigenvalues only, with balancing */
    int rc = gsl_eigen_nonsymm(A, ev, ws);
    if (rc != GSL_SUCCESS) {
        st = VG_FAIL(VG_EGSL, "Chebyshev eigenvalues at xi* = %g: %s", xs, gsl_strerror(rc));
        goto done;
    }
    double e0 = INFINITY;
    for (size_t m = 0; m < ni; ++m) {
        gsl_complex z = gsl_vector_complex_get(ev, m);
        double re = GSL_REAL(z), im = GSL_IMAG(z);
        if (fabs(im) <= 1e-8 * fmax(1.0, fabs(re)) && re < e0) e0 = re;
    }
    if (!isfinite(e0)) {
        st = VG_FAIL(VG_ENOCONV, "no real Chebyshev eigenvalue at xi* = %g", xs);
        goto done;
    }
    stab_point_set(out, xs, e0 < 0.0 ? sqrt(-e0) : 0.0,
                   e0 < 0.0 ? VG_STABILITY_CASE_EXACT : VG_STABILITY_NONE);
done:
    gsl_eigen_nonsymm_free(ws);
    gsl_vector_complex_free(ev);
    gsl_matrix_free(A);
    free(x);
    free(D);
    free(D2);
    return st;
}
