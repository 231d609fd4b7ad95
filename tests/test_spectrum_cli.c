/* SPDX-License-Identifier: GPL-3.0-or-later */
/* vibrogas spectrum: CSV layout, threshold rows against the marginal solver, eigenfunction
 * file, usage errors and an unwritable output. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vg_test.h"

static int run(const char *args, char *out, size_t cap)
{
    char cmd[2048];
    snprintf(cmd, sizeof cmd, "'%s' spectrum %s 2>&1", VG_CLI, args);
    return vg_test_run(cmd, out, cap);
}

static int count_lines(const char *s)
{
    int n = 0;
    for (; *s; ++s)
        n += *s == '\n';
    return n;
}

int main(void)
{
    gsl_set_error_handler_off();
    static char out[1 << 20];
    vg_test_int(run("--help", out, sizeof out), 0, "--help exits 0");
    vg_test(strstr(out, "usage: vibrogas spectrum") != NULL, "help has usage");

    /* alpha 0.95, L_x = 10 lambda_bar: s(2.0) = -0.025890 (docs/stability.md check values) */
    vg_test_int(run("--lx 10 --delta 2 --modes 3", out, sizeof out), 0, "one Delta exits 0");
    const char *hdr = "xi_star,delta,q,rank,re_s,im_s,max_u_over_n,kind\n";
    vg_test(!strncmp(out, hdr, strlen(hdr)), "CSV header");
    double xs, d, re, im, fl;
    int q, r;
    char kind[16] = "";
    int n = sscanf(out + strlen(hdr), "%lf,%lf,%d,%d,%lf,%lf,%lf,%15s", &xs, &d, &q, &r, &re, &im,
                   &fl, kind);
    vg_test_int(n, 8, "eight fields");
    vg_test_rel(xs, 1.0221200683, 1e-9, "xi_star = sqrt(a) L_x");
    vg_test_abs(re, -0.025890, 5e-7, "leading rate");
    vg_test(q == 1 && r == 1 && im == 0.0 && !strcmp(kind, "mode"), "q, rank, real mode");
    vg_test_int(count_lines(out), 4, "header + 3 rows");

    /* --threshold: delta_lin equals the delta_exact column (exact marginal, q Delta_c) */
    vg_test_int(run("--xi 1.3 --wall thermal --threshold --q 1:2", out, sizeof out), 0,
                "threshold exits 0");
    const char *th = "xi_star,q,delta_lin,ds_ddelta,im_s,max_u_over_n,delta_exact\n";
    vg_test(!strncmp(out, th, strlen(th)), "threshold header");
    const char *p = out + strlen(th);
    for (int k = 1; k <= 2; ++k) {
        double dl, sl, de;
        n = sscanf(p, "%lf,%d,%lf,%lf,%lf,%lf,%lf", &xs, &q, &dl, &sl, &im, &fl, &de);
        vg_test(n == 7 && q == k, "threshold row %d", k);
        vg_test_rel(dl, de, 1e-8, "q = %d: delta_lin = delta_exact", k);
        vg_test(fl < 1e-6, "q = %d: no flow at the crossing", k);
        p = strchr(p, '\n');
        if (!p) break;
        ++p;
    }
    vg_test_int(run("--xi 0.5 --wall thermal --threshold", out, sizeof out), 0, "no crossing");
    vg_test(strstr(out, "\n0.5,1,,,,,\n") != NULL, "no crossing: empty fields");

    /* eigenfunctions: one block of nodes per mode, written atomically to -o and the file */
    const char *dir = vg_test_tmpdir("spectrum_cli");
    char args[2048], f1[900], f2[900];
    snprintf(f1, sizeof f1, "%s/s.csv", dir);
    snprintf(f2, sizeof f2, "%s/e.csv", dir);
    snprintf(args, sizeof args,
             "--lx 10 --delta-range 2:3:2 --modes 2 --points 40 -o '%s' "
             "--eigenfunctions '%s'",
             f1, f2);
    vg_test_int(run(args, out, sizeof out), 0, "eigenfunctions exit 0");
    char *s1 = vg_test_slurp(f1, NULL), *s2 = vg_test_slurp(f2, NULL);
    vg_test(s1 && count_lines(s1) == 5, "spectrum file: header + 4 rows");
    vg_test(s2 && count_lines(s2) == 1 + 2 * 2 * 41, "eigenfunction file: 2 x 2 x 41 nodes");
    if (s2) vg_test(!strncmp(s2, "delta,q,rank,re_s,im_s,x,xi,dn_re", 33), "eigenfunction header");
    free(s1);
    free(s2);

    /* usage errors: exit 2, one line */
    static const char *bad[] = {"--xi 1 --lx 10 --delta 1",
                                "--xi 1",
                                "--xi 1 --delta 0",
                                "--xi 1 --delta 1 --q 3:2",
                                "--xi 1 --delta 1 --points 8",
                                "--xi 1 --threshold --delta 1",
                                "--lx 100 --delta 1",
                                "--alpha 1 --xi 1 --delta 1"};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
        vg_test_int(run(bad[i], out, sizeof out), 2, "'%s' exits 2", bad[i]);
        vg_test(count_lines(out) == 1 && !strncmp(out, "vibrogas: error: ", 17),
                "'%s': one error line", bad[i]);
    }
    snprintf(args, sizeof args, "--xi 1 --delta 1 -o '%s/no/such/dir/s.csv'", dir);
    vg_test_int(run(args, out, sizeof out), 1, "unwritable output exits 1");
    return vg_test_summary("test_spectrum_cli");
}
