/* SPDX-License-Identifier: GPL-3.0-or-later */
/* vibrogas effective: a fields.csv of the closed-form reference state (written here) gives back
 * xi* and the exact threshold; a run directory is accepted; files without Tx, Ty; usage and
 * file errors with a one-line message and no output file. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vg_test.h"
#include "vibrogas/refstate.h"
#include "vibrogas/transport.h"

static int run(const char *args, char *out, size_t cap)
{
    char cmd[4096];
    snprintf(cmd, sizeof cmd, "'%s' effective %s 2>&1", VG_CLI, args);
    return vg_test_run(cmd, out, cap);
}

/* The NS state of alpha = 0.95, xi* = 1.0221 on mx x 2 bins in lambda_bar; six columns or four. */
static void write_fields(const char *path, int mx, int six)
{
    const double xi = 1.0221, lx = xi / sqrt(vg_transport_a(0.95, VG_SONINE_FULL));
    const double t0 = pow(vg_transport_e(0.95, VG_SONINE_FULL, 1, 1) / tanh(xi), 2.0);
    FILE *fp = fopen(path, "w");
    if (!fp) return;
    fprintf(fp, six ? "x,y,n,T,Tx,Ty,ux,uy\n" : "x,y,n,T\n");
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < mx; ++i) {
            const double xr = (i + 0.5) / mx, s = vg_ref_xi_of_x(xi, xr);
            const double T = t0 * vg_ref_T_over_T0(xi, s);
            fprintf(fp, "%.17g,%.17g,%.17g,%.17g", xr * lx, (j + 0.5) * lx,
                    vg_ref_n_over_nbar(xi, s), T);
            if (six) fprintf(fp, ",%.17g,%.17g,0,0", 1.1 * T, T / 1.1);
            fprintf(fp, "\n");
        }
    fclose(fp);
}

/* Column @p name of the CSV row after the header in @p out. */
static double column(const char *out, const char *name)
{
    const char *nl = strchr(out, '\n');
    if (!nl) return NAN;
    int k = 0;
    for (const char *p = out; p < nl; ++k) {
        const char *c = strchr(p, ',');
        if (!c || c > nl) c = nl;
        if ((size_t)(c - p) == strlen(name) && !strncmp(p, name, strlen(name))) break;
        p = c + 1;
        if (c == nl) return NAN;
    }
    const char *p = nl + 1;
    for (int i = 0; i < k && p; ++i) {
        p = strchr(p, ',');
        if (p) ++p;
    }
    if (!p || *p == ',' || *p == '\n') return NAN;
    return strtod(p, NULL);
}

int main(void)
{
    static char out[1 << 14];
    const char *dir = vg_test_tmpdir("effective_cli");
    char path[900], args[2048];
    vg_test_int(run("--help", out, sizeof out), 0, "--help exits 0");
    vg_test(strstr(out, "usage: vibrogas effective") != NULL, "help has usage");

    snprintf(path, sizeof path, "%s/fields.csv", dir);
    write_fields(path, 200, 1);
    snprintf(args, sizeof args, "--alpha 0.95 --fields '%s'", path);
    vg_test_int(run(args, out, sizeof out), 0, "NS fields: exit 0");
    vg_test(!strncmp(out, "alpha,lx,xi_star,", 17), "CSV header");
    vg_test_rel(column(out, "lx"), 10.0, 1e-4, "L_x from the bin centres (10 lambda_bar)");
    vg_test_rel(column(out, "xi_eff"), 1.0221, 1e-4, "NS fields: xi_eff = xi*");
    vg_test_rel(column(out, "delta_pred"), 2.9161124, 2e-4, "NS fields: exact threshold");
    vg_test_rel(column(out, "pred_over_exact"), 1.0, 2e-4, "NS fields: ratio 1");
    vg_test_rel(column(out, "tx_ty_bulk"), 1.21, 1e-9, "T_x/T_y column averaged");
    vg_test_int((long long)column(out, "n_fit"), 120, "window 0.4:1 holds 120 of 200 bins");

    /* A run directory is read as DIR/fields.csv; --window-lo moves the window. */
    snprintf(args, sizeof args, "--alpha 0.95 --fields '%s' --window-lo 0.6", dir);
    vg_test_int(run(args, out, sizeof out), 0, "directory: exit 0");
    vg_test_int((long long)column(out, "n_fit"), 80, "window 0.6:1 holds 80 bins");
    vg_test_rel(column(out, "xi_eff"), 1.0221, 1e-4, "directory: same xi_eff");

    /* x,y,n,T only: T_x/T_y is empty. */
    snprintf(path, sizeof path, "%s/four.csv", dir);
    write_fields(path, 100, 0);
    snprintf(args, sizeof args, "--alpha 0.95 --fields '%s'", path);
    vg_test_int(run(args, out, sizeof out), 0, "four columns: exit 0");
    vg_test(isnan(column(out, "tx_ty_bulk")), "four columns: T_x/T_y empty");
    vg_test_rel(column(out, "delta_pred"), 2.9161124, 5e-4, "four columns: threshold");

    /* -o writes the same row; an unwritable path writes nothing and says so. */
    char file[1024];
    snprintf(file, sizeof file, "%s/eff.csv", dir);
    snprintf(args, sizeof args, "--alpha 0.95 --fields '%s' -o '%s'", path, file);
    vg_test_int(run(args, out, sizeof out), 0, "-o exits 0");
    char *txt = vg_test_slurp(file, NULL);
    vg_test(txt && !strncmp(txt, "alpha,lx,", 9), "-o file has the CSV");
    free(txt);
    snprintf(args, sizeof args, "--alpha 0.95 --fields '%s' -o '%s/no/such/dir/x.csv'", path, dir);
    vg_test(run(args, out, sizeof out) != 0 && strstr(out, "error") != NULL,
            "unwritable output: error");

    /* Usage and input errors: one line, non-zero. */
    snprintf(args, sizeof args, "--fields '%s'", path);
    vg_test_int(run(args, out, sizeof out), 2, "no --alpha: exit 2");
    vg_test_int(run("--alpha 0.95", out, sizeof out), 2, "no --fields: exit 2");
    snprintf(args, sizeof args, "--alpha 0.95 --fields '%s/none.csv'", dir);
    vg_test(run(args, out, sizeof out) != 0 && strstr(out, "cannot read") != NULL,
            "missing file: error");
    snprintf(args, sizeof args, "--alpha 0.95 --fields '%s' --window-lo 0.7 --window-hi 0.5", path);
    vg_test_int(run(args, out, sizeof out), 2, "window 0.7:0.5: exit 2");
    snprintf(args, sizeof args, "--alpha 1 --fields '%s'", path);
    vg_test_int(run(args, out, sizeof out), 2, "alpha = 1: exit 2");
    snprintf(path, sizeof path, "%s/bad.csv", dir);
    FILE *fp = fopen(path, "w");
    if (fp) {
        fprintf(fp, "x,y,n,T\n0.1,0.1,abc,1\n");
        fclose(fp);
    }
    snprintf(args, sizeof args, "--alpha 0.95 --fields '%s'", path);
    vg_test(run(args, out, sizeof out) == 2 && strstr(out, "malformed") != NULL &&
                strchr(out, '\n') == out + strlen(out) - 1,
            "malformed row: one-line error, exit 2");
    return vg_test_summary("test_effective_cli");
}
