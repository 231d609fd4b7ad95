/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Critical aspect ratio from |f_1| vs Delta: threshold crossing and supercritical pitchfork fit. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_fit.h>
#include <gsl/gsl_multifit.h>

#include "vibrogas/sweep.h"

static int cmp_delta(const void *a, const void *b)
{
    double x = ((const vg_sweep_point *)a)->delta, y = ((const vg_sweep_point *)b)->delta;
    return (x > y) - (x < y);
}

static vg_sweep_point *sorted_copy(const vg_sweep_point *p, size_t n)
{
    vg_sweep_point *s = malloc((n ? n : 1) * sizeof *s);
    if (!s) return NULL;
    memcpy(s, p, n * sizeof *s);
    qsort(s, n, sizeof *s, cmp_delta);
    return s;
}

static void dc_clear(vg_sweep_dc *o)
{
    o->found = 0;
    o->value = o->err = o->slope = o->chi2_dof = o->lo = o->hi = NAN;
    o->n_used = 0;
}

/* Crossing of ln(r) = ln(factor) between (d0, r0) and (d1, r1); r clamped > 0. */
static double crossing(double d0, double r0, double d1, double r1, double factor)
{
    double l0 = log(fmax(r0, 1e-300)), l1 = log(fmax(r1, 1e-300)), lf = log(factor);
    if (!(l1 > l0)) return 0.5 * (d0 + d1);
    double t = (lf - l0) / (l1 - l0);
    t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
    return d0 + t * (d1 - d0);
}

vg_status vg_sweep_dc_threshold(const vg_sweep_point *p, size_t n, double factor, vg_sweep_dc *out)
{
    if (!out || (!p && n)) return VG_FAIL(VG_EINVAL, "dc_threshold: NULL argument");
    dc_clear(out);
    if (!(factor > 0.0)) return VG_FAIL(VG_EINVAL, "dc_threshold: factor = %g, need > 0", factor);
    if (n < 2) return VG_OK;
    vg_sweep_point *s = sorted_copy(p, n);
    if (!s) return VG_FAIL(VG_ENOMEM, "dc_threshold: allocation");
    size_t j = n;
    for (size_t i = 0; i < n; ++i)
        if (s[i].f1 < factor * s[i].noise_floor) j = i;
    if (j == n || j + 1 == n) {
        free(s);
        return VG_OK;
    }
    const vg_sweep_point *a = &s[j], *b = &s[j + 1];
    double ra = a->f1 / a->noise_floor, rb = b->f1 / b->noise_floor;
    double c = crossing(a->delta, ra, b->delta, rb, factor);
    double ea = isfinite(a->f1_err) ? a->f1_err / a->noise_floor : 0.0;
    double eb = isfinite(b->f1_err) ? b->f1_err / b->noise_floor : 0.0;
    double cp = crossing(a->delta, ra + ea, b->delta, rb + eb, factor);
    double cm = crossing(a->delta, ra - ea, b->delta, rb - eb, factor);
    double prop = 0.5 * fabs(cp - cm), h = b->delta - a->delta;
    out->found = 1;
    out->value = c;
    out->err = sqrt(prop * prop + h * h / 12.0);
    out->n_used = 2;
    out->lo = a->delta;
    out->hi = b->delta;
    free(s);
    return VG_OK;
}

vg_status vg_sweep_dc_pitchfork(const vg_sweep_point *p, size_t n, double min_ratio,
                                size_t max_points, vg_sweep_dc *out)
{
    if (!out || (!p && n)) return VG_FAIL(VG_EINVAL, "dc_pitchfork: NULL argument");
    dc_clear(out);
    if (!(min_ratio > 0.0) || max_points < 2)
        return VG_FAIL(VG_EINVAL, "dc_pitchfork: need min_ratio > 0 and max_points >= 2");
    if (n < 2) return VG_OK;
    vg_sweep_point *s = sorted_copy(p, n);
    double *x = malloc(n * sizeof *x), *y = malloc(n * sizeof *y), *w = malloc(n * sizeof *w);
    if (!s || !x || !y || !w) {
        free(s);
        free(x);
        free(y);
        free(w);
        return VG_FAIL(VG_ENOMEM, "dc_pitchfork: allocation");
    }
    size_t start = 0;
    for (size_t i = 0; i < n; ++i)
        if (s[i].f1 < min_ratio * s[i].noise_floor) start = i + 1;
    size_t m = 0;
    for (size_t i = start; i < n && m < max_points; ++i, ++m) {
        double fl2 = 0.5 * VG_PI * s[i].noise_floor * s[i].noise_floor;
        x[m] = s[i].delta;
        y[m] = s[i].f1 * s[i].f1 - fl2;
        /* sigma of f1^2 from the standard error; never below the noise floor itself. */
        double e = isfinite(s[i].f1_err) ? fmax(s[i].f1_err, s[i].noise_floor) : s[i].noise_floor;
        double sy = 2.0 * s[i].f1 * e;
        w[m] = 1.0 / (sy * sy);
    }
    vg_status st = VG_OK;
    if (m >= 2) {
        double c0, c1, c00, c01, c11, chisq;
        int grc = gsl_fit_wlinear(x, 1, w, 1, y, 1, m, &c0, &c1, &c00, &c01, &c11, &chisq);
        if (grc != GSL_SUCCESS) {
            st = VG_FAIL(VG_EGSL, "dc_pitchfork: gsl_fit_wlinear: %s", gsl_strerror(grc));
        } else {
            /* the points used, also when the data do not give an estimate (for the report) */
            out->n_used = m;
            out->lo = x[0];
            out->hi = x[m - 1];
            out->slope = c1;
            out->chi2_dof = m > 2 ? chisq / (double)(m - 2) : NAN;
            double scale = 1.0;
            if (m > 2 && out->chi2_dof > 1.0) scale = out->chi2_dof;
            double g0 = -1.0 / c1, g1 = c0 / (c1 * c1);
            double var = scale * (g0 * g0 * c00 + 2.0 * g0 * g1 * c01 + g1 * g1 * c11);
            const double v = -c0 / c1, e = sqrt(fmax(var, 0.0));
            /* An estimate only where the data support one: a rising |f1|^2, a root inside the
             * Delta values measured and an error below the root's value. A saturated branch
             * (a cluster at every point above) extrapolates to a root far outside. */
            if (c1 > 0.0 && v >= s[0].delta && v <= s[n - 1].delta && e < fabs(v)) {
                out->found = 1;
                out->value = v;
                out->err = e;
            }
        }
    }
    free(s);
    free(x);
    free(y);
    free(w);
    return st;
}

vg_status vg_sweep_dc_rate_zero(const double *delta, const double *s, const double *err, size_t n,
                                vg_sweep_dc *out)
{
    if (!out || (n && (!delta || !s || !err)))
        return VG_FAIL(VG_EINVAL, "rate zero: NULL argument");
    memset(out, 0, sizeof *out);
    out->value = out->err = out->slope = out->chi2_dof = out->lo = out->hi = NAN;
    size_t m = 0;
    for (size_t i = 0; i < n; ++i)
        m += isfinite(delta[i]) && isfinite(s[i]) && err[i] > 0.0 && isfinite(err[i]);
    if (m < 3) return VG_OK;
    size_t np = m >= 4 ? 3 : 2;
    gsl_matrix *X = gsl_matrix_alloc(m, np), *C = gsl_matrix_alloc(np, np);
    gsl_vector *y = gsl_vector_alloc(m), *w = gsl_vector_alloc(m), *c = gsl_vector_alloc(np);
    gsl_multifit_linear_workspace *ws = gsl_multifit_linear_alloc(m, np);
    vg_status st = VG_OK;
    if (!X || !C || !y || !w || !c || !ws) {
        st = VG_FAIL(VG_ENOMEM, "rate zero: allocation");
        goto done;
    }
    double lo = INFINITY, hi = -INFINITY;
    size_t k = 0;
    for (size_t i = 0; i < n; ++i) {
        if (!(isfinite(delta[i]) && isfinite(s[i]) && err[i] > 0.0 && isfinite(err[i]))) continue;
        for (size_t j = 0; j < np; ++j)
            gsl_matrix_set(X, k, j, pow(delta[i], (double)j));
        gsl_vector_set(y, k, s[i]);
        gsl_vector_set(w, k, 1.0 / (err[i] * err[i]));
        lo = fmin(lo, delta[i]);
        hi = fmax(hi, delta[i]);
        ++k;
    }
    double chi2;
    if (gsl_multifit_wlinear(X, w, y, c, C, &chi2, ws) != GSL_SUCCESS) {
        st = VG_FAIL(VG_EGSL, "rate zero: weighted fit failed");
        goto done;
    }
    double dof = (double)(m - np), scale = dof > 0.0 && chi2 / dof > 1.0 ? chi2 / dof : 1.0;
    double a0 = gsl_vector_get(c, 0), a1 = gsl_vector_get(c, 1);
    double a2 = np == 3 ? gsl_vector_get(c, 2) : 0.0;
    /* roots of a0 + a1 D + a2 D^2 with a rising fit, inside [lo, hi] */
    double roots[2] = {NAN, NAN};
    if (np == 2 || fabs(a2) < 1e-300) {
        roots[0] = -a0 / a1;
    } else {
        double disc = a1 * a1 - 4.0 * a2 * a0;
        if (disc >= 0.0) {
            double q = -0.5 * (a1 + (a1 >= 0.0 ? 1.0 : -1.0) * sqrt(disc));
            roots[0] = q / a2;
            roots[1] = a0 / q;
        }
    }
    out->lo = lo;
    out->hi = hi;
    out->n_used = m;
    out->chi2_dof = dof > 0.0 ? chi2 / dof : NAN;
    for (int r = 0; r < 2; ++r) {
        double d = roots[r], sl = a1 + 2.0 * a2 * d;
        if (!(d >= lo && d <= hi && sl > 0.0)) continue;
        double g[3] = {1.0, d, d * d}, v = 0.0;
        for (size_t i = 0; i < np; ++i)
            for (size_t j = 0; j < np; ++j)
                v += g[i] * gsl_matrix_get(C, i, j) * g[j];
        out->found = 1;
        out->value = d;
        out->slope = sl;
        out->err = sqrt(v * scale) / sl;
        break;
    }
done:
    gsl_multifit_linear_free(ws);
    gsl_vector_free(c);
    gsl_vector_free(w);
    gsl_vector_free(y);
    gsl_matrix_free(C);
    gsl_matrix_free(X);
    return st;
}
