/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Growth and damping rates of the q = 1 mode from f_1 block series (vibrogas/order.h). */
#include <math.h>
#include <stdlib.h>

#include <gsl/gsl_fit.h>

#include "vibrogas/order.h"

static void rate_none(vg_order_rate *out)
{
    out->kind = VG_RATE_NONE;
    out->s = out->s_err = out->t0 = out->t1 = NAN;
    out->n_used = 0;
}

vg_status vg_order_growth_rate(const double *t, const double *f1, const double *noise, size_t n,
                               double f_hi, double k_noise, vg_order_rate *out)
{
    if (!t || !f1 || !noise || !out || !(f_hi > 0.0) || !(k_noise >= 0.0))
        return VG_FAIL(VG_EINVAL, "growth rate: bad arguments");
    rate_none(out);
    size_t end = 0;
    while (end < n && !(fabs(f1[end]) >= f_hi))
        ++end;
    if (end == n || end == 0) return VG_OK;
    const double sg = f1[end] > 0.0 ? 1.0 : -1.0;
    size_t first = end;
    while (first > 0 && sg * f1[first - 1] >= k_noise * noise[first - 1] &&
           sg * f1[first - 1] > 0.0)
        --first;
    size_t m = end - first;
    if (m < 4) return VG_OK;
    double *lf = malloc(m * sizeof *lf);
    if (!lf) return VG_FAIL(VG_ENOMEM, "growth rate: allocation");
    for (size_t i = 0; i < m; ++i)
        lf[i] = log(sg * f1[first + i]);
    double c0, c1, cov00, cov01, cov11, ss;
    gsl_fit_linear(t + first, 1, lf, 1, m, &c0, &c1, &cov00, &cov01, &cov11, &ss);
    free(lf);
    out->kind = VG_RATE_GROWTH;
    out->s = c1;
    out->s_err = sqrt(cov11);
    out->t0 = t[first];
    out->t1 = t[end - 1];
    out->n_used = m;
    return VG_OK;
}

/* Fit of ln C(k) over lags 1.. while C >= c_min; returns the number of lags (0: none). */
static size_t acf_fit(const double *x, size_t n, double dt, double c_min, double *s,
                      double *lag_max)
{
    double mean = 0.0;
    for (size_t i = 0; i < n; ++i)
        mean += x[i];
    mean /= (double)n;
    double c0 = 0.0;
    for (size_t i = 0; i < n; ++i)
        c0 += (x[i] - mean) * (x[i] - mean);
    if (!(c0 > 0.0)) return 0;
    size_t kmax = n / 4, used = 0;
    double *tk = malloc(kmax * sizeof *tk), *lc = malloc(kmax * sizeof *lc);
    if (!tk || !lc) {
        free(tk);
        free(lc);
        return 0;
    }
    for (size_t k = 1; k <= kmax; ++k) {
        double c = 0.0;
        for (size_t i = 0; i + k < n; ++i)
            c += (x[i] - mean) * (x[i + k] - mean);
        c /= c0;
        if (!(c >= c_min)) break;
        tk[used] = (double)k * dt;
        lc[used] = log(c);
        ++used;
    }
    if (used >= 3) {
        double a, cov00, cov01, cov11, ss;
        gsl_fit_linear(tk, 1, lc, 1, used, &a, s, &cov00, &cov01, &cov11, &ss);
        *lag_max = tk[used - 1];
    } else {
        used = 0;
    }
    free(tk);
    free(lc);
    return used;
}

vg_status vg_order_damping_rate(const double *f1, size_t n, double dt, double c_min,
                                vg_order_rate *out)
{
    if (!f1 || !out || !(dt > 0.0) || !(c_min > 0.0 && c_min < 1.0))
        return VG_FAIL(VG_EINVAL, "damping rate: bad arguments");
    rate_none(out);
    if (n < 40) return VG_OK;
    double s, lag;
    size_t used = acf_fit(f1, n, dt, c_min, &s, &lag);
    if (!used) return VG_OK;
    out->kind = VG_RATE_DAMPING;
    out->s = s;
    out->t0 = dt;
    out->t1 = lag;
    out->n_used = used;
    /* error: scatter of the quarters' estimates / sqrt(4) */
    double q[4], m = 0.0, v = 0.0;
    size_t nq = n / 4;
    for (int k = 0; k < 4; ++k) {
        double lq;
        if (!acf_fit(f1 + (size_t)k * nq, nq, dt, c_min, &q[k], &lq)) return VG_OK;
        m += q[k] / 4.0;
    }
    for (int k = 0; k < 4; ++k)
        v += (q[k] - m) * (q[k] - m) / 3.0;
    out->s_err = sqrt(v / 4.0);
    return VG_OK;
}
