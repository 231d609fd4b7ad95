/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Benchmark: CPU time of the full marginal curve, 200 points x 2 walls x {WKB, exact} (and
 * Chebyshev). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <gsl/gsl_errno.h>

#include "vibrogas/stability.h"

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* CPU seconds of one pass over the curve (n points in [0.2, 3], both walls) for the methods. */
static double pass(size_t n, const vg_stability_method *m, size_t nm)
{
    clock_t t0 = clock();
    for (size_t j = 0; j < nm; ++j)
        for (int w = 0; w < 2; ++w)
            for (size_t i = 0; i < n; ++i) {
                vg_stability_point p;
                double xs = 0.2 + 2.8 * (double)i / (double)(n - 1);
                if (vg_stability_point_eval((vg_stability_wall)w, m[j], xs, &p) != VG_OK) {
                    fprintf(stderr, "bench_stability: %s\n", vg_errmsg());
                    exit(1);
                }
            }
    return (double)(clock() - t0) / CLOCKS_PER_SEC;
}

static void report(const char *name, size_t n, int runs, const vg_stability_method *m, size_t nm)
{
    double t[32];
    for (int r = 0; r < runs; ++r)
        t[r] = pass(n, m, nm);
    qsort(t, (size_t)runs, sizeof t[0], cmp);
    printf("%s: %.4f s (N=%zu points x 2 walls x %zu methods, median of %d runs, min %.4f, "
           "max %.4f, CPU time, commit %s)\n",
           name, t[runs / 2], n, nm, runs, t[0], t[runs - 1], vg_githash());
}

int main(int argc, char **argv)
{
    gsl_set_error_handler_off();
    size_t n = 200;
    int runs = 7;
    for (int i = 1; i < argc; ++i) {
        if (!strcmp(argv[i], "--points") && i + 1 < argc)
            n = (size_t)strtoul(argv[++i], NULL, 10);
        else if (!strcmp(argv[i], "--runs") && i + 1 < argc)
            runs = atoi(argv[++i]);
        else {
            fprintf(stderr, "usage: bench_stability [--points N] [--runs R]\n");
            return 2;
        }
    }
    if (n < 2 || runs < 1 || runs > 31) {
        fprintf(stderr, "bench_stability: need N >= 2 and 1 <= R <= 31\n");
        return 2;
    }
    const vg_stability_method both[2] = {VG_STABILITY_WKB, VG_STABILITY_EXACT};
    const vg_stability_method wkb[1] = {VG_STABILITY_WKB}, ex[1] = {VG_STABILITY_EXACT},
                              ch[1] = {VG_STABILITY_CHEBYSHEV};
    report("stability_full_curve_wkb_exact", n, runs, both, 2);
    report("stability_curve_wkb", n, runs, wkb, 1);
    report("stability_curve_exact_shooting", n, runs, ex, 1);
    report("stability_curve_exact_chebyshev", n, runs < 3 ? runs : 3, ch, 1);
    return 0;
}
