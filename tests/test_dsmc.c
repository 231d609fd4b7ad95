/* SPDX-License-Identifier: GPL-3.0-or-later */
/* DSMC engine: config validation, resolved parameters, conservation laws and invariants. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "dsmc/dsmc_impl.h"
#ifdef _OPENMP
#include <omp.h>
#endif

#include "vg_test.h"
#include "vibrogas/dsmc.h"
#include "vibrogas/refstate.h"
#include "vibrogas/transport.h"

static void test_validation(void)
{
    vg_dsmc_config cfg = vg_dsmc_config_default();
    vg_dsmc *sim = NULL;
    const double bad_alpha[] = {1.5, 0.0, -0.2, NAN};
    for (size_t k = 0; k < 4; ++k) {
        cfg = vg_dsmc_config_default();
        cfg.alpha = bad_alpha[k];
        sim = (vg_dsmc *)&cfg; /* must be reset to NULL on failure */
        vg_test_int(vg_dsmc_new(&cfg, &sim), VG_EINVAL, "alpha = %g rejected", cfg.alpha);
        vg_test(sim == NULL, "no object on failure (alpha = %g)", cfg.alpha);
    }
    cfg = vg_dsmc_config_default();
    cfg.lx = -1.0;
    vg_test_int(vg_dsmc_new(&cfg, &sim), VG_EINVAL, "negative L_x rejected");
    cfg = vg_dsmc_config_default();
    cfg.ly = INFINITY;
    vg_test_int(vg_dsmc_new(&cfg, &sim), VG_EINVAL, "infinite L_y rejected");
    cfg = vg_dsmc_config_default();
    cfg.n_particles = 1;
    vg_test_int(vg_dsmc_new(&cfg, &sim), VG_EINVAL, "one particle rejected");
    cfg = vg_dsmc_config_default();
    cfg.dt_frac = 0.0;
    vg_test_int(vg_dsmc_new(&cfg, &sim), VG_EINVAL, "dt_frac = 0 rejected");
    cfg = vg_dsmc_config_default();
    cfg.cell_frac = -0.3;
    vg_test_int(vg_dsmc_new(&cfg, &sim), VG_EINVAL, "negative cell_frac rejected");
    cfg = vg_dsmc_config_default();
    cfg.wall.v_b = 0.0;
    vg_test_int(vg_dsmc_new(&cfg, &sim), VG_EINVAL, "sawtooth v_b = 0 rejected");
    cfg = vg_dsmc_config_default();
    cfg.wall.kind = VG_WALL_THERMAL;
    cfg.wall.t_wall = -1.0;
    vg_test_int(vg_dsmc_new(&cfg, &sim), VG_EINVAL, "negative T_w rejected");
    cfg = vg_dsmc_config_default();
    cfg.n_particles = 0;
    cfg.ppc = 0.5;
    vg_test_int(vg_dsmc_new(&cfg, &sim), VG_EINVAL, "ppc < 1 rejected");
    cfg = vg_dsmc_config_default();
    cfg.t_init = -2.0;
    vg_test_int(vg_dsmc_new(&cfg, &sim), VG_EINVAL, "negative t_init rejected");
    vg_test(sim == NULL, "still no object");
    vg_dsmc_free(NULL); /* no-op */
}

/* Resolved parameters against independent formulas: the reference state of refstate
 * (lambda(L_x) = lambda_bar n_bar / n_R(L_x), p_R / n_bar) and docs/dsmc.md */
static void test_resolved(void)
{
    vg_dsmc_config cfg = vg_dsmc_config_default();
    cfg.alpha = 0.83;
    cfg.lx = 7.3;
    cfg.ly = 2.9;
    cfg.seed = 77;
    vg_dsmc *sim = NULL;
    vg_test_int(vg_dsmc_new(&cfg, &sim), VG_OK, "alpha = 0.83 sawtooth box accepted");
    if (!sim) return;
    vg_dsmc_info in = vg_dsmc_info_get(sim);
    double xi = sqrt(vg_transport_a(0.83, VG_SONINE_FULL)) * 7.3;
    vg_test_rel(in.xi_star, xi, 1e-14, "xi* = sqrt(a) L_x");
    vg_test_rel(in.lambda_min, 1.0 / vg_ref_n_over_nbar(xi, xi), 1e-12,
                "lambda_min = lambda_R(L_x) of refstate");
    vg_phys_params p = {0.83, 1000.0,           1.0,           1.0, 7.3, 2.9, 1.0,
                        1.0,  VG_WALL_SAWTOOTH, VG_SONINE_FULL};
    /* Choose sigma so that lambda_bar = 1: n_bar sigma = 1 / (2 sqrt 2). */
    p.sigma = p.lx * p.ly / (p.n_part * 2.0 * sqrt(2.0));
    vg_refstate rs;
    if (vg_refstate_new(&p, &rs) == VG_OK) {
        vg_test_rel(in.t_init, rs.p / rs.n_bar, 1e-10, "automatic t_init = p_R / n_bar");
        vg_test_rel(in.t_min, vg_refstate_T(&rs, rs.xi_star), 1e-10, "t_min = T_R(L_x)");
    } else {
        vg_test(0, "refstate_new failed: %s", vg_errmsg());
    }
    vg_test(in.cell_dx <= in.lambda_min / 3.0 * (1 + 1e-12) &&
                in.cell_dy <= in.lambda_min / 3.0 * (1 + 1e-12),
            "cells no larger than lambda_min / 3");
    vg_test_rel((double)in.n_particles, 20.0 * (double)(in.n_cx * in.n_cy), 1e-3,
                "20 particles per cell by default");
    vg_test_rel(in.fn_sigma, 7.3 * 2.9 / ((double)in.n_particles * 2.0 * sqrt(2.0)), 1e-14,
                "F_N sigma = L_x L_y / (N 2 sqrt 2)");
    vg_test_rel(in.tau_min, 1.0 / ((1.0 / in.lambda_min) * sqrt(VG_PI * in.t_min / 2.0)), 1e-14,
                "tau_min = 1/nu_coll at x = L_x");
    vg_test_rel(in.dt, 0.2 * in.tau_min, 1e-14, "dt = 0.2 tau_min by default");
    vg_test_abs(vg_dsmc_time(sim), 0.0, 0.0, "starts at t = 0");
    vg_test_int(vg_dsmc_check(sim), VG_OK, "invariants hold at t = 0");
    vg_test_int(vg_dsmc_run_until(sim, 10.3 * in.dt), VG_OK, "run_until");
    vg_test_int((long long)vg_dsmc_steps(sim), 10, "run_until 10.3 dt makes 10 steps");
    vg_test_int(vg_dsmc_run_until(sim, 10.7 * in.dt), VG_OK, "run_until again");
    vg_test_int((long long)vg_dsmc_steps(sim), 11, "run_until 10.7 dt makes 11 steps");
    vg_test_int(vg_dsmc_run_until(sim, 5.0 * in.dt), VG_OK, "run_until an earlier time");
    vg_test_int((long long)vg_dsmc_steps(sim), 11, "run_until an earlier time makes none");
    vg_test_int(vg_dsmc_advance(sim, (uint64_t)1 << 32), VG_ESTATE,
                "advance past 2^32 - 1 steps refused");
    vg_test_int(vg_dsmc_run_until(sim, 5e9 * in.dt), VG_ESTATE,
                "run_until past 2^32 - 1 steps refused");
    vg_test_int((long long)vg_dsmc_steps(sim), 11, "a refused advance makes no step");
    vg_test_int(vg_dsmc_advance(sim, 0), VG_OK, "advance 0 is a no-op");
    vg_test_int((long long)vg_dsmc_steps(sim), 11, "still 11 steps");
    vg_test_abs(vg_dsmc_time(sim), 11.0 * in.dt, 1e-15, "time = steps x dt");
    double *vx = malloc(in.n_particles * sizeof *vx), *vy = malloc(in.n_particles * sizeof *vy);
    for (size_t i = 0; i < in.n_particles; ++i)
        vx[i] = vy[i] = 0.25;
    vx[3] = NAN;
    vg_test_int(vg_dsmc_set_velocities(sim, vx, vy), VG_EINVAL, "NaN velocity rejected");
    vx[3] = 0.25;
    vg_test_int(vg_dsmc_set_velocities(sim, vx, vy), VG_OK, "finite velocities accepted");
    vg_test_rel(vg_dsmc_kinetic_energy(sim), 0.0625 * (double)in.n_particles, 1e-13,
                "kinetic energy of the velocities set");
    free(vx);
    free(vy);
    vg_dsmc_free(sim);
}

/* Elastic periodic box: energy and momentum conserved by the collision rule to round-off. */
static void test_elastic_conservation(void)
{
    vg_dsmc_config cfg = vg_dsmc_config_default();
    cfg.alpha = 1.0;
    cfg.wall.kind = VG_WALL_PERIODIC;
    cfg.lx = 4.1;
    cfg.ly = 3.3;
    cfg.seed = 12345;
    vg_dsmc *sim = NULL;
    vg_test_int(vg_dsmc_new(&cfg, &sim), VG_OK, "elastic periodic box");
    if (!sim) return;
    size_t n = vg_dsmc_n_particles(sim);
    double e0 = vg_dsmc_kinetic_energy(sim);
    for (int k = 0; k < 200; ++k)
        vg_dsmc_step(sim);
    const double *vx, *vy;
    vg_dsmc_particles(sim, NULL, NULL, &vx, &vy);
    double px = 0, py = 0;
    for (size_t i = 0; i < n; ++i) {
        px += vx[i];
        py += vy[i];
    }
    vg_test(vg_dsmc_collisions(sim) > 10 * n, "collisions happened (%llu)",
            (unsigned long long)vg_dsmc_collisions(sim));
    vg_test_rel(vg_dsmc_kinetic_energy(sim), e0, 1e-12, "alpha = 1: energy conserved");
    vg_test_abs(vg_dsmc_dissipated(sim), 0.0, 0.0, "alpha = 1: nothing dissipated");
    vg_test_abs(px / (double)n, 0.0, 1e-13, "x momentum conserved (initially zero)");
    vg_test_abs(py / (double)n, 0.0, 1e-13, "y momentum conserved (initially zero)");
    vg_test_int((long long)vg_dsmc_n_particles(sim), (long long)n, "particle number constant");
    vg_test_int(vg_dsmc_check(sim), VG_OK, "invariants after 200 steps");
    /* A non-monotone cell offset table (possible in a crafted checkpoint) is reported before
     * any particle range is walked (under ASan an out-of-bounds read would abort here). */
    if (sim->nc >= 2) {
        uint32_t keep = sim->start[1];
        sim->start[1] = (uint32_t)sim->n + 5;
        vg_test_int(vg_dsmc_check(sim), VG_ESTATE, "invalid cell offsets detected");
        sim->start[1] = keep;
        vg_test_int(vg_dsmc_check(sim), VG_OK, "restored offsets pass again");
    }
    vg_dsmc_free(sim);
}

/* Driven boxes: E(t) - E(0) = wall input - dissipation (exact energy bookkeeping), and for
 * the sawtooth wall energy / momentum delivered = v_b for every hit (docs/theory.md). */
static void test_ledger(vg_wall_kind kind)
{
    vg_dsmc_config cfg = vg_dsmc_config_default();
    cfg.alpha = 0.83;
    cfg.wall.kind = kind;
    cfg.wall.v_b = 1.0;
    cfg.lx = 5.7;
    cfg.ly = 2.3;
    cfg.seed = 99;
    cfg.dt_frac = 0.6; /* large steps: several wall events per step for fast particles */
    vg_dsmc *sim = NULL;
    vg_test_int(vg_dsmc_new(&cfg, &sim), VG_OK, "%s box", vg_wall_kind_name(kind));
    if (!sim) return;
    double e0 = vg_dsmc_kinetic_energy(sim);
    for (int k = 0; k < 300; ++k)
        vg_dsmc_step(sim);
    vg_wall_ledger w = vg_dsmc_wall_ledger(sim);
    double e1 = vg_dsmc_kinetic_energy(sim);
    vg_test(w.hits > 1000, "%s: wall hit %llu times", vg_wall_kind_name(kind),
            (unsigned long long)w.hits);
    vg_test(vg_dsmc_dissipated(sim) > 0.0, "%s: energy dissipated", vg_wall_kind_name(kind));
    vg_test_abs(e1 - e0, w.energy - vg_dsmc_dissipated(sim), 1e-11 * e1,
                "%s: E(t) - E(0) = wall input - dissipation", vg_wall_kind_name(kind));
    if (kind == VG_WALL_SAWTOOTH)
        vg_test_rel(w.energy / w.momentum, 1.0, 1e-12, "sawtooth: energy/momentum = v_b");
    vg_test_int(vg_dsmc_check(sim), VG_OK, "%s: invariants after 300 steps",
                vg_wall_kind_name(kind));
    vg_dsmc_free(sim);
}

/* The 6.1 x 3.7 box of the thread tests. */
static vg_dsmc_config thread_box(vg_wall_kind kind, double alpha, uint64_t seed, int threads)
{
    vg_dsmc_config cfg = vg_dsmc_config_default();
    cfg.alpha = alpha;
    cfg.wall.kind = kind;
    cfg.lx = 6.1;
    cfg.ly = 3.7;
    cfg.seed = seed;
    cfg.n_threads = threads;
    return cfg;
}

/* The same run with 1, 2 and 5 threads gives bit-identical particles and totals. The work
 * split follows measured timings (load balance), so it differs from step to step and run to
 * run; 5 ranges on fewer cores also exercises ranges that share a core. Runs 3 and 4 make
 * the same 120 steps with vg_dsmc_advance, in irregular calls (odd and even lengths, longer
 * than one partition interval, VG_DSMC_CHUNK = 16) and in one call; run 0 steps one by one. */
static void test_threads(vg_wall_kind kind)
{
    enum { K = 5 };
    const int nthr[K] = {1, 2, 5, 2, 5};
    static const uint64_t calls[] = {1, 37, 2, 16, 17, 47};
    vg_dsmc *sim[K] = {NULL, NULL, NULL, NULL, NULL};
    for (int k = 0; k < K; ++k) {
        vg_dsmc_config cfg = thread_box(kind, 0.77, 2024, nthr[k]);
        vg_test_int(vg_dsmc_new(&cfg, &sim[k]), VG_OK, "%d thread(s)", nthr[k]);
        if (!sim[k]) goto done;
        if (k < 3) {
            for (int s = 0; s < 120; ++s)
                vg_dsmc_step(sim[k]);
        } else if (k == 3) {
            for (size_t c = 0; c < sizeof calls / sizeof calls[0]; ++c)
                vg_test_int(vg_dsmc_advance(sim[k], calls[c]), VG_OK, "advance %llu",
                            (unsigned long long)calls[c]);
        } else {
            vg_test_int(vg_dsmc_advance(sim[k], 120), VG_OK, "advance 120");
        }
        vg_test_int((long long)vg_dsmc_steps(sim[k]), 120, "120 steps (run %d)", k);
    }
    size_t n = vg_dsmc_n_particles(sim[0]);
    const double *a[4], *b[4];
    vg_dsmc_particles(sim[0], &a[0], &a[1], &a[2], &a[3]);
    for (int k = 1; k < K; ++k) {
        const char *w = vg_wall_kind_name(kind);
        vg_dsmc_particles(sim[k], &b[0], &b[1], &b[2], &b[3]);
        int same = 1;
        for (int q = 0; q < 4; ++q)
            same &= memcmp(a[q], b[q], n * sizeof(double)) == 0;
        vg_test(same, "%s: 1 and %d threads (run %d) give identical particle arrays", w, nthr[k],
                k);
        double d0 = vg_dsmc_dissipated(sim[0]), d1 = vg_dsmc_dissipated(sim[k]);
        vg_wall_ledger w0 = vg_dsmc_wall_ledger(sim[0]), w1 = vg_dsmc_wall_ledger(sim[k]);
        vg_test(memcmp(&d0, &d1, sizeof d0) == 0, "%s: identical dissipation (%d)", w, nthr[k]);
        vg_test(memcmp(&w0.energy, &w1.energy, sizeof(double)) == 0 && w0.hits == w1.hits,
                "%s: identical wall ledger (%d)", w, nthr[k]);
        vg_test_int((long long)vg_dsmc_collisions(sim[0]), (long long)vg_dsmc_collisions(sim[k]),
                    "%s: identical collision count (%d)", w, nthr[k]);
    }
done:
    for (int k = 0; k < K; ++k)
        vg_dsmc_free(sim[k]);
}

/* Phase-time recording (vg_dsmc_profile) with 1, 2 and 5 threads: one record per range
 * and step, up to the capacity and not beyond; each range's phases in order; no range's
 * sort starting before every range has finished its collisions and streaming (the step's
 * barrier, seen through CLOCK_MONOTONIC, which Linux keeps monotonic across processors);
 * a range's next step after its sort; the ranges' particle counts adding up to N; no
 * emigrants with one range; and the same particles as an unrecorded twin run. */
static void test_profile(void)
{
    const int nthr[3] = {1, 2, 5};
    for (int q = 0; q < 3; ++q) {
        vg_dsmc *sim = NULL, *twin = NULL;
        vg_dsmc_config cfg = thread_box(VG_WALL_THERMAL, 0.8, 77, nthr[q]);
        vg_test_int(vg_dsmc_new(&cfg, &sim), VG_OK, "profile: %d thread(s)", nthr[q]);
        vg_test_int(vg_dsmc_new(&cfg, &twin), VG_OK, "profile: twin (%d)", nthr[q]);
        if (!sim || !twin) {
            vg_dsmc_free(sim);
            vg_dsmc_free(twin);
            return;
        }
        const size_t nt = (size_t)vg_dsmc_info_get(sim).n_threads, n = vg_dsmc_n_particles(sim);
        vg_test_int(vg_dsmc_profile(sim, NULL, 5), VG_EINVAL, "profile: no buffer rejected");
        vg_dsmc_advance(sim, 3);
        vg_dsmc_advance(twin, 3);
        /* 40 steps, room for 30 and one more record, and a sentinel after it. */
        const size_t cap = 30 * nt + 1;
        vg_dsmc_phase_times *buf = aligned_alloc(64, (cap + 1) * sizeof *buf);
        vg_test(buf != NULL, "profile: buffer of %zu records", cap + 1);
        if (!buf) {
            vg_dsmc_free(sim);
            vg_dsmc_free(twin);
            return;
        }
        memset(buf, 0xab, (cap + 1) * sizeof *buf);
        vg_dsmc_phase_times sentinel = buf[cap];
        vg_test_int(vg_dsmc_profile(sim, buf, cap), VG_OK, "profile: start (%zu ranges)", nt);
        static const uint64_t calls[] = {7, 16, 17};
        for (size_t c = 0; c < 3; ++c) {
            vg_dsmc_advance(sim, calls[c]);
            vg_dsmc_advance(twin, calls[c]);
        }
        vg_test_int((long long)vg_dsmc_profile_count(sim), (long long)cap,
                    "profile (%zu): count = capacity", nt);
        vg_test(memcmp(&buf[cap], &sentinel, sizeof sentinel) == 0,
                "profile (%zu): nothing written past the capacity", nt);
        int ids = 1, order = 1, barrier = 1, next = 1, total = 1, emig = 1;
        uint64_t emigrants = 0;
        for (size_t r = 0; r < cap; ++r) {
            const vg_dsmc_phase_times *p = buf + r;
            ids &= p->step == 3 + r / nt && p->range == r % nt && p->thread < nt;
            order &= p->collide_start <= p->collide_end && p->collide_end <= p->sort_start &&
                     p->sort_start <= p->sort_end;
            emig &= p->emigrants <= p->particles && (nt > 1 || p->emigrants == 0);
            emigrants += p->emigrants;
            if (r + nt < cap) next &= buf[r + nt].collide_start >= p->sort_end;
        }
        for (size_t k = 0; (k + 1) * nt <= cap; ++k) {
            const vg_dsmc_phase_times *p = buf + k * nt;
            uint64_t sum = 0;
            double last_end = -INFINITY, first_sort = INFINITY;
            for (size_t v = 0; v < nt; ++v) {
                sum += p[v].particles;
                last_end = fmax(last_end, p[v].collide_end);
                first_sort = fmin(first_sort, p[v].sort_start);
            }
            total &= sum == n;
            barrier &= first_sort >= last_end;
        }
        vg_test(ids, "profile (%zu): record r is range r %% n of step 3 + r / n", nt);
        vg_test(order, "profile (%zu): collide_start <= collide_end <= sort_start <= sort_end", nt);
        vg_test(barrier, "profile (%zu): every sort starts after every range's streaming", nt);
        vg_test(next, "profile (%zu): a range's next step starts after its sort", nt);
        vg_test(total, "profile (%zu): the ranges hold N = %zu particles in every step", nt, n);
        vg_test(emig, "profile (%zu): 0 <= emigrants <= particles, none with one range", nt);
        if (nt > 1)
            vg_test(emigrants > 0, "profile (%zu): particles crossed range boundaries (%llu)", nt,
                    (unsigned long long)emigrants);
        const double *a[4], *b[4];
        vg_dsmc_particles(sim, &a[0], &a[1], &a[2], &a[3]);
        vg_dsmc_particles(twin, &b[0], &b[1], &b[2], &b[3]);
        int same = 1;
        for (int k = 0; k < 4; ++k)
            same &= memcmp(a[k], b[k], n * sizeof(double)) == 0;
        vg_test(same && vg_dsmc_collisions(sim) == vg_dsmc_collisions(twin),
                "profile (%zu): same particles and collisions as without recording", nt);
        vg_test_int(vg_dsmc_profile(sim, NULL, 0), VG_OK, "profile (%zu): stop", nt);
        vg_dsmc_advance(sim, 2);
        vg_test_int((long long)vg_dsmc_profile_count(sim), 0, "profile (%zu): stopped", nt);
        vg_dsmc_free(sim);
        vg_dsmc_free(twin);
        free(buf);
    }
}

/* The automatic thread count: one thread below 5000 particles, OpenMP's default (capped
 * at one per 5000) above, and one thread when called inside a parallel region whose nested
 * regions get one thread (the sweep), where several ranges would run in turn for nothing. */
static void test_auto_threads(void)
{
#ifdef _OPENMP
    vg_dsmc_config cfg = vg_dsmc_config_default();
    cfg.wall.kind = VG_WALL_PERIODIC;
    cfg.lx = cfg.ly = 6.0;
    cfg.seed = 5;
    cfg.n_particles = 4999;
    vg_dsmc *sim = NULL;
    vg_test_int(vg_dsmc_new(&cfg, &sim), VG_OK, "auto threads, N = 4999");
    if (sim) vg_test_int(vg_dsmc_info_get(sim).n_threads, 1, "N = 4999: one thread");
    vg_dsmc_free(sim);
    cfg.n_particles = 20000;
    int want = omp_get_max_threads() < 5 ? omp_get_max_threads() : 5;
    if (want > omp_get_thread_limit()) want = omp_get_thread_limit();
    sim = NULL;
    vg_test_int(vg_dsmc_new(&cfg, &sim), VG_OK, "auto threads, N = 20000");
    if (sim)
        vg_test_int(vg_dsmc_info_get(sim).n_threads, want,
                    "N = 20000: min(OpenMP's %d, limit %d, 5)", omp_get_max_threads(),
                    omp_get_thread_limit());
    vg_dsmc_free(sim);
    omp_set_max_active_levels(1);
    int inner = -1;
#pragma omp parallel num_threads(2)
    {
#pragma omp single
        {
            vg_dsmc *si = NULL;
            if (vg_dsmc_new(&cfg, &si) == VG_OK) inner = vg_dsmc_info_get(si).n_threads;
            vg_dsmc_free(si);
        }
    }
    vg_test_int(inner, 1, "N = 20000 inside a parallel region without nesting: one thread");
#endif
}

/* The reference-state start: the fraction of particles left of x is xi(x)/xi* (Eq. 2.18),
 * and the temperature at x is T_R(x) (Eq. 2.14); the uniform start is unchanged. */
static void test_init_refstate(void)
{
    vg_dsmc_config cfg = vg_dsmc_config_default();
    cfg.alpha = 0.9;
    cfg.lx = 8.0;
    cfg.ly = 4.0;
    cfg.seed = 5;
    cfg.n_particles = 200000;
    cfg.init = VG_DSMC_INIT_REFSTATE;
    vg_dsmc *sim = NULL;
    vg_test_int(vg_dsmc_new(&cfg, &sim), VG_OK, "reference-state start accepted");
    if (!sim) return;
    vg_dsmc_info in = vg_dsmc_info_get(sim);
    const double xs = in.xi_star, t0 = in.t_min * cosh(xs) * cosh(xs);
    vg_test_rel(t0, pow(vg_transport_e(0.9, VG_SONINE_FULL, 1.0, 1.0) / tanh(xs), 2), 1e-12,
                "T_0R = (e / tanh xi*)^2");
    const double *x, *vx, *vy;
    vg_dsmc_particles(sim, &x, NULL, &vx, &vy);
    size_t n = vg_dsmc_n_particles(sim);
    /* 8 slabs of equal xi: each holds 1/8 of the particles, at mean T_R over the slab */
    double cnt[8] = {0}, e[8] = {0};
    for (size_t i = 0; i < n; ++i) {
        double xi = vg_ref_xi_of_x(xs, x[i] / cfg.lx);
        int b = (int)(8.0 * xi / xs);
        if (b > 7) b = 7;
        cnt[b] += 1.0;
        e[b] += 0.5 * (vx[i] * vx[i] + vy[i] * vy[i]);
    }
    double worst = 0.0, worst_t = 0.0;
    for (int b = 0; b < 8; ++b) {
        worst = fmax(worst, fabs(cnt[b] / (double)n - 0.125) / sqrt(0.125 / (double)n));
        /* mean of T_R over the slab: T_min <cosh^2 u> = T_min (1/2 + sinh(2u)/(4u) over it) */
        double u0 = xs * (1.0 - (b + 1) / 8.0), u1 = xs * (1.0 - b / 8.0);
        double tm = in.t_min * (0.5 + (sinh(2.0 * u1) - sinh(2.0 * u0)) / (4.0 * (u1 - u0)));
        worst_t = fmax(worst_t, fabs(e[b] / cnt[b] / tm - 1.0));
    }
    vg_test(worst < 4.0, "particles per xi slab = N/8 within 4 sigma (worst %.2f)", worst);
    vg_test(worst_t < 0.02, "slab temperatures = mean T_R within 2 %% (worst %.4f)", worst_t);
    vg_test_int(vg_dsmc_check(sim), VG_OK, "invariants hold");
    vg_dsmc_free(sim);
    cfg.init = VG_DSMC_INIT_REFSTATE;
    cfg.wall.kind = VG_WALL_PERIODIC;
    vg_test_int(vg_dsmc_new(&cfg, &sim), VG_EINVAL, "reference-state start needs a wall");
    cfg.wall.kind = VG_WALL_SAWTOOTH;
    cfg.t_init = 2.0;
    vg_test_int(vg_dsmc_new(&cfg, &sim), VG_EINVAL, "reference-state start takes no t_init");
}

/* Field start: a 4 x 2 grid of bin densities and temperatures. Each bin receives its share
 * of the particles (binomial, 4 sigma) at its temperature (2 %), the grid is stretched to the
 * box, and the field is validated. */
static void test_init_fields(void)
{
    const double n[8] = {0.0, 1.0, 2.0, 1.0, 0.5, 0.0, 3.0, 0.5};
    const double T[8] = {NAN, 1.0, 4.0, 2.0, 0.5, NAN, 3.0, 1.5};
    vg_dsmc_config cfg = vg_dsmc_config_default();
    cfg.lx = 8.0;
    cfg.ly = 6.0;
    cfg.seed = 9;
    cfg.n_particles = 160000;
    cfg.init = VG_DSMC_INIT_FIELDS;
    cfg.init_n = n;
    cfg.init_T = T;
    cfg.init_mx = 4;
    cfg.init_my = 2;
    vg_dsmc *sim = NULL;
    vg_test_int(vg_dsmc_new(&cfg, &sim), VG_OK, "field start accepted");
    if (!sim) return;
    vg_test(vg_dsmc_config_get(sim)->init_n == NULL, "the simulation keeps no field pointer");
    const double *x, *y, *vx, *vy;
    vg_dsmc_particles(sim, &x, &y, &vx, &vy);
    size_t np = vg_dsmc_n_particles(sim);
    double cnt[8] = {0}, e[8] = {0};
    for (size_t i = 0; i < np; ++i) {
        int bx = (int)(4.0 * x[i] / cfg.lx), by = (int)(2.0 * y[i] / cfg.ly);
        cnt[by * 4 + bx] += 1.0;
        e[by * 4 + bx] += 0.5 * (vx[i] * vx[i] + vy[i] * vy[i]);
    }
    double worst = 0.0, worst_t = 0.0;
    for (int b = 0; b < 8; ++b) {
        double p = n[b] / 8.0, mean = p * (double)np; /* sum of n = 8 */
        if (p == 0.0) {
            vg_test(cnt[b] == 0.0, "empty bin %d stays empty", b);
            continue;
        }
        worst = fmax(worst, fabs(cnt[b] - mean) / sqrt(mean * (1.0 - p)));
        worst_t = fmax(worst_t, fabs(e[b] / cnt[b] / T[b] - 1.0));
    }
    vg_test(worst < 4.0, "particles per bin as n_b within 4 sigma (worst %.2f)", worst);
    vg_test(worst_t < 0.02, "bin temperatures as T_b within 2 %% (worst %.4f)", worst_t);
    vg_test_int(vg_dsmc_check(sim), VG_OK, "invariants hold");
    vg_dsmc_free(sim);
    const double zero[8] = {0};
    cfg.init_n = zero;
    vg_test_int(vg_dsmc_new(&cfg, &sim), VG_EINVAL, "an empty field is refused");
    cfg.init_n = n;
    cfg.t_init = 1.0;
    vg_test_int(vg_dsmc_new(&cfg, &sim), VG_EINVAL, "the field start takes no t_init");
    cfg.t_init = 0.0;
    const double badT[8] = {1, 1, -1, 1, 1, 1, 1, 1};
    cfg.init_T = badT;
    vg_test_int(vg_dsmc_new(&cfg, &sim), VG_EINVAL, "T <= 0 in an occupied bin is refused");
}

/* The particle start: the given states scaled to the box (equal counts: particle by particle,
 * exactly), or drawn from them (other counts: every velocity is one of the given ones, the mean
 * kinetic energy as theirs within its statistical error). */
static void test_init_particles(void)
{
    /* A source state: 500 particles in a 4 x 2 box of some unit, velocities of two kinds. */
    enum { NP = 500 };
    static double px[NP], py[NP], pvx[NP], pvy[NP];
    double e0 = 0.0;
    for (size_t i = 0; i < NP; ++i) {
        px[i] = 4.0 * (double)(i % 25) / 25.0 + 0.01;
        py[i] = 2.0 * (double)(i / 25) / 20.0 + 0.02;
        pvx[i] = (i % 3 ? 0.5 : -1.25) + 0.001 * (double)i;
        pvy[i] = (i % 2 ? 0.75 : -0.25);
        e0 += 0.5 * (pvx[i] * pvx[i] + pvy[i] * pvy[i]);
    }
    vg_dsmc_config cfg = vg_dsmc_config_default();
    cfg.lx = 6.0;
    cfg.ly = 9.0;
    cfg.seed = 3;
    cfg.n_particles = NP;
    cfg.init = VG_DSMC_INIT_PARTICLES;
    cfg.init_np = NP;
    cfg.init_x = px;
    cfg.init_y = py;
    cfg.init_vx = pvx;
    cfg.init_vy = pvy;
    cfg.init_lx = 4.0;
    cfg.init_ly = 2.0;
    vg_dsmc *sim = NULL;
    vg_test_int(vg_dsmc_new(&cfg, &sim), VG_OK, "particle start accepted");
    if (!sim) return;
    vg_test(vg_dsmc_config_get(sim)->init_x == NULL, "the simulation keeps no particle pointer");
    vg_test(vg_dsmc_kinetic_energy(sim) == e0,
            "equal counts: the kinetic energy is the given one exactly (%.17g)", e0);
    /* Particles are sorted by cell: match each by its velocity (all distinct here). */
    const double *x, *y, *vx, *vy;
    vg_dsmc_particles(sim, &x, &y, &vx, &vy);
    size_t matched = 0;
    for (size_t i = 0; i < NP; ++i)
        for (size_t j = 0; j < NP; ++j)
            if (vx[i] == pvx[j] && vy[i] == pvy[j] && x[i] == px[j] * (6.0 / 4.0) &&
                y[i] == py[j] * (9.0 / 2.0)) {
                matched++;
                break;
            }
    vg_test_int((long long)matched, NP, "equal counts: each particle is a given one, scaled");
    vg_test_int(vg_dsmc_check(sim), VG_OK, "invariants hold");
    vg_dsmc_free(sim);
    /* 20000 particles drawn from the 500: kinetic energy per particle as the source's. */
    cfg.n_particles = 20000;
    vg_test_int(vg_dsmc_new(&cfg, &sim), VG_OK, "resampled particle start accepted");
    if (!sim) return;
    vg_dsmc_particles(sim, &x, &y, &vx, &vy);
    double m2 = 0.0, k = vg_dsmc_kinetic_energy(sim) / 20000.0, kb = e0 / NP;
    size_t from = 0;
    for (size_t j = 0; j < NP; ++j)
        m2 += pow(0.5 * (pvx[j] * pvx[j] + pvy[j] * pvy[j]) - kb, 2);
    for (size_t i = 0; i < 20000; ++i)
        for (size_t j = 0; j < NP; ++j)
            if (vx[i] == pvx[j] && vy[i] == pvy[j]) {
                from++;
                break;
            }
    vg_test_int((long long)from, 20000, "resampled: every velocity is one of the given ones");
    const double sigma = sqrt(m2 / NP / 20000.0);
    vg_test(fabs(k - kb) < 5.0 * sigma,
            "resampled: kinetic energy per particle %.5f as the source's %.5f within 5 sigma "
            "(%.2g)",
            k, kb, sigma);
    vg_dsmc_free(sim);
    px[7] = 4.5;
    vg_test_int(vg_dsmc_new(&cfg, &sim), VG_EINVAL, "a particle outside its box is refused");
    px[7] = 1.0;
    pvy[3] = NAN;
    vg_test_int(vg_dsmc_new(&cfg, &sim), VG_EINVAL, "a non-finite velocity is refused");
    pvy[3] = 0.0;
    cfg.init_lx = 0.0;
    vg_test_int(vg_dsmc_new(&cfg, &sim), VG_EINVAL, "a box of length 0 is refused");
}

int main(void)
{
    gsl_set_error_handler_off();
    test_init_particles();
    test_validation();
    test_resolved();
    test_init_refstate();
    test_init_fields();
    test_elastic_conservation();
    test_ledger(VG_WALL_SAWTOOTH);
    test_ledger(VG_WALL_THERMAL);
    test_threads(VG_WALL_SAWTOOTH);
    test_threads(VG_WALL_THERMAL);
    test_threads(VG_WALL_PERIODIC);
    test_auto_threads();
    test_profile();
    return vg_test_summary("test_dsmc");
}
