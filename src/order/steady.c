/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Steady-state detection on time series: MSER-5 truncation plus a split-half drift test. */
#include <math.h>
#include <stdlib.h>

#include "vibrogas/order.h"

#define BATCH 5

vg_status vg_order_mser(const double *x, size_t n, size_t batch, size_t *trunc)
{
    if (!x || !trunc || batch == 0) return VG_FAIL(VG_EINVAL, "mser: NULL argument or zero batch");
    size_t nb = n / batch;
    if (nb < 6)
        return VG_FAIL(VG_EINVAL, "mser: %zu values make %zu batches of %zu, need >= 6", n, nb,
                       batch);
    double *bm = malloc(nb * sizeof *bm);
    if (!bm) return VG_FAIL(VG_ENOMEM, "mser: allocation");
    for (size_t k = 0; k < nb; ++k) {
        double s = 0.0;
        for (size_t i = 0; i < batch; ++i)
            s += x[k * batch + i];
        bm[k] = s / (double)batch;
    }
    /* Suffix sums give mean and variance of bm[d..nb-1] for every d. */
    double s1 = 0.0, s2 = 0.0, best = INFINITY;
    size_t best_d = 0;
    double *m1 = malloc(nb * sizeof *m1), *m2 = malloc(nb * sizeof *m2);
    if (!m1 || !m2) {
        free(bm);
        free(m1);
        free(m2);
        return VG_FAIL(VG_ENOMEM, "mser: allocation");
    }
    /* Shift by the last batch mean to limit cancellation. */
    double ref = bm[nb - 1];
    for (size_t k = nb; k-- > 0;) {
        s1 += bm[k] - ref;
        s2 += (bm[k] - ref) * (bm[k] - ref);
        m1[k] = s1;
        m2[k] = s2;
    }
    for (size_t d = 0; d + 5 <= nb; ++d) {
        double m = (double)(nb - d);
        double ss = m2[d] - m1[d] * m1[d] / m; /* sum of squared deviations */
        double v = ss / (m * m);
        if (v < best) {
            best = v;
            best_d = d;
        }
    }
    free(bm);
    free(m1);
    free(m2);
    *trunc = best_d * batch;
    return VG_OK;
}

/* Mean and standard error (batch means of BATCH values; plain SEM if too few batches). */
static void mean_sem(const double *x, size_t n, double *mean, double *sem)
{
    double s = 0.0;
    for (size_t i = 0; i < n; ++i)
        s += x[i];
    *mean = s / (double)n;
    size_t nb = n / BATCH, w = BATCH;
    if (nb < 4) {
        nb = n;
        w = 1;
    }
    double bs = 0.0, bss = 0.0;
    for (size_t k = 0; k < nb; ++k) {
        double b = 0.0;
        for (size_t i = 0; i < w; ++i)
            b += x[k * w + i];
        b /= (double)w;
        bs += b;
        bss += b * b;
    }
    double bmean = bs / (double)nb;
    double var = (bss - (double)nb * bmean * bmean) / (double)(nb - 1);
    *sem = var > 0.0 ? sqrt(var / (double)nb) : 0.0;
}

vg_status vg_order_steady(const double *x, size_t n, vg_order_steady_result *r)
{
    if (!x || !r) return VG_FAIL(VG_EINVAL, "steady: NULL argument");
    r->steady = 0;
    r->trunc = n;
    r->mean = NAN;
    r->sem = NAN;
    r->drift_z = NAN;
    if (n < 20) return VG_OK;
    size_t d = 0;
    vg_status st = vg_order_mser(x, n, BATCH, &d);
    if (st != VG_OK) return st;
    r->trunc = d;
    size_t m = n - d;
    mean_sem(x + d, m, &r->mean, &r->sem);
    double ma, sa, mb, sb;
    size_t h = m / 2;
    mean_sem(x + d, h, &ma, &sa);
    mean_sem(x + d + h, m - h, &mb, &sb);
    double se = sqrt(sa * sa + sb * sb);
    r->drift_z = se > 0.0 ? fabs(ma - mb) / se : (ma == mb ? 0.0 : INFINITY);
    r->steady = (2 * d <= n) && r->drift_z < 3.0;
    return VG_OK;
}
