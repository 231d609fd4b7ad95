/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * How much of each processor a program actually gets: one thread pinned to each listed CPU
 * reads CLOCK_MONOTONIC in a tight loop for a while; a gap between two reads longer than the
 * threshold is time the processor spent elsewhere (an interrupt, the kernel, the hypervisor).
 * One CSV row per CPU: the number of such gaps, the fraction of the time they took, the part of
 * it during which no other listed CPU was away too ("alone": what a barrier between threads
 * on these CPUs pays, since an interruption on every CPU at once delays nobody relative to
 * anybody), their median, 99th percentile and longest length, and the median time from one
 * gap to the next (the period of a timer interrupt). docs/validation-dsmc.md reads it.
 */
#define _GNU_SOURCE
#include <errno.h>
#include <getopt.h>
#include <pthread.h>
#include <sched.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define MAX_CPUS 64
#define MAX_GAPS (1u << 20)

typedef struct {
    int cpu;
    double seconds, threshold;
    pthread_barrier_t *start;
    double *beg, *end; /* the gaps, in time order */
    size_t n;          /* gaps recorded */
    size_t dropped;    /* gaps past MAX_GAPS (counted in lost, not listed) */
    double lost;       /* seconds in gaps */
    int pinned;        /* 0: the CPU could not be taken */
} probe;

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void *run_probe(void *arg)
{
    probe *p = arg;
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(p->cpu, &set);
    p->pinned = pthread_setaffinity_np(pthread_self(), sizeof set, &set) == 0;
    pthread_barrier_wait(p->start);
    if (!p->pinned) return NULL;
    double last = now();
    const double stop = last + p->seconds;
    while (last < stop) {
        const double t = now();
        if (t - last > p->threshold) {
            if (p->n < MAX_GAPS) {
                p->beg[p->n] = last;
                p->end[p->n] = t;
                ++p->n;
            } else {
                ++p->dropped;
            }
            p->lost += t - last;
        }
        last = t;
    }
    return NULL;
}

static int cmp_double(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The q-quantile (0..1) of the sorted v[0..n), n > 0. */
static double quantile(const double *v, size_t n, double q)
{
    size_t k = (size_t)(q * (double)(n - 1) + 0.5);
    return v[k < n ? k : n - 1];
}

/* Parses a number in (0, max] for option --@p name; 0 (and a one-line error) if it is not. */
static int parse_positive(const char *arg, double max, const char *name, const char *unit,
                          double *out)
{
    char *e;
    *out = strtod(arg, &e);
    if (e == arg || *e || !(*out > 0.0 && *out <= max)) {
        fprintf(stderr, "bench_hiccups: --%s must be in (0, %g]%s, got '%s'\n", name, max, unit,
                arg);
        return 0;
    }
    return 1;
}

/* Seconds of probe i's gaps during which no other probe had one (the part of each gap not
 * covered by the union of the others' gaps); -1 if out of memory. */
static double alone_time(const probe *pr, int np, int i)
{
    double alone = 0.0;
    size_t *at = calloc((size_t)np, sizeof *at), *k = calloc((size_t)np, sizeof *k);
    if (!at || !k) {
        free(at);
        free(k);
        return -1.0;
    }
    for (size_t g = 0; g < pr[i].n; ++g) {
        const double b = pr[i].beg[g], e = pr[i].end[g];
        /* at[j]: the first gap of j that ends after b (gaps are in time order) */
        for (int j = 0; j < np; ++j) {
            while (j != i && at[j] < pr[j].n && pr[j].end[at[j]] <= b)
                ++at[j];
            k[j] = at[j];
        }
        /* Sweep the others' gaps that start before e in start order, measuring their union
         * within [b, e): cover is the end of the part measured so far. */
        double shared = 0.0, cover = b;
        for (;;) {
            int jmin = -1;
            for (int j = 0; j < np; ++j) {
                if (j == i || k[j] >= pr[j].n || pr[j].beg[k[j]] >= e) continue;
                if (jmin < 0 || pr[j].beg[k[j]] < pr[jmin].beg[k[jmin]]) jmin = j;
            }
            if (jmin < 0) break;
            double ob = pr[jmin].beg[k[jmin]], oe = pr[jmin].end[k[jmin]];
            ++k[jmin];
            if (ob < cover) ob = cover;
            if (oe > e) oe = e;
            if (oe > ob) {
                shared += oe - ob;
                cover = oe;
            }
        }
        alone += (e - b) - shared;
    }
    free(at);
    free(k);
    return alone;
}

static int parse_cpus(const char *s, int *cpu, int *n)
{
    *n = 0;
    const char *p = s;
    while (*p) {
        char *q;
        errno = 0;
        long v = strtol(p, &q, 10);
        if (q == p || errno || v < 0 || v >= CPU_SETSIZE || *n >= MAX_CPUS) return 0;
        for (int j = 0; j < *n; ++j)
            if (cpu[j] == v) return 0;
        cpu[(*n)++] = (int)v;
        if (*q == ',')
            ++q;
        else if (*q)
            return 0;
        p = q;
    }
    return *n > 0;
}

static void usage(void)
{
    fprintf(stderr, "usage: bench_hiccups [--cpus LIST] [--seconds S] [--threshold US] [--header]\n"
                    "One spinning thread pinned to each CPU of LIST (default 0,1) for S seconds\n"
                    "(default 1); gaps of more than US microseconds (default 2) between two clock\n"
                    "reads are time the CPU spent elsewhere. One CSV row per CPU (times in us).\n");
}

int main(int argc, char **argv)
{
    int cpu[MAX_CPUS], ncpu = 0, header = 0;
    double seconds = 1.0, threshold_us = 2.0;
    parse_cpus("0,1", cpu, &ncpu);
    static const struct option lo[] = {{"cpus", 1, 0, 'c'},      {"seconds", 1, 0, 's'},
                                       {"threshold", 1, 0, 't'}, {"header", 0, 0, 'H'},
                                       {"help", 0, 0, 'h'},      {0, 0, 0, 0}};
    int o;
    while ((o = getopt_long(argc, argv, "", lo, NULL)) != -1) {
        switch (o) {
        case 'c':
            if (!parse_cpus(optarg, cpu, &ncpu)) {
                fprintf(stderr,
                        "bench_hiccups: --cpus: expected distinct CPU numbers separated "
                        "by commas, got '%s'\n",
                        optarg);
                return 2;
            }
            break;
        case 's':
            if (!parse_positive(optarg, 3600.0, "seconds", "", &seconds)) return 2;
            break;
        case 't':
            if (!parse_positive(optarg, 1e6, "threshold", " us", &threshold_us)) return 2;
            break;
        case 'H':
            header = 1;
            break;
        case 'h':
            usage();
            return 0;
        default:
            usage();
            return 2;
        }
    }
    if (optind < argc) {
        fprintf(stderr, "bench_hiccups: unexpected argument '%s'\n", argv[optind]);
        return 2;
    }

    probe pr[MAX_CPUS];
    pthread_t th[MAX_CPUS];
    pthread_barrier_t start;
    memset(pr, 0, sizeof pr);
    if (pthread_barrier_init(&start, NULL, (unsigned)ncpu) != 0) {
        fprintf(stderr, "bench_hiccups: cannot create a barrier\n");
        return 1;
    }
    int rc = 0, made = 0;
    for (int i = 0; i < ncpu; ++i) {
        pr[i].cpu = cpu[i];
        pr[i].seconds = seconds;
        pr[i].threshold = 1e-6 * threshold_us;
        pr[i].start = &start;
        pr[i].beg = malloc(MAX_GAPS * sizeof(double));
        pr[i].end = malloc(MAX_GAPS * sizeof(double));
        if (!pr[i].beg || !pr[i].end) {
            fprintf(stderr, "bench_hiccups: out of memory\n");
            return 1;
        }
    }
    for (int i = 0; i < ncpu; ++i) {
        if (pthread_create(&th[i], NULL, run_probe, &pr[i]) != 0) {
            fprintf(stderr, "bench_hiccups: cannot start a thread\n");
            return 1; /* the started ones wait at the barrier forever: exit ends them */
        }
        ++made;
    }
    for (int i = 0; i < made; ++i)
        pthread_join(th[i], NULL);
    pthread_barrier_destroy(&start);
    for (int i = 0; i < ncpu; ++i) {
        if (!pr[i].pinned) {
            fprintf(stderr, "bench_hiccups: cannot run on CPU %d\n", pr[i].cpu);
            rc = 1;
        }
    }
    if (rc) return rc;

    if (header)
        printf("cpu,seconds,gaps,lost_fraction,alone_fraction,median_us,p99_us,max_us,"
               "median_period_us\n");
    for (int i = 0; i < ncpu; ++i) {
        const probe *p = &pr[i];
        const double alone = ncpu > 1 ? alone_time(pr, ncpu, i) : p->lost;
        if (alone < 0.0) {
            fprintf(stderr, "bench_hiccups: out of memory\n");
            return 1;
        }
        double med = 0.0, p99 = 0.0, mx = 0.0, period = 0.0;
        if (p->n > 0) {
            double *len = malloc(p->n * sizeof *len);
            if (!len) {
                fprintf(stderr, "bench_hiccups: out of memory\n");
                return 1;
            }
            for (size_t g = 0; g < p->n; ++g)
                len[g] = p->end[g] - p->beg[g];
            qsort(len, p->n, sizeof *len, cmp_double);
            mx = quantile(len, p->n, 1.0);
            p99 = quantile(len, p->n, 0.99);
            med = quantile(len, p->n, 0.5);
            if (p->n > 1) {
                for (size_t g = 1; g < p->n; ++g)
                    len[g - 1] = p->beg[g] - p->beg[g - 1];
                qsort(len, p->n - 1, sizeof *len, cmp_double);
                period = quantile(len, p->n - 1, 0.5);
            }
            free(len);
        }
        printf("%d,%.3f,%zu,%.4f,%.4f,%.1f,%.1f,%.1f,%.1f\n", p->cpu, seconds, p->n + p->dropped,
               p->lost / seconds, alone / seconds, 1e6 * med, 1e6 * p99, 1e6 * mx, 1e6 * period);
    }
    for (int i = 0; i < ncpu; ++i) {
        free(pr[i].beg);
        free(pr[i].end);
    }
    return 0;
}
