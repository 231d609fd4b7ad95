/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The transport and refstate commands: CSV layout, values against the check values of
 * docs/theory.md, atomic -o output, and one-line errors with exit status 2 for out-of-range input.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vg_test.h"
#include "vibrogas/refstate.h"
#include "vibrogas/transport.h"

static char out[1 << 18];

/* Runs the CLI with stdout captured (stderr to /dev/null unless merge). */
static int run(const char *args, int merge)
{
    char cmd[2048];
    snprintf(cmd, sizeof cmd, "'%s' %s %s", VG_CLI, args, merge ? "2>&1" : "2>/dev/null");
    return vg_test_run(cmd, out, sizeof out);
}

static size_t count_lines(const char *s)
{
    size_t n = 0;
    for (; *s; ++s)
        n += *s == '\n';
    return n;
}

/* Field @p col (0-based) of CSV line @p row (0 = header) of out, parsed as a double. */
static double field(size_t row, int col)
{
    const char *p = out;
    for (size_t r = 0; r < row && p; ++r) {
        p = strchr(p, '\n');
        if (p) ++p;
    }
    if (!p || !*p) return NAN;
    for (int c = 0; c < col && p; ++c) {
        p = strpbrk(p, ",\n");
        if (!p || *p == '\n') return NAN;
        ++p;
    }
    return p ? strtod(p, NULL) : NAN;
}

/* Exit status 2 and exactly one line starting "vibrogas: error: ". */
static void expect_usage_error(const char *args)
{
    int rc = run(args, 1);
    vg_test_int(rc, 2, "'%s' exits 2", args);
    vg_test(strncmp(out, "vibrogas: error: ", 17) == 0 && count_lines(out) == 1,
            "'%s' gives one error line (%s)", args, out);
}

int main(void)
{
    gsl_set_error_handler_off();

    /* transport: one alpha; values against the docs/theory.md table (6 decimals). */
    vg_test_int(run("transport --alpha 0.95", 0), 0, "transport --alpha 0.95 exits 0");
    vg_test(strncmp(out, "alpha,kappa_star,mu_star,zeta_star,a2,a,e\n", 42) == 0,
            "transport header");
    vg_test_int((long long)count_lines(out), 2, "header + one row");
    vg_test_abs(field(1, 1), 0.999869, 5e-7, "kappa*(0.95) = 0.999869");
    vg_test_abs(field(1, 2), 0.086844, 5e-7, "mu*(0.95) = 0.086844");
    vg_test_abs(field(1, 3), 0.048580, 5e-7, "zeta*(0.95) = 0.048580");
    vg_test_abs(field(1, 4), -0.018611, 5e-7, "a2(0.95) = -0.018611");
    vg_test_abs(field(1, 5), 1.044729e-2, 5e-9, "a(0.95) = 1.044729e-2");
    vg_test_abs(field(1, 6), 1.67875, 5e-6, "e(0.95) = 1.67875");
    /* A range: 11 points from 0.5 to 1, a2 = 0 variant; last row is the elastic limit. */
    vg_test_int(run("transport --alpha 0.5:1:11 --sonine maxwell", 0), 0, "range exits 0");
    vg_test_int((long long)count_lines(out), 12, "range: header + 11 rows");
    vg_test_abs(field(1, 0), 0.5, 0.0, "first alpha 0.5");
    vg_test_abs(field(2, 0), 0.55, 1e-15, "second alpha 0.55");
    vg_test_abs(field(1, 2), 1.108225, 5e-7, "mu*_M(0.5) = 1.108225 (table 1.6, a2 = 0)");
    vg_test_abs(field(1, 4), 0.0, 0.0, "a2 column is 0 with --sonine maxwell");
    vg_test_abs(field(11, 0), 1.0, 0.0, "last alpha 1");
    vg_test(isinf(field(11, 6)) && strstr(out, ",inf\n") != NULL, "e(1) printed as inf");
    vg_test_abs(field(11, 1), 1.0, 1e-15, "kappa*(1) = 1");
    /* -o writes the same bytes atomically. */
    {
        static char stdout_copy[sizeof out], args[3 * 4200], path[4200];
        run("transport --alpha 0.7:0.9:3", 0);
        memcpy(stdout_copy, out, sizeof out);
        const char *dir = vg_test_tmpdir("cli_theory");
        snprintf(path, sizeof path, "%s/t.csv", dir);
        snprintf(args, sizeof args, "transport --alpha 0.7:0.9:3 -o '%s'", path);
        vg_test_int(run(args, 1), 0, "transport -o FILE exits 0");
        vg_test_int((long long)strlen(out), 0, "nothing on stdout/stderr with -o");
        snprintf(args, sizeof args, "cat '%s'; ls '%s' | wc -l", path, dir);
        vg_test_run(args, out, sizeof out);
        vg_test(strncmp(out, stdout_copy, strlen(stdout_copy)) == 0, "file = stdout output");
        vg_test(atoi(out + strlen(stdout_copy)) == 1, "no temporary file left");
        snprintf(args, sizeof args, "transport --alpha 0.9 -o '%s/no/such/dir/t.csv'", dir);
        vg_test_int(run(args, 1), 1, "unwritable -o path is a runtime error (exit 1)");
    }
    expect_usage_error("transport --alpha 1.5");
    expect_usage_error("transport --alpha 0");
    expect_usage_error("transport --alpha -0.2:0.9:5");
    expect_usage_error("transport --alpha 0.9:0.5:5");
    expect_usage_error("transport --alpha abc");
    expect_usage_error("transport");
    expect_usage_error("transport --alpha 0.9 --sonine half");
    vg_test_int(run("transport --help", 0), 0, "transport --help exits 0");

    /* refstate: 101 points; endpoints, T(0)/T0 = 1, n(L)/n(0) = cosh^2 xi* (Eq. 2.14). */
    vg_test_int(run("refstate --alpha 0.95 --xi 1.015", 0), 0, "refstate exits 0");
    vg_test(strncmp(out, "x_over_lx,xi,T_over_T0,n_over_nbar,lambda_over_lambdabar\n", 57) == 0,
            "refstate header");
    vg_test_int((long long)count_lines(out), 102, "header + 101 rows (default --points)");
    vg_test_abs(field(1, 0), 0.0, 0.0, "first x/L_x = 0");
    vg_test_abs(field(101, 0), 1.0, 0.0, "last x/L_x = 1");
    vg_test_abs(field(1, 1), 0.0, 0.0, "xi(0) = 0");
    vg_test_rel(field(101, 1), 1.015, 1e-15, "xi(L_x) = xi*");
    vg_test_abs(field(1, 2), 1.0, 0.0, "T_over_T0(0) = 1");
    vg_test_rel(field(101, 3) / field(1, 3), cosh(1.015) * cosh(1.015), 1e-13,
                "n(L_x)/n(0) = cosh^2 xi*");
    vg_test_abs(field(26, 3), 0.7449, 5e-5, "n/n_bar(L_x/4) = 0.7449 (docs/theory.md)");
    vg_test_abs(field(26, 1), 0.1672, 5e-5, "xi(L_x/4) = 0.1672 (docs/theory.md)");
    vg_test_rel(field(51, 4) * field(51, 3), 1.0, 1e-15, "lambda/lambda_bar = n_bar/n");
    {
        /* Walls give identical shapes; "sawtooth" is an alias of "vibrating". */
        static char ref[sizeof out];
        run("refstate --xi 0.7 --points 9", 0);
        memcpy(ref, out, sizeof out);
        run("refstate --xi 0.7 --points 9 --wall sawtooth", 0);
        vg_test(strcmp(out, ref) == 0, "--wall sawtooth = vibrating");
        vg_test_int(run("refstate --xi 0.7 --points 9 --wall thermal", 0), 0, "thermal exits 0");
        vg_test(strcmp(out, ref) == 0, "--wall thermal gives the same shapes");
        vg_test_int((long long)count_lines(ref), 10, "--points 9 gives 9 rows");
    }
    /* --lx-over-lambda 10 at alpha = 0.95: xi* = 1.0221 (docs/theory.md). */
    vg_test_int(run("refstate --alpha 0.95 --lx-over-lambda 10 --points 2", 0), 0,
                "--lx-over-lambda");
    vg_test_abs(field(2, 1), 1.0221, 5e-5, "xi_x*(0.95, 10 lambda_bar) = 1.0221");
    vg_test_int(run("refstate --alpha 0.95 --lx-over-lambda 10 --points 2 --sonine maxwell", 0), 0,
                "--sonine maxwell");
    vg_test_abs(field(2, 1), 1.0099, 5e-5, "a2 = 0: xi_x* = 1.0099");
    /* alpha = 1: shapes with a warning; --lx-over-lambda is an error. */
    vg_test_int(run("refstate --alpha 1 --xi 1 --points 3", 1), 0, "alpha = 1 with --xi exits 0");
    vg_test(strncmp(out, "vibrogas: warning: ", 19) == 0, "alpha = 1 with --xi warns");
    expect_usage_error("refstate --alpha 1 --lx-over-lambda 10");
    expect_usage_error("refstate --alpha 0.25 --lx-over-lambda 10");
    expect_usage_error("refstate --xi 0");
    expect_usage_error("refstate --xi -1");
    expect_usage_error("refstate --xi 1 --points 1");
    expect_usage_error("refstate --xi 1 --alpha 1.01");
    expect_usage_error("refstate --xi 1 --wall wobbly");
    expect_usage_error("refstate --xi 1 --lx-over-lambda 3");
    expect_usage_error("refstate --alpha 0.9");
    expect_usage_error("refstate --lx-over-lambda 0");
    /* --enskog: the dense gas's absolute profile; NU = 0 is the closed form in the same units. */
    vg_test_int(run("refstate --alpha 0.925 --lx-over-lambda 3.6518932 --enskog 0 --points 3", 0),
                0, "refstate --enskog 0");
    vg_test(strncmp(out, "x_over_lx,x_over_lambda,T,n_over_nbar,nu,p_over_nbar\n", 53) == 0,
            "refstate --enskog header");
    {
        const double xs = sqrt(vg_transport_a(0.925, VG_SONINE_FULL)) * 3.6518932;
        const double e0 = vg_transport_e(0.925, VG_SONINE_FULL, 1, 1);
        vg_test_rel(field(1, 2), pow(e0 / tanh(xs), 2), 1e-9, "--enskog 0: T(0) = T_0R");
        vg_test_rel(field(3, 3), vg_ref_n_over_nbar(xs, xs), 1e-9, "--enskog 0: n(L_x)");
    }
    vg_test_int(
        run("refstate --alpha 0.925 --lx-over-lambda 3.6518932 --enskog 0.05 --points 3", 0), 0,
        "refstate --enskog 0.05");
    vg_test_rel(field(3, 4), 0.05 * field(3, 3), 1e-12, "--enskog: nu column = NU n/n_bar");
    expect_usage_error("refstate --alpha 0.9 --xi 1 --enskog 0.1");
    expect_usage_error("refstate --alpha 0.9 --lx-over-lambda 3 --enskog 0.8");
    expect_usage_error("refstate --alpha 0.9 --lx-over-lambda 3 --enskog 0.1 --wall thermal");
    vg_test_int(run("refstate --alpha 0.7 --lx-over-lambda 60 --enskog 0.6", 1), 1,
                "refstate --enskog past nu = 0.8 fails at run time");
    vg_test(strncmp(out, "vibrogas: error: ", 17) == 0, "with a one-line error");
    vg_test_int(run("refstate --help", 0), 0, "refstate --help exits 0");
    {
        /* The option tables also serve --config INI files; the command line wins. */
        static char args[2 * 4200], path[4200];
        const char *dir = vg_test_tmpdir("cli_theory_ini");
        snprintf(path, sizeof path, "%s/r.ini", dir);
        FILE *fp = fopen(path, "w");
        if (fp) {
            fputs("[transport]\nalpha = 0.3\n[refstate]\nxi = 1.015\npoints = 5\nwall = thermal\n",
                  fp);
            fclose(fp);
        }
        snprintf(args, sizeof args, "refstate --config '%s' --points 3", path);
        vg_test_int(run(args, 0), 0, "refstate --config exits 0");
        vg_test_int((long long)count_lines(out), 4,
                    "--points on the command line overrides the file");
        vg_test_rel(field(3, 1), 1.015, 1e-15, "xi* = 1.015 read from [refstate]");
    }
    return vg_test_summary("test_cli_theory");
}
