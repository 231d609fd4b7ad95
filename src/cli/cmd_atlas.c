/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * vibrogas atlas: the marginal curve from simulation as one job. At every (alpha, xi*) point
 * a sweep (a coarse grid from 0.8 WKB to 1.05 exact, then bisection rounds, K seeds) locates
 * Delta_c; atlas.csv holds it with its error and the theory values, atlas.png shows them as
 * the paper's Fig. 1 does. Under mpirun the cases of each sweep go to the ranks (mpi.c).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "cli.h"
#include "cli_sweep.h"
#include "vibrogas/io.h"
#include "vibrogas/stability.h"
#include "vibrogas/sweep.h"

#define MAX_VALUES 64

static const char *const engine_names[] = {"dsmc", "md", NULL};

typedef struct atlas_args {
    const char *alphas, *xis, *out, *figdir;
    int engine, quiet, force, resume, no_dt_follow;
    size_t seeds, points, bisect;
    double t_max, t_block, ppc, nu;
    uint64_t seed;
    double alpha[MAX_VALUES], xi[MAX_VALUES];
    size_t n_alpha, n_xi;
    cli_opt opts[24];
    size_t n_opts;
} atlas_args;

static cli_opt *atlas_options(void *args, size_t *n_opts)
{
    atlas_args *a = args;
    a->seeds = 2;
    a->points = 6;
    a->bisect = 1;
    a->t_max = 2000.0;
    a->t_block = 25.0;
    a->ppc = 10.0;
    a->nu = 0.01;
    a->seed = 1;
    const cli_opt t[] = {
        {"alpha", 'a', CLI_STRING, &a->alphas, "A1,A2,...", "restitution coefficients (required)",
         CLI_ANY, 0, 0, NULL, 0},
        {"xi", 'x', CLI_STRING, &a->xis, "X1,X2,...", "xi_x* values (required)", CLI_ANY, 0, 0,
         NULL, 0},
        {"engine", 'e', CLI_CHOICE, &a->engine, "dsmc|md", "particle method (default dsmc)",
         CLI_ANY, 0, 0, engine_names, 0},
        {"seeds", 0, CLI_SIZE, &a->seeds, "K", "independent runs per Delta (default 2)",
         CLI_LO_CLOSED | CLI_HI_CLOSED, 1.0, 1000.0, NULL, 0},
        {"points", 0, CLI_SIZE, &a->points, "P",
         "coarse Delta values per point, 0.8 WKB .. 1.05 exact (default 6)",
         CLI_LO_CLOSED | CLI_HI_CLOSED, 2.0, 64.0, NULL, 0},
        {"bisect", 0, CLI_SIZE, &a->bisect, "R", "bisection rounds per point (default 1)",
         CLI_LO_CLOSED | CLI_HI_CLOSED, 0.0, 20.0, NULL, 0},
        {"t-max", 0, CLI_DOUBLE, &a->t_max, "T",
         "time cap per case, lambda_bar/v_b (default 2000; cases stop when steady)", CLI_LO_OPEN,
         0.0, 0.0, NULL, 0},
        {"t-block", 0, CLI_DOUBLE, &a->t_block, "T", "block length (default 25)", CLI_LO_OPEN, 0.0,
         0.0, NULL, 0},
        {"ppc", 0, CLI_DOUBLE, &a->ppc, "P", "DSMC particles per cell (default 10)", CLI_LO_CLOSED,
         1.0, 0.0, NULL, 0},
        {"nu", 0, CLI_DOUBLE, &a->nu, "NU", "MD area fraction (default 0.01)",
         CLI_LO_OPEN | CLI_HI_OPEN, 0.0, 0.7, NULL, 0},
        {"seed", 's', CLI_U64, &a->seed, "S", "base seed (default 1)", CLI_ANY, 0, 0, NULL, 0},
        {"no-dt-follow", 0, CLI_FLAG, &a->no_dt_follow, NULL,
         "DSMC plain steps of dt in every cell (the default of runs made before sub-steps were)",
         CLI_ANY, 0, 0, NULL, 0},
        {"figures", 0, CLI_STRING, &a->figdir, "DIR",
         "directory of atlas.gp (default: ./figures, else the source tree's or installed ones)",
         CLI_ANY, 0, 0, NULL, 0},
        {"out", 'o', CLI_STRING, &a->out, "DIR", "output directory (required)", CLI_ANY, 0, 0, NULL,
         0},
        {"quiet", 'q', CLI_FLAG, &a->quiet, NULL, "no progress on the terminal", CLI_ANY, 0, 0,
         NULL, 0},
        {"force", 0, CLI_FLAG, &a->force, NULL, "overwrite the results of a previous run in DIR",
         CLI_ANY, 0, 0, NULL, 0},
        {"resume", 0, CLI_FLAG, &a->resume, NULL,
         "continue an interrupted atlas in DIR (same options): finished cases are read back",
         CLI_ANY, 0, 0, NULL, 0},
    };
    _Static_assert(sizeof t / sizeof t[0] <= sizeof a->opts / sizeof a->opts[0], "atlas options");
    memcpy(a->opts, t, sizeof t);
    a->n_opts = sizeof t / sizeof t[0];
    *n_opts = a->n_opts;
    return a->opts;
}

/* "v1,v2,..." into @p v (at most MAX_VALUES, each in (lo, hi]); the count, or 0 after an error. */
static size_t parse_list(const char *name, const char *s, double lo, double hi, double *v)
{
    size_t n = 0;
    const char *q = s;
    for (;;) {
        char *end;
        double x = strtod(q, &end);
        if (end == q || !(x > lo && x <= hi) || n == MAX_VALUES || (*end && *end != ',')) {
            cli_error("--%s expects up to %d numbers in (%g, %g] separated by commas, got '%s'",
                      name, MAX_VALUES, lo, hi, s);
            return 0;
        }
        v[n++] = x;
        if (!*end) return n;
        q = end + 1;
    }
}

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* One row of atlas.csv. */
typedef struct atlas_row {
    double alpha, xi, lx, wkb, exact;
    vg_sweep_dc thr, fit;
    size_t cases;
    double cpu, wall;
    int ok;
} atlas_row;

/* The sweep plan of one point (its directory in @p dir, its grid in @p grid), and the theory
 * part of its row; 0 if the point has no marginal point in theory (skipped), 1 if planned, or
 * -1 after an error. */
static int atlas_plan(cli_ctx *ctx, atlas_args *a, double alpha, double xi, size_t k,
                      vg_sweep_plan *p, double *grid, char *dir, atlas_row *row)
{
    memset(row, 0, sizeof *row);
    row->alpha = alpha;
    row->xi = xi;
    row->wkb = row->exact = NAN;
    vg_stability_point w, e;
    if (vg_stability_point_eval(VG_STABILITY_VIBRATING, VG_STABILITY_WKB, xi, &w) != VG_OK ||
        vg_stability_point_eval(VG_STABILITY_VIBRATING, VG_STABILITY_EXACT, xi, &e) != VG_OK ||
        w.kase == VG_STABILITY_NONE || e.kase == VG_STABILITY_NONE) {
        cli_warn("alpha = %g, xi* = %g: no marginal point in theory; skipped", alpha, xi);
        return 0;
    }
    row->wkb = w.delta_c;
    row->exact = e.delta_c;
    *p = vg_sweep_plan_default();
    vg_sweep_case *c = &p->base;
    c->engine = (vg_sweep_engine)a->engine;
    c->alpha = alpha;
    c->nu = a->nu;
    c->lx = vg_sweep_lx_for_xi(c->engine, alpha, xi, a->nu);
    row->lx = c->lx;
    if (!isfinite(c->lx)) {
        cli_warn("alpha = %g: no reference state (a(alpha) <= 0); skipped", alpha);
        return 0;
    }
    c->t_max = a->t_max;
    c->t_block = a->t_block;
    c->ppc = c->engine == VG_SWEEP_DSMC ? a->ppc : 0.0;
    c->mx = c->engine == VG_SWEEP_MD ? 10 : 20;
    c->until_steady = 1;
    c->resume = a->resume;
    c->dt_follow = !a->no_dt_follow;
    c->stop = &cli_signal_flag;
    const double lo = 0.8 * fmin(w.delta_c, e.delta_c), hi = 1.05 * fmax(w.delta_c, e.delta_c);
    for (size_t i = 0; i < a->points; ++i)
        grid[i] = lo + (hi - lo) * (double)i / (double)(a->points - 1);
    p->deltas = grid;
    p->n_deltas = a->points;
    p->n_seeds = a->seeds;
    p->seed = a->seed + 7919 * k;
    p->bisect_rounds = a->bisect;
    p->case_dirs = 1;
    char name[128];
    snprintf(name, sizeof name, "a%.4f_xi%.4f", alpha, xi);
    if (vg_io_join(dir, 4096, a->out, name) != VG_OK || vg_io_mkdir_p(dir) != VG_OK ||
        cli_sweep_write_runjson(ctx, dir, p, xi) != VG_OK) {
        cli_error("%s", vg_errmsg());
        return -1;
    }
    p->dir = dir;
    return 1;
}

/* Every point's sweep as one job (vg_sweep_plans_run: the grids together, then each round of
 * bisection together, so that many ranks stay busy), then the rows. */
static int atlas_points(cli_ctx *ctx, atlas_args *a, atlas_row *rows, size_t n)
{
    vg_sweep_plan *plans = calloc(n, sizeof *plans);
    size_t *of = calloc(n, sizeof *of);
    double *grids = calloc(n * 64, sizeof *grids);
    char *dirs = calloc(n, 4096);
    vg_sweep_summary **s = calloc(n, sizeof *s);
    int rc = plans && of && grids && dirs && s ? VG_EXIT_OK : VG_EXIT_RUNTIME;
    size_t m = 0;
    for (size_t i = 0; i < n && rc == VG_EXIT_OK; ++i) {
        int k = atlas_plan(ctx, a, a->alpha[i / a->n_xi], a->xi[i % a->n_xi], i, &plans[m],
                           grids + 64 * m, dirs + 4096 * m, &rows[i]);
        if (k < 0) rc = VG_EXIT_RUNTIME;
        if (k > 0) of[m++] = i;
    }
    cli_sweep_progress_ctx pc = {"atlas", 0};
    if (rc == VG_EXIT_OK && m > 0) {
        if (!a->quiet)
            fprintf(stderr,
                    "vibrogas atlas: %zu points, %zu Delta values x %zu seeds each, then "
                    "%zu bisection round(s)\n",
                    m, a->points, a->seeds, a->bisect);
        if (!a->quiet && isatty(2)) {
            plans[0].monitor = cli_sweep_progress;
            plans[0].monitor_ctx = &pc;
        }
        ctx->mpi_dir = a->out;
        cli_mpi_plan(ctx, &plans[0]);
        const double ts = now();
        vg_status st = vg_sweep_plans_run(plans, m, s);
        cli_sweep_progress_end(&pc);
        if (st == VG_EINTR)
            rc = VG_EXIT_SIGNAL;
        else if (st != VG_OK) {
            cli_error("atlas: %s", vg_errmsg());
            rc = VG_EXIT_RUNTIME;
        }
        for (size_t q = 0; q < m && rc == VG_EXIT_OK; ++q) {
            atlas_row *row = &rows[of[q]];
            row->thr = s[q]->thr[1];
            row->fit = s[q]->pitchfork;
            row->cases = s[q]->n_cases;
            for (size_t i = 0; i < s[q]->n_cases; ++i)
                row->cpu += s[q]->results[i].cpu_seconds;
            row->wall = now() - ts;
            row->ok = 1;
        }
    } else if (rc != VG_EXIT_OK) {
        cli_error("out of memory");
    }
    for (size_t q = 0; s && q < m; ++q)
        vg_sweep_summary_free(s[q]);
    free(plans);
    free(of);
    free(grids);
    free(dirs);
    free(s);
    return rc;
}

/* atlas.csv: one row per point; Delta_c empty where the sweep did not bracket it. */
static int write_table(const char *out, const atlas_row *rows, size_t n)
{
    char path[4096];
    vg_afile *af = NULL;
    if (vg_io_join(path, sizeof path, out, "atlas.csv") != VG_OK ||
        vg_afile_open(path, &af) != VG_OK) {
        cli_error("%s", vg_errmsg());
        return VG_EXIT_RUNTIME;
    }
    FILE *fp = vg_afile_stream(af);
    fprintf(fp, "alpha,xi_star,lx,delta_c_wkb,delta_c_exact,delta_c,err,delta_c_fit,err_fit,"
                "cases,cpu_seconds,wall_seconds\n");
    for (size_t i = 0; i < n; ++i) {
        const atlas_row *r = &rows[i];
        fprintf(fp, "%.17g,%.17g,%.17g,%.17g,%.17g,", r->alpha, r->xi, r->lx, r->wkb, r->exact);
        if (r->ok && r->thr.found)
            fprintf(fp, "%.17g,%.17g,", r->thr.value, r->thr.err);
        else
            fprintf(fp, ",,");
        if (r->ok && r->fit.found)
            fprintf(fp, "%.17g,%.17g,", r->fit.value, r->fit.err);
        else
            fprintf(fp, ",,");
        fprintf(fp, "%zu,%.6g,%.6g\n", r->cases, r->cpu, r->wall);
    }
    if (vg_afile_commit(af) != VG_OK) {
        cli_error("%s", vg_errmsg());
        return VG_EXIT_RUNTIME;
    }
    return VG_EXIT_OK;
}

/* DIR/run.json: provenance, parameters, units (written last: the atlas is complete). */
static int write_runjson(const cli_ctx *ctx, const atlas_args *a, double wall)
{
    char path[4096];
    vg_afile *af = NULL;
    if (vg_io_join(path, sizeof path, a->out, "run.json") != VG_OK ||
        vg_afile_open(path, &af) != VG_OK) {
        cli_error("%s", vg_errmsg());
        return VG_EXIT_RUNTIME;
    }
    vg_json j;
    vg_json_begin(&j, vg_afile_stream(af));
    vg_json_provenance(&j, ctx->argc, ctx->argv);
    vg_json_str(&j, "command", "atlas");
    vg_json_object(&j, "parameters");
    vg_json_str(&j, "engine", engine_names[a->engine]);
    vg_json_str(&j, "alpha", a->alphas);
    vg_json_str(&j, "xi_star", a->xis);
    vg_json_int(&j, "seeds", (long long)a->seeds);
    vg_json_int(&j, "points", (long long)a->points);
    vg_json_int(&j, "bisect", (long long)a->bisect);
    vg_json_num(&j, "t_max", a->t_max);
    vg_json_num(&j, "t_block", a->t_block);
    vg_json_u64(&j, "seed", a->seed);
    vg_json_bool(&j, "dt_follow", !a->no_dt_follow);
    vg_json_int(&j, "ranks", ctx->mpi_size);
    vg_json_close(&j);
    vg_json_num(&j, "wall_seconds", wall);
    vg_json_object(&j, "units");
    vg_json_str(&j, "atlas.csv",
                "delta_c, err: L_y/L_x; lx: lambda_bar (DSMC) or sigma (MD); cpu_seconds, "
                "wall_seconds: s; times of the cases: lambda_bar/v_b");
    vg_json_close(&j);
    vg_json_end(&j);
    if (vg_afile_commit(af) != VG_OK) {
        cli_error("%s", vg_errmsg());
        return VG_EXIT_RUNTIME;
    }
    return VG_EXIT_OK;
}

/* atlas.png by gnuplot (if installed) from atlas.gp. */
static void render(const atlas_args *a)
{
    static const char *const dirs[] = {"figures", VG_FIGURES_SOURCE, VG_FIGURES_INSTALLED};
    char gp[4200], cmd[9000];
    const char *fd = a->figdir;
    for (size_t i = 0; !fd && i < sizeof dirs / sizeof dirs[0]; ++i) {
        snprintf(gp, sizeof gp, "%s/atlas.gp", dirs[i]);
        if (vg_io_exists(gp)) fd = dirs[i];
    }
    snprintf(gp, sizeof gp, "%s/atlas.gp", fd ? fd : "figures");
    if (system("gnuplot --version >/dev/null 2>&1") != 0) {
        cli_warn("gnuplot not found: atlas.csv written, no atlas.png");
        return;
    }
    snprintf(cmd, sizeof cmd, "gnuplot -c '%s' '%s' 2>/dev/null", gp, a->out);
    if (!vg_io_exists(gp) || system(cmd) != 0) cli_warn("atlas.png not rendered (%s)", gp);
}

static int atlas_run(cli_ctx *ctx, void *args, int argc, char **argv)
{
    atlas_args *a = args;
    (void)argc;
    (void)argv;
    if (!a->alphas || !a->xis || !a->out) {
        cli_error("--alpha, --xi and -o DIR are required (see 'vibrogas atlas --help')");
        return VG_EXIT_USAGE;
    }
    if (!(a->n_alpha = parse_list("alpha", a->alphas, 0.0, 1.0, a->alpha)) ||
        !(a->n_xi = parse_list("xi", a->xis, 0.0, 5.0, a->xi)))
        return VG_EXIT_USAGE;
    if (a->resume && a->force) {
        cli_error("--force and --resume exclude each other");
        return VG_EXIT_USAGE;
    }
    int rc = a->resume ? cli_prepare_resume(a->out) : cli_prepare_outdir(ctx, a->out, a->force);
    if (rc != VG_EXIT_OK) return rc;
    cli_signals_install();
    const size_t n = a->n_alpha * a->n_xi;
    atlas_row *rows = calloc(n, sizeof *rows);
    if (!rows) {
        cli_error("out of memory");
        return VG_EXIT_RUNTIME;
    }
    const double t0 = now();
    rc = atlas_points(ctx, a, rows, n);
    if (rc == VG_EXIT_SIGNAL)
        cli_error("interrupted: finished cases and checkpoints are in '%s'; continue with the "
                  "same command and --resume",
                  a->out);
    if (rc == VG_EXIT_OK && (rc = write_table(a->out, rows, n)) == VG_EXIT_OK) {
        render(a);
        rc = write_runjson(ctx, a, now() - t0);
        if (!a->quiet)
            for (size_t i = 0; i < n; ++i)
                fprintf(stderr, "alpha %.3f  xi* %.4f  WKB %.3f  exact %.3f  sim %s%.3f +- %.3f\n",
                        rows[i].alpha, rows[i].xi, rows[i].wkb, rows[i].exact,
                        rows[i].thr.found ? "" : "(not bracketed) ",
                        rows[i].thr.found ? rows[i].thr.value : NAN,
                        rows[i].thr.found ? rows[i].thr.err : NAN);
    }
    free(rows);
    return rc;
}

int cmd_atlas(cli_ctx *ctx, int argc, char **argv)
{
    static const cli_spec spec = {
        sizeof(atlas_args), atlas_options, atlas_run,
        "--alpha A1,A2,... --xi X1,X2,... [--engine dsmc|md] [--seeds K] [--bisect R] -o DIR",
        "The marginal curve from simulation as one job (docs/cluster.md): at every (alpha, xi*)\n"
        "a sweep of --points Delta values from 0.8 WKB to 1.05 exact, K seeds, --bisect rounds\n"
        "inside the 10x-floor bracket, cases stopped when steady, locates Delta_c\n"
        "(docs/reproduction.md). Writes DIR/a<alpha>_xi<xi>/ (each point's sweep),\n"
        "DIR/atlas.csv (alpha, xi*, L_x, WKB, exact, Delta_c and its error, pitchfork fit,\n"
        "cases, CPU seconds; wall seconds of the whole job) and DIR/atlas.png. The grids of all\n"
        "points run as one batch, then each bisection round; under mpirun on the ranks."};
    return cli_main(ctx, &spec, argc, argv);
}
