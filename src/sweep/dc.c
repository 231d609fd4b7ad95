/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Critical aspect ratio from |f_1| vs Delta: threshold crossing and supercritical pitchfork fit. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_fit.h>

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
        } else if (c1 > 0.0) {
            double scale = 1.0;
            out->chi2_dof = m > 2 ? chisq / (double)(m - 2) : NAN;
            if (m > 2 && out->chi2_dof > 1.0) scale = out->chi2_dof;
            double g0 = -1.0 / c1, g1 = c0 / (c1 * c1);
            double var = scale * (g0 * g0 * c00 + 2.0 * g0 * g1 * c01 + g1 * g1 * c11);
            out->found = 1;
            out->value = -c0 / c1;
            out->err = sqrt(fmax(var, 0.0));
            out->slope = c1;
            out->n_used = m;
            out->lo = x[0];
            out->hi = x[m - 1];
        }
    }
    free(s);
    free(x);
    free(y);
    free(w);
    return st;
}
