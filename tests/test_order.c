/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Order parameter, noise floor and steady-state detector on synthetic data with known answers. */
#include <math.h>
#include <stdlib.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <gsl/gsl_statistics_double.h>

#include "vg_test.h"
#include "vibrogas/order.h"

#define MX 20
#define MY 40

/* n(x, y) = 1 + eps g(x) cos(pi y/Ly) + eps3 cos(3 pi y/Ly) at bin centres. */
static double gx(size_t ix)
{
    return 0.2 + 0.8 * ((double)ix + 0.5) / MX;
}

static void cosine_field(double *n, double eps, double eps3)
{
    for (size_t iy = 0; iy < MY; ++iy) {
        double u = VG_PI * ((double)iy + 0.5) / MY;
        for (size_t ix = 0; ix < MX; ++ix)
            n[iy * MX + ix] = 1.0 + eps * gx(ix) * cos(u) + eps3 * cos(3.0 * u);
    }
}

static void test_cosine(void)
{
    double n[MX * MY], rho[MX * MY], rb[MY];
    const double eps = 0.07, eps3 = 0.02;
    cosine_field(n, eps, eps3);
    vg_test_int(vg_order_rho_x(n, MX, MY, rho), VG_OK, "rho_x ok");
    /* The cosines sum to zero over the bin centres, so the column means are 1 and
       rho_x is the modulation itself. */
    double u = VG_PI * 3.5 / MY;
    vg_test_abs(rho[3 * MX + 7], eps * gx(7) * cos(u) + eps3 * cos(3 * u), 1e-14,
                "rho_x(y) equals the imposed modulation");
    size_t cols = 0;
    vg_test_int(vg_order_rho_bar(n, MX, MY, 0.75, 1.0, rb, &cols), VG_OK, "rho_bar ok");
    /* Columns with centres in [0.75, 1]: ix = 15..19 for MX = 20. */
    vg_test_int((long long)cols, 5, "strip [3/4, 1] holds 5 of 20 columns");
    double gbar = 0.0;
    for (size_t ix = 15; ix < 20; ++ix)
        gbar += gx(ix) / 5.0;
    /* DCT-II orthogonality: f1 = eps <g>_strip, f2 = 0, f3 = eps3 exactly. */
    vg_test_abs(vg_order_fq(rb, MY, 1), eps * gbar, 1e-14, "f1 = eps <g> (exact cosine mode)");
    vg_test_abs(vg_order_fq(rb, MY, 2), 0.0, 1e-14, "f2 = 0");
    vg_test_abs(vg_order_fq(rb, MY, 3), eps3, 1e-14, "f3 = eps3");
    /* A mode peaked at y = Ly instead of y = 0 flips the sign only. */
    cosine_field(n, -eps, 0.0);
    vg_order_rho_bar(n, MX, MY, 0.75, 1.0, rb, NULL);
    vg_test_abs(vg_order_fq(rb, MY, 1), -eps * gbar, 1e-14, "mirrored mode gives -f1");
    /* A different strip: the last column only (centre 0.975). */
    vg_order_rho_bar(n, MX, MY, 0.95, 1.0, rb, &cols);
    vg_test_int((long long)cols, 1, "strip [0.95, 1] holds one column");
    vg_test_abs(vg_order_fq(rb, MY, 1), -eps * gx(19), 1e-14, "f1 of a one-column strip");
    /* The normalisation is per column: scaling a column leaves rho_x unchanged. */
    for (size_t iy = 0; iy < MY; ++iy)
        n[iy * MX + 19] *= 7.5;
    vg_order_rho_bar(n, MX, MY, 0.95, 1.0, rb, &cols);
    vg_test_abs(vg_order_fq(rb, MY, 1), -eps * gx(19), 1e-14, "f1 independent of column scale");
    /* Noise estimate of a noiseless field with only q = 1, 3 is zero. */
    cosine_field(n, eps, eps3);
    vg_order_rho_bar(n, MX, MY, 0.75, 1.0, rb, NULL);
    vg_test_abs(vg_order_noise_harmonics(rb, MY, 4), 0.0, 1e-14,
                "harmonic noise estimate ignores q < 4");
}

/* Poisson counts with mean c (1 + eps cos) per bin. */
static void poisson_field(gsl_rng *r, double *cnt, double c, double eps)
{
    for (size_t iy = 0; iy < MY; ++iy) {
        double u = VG_PI * ((double)iy + 0.5) / MY;
        for (size_t ix = 0; ix < MX; ++ix)
            cnt[iy * MX + ix] = (double)gsl_ran_poisson(r, c * (1.0 + eps * cos(u)));
    }
}

static void test_noise_floor(gsl_rng *r)
{
    /* Homogeneous Poisson field: the mean |f1| over realisations is the true floor.
       The estimator sqrt(2/pi) rms(f_q, q >= 4) of each realisation must match it
       within 20 % (the calibration target), and so must the closed form
       1.128/sqrt(N_strip) (docs/reproduction.md). */
    const size_t R = 400;
    const double c = 50.0;
    double cnt[MX * MY], rb[MY];
    double sum_abs = 0.0, sum_est = 0.0, sum_pois = 0.0;
    for (size_t k = 0; k < R; ++k) {
        poisson_field(r, cnt, c, 0.0);
        vg_order_rho_bar(cnt, MX, MY, 0.75, 1.0, rb, NULL);
        sum_abs += fabs(vg_order_fq(rb, MY, 1));
        sum_est += vg_order_noise_harmonics(rb, MY, 4);
        sum_pois += vg_order_noise_poisson(5.0 * MY * c);
    }
    double truth = sum_abs / (double)R;
    vg_test_rel(sum_est / (double)R, truth, 0.20,
                "harmonic noise floor calibrated on Poisson noise");
    vg_test_rel(sum_pois / (double)R, truth, 0.20, "Poisson closed form 1.128/sqrt(N) matches");
    /* With a 5 % q = 1 modulation the floor estimate must not see the signal. */
    double est_mod = 0.0;
    for (size_t k = 0; k < R; ++k) {
        poisson_field(r, cnt, c, 0.05);
        vg_order_rho_bar(cnt, MX, MY, 0.75, 1.0, rb, NULL);
        est_mod += vg_order_noise_harmonics(rb, MY, 4);
    }
    vg_test_rel(est_mod / (double)R, truth, 0.20, "floor estimate unchanged by a 5%% q=1 mode");
}

static void test_blocks(gsl_rng *r)
{
    /* Block error bar: over R realisations of B blocks, the mean of f1_err must
       match the actual scatter (std) of the total f1 within 20 %. */
    const size_t R = 200, B = 20;
    const double c = 5.0, eps = 0.03;
    double cnt[MX * MY];
    double *f1 = malloc(R * sizeof *f1), sum_err = 0.0, sum_floor = 0.0, sum_nb = 0.0;
    size_t max_ok = 0;
    vg_order_config cfg = vg_order_config_default(MX, MY);
    for (size_t k = 0; k < R; ++k) {
        vg_order *o = NULL;
        vg_order_new(&cfg, &o);
        for (size_t b = 0; b < B; ++b) {
            poisson_field(r, cnt, c, eps);
            vg_order_add_block(o, (double)b, cnt, 1.0);
        }
        vg_order_result res;
        vg_order_result_get(o, 0, &res);
        f1[k] = res.f1;
        sum_err += res.f1_err;
        sum_floor += res.noise_harm;
        max_ok += res.noise_floor == fmax(res.noise_harm, res.noise_block);
        sum_nb += res.noise_block;
        vg_order_free(o);
    }
    vg_test_int((long long)max_ok, (long long)R, "noise_floor = max(harmonic, batch) estimate");
    double sd = gsl_stats_sd(f1, 1, R);
    double mean = gsl_stats_mean(f1, 1, R);
    vg_test_rel(sum_err / (double)R, sd, 0.20, "block standard error calibrated");
    /* The imposed modulation is recovered: the strip average of eps cos is eps. */
    vg_test_abs(mean, eps, 3.0 * sd / sqrt((double)R), "mean f1 recovers the 3%% modulation");
    /* Both floor estimates equal the expected |f1| of noise, sqrt(2/pi) sd, within 20 %. */
    vg_test_rel(sum_floor / (double)R, sqrt(2.0 / VG_PI) * sd, 0.20,
                "harmonic floor of summed blocks");
    vg_test_rel(sum_nb / (double)R, sqrt(2.0 / VG_PI) * sd, 0.20, "block floor of summed blocks");
    free(f1);
    /* Truncated sums use only the later blocks. */
    vg_order *o = NULL;
    vg_order_new(&cfg, &o);
    double a[MX * MY], tot[MX * MY];
    cosine_field(a, 0.5, 0.0);
    vg_order_add_block(o, 1.0, a, 3.0);
    cosine_field(a, 0.1, 0.0);
    vg_order_add_block(o, 2.0, a, 4.0);
    vg_order_add_block(o, 3.0, a, 5.0);
    vg_order_result res;
    vg_order_result_get(o, 1, &res);
    double gbar = 0.0;
    for (size_t ix = 15; ix < 20; ++ix)
        gbar += gx(ix) / 5.0;
    vg_test_abs(res.f1, 0.1 * gbar, 1e-14, "result from block 1 on excludes block 0");
    vg_test_int((long long)res.n_blocks, 2, "two blocks used");
    vg_test_abs(res.f1_err, 0.0, 1e-14, "identical blocks have zero error");
    vg_order_counts(o, 0, tot);
    double a5[MX * MY];
    cosine_field(a5, 0.5, 0.0);
    vg_test_abs(tot[0], a5[0] + 2.0 * a[0], 1e-12, "summed counts");
    vg_test_abs(vg_order_block_monitor(o, 2), 5.0, 0.0, "monitor stored");
    vg_test(vg_order_result_get(o, 3, &res) == VG_ESTATE, "no blocks from index 3: VG_ESTATE");
    vg_order_free(o);
    vg_order_config bad = cfg;
    bad.strip_lo = 0.9;
    bad.strip_hi = 0.8;
    vg_test(vg_order_new(&bad, &o) == VG_EINVAL && o == NULL, "inverted strip rejected");
}

/* Poisson counts with mean c (1 + a cos(pi y/Ly)). */
static void modulated_field(gsl_rng *r, double *cnt, double c, double a)
{
    poisson_field(r, cnt, c, a);
}

static void test_correlated_blocks(gsl_rng *r)
{
    /* Slow q = 1 fluctuations: the block amplitude follows an AR(1) process
       a_k = phi a_{k-1} + e_k (phi = 0.5, stationary sd 0.08), as the weakly damped
       mode does near threshold (the slow part dominates the counting noise here). The batch error
       must match the real scatter of f1 over realisations within 20 %, and the harmonics floor
       (counting noise only) must fall well below it: the reason noise_floor takes the maximum. */
    const size_t R = 200, B = 100;
    const double phi = 0.5, sd_a = 0.08, c = 5.0;
    double cnt[MX * MY];
    double *f1 = malloc(R * sizeof *f1), sum_err = 0.0, sum_harm = 0.0;
    vg_order_config cfg = vg_order_config_default(MX, MY);
    for (size_t k = 0; k < R; ++k) {
        vg_order *o = NULL;
        vg_order_new(&cfg, &o);
        double a = gsl_ran_gaussian(r, sd_a);
        for (size_t b = 0; b < B; ++b) {
            a = phi * a + gsl_ran_gaussian(r, sd_a * sqrt(1.0 - phi * phi));
            modulated_field(r, cnt, c, a);
            vg_order_add_block(o, (double)b, cnt, 1.0);
        }
        vg_order_result res;
        vg_order_result_get(o, 0, &res);
        f1[k] = res.f1;
        sum_err += res.f1_err;
        sum_harm += res.noise_harm;
        vg_order_free(o);
    }
    double sd = gsl_stats_sd(f1, 1, R);
    vg_test_rel(sum_err / (double)R, sd, 0.20, "batch error calibrated on correlated blocks");
    vg_test(sum_harm / (double)R < 0.5 * sqrt(2.0 / VG_PI) * sd,
            "harmonic floor misses the slow fluctuations (%g vs %g)", sum_harm / (double)R,
            sqrt(2.0 / VG_PI) * sd);
    free(f1);
}

static void test_steady(gsl_rng *r)
{
    /* Exponential relaxation x = A exp(-t/tau) + N(0, s). The transient is "over"
       when the deterministic part drops below the noise, t_e = tau ln(A/s).
       Expectation set a priori: the detected end lies in [t_e/2, 2 t_e] in at least
       90 % of realisations, and every series is declared steady. */
    const size_t n = 2000, R = 50;
    const double tau = 100.0, A = 20.0, s = 1.0, te = tau * log(A / s);
    double *x = malloc(n * sizeof *x);
    size_t in = 0, steady = 0;
    for (size_t k = 0; k < R; ++k) {
        for (size_t i = 0; i < n; ++i)
            x[i] = 3.0 + A * exp(-(double)i / tau) + gsl_ran_gaussian(r, s);
        vg_order_steady_result res;
        vg_order_steady(x, n, &res);
        in += ((double)res.trunc >= te / 2 && (double)res.trunc <= 2 * te);
        steady += res.steady;
    }
    vg_test(in >= 45, "relaxation end detected within [t_e/2, 2t_e] in %zu/50", in);
    vg_test(steady >= 45, "relaxed series declared steady in %zu/50", steady);
    /* Stationary noise: steady (false alarms of the 3-sigma drift test are rare). */
    steady = 0;
    for (size_t k = 0; k < R; ++k) {
        for (size_t i = 0; i < n; ++i)
            x[i] = gsl_ran_gaussian(r, s);
        vg_order_steady_result res;
        vg_order_steady(x, n, &res);
        steady += res.steady;
    }
    vg_test(steady >= 45, "stationary noise declared steady in %zu/50", steady);
    /* A series still relaxing (tau = n) must never be declared steady. */
    steady = 0;
    for (size_t k = 0; k < R; ++k) {
        for (size_t i = 0; i < n; ++i)
            x[i] = A * exp(-(double)i / (double)n) + gsl_ran_gaussian(r, s);
        vg_order_steady_result res;
        vg_order_steady(x, n, &res);
        steady += res.steady;
    }
    vg_test_int((long long)steady, 0, "series relaxing over its whole length is not steady");
    /* Too short a series is never steady. */
    vg_order_steady_result res;
    vg_order_steady(x, 10, &res);
    vg_test(res.steady == 0 && res.trunc == 10, "10 values: not steady");
    size_t d;
    vg_test(vg_order_mser(x, 20, 5, &d) == VG_EINVAL, "MSER needs 6 batches");
    free(x);
}

/* Growth: |f1| = A exp(s t) with 2 % multiplicative noise, below and through f_hi. */
static void test_growth_rate(gsl_rng *r)
{
    enum { NB = 200 };
    double t[NB], f[NB], z[NB];
    const double s = 0.0137, A = 0.004;
    for (size_t i = 0; i < NB; ++i) {
        t[i] = 5.0 * (double)(i + 1);
        f[i] = -A * exp(s * t[i]) * (1.0 + 0.02 * gsl_ran_gaussian(r, 1.0));
        z[i] = 0.003;
    }
    vg_order_rate q;
    vg_test_int(vg_order_growth_rate(t, f, z, NB, 0.1, 3.0, &q), VG_OK, "growth rate runs");
    vg_test(q.kind == VG_RATE_GROWTH, "growth rate found");
    /* window: from |f1| >= 9e-3 (3 x noise) to the block before |f1| >= 0.1 */
    vg_test(A * exp(s * q.t0) >= 0.0085 && A * exp(s * q.t0) < 0.012, "window starts at 3 noise");
    vg_test(A * exp(s * q.t1) < 0.1 && A * exp(s * (q.t1 + 10.0)) >= 0.1 * 0.98,
            "window ends below f_hi");
    vg_test(fabs(q.s - s) < 4.0 * q.s_err && q.s_err < 0.02 * s,
            "growth rate %.5f +- %.5f recovers %.5f", q.s, q.s_err, s);
    /* never reaching f_hi: no estimate */
    vg_test_int(vg_order_growth_rate(t, f, z, 50, 0.5, 3.0, &q), VG_OK, "f_hi not reached");
    vg_test(q.kind == VG_RATE_NONE && isnan(q.s), "no growth estimate without reaching f_hi");
    vg_test_int(vg_order_growth_rate(t, f, z, NB, 0.0, 3.0, &q), VG_EINVAL, "f_hi = 0 refused");
}

/* Damping: an AR(1) series x' = phi x + noise has C(k) = phi^k, s = ln(phi)/dt exactly. */
static void test_damping_rate(gsl_rng *r)
{
    enum { N = 40000 };
    double *x = malloc(N * sizeof *x);
    const double dt = 4.0, s = -0.025, phi = exp(s * dt);
    x[0] = 0.0;
    for (size_t i = 1; i < N; ++i)
        x[i] = phi * x[i - 1] + 0.01 * gsl_ran_gaussian(r, 1.0);
    vg_order_rate q;
    vg_test_int(vg_order_damping_rate(x, N, dt, 0.15, &q), VG_OK, "damping rate runs");
    vg_test(q.kind == VG_RATE_DAMPING && q.n_used >= 3, "damping rate found (%zu lags)", q.n_used);
    vg_test(fabs(q.s - s) < 4.0 * q.s_err && q.s_err < 0.1 * fabs(s),
            "damping rate %.5f +- %.5f recovers %.5f", q.s, q.s_err, s);
    /* lag window: C >= 0.15 means k dt <= ln(0.15)/s */
    vg_test(q.t1 <= log(0.15) / s + 2.0 * dt && q.t1 >= log(0.15) / s - 3.0 * dt,
            "lag window ends where C = 0.15");
    vg_test_int(vg_order_damping_rate(x, 30, dt, 0.15, &q), VG_OK, "short series");
    vg_test(q.kind == VG_RATE_NONE, "no damping estimate from 30 values");
    vg_test_int(vg_order_damping_rate(x, N, 0.0, 0.15, &q), VG_EINVAL, "dt = 0 refused");
    free(x);
}

int main(void)
{
    gsl_set_error_handler_off();
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(r, 12345);
    test_cosine();
    test_noise_floor(r);
    test_blocks(r);
    test_correlated_blocks(r);
    test_steady(r);
    test_growth_rate(r);
    test_damping_rate(r);
    gsl_rng_free(r);
    return vg_test_summary("test_order");
}
