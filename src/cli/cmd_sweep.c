/* SPDX-License-Identifier: GPL-3.0-or-later */
/* vibrogas sweep: |f1| vs Delta with DSMC or MD, cases in parallel, and Delta_c estimates. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "cli_sweep.h"
#include "vibrogas/io.h"
#include "vibrogas/sweep.h"
#include "vibrogas/transport.h"

static const char *const engine_names[] = {"dsmc", "md", NULL};
static const char *const init_names[] = {"uniform", "refstate", NULL};
static const char *const hysteresis_names[] = {"none", "up", "down", NULL};

void cli_sweep_print(FILE *fp, const vg_sweep_summary *s)
{
    fprintf(fp, "xi_x* = %.4f   (WKB Delta_c = %.4g, exact = %.4g)\n", s->xi_star, s->wkb,
            s->exact);
    fprintf(fp, "%8s %12s %12s %12s %8s %12s %6s\n", "Delta", "|f1|", "err", "floor", "ratio",
            "steady_t", "steady");
    for (size_t i = 0; i < s->n_points; ++i) {
        const vg_sweep_point *p = &s->points[i];
        fprintf(fp, "%8.4f %12.4e %12.4e %12.4e %8.2f %12.1f %3d/%d\n", p->delta, p->f1, p->f1_err,
                p->noise_floor, p->f1 / p->noise_floor, s->steady_time[i], s->n_steady[i],
                s->n_ok[i]);
    }
    fprintf(fp, "reference floor (median floor of the points below 3x their floor) = %.3e\n",
            s->ref_floor);
    static const double f[3] = {5, 10, 20};
    for (int i = 0; i < 3; ++i) {
        if (s->thr[i].found)
            fprintf(fp, "Delta_c (|f1| = %2.0fx reference floor) = %.4f +- %.4f  [%g, %g]\n", f[i],
                    s->thr[i].value, s->thr[i].err, s->thr[i].lo, s->thr[i].hi);
        else
            fprintf(fp, "Delta_c (|f1| = %2.0fx floor): not bracketed by the Delta range\n", f[i]);
    }
    if (s->pitchfork.found)
        fprintf(fp, "Delta_c (pitchfork fit, %zu points) = %.4f +- %.4f\n", s->pitchfork.n_used,
                s->pitchfork.value, s->pitchfork.err);
    else if (s->pitchfork.n_used >= 2)
        fprintf(fp,
                "Delta_c (pitchfork fit, %zu points in [%g, %g]): no estimate (%s; a saturated "
                "branch)\n",
                s->pitchfork.n_used, s->pitchfork.lo, s->pitchfork.hi,
                s->pitchfork.slope > 0.0 ? "root outside the Delta values measured, or an error "
                                           "larger than it"
                                         : "|f1|^2 does not rise");
    else
        fprintf(fp, "Delta_c (pitchfork fit): fewer than 2 points above 3x floor\n");
    if (!s->rate) return;
    int any = 0;
    for (size_t i = 0; i < s->n_points; ++i)
        any |= s->n_rate[i] > 0;
    if (!any) return;
    fprintf(fp, "%8s %12s %12s %6s   (q = 1 rate, v_b/lambda_bar)\n", "Delta", "rate", "err",
            "seeds");
    for (size_t i = 0; i < s->n_points; ++i)
        fprintf(fp, "%8.4f %12.4e %12.4e %6d\n", s->points[i].delta, s->rate[i], s->rate_err[i],
                s->n_rate[i]);
    if (s->lin.found)
        fprintf(fp, "Delta_lin (zero of the fitted rate, %zu points) = %.4f +- %.4f\n",
                s->lin.n_used, s->lin.value, s->lin.err);
    else
        fprintf(fp, "Delta_lin: the fitted rate has no zero inside the Delta range (or fewer "
                    "than 3 points with a rate)\n");
}

static void hms(char *b, size_t cap, double s)
{
    if (!(s >= 0.0) || !isfinite(s)) {
        snprintf(b, cap, "?");
    } else if (s < 60.0) {
        snprintf(b, cap, "%.0fs", s);
    } else if (s < 3600.0) {
        snprintf(b, cap, "%.0fm%02.0fs", floor(s / 60.0), fmod(s, 60.0));
    } else {
        snprintf(b, cap, "%.0fh%02.0fm", floor(s / 3600.0), fmod(s / 60.0, 60.0));
    }
}

void cli_sweep_progress(const vg_sweep_progress *p, void *ctx)
{
    cli_sweep_progress_ctx *c = ctx;
    char el[32], eta[32];
    hms(el, sizeof el, p->elapsed);
    if (p->done > 0) {
        /* cases run side by side: the batch so far has taken elapsed for done cases */
        hms(eta, sizeof eta, p->elapsed / (double)p->done * (double)(p->total - p->done));
    } else {
        snprintf(eta, sizeof eta, "?");
    }
    fprintf(stderr,
            "\r%s%s%s%zu/%zu cases done, %zu running, Delta %.4g %s, %s elapsed, ETA %s\033[K",
            c->label ? c->label : "", c->label ? ": " : "", p->batch ? "refinement: " : "", p->done,
            p->total, p->running, p->delta, p->finished ? "finished" : "started", el, eta);
    fflush(stderr);
    c->shown = 1;
}

void cli_sweep_progress_end(cli_sweep_progress_ctx *c)
{
    if (c->shown) fputc('\n', stderr);
    c->shown = 0;
}

vg_status cli_sweep_write_runjson(const cli_ctx *ctx, const char *dir, const vg_sweep_plan *p,
                                  double xi)
{
    char path[4096];
    vg_status st = vg_io_join(path, sizeof path, dir, "run.json");
    if (st != VG_OK) return st;
    vg_afile *af = NULL;
    if ((st = vg_afile_open(path, &af)) != VG_OK) return st;
    vg_json j;
    vg_json_begin(&j, vg_afile_stream(af));
    vg_json_provenance(&j, ctx->argc, ctx->argv);
    const vg_sweep_case *c = &p->base;
    vg_json_object(&j, "parameters");
    vg_json_str(&j, "engine", c->engine == VG_SWEEP_MD ? "md" : "dsmc");
    vg_json_num(&j, "alpha", c->alpha);
    vg_json_num(&j, "lx", c->lx);
    vg_json_str(&j, "lx_unit", c->engine == VG_SWEEP_MD ? "sigma" : "lambda_bar");
    vg_json_num(&j, "nu", c->engine == VG_SWEEP_MD ? c->nu : NAN);
    vg_json_num(&j, "xi_star", xi);
    vg_json_num(&j, "delta_min", p->delta_min);
    vg_json_num(&j, "delta_max", p->delta_max);
    vg_json_num(&j, "delta_step", p->delta_step);
    if (p->deltas) {
        vg_json_array(&j, "deltas");
        for (size_t i = 0; i < p->n_deltas; ++i)
            vg_json_num(&j, NULL, p->deltas[i]);
        vg_json_close(&j);
    }
    vg_json_int(&j, "seeds", (long long)p->n_seeds);
    vg_json_u64(&j, "seed", p->seed);
    vg_json_int(&j, "bisect_rounds", (long long)p->bisect_rounds);
    vg_json_int(&j, "bisect_points", (long long)p->bisect_points);
    if (p->hysteresis) vg_json_str(&j, "hysteresis", p->hysteresis > 0 ? "up" : "down");
    vg_json_int(&j, "particles", (long long)c->n_particles);
    vg_json_num(&j, "ppc", c->ppc);
    vg_json_num(&j, "dt_frac", c->dt_frac);
    vg_json_num(&j, "cell_frac", c->cell_frac);
    vg_json_bool(&j, "subcells", c->subcells);
    vg_json_bool(&j, "dt_follow", c->dt_follow);
    vg_json_num(&j, "enskog_nu", c->enskog_nu);
    vg_json_int(&j, "bins_x", (long long)c->mx);
    vg_json_num(&j, "strip_lo", c->strip_lo);
    vg_json_num(&j, "strip_hi", c->strip_hi);
    vg_json_num(&j, "t_max", c->t_max);
    vg_json_num(&j, "t_block", c->t_block);
    vg_json_num(&j, "t_sample", c->t_sample);
    vg_json_bool(&j, "until_steady", c->until_steady);
    vg_json_int(&j, "min_blocks", (long long)c->min_blocks);
    vg_json_num(&j, "target_err", c->target_err);
    vg_json_str(&j, "init", c->init_refstate ? "refstate" : "uniform");
    vg_json_num(&j, "stop_f1", c->stop_f1);
    vg_json_bool(&j, "rates", c->rates);
    vg_json_bool(&j, "series", c->series);
    vg_json_int(&j, "threads", vg_max_threads());
    vg_json_close(&j);
    vg_json_object(&j, "units");
    vg_json_str(&j, "delta", "L_y/L_x");
    vg_json_str(&j, "f1", "dimensionless (DCT-II amplitude of rho_bar, docs/reproduction.md)");
    vg_json_str(&j, "f1_err", "standard error of f1 from time blocks (and seeds)");
    vg_json_str(
        &j, "noise_floor",
        "expected |f1| of noise: max of sqrt(2/pi) rms(f_q, q >= my/2) and sqrt(2/pi) f1_err");
    vg_json_str(&j, "steady_time", "lambda_bar/v_b");
    vg_json_str(&j, "samples", "snapshots after the transient, summed over seeds");
    vg_json_str(&j, "fields.csv", "x, y in lambda_bar; n in n_bar; T in m v_b^2");
    if (c->rates) vg_json_str(&j, "rate", "v_b/lambda_bar (f1 ~ exp(rate t))");
    if (c->series)
        vg_json_str(&j, "series.csv",
                    "t in lambda_bar/v_b (block end); f1, noise "
                    "dimensionless (noise: block harmonics)");
    vg_json_close(&j);
    vg_json_end(&j);
    return vg_afile_commit(af);
}

/* The options of vibrogas sweep: a plan and what resolves it. */
typedef struct sweep_args {
    vg_sweep_plan p;
    int engine, quiet, force, hysteresis, no_dt_follow;
    double xi;
    cli_range delta;
    const char *out, *deltas;
    double list[256];
    cli_opt opts[48];
    size_t n_opts;
} sweep_args;

/* The option table (pointing into @p a) with its defaults. */
static cli_opt *sweep_options(void *args, size_t *n_opts)
{
    sweep_args *a = args;
    memset(a, 0, sizeof *a);
    a->p = vg_sweep_plan_default();
    a->engine = VG_SWEEP_DSMC;
    const cli_opt t[] = {
        {"engine", 'e', CLI_CHOICE, &a->engine, "dsmc|md", "particle method (default dsmc)",
         CLI_ANY, 0, 0, engine_names, 0},
        {"alpha", 'a', CLI_DOUBLE, &a->p.base.alpha, "A", "restitution coefficient (default 0.95)",
         CLI_LO_OPEN | CLI_HI_CLOSED, 0.0, 1.0, NULL, 0},
        {"xi", 'x', CLI_DOUBLE, &a->xi, "X",
         "xi_x* = sqrt(a) Lx/lambda_bar; sets Lx (DSMC) or Lx at the given --nu (MD)",
         CLI_LO_OPEN | CLI_HI_CLOSED, 0.0, 20.0, NULL, 0},
        {"lx", 0, CLI_DOUBLE, &a->p.base.lx, "LX",
         "Lx in lambda_bar (DSMC, default 10) or sigma (MD)", CLI_LO_OPEN, 0.0, 0.0, NULL, 0},
        {"nu", 0, CLI_DOUBLE, &a->p.base.nu, "NU", "MD area fraction (default 0.01)",
         CLI_LO_OPEN | CLI_HI_OPEN, 0.0, 0.9, NULL, 0},
        {"delta", 'd', CLI_STEPS, &a->delta, "MIN:MAX:STEP", "aspect ratios Ly/Lx (required)",
         CLI_LO_OPEN, 0.0, 0.0, NULL, 0},
        {"deltas", 0, CLI_STRING, &a->deltas, "D1,D2,...",
         "explicit aspect ratios instead of --delta (at most 256)", CLI_ANY, 0, 0, NULL, 0},
        {"seeds", 0, CLI_SIZE, &a->p.n_seeds, "K", "independent runs per Delta (default 1)",
         CLI_LO_CLOSED, 1.0, 0.0, NULL, 0},
        {"seed", 0, CLI_U64, &a->p.seed, "S", "base seed; case seeds derive from it (default 1)",
         CLI_ANY, 0, 0, NULL, 0},
        {"out", 'o', CLI_STRING, &a->out, "DIR", "output directory (required)", CLI_ANY, 0, 0, NULL,
         0},
        {"particles", 'N', CLI_SIZE, &a->p.base.n_particles, "N",
         "DSMC simulated particles (default: ppc x cells)", CLI_ANY, 0, 0, NULL, 0},
        {"ppc", 0, CLI_DOUBLE, &a->p.base.ppc, "P",
         "DSMC particles per cell (default: engine's, 20)", CLI_LO_CLOSED, 0.0, 0.0, NULL, 0},
        {"dt-frac", 0, CLI_DOUBLE, &a->p.base.dt_frac, "F",
         "DSMC dt / smallest mean free time (default: engine's, 0.2)", CLI_LO_CLOSED, 0.0, 0.0,
         NULL, 0},
        {"cell-frac", 0, CLI_DOUBLE, &a->p.base.cell_frac, "F",
         "DSMC cell / smallest mean free path (default: engine's, 1/3)", CLI_LO_CLOSED, 0.0, 0.0,
         NULL, 0},
        {"subcells", 0, CLI_FLAG, &a->p.base.subcells, NULL,
         "DSMC collision partners from sub-cells where a cell is wider than half the local mean "
         "free path",
         CLI_ANY, 0, 0, NULL, 0},
        {"dt-follow", 0, CLI_FLAG, &a->p.base.dt_follow, NULL,
         "DSMC sub-steps in the cells whose collision rate needs them (the default)", CLI_ANY, 0, 0,
         NULL, 0},
        {"no-dt-follow", 0, CLI_FLAG, &a->no_dt_follow, NULL,
         "DSMC plain steps of dt in every cell (the default of sweeps made before sub-steps "
         "were)",
         CLI_ANY, 0, 0, NULL, 0},
        {"enskog", 0, CLI_DOUBLE, &a->p.base.enskog_nu, "NU",
         "DSMC of the Enskog equation, disks at area fraction NU of the mean density (excluded "
         "volume; one thread per case)",
         CLI_LO_OPEN | CLI_HI_CLOSED, 0.0, 0.6, NULL, 0},
        {"bins", 0, CLI_SIZE, &a->p.base.mx, "MX",
         "sampling bins along x (default 20); along y round(MX Delta)", CLI_LO_CLOSED, 4.0, 0.0,
         NULL, 0},
        {"strip-lo", 0, CLI_DOUBLE, &a->p.base.strip_lo, "F",
         "rho_bar strip start, fraction of Lx (default 0.75)", CLI_LO_CLOSED | CLI_HI_OPEN, 0.0,
         1.0, NULL, 0},
        {"strip-hi", 0, CLI_DOUBLE, &a->p.base.strip_hi, "F", "rho_bar strip end (default 1)",
         CLI_LO_OPEN | CLI_HI_CLOSED, 0.0, 1.0, NULL, 0},
        {"t-max", 0, CLI_DOUBLE, &a->p.base.t_max, "T",
         "time cap per case, lambda_bar/v_b (default 2000)", CLI_LO_OPEN, 0.0, 0.0, NULL, 0},
        {"t-block", 0, CLI_DOUBLE, &a->p.base.t_block, "T",
         "block length, lambda_bar/v_b (default 25)", CLI_LO_OPEN, 0.0, 0.0, NULL, 0},
        {"t-sample", 0, CLI_DOUBLE, &a->p.base.t_sample, "T",
         "sampling interval, lambda_bar/v_b (default 0.5)", CLI_LO_OPEN, 0.0, 0.0, NULL, 0},
        {"until-steady", 0, CLI_FLAG, &a->p.base.until_steady, NULL,
         "stop each case when steady with enough samples (cap --t-max)", CLI_ANY, 0, 0, NULL, 0},
        {"min-blocks", 0, CLI_SIZE, &a->p.base.min_blocks, "B",
         "--until-steady: blocks needed after the transient (default 20)", CLI_LO_CLOSED, 2.0, 0.0,
         NULL, 0},
        {"target-err", 0, CLI_DOUBLE, &a->p.base.target_err, "E",
         "--until-steady: stop when f1_err <= E (default 1e-3) or |f1| >= 5 f1_err", CLI_LO_OPEN,
         0.0, 0.0, NULL, 0},
        {"bisect", 0, CLI_SIZE, &a->p.bisect_rounds, "R",
         "refine Delta_c: R rounds inside the 10x-floor bracket (default 0)", CLI_ANY, 0, 0, NULL,
         0},
        {"bisect-points", 0, CLI_SIZE, &a->p.bisect_points, "P",
         "new Delta values per refinement round (default 2)", CLI_LO_CLOSED, 1.0, 0.0, NULL, 0},
        {"init", 0, CLI_CHOICE, &a->p.base.init_refstate, "uniform|refstate",
         "initial state: uniform gas (DSMC; MD: a lattice; default) or the NS reference state",
         CLI_ANY, 0, 0, init_names, 0},
        {"stop-f1", 0, CLI_DOUBLE, &a->p.base.stop_f1, "F",
         "stop a case once 3 consecutive blocks have |f1| >= F and >= 5x their noise (default 0: "
         "never)",
         CLI_LO_CLOSED | CLI_HI_OPEN, 0.0, 1.0, NULL, 0},
        {"rates", 0, CLI_FLAG, &a->p.base.rates, NULL,
         "measure the q = 1 rate per case (growth through [3 noise, --stop-f1 or 0.1], else "
         "autocorrelation damping) and its zero Delta_lin; writes DIR/rates.csv",
         CLI_ANY, 0, 0, NULL, 0},
        {"hysteresis", 0, CLI_CHOICE, &a->hysteresis, "none|up|down",
         "run the Delta values in increasing (up) or decreasing (down) order, one chain per seed, "
         "each case from the final state of the one before it (implies --case-dirs)",
         CLI_ANY, 0, 0, hysteresis_names, 0},
        {"series", 0, CLI_FLAG, &a->p.base.series, NULL,
         "write the f1 block series of every case to DIR/series.csv", CLI_ANY, 0, 0, NULL, 0},
        {"quiet", 'q', CLI_FLAG, &a->quiet, NULL, "no progress line on the terminal", CLI_ANY, 0, 0,
         NULL, 0},
        {"force", 0, CLI_FLAG, &a->force, NULL, "overwrite the results of a previous run in DIR",
         CLI_ANY, 0, 0, NULL, 0},
        {"case-dirs", 0, CLI_FLAG, &a->p.case_dirs, NULL,
         "keep DIR/cases/d<Delta>_s<k>/ (fields.csv, blocks.csv, rhobar.csv; with checkpoints, "
         "so that --resume can continue)",
         CLI_ANY, 0, 0, NULL, 0},
        {"resume", 0, CLI_FLAG, &a->p.base.resume, NULL,
         "continue the sweep in -o DIR (run with --case-dirs and the same options): finished "
         "cases are read back, interrupted ones continue from their checkpoint",
         CLI_ANY, 0, 0, NULL, 0},
    };
    _Static_assert(sizeof t / sizeof t[0] <= sizeof a->opts / sizeof a->opts[0], "sweep options");
    memcpy(a->opts, t, sizeof t);
    a->n_opts = sizeof t / sizeof t[0];
    *n_opts = a->n_opts;
    return a->opts;
}

/* The plan from the options: Delta values, box, checks, the output (or resumed) directory. */
static int sweep_resolve(cli_ctx *ctx, sweep_args *a)
{
    int rc;
    if (cli_given(a->opts, a->n_opts, "delta") == (a->deltas != NULL) || !a->out) {
        cli_error("one of --delta and --deltas, and -o DIR, are required (see 'vibrogas sweep "
                  "--help')");
        return VG_EXIT_USAGE;
    }
    if (a->deltas) {
        size_t n = 0;
        const char *q = a->deltas;
        for (;;) {
            char *end;
            double v = strtod(q, &end);
            if (end == q || !(v > 0.0 && isfinite(v)) || n == 256 || (*end && *end != ',')) {
                cli_error("--deltas expects up to 256 positive numbers separated by commas, got "
                          "'%s'",
                          a->deltas);
                return VG_EXIT_USAGE;
            }
            a->list[n++] = v;
            if (!*end) break;
            q = end + 1;
        }
        a->p.deltas = a->list;
        a->p.n_deltas = n;
    }
    int xi_seen = cli_given(a->opts, a->n_opts, "xi"),
        lx_seen = cli_given(a->opts, a->n_opts, "lx");
    if (xi_seen && lx_seen) {
        cli_error("give --xi or --lx, not both");
        return VG_EXIT_USAGE;
    }
    a->p.base.engine = (vg_sweep_engine)a->engine;
    if (a->no_dt_follow) {
        if (cli_given(a->opts, a->n_opts, "dt-follow")) {
            cli_error("--dt-follow and --no-dt-follow exclude each other");
            return VG_EXIT_USAGE;
        }
        a->p.base.dt_follow = 0;
    }
    if (a->engine == VG_SWEEP_MD && cli_given(a->opts, a->n_opts, "enskog")) {
        cli_error("--enskog is a DSMC option (MD disks have their excluded volume already)");
        return VG_EXIT_USAGE;
    }
    if (a->engine == VG_SWEEP_MD && !xi_seen && !lx_seen) a->p.base.lx = 100.0;
    if (xi_seen) {
        a->p.base.lx =
            vg_sweep_lx_for_xi((vg_sweep_engine)a->engine, a->p.base.alpha, a->xi, a->p.base.nu);
        if (!isfinite(a->p.base.lx)) {
            cli_error("no reference state at alpha = %g (a(alpha) <= 0)", a->p.base.alpha);
            return VG_EXIT_USAGE;
        }
    }
    if (!(a->p.base.strip_lo < a->p.base.strip_hi)) {
        cli_error("--strip-lo must be below --strip-hi, got %g and %g", a->p.base.strip_lo,
                  a->p.base.strip_hi);
        return VG_EXIT_USAGE;
    }
    a->p.hysteresis = a->hysteresis == 1 ? 1 : a->hysteresis == 2 ? -1 : 0;
    if (a->p.hysteresis) {
        if (a->p.bisect_rounds) {
            cli_error("--hysteresis follows one branch: no --bisect");
            return VG_EXIT_USAGE;
        }
        a->p.case_dirs = 1;
    }
    a->p.delta_min = a->delta.min;
    a->p.delta_max = a->delta.max;
    a->p.delta_step = a->delta.n > 1 ? a->delta.step : 1.0;
    a->p.dir = a->out;
    if (a->p.base.resume) {
        /* The directory of an earlier run of the same sweep: its cases are reused. */
        if (a->force) {
            cli_error("--force and --resume exclude each other");
            return VG_EXIT_USAGE;
        }
        a->p.case_dirs = 1;
        if ((rc = cli_prepare_resume(a->out)) != VG_EXIT_OK) return rc;
    } else if ((rc = cli_prepare_outdir(ctx, a->out, a->force)) != VG_EXIT_OK) {
        return rc;
    }
    return VG_EXIT_OK;
}

/* Runs the resolved plan and prints its table. */
static int sweep_execute(cli_ctx *ctx, sweep_args *a)
{
    double xs = vg_sweep_case_xi(&a->p.base);
    if (cli_sweep_write_runjson(ctx, a->out, &a->p, xs) != VG_OK) {
        cli_error("%s", vg_errmsg());
        return VG_EXIT_RUNTIME;
    }
    /* SIGINT/SIGTERM: every running case checkpoints at the end of its current block and
     * stops; cases not started are left for --resume. */
    cli_signals_install();
    a->p.base.stop = &cli_signal_flag;
    cli_sweep_progress_ctx pc = {NULL, 0};
    if (!a->quiet && isatty(2)) {
        a->p.monitor = cli_sweep_progress;
        a->p.monitor_ctx = &pc;
    }
    vg_sweep_summary *s = NULL;
    ctx->mpi_dir = a->out;
    cli_mpi_plan(ctx, &a->p);
    vg_status st = vg_sweep_plan_run(&a->p, &s);
    cli_sweep_progress_end(&pc);
    if (st == VG_EINTR) {
        if (a->p.case_dirs)
            cli_error("interrupted: finished cases and checkpoints are in '%s'; continue with "
                      "the same command and --resume",
                      a->out);
        else
            cli_error("interrupted (without --case-dirs nothing can be resumed)");
        vg_sweep_summary_free(s);
        return VG_EXIT_SIGNAL;
    }
    if (st != VG_OK) {
        cli_error("sweep: %s", vg_errmsg());
        vg_sweep_summary_free(s);
        return VG_EXIT_RUNTIME;
    }
    cli_sweep_print(stdout, s);
    size_t bad = 0;
    for (size_t i = 0; i < s->n_cases; ++i)
        bad += s->results[i].status != VG_OK;
    vg_sweep_summary_free(s);
    if (bad) {
        cli_error("%zu of the cases failed (status in %s/cases.csv)", bad, a->out);
        return VG_EXIT_RUNTIME;
    }
    return VG_EXIT_OK;
}

static int sweep_main(cli_ctx *ctx, void *args, int argc, char **argv)
{
    (void)argc;
    (void)argv;
    sweep_args *a = args;
    int rc = sweep_resolve(ctx, a);
    return rc == VG_EXIT_OK ? sweep_execute(ctx, a) : rc;
}

int cmd_sweep(cli_ctx *ctx, int argc, char **argv)
{
    static const cli_spec spec = {
        sizeof(sweep_args), sweep_options, sweep_main,
        "--engine dsmc|md --alpha A (--xi X | --lx LX [--nu NU]) --delta MIN:MAX:STEP "
        "[--seeds K] -o DIR",
        "Runs one DSMC or MD case per aspect ratio Delta = Ly/Lx (and per seed), all cases in\n"
        "parallel (OpenMP, one engine per case), measures |f1| of rho_bar(y) after the detected\n"
        "transient, its error and noise floor (docs/reproduction.md), and estimates Delta_c by "
        "the\n"
        "paper's criterion (|f1| = 10x floor; 5x and 20x too) and by a pitchfork fit\n"
        "|f1|^2 ~ (Delta - Delta_c). Times are in lambda_bar/v_b for both engines. Writes\n"
        "DIR/sweep.csv, DIR/cases.csv, DIR/delta_c.json and DIR/run.json."};
    return cli_main(ctx, &spec, argc, argv);
}
