/* SPDX-License-Identifier: GPL-3.0-or-later */
/* vibrogas paper: the reproduction (vibrogas/repro.h) with options, progress and gnuplot. */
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
#include "vibrogas/repro.h"
#include "vibrogas/sweep.h"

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

static int file_exists(const char *p)
{
    struct stat sb;
    return stat(p, &sb) == 0;
}

/* The first of ./figures, the source tree's and the installed scripts that exists. */
static const char *figures_dir(void)
{
    static const char *const dirs[] = {"figures", VG_FIGURES_SOURCE, VG_FIGURES_INSTALLED};
    for (size_t i = 0; i < sizeof dirs / sizeof dirs[0]; ++i)
        if (file_exists(dirs[i])) return dirs[i];
    return dirs[0];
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

/* One series: its sweep, its progress and table lines, its figure data. 0, or 1 if the sweep
 * failed (message printed); the Delta_c row is added to rows unless it is the rates series. */
/* The plan of series @p i in its directory @p sdir (4096 bytes) and its run.json; 0, or 1
 * after a one-line error. */
static int plan_series(const cli_ctx *ctx, const vg_repro_profile *pr, size_t i,
                       const vg_repro_options *o, const char *out, char *sdir, double *grid,
                       vg_sweep_plan *p)
{
    const vg_repro_series *se = &pr->series[i];
    if (path_in(sdir, 4096, out, se->name)) return 1;
    if (vg_repro_plan(pr, i, o, sdir, grid, p) != VG_OK) {
        cli_error("series %s: %s", se->name, vg_errmsg());
        return 1;
    }
    if (vg_io_mkdir_p(sdir) != VG_OK ||
        cli_sweep_write_runjson(ctx, sdir, p, vg_sweep_case_xi(&p->base)) != VG_OK) {
        cli_error("%s", vg_errmsg());
        return 1;
    }
    return 0;
}

/* A finished series: its table on stderr, its Delta_c row, its figure data. */
static void series_done(const vg_repro_profile *pr, size_t i, const vg_sweep_plan *p,
                        const vg_sweep_summary *s, const char *data, int quiet, double wall,
                        vg_repro_row *rows, size_t *n_rows, vg_sweep_dc *lin, int *missing)
{
    const vg_repro_series *se = &pr->series[i];
    if (!quiet) cli_sweep_print(stderr, s);
    if (se->role == VG_REPRO_RATES)
        *lin = s->lin;
    else
        rows[(*n_rows)++] = vg_repro_row_of(se, p, s, wall);
    int m = 0;
    if (vg_repro_figures(pr, i, p, s, data, &m) != VG_OK)
        cli_warn("series %s: %d figure file(s) not made: %s", se->name, m, vg_errmsg());
    *missing += m;
}

/* One series: its sweep, its progress and table lines, its figure data. 0, or 1 if the sweep
 * failed (message printed). */
static int run_series(cli_ctx *ctx, const vg_repro_profile *pr, size_t i, const vg_repro_options *o,
                      const char *out, const char *data, int quiet, double t0, vg_repro_row *rows,
                      size_t *n_rows, vg_sweep_dc *lin, int *missing)
{
    const vg_repro_series *se = &pr->series[i];
    char sdir[4096];
    double grid[VG_REPRO_MAX_DELTAS];
    vg_sweep_plan p;
    if (plan_series(ctx, pr, i, o, out, sdir, grid, &p)) return 1;
    const double ts = now();
    if (!quiet)
        fprintf(stderr,
                "vibrogas paper: series %zu of %zu, %s (xi_x* = %.4f, %zu Delta values x %zu "
                "seeds), %.0f s so far\n",
                i + 1, pr->n_series, se->name, vg_sweep_case_xi(&p.base), p.n_deltas, p.n_seeds,
                now() - t0);
    cli_sweep_progress_ctx pc = {se->name, 0};
    if (!quiet && isatty(2)) {
        p.monitor = cli_sweep_progress;
        p.monitor_ctx = &pc;
    }
    vg_sweep_summary *s = NULL;
    vg_status st = vg_sweep_plan_run(&p, &s);
    cli_sweep_progress_end(&pc);
    if (st != VG_OK) {
        cli_error("series %s: %s", se->name, vg_errmsg());
        return 1;
    }
    series_done(pr, i, &p, s, data, quiet, now() - ts, rows, n_rows, lin, missing);
    vg_sweep_summary_free(s);
    return 0;
}

/* Under mpirun: every series as one job (vg_sweep_plans_run: all grids at once, then each
 * refinement round), so that the ranks stay busy; the rows' wall time is the job's. */
static int run_together(cli_ctx *ctx, const vg_repro_profile *pr, const vg_repro_options *o,
                        const char *out, const char *data, int quiet, vg_repro_row *rows,
                        size_t *n_rows, vg_sweep_dc *lin, int *missing)
{
    const size_t n = pr->n_series;
    vg_sweep_plan *p = calloc(n, sizeof *p);
    char *dirs = calloc(n, 4096);
    double *grids = calloc(n * VG_REPRO_MAX_DELTAS, sizeof *grids);
    vg_sweep_summary **s = calloc(n, sizeof *s);
    int failed = !p || !dirs || !grids || !s;
    for (size_t i = 0; i < n && !failed; ++i)
        failed = plan_series(ctx, pr, i, o, out, dirs + 4096 * i, grids + VG_REPRO_MAX_DELTAS * i,
                             &p[i]);
    if (!failed) {
        if (!quiet)
            fprintf(stderr, "vibrogas paper: %zu series as one job on %d ranks\n", n,
                    ctx->mpi_size);
        cli_sweep_progress_ctx pc = {"paper", 0};
        if (!quiet && isatty(2)) {
            p[0].monitor = cli_sweep_progress;
            p[0].monitor_ctx = &pc;
        }
        ctx->mpi_dir = out;
        cli_mpi_plan(ctx, &p[0]);
        const double ts = now();
        vg_status st = vg_sweep_plans_run(p, n, s);
        cli_sweep_progress_end(&pc);
        if (st != VG_OK) {
            cli_error("paper: %s", vg_errmsg());
            failed = 1;
        }
        for (size_t i = 0; i < n && !failed; ++i)
            series_done(pr, i, &p[i], s[i], data, quiet, now() - ts, rows, n_rows, lin, missing);
    }
    for (size_t i = 0; s && i < n; ++i)
        vg_sweep_summary_free(s[i]);
    free(p);
    free(dirs);
    free(grids);
    free(s);
    return failed;
}

/* DIR/run.json of the reproduction. */
static int write_runjson(const cli_ctx *ctx, const char *out, const vg_repro_profile *pr,
                         const vg_repro_options *o, double wall)
{
    char path[4096];
    vg_afile *rj = NULL;
    if (path_in(path, sizeof path, out, "run.json")) return VG_EXIT_RUNTIME;
    if (vg_afile_open(path, &rj) != VG_OK) {
        cli_error("%s", vg_errmsg());
        return VG_EXIT_RUNTIME;
    }
    vg_json j;
    vg_json_begin(&j, vg_afile_stream(rj));
    vg_json_provenance(&j, ctx->argc, ctx->argv);
    vg_json_object(&j, "parameters");
    vg_json_str(&j, "profile", pr->name);
    vg_json_u64(&j, "seed", o->seed);
    vg_json_int(&j, "seeds", (long long)pr->seeds);
    vg_json_num(&j, "dsmc_ppc", pr->dsmc_ppc);
    vg_json_num(&j, "dsmc_t_max", pr->dsmc_t_max);
    vg_json_num(&j, "md_t_max", pr->md_t_max);
    vg_json_num(&j, "time_factor", o->time_factor);
    vg_json_bool(&j, "dt_follow", o->dt_follow);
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
    return VG_EXIT_OK;
}

/* The summary lines after the table. */
static void print_tail(const vg_sweep_dc *lin, double wall, const char *profile, int have_gp)
{
    if (lin->found)
        printf("zero of the measured DSMC q = 1 rate (alpha = 0.95, Lx = 10): Delta_lin = %.3f +- "
               "%.3f\n",
               lin->value, lin->err);
    else if (lin->n_used)
        printf("zero of the measured DSMC q = 1 rate: not inside the Delta values measured\n");
    printf("paper references: xi_x* = 1.015: DSMC 2.5 +- 0.1, WKB 2.54, exact 2.94 "
           "(docs/stability.md)\n");
    printf("wall-clock %.0f s (--%s, %d threads)%s\n", wall, profile, vg_max_threads(),
           have_gp ? "" : "; gnuplot missing: no PNGs");
}

int cmd_paper(cli_ctx *ctx, int argc, char **argv)
{
    int quick = 0, full = 0, force = 0, resume = 0, quiet = 0, no_dt_follow = 0;
    const char *out = NULL, *figdir = NULL;
    uint64_t seed = 1;
    double tfac = 1.0;
    cli_opt opts[] = {
        {"quick", 0, CLI_FLAG, &quick, NULL, "small runs, about 10 min on 2 cores (default)",
         CLI_ANY, 0, 0, NULL, 0},
        {"full", 0, CLI_FLAG, &full, NULL,
         "the full set: Fig. 1 at 7 xi values, more points and seeds (about 35 minutes on 2 cores)",
         CLI_ANY, 0, 0, NULL, 0},
        {"out", 'o', CLI_STRING, &out, "DIR", "output directory (required)", CLI_ANY, 0, 0, NULL,
         0},
        {"figures", 0, CLI_STRING, &figdir, "DIR",
         "directory of the gnuplot scripts (default: ./figures, else the source tree's or the "
         "installed ones)",
         CLI_ANY, 0, 0, NULL, 0},
        {"seed", 0, CLI_U64, &seed, "S", "base seed (default 1)", CLI_ANY, 0, 0, NULL, 0},
        {"time-factor", 0, CLI_DOUBLE, &tfac, "F",
         "multiply every run length (default 1; e.g. 0.05 for a smoke test)", CLI_LO_OPEN, 0.0, 0.0,
         NULL, 0},
        {"no-dt-follow", 0, CLI_FLAG, &no_dt_follow, NULL,
         "DSMC plain steps of dt in every cell (the default of runs made before sub-steps were)",
         CLI_ANY, 0, 0, NULL, 0},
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
    int rc = cli_start(ctx, opts, n_opts, argc, argv, "[--quick | --full] -o DIR", about);
    if (rc >= 0) return rc;
    if (!out) {
        cli_error("-o DIR is required (see 'vibrogas paper --help')");
        return VG_EXIT_USAGE;
    }
    if (quick && full) {
        cli_error("give --quick or --full, not both");
        return VG_EXIT_USAGE;
    }
    const vg_repro_profile *pr = vg_repro_profile_get(full ? "full" : "quick");
    if (resume && force) {
        cli_error("--force and --resume exclude each other");
        return VG_EXIT_USAGE;
    }
    if ((rc = resume ? cli_prepare_resume(out) : cli_prepare_outdir(ctx, out, force)) != VG_EXIT_OK)
        return rc;
    if (vg_repro_profile_check(pr) != VG_OK) {
        cli_error("%s", vg_errmsg());
        return VG_EXIT_RUNTIME;
    }
    char data[4096], path[4096];
    if (path_in(data, sizeof data, out, "data") || vg_io_mkdir_p(data) != VG_OK) {
        cli_error("%s", vg_errmsg());
        return VG_EXIT_RUNTIME;
    }
    if (!figdir) figdir = figures_dir();
    const vg_repro_options o = {seed, tfac, resume, !no_dt_follow};
    double t0 = now();
    if (!quiet) fprintf(stderr, "vibrogas paper --%s: theory curves\n", pr->name);
    if (vg_repro_theory(data) != VG_OK) {
        cli_error("%s", vg_errmsg());
        return VG_EXIT_RUNTIME;
    }
    vg_repro_row rows[32];
    size_t n_rows = 0;
    vg_sweep_dc lin = {0};
    int failed = 0, missing = 0;
    if (ctx->mpi_size > 1)
        failed = run_together(ctx, pr, &o, out, data, quiet, rows, &n_rows, &lin, &missing);
    else
        for (size_t si = 0; si < pr->n_series && si < 32; ++si)
            failed |=
                run_series(ctx, pr, si, &o, out, data, quiet, t0, rows, &n_rows, &lin, &missing);
    if (path_in(path, sizeof path, data, "fig01_points.csv") ||
        vg_repro_points_write(path, rows, n_rows) != VG_OK) {
        cli_error("%s", vg_errmsg());
        return VG_EXIT_RUNTIME;
    }
    int have_gp = 0;
    int bad_fig = render(figdir, out, &have_gp);
    if (path_in(path, sizeof path, out, "table.csv") ||
        vg_repro_table_write(path, rows, n_rows) != VG_OK) {
        cli_error("%s", vg_errmsg());
        return VG_EXIT_RUNTIME;
    }
    vg_repro_table_print(stdout, rows, n_rows);
    const double wall = now() - t0;
    print_tail(&lin, wall, pr->name, have_gp);
    if ((rc = write_runjson(ctx, out, pr, &o, wall)) != VG_EXIT_OK) return rc;
    if (failed) {
        cli_error("some series failed (messages above)");
        return VG_EXIT_RUNTIME;
    }
    if (missing) cli_warn("%d figure data file(s) could not be made", missing);
    if (bad_fig) cli_warn("%d figure(s) not rendered", bad_fig);
    return VG_EXIT_OK;
}
