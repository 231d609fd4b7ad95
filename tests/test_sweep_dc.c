/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Delta_c estimators on synthetic |f1|(Delta) curves with known thresholds. */
#include <math.h>
#include <stdlib.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <gsl/gsl_statistics_double.h>

#include "vg_test.h"
#include "vibrogas/sweep.h"

static void test_threshold(void)
{
    /* |f1|/floor = exp(k (Delta - d0)): ln-linear, so the interpolated crossing of
       the factor-10 level is exact, d0 + ln(10)/k. Points given unsorted. */
    const double k = 8.0, d0 = 2.2, fl = 1e-3;
    const double ds[] = {2.6, 2.0, 2.4, 2.2, 2.8, 2.3, 2.5};
    vg_sweep_point p[7];
    for (int i = 0; i < 7; ++i) {
        p[i].delta = ds[i];
        p[i].noise_floor = fl;
        p[i].f1 = fl * exp(k * (ds[i] - d0));
        p[i].f1_err = 0.0;
    }
    vg_sweep_dc dc;
    vg_test_int(vg_sweep_dc_threshold(p, 7, 10.0, &dc), VG_OK, "threshold ok");
    vg_test(dc.found, "threshold found");
    vg_test_abs(dc.value, d0 + log(10.0) / k, 1e-12, "crossing of 10x floor (exact for ln-linear)");
    vg_test_abs(dc.lo, 2.4, 0.0, "bracket lower end");
    vg_test_abs(dc.hi, 2.5, 0.0, "bracket upper end");
    /* No error bars: only the bracket term, width/sqrt(12). */
    vg_test_abs(dc.err, 0.1 / sqrt(12.0), 1e-12, "error = bracket/sqrt(12) without f1 errors");
    vg_sweep_dc_threshold(p, 7, 20.0, &dc);
    vg_test_abs(dc.value, d0 + log(20.0) / k, 1e-12, "crossing of 20x floor");
    /* All points above: not found (Delta_c below the grid). */
    vg_sweep_dc_threshold(p, 7, 0.1, &dc); /* lowest ratio is exp(-1.6) = 0.2 */
    vg_test(!dc.found, "no point below the level: not found");
    vg_sweep_dc_threshold(p, 7, 1e6, &dc);
    vg_test(!dc.found, "no point above the level: not found");
    /* A noisy point above the level below threshold does not fool it: the last point
       below the level decides. */
    p[1].f1 = 50.0 * fl; /* Delta = 2.0 spuriously high */
    vg_sweep_dc_threshold(p, 7, 10.0, &dc);
    vg_test_abs(dc.value, d0 + log(10.0) / k, 1e-12, "isolated high point below onset ignored");
}

static void test_pitchfork(gsl_rng *r)
{
    /* Noise-free pitchfork with the noise bias: |f1|^2 = A (Delta - dc) + (pi/2) fl^2
       above dc, |f1| = fl below. The fit must return dc exactly. */
    const double A = 0.01, dc = 2.55, fl = 1e-3;
    vg_sweep_point p[12];
    size_t n = 0;
    for (double d = 2.0; d < 3.05; d += 0.1, ++n) {
        p[n].delta = d;
        p[n].noise_floor = fl;
        p[n].f1 = d > dc ? sqrt(A * (d - dc) + 0.5 * VG_PI * fl * fl) : fl;
        p[n].f1_err = 0.1 * p[n].f1;
    }
    vg_sweep_dc f;
    vg_test_int(vg_sweep_dc_pitchfork(p, n, 3.0, 5, &f), VG_OK, "pitchfork ok");
    vg_test(f.found, "pitchfork found");
    vg_test_abs(f.value, dc, 1e-10, "pitchfork Delta_c exact on noise-free data");
    vg_test_rel(f.slope, A, 1e-9, "pitchfork slope A");
    vg_test_int((long long)f.n_used, 5, "five points above 3x floor used");
    /* Noisy data: f1 with 5 % Gaussian errors. Over many realisations the estimates
       scatter around dc, and the reported error matches the scatter within 30 %. */
    const size_t R = 400;
    double *est = malloc(R * sizeof *est), sum_err = 0.0;
    size_t m = 0;
    for (size_t k = 0; k < R; ++k) {
        vg_sweep_point q[12];
        for (size_t i = 0; i < n; ++i) {
            q[i] = p[i];
            q[i].f1 = fabs(p[i].f1 * (1.0 + 0.05 * gsl_ran_gaussian(r, 1.0)));
            q[i].f1_err = 0.05 * p[i].f1;
        }
        vg_sweep_dc_pitchfork(q, n, 3.0, 5, &f);
        if (f.found) {
            est[m++] = f.value;
            sum_err += f.err;
        }
    }
    vg_test(m == R, "pitchfork found in every noisy realisation (%zu)", m);
    double mean = gsl_stats_mean(est, 1, m), sd = gsl_stats_sd(est, 1, m);
    vg_test_abs(mean, dc, 4.0 * sd / sqrt((double)m) + 0.01, "noisy fit unbiased");
    vg_test_rel(sum_err / (double)m, sd, 0.30, "reported fit error matches the scatter");
    free(est);
    /* Fewer than two points above: not found. */
    vg_test_int(vg_sweep_dc_pitchfork(p, 7, 3.0, 5, &f), VG_OK, "pitchfork on 7 points ok");
    vg_test(!f.found, "one point above threshold: no fit");
    vg_test(vg_sweep_dc_pitchfork(p, n, 3.0, 1, &f) == VG_EINVAL, "max_points 1 rejected");
    /* A saturated branch: the cases above the onset are all clusters (|f1| 0.91-1.01, with the
     * large floors of clustered runs), from a DSMC sweep at alpha = 0.9, xi* = 1.3. The line
     * through |f1|^2 has its root at Delta = -3.2 +- 9.5: no estimate, and the fit's points
     * are still reported. */
    const vg_sweep_point sat[5] = {{1.0, 6.31e-5, 1.38e-3, 1.10e-3},
                                   {1.6, 7.75e-3, 3.89e-3, 3.10e-3},
                                   {2.2, 0.9121, 6.68e-4, 9.39e-2},
                                   {2.8, 0.9956, 1.18e-3, 0.1166},
                                   {3.4, 1.0063, 2.17e-3, 0.1254}};
    vg_test_int(vg_sweep_dc_pitchfork(sat, 5, 3.0, 5, &f), VG_OK, "saturated branch: fit ok");
    vg_test(!f.found && isnan(f.value) && isnan(f.err), "saturated branch: no estimate");
    vg_test(f.n_used == 3 && f.lo == 2.2 && f.hi == 3.4 && f.slope > 0.0,
            "saturated branch: the three points above are reported (%zu, [%g, %g])", f.n_used, f.lo,
            f.hi);
}

/* Zero of a rate: points on s = c (D - D0) + b (D - D0)^2 with Gaussian errors. */
static void test_rate_zero(gsl_rng *r)
{
    const double D0 = 2.62, c = 0.015, b = -0.003;
    double d[8], s[8], e[8];
    for (int i = 0; i < 8; ++i) {
        d[i] = 1.6 + 0.3 * i;
        e[i] = 4e-4;
        double x = d[i] - D0;
        s[i] = c * x + b * x * x + e[i] * gsl_ran_gaussian(r, 1.0);
    }
    vg_sweep_dc z;
    vg_test_int(vg_sweep_dc_rate_zero(d, s, e, 8, &z), VG_OK, "rate zero runs");
    vg_test(z.found && z.n_used == 8, "rate zero found with 8 points");
    vg_test(fabs(z.value - D0) < 4.0 * z.err && z.err < 0.05,
            "rate zero %.4f +- %.4f recovers %.2f", z.value, z.err, D0);
    vg_test_rel(z.slope, c, 0.2, "slope at the zero");
    /* all rates negative: the zero would be outside the data, so none is reported */
    double neg[8];
    for (int i = 0; i < 8; ++i)
        neg[i] = -0.02 - 0.001 * i * i;
    vg_test_int(vg_sweep_dc_rate_zero(d, neg, e, 8, &z), VG_OK, "all negative runs");
    vg_test(!z.found && isnan(z.value), "no zero outside the data");
    /* points without an error are left out; fewer than 3 usable: none */
    double bad[8] = {NAN, 0.0, -1.0, NAN, NAN, NAN, 4e-4, 4e-4};
    vg_test_int(vg_sweep_dc_rate_zero(d, s, bad, 8, &z), VG_OK, "two usable points");
    vg_test(!z.found && z.n_used == 0, "fewer than 3 usable points: none");
    /* three points: a straight line through an exact linear rate */
    double l[3] = {2.0, 2.5, 3.0}, ls[3], le[3] = {1e-4, 1e-4, 1e-4};
    for (int i = 0; i < 3; ++i)
        ls[i] = 0.01 * (l[i] - 2.7);
    vg_sweep_dc_rate_zero(l, ls, le, 3, &z);
    vg_test(z.found, "three points: linear fit");
    vg_test_rel(z.value, 2.7, 1e-12, "three points: exact zero of a linear rate");
}

int main(void)
{
    gsl_set_error_handler_off();
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(r, 777);
    test_threshold();
    test_pitchfork(r);
    test_rate_zero(r);
    gsl_rng_free(r);
    return vg_test_summary("test_sweep_dc");
}
