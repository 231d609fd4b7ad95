/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * DSMC throughput: particle-steps and collisions per second of a full collisional step in
 * an elastic periodic hard-disk box (cells of lambda/3, about PPC particles per cell,
 * dt = 0.25 mean free time, so about 0.125 collisions per particle per step).
 * Prints CSV: particles,threads,steps,particle_steps_per_s,collisions_per_s (median of
 * --repeat timed segments of --steps steps, after --warmup steps).
 *
 * --independent free|barrier: the ceiling of a T-thread run instead. T boxes of N/T
 * particles, one per thread (each run by one engine thread), in one OpenMP region; with
 * `barrier` the threads meet after every step, as the engine's ranges do, with `free`
 * they do not. The rate is that of all boxes together: with `free` the sum of each box's
 * own rate (what T threads would give at N if splitting the box cost nothing, on cores of
 * any speed), with `barrier` all particles over the common time (the slowest box sets the
 * pace, so compare it with T times the slowest `free` box: the cost of the meeting).
 *
 * --profile FILE: also writes the phase times of every timed step (vg_dsmc_profile) as CSV,
 * box,step,range,thread,particles,emigrants,collide_start,collide_end,sort_start,sort_end,
 * times in microseconds from the first recorded start (one clock for all boxes and
 * threads); box is 0 without --independent. bench/sets/dsmc_profile.sh summarises it.
 */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include <gsl/gsl_errno.h>
#include <gsl/gsl_sort.h>
#include <gsl/gsl_statistics_double.h>

#include "vibrogas/dsmc.h"

static int use_cpu = 0, use_thread = 0, plain_steps = 0;

/* Phase-time records of up to 256 boxes (--profile), written by write_profile. */
typedef struct profile {
    const char *path;
    vg_dsmc_phase_times *buf[256];
    size_t cap;
} profile;

/* Records for @p steps x @p repeat steps of @p ranges ranges; 0 if that overflows. */
static size_t profile_cap(long steps, long repeat, int ranges)
{
    const size_t a = (size_t)steps, b = (size_t)repeat, c = (size_t)ranges;
    if (a > SIZE_MAX / b || a * b > SIZE_MAX / c) return 0;
    return a * b * c;
}

/* Starts recording the phase times of @p sim as box @p box (no-op without --profile). */
static int profile_start(profile *pf, int box, vg_dsmc *sim)
{
    if (!pf->path) return 1;
    if (pf->cap == 0 || pf->cap > SIZE_MAX / sizeof(vg_dsmc_phase_times)) return 0;
    if (!pf->buf[box]) pf->buf[box] = aligned_alloc(64, pf->cap * sizeof(vg_dsmc_phase_times));
    return pf->buf[box] && vg_dsmc_profile(sim, pf->buf[box], pf->cap) == VG_OK;
}

/* Writes the records of boxes 0 .. nbox - 1 (counts in @p count) to pf->path, through a
 * temporary file renamed at the end; returns 0 and prints a one-line error on failure. */
static int write_profile(profile *pf, int nbox, const size_t *count)
{
    if (!pf->path) return 1;
    double t0 = INFINITY;
    for (int b = 0; b < nbox; ++b)
        for (size_t r = 0; r < count[b]; ++r)
            t0 = fmin(t0, pf->buf[b][r].collide_start);
    char tmp[4096];
    if (snprintf(tmp, sizeof tmp, "%s.tmp", pf->path) >= (int)sizeof tmp) {
        fprintf(stderr, "bench_dsmc: --profile path too long\n");
        return 0;
    }
    FILE *f = fopen(tmp, "w");
    if (!f) {
        fprintf(stderr, "bench_dsmc: cannot write %s\n", tmp);
        return 0;
    }
    fprintf(f, "box,step,range,thread,particles,emigrants,collide_start,collide_end,sort_start,"
               "sort_end\n");
    for (int b = 0; b < nbox; ++b)
        for (size_t r = 0; r < count[b]; ++r) {
            const vg_dsmc_phase_times *p = pf->buf[b] + r;
            fprintf(f, "%d,%llu,%u,%u,%llu,%llu,%.3f,%.3f,%.3f,%.3f\n", b,
                    (unsigned long long)p->step, p->range, p->thread,
                    (unsigned long long)p->particles, (unsigned long long)p->emigrants,
                    1e6 * (p->collide_start - t0), 1e6 * (p->collide_end - t0),
                    1e6 * (p->sort_start - t0), 1e6 * (p->sort_end - t0));
        }
    int bad = ferror(f);
    bad |= fclose(f) != 0;
    if (bad || rename(tmp, pf->path) != 0) {
        fprintf(stderr, "bench_dsmc: cannot write %s\n", pf->path);
        remove(tmp);
        return 0;
    }
    return 1;
}

/* CPU time of every OpenMP thread of a team of @p nt (the pool the engine's parallel
 * regions reuse); t[k] for thread k. */
static void thread_times(int nt, double *t)
{
#ifdef _OPENMP
#pragma omp parallel num_threads(nt)
    {
        struct timespec ts;
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
        t[omp_get_thread_num()] = (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
    }
#else
    struct timespec ts;
    (void)nt;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    t[0] = (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
#endif
}

/* Wall time, or with --clock cpu the CPU time of the process divided by the thread count
 * (robust on a loaded machine; it counts OpenMP barrier spinning as busy). */
static double now(void)
{
    struct timespec ts;
    clock_gettime(use_cpu ? CLOCK_PROCESS_CPUTIME_ID : CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Square periodic box of n_c x n_c cells of side lambda_bar/3 holding about @p n particles. */
static vg_dsmc *make_box(double n, double ppc, int threads, uint64_t seed, vg_dsmc_config *cfg)
{
    double ncd = floor(sqrt(n / ppc) + 0.5);
    *cfg = vg_dsmc_config_default();
    cfg->alpha = 1.0;
    cfg->wall.kind = VG_WALL_PERIODIC;
    cfg->lx = cfg->ly = ncd / 3.0;
    cfg->cell_frac = (1.0 / 3.0) * (1.0 + 1e-12);
    cfg->dt_frac = 0.25;
    cfg->n_particles = (size_t)n;
    cfg->seed = seed;
    cfg->n_threads = threads;
    cfg->dt_follow = !plain_steps;
    vg_dsmc *sim = NULL;
    if (vg_dsmc_new(cfg, &sim) != VG_OK) {
        fprintf(stderr, "bench_dsmc: %s\n", vg_errmsg());
        return NULL;
    }
    return sim;
}

/* --independent: T boxes of N/T particles, one per thread; see the file comment. */
static int run_independent(double n_req, double ppc, long threads, long steps, long warmup,
                           long repeat, long chunk, int barrier, int header, profile *pf)
{
#ifndef _OPENMP
    (void)n_req, (void)ppc, (void)threads, (void)steps, (void)warmup, (void)repeat, (void)chunk,
        (void)barrier, (void)header, (void)pf;
    fprintf(stderr, "bench_dsmc: --independent needs a build with OpenMP\n");
    return 2;
#else
    vg_dsmc *sims[256] = {0};
    vg_dsmc_config cfg;
    size_t n_tot = 0;
    int ok = 1;
    for (long t = 0; t < threads && ok; ++t) {
        sims[t] = make_box(n_req / (double)threads, ppc, 1, 20260101 + (uint64_t)t, &cfg);
        ok = sims[t] != NULL;
        if (ok) n_tot += cfg.n_particles;
    }
    double ps[100], cs[100], mine[256];
    int prof_ok = 1;
    for (long r = 0; ok && r < repeat; ++r) {
        uint64_t c0 = 0, c1 = 0;
        for (long t = 0; t < threads; ++t)
            c0 += vg_dsmc_collisions(sims[t]);
        double t0 = 0.0;
#pragma omp parallel num_threads((int)threads)
        {
            vg_dsmc *sim = sims[omp_get_thread_num()];
            if (r == 0) {
                for (long k = 0; k < warmup; ++k)
                    vg_dsmc_step(sim);
                if (!profile_start(pf, omp_get_thread_num(), sim)) prof_ok = 0;
            }
#pragma omp barrier
#pragma omp master
            t0 = now();
#pragma omp barrier
            if (barrier) {
                for (long k = 0; k < steps; ++k) {
                    vg_dsmc_step(sim);
#pragma omp barrier
                }
            } else {
                for (long k = 0; k < steps; k += chunk)
                    vg_dsmc_advance(sim, (uint64_t)(steps - k < chunk ? steps - k : chunk));
            }
            /* Each thread's own time (free: the threads do not wait for each other). */
            mine[omp_get_thread_num()] = now() - t0;
        }
        double el = now() - t0, rate = 0.0;
        if (use_cpu) el /= (double)threads;
        for (long t = 0; t < threads; ++t) {
            c1 += vg_dsmc_collisions(sims[t]);
            rate += (double)vg_dsmc_n_particles(sims[t]) * (double)steps / mine[t];
        }
        /* free: the sum of the boxes' own rates (no thread waits for a slower one);
         * barrier: all particles over the common time. */
        ps[r] = barrier || use_cpu ? (double)n_tot * (double)steps / el : rate;
        if (getenv("VG_BENCH_VERBOSE") && !barrier)
            for (long t = 0; t < threads; ++t)
                fprintf(stderr, "box %ld: %.4g particle-steps/s\n", t,
                        (double)vg_dsmc_n_particles(sims[t]) * (double)steps / mine[t]);
        cs[r] = (double)(c1 - c0) / el;
    }
    size_t count[256] = {0};
    for (long t = 0; t < threads; ++t)
        if (sims[t]) count[t] = vg_dsmc_profile_count(sims[t]);
    if (ok && !prof_ok) {
        fprintf(stderr, "bench_dsmc: no memory for the --profile records\n");
        ok = 0;
    }
    if (ok && !write_profile(pf, (int)threads, count)) ok = 0;
    for (long t = 0; t < threads; ++t) {
        free(pf->buf[t]);
        if (sims[t] && vg_dsmc_check(sims[t]) != VG_OK) {
            fprintf(stderr, "bench_dsmc: invariant check failed: %s\n", vg_errmsg());
            ok = 0;
        }
        vg_dsmc_free(sims[t]);
    }
    if (!ok) return 1;
    gsl_sort(ps, 1, (size_t)repeat);
    gsl_sort(cs, 1, (size_t)repeat);
    if (header) printf("particles,threads,steps,particle_steps_per_s,collisions_per_s\n");
    printf("%zu,%ld,%ld,%.4g,%.4g\n", n_tot, threads, steps,
           gsl_stats_median_from_sorted_data(ps, 1, (size_t)repeat),
           gsl_stats_median_from_sorted_data(cs, 1, (size_t)repeat));
    return 0;
#endif
}

static void usage(void)
{
    fprintf(stderr,
            "usage: bench_dsmc [--particles N] [--ppc P] [--steps S] [--threads T]\n"
            "                  [--warmup W] [--repeat R] [--clock wall|cpu|thread] [--chunk K]\n"
            "                  [--independent free|barrier] [--profile FILE] [--header]\n"
            "                  [--no-dt-follow]\n"
            "--chunk K: steps per vg_dsmc_advance call (default 4: the interval at which\n"
            "`vibrogas dsmc` samples at dt = 0.25 mean free time; 1 = vg_dsmc_step).\n"
            "--clock thread: the largest CPU time of any thread (run with\n"
            "OMP_WAIT_POLICY=passive so that waiting threads sleep): the work on the\n"
            "critical path, excluding time lost to descheduling on a loaded machine.\n"
            "--independent free|barrier: T boxes of N/T particles, one per thread, meeting\n"
            "after every step (barrier) or not (free, --chunk steps per call): the\n"
            "ceiling of a T-thread run.\n"
            "--profile FILE: phase times of every timed step as CSV (microseconds;\n"
            "bench/sets/dsmc_profile.sh summarises them).\n"
            "--no-dt-follow: plain steps instead of the default sub-steps that follow the\n"
            "state (in this homogeneous box both take plain steps; the option measures the\n"
            "bookkeeping of the default).\n");
}

int main(int argc, char **argv)
{
    gsl_set_error_handler_off();
    double n_req = 1e5, ppc = 20.0;
    long steps = 100, warmup = 10, repeat = 3, threads = 1, chunk = 4;
    int header = 0, independent = -1;
    profile pf = {0};
    static struct option lo[] = {{"particles", required_argument, 0, 'n'},
                                 {"ppc", required_argument, 0, 'p'},
                                 {"steps", required_argument, 0, 's'},
                                 {"threads", required_argument, 0, 't'},
                                 {"warmup", required_argument, 0, 'w'},
                                 {"repeat", required_argument, 0, 'r'},
                                 {"header", no_argument, 0, 'H'},
                                 {"clock", required_argument, 0, 'c'},
                                 {"chunk", required_argument, 0, 'k'},
                                 {"independent", required_argument, 0, 'i'},
                                 {"profile", required_argument, 0, 'P'},
                                 {"no-dt-follow", no_argument, 0, 'F'},
                                 {"help", no_argument, 0, 'h'},
                                 {0, 0, 0, 0}};
    int c;
    while ((c = getopt_long(argc, argv, "", lo, NULL)) != -1) {
        switch (c) {
        case 'n':
            n_req = atof(optarg);
            break;
        case 'p':
            ppc = atof(optarg);
            break;
        case 's':
            steps = atol(optarg);
            break;
        case 't':
            threads = atol(optarg);
            break;
        case 'w':
            warmup = atol(optarg);
            break;
        case 'r':
            repeat = atol(optarg);
            break;
        case 'H':
            header = 1;
            break;
        case 'c':
            if (strcmp(optarg, "cpu") && strcmp(optarg, "wall") && strcmp(optarg, "thread")) {
                usage();
                return 2;
            }
            use_cpu = !strcmp(optarg, "cpu");
            use_thread = !strcmp(optarg, "thread");
            break;
        case 'k':
            chunk = atol(optarg);
            break;
        case 'i':
            if (strcmp(optarg, "free") && strcmp(optarg, "barrier")) {
                usage();
                return 2;
            }
            independent = !strcmp(optarg, "barrier");
            break;
        case 'P':
            pf.path = optarg;
            break;
        case 'F':
            plain_steps = 1;
            break;
        default:
            usage();
            return c == 'h' ? 0 : 2;
        }
    }
    if (!(n_req >= 100 && ppc >= 1 && steps > 0 && threads > 0 && threads <= 256 && repeat > 0 &&
          repeat <= 99 && warmup >= 0 && chunk > 0)) {
        usage();
        return 2;
    }
    if (independent >= 0) {
        if (use_thread || n_req / (double)threads < 100) {
            usage();
            return 2;
        }
        pf.cap = profile_cap(steps, repeat, 1);
        return run_independent(n_req, ppc, threads, steps, warmup, repeat, chunk, independent,
                               header, &pf);
    }
    vg_dsmc_config cfg;
    vg_dsmc *sim = make_box(n_req, ppc, (int)threads, 20260101, &cfg);
    if (!sim) return 1;
    for (long k = 0; k < warmup; ++k)
        vg_dsmc_step(sim);
    pf.cap = profile_cap(steps, repeat, vg_dsmc_info_get(sim).n_threads);
    if (!profile_start(&pf, 0, sim)) {
        fprintf(stderr, "bench_dsmc: no memory for the --profile records\n");
        vg_dsmc_free(sim);
        return 1;
    }
    double ps[100], cs[100];
    for (long r = 0; r < repeat; ++r) {
        uint64_t c0 = vg_dsmc_collisions(sim);
        double tt0[256], tt1[256];
        if (use_thread) thread_times((int)threads, tt0);
        double t0 = now();
        for (long k = 0; k < steps; k += chunk)
            vg_dsmc_advance(sim, (uint64_t)(steps - k < chunk ? steps - k : chunk));
        double el = now() - t0;
        if (use_cpu) el /= (double)threads;
        if (use_thread) {
            thread_times((int)threads, tt1);
            el = 0.0;
            for (long q = 0; q < threads; ++q)
                el = fmax(el, tt1[q] - tt0[q]);
        }
        ps[r] = (double)cfg.n_particles * (double)steps / el;
        cs[r] = (double)(vg_dsmc_collisions(sim) - c0) / el;
    }
    if (vg_dsmc_check(sim) != VG_OK) {
        fprintf(stderr, "bench_dsmc: invariant check failed: %s\n", vg_errmsg());
        return 1;
    }
    const size_t count = vg_dsmc_profile_count(sim);
    const int prof_ok = write_profile(&pf, 1, &count);
    free(pf.buf[0]);
    if (!prof_ok) {
        vg_dsmc_free(sim);
        return 1;
    }
    if (getenv("VG_BENCH_VERBOSE"))
        fprintf(stderr, "acceptance %.4f, collisions per particle-step %.4f\n",
                (double)vg_dsmc_collisions(sim) / (double)vg_dsmc_candidates(sim),
                (double)vg_dsmc_collisions(sim) /
                    ((double)cfg.n_particles * (double)vg_dsmc_steps(sim)));
    gsl_sort(ps, 1, (size_t)repeat);
    gsl_sort(cs, 1, (size_t)repeat);
    if (header) printf("particles,threads,steps,particle_steps_per_s,collisions_per_s\n");
    printf("%zu,%ld,%ld,%.4g,%.4g\n", cfg.n_particles, threads, steps,
           gsl_stats_median_from_sorted_data(ps, 1, (size_t)repeat),
           gsl_stats_median_from_sorted_data(cs, 1, (size_t)repeat));
    vg_dsmc_free(sim);
    return 0;
}
