/* SPDX-License-Identifier: GPL-3.0-or-later */
/* vibrogas marginal: CSV layout, "none" rows, output file, landmarks and usage errors. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vg_test.h"

static int run(const char *args, char *out, size_t cap)
{
    char cmd[2048];
    snprintf(cmd, sizeof cmd, "'%s' marginal %s 2>&1", VG_CLI, args);
    return vg_test_run(cmd, out, cap);
}

int main(void)
{
    gsl_set_error_handler_off();
    static char out[1 << 16];
    vg_test_int(run("--help", out, sizeof out), 0, "--help exits 0");
    vg_test(strstr(out, "usage: vibrogas marginal") != NULL, "help has usage");

    /* docs/stability.md: exact vibrating k_max(1.015) = 1.05245, Delta_c = 2.9409. */
    vg_test_int(run("--xi 1.015 --method exact", out, sizeof out), 0, "exact point exits 0");
    vg_test(!strncmp(out, "xi_x_star,k_c,xi_y_star,delta_c,case\n", 37), "CSV header");
    double xs, k, xy, d;
    char kase[16] = "";
    int n = sscanf(out + 37, "%lf,%lf,%lf,%lf,%15s", &xs, &k, &xy, &d, kase);
    vg_test_int(n, 5, "five fields");
    vg_test_abs(k, 1.05245, 5e-6, "k_c column");
    vg_test_abs(d, 2.9409, 5e-5, "delta_c column");
    vg_test_rel(xy, 3.14159265358979323846 / k, 1e-15, "xi_y* = pi / k_c");
    vg_test(!strcmp(kase, "exact"), "case column 'exact'");

    /* Below the thermal thresholds: empty numeric fields and case none. */
    vg_test_int(run("--xi 0.5 --wall thermal --method exact", out, sizeof out), 0, "none exits 0");
    vg_test(strstr(out, "\n0.5,,,,none\n") != NULL, "none row has empty fields");

    /* WKB range: cases b then c for the vibrating wall (junction 0.5547). */
    vg_test_int(run("--xi-range 0.5:0.6:3", out, sizeof out), 0, "range exits 0");
    vg_test(strstr(out, ",b\n") != NULL && strstr(out, ",c\n") != NULL, "range reports cases");
    int lines = 0;
    for (const char *p = out; *p; ++p)
        lines += *p == '\n';
    vg_test_int(lines, 4, "header + 3 rows");

    /* -o FILE writes the same CSV atomically. */
    const char *dir = vg_test_tmpdir("stability_cli");
    char args[1024], path[900];
    snprintf(path, sizeof path, "%s/curve.csv", dir);
    snprintf(args, sizeof args, "--xi-range 1.2:2:5 --wall thermal -o '%s'", path);
    vg_test_int(run(args, out, sizeof out), 0, "-o exits 0");
    FILE *fp = fopen(path, "r");
    vg_test(fp != NULL, "output file exists");
    if (fp) {
        char line[256];
        int rows = 0;
        while (fgets(line, sizeof line, fp))
            rows++;
        fclose(fp);
        vg_test_int(rows, 6, "file has header + 5 rows");
    }

    vg_test_int(run("--landmarks", out, sizeof out), 0, "landmarks exit 0");
    vg_test(!strncmp(out, "landmark,value,paper,description\n", 33), "landmarks header");
    const char *p = strstr(out, "wkb_bc_junction_xi,");
    vg_test(p && fabs(atof(p + 19) - 0.5547) < 1e-4, "junction landmark value");
    p = strstr(out, "exact_thermal_threshold_xi,");
    vg_test(p && fabs(atof(p + 27) - 1.199679) < 1e-6, "exact thermal threshold landmark");

    vg_test_int(run("--xi 0", out, sizeof out), 2, "xi = 0 is a usage error");
    vg_test(!strncmp(out, "vibrogas: error: --xi must be in (0, 20]", 40), "one-line error");
    vg_test_int(run("", out, sizeof out), 2, "no point given");
    vg_test_int(run("--xi 1 --xi-range 1:2:3", out, sizeof out), 2, "both given");
    vg_test_int(run("--xi 1 --method magic", out, sizeof out), 2, "bad method");
    vg_test_int(run("--landmarks --xi 1", out, sizeof out), 2, "landmarks with a point");
    return vg_test_summary("test_stability_cli");
}
