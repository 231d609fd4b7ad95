/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * DSMC against kinetic theory in homogeneous periodic boxes: relaxation of an elastic gas to
 * the Maxwellian and its hard-disk collision rate, and the homogeneous cooling state
 * (Haff's law with zeta*(alpha), Sonine coefficient a2) at alpha = 0.9 and 0.7.
 */
#include <math.h>
#include <stdlib.h>

#include <gsl/gsl_fit.h>

#include "vg_test.h"
#include "vibrogas/dsmc.h"
#include "vibrogas/rng.h"
#include "vibrogas/transport.h"

/* <v^4> / <v^2>^2 of the current velocities (total momentum is zero, so v = v - u). */
static double kurtosis_ratio(const vg_dsmc *sim)
{
    const double *vx, *vy;
    vg_dsmc_particles(sim, NULL, NULL, &vx, &vy);
    size_t n = vg_dsmc_n_particles(sim);
    double s2 = 0, s4 = 0;
    for (size_t i = 0; i < n; ++i) {
        double v2 = vx[i] * vx[i] + vy[i] * vy[i];
        s2 += v2;
        s4 += v2 * v2;
    }
    s2 /= (double)n;
    s4 /= (double)n;
    return s4 / (s2 * s2);
}

static vg_dsmc *periodic_box(double alpha, double l, double cell_frac, size_t n, uint64_t seed)
{
    vg_dsmc_config cfg = vg_dsmc_config_default();
    cfg.alpha = alpha;
    cfg.wall.kind = VG_WALL_PERIODIC;
    cfg.lx = cfg.ly = l;
    cfg.cell_frac = cell_frac;
    cfg.n_particles = n;
    cfg.seed = seed;
    cfg.n_threads = 1; /* results are thread-independent; one thread wastes no spinning */
    vg_dsmc *sim = NULL;
    if (vg_dsmc_new(&cfg, &sim) != VG_OK) vg_test(0, "periodic box: %s", vg_errmsg());
    return sim;
}

/*
 * Test 1. Elastic gas started on a ring |v| = sqrt(2) (T = 1, <v^4>/<v^2>^2 = 1). Expected
 * (docs/theory.md): the 2D Maxwellian has <v^4>/<v^2>^2 = 2 (|v|^2 is exponential), and the
 * collision rate per particle is nu = 2 sigma n sqrt(pi T/m) = sqrt(pi T / 2) when
 * lambda_bar = 1 (n sigma = 1/(2 sqrt 2)); the pair-collision count grows as N nu / 2.
 * Statistics: the ratio estimator has sd 2/sqrt(N_samples); 40 snapshots of 24000 particles
 * 2 mean free times apart give sd < 0.0015 even if correlated in pairs, so 1% (0.02) is
 * over 10 sd. The count has Poisson sd 0.1%.
 *
 * With cells of 1.22 lambda_bar (960 particles each, above VG_DSMC_CLASS_MIN) the collisions take
 * the crowded-cell path of the engine: NTC with exact bounded integers after a range pass that
 * also sums the velocities. The crowded-cell majorant (docs/dsmc.md "Crowded cells") stays off in a
 * Maxwellian cell, whose range bound is about five mean relative speeds; test 3 is the one that
 * uses it. The rate is checked to 0.4 % there (4 sd; a bound that misses pairs shows as a
 * deficit: the pair-class majorant tried before gave -1.4 % at 100 per cell), and the
 * Maxwellian to 1 % as above.
 */
static void test_maxwellian(double cell_frac, double tol_rate)
{
    const size_t n = 24000;
    vg_dsmc *sim = periodic_box(1.0, 6.1, cell_frac, n, 31337);
    if (!sim) return;
    double *vx = malloc(n * sizeof *vx), *vy = malloc(n * sizeof *vy);
    for (size_t i = 0; i < n; ++i) {
        double th = 2.0 * VG_PI * ((double)i + 0.5) / (double)n;
        vx[i] = sqrt(2.0) * cos(th);
        vy[i] = sqrt(2.0) * sin(th);
    }
    vg_test_int(vg_dsmc_set_velocities(sim, vx, vy), VG_OK, "ring distribution set");
    free(vx);
    free(vy);
    vg_test_rel(kurtosis_ratio(sim), 1.0, 1e-12, "ring: <v^4>/<v^2>^2 = 1 initially");
    const vg_dsmc_info in = vg_dsmc_info_get(sim);
    const double tau = vg_dsmc_tau(1.0, 1.0);
    vg_dsmc_run_until(sim, 20.0 * tau); /* about 20 collisions per particle */
    double t0 = vg_dsmc_time(sim);
    uint64_t c0 = vg_dsmc_collisions(sim);
    double rsum = 0;
    const int n_snap = 40;
    for (int k = 1; k <= n_snap; ++k) {
        vg_dsmc_run_until(sim, t0 + 2.0 * tau * k);
        rsum += kurtosis_ratio(sim);
    }
    double rate =
        2.0 * (double)(vg_dsmc_collisions(sim) - c0) / ((double)n * (vg_dsmc_time(sim) - t0));
    double t = vg_dsmc_kinetic_energy(sim) / (double)n;
    vg_test_rel(t, 1.0, 1e-12, "elastic: T stays 1");
    vg_test_rel(rsum / n_snap, 2.0, 0.01, "relaxed to the Maxwellian: <v^4>/<v^2>^2 = 2 (%.5f)",
                rsum / n_snap);
    vg_test_rel(rate, sqrt(VG_PI * t / 2.0), tol_rate,
                "cells of %.3g lambda: collision rate per particle = sqrt(pi T/2) (%.5f vs %.5f)",
                cell_frac, rate, sqrt(VG_PI * t / 2.0));
    vg_test(in.dt > 0, "dt resolved");
    vg_test_int(vg_dsmc_check(sim), VG_OK, "invariants");
    vg_dsmc_free(sim);
}

/*
 * Test 2. Homogeneous cooling state. In the HCS dT/dt = -zeta T with zeta = zeta* nu0,
 * nu0 = 2 sqrt(pi) n sigma sqrt(T/m) = sqrt(pi T / 2) here (docs/theory.md), hence
 * T^(-1/2) is linear in t with slope zeta* sqrt(pi/2) / 2 (Haff's law). The slope is fitted
 * by least squares after a transient of about 6 collisions per particle (a2 relaxes from
 * the Maxwellian value 0 in a few collisions) and compared with zeta*(alpha) of transport
 * within 1%. Statistically the cooling rate averages about 5e5 collisions per window
 * (relative noise about 0.2%). The box (4 lambda_bar) is well below the size where the
 * HCS shear instability sets in at these alpha (tens of lambda_bar), so it stays homogeneous.
 *
 * a2 = <c^4>/2 - 1 = <v^4>/(2 <v^2>^2) - 1 against the first Sonine value of docs/theory.md
 * The first Sonine a2 of hard disks differs from simulation and from higher-order Sonine
 * estimates by a few 1e-3 in 0.7 <= alpha <= 0.9 (Santos & Montanero, Granular Matter 11,
 * 157 (2009); Brilliantov & Poeschel, EPL 74, 424 (2006)). Measured here over 16 seeds of
 * this very run at alpha = 0.7: a2 = -0.0026 +- 0.00025 (one run's sd 0.0010), against the
 * first Sonine +0.0022: a systematic 0.0048. The tolerance is that difference rounded up to
 * 0.005 plus three single-run sd: 0.008 absolute (a tolerance of 0.005 alone failed one seed in
 * three).
 */
static void test_hcs(double alpha, double n_coll_end, uint64_t seed)
{
    const size_t n = 100000;
    vg_dsmc *sim = periodic_box(alpha, 4.0, 0.5, n, seed);
    if (!sim) return;
    vg_transport tr;
    vg_transport_eval(alpha, VG_SONINE_FULL, &tr);
    const double slope_th = tr.zeta_star * sqrt(VG_PI / 2.0) / 2.0;
    const double s0 = sqrt(VG_PI / 2.0);
    /* Collisions per particle so far: integral of nu = s0 sqrt(T) over time. Advance until
     * 6 per particle (transient), then fit and sample until n_coll_end per particle. */
    const size_t cap = 200000;
    double *ts = malloc(cap * sizeof *ts), *ys = malloc(cap * sizeof *ys);
    size_t m = 0;
    double a2sum = 0;
    int n_a2 = 0;
    double ncoll = 0, next_snap = 6.5;
    while (ncoll < n_coll_end && m < cap) {
        double tprev = vg_dsmc_time(sim), tp = vg_dsmc_kinetic_energy(sim) / (double)n;
        vg_dsmc_step(sim);
        double t = vg_dsmc_kinetic_energy(sim) / (double)n;
        ncoll += s0 * 0.5 * (sqrt(tp) + sqrt(t)) * (vg_dsmc_time(sim) - tprev);
        if (ncoll >= 6.0) {
            ts[m] = vg_dsmc_time(sim);
            ys[m] = 1.0 / sqrt(t);
            m++;
        }
        if (ncoll >= next_snap) {
            a2sum += kurtosis_ratio(sim) / 2.0 - 1.0;
            n_a2++;
            next_snap += 0.5;
        }
    }
    double c0, c1, cov00, cov01, cov11, sumsq;
    gsl_fit_linear(ts, 1, ys, 1, m, &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
    double zeta_meas = 2.0 * c1 / sqrt(VG_PI / 2.0);
    vg_test(m > 100, "alpha = %g: %zu points in the fit", alpha, m);
    vg_test_rel(c1, slope_th, 0.01, "alpha = %g: cooling rate zeta* = %.5f (transport %.5f)", alpha,
                zeta_meas, tr.zeta_star);
    vg_test_abs(a2sum / n_a2, tr.a2, 0.008,
                "alpha = %g: a2 = %.5f (first Sonine %.5f, %d snapshots)", alpha, a2sum / n_a2,
                tr.a2, n_a2);
    vg_wall_ledger w = vg_dsmc_wall_ledger(sim);
    vg_test_int((long long)w.hits, 0, "alpha = %g: no wall in the periodic box", alpha);
    vg_test_int(vg_dsmc_check(sim), VG_OK, "alpha = %g: invariants", alpha);
    free(ts);
    free(ys);
    vg_dsmc_free(sim);
}

/*
 * Test 3. Crowded cells with a hot minority, where collisions go through the crowded-cell majorant
 * (docs/dsmc.md "Crowded cells"): 16 cells of 600 particles, 98 % of them cold (T = 0.01) and
 * 2 % hot (T = 1), elastic, periodic. NTC's range bound is then about 25 mean relative speeds
 * of the cell. Whatever the majorant, the expected collisions of a step are those of the
 * Boltzmann kernel, coef sum over ordered pairs (i, j), i != j, of the same cell of |v_i - v_j|
 * (coef = F_N sigma dt / A_c), up to the changes the step's own collisions make (about 0.04
 * collisions per particle per step here). Summed over 500 steps from the velocities at the start
 * of each, against the collisions counted: about 1e5 of them, so the Poisson sd is 0.3 % and the
 * tolerance 1 % (3 sd; the pair-class majorant tried before missed 1.4 %). Also: the majorant is
 * in use (fewer than 8 candidates per collision, where NTC would draw about 25) and energy is
 * conserved.
 */
static void test_crowded_hot(void)
{
    const size_t n = 9600;
    vg_dsmc *sim = periodic_box(1.0, 4.0, 1.0, n, 4242);
    if (!sim) return;
    const vg_dsmc_info in = vg_dsmc_info_get(sim);
    vg_test_int((long long)(in.n_cx * in.n_cy), 16, "16 cells of 600 particles");
    double *vx = malloc(n * sizeof *vx), *vy = malloc(n * sizeof *vy);
    vg_rng r;
    vg_rng_init(&r, 99, 0);
    for (size_t i = 0; i < n; ++i) {
        const double sd = i % 50 == 0 ? 1.0 : 0.1; /* every 50th particle hot */
        vx[i] = sd * vg_rng_normal(&r);
        vy[i] = sd * vg_rng_normal(&r);
    }
    vg_test_int(vg_dsmc_set_velocities(sim, vx, vy), VG_OK, "hot minority set");
    free(vx);
    free(vy);
    const double coef = in.fn_sigma * in.dt / (in.cell_dx * in.cell_dy);
    const double e0 = vg_dsmc_kinetic_energy(sim);
    double expect = 0.0;
    const uint64_t c0 = vg_dsmc_collisions(sim), k0 = vg_dsmc_candidates(sim);
    size_t *cell = malloc(n * sizeof *cell);
    for (int step = 0; step < 500; ++step) {
        const double *px, *py, *pvx, *pvy;
        vg_dsmc_particles(sim, &px, &py, &pvx, &pvy);
        /* the particles are in cell order: runs of equal cells */
        for (size_t i = 0; i < n; ++i) {
            size_t ix = (size_t)(px[i] / in.cell_dx), iy = (size_t)(py[i] / in.cell_dy);
            ix = ix < in.n_cx ? ix : in.n_cx - 1;
            iy = iy < in.n_cy ? iy : in.n_cy - 1;
            cell[i] = iy * in.n_cx + ix;
        }
        for (size_t a = 0; a < n;) {
            size_t b = a;
            while (b < n && cell[b] == cell[a])
                ++b;
            double sum = 0.0;
            for (size_t i = a; i < b; ++i)
                for (size_t j = i + 1; j < b; ++j)
                    sum += sqrt((pvx[i] - pvx[j]) * (pvx[i] - pvx[j]) +
                                (pvy[i] - pvy[j]) * (pvy[i] - pvy[j]));
            expect += 2.0 * coef * sum; /* ordered pairs */
            a = b;
        }
        vg_dsmc_step(sim);
    }
    free(cell);
    const double got = (double)(vg_dsmc_collisions(sim) - c0);
    const double cand = (double)(vg_dsmc_candidates(sim) - k0);
    vg_test_rel(got, expect, 0.01, "crowded cells, hot minority: %.0f collisions, kernel %.0f", got,
                expect);
    vg_test(cand / got < 8.0, "crowded-cell majorant in use: %.2f candidates per collision",
            cand / got);
    vg_test_rel(vg_dsmc_kinetic_energy(sim), e0, 1e-12, "energy conserved");
    vg_test_int(vg_dsmc_check(sim), VG_OK, "invariants");
    vg_dsmc_free(sim);
}

int main(void)
{
    gsl_set_error_handler_off();
    test_maxwellian(1.0 / 3.0, 0.01);
    test_maxwellian(1.22, 0.004);
    test_hcs(0.9, 30.0, 901);
    test_hcs(0.7, 24.0, 701);
    test_crowded_hot();
    return vg_test_summary("test_dsmc_physics");
}
