/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Benchmark of the linearized hydrodynamics (vibrogas/linear.h), alpha = 0.95, L_x = 10
 * lambda_bar: one spectrum (4 modes with their flow, the resolution check included) at 64
 * points; a curve of 200 Delta values in [1, 5] at the default degree; one threshold. Medians
 * of R runs, CPU time of this process (set OPENBLAS_NUM_THREADS=1 for one core: OpenBLAS
 * threads add CPU time without speeding up matrices this small).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <gsl/gsl_errno.h>

#include "vibrogas/linear.h"

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double cpu(void)
{
    return (double)clock() / CLOCKS_PER_SEC;
}

static void die(void)
{
    fprintf(stderr, "bench_linear: %s\n", vg_errmsg());
    exit(1);
}

static vg_linear *mk(size_t points)
{
    double xs = 10.0 * sqrt(vg_transport_a(0.95, VG_SONINE_FULL));
    vg_linear_params p = {0.95,  VG_SONINE_FULL, xs, VG_STABILITY_VIBRATING, VG_LINEAR_POWER_P,
                          points};
    vg_linear *w;
    if (vg_linear_new(&p, &w) != VG_OK) die();
    return w;
}

/* kind 0: one spectrum at 64 points; 1: 200 Delta values at the default degree; 2: threshold */
static double one(int kind)
{
    vg_linear *w = mk(kind == 0 ? 64 : 0);
    vg_linear_mode m[4];
    size_t n;
    double t0 = cpu();
    if (kind == 0) {
        if (vg_linear_spectrum(w, 2.5, 1, 4, m, &n) != VG_OK) die();
    } else if (kind == 1) {
        for (int i = 0; i < 200; ++i)
            if (vg_linear_spectrum(w, 1.0 + 4.0 * i / 199.0, 1, 4, m, &n) != VG_OK) die();
    } else {
        double d;
        if (vg_linear_threshold(w, 1, &d, NULL, NULL) != VG_OK) die();
    }
    double t = cpu() - t0;
    vg_linear_free(w);
    return t;
}

int main(int argc, char **argv)
{
    gsl_set_error_handler_off();
    int runs = 7;
    if (argc == 3 && !strcmp(argv[1], "--runs")) runs = atoi(argv[2]);
    if (argc != 1 && argc != 3) {
        fprintf(stderr, "usage: bench_linear [--runs R]\n");
        return 2;
    }
    if (runs < 1 || runs > 31) {
        fprintf(stderr, "bench_linear: need 1 <= R <= 31\n");
        return 2;
    }
    static const char *names[] = {"linear_spectrum_64_points", "linear_curve_200_delta",
                                  "linear_threshold"};
    static const char *targets[] = {"target < 0.050 s", "target < 2 s", "no target"};
    vg_linear *w = mk(0);
    size_t dflt = vg_linear_nodes(w) - 1;
    vg_linear_free(w);
    for (int k = 0; k < 3; ++k) {
        double t[31];
        for (int r = 0; r < runs; ++r)
            t[r] = one(k);
        qsort(t, (size_t)runs, sizeof t[0], cmp);
        printf("%s: %.4f s (median of %d, min %.4f, max %.4f, CPU time, %zu points, %s, "
               "commit %s)\n",
               names[k], t[runs / 2], runs, t[0], t[runs - 1], k == 0 ? (size_t)64 : dflt,
               targets[k], vg_githash());
    }
    return 0;
}
