/* SPDX-License-Identifier: GPL-3.0-or-later */
/* vibrogas md: run the event-driven MD engine, sample fields and energy series, write a run
 * directory. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "vibrogas/dsmc.h"
#include "vibrogas/edmd.h"
#include "vibrogas/io.h"
#include "vibrogas/refstate.h"
#include "vibrogas/rng.h"
#include "vibrogas/run.h"
#include "vibrogas/sample.h"

typedef struct md_setup {
    double lambda_bar, nbar, xi_x, xi_y, t_run, transient, sample_every, series_every, dump_every;
    size_t mx, my;
    int have_xi;
    const char *init_from; /* --init-from DIR, or NULL */
} md_setup;

static void write_units(vg_json *j, const char *vu)
{
    char t_unit[64], time_unit[64];
    snprintf(t_unit, sizeof t_unit, "m %s^2", vu);
    snprintf(time_unit, sizeof time_unit, "sigma / %s", vu);
    vg_json_object(j, "units");
    vg_json_str(j, "length",
                "sigma (disk diameter) = 1 in the engine; fields.csv x, y in lambda_bar");
    vg_json_str(j, "mass", "m (disk mass) = 1");
    vg_json_str(j, "velocity", vu);
    vg_json_str(j, "time", time_unit);
    vg_json_str(j, "cpu_seconds", "s: CPU time of the process that wrote this file, all threads");
    vg_json_str(j, "virial",
                "sigma x velocity unit: sum over pair collisions of sigma (1 + alpha)/2 |g . n| "
                "(simulated pairs)");
    vg_json_str(j, "collisional_pressure_over_nbar",
                "m (velocity unit)^2: virial / (2 t N), the collisional part of p / n_bar");
    vg_json_object(j, "fields.csv");
    vg_json_str(j, "x",
                "lambda_bar = 1/(2 sqrt(2) sigma n_bar) (bin centre; x = 0 is the wall at x = 0)");
    vg_json_str(j, "y", "lambda_bar (bin centre)");
    vg_json_str(j, "n",
                "n / n_bar, n_bar = N/(L_x L_y): time-averaged bin count per reachable bin area "
                "(centres stay sigma/2 from walls)");
    vg_json_str(j, "T", t_unit);
    vg_json_str(j, "Tx", t_unit);
    vg_json_str(j, "Ty", t_unit);
    vg_json_str(j, "ux", vu);
    vg_json_str(j, "uy", vu);
    vg_json_close(j);
    vg_json_object(j, "timeseries.csv");
    vg_json_str(j, "t", time_unit);
    vg_json_str(j, "kinetic_energy",
                "m (velocity unit)^2, total over all disks (T = kinetic_energy / N in 2D)");
    vg_json_str(j, "wall_power",
                "m (velocity unit)^3 / sigma: energy per unit time injected by the wall at x = 0 "
                "since the previous row (0 in the first row)");
    vg_json_str(j, "dissipation",
                "m (velocity unit)^3 / sigma: energy per unit time lost in pair collisions since "
                "the previous row (0 in the first row)");
    vg_json_str(j, "collisions", "cumulative number of pair collisions");
    vg_json_close(j);
    vg_json_close(j);
}

/* One extended-XYZ frame (OVITO reads Lattice, Properties, Time and pbc). */
static void dump_frame(FILE *fp, const vg_edmd *sim, const double *x, const double *y,
                       const double *vx, const double *vy)
{
    const vg_edmd_config *c = vg_edmd_config_get(sim);
    size_t n = vg_edmd_n_particles(sim);
    int per = c->wall.kind == VG_WALL_PERIODIC;
    fprintf(fp, "%zu\n", n);
    fprintf(
        fp,
        "Lattice=\"%.17g 0 0 0 %.17g 0 0 0 1\" Properties=species:S:1:pos:R:3:velo:R:3:radius:R:1 "
        "Time=%.17g pbc=\"%s\"\n",
        c->lx, c->ly, vg_edmd_time(sim), per ? "T T F" : "F F F");
    for (size_t i = 0; i < n; ++i)
        fprintf(fp, "D %.10g %.10g 0 %.10g %.10g 0 0.5\n", x[i], y[i], vx[i], vy[i]);
}

/* DIR/snapshot_NNNNNN.xyz (frame k), atomically; OVITO reads the numbered sequence. */
static int dump_file(const char *dir, uint64_t k, vg_engine *e)
{
    const vg_edmd *sim = vg_engine_sim(e);
    char name[64], path[4096];
    snprintf(name, sizeof name, "snapshot_%06llu.xyz", (unsigned long long)k);
    vg_afile *af = NULL;
    if (vg_io_join(path, sizeof path, dir, name) != VG_OK || vg_afile_open(path, &af) != VG_OK) {
        cli_error("%s", vg_errmsg());
        return VG_EXIT_RUNTIME;
    }
    vg_engine_view v = vg_engine_view_get(e);
    dump_frame(vg_afile_stream(af), sim, v.x, v.y, v.vx, v.vy);
    if (vg_afile_commit(af) != VG_OK) {
        cli_error("%s", vg_errmsg());
        return VG_EXIT_RUNTIME;
    }
    return VG_EXIT_OK;
}

/*
 * --init-from DIR: this run's disks take the final state of the run in DIR (a random subset when
 * it holds more), positions mapped from its reachable box onto this one, velocities kept.
 */
static int init_from(vg_engine *eng, const char *dir)
{
    cli_state st;
    int rc = cli_read_state(dir, &st);
    if (rc != VG_EXIT_OK) return rc;
    vg_status s = vg_edmd_set_from(vg_engine_sim(eng), st.n, st.xyv, st.xyv + st.n,
                                   st.xyv + 2 * st.n, st.xyv + 3 * st.n, st.lx, st.ly, st.margin);
    cli_state_free(&st);
    if (s == VG_OK) return VG_EXIT_OK;
    if (s == VG_EINVAL && strstr(vg_errmsg(), "fewer than"))
        cli_error("--init-from %s: %s (give --particles or a lower --nu)", dir, vg_errmsg());
    else
        cli_error("--init-from %s: the state mapped onto this box is not valid: %s", dir,
                  vg_errmsg());
    return VG_EXIT_USAGE;
}

/* The frame hook of the run driver: DIR/snapshot_NNNNNN.xyz. */
static vg_status frame_hook(void *ctx, vg_run *r, uint64_t k)
{
    cli_sim *s = ctx;
    if (dump_file(s->out, k, vg_run_engine(r)) == VG_EXIT_OK) return VG_OK;
    s->reported = 1;
    return VG_FAIL(VG_EIO, "frame %llu not written", (unsigned long long)k);
}

/* What run.json reports besides the engine's own state. */
typedef struct md_report {
    const cli_ctx *cli;
    const vg_edmd *sim;
    const md_setup *su;
    const vg_run *run;
    const vg_sample *smp;
} md_report;

static int write_run_json(const char *path, void *ctx)
{
    const md_report *rp = ctx;
    const vg_edmd *sim = rp->sim;
    const md_setup *su = rp->su;
    const vg_run_summary sum = vg_run_summary_get(rp->run);
    const vg_edmd_stats st = vg_edmd_stats_get(sim);
    vg_afile *af = NULL;
    if (vg_afile_open(path, &af) != VG_OK) {
        cli_error("%s", vg_errmsg());
        return VG_EXIT_RUNTIME;
    }
    const vg_edmd_config *c = vg_edmd_config_get(sim);
    size_t n = vg_edmd_n_particles(sim);
    vg_json j;
    vg_json_begin(&j, vg_afile_stream(af));
    vg_json_provenance(&j, rp->cli->argc, rp->cli->argv);
    vg_json_str(&j, "command", "md");
    vg_json_u64(&j, "seed", c->seed);
    vg_json_bool(&j, "interrupted", sum.stopped);
    const char *vu = cli_velocity_unit(c->wall.kind);
    vg_json_object(&j, "parameters");
    vg_json_num(&j, "alpha", c->alpha);
    vg_json_str(&j, "wall", vg_wall_kind_name(c->wall.kind));
    if (c->wall.kind == VG_WALL_SAWTOOTH) vg_json_num(&j, "v_b", c->wall.v_b);
    vg_json_u64(&j, "particles", n);
    vg_json_num(&j, "nu", c->nu);
    vg_json_num(&j, "lx", c->lx);
    vg_json_num(&j, "ly", c->ly);
    vg_json_num(&j, "delta", c->ly / c->lx);
    vg_json_num(&j, "n_bar", su->nbar);
    vg_json_num(&j, "lambda_bar", su->lambda_bar);
    vg_json_num(&j, "lx_over_lambda", c->lx / su->lambda_bar);
    if (su->have_xi) {
        vg_json_num(&j, "xi_x", su->xi_x);
        vg_json_num(&j, "xi_y", su->xi_y);
    }
    vg_json_num(&j, "tc", c->tc);
    vg_json_num(&j, "t_init", c->t_init);
    vg_json_num(&j, "cell_size", c->cell_size);
    vg_json_str(&j, "init",
                rp->su->init_from                  ? "particles"
                : c->init == VG_EDMD_INIT_REFSTATE ? "refstate"
                                                   : "lattice");
    vg_json_num(&j, "time", su->t_run);
    vg_json_num(&j, "transient", su->transient);
    vg_json_int(&j, "grid_x", (long long)su->mx);
    vg_json_int(&j, "grid_y", (long long)su->my);
    vg_json_num(&j, "sample_every", su->sample_every);
    vg_json_num(&j, "series_every", su->series_every);
    if (su->dump_every > 0) vg_json_num(&j, "dump_every", su->dump_every);
    vg_json_close(&j);
    vg_json_object(&j, "results");
    cli_json_order(&j, rp->smp);
    vg_json_num(&j, "t_end", sum.t);
    vg_json_u64(&j, "snapshots", sum.snapshots);
    vg_json_u64(&j, "events", st.events);
    vg_json_u64(&j, "collisions", st.collisions);
    vg_json_num(&j, "collisions_per_particle", 2.0 * (double)st.collisions / (double)n);
    vg_json_u64(&j, "tc_collisions", st.tc_collisions);
    vg_json_num(&j, "tc_fraction",
                st.collisions ? (double)st.tc_collisions / (double)st.collisions : 0.0);
    vg_json_u64(&j, "crossings", st.crossings);
    vg_json_u64(&j, "specular_wall_hits", st.wall_hits);
    vg_json_u64(&j, "drive_hits", st.drive.hits);
    /* collisional pressure over the whole run: p A = E_kin + virial / (2 t), per disk */
    vg_json_num(&j, "virial", st.virial);
    vg_json_num(&j, "collisional_pressure_over_nbar",
                sum.t > 0.0 ? st.virial / (2.0 * sum.t * (double)n) : 0.0);
    cli_json_run_energy(&j, rp->run, 1.0 / c->ly / su->nbar);
    if (sum.frames) vg_json_u64(&j, "dump_frames", sum.frames); /* snapshot_NNNNNN.xyz */
    vg_json_close(&j);
    write_units(&j, vu);
    vg_json_end(&j);
    if (vg_afile_commit(af) != VG_OK) {
        cli_error("%s", vg_errmsg());
        return VG_EXIT_RUNTIME;
    }
    return VG_EXIT_OK;
}

static const char *const init_names[] = {"lattice", "refstate", NULL};

/* The options of vibrogas md. */
typedef struct md_args {
    double alpha, nu, lx, delta, vb, t_run, transient, tc, cell, sample_every, series_every,
        dump_every;
    size_t particles, grid[2];
    uint64_t seed;
    int wall, quiet, debug, init;
    const char *out, *init_from_dir;
    cli_run run;
    cli_opt opts[32];
    size_t n_opts;
} md_args;

/* The option table (pointing into @p a) with its defaults. */
static cli_opt *md_options(void *args, size_t *n_opts)
{
    md_args *a = args;
    memset(a, 0, sizeof *a);
    a->alpha = 0.925;
    a->nu = 0.01;
    a->lx = 100.0;
    a->delta = 1.0;
    a->vb = 1.0;
    a->t_run = 1e5;
    a->transient = -1;
    const cli_opt t[] = {
        {"alpha", 'a', CLI_DOUBLE, &a->alpha, "A", "restitution coefficient (default 0.925)",
         CLI_LO_OPEN | CLI_HI_CLOSED, 0.0, 1.0, NULL, 0},
        {"nu", 0, CLI_DOUBLE, &a->nu, "NU", "area fraction N pi sigma^2/(4 L_x L_y) (default 0.01)",
         CLI_LO_OPEN | CLI_HI_OPEN, 0.0, 0.7, NULL, 0},
        {"particles", 'N', CLI_SIZE, &a->particles, "N", "number of disks (instead of --nu)",
         CLI_LO_CLOSED | CLI_HI_CLOSED, 1.0, 4e9, NULL, 0},
        {"lx", 0, CLI_DOUBLE, &a->lx, "LX", "wall-to-wall length L_x in sigma (default 100)",
         CLI_LO_OPEN | CLI_HI_CLOSED, 1.0, 1e8, NULL, 0},
        {"delta", 0, CLI_DOUBLE, &a->delta, "D", "aspect ratio L_y/L_x (default 1)",
         CLI_LO_OPEN | CLI_HI_CLOSED, 0.0, 1e6, NULL, 0},
        {"wall", 0, CLI_CHOICE, &a->wall, "sawtooth|thermal|periodic",
         "wall at x = 0 (default sawtooth; thermal: T_w = 1; periodic: no walls)", CLI_ANY, 0, 0,
         cli_wall_names, 0},
        {"vb", 0, CLI_DOUBLE, &a->vb, "V",
         "sawtooth wall speed in code units (default 1: the velocity unit)",
         CLI_LO_OPEN | CLI_HI_CLOSED, 0.0, 1e6, NULL, 0},
        {"time", 't', CLI_DOUBLE, &a->t_run, "T",
         "simulated time in sigma/(velocity unit) (default 1e5)", CLI_LO_OPEN | CLI_HI_CLOSED, 0.0,
         1e15, NULL, 0},
        {"transient", 0, CLI_DOUBLE, &a->transient, "T0",
         "time before sampling starts (default 1/4 of the run)", CLI_LO_CLOSED, 0.0, 0.0, NULL, 0},
        {"grid", 0, CLI_GRID, a->grid, "MX:MY",
         "sampling bins (default about lambda_bar/4: round(4 L_x/lambda_bar):round(4 "
         "L_y/lambda_bar))",
         CLI_LO_CLOSED | CLI_HI_CLOSED, 1.0, 100000.0, NULL, 0},
        {"sample-every", 0, CLI_DOUBLE, &a->sample_every, "DT",
         "time between field snapshots (default lambda_bar/2: about a mean free time at T ~ 1)",
         CLI_LO_OPEN, 0.0, 0.0, NULL, 0},
        {"series-every", 0, CLI_DOUBLE, &a->series_every, "DT",
         "time between timeseries.csv rows (default run time / 200)", CLI_LO_OPEN, 0.0, 0.0, NULL,
         0},
        {"tc", 0, CLI_DOUBLE, &a->tc, "TC",
         "TC model: collisions within TC of a disk's previous one are elastic (default 0: off)",
         CLI_LO_CLOSED, 0.0, 0.0, NULL, 0},
        {"cell", 0, CLI_DOUBLE, &a->cell, "L", "cell side in sigma (default 0: automatic)",
         CLI_LO_CLOSED, 0.0, 0.0, NULL, 0},
        {"dump-every", 0, CLI_DOUBLE, &a->dump_every, "DT",
         "write DIR/snapshot_NNNNNN.xyz (extended XYZ, OVITO) every DT (default 0: none)",
         CLI_LO_CLOSED, 0.0, 0.0, NULL, 0},
        {"init", 0, CLI_CHOICE, &a->init, "lattice|refstate",
         "initial state: disks on a lattice (default) or the NS reference state (walls, alpha < "
         "1)",
         CLI_ANY, 0, 0, init_names, 0},
        {"init-from", 0, CLI_STRING, &a->init_from_dir, "DIR",
         "initial state: the final particles of the dsmc or md run in DIR (DIR/final.vgck), "
         "mapped onto this box (a random subset when it holds more)",
         CLI_ANY, 0, 0, NULL, 0},
        {"debug", 0, CLI_FLAG, &a->debug, NULL, "check contact distances and overlaps (slow)",
         CLI_ANY, 0, 0, NULL, 0},
        {"seed", 's', CLI_U64, &a->seed, "S", "random seed (default 0: drawn and reported)",
         CLI_ANY, 0, 0, NULL, 0},
        {"out", 'o', CLI_STRING, &a->out, "DIR", "output directory (required)", CLI_ANY, 0, 0, NULL,
         0},
        CLI_RUN_OPTS(&a->run, "continue the run in DIR from DIR/checkpoint.vgck with its options "
                              "(--quiet and --checkpoint-every may change); the result is "
                              "bit-identical to an uninterrupted run"),
        {"quiet", 'q', CLI_FLAG, &a->quiet, NULL, "no progress line", CLI_ANY, 0, 0, NULL, 0},
    };
    _Static_assert(sizeof t / sizeof t[0] <= sizeof a->opts / sizeof a->opts[0], "md options");
    memcpy(a->opts, t, sizeof t);
    a->n_opts = sizeof t / sizeof t[0];
    *n_opts = a->n_opts;
    return a->opts;
}

/* The engine's configuration from the options, after the checks that need no engine. */
static int md_config(const md_args *a, vg_edmd_config *cfg)
{
    if (!a->out) {
        cli_error("--out DIR is required (see 'vibrogas md --help')");
        return VG_EXIT_USAGE;
    }
    if (cli_given(a->opts, a->n_opts, "nu") && cli_given(a->opts, a->n_opts, "particles")) {
        cli_error("give --nu or --particles, not both");
        return VG_EXIT_USAGE;
    }
    if (a->cell != 0 && a->cell < 1) {
        cli_error("--cell must be 0 (automatic) or >= 1, got %g", a->cell);
        return VG_EXIT_USAGE;
    }
    *cfg = vg_edmd_config_default();
    cfg->alpha = a->alpha;
    cfg->lx = a->lx;
    cfg->ly = a->delta * a->lx;
    cfg->wall.kind = cli_wall_kind(a->wall);
    cfg->wall.v_b = a->vb;
    cfg->n_particles = a->particles;
    cfg->nu = a->nu;
    cfg->tc = a->tc;
    cfg->cell_size = a->cell;
    cfg->debug = a->debug;
    cfg->seed = a->seed;
    cfg->init = (vg_edmd_init)a->init;
    if (a->init && a->init_from_dir) {
        cli_error("--init-from sets the initial state: no --init");
        return VG_EXIT_USAGE;
    }
    if (cfg->wall.kind == VG_WALL_SAWTOOTH && a->alpha == 1.0)
        cli_warn("elastic disks with a sawtooth wall heat up without bound (no steady state)");
    return VG_EXIT_OK;
}

/* What the engine resolves (n_bar, lambda_bar, xi_x*) and the schedule in its units. */
static int md_schedule(const md_args *a, const vg_edmd *sim, md_setup *out, vg_run_config *rc)
{
    const vg_edmd_config *rc_cfg = vg_edmd_config_get(sim);
    const size_t n = vg_edmd_n_particles(sim);
    const double alpha = a->alpha, vb = a->vb, t_run = a->t_run, transient = a->transient;
    md_setup su;
    memset(&su, 0, sizeof su);
    su.nbar = (double)n / (rc_cfg->lx * rc_cfg->ly);
    /* Eq. (3.4), sigma = 1: vg_engine_units().lambda_bar, evaluated as fields.csv always had it
     * (the two orders of the same product differ in the last bit). */
    su.lambda_bar = 1.0 / (2.0 * sqrt(2.0) * su.nbar);
    if (rc_cfg->wall.kind != VG_WALL_PERIODIC && alpha < 1.0) {
        vg_phys_params pp;
        memset(&pp, 0, sizeof pp);
        pp.alpha = alpha;
        pp.n_part = (double)n;
        pp.sigma = 1.0;
        pp.m = 1.0;
        pp.lx = rc_cfg->lx;
        pp.ly = rc_cfg->ly;
        pp.v_b = vb;
        pp.t_wall = 1.0;
        pp.wall = rc_cfg->wall.kind;
        pp.sonine = VG_SONINE_FULL;
        vg_dimless_params dl;
        if (vg_params_to_dimless(&pp, &dl) == VG_OK) {
            su.xi_x = dl.xi_x;
            su.xi_y = dl.xi_y;
            su.have_xi = 1;
        }
    }
    su.t_run = t_run;
    su.transient = transient < 0 ? 0.25 * t_run : transient;
    if (!(su.transient < t_run)) {
        cli_error("--transient %g must be shorter than the run (%g)", su.transient, t_run);
        return VG_EXIT_USAGE;
    }
    su.mx = cli_given(a->opts, a->n_opts, "grid")
                ? a->grid[0]
                : (size_t)fmax(1.0, floor(4.0 * rc_cfg->lx / su.lambda_bar + 0.5));
    su.my = cli_given(a->opts, a->n_opts, "grid")
                ? a->grid[1]
                : (size_t)fmax(1.0, floor(4.0 * rc_cfg->ly / su.lambda_bar + 0.5));
    su.sample_every =
        cli_given(a->opts, a->n_opts, "sample-every") ? a->sample_every : 0.5 * su.lambda_bar;
    su.series_every = a->series_every > 0 ? a->series_every : t_run / 200.0;
    su.dump_every = a->dump_every;
    su.init_from = a->init_from_dir;

    *out = su;
    *rc = vg_run_config_default();
    rc->t_end = t_run;
    rc->transient = su.transient;
    rc->sample_every = su.sample_every;
    rc->series_every = su.series_every;
    rc->frame_every = a->dump_every;
    rc->checkpoint_every = a->run.checkpoint_every;
    rc->mx = su.mx;
    rc->my = su.my;
    return VG_EXIT_OK;
}

/* After the run: the TC warning, final.vgck, fields, series and run.json. */
static int md_results(cli_ctx *ctx, const md_args *a, const md_setup *su, vg_engine *eng, vg_run *r,
                      int status)
{
    const vg_edmd *sim = vg_engine_sim(eng);
    const vg_edmd_stats mst = vg_edmd_stats_get(sim);
    if (mst.tc_collisions > 0)
        cli_warn("TC model made %.3g%% of the collisions elastic",
                 100.0 * (double)mst.tc_collisions / (double)mst.collisions);
    if (status == VG_EXIT_OK) status = cli_write_final(a->out, eng); /* what --init-from reads */
    if (status == VG_EXIT_OK) {
        md_report rp = {ctx, sim, su, r, vg_run_sample(r)};
        status = cli_write_results(a->out, vg_run_sample(r), 1.0 / su->lambda_bar, vg_run_series(r),
                                   write_run_json, &rp);
    }
    if (status == VG_EXIT_OK && vg_run_summary_get(r).stopped) return VG_EXIT_SIGNAL;
    return status;
}

/* Options parsed: resume or start, engine (and --init-from), schedule, run, results. */
static int md_run(cli_ctx *ctx, void *args, int argc, char **argv)
{
    md_args *a = args;
    vg_ckpt_reader *ck = NULL;
    int rc;
    if (a->run.resume) {
        static const char *const may_change[] = {"quiet", "checkpoint-every", NULL};
        rc = cli_run_start(ctx, &a->run, a->opts, a->n_opts, argc, argv, &a->out, VG_CKPT_KIND_EDMD,
                           may_change, &ck);
        if (rc != VG_EXIT_OK) return rc;
    }
    vg_edmd_config cfg;
    if ((rc = md_config(a, &cfg)) != VG_EXIT_OK ||
        (!ck && (rc = cli_run_start(ctx, &a->run, a->opts, a->n_opts, argc, argv, &a->out,
                                    VG_CKPT_KIND_EDMD, NULL, &ck)) != VG_EXIT_OK)) {
        vg_ckpt_reader_free(ck);
        return rc;
    }
    const int resumed = ck != NULL;
    vg_engine *eng = NULL;
    if ((rc = cli_sim_engine(&vg_engine_md, &cfg, ck, 0, &eng)) == VG_EXIT_OK && a->init_from_dir &&
        !resumed)
        rc = init_from(eng, a->init_from_dir);
    md_setup su;
    vg_run_config rcfg;
    if (rc == VG_EXIT_OK) rc = md_schedule(a, vg_engine_sim(eng), &su, &rcfg);
    if (rc != VG_EXIT_OK) {
        vg_ckpt_reader_free(ck);
        vg_engine_free(eng);
        return rc;
    }
    cli_sim cs = {"md", &a->run, a->out, a->opts, a->n_opts, !a->quiet && isatty(2), 0, 0, 0};
    vg_run *r = NULL;
    if ((rc = cli_sim_start(&cs, eng, &rcfg, ck, frame_hook, &r)) != VG_EXIT_OK) {
        vg_engine_free(eng);
        return rc;
    }
    rc = md_results(ctx, a, &su, eng, r, cli_sim_execute(&cs, r));
    vg_run_free(r);
    vg_engine_free(eng);
    return rc;
}

int cmd_md(cli_ctx *ctx, int argc, char **argv)
{
    static const cli_spec spec = {
        sizeof(md_args), md_options, md_run,
        "--alpha A (--nu NU | --particles N) --lx LX --delta D [--wall sawtooth|thermal|"
        "periodic] [--vb V] [--time T] [--transient T0] [--grid MX:MY] [--tc TC] [--seed S] "
        "[--dump-every DT] [--checkpoint-every T] -o DIR | --resume DIR",
        "Event-driven MD of smooth inelastic hard disks (docs/md.md): exact\n"
        "collisions with constant restitution alpha (or the TC model), a sawtooth (v_b = 1) or\n"
        "thermal (T_w = 1) wall at x = 0 with the contact at sigma/2, specular walls elsewhere,\n"
        "or a periodic box. The box is L_x x (Delta L_x) sigma, wall to wall, with N = round(4 nu\n"
        "L_x L_y / pi) disks or --particles N. Code units sigma = m = 1, velocities in v_b,\n"
        "sqrt(T_w/m) or the initial sqrt(T/m). Writes DIR/fields.csv (x, y in lambda_bar; "
        "n/n_bar;\n"
        "T, Tx, Ty, ux, uy), DIR/timeseries.csv (t,kinetic_energy,wall_power,dissipation,\n"
        "collisions, first row t = 0) and DIR/run.json (with xi_x*). Stops with exit 1 on\n"
        "inelastic collapse (then try --tc). SIGINT/SIGTERM write DIR/checkpoint.vgck and what "
        "was\n"
        "sampled, then exit 130; --resume DIR continues bit-identically."};
    return cli_main(ctx, &spec, argc, argv);
}
