/* SPDX-License-Identifier: GPL-3.0-or-later */
/* vibrogas paper: regenerates the data and PNG figures of Figs. 1-10 and the Delta_c table. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "cli.h"
#include "cli_sweep.h"
#include "vibrogas/io.h"
#include "vibrogas/linear.h"
#include "vibrogas/refstate.h"
#include "vibrogas/stability.h"
#include "vibrogas/sweep.h"
#include "vibrogas/transport.h"

#define MAXD 16

/* One Delta series of the paper. */
typedef struct series {
    const char *name;  /* sub-directory */
    const char *label; /* table row */
    vg_sweep_engine engine;
    double alpha, lx, nu;
    double xi_target; /* > 0: Lx from xi (DSMC) */
    double deltas[MAXD];
    size_t n_deltas; /* 0: grid from the theory, 0.8 WKB .. 1.05 exact */
    size_t grid_points;
    size_t bisect;
    int role; /* 0 Fig. 1 point, 1 main DSMC series (Figs. 2-7), 2 MD nu = 0.01 (8-10), 3 MD other,
                 4 measured q = 1 rates (extra figure 13; from the reference state, t_block 2) */
    size_t seeds; /* seeds per Delta; 0: the profile's */
    double t_max; /* run cap per case; 0: the profile's */
} series;

typedef struct profile {
    const char *name;
    size_t seeds;
    double dsmc_ppc, dsmc_t_max, dsmc_t_block, dsmc_t_sample, dsmc_target;
    double md_t_max, md_t_block, md_t_sample, md_target;
    size_t min_blocks;
    const series *s;
    size_t n_series;
} profile;

/* --quick: main DSMC series, one extra Fig. 1 point, MD at the paper's nu = 0.01 only. */
static const series quick_series[] = {
    {"dsmc_a0.95_lx10",
     "DSMC alpha=0.95 Lx=10",
     VG_SWEEP_DSMC,
     0.95,
     10.0,
     0,
     0,
     {2.0, 2.3, 2.5, 2.65, 2.8, 3.0},
     6,
     0,
     0,
     1,
     0,
     0},
    {"md_nu0.01",
     "MD alpha=0.925 nu=0.01 Lx=100",
     VG_SWEEP_MD,
     0.925,
     100.0,
     0.01,
     0,
     {4.0, 5.5, 6.4, 7.0, 8.0},
     5,
     0,
     0,
     2,
     0,
     0},
    {"md_nu0.00617",
     "MD alpha=0.925 nu=0.00617 Lx=100",
     VG_SWEEP_MD,
     0.925,
     100.0,
     0.00617,
     0,
     {5.0, 6.4, 8.0, 10.0, 12.0},
     5,
     0,
     0,
     3,
     0,
     0},
    {"dsmc_rates",
     "DSMC rates alpha=0.95 Lx=10",
     VG_SWEEP_DSMC,
     0.95,
     10.0,
     0,
     0,
     {3.4, 4.2, 5.0},
     3,
     0,
     0,
     4,
     2,
     1500.0},
};

/* --full: Fig. 1 DSMC points at 6 xi values between 0.5 and 1.6, incl. three (alpha, Lx)
 * pairs at xi = 1.022 (the paper's scaling claim), the main series with two seeds and a
 * refinement round, both MD densities with two seeds. About 1 hour on 2 cores
 * (docs/reproduction.md gives the measured wall-clock). */
static const series full_series[] = {{"dsmc_a0.95_lx10",
                                      "DSMC alpha=0.95 Lx=10",
                                      VG_SWEEP_DSMC,
                                      0.95,
                                      10.0,
                                      0,
                                      0,
                                      {2.0, 2.2, 2.3, 2.4, 2.5, 2.6, 2.65, 2.7, 2.8, 2.9, 3.0, 3.2},
                                      12,
                                      0,
                                      1,
                                      1,
                                      2,
                                      0},
                                     {"dsmc_a0.90_xi1.022",
                                      "DSMC alpha=0.90 (same xi)",
                                      VG_SWEEP_DSMC,
                                      0.90,
                                      0,
                                      0,
                                      1.0221,
                                      {0},
                                      0,
                                      7,
                                      1,
                                      0,
                                      1,
                                      2000.0},
                                     {"dsmc_a0.97_xi1.022",
                                      "DSMC alpha=0.97 (same xi)",
                                      VG_SWEEP_DSMC,
                                      0.97,
                                      0,
                                      0,
                                      1.0221,
                                      {0},
                                      0,
                                      7,
                                      1,
                                      0,
                                      1,
                                      2000.0},
                                     {"dsmc_a0.95_xi0.5",
                                      "DSMC alpha=0.95 xi=0.5",
                                      VG_SWEEP_DSMC,
                                      0.95,
                                      0,
                                      0,
                                      0.5,
                                      {0},
                                      0,
                                      7,
                                      1,
                                      0,
                                      1,
                                      2000.0},
                                     {"dsmc_a0.95_xi0.75",
                                      "DSMC alpha=0.95 xi=0.75",
                                      VG_SWEEP_DSMC,
                                      0.95,
                                      0,
                                      0,
                                      0.75,
                                      {0},
                                      0,
                                      7,
                                      1,
                                      0,
                                      1,
                                      2000.0},
                                     {"dsmc_a0.95_xi1.3",
                                      "DSMC alpha=0.95 xi=1.3",
                                      VG_SWEEP_DSMC,
                                      0.95,
                                      0,
                                      0,
                                      1.3,
                                      {0},
                                      0,
                                      7,
                                      1,
                                      0,
                                      1,
                                      2000.0},
                                     {"dsmc_a0.95_xi1.6",
                                      "DSMC alpha=0.95 xi=1.6",
                                      VG_SWEEP_DSMC,
                                      0.95,
                                      0,
                                      0,
                                      1.6,
                                      {0},
                                      0,
                                      7,
                                      1,
                                      0,
                                      1,
                                      2000.0},
                                     {"md_nu0.01",
                                      "MD alpha=0.925 nu=0.01 Lx=100",
                                      VG_SWEEP_MD,
                                      0.925,
                                      100.0,
                                      0.01,
                                      0,
                                      {4.0, 5.0, 5.5, 6.0, 6.4, 7.0, 7.5, 8.0, 9.0},
                                      9,
                                      0,
                                      0,
                                      2,
                                      2,
                                      0},
                                     {"md_nu0.00617",
                                      "MD alpha=0.925 nu=0.00617 Lx=100",
                                      VG_SWEEP_MD,
                                      0.925,
                                      100.0,
                                      0.00617,
                                      0,
                                      {4.0, 5.0, 6.0, 6.4, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0},
                                      10,
                                      0,
                                      0,
                                      3,
                                      2,
                                      0},
                                     {"dsmc_rates",
                                      "DSMC rates alpha=0.95 Lx=10",
                                      VG_SWEEP_DSMC,
                                      0.95,
                                      10.0,
                                      0,
                                      0,
                                      {1.6, 2.0, 2.4, 3.0, 3.4, 3.8, 4.2, 5.0},
                                      8,
                                      0,
                                      0,
                                      4,
                                      3,
                                      10000.0}};

static const profile profiles[] = {
    {"quick", 1, 5.0, 1500.0, 20.0, 0.5, 3e-3, 2000.0, 20.0, 0.5, 5e-3, 30, quick_series,
     sizeof quick_series / sizeof quick_series[0]},
    {"full", 1, 10.0, 3000.0, 25.0, 0.5, 1e-3, 8000.0, 25.0, 0.5, 2e-3, 40, full_series,
     sizeof full_series / sizeof full_series[0]},
};

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int path_in(char *buf, size_t cap, const char *dir, const char *name)
{
    if (vg_io_join(buf, cap, dir, name) != VG_OK) {
        cli_error("%s", vg_errmsg());
        return -1;
    }
    return 0;
}

/* Marginal curves for Fig. 1 on xi in [0.2, 2.2]. */
static int write_theory(const char *data)
{
    char path[4096];
    if (path_in(path, sizeof path, data, "fig01_theory.csv")) return -1;
    vg_afile *af = NULL;
    if (vg_afile_open(path, &af) != VG_OK) {
        cli_error("%s", vg_errmsg());
        return -1;
    }
    FILE *fp = vg_afile_stream(af);
    fprintf(fp, "xi,wkb_vibrating,wkb_thermal,exact_vibrating,exact_thermal,wkb_small_xi,"
                "exact_small_xi,lms_quoted,wkb_vibrating_b,wkb_vibrating_c\n");
    for (int i = 0; i <= 400; ++i) {
        double xi = 0.2 + 0.005 * i;
        double v[4];
        int k = 0, kase_b = 0;
        for (int m = 0; m < 2; ++m)
            for (int w = 0; w < 2; ++w) {
                vg_stability_point sp;
                vg_status st =
                    vg_stability_point_eval(w ? VG_STABILITY_THERMAL : VG_STABILITY_VIBRATING,
                                            m ? VG_STABILITY_EXACT : VG_STABILITY_WKB, xi, &sp);
                v[k++] = (st == VG_OK && sp.kase != VG_STABILITY_NONE) ? sp.delta_c : NAN;
                if (k == 1) kase_b = st == VG_OK && sp.kase == VG_STABILITY_CASE_B;
            }
        fprintf(fp, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", xi, v[0], v[1],
                v[2], v[3], VG_PI / sqrt(2.0 + sqrt(3.0)) / xi, VG_PI / xi, 1.6 / (xi * xi),
                kase_b ? v[0] : NAN, kase_b ? NAN : v[0]);
    }
    if (vg_afile_commit(af) != VG_OK) {
        cli_error("%s", vg_errmsg());
        return -1;
    }
    return 0;
}

/* Reads a case's fields.csv into n[] (mx*my, row-major); returns 0 on success. */
static int read_fields(const char *file, size_t mx, size_t my, double *n, double *lx, double *ly)
{
    FILE *fp = fopen(file, "r");
    if (!fp) return -1;
    char line[1024];
    if (!fgets(line, sizeof line, fp)) {
        fclose(fp);
        return -1;
    }
    size_t b = 0;
    double x = 0, y = 0, xmax = 0, ymax = 0;
    while (b < mx * my && fgets(line, sizeof line, fp)) {
        double v;
        if (sscanf(line, "%lf,%lf,%lf", &x, &y, &v) != 3) break;
        n[b++] = v;
        xmax = fmax(xmax, x);
        ymax = fmax(ymax, y);
    }
    fclose(fp);
    *lx = xmax * (double)mx / ((double)mx - 0.5);
    *ly = ymax * (double)my / ((double)my - 0.5);
    return b == mx * my ? 0 : -1;
}

static int copy_file(const char *from, const char *to)
{
    FILE *in = fopen(from, "r");
    if (!in) return -1;
    vg_afile *af = NULL;
    if (vg_afile_open(to, &af) != VG_OK) {
        fclose(in);
        return -1;
    }
    char buf[65536];
    size_t k;
    while ((k = fread(buf, 1, sizeof buf, in)) > 0)
        fwrite(buf, 1, k, vg_afile_stream(af));
    fclose(in);
    return vg_afile_commit(af) == VG_OK ? 0 : -1;
}

static void case_dir(char *buf, size_t cap, const char *sdir, double delta)
{
    int k = snprintf(buf, cap, "%s/cases/d%.6f_s0", sdir, delta);
    if (k < 0 || (size_t)k >= cap)
        buf[0] = '\0'; /* too long: the files are then simply not found */
}

/* Figs. 3/5: n/n_bar vs y at x = Lx/4, Lx/2, 3Lx/4 (mean of the two bins around) and the
   last bin (centre 0.975 Lx), with the NS reference n_R/n_bar at the same x. */
static int write_profiles(const char *cdir, double delta, double xi, const char *out)
{
    size_t mx = 20,
           /* DSMC series use 20 bins along x */ my = (size_t)fmax(2.0, floor(20.0 * delta + 0.5));
    double *n = malloc(mx * my * sizeof *n), lx, ly;
    char f[4096];
    snprintf(f, sizeof f, "%s/fields.csv", cdir);
    if (!n || read_fields(f, mx, my, n, &lx, &ly)) {
        free(n);
        return -1;
    }
    const size_t ia[4] = {4, 9, 14, 19}, ib[4] = {5, 10, 15, 19};
    const double xs[4] = {0.25, 0.5, 0.75, 0.975};
    double ref[4];
    for (int k = 0; k < 4; ++k)
        ref[k] = vg_ref_n_over_nbar(xi, vg_ref_xi_of_x(xi, xs[k]));
    vg_afile *af = NULL;
    if (vg_afile_open(out, &af) != VG_OK) {
        free(n);
        return -1;
    }
    FILE *fp = vg_afile_stream(af);
    fprintf(fp, "y,n_lx4,n_lx2,n_3lx4,n_lx,ns_lx4,ns_lx2,ns_3lx4,ns_lx\n");
    for (size_t iy = 0; iy < my; ++iy) {
        fprintf(fp, "%.17g", ((double)iy + 0.5) * ly / (double)my);
        for (int k = 0; k < 4; ++k)
            fprintf(fp, ",%.17g", 0.5 * (n[iy * mx + ia[k]] + n[iy * mx + ib[k]]));
        for (int k = 0; k < 4; ++k)
            fprintf(fp, ",%.17g", ref[k]);
        fprintf(fp, "\n");
    }
    free(n);
    return vg_afile_commit(af) == VG_OK ? 0 : -1;
}

/* Fig. 10: rho_bar(y) of every Delta of an MD series, long format. */
static int write_rhobar_long(const char *sdir, const vg_sweep_summary *s, const char *out)
{
    vg_afile *af = NULL;
    if (vg_afile_open(out, &af) != VG_OK) return -1;
    FILE *fp = vg_afile_stream(af);
    fprintf(fp, "delta,y,y_over_ly,rho_bar\n");
    for (size_t i = 0; i < s->n_points; ++i) {
        char cd[4096], f[4200], line[4096];
        case_dir(cd, sizeof cd, sdir, s->points[i].delta);
        snprintf(f, sizeof f, "%s/rhobar.csv", cd);
        FILE *in = fopen(f, "r");
        if (!in) continue;
        double rows[2][512];
        size_t m = 0;
        if (fgets(line, sizeof line, in))
            while (m < 512 && fgets(line, sizeof line, in) &&
                   sscanf(line, "%lf,%lf", &rows[0][m], &rows[1][m]) == 2)
                ++m;
        fclose(in);
        double ly = m ? rows[0][m - 1] * (double)m / ((double)m - 0.5) : 1.0;
        for (size_t k = 0; k < m; ++k)
            fprintf(fp, "%.17g,%.17g,%.17g,%.17g\n", s->points[i].delta, rows[0][k],
                    rows[0][k] / ly, rows[1][k]);
    }
    return vg_afile_commit(af) == VG_OK ? 0 : -1;
}

static int file_exists(const char *p)
{
    struct stat sb;
    return stat(p, &sb) == 0;
}

static int render(const char *figdir, const char *dir, int *have_gnuplot)
{
    static const char *const scripts[] = {
        "fig01_marginal.gp", "fig02_surface.gp", "fig03_profiles.gp", "fig04_surface.gp",
        "fig05_profiles.gp", "fig06_rhox.gp",    "fig07_f1.gp",       "fig08_surface.gp",
        "fig09_surface.gp",  "fig10_rhobar.gp",  "fig11_md_f1.gp",    "fig12_mode_shape.gp",
        "fig13_rates.gp",    "fig14_hydro.gp"};
    *have_gnuplot = system("gnuplot --version >/dev/null 2>&1") == 0;
    if (!*have_gnuplot) {
        cli_warn("gnuplot not found: data written to %s/data, no PNGs", dir);
        return 0;
    }
    int bad = 0;
    for (size_t i = 0; i < sizeof scripts / sizeof scripts[0]; ++i) {
        char sp[4096], cmd[9000];
        snprintf(sp, sizeof sp, "%s/%s", figdir, scripts[i]);
        if (!file_exists(sp)) {
            cli_warn("figure script %s missing", sp);
            ++bad;
            continue;
        }
        snprintf(cmd, sizeof cmd, "gnuplot -c '%s' '%s' 2>'%s/data/%s.log'", sp, dir, dir,
                 scripts[i]);
        char logp[4200];
        snprintf(logp, sizeof logp, "%s/data/%s.log", dir, scripts[i]);
        if (system(cmd) != 0) {
            cli_warn("gnuplot failed on %s (see %s)", scripts[i], logp);
            ++bad;
        } else {
            struct stat sb;
            if (stat(logp, &sb) == 0 && sb.st_size == 0)
                remove(logp); /* keep only logs with messages */
        }
    }
    return bad;
}

/* Extra figure 13: the q = 1 rate of the linearized hydrodynamics (both wall-power closures)
 * and the measured DSMC rates of series @p s (per Delta and per case). 0 on success. */
static int write_rates_figure(const char *data, const vg_sweep_case *c, const vg_sweep_summary *s)
{
    char path[4200];
    vg_afile *af = NULL;
    vg_linear *w[2] = {NULL, NULL};
    int bad = 0;
    for (int k = 0; k < 2; ++k) {
        vg_linear_params lp = {c->alpha,
                               VG_SONINE_FULL,
                               s->xi_star,
                               VG_STABILITY_VIBRATING,
                               k ? VG_LINEAR_POWER_PXX : VG_LINEAR_POWER_P,
                               0};
        bad |= vg_linear_new(&lp, &w[k]) != VG_OK;
    }
    snprintf(path, sizeof path, "%s/fig13_rates_theory.csv", data);
    if (!bad && vg_afile_open(path, &af) == VG_OK) {
        FILE *fp = vg_afile_stream(af);
        fprintf(fp, "delta,s_p,s_pxx\n");
        for (int i = 0; i <= 210 && !bad; ++i) {
            double d = 1.0 + 0.02 * i, v[2];
            for (int k = 0; k < 2; ++k) {
                vg_linear_mode m;
                size_t n = 0;
                bad |= vg_linear_spectrum(w[k], d, 1, 1, &m, &n) != VG_OK || n == 0;
                v[k] = n ? m.re_s : NAN;
            }
            fprintf(fp, "%.17g,%.17g,%.17g\n", d, v[0], v[1]);
        }
        bad |= bad ? (vg_afile_abort(af), 1) : vg_afile_commit(af) != VG_OK;
    }
    vg_linear_free(w[0]);
    vg_linear_free(w[1]);
    snprintf(path, sizeof path, "%s/fig13_rates_dsmc.csv", data);
    if (vg_afile_open(path, &af) != VG_OK) return -1;
    fprintf(vg_afile_stream(af), "delta,rate,rate_err,n_rate\n");
    for (size_t i = 0; i < s->n_points; ++i)
        fprintf(vg_afile_stream(af), "%.17g,%.17g,%.17g,%d\n", s->points[i].delta, s->rate[i],
                s->rate_err[i], s->n_rate[i]);
    bad |= vg_afile_commit(af) != VG_OK;
    snprintf(path, sizeof path, "%s/fig13_rates_cases.csv", data);
    if (vg_afile_open(path, &af) != VG_OK) return -1;
    fprintf(vg_afile_stream(af), "delta,kind,rate,rate_err\n");
    for (size_t i = 0; i < s->n_cases; ++i) {
        const vg_order_rate *q = &s->results[i].rate;
        fprintf(vg_afile_stream(af), "%.17g,%s,%.17g,%.17g\n", s->cases[i].delta,
                q->kind == VG_RATE_GROWTH    ? "growth"
                : q->kind == VG_RATE_DAMPING ? "damping"
                                             : "none",
                q->s, q->s_err);
    }
    bad |= vg_afile_commit(af) != VG_OK;
    if (bad) cli_warn("figure 13 data incomplete: %s", vg_errmsg());
    return bad;
}

typedef struct row {
    const char *label;
    double xi, wkb, exact;
    vg_sweep_dc thr10, thr5, thr20, fit;
    double wall;
} row;

int cmd_paper(int argc, char **argv)
{
    int quick = 0, full = 0, force = 0, resume = 0, quiet = 0;
    const char *out = NULL, *figdir = "figures";
    uint64_t seed = 1;
    double tfac = 1.0;
    cli_opt opts[] = {
        {"quick", 0, CLI_FLAG, &quick, NULL, "small runs, about 10 min on 2 cores (default)",
         CLI_ANY, 0, 0, NULL, 0},
        {"full", 0, CLI_FLAG, &full, NULL,
         "the full set: Fig. 1 at 7 xi values, more points and seeds (about an hour on 2 cores)",
         CLI_ANY, 0, 0, NULL, 0},
        {"out", 'o', CLI_STRING, &out, "DIR", "output directory (required)", CLI_ANY, 0, 0, NULL,
         0},
        {"figures", 0, CLI_STRING, &figdir, "DIR",
         "directory of the gnuplot scripts (default 'figures')", CLI_ANY, 0, 0, NULL, 0},
        {"seed", 0, CLI_U64, &seed, "S", "base seed (default 1)", CLI_ANY, 0, 0, NULL, 0},
        {"time-factor", 0, CLI_DOUBLE, &tfac, "F",
         "multiply every run length (default 1; e.g. 0.05 for a smoke test)", CLI_LO_OPEN, 0.0, 0.0,
         NULL, 0},
        {"quiet", 'q', CLI_FLAG, &quiet, NULL,
         "no progress (series started, their tables, the progress line) on stderr", CLI_ANY, 0, 0,
         NULL, 0},
        {"force", 0, CLI_FLAG, &force, NULL, "overwrite the results of a previous run in DIR",
         CLI_ANY, 0, 0, NULL, 0},
        {"resume", 0, CLI_FLAG, &resume, NULL,
         "continue an interrupted run in DIR (same options): finished cases are read back, "
         "interrupted ones continue from their checkpoint, bit for bit",
         CLI_ANY, 0, 0, NULL, 0},
    };
    const size_t n_opts = sizeof opts / sizeof opts[0];
    const char *about =
        "Regenerates the paper's results: marginal-stability curves (WKB and exact), DSMC sweeps\n"
        "of Delta at alpha = 0.95, Lx = 10 lambda_bar (Figs. 2-7) and at other xi_x* (Fig. 1),\n"
        "MD sweeps at alpha = 0.925, Lx = 100 sigma (Figs. 8-10). Writes DIR/<series>/ (sweep\n"
        "outputs), DIR/data/*.csv (figure data), DIR/figNN.png (gnuplot, if installed),\n"
        "DIR/table.csv, and prints the Delta_c table. docs/reproduction.md discusses the results.";
    int rc = cli_parse("paper", opts, n_opts, argc, argv);
    if (rc == CLI_PARSE_HELP) {
        cli_help(stdout, "paper", "[--quick | --full] -o DIR", about, opts, n_opts);
        return VG_EXIT_OK;
    }
    if (rc != CLI_PARSE_OK) return VG_EXIT_USAGE;
    if (!out) {
        cli_error("-o DIR is required (see 'vibrogas paper --help')");
        return VG_EXIT_USAGE;
    }
    if (quick && full) {
        cli_error("give --quick or --full, not both");
        return VG_EXIT_USAGE;
    }
    const profile *pr = &profiles[full ? 1 : 0];
    if (resume && force) {
        cli_error("--force and --resume exclude each other");
        return VG_EXIT_USAGE;
    }
    if ((rc = resume ? cli_prepare_resume(out) : cli_prepare_outdir(out, force)) != VG_EXIT_OK)
        return rc;
    char data[4096], path[4096];
    if (path_in(data, sizeof data, out, "data") || vg_io_mkdir_p(data) != VG_OK) {
        cli_error("%s", vg_errmsg());
        return VG_EXIT_RUNTIME;
    }
    double t0 = now();
    if (!quiet) fprintf(stderr, "vibrogas paper --%s: theory curves\n", pr->name);
    if (write_theory(data)) return VG_EXIT_RUNTIME;
    row rows[16];
    size_t n_rows = 0;
    vg_sweep_dc lin = {0};
    int failed = 0, missing = 0;
    vg_afile *pts = NULL;
    if (path_in(path, sizeof path, data, "fig01_points.csv") ||
        vg_afile_open(path, &pts) != VG_OK) {
        cli_error("%s", vg_errmsg());
        return VG_EXIT_RUNTIME;
    }
    fprintf(vg_afile_stream(pts), "engine,alpha,lx,nu,xi,delta_c,err,delta_c_fit,fit_err,role\n");
    for (size_t si = 0; si < pr->n_series; ++si) {
        const series *se = &pr->s[si];
        vg_sweep_plan p = vg_sweep_plan_default();
        vg_sweep_case *c = &p.base;
        c->engine = se->engine;
        c->alpha = se->alpha;
        c->nu = se->nu;
        c->lx = se->xi_target > 0.0
                    ? cli_sweep_lx_for_xi(se->engine, se->alpha, se->xi_target, se->nu)
                    : se->lx;
        int md = se->engine == VG_SWEEP_MD;
        const double t_cap = se->t_max > 0.0 ? se->t_max : md ? pr->md_t_max : pr->dsmc_t_max;
        c->t_max = fmax(tfac * t_cap, md ? pr->md_t_block : pr->dsmc_t_block);
        c->t_block = md ? pr->md_t_block : pr->dsmc_t_block;
        c->t_sample = md ? pr->md_t_sample : pr->dsmc_t_sample;
        c->target_err = md ? pr->md_target : pr->dsmc_target;
        c->ppc = md ? 0.0 : pr->dsmc_ppc;
        c->mx = md ? 10 : 20; /* MD: bins of 10 sigma (about 800 disks per case) */
        c->until_steady = 1;
        c->resume = resume;
        c->min_blocks = pr->min_blocks;
        if (tfac < 1.0) c->min_blocks = (size_t)fmax(2.0, floor(tfac * (double)pr->min_blocks));
        if (se->role == 4) {
            /* growth from the reference state until |f1| = 0.2, else autocorrelation damping
             * over the whole (fixed-length) run */
            c->init_refstate = 1;
            c->stop_f1 = 0.2; /* below about 0.1 the fit sees the mode's fluctuations at ppc 5 */
            c->rates = 1;
            c->t_block = 2.0;
            c->until_steady = 0;
        }
        p.n_seeds = se->seeds ? se->seeds : pr->seeds;
        p.seed = seed + si;
        p.bisect_rounds = se->bisect;
        p.case_dirs = 1;
        double grid[MAXD];
        double xi = vg_sweep_case_xi(c);
        if (se->n_deltas) {
            p.deltas = se->deltas;
            p.n_deltas = se->n_deltas;
        } else {
            /* Planning only: span the theory from 0.8 WKB to 1.05 exact (every DSMC series
             * measured so far clusters below the exact NS threshold; points deep in the
             * cluster regime cost the most: the candidate count grows with the square of the
             * local density). */
            vg_stability_point w, e;
            if (vg_stability_point_eval(VG_STABILITY_VIBRATING, VG_STABILITY_WKB, xi, &w) !=
                    VG_OK ||
                vg_stability_point_eval(VG_STABILITY_VIBRATING, VG_STABILITY_EXACT, xi, &e) !=
                    VG_OK) {
                cli_error("theory at xi = %g: %s", xi, vg_errmsg());
                vg_afile_abort(pts);
                return VG_EXIT_RUNTIME;
            }
            double lo = 0.8 * fmin(w.delta_c, e.delta_c), hi = 1.05 * fmax(w.delta_c, e.delta_c);
            for (size_t k = 0; k < se->grid_points; ++k)
                grid[k] = lo + (hi - lo) * (double)k / (double)(se->grid_points - 1);
            p.deltas = grid;
            p.n_deltas = se->grid_points;
        }
        char sdir[4096];
        if (path_in(sdir, sizeof sdir, out, se->name)) {
            vg_afile_abort(pts);
            return VG_EXIT_RUNTIME;
        }
        p.dir = sdir;
        if (vg_io_mkdir_p(sdir) != VG_OK || cli_sweep_write_runjson(sdir, &p, xi) != VG_OK) {
            cli_error("%s", vg_errmsg());
            vg_afile_abort(pts);
            return VG_EXIT_RUNTIME;
        }
        double ts = now();
        if (!quiet)
            fprintf(stderr,
                    "vibrogas paper: series %zu of %zu, %s (xi_x* = %.4f, %zu Delta values x %zu "
                    "seeds), %.0f s so far\n",
                    si + 1, pr->n_series, se->name, xi, p.n_deltas, p.n_seeds, now() - t0);
        cli_sweep_progress_ctx pc = {se->name, 0};
        if (!quiet && isatty(2)) {
            p.monitor = cli_sweep_progress;
            p.monitor_ctx = &pc;
        }
        vg_sweep_summary *s = NULL;
        vg_status sst = vg_sweep_plan_run(&p, &s);
        cli_sweep_progress_end(&pc);
        if (sst != VG_OK) {
            cli_error("series %s: %s", se->name, vg_errmsg());
            failed = 1;
            continue;
        }
        if (!quiet) cli_sweep_print(stderr, s);
        if (se->role == 4) {
            missing += write_rates_figure(data, c, s) != 0;
            lin = s->lin;
            vg_sweep_summary_free(s);
            continue;
        }
        row *r = &rows[n_rows++];
        r->label = se->label;
        r->xi = s->xi_star;
        r->wkb = s->wkb;
        r->exact = s->exact;
        r->thr5 = s->thr[0];
        r->thr10 = s->thr[1];
        r->thr20 = s->thr[2];
        r->fit = s->pitchfork;
        r->wall = now() - ts;
        fprintf(vg_afile_stream(pts), "%s,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d\n",
                md ? "md" : "dsmc", c->alpha, c->lx, md ? c->nu : NAN, s->xi_star, s->thr[1].value,
                s->thr[1].err, s->pitchfork.value, s->pitchfork.err, se->role);
        /* Figure data of this series. */
        if (!md && (se->role == 0 || se->role == 1))
            missing += cli_paper_hydro_figure(data, se->name, s) != 0;
        char cd[4096], dst[4200], src[4200];
        if (se->role == 1) {
            case_dir(cd, sizeof cd, sdir, 2.0);
            snprintf(src, sizeof src, "%s/fields.csv", cd);
            snprintf(dst, sizeof dst, "%s/fig02_fields.csv", data);
            missing += copy_file(src, dst) != 0;
            snprintf(dst, sizeof dst, "%s/fig03_profiles.csv", data);
            write_profiles(cd, 2.0, s->xi_star, dst);
            case_dir(cd, sizeof cd, sdir, 2.65);
            snprintf(src, sizeof src, "%s/fields.csv", cd);
            snprintf(dst, sizeof dst, "%s/fig04_fields.csv", data);
            missing += copy_file(src, dst) != 0;
            snprintf(dst, sizeof dst, "%s/fig05_profiles.csv", data);
            write_profiles(cd, 2.65, s->xi_star, dst);
            snprintf(src, sizeof src, "%s/rhobar.csv", cd);
            snprintf(dst, sizeof dst, "%s/fig06_rhox.csv", data);
            missing += copy_file(src, dst) != 0;
            snprintf(src, sizeof src, "%s/sweep.csv", sdir);
            snprintf(dst, sizeof dst, "%s/fig07_f1.csv", data);
            missing += copy_file(src, dst) != 0;
            /* Mode shape (extra figure): exact neutral mode phi/cosh^2 vs the measured
               amplitude f1(x) of rho_x per column at Delta = 2.65. */
            vg_stability_point e;
            if (vg_stability_point_eval(VG_STABILITY_VIBRATING, VG_STABILITY_EXACT, s->xi_star,
                                        &e) == VG_OK) {
                double xs[41], xiv[41], phi[41];
                for (int k = 0; k <= 40; ++k) {
                    xs[k] = k / 40.0;
                    xiv[k] = vg_ref_xi_of_x(s->xi_star, xs[k]);
                }
                if (vg_stability_mode(VG_STABILITY_VIBRATING, s->xi_star, e.k_c, 41, xiv, phi, NULL,
                                      NULL) == VG_OK) {
                    vg_afile *af = NULL;
                    snprintf(dst, sizeof dst, "%s/fig12_mode_theory.csv", data);
                    if (vg_afile_open(dst, &af) == VG_OK) {
                        fprintf(vg_afile_stream(af), "x_over_lx,rho_amp\n");
                        for (int k = 0; k <= 40; ++k) {
                            double ch = cosh(s->xi_star - xiv[k]);
                            fprintf(vg_afile_stream(af), "%.17g,%.17g\n", xs[k],
                                    phi[k] / (ch * ch));
                        }
                        vg_afile_commit(af);
                    }
                }
            }
            /* Measured rho_x amplitude per column: f1 of each column of the Delta = 2.65 field. */
            size_t mx = 20, my = (size_t)floor(20.0 * 2.65 + 0.5);
            double *nf = malloc(mx * my * sizeof *nf), *col = malloc(my * sizeof *col), lxx, lyy;
            snprintf(src, sizeof src, "%s/fields.csv", cd);
            if (nf && col && read_fields(src, mx, my, nf, &lxx, &lyy) == 0) {
                vg_afile *af = NULL;
                snprintf(dst, sizeof dst, "%s/fig12_mode_dsmc.csv", data);
                if (vg_afile_open(dst, &af) == VG_OK) {
                    fprintf(vg_afile_stream(af), "x_over_lx,f1\n");
                    for (size_t ix = 0; ix < mx; ++ix) {
                        size_t nc;
                        double ctr = ((double)ix + 0.5) / (double)mx;
                        if (vg_order_rho_bar(nf, mx, my, ctr - 0.01, ctr + 0.01, col, &nc) == VG_OK)
                            fprintf(vg_afile_stream(af), "%.17g,%.17g\n", ctr,
                                    vg_order_fq(col, my, 1));
                    }
                    vg_afile_commit(af);
                }
            }
            free(nf);
            free(col);
        } else if (se->role == 2 || se->role == 3) {
            snprintf(src, sizeof src, "%s/sweep.csv", sdir);
            snprintf(dst, sizeof dst, "%s/fig11_md_f1_%s.csv", data,
                     se->role == 2 ? "nu0.01" : "nu0.00617");
            missing += copy_file(src, dst) != 0;
            if (se->role == 2) {
                case_dir(cd, sizeof cd, sdir, 6.4);
                snprintf(src, sizeof src, "%s/fields.csv", cd);
                snprintf(dst, sizeof dst, "%s/fig08_fields.csv", data);
                missing += copy_file(src, dst) != 0;
                case_dir(cd, sizeof cd, sdir, 7.0);
                snprintf(src, sizeof src, "%s/fields.csv", cd);
                snprintf(dst, sizeof dst, "%s/fig09_fields.csv", data);
                missing += copy_file(src, dst) != 0;
                snprintf(dst, sizeof dst, "%s/fig10_rhobar.csv", data);
                write_rhobar_long(sdir, s, dst);
            }
        }
        vg_sweep_summary_free(s);
    }
    if (vg_afile_commit(pts) != VG_OK) {
        cli_error("%s", vg_errmsg());
        return VG_EXIT_RUNTIME;
    }
    int have_gp = 0;
    int bad_fig = render(figdir, out, &have_gp);
    /* The table. */
    vg_afile *tf = NULL;
    if (path_in(path, sizeof path, out, "table.csv") || vg_afile_open(path, &tf) != VG_OK) {
        cli_error("%s", vg_errmsg());
        return VG_EXIT_RUNTIME;
    }
    FILE *tp = vg_afile_stream(tf);
    fprintf(tp, "series,xi_star,delta_c_wkb,delta_c_exact,delta_c_10x,err_10x,delta_c_5x,err_5x,"
                "delta_c_20x,err_20x,delta_c_fit,err_fit,wall_seconds\n");
    printf("\n%-34s %7s %7s %7s %17s %17s %17s %17s\n", "series", "xi_x*", "WKB", "exact",
           "sim 10x floor", "sim 5x", "sim 20x", "pitchfork fit");
    for (size_t i = 0; i < n_rows; ++i) {
        const row *r = &rows[i];
        fprintf(tp,
                "\"%s\",%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n",
                r->label, r->xi, r->wkb, r->exact, r->thr10.value, r->thr10.err, r->thr5.value,
                r->thr5.err, r->thr20.value, r->thr20.err, r->fit.value, r->fit.err, r->wall);
        char b[4][32];
        const vg_sweep_dc *d[4] = {&r->thr10, &r->thr5, &r->thr20, &r->fit};
        for (int k = 0; k < 4; ++k) {
            if (d[k]->found)
                snprintf(b[k], sizeof b[k], "%.3f +- %.3f", d[k]->value, d[k]->err);
            else
                snprintf(b[k], sizeof b[k], "not bracketed");
        }
        printf("%-34s %7.4f %7.3f %7.3f %17s %17s %17s %17s\n", r->label, r->xi, r->wkb, r->exact,
               b[0], b[1], b[2], b[3]);
    }
    if (lin.found)
        printf("zero of the measured DSMC q = 1 rate (alpha = 0.95, Lx = 10): Delta_lin = %.3f +- "
               "%.3f\n",
               lin.value, lin.err);
    else if (lin.n_used)
        printf("zero of the measured DSMC q = 1 rate: not inside the Delta values measured\n");
    printf("paper references: xi_x* = 1.015: DSMC 2.5 +- 0.1, WKB 2.54, exact 2.94 "
           "(docs/stability.md)\n");
    double wall = now() - t0;
    printf("wall-clock %.0f s (--%s, %d threads)%s\n", wall, pr->name, vg_max_threads(),
           have_gp ? "" : "; gnuplot missing: no PNGs");
    if (vg_afile_commit(tf) != VG_OK) {
        cli_error("%s", vg_errmsg());
        return VG_EXIT_RUNTIME;
    }
    /* run.json */
    if (path_in(path, sizeof path, out, "run.json")) return VG_EXIT_RUNTIME;
    vg_afile *rj = NULL;
    if (vg_afile_open(path, &rj) != VG_OK) {
        cli_error("%s", vg_errmsg());
        return VG_EXIT_RUNTIME;
    }
    {
        vg_json j;
        vg_json_begin(&j, vg_afile_stream(rj));
        vg_json_provenance(&j, cli_argc, cli_argv);
        vg_json_object(&j, "parameters");
        vg_json_str(&j, "profile", pr->name);
        vg_json_u64(&j, "seed", seed);
        vg_json_int(&j, "seeds", (long long)pr->seeds);
        vg_json_num(&j, "dsmc_ppc", pr->dsmc_ppc);
        vg_json_num(&j, "dsmc_t_max", pr->dsmc_t_max);
        vg_json_num(&j, "md_t_max", pr->md_t_max);
        vg_json_num(&j, "time_factor", tfac);
        vg_json_int(&j, "threads", vg_max_threads());
        vg_json_close(&j);
        vg_json_num(&j, "wall_seconds", wall);
        vg_json_object(&j, "units");
        vg_json_str(&j, "table.csv", "delta_c: L_y/L_x; wall_seconds: s");
        vg_json_str(&j, "times", "lambda_bar/v_b");
        vg_json_str(&j, "data/*_fields.csv",
                    "as fields.csv of vibrogas dsmc/md: x, y in lambda_bar, "
                    "n = n/n_bar, T in m v_b^2, u in v_b");
        vg_json_str(&j, "data/*_profiles.csv, *_rhox.csv, *_rhobar.csv",
                    "y in lambda_bar; n/n_bar and rho (dimensionless)");
        vg_json_str(&j, "data/fig01_points.csv, *_f1.csv",
                    "delta and delta_c: L_y/L_x; f1, err, floor: dimensionless; xi: xi_x*");
        vg_json_close(&j);
        vg_json_end(&j);
        if (vg_afile_commit(rj) != VG_OK) {
            cli_error("%s", vg_errmsg());
            return VG_EXIT_RUNTIME;
        }
    }
    if (failed) {
        cli_error("some series failed (messages above)");
        return VG_EXIT_RUNTIME;
    }
    if (missing)
        cli_warn("%d figure data file(s) could not be copied from the case directories", missing);
    if (bad_fig) cli_warn("%d figure(s) not rendered", bad_fig);
    return VG_EXIT_OK;
}
