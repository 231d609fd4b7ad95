/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Benchmark of the hydrostatic continuation (vibrogas/hydro.h): the nonuniform branch of the
 * paper's DSMC box (alpha = 0.95, L_x = 10 lambda_bar, vibrating wall) on an NX x NY grid,
 * followed for S states from its branch point (the uniform branch and the branch point
 * included in the time). Reports CPU and wall seconds, states per second and the largest
 * density reached. Target (docs/hydro.md): S = 100 on 100 x 300 in under a minute on one
 * core. Set OPENBLAS_NUM_THREADS=1: UMFPACK's BLAS calls are small.
 *
 *   bench_hydro [--grid NX:NY] [--states S] [--runs R]
 */
#define _DEFAULT_SOURCE 1
#include <malloc.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "vibrogas/hydro.h"

static double wall(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

int main(int argc, char **argv)
{
    size_t nx = 100, ny = 300, states = 100, runs = 1;
    for (int i = 1; i + 1 < argc; i += 2) {
        if (!strcmp(argv[i], "--grid") && sscanf(argv[i + 1], "%zu:%zu", &nx, &ny) == 2) continue;
        if (!strcmp(argv[i], "--states") && sscanf(argv[i + 1], "%zu", &states) == 1) continue;
        if (!strcmp(argv[i], "--runs") && sscanf(argv[i + 1], "%zu", &runs) == 1) continue;
        fprintf(stderr, "usage: bench_hydro [--grid NX:NY] [--states S] [--runs R]\n");
        return 2;
    }
    if (runs < 1 || runs > 99 || states < 2) return 2;
    /* As the tool's hydro commands do (src/cli/cmd_hydro.c): keep UMFPACK's large
     * per-factorisation blocks in the heap instead of fresh mmap'ed (page-faulted) memory each
     * time; VG_BENCH_MMAP=1 measures without. */
    if (!getenv("VG_BENCH_MMAP")) {
        mallopt(M_MMAP_MAX, 0);
        mallopt(M_TRIM_THRESHOLD, 1 << 30);
    }
    double cpu_s[99], wall_s[99], nmax = NAN, dlast = NAN;
    size_t done = 0;
    for (size_t r = 0; r < runs; ++r) {
        vg_hydro_params p = vg_hydro_params_default();
        p.xi_star = 10.0 * sqrt(vg_transport_a(0.95, VG_SONINE_FULL));
        p.nx = nx;
        p.ny = ny;
        p.stretch_x = 3.0;
        p.stretch_y = 2.0;
        double c0 = (double)clock() / CLOCKS_PER_SEC, w0 = wall();
        vg_hydro *h = NULL;
        vg_hydro_cont c = vg_hydro_cont_default(2.5, 10.0);
        c.points_1d = 5;
        c.max_points = states;
        c.max_n_over_nbar = 1e12;
        vg_hydro_summary sm;
        if (vg_hydro_new(&p, &h) != VG_OK || vg_hydro_bifurcation(h, &c, NULL, NULL, &sm)) {
            fprintf(stderr, "bench_hydro: %s\n", vg_errmsg());
            vg_hydro_free(h);
            return 1;
        }
        cpu_s[r] = (double)clock() / CLOCKS_PER_SEC - c0;
        wall_s[r] = wall() - w0;
        vg_hydro_obs o;
        vg_hydro_observe(h, &o);
        nmax = o.max_n_over_nbar;
        dlast = o.delta;
        done = sm.points;
        vg_hydro_free(h);
    }
    qsort(cpu_s, runs, sizeof *cpu_s, cmp);
    qsort(wall_s, runs, sizeof *wall_s, cmp);
    printf("bench_hydro: grid %zu x %zu, %zu nonuniform states (to Delta = %.4f, max n/n_bar "
           "%.3g)\n",
           nx, ny, done, dlast, nmax);
    printf("  median of %zu: cpu %.2f s, wall %.2f s, %.2f states/s (cpu)\n", runs, cpu_s[runs / 2],
           wall_s[runs / 2], (double)done / cpu_s[runs / 2]);
    return 0;
}
