/* SPDX-License-Identifier: GPL-3.0-or-later */
/* vibrogas dsmc: run the DSMC engine, sample fields and energy series, write a run directory. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "vibrogas/dsmc.h"
#include "vibrogas/engine.h"
#include "vibrogas/io.h"
#include "vibrogas/run.h"
#include "vibrogas/sample.h"
#include "vibrogas/transport.h"

static const char *const sonine_names[] = {"full", "maxwell", NULL};
static const char *const init_names[] = {"uniform", "refstate", NULL};

/* The accuracy diagnostics of the sampled fields (docs/dsmc.md). */
typedef struct run_totals {
    double max_cell_over_lambda, max_dt_over_tau, max_n;
} run_totals;

static void write_units(vg_json *j, const char *vu)
{
    char t_unit[64], v_unit[64];
    snprintf(t_unit, sizeof t_unit, "m %s^2", vu);
    snprintf(v_unit, sizeof v_unit, "%s", vu);
    vg_json_object(j, "units");
    vg_json_str(j, "length", "lambda_bar (mean free path at the mean density)");
    vg_json_str(j, "mass", "m (particle mass) = 1");
    vg_json_str(j, "velocity", v_unit);
    vg_json_str(j, "time", "lambda_bar / velocity unit");
    vg_json_str(j, "cpu_seconds", "s: CPU time of the process that wrote this file, all threads");
    vg_json_str(
        j, "virial",
        "lambda_bar x velocity unit: sum over pair collisions of sigma (1 + alpha)/2 |g . n| "
        "(simulated pairs)");
    vg_json_str(j, "collisional_pressure_over_nbar",
                "m (velocity unit)^2: virial / (2 t N), the collisional part of p / n_bar");
    vg_json_object(j, "fields.csv");
    vg_json_str(j, "x", "lambda_bar (bin centre)");
    vg_json_str(j, "y", "lambda_bar (bin centre)");
    vg_json_str(j, "n", "n / n_bar (time-averaged bin count over its mean)");
    vg_json_str(j, "T", t_unit);
    vg_json_str(j, "Tx", t_unit);
    vg_json_str(j, "Ty", t_unit);
    vg_json_str(j, "ux", v_unit);
    vg_json_str(j, "uy", v_unit);
    vg_json_close(j);
    vg_json_object(j, "timeseries.csv");
    vg_json_str(j, "t", "lambda_bar / velocity unit");
    vg_json_str(j, "kinetic_energy",
                "m (velocity unit)^2, total over all simulated particles, so T = "
                "kinetic_energy / N in 2D");
    vg_json_str(j, "wall_power",
                "m (velocity unit)^3 / lambda_bar: energy per unit time injected by the wall at "
                "x = 0, averaged since the previous row (0 in the first row), simulated particles");
    vg_json_str(j, "dissipation",
                "m (velocity unit)^3 / lambda_bar: energy per unit time lost in collisions, "
                "averaged since the previous row (0 in the first row), simulated particles");
    vg_json_str(j, "collisions", "cumulative number of collisions (pairs)");
    vg_json_close(j);
    vg_json_close(j);
}

/* What run.json reports besides the engine's own state. */
typedef struct dsmc_report {
    const cli_ctx *cli;
    const vg_dsmc *sim;
    const vg_dsmc_config *cfg;
    const run_totals *rt;
    const vg_run *run;
    double t_run, transient, series_every;
    size_t mx, my, sample_every;
    double xi_in, delta_in; /* --xi and --delta as given (xi_in = 0: the box in lambda_bar) */
    int sonine;
    const vg_sample *smp;
} dsmc_report;

static int write_run_json(const char *path, void *ctx)
{
    const dsmc_report *rp = ctx;
    const vg_dsmc *sim = rp->sim;
    const vg_dsmc_config *cfg = rp->cfg;
    const run_totals *rt = rp->rt;
    const vg_run_summary sum = vg_run_summary_get(rp->run);
    vg_afile *af = NULL;
    if (vg_afile_open(path, &af) != VG_OK) {
        cli_error("%s", vg_errmsg());
        return VG_EXIT_RUNTIME;
    }
    vg_dsmc_info in = vg_dsmc_info_get(sim);
    vg_json j;
    vg_json_begin(&j, vg_afile_stream(af));
    vg_json_provenance(&j, rp->cli->argc, rp->cli->argv);
    vg_json_str(&j, "command", "dsmc");
    vg_json_u64(&j, "seed", in.seed);
    vg_json_int(&j, "threads", in.n_threads);
    vg_json_bool(&j, "interrupted", sum.stopped);
    const char *vu = cli_velocity_unit(cfg->wall.kind);
    vg_json_object(&j, "parameters");
    vg_json_num(&j, "alpha", cfg->alpha);
    vg_json_str(&j, "wall", vg_wall_kind_name(cfg->wall.kind));
    vg_json_num(&j, "lx", cfg->lx);
    vg_json_num(&j, "ly", cfg->ly);
    vg_json_num(&j, "delta", cfg->ly / cfg->lx);
    vg_json_num(&j, "lx_over_lambda", cfg->lx);
    vg_json_num(&j, "xi_x", in.xi_star);
    if (cfg->wall.kind != VG_WALL_PERIODIC) vg_json_num(&j, "xi_y", in.xi_star * cfg->ly / cfg->lx);
    if (rp->xi_in > 0) {
        vg_json_num(&j, "xi_given", rp->xi_in);
        vg_json_num(&j, "delta_given", rp->delta_in);
        vg_json_str(&j, "sonine", sonine_names[rp->sonine]);
    }
    vg_json_u64(&j, "particles", in.n_particles);
    vg_json_int(&j, "cells_x", (long long)in.n_cx);
    vg_json_int(&j, "cells_y", (long long)in.n_cy);
    vg_json_num(&j, "particles_per_cell", (double)in.n_particles / (double)(in.n_cx * in.n_cy));
    vg_json_num(&j, "cell_dx", in.cell_dx);
    vg_json_num(&j, "cell_dy", in.cell_dy);
    vg_json_num(&j, "cell_frac", cfg->cell_frac);
    vg_json_bool(&j, "subcells", cfg->subcells);
    vg_json_bool(&j, "dt_follow", cfg->dt_follow);
    vg_json_num(&j, "enskog_nu", cfg->enskog_nu);
    if (cfg->enskog_nu > 0.0) {
        vg_json_num(&j, "sigma", in.sigma);
        vg_json_num(&j, "chi_max", in.chi_max);
    }
    vg_json_u64(&j, "substeps_final", vg_dsmc_substeps_now(sim));
    vg_json_u64(&j, "substeps_max", vg_dsmc_substeps_max(sim));
    vg_json_num(&j, "lambda_min", in.lambda_min);
    vg_json_num(&j, "dt", in.dt);
    vg_json_num(&j, "dt_frac", cfg->dt_frac);
    vg_json_num(&j, "tau_min", in.tau_min);
    vg_json_num(&j, "t_min", in.t_min);
    vg_json_num(&j, "t_init", in.t_init);
    vg_json_str(&j, "init",
                cfg->init == VG_DSMC_INIT_REFSTATE
                    ? "refstate"
                    : (cfg->init == VG_DSMC_INIT_FIELDS      ? "fields"
                       : cfg->init == VG_DSMC_INIT_PARTICLES ? "particles"
                                                             : "uniform"));
    vg_json_num(&j, "fn_sigma", in.fn_sigma);
    vg_json_num(&j, "time", rp->t_run);
    vg_json_num(&j, "transient", rp->transient);
    vg_json_int(&j, "grid_x", (long long)rp->mx);
    vg_json_int(&j, "grid_y", (long long)rp->my);
    vg_json_int(&j, "sample_every", (long long)rp->sample_every);
    vg_json_num(&j, "series_every", rp->series_every);
    vg_json_close(&j);
    vg_json_object(&j, "results");
    cli_json_order(&j, rp->smp);
    vg_json_num(&j, "t_end", sum.t);
    const vg_dsmc_stats st = vg_dsmc_stats_get(sim);
    vg_json_u64(&j, "steps", st.steps);
    vg_json_u64(&j, "snapshots", sum.snapshots);
    vg_json_u64(&j, "collisions", st.collisions);
    vg_json_u64(&j, "candidates", st.candidates);
    vg_json_num(&j, "collisions_per_particle",
                2.0 * (double)st.collisions / (double)in.n_particles);
    cli_json_run_energy(&j, rp->run,
                        1.0 / cfg->ly / ((double)in.n_particles / (cfg->lx * cfg->ly)));
    if (cfg->enskog_nu > 0.0) {
        /* p_c / n_bar over the whole run: p A = E_kin + virial / (2 t), per simulated particle */
        vg_json_num(&j, "virial", st.virial);
        vg_json_num(&j, "collisional_pressure_over_nbar",
                    sum.t > 0.0 ? st.virial / (2.0 * sum.t * (double)in.n_particles) : 0.0);
    }
    vg_json_num(&j, "max_n_over_nbar", rt->max_n);
    vg_json_num(&j, "max_cell_over_lambda", rt->max_cell_over_lambda);
    vg_json_num(&j, "max_dt_over_tau", rt->max_dt_over_tau);
    vg_json_close(&j);
    write_units(&j, vu);
    vg_json_str(&j, "note",
                "kinetic_energy in timeseries.csv is the total over all simulated particles "
                "(m = 1), so T = kinetic_energy / N in 2D; wall_power and dissipation are per "
                "unit time for the simulated particles");
    vg_json_end(&j);
    if (vg_afile_commit(af) != VG_OK) {
        cli_error("%s", vg_errmsg());
        return VG_EXIT_RUNTIME;
    }
    return VG_EXIT_OK;
}

/* Local accuracy from the sampled fields: the side of the region collision partners come from
 * (the cell, or its sub-cell at that density) over the local mean free path
 * lambda = lambda_bar n_bar / n, and dt over the local mean free time (docs/dsmc.md). */
static void accuracy(const vg_sample *smp, const vg_dsmc *sim, const vg_dsmc_info *in,
                     run_totals *rt)
{
    const vg_sample_config *sc = vg_sample_config_get(smp);
    size_t nb = sc->mx * sc->my;
    rt->max_cell_over_lambda = rt->max_dt_over_tau = rt->max_n = NAN;
    double *n = malloc(2 * nb * sizeof *n);
    if (!n) return;
    double *t = n + nb;
    vg_fields f = {n, t, NULL, NULL, NULL, NULL};
    if (vg_sample_fields(smp, &f) != VG_OK) {
        free(n);
        return;
    }
    double mc = 0, md = 0, mn = 0;
    const double nu = vg_dsmc_config_get(sim)->enskog_nu;
    for (size_t b = 0; b < nb; ++b) {
        if (!(n[b] > 0) || !isfinite(t[b])) continue;
        mn = fmax(mn, n[b]);
        /* the local mean free path is lambda_bar / n, and with Enskog collisions / chi too */
        const double ne = n[b] * (nu > 0.0 ? vg_dsmc_chi(nu * n[b]) : 1.0);
        mc = fmax(mc, vg_dsmc_partner_side(sim, n[b]) * ne);
        /* the bin's longest sub-step at the end of the run (dt_follow) */
        const double bx = sc->lx / (double)sc->mx, by = sc->ly / (double)sc->my;
        const double x0 = (double)(b % sc->mx) * bx, y0 = (double)(b / sc->mx) * by;
        const double sub = (double)vg_dsmc_substeps_in(sim, x0, y0, x0 + bx, y0 + by);
        md = fmax(md, in->dt / sub / vg_dsmc_tau(t[b], ne));
    }
    free(n);
    rt->max_n = mn;
    rt->max_cell_over_lambda = mc;
    rt->max_dt_over_tau = md;
}

/* The options of vibrogas dsmc and what the command resolves from them. */
typedef struct dsmc_args {
    double alpha, xi, delta, lx, ly, t_run, transient, cell, dtf, t_init, ppc, series_every, enskog;
    size_t particles, steps, grid[2], sample_every, threads;
    uint64_t seed;
    int wall, sonine, quiet, init, subcells, dt_follow, no_dt_follow;
    const char *out, *init_fields, *init_from;
    cli_run run;
    cli_opt opts[32];
    size_t n_opts;
} dsmc_args;

/* The option table (pointing into @p a) with its defaults. */
static cli_opt *dsmc_options(void *args, size_t *n_opts)
{
    dsmc_args *a = args;
    const vg_dsmc_config d = vg_dsmc_config_default();
    memset(a, 0, sizeof *a);
    a->alpha = 0.95;
    a->t_run = 200.0;
    a->transient = -1;
    a->cell = d.cell_frac;
    a->dtf = d.dt_frac;
    a->ppc = d.ppc;
    const cli_opt t[] = {
        {"alpha", 'a', CLI_DOUBLE, &a->alpha, "A", "restitution coefficient (default 0.95)",
         CLI_LO_OPEN | CLI_HI_CLOSED, 0.0, 1.0, NULL, 0},
        {"xi", 0, CLI_DOUBLE, &a->xi, "X", "xi_x* = sqrt(a(alpha)) L_x/lambda_bar (with --delta)",
         CLI_LO_OPEN | CLI_HI_CLOSED, 0.0, 1000.0, NULL, 0},
        {"delta", 0, CLI_DOUBLE, &a->delta, "D", "aspect ratio L_y/L_x (with --xi)",
         CLI_LO_OPEN | CLI_HI_CLOSED, 0.0, 1e4, NULL, 0},
        {"lx", 0, CLI_DOUBLE, &a->lx, "LX", "box length L_x in lambda_bar (with --ly)",
         CLI_LO_OPEN | CLI_HI_CLOSED, 0.0, 1e6, NULL, 0},
        {"ly", 0, CLI_DOUBLE, &a->ly, "LY", "box width L_y in lambda_bar (with --lx)",
         CLI_LO_OPEN | CLI_HI_CLOSED, 0.0, 1e6, NULL, 0},
        {"wall", 0, CLI_CHOICE, &a->wall, "sawtooth|thermal|periodic",
         "wall at x = 0 (default sawtooth, v_b = 1; thermal: T_w = 1; periodic: no walls)", CLI_ANY,
         0, 0, cli_wall_names, 0},
        {"particles", 'N', CLI_SIZE, &a->particles, "N",
         "simulated particles (default: --ppc per cell)", CLI_LO_CLOSED | CLI_HI_CLOSED, 2.0, 4e9,
         NULL, 0},
        {"ppc", 0, CLI_DOUBLE, &a->ppc, "P",
         "mean particles per cell without --particles (default 20)", CLI_LO_CLOSED | CLI_HI_CLOSED,
         1.0, 1e6, NULL, 0},
        {"cell", 0, CLI_DOUBLE, &a->cell, "F",
         "cell side / smallest expected mean free path (default 1/3)", CLI_LO_OPEN | CLI_HI_CLOSED,
         0.0, 100.0, NULL, 0},
        {"subcells", 0, CLI_FLAG, &a->subcells, NULL,
         "collision partners from sub-cells where a cell is wider than half the local mean free "
         "path (a dense cluster)",
         CLI_ANY, 0, 0, NULL, 0},
        {"dt-follow", 0, CLI_FLAG, &a->dt_follow, NULL,
         "sub-steps (2^j per step) in the cells whose collision rate needs them (a dense "
         "cluster; the default)",
         CLI_ANY, 0, 0, NULL, 0},
        {"no-dt-follow", 0, CLI_FLAG, &a->no_dt_follow, NULL,
         "plain steps of dt in every cell (the default of runs made before sub-steps were)",
         CLI_ANY, 0, 0, NULL, 0},
        {"dt", 0, CLI_DOUBLE, &a->dtf, "F",
         "time step / smallest expected mean free time (default 0.2)", CLI_LO_OPEN | CLI_HI_CLOSED,
         0.0, 100.0, NULL, 0},
        {"enskog", 0, CLI_DOUBLE, &a->enskog, "NU",
         "the Enskog equation: disks at area fraction NU of the mean density (0 < NU <= 0.6), "
         "partners at contact distance, the rate times chi (excluded volume; one thread)",
         CLI_LO_OPEN | CLI_HI_CLOSED, 0.0, 0.6, NULL, 0},
        {"time", 't', CLI_DOUBLE, &a->t_run, "T", "simulated time (default 200)",
         CLI_LO_OPEN | CLI_HI_CLOSED, 0.0, 1e12, NULL, 0},
        {"steps", 0, CLI_SIZE, &a->steps, "S", "number of steps (instead of --time)",
         CLI_LO_CLOSED | CLI_HI_CLOSED, 1.0, 4e9, NULL, 0},
        {"transient", 0, CLI_DOUBLE, &a->transient, "T0",
         "time before sampling starts (default 1/4 of the run)", CLI_LO_CLOSED, 0.0, 0.0, NULL, 0},
        {"grid", 0, CLI_GRID, a->grid, "MX:MY",
         "sampling bins (default about lambda_bar/2: round(2 L_x):round(2 L_y))",
         CLI_LO_CLOSED | CLI_HI_CLOSED, 1.0, 100000.0, NULL, 0},
        {"sample-every", 0, CLI_SIZE, &a->sample_every, "K",
         "steps between field snapshots (default ceil(1/dt), about one mean free time)",
         CLI_LO_CLOSED | CLI_HI_CLOSED, 1.0, 1e9, NULL, 0},
        {"series-every", 0, CLI_DOUBLE, &a->series_every, "T",
         "time between timeseries.csv rows (default run time / 200)", CLI_LO_OPEN, 0.0, 0.0, NULL,
         0},
        {"t-init", 0, CLI_DOUBLE, &a->t_init, "T",
         "initial temperature (default: 1 periodic, else the reference state's mean)",
         CLI_LO_OPEN | CLI_HI_CLOSED, 0.0, 1e12, NULL, 0},
        {"init", 0, CLI_CHOICE, &a->init, "uniform|refstate",
         "initial state: uniform gas (default) or the NS reference state (walls, alpha < 1)",
         CLI_ANY, 0, 0, init_names, 0},
        {"init-fields", 0, CLI_STRING, &a->init_fields, "FILE",
         "initial state from a fields.csv (x,y,n,T,...: of a dsmc/md run or vibrogas hydro), "
         "stretched to this box",
         CLI_ANY, 0, 0, NULL, 0},
        {"init-from", 0, CLI_STRING, &a->init_from, "DIR",
         "initial state: the final particles of the dsmc or md run in DIR (DIR/final.vgck), "
         "scaled to this box and resampled to this particle count",
         CLI_ANY, 0, 0, NULL, 0},
        {"sonine", 0, CLI_CHOICE, &a->sonine, "full|maxwell",
         "a(alpha) for --xi: with a2 (full, default) or a2 = 0", CLI_ANY, 0, 0, sonine_names, 0},
        {"seed", 's', CLI_U64, &a->seed, "S", "random seed (default 0: drawn and reported)",
         CLI_ANY, 0, 0, NULL, 0},
        {"threads", 'j', CLI_SIZE, &a->threads, "T",
         "OpenMP threads (default: OpenMP's, at most 1 per 5000 particles); results do not "
         "depend on it",
         CLI_LO_CLOSED | CLI_HI_CLOSED, 0.0, 1024.0, NULL, 0},
        {"out", 'o', CLI_STRING, &a->out, "DIR", "output directory (required)", CLI_ANY, 0, 0, NULL,
         0},
        {"quiet", 'q', CLI_FLAG, &a->quiet, NULL, "no progress bar", CLI_ANY, 0, 0, NULL, 0},
        CLI_RUN_OPTS(&a->run, "continue the run in DIR from DIR/checkpoint.vgck with its options "
                              "(--threads, --quiet and --checkpoint-every may change)"),
    };
    _Static_assert(sizeof t / sizeof t[0] <= sizeof a->opts / sizeof a->opts[0], "dsmc options");
    memcpy(a->opts, t, sizeof t);
    a->n_opts = sizeof t / sizeof t[0];
    *n_opts = a->n_opts;
    return a->opts;
}

static int given(const dsmc_args *a, const char *name)
{
    return cli_given(a->opts, a->n_opts, name);
}

/* The box from --xi/--delta or --lx/--ly, and the checks that need no engine. */
static int dsmc_box(dsmc_args *a, int *dimless)
{
    *dimless = given(a, "xi") || given(a, "delta");
    const int phys = given(a, "lx") || given(a, "ly");
    if (*dimless == phys || (*dimless && !(given(a, "xi") && given(a, "delta"))) ||
        (phys && !(given(a, "lx") && given(a, "ly")))) {
        cli_error("give the box as --xi X --delta D or as --lx LX --ly LY (see 'vibrogas dsmc "
                  "--help')");
        return VG_EXIT_USAGE;
    }
    if (!a->out) {
        cli_error("--out DIR is required (see 'vibrogas dsmc --help')");
        return VG_EXIT_USAGE;
    }
    if (a->no_dt_follow && given(a, "dt-follow")) {
        cli_error("--dt-follow and --no-dt-follow exclude each other");
        return VG_EXIT_USAGE;
    }
    /* About 72 bytes per particle (two copies of x, y, vx, vy and two 32-bit indices), 8 per
     * thread for the crowded cells' level map, and 84 more for the sub-steps' scratch
     * (docs/dsmc.md); one thread counted. */
    int rc;
    const double per = a->no_dt_follow ? 80.0 : 164.0;
    if (given(a, "particles") && (rc = cli_check_memory("--particles", (double)a->particles,
                                                        per * (double)a->particles)) != VG_EXIT_OK)
        return rc;
    if (given(a, "time") && given(a, "steps")) {
        cli_error("give --time or --steps, not both");
        return VG_EXIT_USAGE;
    }
    if (!*dimless) return VG_EXIT_OK;
    if (a->alpha == 1.0) {
        cli_error("--xi with alpha = 1: a(1) = 0, so no box has xi_x* > 0; use --lx --ly");
        return VG_EXIT_USAGE;
    }
    double aa = vg_transport_a(a->alpha, (vg_sonine)a->sonine);
    if (!(aa > 0)) {
        cli_error("a(alpha = %g) = %g <= 0: --xi does not define a box; use --lx --ly", a->alpha,
                  aa);
        return VG_EXIT_USAGE;
    }
    a->lx = a->xi / sqrt(aa);
    a->ly = a->delta * a->lx;
    return VG_EXIT_OK;
}

/* The engine's configuration, with the initial state of --init, --init-fields or --init-from
 * (whose data @p fld and @p from hold until the engine is made; with @p read 0, for a resumed
 * run whose engine comes from its checkpoint, only the kind of start is recorded). */
static int dsmc_config(const dsmc_args *a, int read, vg_dsmc_config *cfg, cli_field *fld,
                       cli_state *from)
{
    *cfg = vg_dsmc_config_default();
    cfg->alpha = a->alpha;
    cfg->lx = a->lx;
    cfg->ly = a->ly;
    cfg->wall.kind = cli_wall_kind(a->wall);
    cfg->n_particles = a->particles;
    cfg->ppc = a->ppc;
    cfg->cell_frac = a->cell;
    cfg->dt_frac = a->dtf;
    cfg->subcells = a->subcells;
    cfg->dt_follow = !a->no_dt_follow;
    cfg->enskog_nu = a->enskog;
    cfg->t_init = a->t_init;
    cfg->init = (vg_dsmc_init)a->init;
    cfg->seed = a->seed;
    cfg->n_threads = (int)a->threads;
    int rc;
    if (a->init_fields && a->init_from) {
        cli_error("give --init-fields or --init-from, not both");
        return VG_EXIT_USAGE;
    }
    if ((a->init_fields || a->init_from) && given(a, "init")) {
        cli_error("--init-fields and --init-from set the initial state: no --init");
        return VG_EXIT_USAGE;
    }
    if (a->init_fields) cfg->init = VG_DSMC_INIT_FIELDS;
    if (a->init_from) cfg->init = VG_DSMC_INIT_PARTICLES;
    if (!read) return VG_EXIT_OK;
    if (a->init_fields) {
        if ((rc = cli_read_fields(a->init_fields, fld)) != VG_EXIT_OK) return rc;
        cfg->init_n = fld->n;
        cfg->init_T = fld->T;
        cfg->init_mx = fld->mx;
        cfg->init_my = fld->my;
    }
    if (a->init_from) {
        if ((rc = cli_read_state(a->init_from, from)) != VG_EXIT_OK) return rc;
        cfg->init_np = from->n;
        cfg->init_x = from->xyv;
        cfg->init_y = from->xyv + from->n;
        cfg->init_vx = from->xyv + 2 * from->n;
        cfg->init_vy = from->xyv + 3 * from->n;
        cfg->init_lx = from->lx;
        cfg->init_ly = from->ly;
    }
    return VG_EXIT_OK;
}

/* The schedule in the engine's steps: run length, transient, bins, sampling and series. */
static int dsmc_schedule(dsmc_args *a, const vg_dsmc_info *in, vg_run_config *rc)
{
    if (given(a, "steps")) a->t_run = (double)a->steps * in->dt;
    const double q_steps = floor(a->t_run / in->dt + 0.5);
    if (!(q_steps <= 4294967295.0)) {
        cli_error("the run needs %.4g steps of dt = %g; at most 2^32 - 1 are possible", q_steps,
                  in->dt);
        return VG_EXIT_USAGE;
    }
    a->t_run = fmax(1.0, q_steps) * in->dt;
    if (a->transient < 0) a->transient = 0.25 * a->t_run;
    if (!(a->transient < a->t_run)) {
        cli_error("--transient %g must be shorter than the run (%g)", a->transient, a->t_run);
        return VG_EXIT_USAGE;
    }
    if (!given(a, "grid")) {
        a->grid[0] = (size_t)fmax(1.0, floor(2.0 * a->lx + 0.5));
        a->grid[1] = (size_t)fmax(1.0, floor(2.0 * a->ly + 0.5));
    }
    if (!given(a, "sample-every")) a->sample_every = (size_t)ceil(1.0 / a->dtf - 1e-9);
    if (a->sample_every < 1) a->sample_every = 1;
    if (!given(a, "series-every")) a->series_every = a->t_run / 200.0;
    *rc = vg_run_config_default();
    rc->t_end = a->t_run;
    rc->transient = a->transient;
    rc->sample_every = (double)a->sample_every * in->dt;
    rc->series_every = a->series_every;
    rc->checkpoint_every = a->run.checkpoint_every;
    rc->mx = a->grid[0];
    rc->my = a->grid[1];
    return VG_EXIT_OK;
}

/* After the run: the accuracy warnings, final.vgck, fields, series and run.json. */
static int dsmc_results(cli_ctx *ctx, dsmc_args *a, const vg_dsmc_config *cfg, vg_engine *eng,
                        vg_run *r, int dimless, int status)
{
    const vg_dsmc *sim = vg_engine_sim(eng);
    const vg_dsmc_info in = vg_dsmc_info_get(sim);
    a->series_every = vg_run_schedule_get(r).series_every;
    const vg_sample *smp = vg_run_sample(r);
    run_totals rt;
    accuracy(smp, sim, &in, &rt);
    if (rt.max_cell_over_lambda > 0.5)
        cli_warn("%s reached %.3g local mean free paths (accurate range <= 0.5); rerun with %s",
                 a->subcells ? "sub-cells" : "cells", rt.max_cell_over_lambda,
                 a->subcells            ? "more particles per cell (--ppc)"
                 : cfg->enskog_nu > 0.0 ? "a smaller --cell (--subcells is not for --enskog)"
                                        : "--subcells or a smaller --cell");
    if (rt.max_dt_over_tau > 0.5)
        cli_warn("dt reached %.3g local mean free times (accurate range <= 0.5); rerun with %s",
                 rt.max_dt_over_tau,
                 cfg->dt_follow ? "a smaller --dt" : "--dt-follow or a smaller --dt");
    if (status == VG_EXIT_OK) status = cli_write_final(a->out, eng); /* what --init-from reads */
    if (status == VG_EXIT_OK) {
        dsmc_report rp = {ctx,
                          sim,
                          cfg,
                          &rt,
                          r,
                          a->t_run,
                          a->transient,
                          a->series_every,
                          a->grid[0],
                          a->grid[1],
                          a->sample_every,
                          dimless ? a->xi : 0.0,
                          a->delta,
                          a->sonine,
                          smp};
        status = cli_write_results(a->out, smp, 1.0, vg_run_series(r), write_run_json, &rp);
    }
    if (status == VG_EXIT_OK && vg_run_summary_get(r).stopped) return VG_EXIT_SIGNAL;
    return status;
}

/* Options parsed: resume or start, engine, schedule, run, results. */
static int dsmc_run(cli_ctx *ctx, void *args, int argc, char **argv)
{
    dsmc_args *a = args;
    /* --resume DIR: the options come back from the checkpoint, the run continues in DIR. */
    vg_ckpt_reader *ck = NULL;
    int rc, dimless = 0;
    if (a->run.resume) {
        static const char *const may_change[] = {"threads", "quiet", NULL};
        rc = cli_run_start(ctx, &a->run, a->opts, a->n_opts, argc, argv, &a->out, VG_CKPT_KIND_DSMC,
                           may_change, &ck);
        if (rc != VG_EXIT_OK) return rc;
    }
    vg_dsmc_config cfg;
    cli_field fld = {0};
    cli_state from = {NULL, 0, 0, 0, 0};
    if ((rc = dsmc_box(a, &dimless)) != VG_EXIT_OK ||
        (rc = dsmc_config(a, !ck, &cfg, &fld, &from)) != VG_EXIT_OK ||
        (!ck && (rc = cli_run_start(ctx, &a->run, a->opts, a->n_opts, argc, argv, &a->out,
                                    VG_CKPT_KIND_DSMC, NULL, &ck)) != VG_EXIT_OK)) {
        cli_field_free(&fld);
        cli_state_free(&from);
        vg_ckpt_reader_free(ck);
        return rc;
    }
    vg_engine *eng = NULL;
    rc = cli_sim_engine(&vg_engine_dsmc, &cfg, ck, (int)a->threads, &eng);
    cli_field_free(&fld);
    cli_state_free(&from);
    vg_run_config rcfg;
    if (rc == VG_EXIT_OK) {
        /* A resumed engine's resolution options are its checkpoint's: a run made before
         * dt_follow was the default has plain steps whatever its re-read command line says. */
        const vg_dsmc_config *ec = vg_dsmc_config_get(vg_engine_sim(eng));
        cfg.subcells = ec->subcells;
        cfg.dt_follow = ec->dt_follow;
        const vg_dsmc_info in = vg_dsmc_info_get(vg_engine_sim(eng));
        rc = dsmc_schedule(a, &in, &rcfg);
    }
    if (rc != VG_EXIT_OK) {
        vg_ckpt_reader_free(ck);
        vg_engine_free(eng);
        return rc;
    }
    cli_sim cs = {"dsmc", &a->run, a->out, a->opts, a->n_opts, !a->quiet && isatty(2), 0, 0, 0};
    vg_run *r = NULL;
    if ((rc = cli_sim_start(&cs, eng, &rcfg, ck, NULL, &r)) != VG_EXIT_OK) {
        vg_engine_free(eng);
        return rc;
    }
    rc = dsmc_results(ctx, a, &cfg, eng, r, dimless, cli_sim_execute(&cs, r));
    vg_run_free(r);
    vg_engine_free(eng);
    return rc;
}

int cmd_dsmc(cli_ctx *ctx, int argc, char **argv)
{
    static const cli_spec spec = {
        sizeof(dsmc_args), dsmc_options, dsmc_run,
        "--alpha A (--xi X --delta D | --lx LX --ly LY) [--wall sawtooth|thermal|"
        "periodic] [--particles N] [--time T | --steps S] [--transient T0] "
        "[--grid MX:MY] [--seed S] [--threads T] -o DIR",
        "DSMC of the inelastic Boltzmann equation for smooth hard disks (docs/dsmc.md)\n"
        "in an L_x x L_y box: NTC collisions with constant restitution alpha,\n"
        "a sawtooth (v_b = 1) or thermal (T_w = 1) wall at x = 0 and specular walls elsewhere,\n"
        "or a fully periodic box. Give the box as the paper's dimensionless set\n"
        "(--xi, --delta; L_x = xi/sqrt(a(alpha))) or in mean free paths (--lx, --ly).\n"
        "Units: lambda_bar = m = 1, velocities in v_b, sqrt(T_w/m) or the initial sqrt(T/m).\n"
        "Writes DIR/fields.csv (x,y,n,T,Tx,Ty,ux,uy: time averages after --transient),\n"
        "DIR/timeseries.csv (t,kinetic_energy,wall_power,dissipation,collisions) and\n"
        "DIR/run.json. SIGINT/SIGTERM stop the run and write what was sampled (exit 130)."};
    return cli_main(ctx, &spec, argc, argv);
}
