/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The engine interface and the run driver (engine.h, run.h): the schedule's counts against
 * closed forms, the series rows against the energy balance, checkpoint and resume bit for bit
 * for both engines, the stop request, a failing invariant check, refused schedules, and a
 * third engine (free flight, defined here) that the driver runs without knowing it.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "vg_test.h"
#include "vibrogas/vibrogas.h"

/* --- hooks ------------------------------------------------------------------------------ */

typedef struct counter {
    uint64_t samples, frames, checkpoints, stop_after, polls;
    double last_frame_t;
    const char *ckpt_path; /* write the checkpoint here */
    int fault;             /* break particle 0 before the first check at t >= fault_t */
    double fault_t;
} counter;

static vg_status on_sample(void *ctx, vg_run *r, const vg_engine_view *v)
{
    (void)r;
    (void)v;
    ((counter *)ctx)->samples++;
    return VG_OK;
}
static vg_status on_frame(void *ctx, vg_run *r, uint64_t k)
{
    counter *c = ctx;
    c->frames++;
    c->last_frame_t = vg_engine_time(vg_run_engine(r));
    (void)k;
    return VG_OK;
}
static vg_status on_checkpoint(void *ctx, vg_run *r)
{
    counter *c = ctx;
    c->checkpoints++;
    if (!c->ckpt_path) return VG_OK;
    vg_ckpt_writer *w = NULL;
    vg_status st =
        vg_ckpt_writer_open(c->ckpt_path, vg_engine_type_of(vg_run_engine(r))->ckpt_kind, &w);
    if (st != VG_OK) return st;
    if ((st = vg_run_save_to(r, w)) != VG_OK) {
        vg_ckpt_writer_abort(w);
        return st;
    }
    return vg_ckpt_writer_commit(w);
}
/* Counts snapshots and finishes the run at the fifth. */
static vg_status finish_at_5(void *ctx, vg_run *r, const vg_engine_view *v)
{
    (void)v;
    if (++((counter *)ctx)->samples == 5) vg_run_finish(r);
    return VG_OK;
}

static int on_stop(void *ctx)
{
    counter *c = ctx;
    return c->stop_after && ++c->polls >= c->stop_after;
}
static void on_check(void *ctx, vg_run *r)
{
    counter *c = ctx;
    if (c->fault && vg_engine_time(vg_run_engine(r)) >= c->fault_t) {
        vg_engine_inject_fault(vg_run_engine(r), 0);
        c->fault = 0;
    }
}

static vg_run_config config(double t_end, double transient, double sample, double series,
                            counter *c)
{
    vg_run_config rc = vg_run_config_default();
    rc.t_end = t_end;
    rc.transient = transient;
    rc.sample_every = sample;
    rc.series_every = series;
    rc.mx = 6;
    rc.my = 4;
    rc.hooks.ctx = c;
    rc.hooks.sample = on_sample;
    rc.hooks.frame = on_frame;
    rc.hooks.checkpoint = on_checkpoint;
    rc.hooks.stop = on_stop;
    rc.hooks.before_check = on_check;
    return rc;
}

static vg_engine *dsmc_engine(void)
{
    vg_dsmc_config c = vg_dsmc_config_default();
    c.alpha = 0.9;
    c.lx = 3.0;
    c.ly = 2.0;
    c.ppc = 10;
    c.seed = 11;
    c.n_threads = 1;
    vg_engine *e = NULL;
    return vg_engine_new(&vg_engine_dsmc, &c, &e) == VG_OK ? e : NULL;
}

static vg_engine *md_engine(void)
{
    vg_edmd_config c = vg_edmd_config_default();
    c.alpha = 0.9;
    c.lx = 40.0;
    c.ly = 30.0;
    c.nu = 0.03;
    c.seed = 5;
    vg_engine *e = NULL;
    return vg_engine_new(&vg_engine_md, &c, &e) == VG_OK ? e : NULL;
}

/* Sum over the series rows of (wall power - dissipation) x interval = kinetic energy change. */
static void energy_balance(const vg_run *r, const char *what)
{
    const vg_series *s = vg_run_series(r);
    double sum = 0.0;
    for (size_t i = 1; i < vg_series_length(s); ++i) {
        const vg_series_row *a = vg_series_at(s, i - 1), *b = vg_series_at(s, i);
        sum += (b->wall_power - b->dissipation) * (b->t - a->t);
    }
    const vg_series_row *last = vg_series_at(s, vg_series_length(s) - 1);
    vg_run_summary m = vg_run_summary_get(r);
    vg_test_rel(sum, m.ke_final - m.ke_initial, 1e-9,
                "%s: rows' (wall power - dissipation) dt sum to the kinetic energy change", what);
    vg_test(last->t == m.t && last->kinetic_energy == m.ke_final,
            "%s: the last row is at the end, with the final kinetic energy", what);
}

/* Same sampler sums and series (bit for bit). */
static int same_run(const vg_run *a, const vg_run *b)
{
    size_t la, lb;
    const double *ra = vg_sample_raw(vg_run_sample(a), &la);
    const double *rb = vg_sample_raw(vg_run_sample(b), &lb);
    const vg_series *sa = vg_run_series(a), *sb = vg_run_series(b);
    if (la != lb || memcmp(ra, rb, la * sizeof *ra) || vg_series_length(sa) != vg_series_length(sb))
        return 0;
    for (size_t i = 0; i < vg_series_length(sa); ++i)
        if (memcmp(vg_series_at(sa, i), vg_series_at(sb, i), sizeof(vg_series_row))) return 0;
    return vg_engine_stats_get(vg_run_engine(a)).kinetic_energy ==
           vg_engine_stats_get(vg_run_engine(b)).kinetic_energy;
}

/* A run stopped after @p polls stop points, resumed from its checkpoint file: the same bytes
 * as the uninterrupted run @p ref. */
static void stop_resume(vg_engine *(*make)(void), const vg_run_config *base, const vg_run *ref,
                        uint64_t polls, const char *path, const char *what)
{
    counter c;
    memset(&c, 0, sizeof c);
    c.stop_after = polls;
    c.ckpt_path = path;
    vg_run_config rc = *base;
    rc.hooks.ctx = &c;
    vg_engine *e = make();
    vg_run *r = NULL;
    vg_test(e && vg_run_new(e, &rc, NULL, &r) == VG_OK, "%s: run made", what);
    if (!r) return;
    vg_status st = vg_run_execute(r);
    vg_test(st == VG_EINTR && vg_run_summary_get(r).stopped && c.checkpoints == 1,
            "%s: the stop hook ends the run with VG_EINTR after one checkpoint", what);
    vg_test(vg_run_summary_get(r).t < vg_run_schedule_get(r).t_end, "%s: stopped early (t = %g)",
            what, vg_run_summary_get(r).t);
    vg_run_free(r);
    vg_engine_free(e);
    counter c2;
    memset(&c2, 0, sizeof c2);
    rc.hooks.ctx = &c2;
    vg_ckpt_reader *rd = NULL;
    vg_engine *e2 = NULL;
    vg_run *r2 = NULL;
    vg_test(vg_ckpt_reader_open(path, vg_engine_type_of(vg_run_engine(ref))->ckpt_kind, &rd) ==
                    VG_OK &&
                vg_engine_load(vg_engine_type_of(vg_run_engine(ref)), rd, 0, &e2) == VG_OK &&
                vg_run_new(e2, &rc, rd, &r2) == VG_OK,
            "%s: engine and run restored from the checkpoint", what);
    vg_ckpt_reader_free(rd);
    if (!r2) return;
    vg_test(vg_run_execute(r2) == VG_OK && same_run(ref, r2),
            "%s: resumed run gives the uninterrupted run's sampler sums and series bit for bit",
            what);
    vg_run_free(r2);
    vg_engine_free(e2);
}

/* --- a third engine: free flight with specular walls --------------------------------------- */

typedef struct flight {
    size_t n;
    double t, lx, ly;
    double x0[8], y0[8], vx[8], vy[8];
    double x[8], y[8], ux[8], uy[8];
    int broken;
} flight;

/* Position of an unfolded coordinate in a box [0, l] with specular walls; sign of velocity. */
static double fold(double s, double l, double *sign)
{
    double m = fmod(s, 2.0 * l);
    if (m < 0) m += 2.0 * l;
    *sign = m <= l ? 1.0 : -1.0;
    return m <= l ? m : 2.0 * l - m;
}
static vg_status fl_create(const void *cfg, void **sim)
{
    flight *f = calloc(1, sizeof *f);
    if (!f) return VG_ENOMEM;
    (void)cfg;
    f->n = 8;
    f->lx = 2.0;
    f->ly = 1.0;
    for (size_t i = 0; i < f->n; ++i) {
        f->x0[i] = 0.1 + 0.2 * (double)i;
        f->y0[i] = 0.5;
        f->vx[i] = 0.3 + 0.1 * (double)i;
        f->vy[i] = (i % 2 ? -0.7 : 0.4);
    }
    *sim = f;
    return VG_OK;
}
static void fl_destroy(void *sim)
{
    free(sim);
}
static vg_status fl_run_until(void *sim, double t)
{
    ((flight *)sim)->t = t;
    return VG_OK;
}
static double fl_time(const void *sim)
{
    return ((const flight *)sim)->t;
}
static size_t fl_n(const void *sim)
{
    return ((const flight *)sim)->n;
}
static void fl_view(const void *sim, double *buf, vg_engine_view *v)
{
    flight *f = (flight *)(uintptr_t)sim;
    (void)buf;
    for (size_t i = 0; i < f->n; ++i) {
        double sx, sy;
        f->x[i] = fold(f->x0[i] + f->vx[i] * f->t, f->lx, &sx);
        f->y[i] = fold(f->y0[i] + f->vy[i] * f->t, f->ly, &sy);
        f->ux[i] = sx * f->vx[i];
        f->uy[i] = sy * f->vy[i];
    }
    v->n = f->n;
    v->x = f->x;
    v->y = f->y;
    v->vx = f->ux;
    v->vy = f->uy;
}
static vg_engine_stats fl_stats(const void *sim)
{
    const flight *f = sim;
    vg_engine_stats s;
    memset(&s, 0, sizeof s);
    for (size_t i = 0; i < f->n; ++i)
        s.kinetic_energy += 0.5 * (f->vx[i] * f->vx[i] + f->vy[i] * f->vy[i]);
    return s;
}
static vg_status fl_check(const void *sim)
{
    return ((const flight *)sim)->broken ? VG_FAIL(VG_EPHYS, "free flight: broken") : VG_OK;
}
static vg_status fl_fault(void *sim, size_t i)
{
    (void)i;
    ((flight *)sim)->broken = 1;
    return VG_OK;
}
static vg_status fl_save(const void *sim, vg_ckpt_writer *w)
{
    return vg_ckpt_add_doubles(w, VG_CKPT_TAG('F', 'L', 'T', 'T'), &((const flight *)sim)->t, 1);
}
static vg_status fl_load(vg_ckpt_reader *r, int n_threads, void **sim)
{
    (void)n_threads;
    vg_status st = fl_create(NULL, sim);
    if (st != VG_OK) return st;
    return vg_ckpt_get_doubles(r, VG_CKPT_TAG('F', 'L', 'T', 'T'), &((flight *)*sim)->t, 1);
}
static vg_engine_units fl_units(const void *sim)
{
    const flight *f = sim;
    vg_engine_units u = {f->lx, f->ly, 1.0, 1.0, 0.0, 0.0, VG_WALL_PERIODIC, "lambda_bar"};
    return u;
}
static const vg_engine_type flight_type = {"flight",
                                           VG_CKPT_TAG('F', 'L', 'Y', 'T'),
                                           fl_create,
                                           fl_destroy,
                                           fl_run_until,
                                           fl_time,
                                           fl_n,
                                           fl_view,
                                           0,
                                           fl_stats,
                                           fl_check,
                                           fl_fault,
                                           fl_save,
                                           fl_load,
                                           fl_units};

int main(void)
{
    const char *dir = vg_test_tmpdir("run");
    char path[1024];
    snprintf(path, sizeof path, "%s/ck.vgck", dir);

    /* DSMC (stepped): counts on the step lattice. */
    {
        counter c;
        memset(&c, 0, sizeof c);
        vg_engine *e = dsmc_engine();
        vg_test(e != NULL, "DSMC engine made: %s", e ? "" : vg_errmsg());
        if (!e) return vg_test_summary("test_run");
        const vg_engine_units u = vg_engine_units_get(e);
        vg_test(u.dt > 0 && u.lambda_bar == 1.0 && u.margin == 0.0 && u.lx == 3.0,
                "DSMC units: stepped, lambda_bar = 1, point particles");
        /* t_end 100.3 dt -> 100 steps; transient 10.2 dt -> first snapshot at step 11; every
         * 3 steps: steps 11, 14, ..., 98 = 30 snapshots; rows every 7 steps: 14 + t = 0 + end. */
        vg_run_config rc = config(100.3 * u.dt, 10.2 * u.dt, 3.0 * u.dt, 7.0 * u.dt, &c);
        rc.frame_every = 25.0 * u.dt;
        rc.checkpoint_every = 40.0 * u.dt;
        vg_run *r = NULL;
        vg_test(vg_run_new(e, &rc, NULL, &r) == VG_OK, "DSMC run made");
        const vg_run_schedule s = vg_run_schedule_get(r);
        vg_test(s.n_steps == 100 && s.first_sample == 11 && s.sample_steps == 3 &&
                    s.series_steps == 7 && s.frame_steps == 25,
                "DSMC schedule on the step lattice (100, 11, 3, 7, 25)");
        vg_test_int(vg_run_execute(r), VG_OK, "DSMC run completes");
        vg_run_summary m = vg_run_summary_get(r);
        vg_test_int((long long)m.snapshots, 30, "DSMC: snapshots at steps 11, 14, ..., 98");
        vg_test_int((long long)c.samples, 30, "DSMC: the sample hook saw each snapshot");
        vg_test_int((long long)c.frames, 5, "DSMC: frames at steps 0, 25, 50, 75, 100");
        vg_test_int((long long)c.checkpoints, 2, "DSMC: checkpoints at steps 40 and 80");
        vg_test_int((long long)vg_series_length(vg_run_series(r)), 16,
                    "DSMC: series rows at t = 0, every 7 steps and at step 100");
        vg_test(m.window_started && m.window_start == 11.0 * u.dt,
                "DSMC: the averaging window starts at the first snapshot");
        energy_balance(r, "DSMC");
        const vg_dsmc *ds = vg_engine_sim(e);
        const vg_dsmc_stats dst = vg_dsmc_stats_get(ds);
        const vg_engine_stats est = vg_engine_stats_get(e);
        vg_test(dst.steps == 100 && dst.collisions == vg_dsmc_collisions(ds) &&
                    dst.candidates == vg_dsmc_candidates(ds) && dst.collisions > 0 &&
                    est.collisions == dst.collisions && est.dissipated == dst.dissipated &&
                    est.wall.energy == dst.drive.energy && dst.drive.hits > 0,
                "DSMC stats: one struct as the getters, and as the engine interface's");
        rc.frame_every = 0;
        rc.checkpoint_every = 0;
        vg_run_free(r);
        vg_engine_free(e);
        /* The reference without frames or checkpoints, then the stop/resume. */
        memset(&c, 0, sizeof c);
        e = dsmc_engine();
        vg_run_new(e, &rc, NULL, &r);
        vg_run_execute(r);
        stop_resume(dsmc_engine, &rc, r, 9, path, "DSMC");
        vg_run_free(r);
        vg_engine_free(e);
    }

    /* MD (event-driven): counts at the schedule's times. */
    {
        counter c;
        memset(&c, 0, sizeof c);
        vg_engine *e = md_engine();
        vg_test(e != NULL, "MD engine made");
        if (!e) return vg_test_summary("test_run");
        const vg_engine_units u = vg_engine_units_get(e);
        const double nb = (double)vg_engine_n_particles(e) / (40.0 * 30.0);
        vg_test(u.dt == 0 && u.margin == 0.5 &&
                    fabs(u.lambda_bar - 1.0 / (2.0 * sqrt(2.0) * nb)) < 1e-12 * u.lambda_bar &&
                    u.time_scale == u.lambda_bar,
                "MD units: event-driven, lambda_bar = 1/(2 sqrt 2 n_bar sigma), disks");
        /* Snapshots at 50 + 7k up to 400: k = 0..50 = 51; rows every 30: 13 + t = 0 + end. */
        vg_run_config rc = config(400.0, 50.0, 7.0, 30.0, &c);
        rc.frame_every = 100.0;
        vg_run *r = NULL;
        vg_test(vg_run_new(e, &rc, NULL, &r) == VG_OK && vg_run_execute(r) == VG_OK,
                "MD run completes");
        vg_run_summary m = vg_run_summary_get(r);
        vg_test_int((long long)m.snapshots, 51, "MD: snapshots at t = 50 + 7 k <= 400");
        vg_test_int((long long)c.frames, 5, "MD: frames at t = 0, 100, ..., 400");
        vg_test_int((long long)m.frames, 5, "MD: the summary counts them");
        vg_test_int((long long)vg_series_length(vg_run_series(r)), 15,
                    "MD: series rows at t = 0, every 30 and at t = 400");
        energy_balance(r, "MD");
        vg_run_free(r);
        vg_engine_free(e);
        rc.frame_every = 0;
        e = md_engine();
        vg_run_new(e, &rc, NULL, &r);
        vg_run_execute(r);
        stop_resume(md_engine, &rc, r, 20, path, "MD");
        vg_run_free(r);
        vg_engine_free(e);
    }

    /* nearest_step: a stepped engine on the schedule's times; first_sample continues a schedule;
     * vg_run_finish ends a run early with VG_OK. */
    {
        counter c;
        memset(&c, 0, sizeof c);
        vg_engine *e = dsmc_engine();
        const double dt = vg_engine_units_get(e).dt;
        /* snapshots at 0.37 + 0.37 k (k = 0..9): 10, each at the step nearest its time */
        vg_run_config rc = config(0.37 + 9.0 * 0.37, 0.37, 0.37, 0.0, &c);
        rc.mx = 0;
        rc.nearest_step = 1;
        vg_run *r = NULL;
        vg_test(vg_run_new(e, &rc, NULL, &r) == VG_OK && vg_run_execute(r) == VG_OK,
                "nearest-step run completes");
        const double t_last = vg_engine_time(e);
        vg_test(c.samples == 10 && fabs(t_last - 3.7) <= 0.5 * dt && vg_run_series(r) == NULL,
                "nearest step: 10 snapshots, the last within dt/2 of t = 3.7 (t = %g)", t_last);
        vg_run_free(r);
        /* continue the same engine: snapshots k = 10..19 */
        rc.first_sample = 10;
        rc.t_end = 0.37 + 19.0 * 0.37;
        vg_test(vg_run_new(e, &rc, NULL, &r) == VG_OK && vg_run_execute(r) == VG_OK &&
                    c.samples == 20 && fabs(vg_engine_time(e) - 7.4) <= 0.5 * dt,
                "first_sample continues the schedule: 20 snapshots, the last at t = 7.4");
        vg_run_free(r);
        rc.first_sample = 0;
        rc.nearest_step = 0;
        vg_test(vg_run_new(e, &rc, NULL, &r) == VG_OK && r, "lattice run on the same engine");
        vg_run_free(r);
        rc.first_sample = 3;
        vg_test(vg_run_new(e, &rc, NULL, &r) == VG_EINVAL,
                "first_sample on the step lattice is refused");
        vg_engine_free(e);
    }
    {
        counter c;
        memset(&c, 0, sizeof c);
        vg_engine *e = md_engine();
        vg_run_config rc = config(400.0, 0.0, 10.0, 0.0, &c);
        rc.hooks.sample = finish_at_5;
        vg_run *r = NULL;
        vg_test(vg_run_new(e, &rc, NULL, &r) == VG_OK && vg_run_execute(r) == VG_OK &&
                    c.samples == 5 && vg_engine_time(e) == 40.0,
                "vg_run_finish from a hook ends the run there with VG_OK (t = %g)",
                vg_engine_time(e));
        vg_run_free(r);
        vg_engine_free(e);
    }

    /* A failing invariant check stops the run with VG_EPHYS and no checkpoint after it. */
    {
        counter c;
        memset(&c, 0, sizeof c);
        vg_engine *e = dsmc_engine();
        const double dt = vg_engine_units_get(e).dt;
        c.fault = 1;
        c.fault_t = 20.0 * dt;
        vg_run_config rc = config(60.0 * dt, 0.0, dt, 10.0 * dt, &c);
        rc.checkpoint_every = 2.0 * dt;
        vg_run *r = NULL;
        vg_run_new(e, &rc, NULL, &r);
        vg_status st = vg_run_execute(r);
        vg_test(st == VG_EPHYS && strstr(vg_errmsg(), "invariant check failed at t = ") &&
                    strstr(vg_errmsg(), "last checkpoint kept"),
                "a broken state: VG_EPHYS, \"%s\"", vg_errmsg());
        vg_test(vg_run_summary_get(r).t < 60.0 * dt, "the run stopped at the failing check");
        vg_run_free(r);
        vg_engine_free(e);
    }

    /* Refused schedules. */
    {
        counter c;
        memset(&c, 0, sizeof c);
        vg_engine *e = md_engine();
        vg_run *r = NULL;
        vg_run_config bad[4] = {config(0.0, 0.0, 1.0, 1.0, &c), config(10.0, 10.0, 1.0, 1.0, &c),
                                config(10.0, 0.0, 0.0, 1.0, &c), config(10.0, 0.0, 1.0, -1.0, &c)};
        const char *why[4] = {"t_end 0", "transient = t_end", "sample_every 0", "series_every < 0"};
        for (int i = 0; i < 4; ++i)
            vg_test(vg_run_new(e, &bad[i], NULL, &r) == VG_EINVAL && r == NULL, "refused: %s (%s)",
                    why[i], vg_errmsg());
        vg_engine_free(e);
    }

    /* A third engine, defined only here, through the same driver. */
    {
        counter c;
        memset(&c, 0, sizeof c);
        vg_engine *e = NULL;
        vg_test(vg_engine_new(&flight_type, "", &e) == VG_OK, "free-flight engine made");
        vg_run_config rc = config(10.0, 1.0, 0.5, 2.0, &c);
        vg_run *r = NULL;
        vg_test(vg_run_new(e, &rc, NULL, &r) == VG_OK && vg_run_execute(r) == VG_OK,
                "the driver runs an engine it does not know");
        vg_run_summary m = vg_run_summary_get(r);
        vg_test_int((long long)m.snapshots, 19, "free flight: snapshots at 1 + 0.5 k <= 10");
        vg_test(m.ke_final == m.ke_initial && m.mean_wall_power == 0.0,
                "free flight: kinetic energy constant, no wall power");
        const vg_sample *smp = vg_run_sample(r);
        double cnt[24], tot = 0;
        vg_sample_counts(smp, cnt);
        for (int b = 0; b < 24; ++b)
            tot += cnt[b];
        vg_test_rel(tot, 8.0 * 19.0, 1e-12,
                    "free flight: every particle counted in every snapshot");
        vg_run_free(r);
        vg_engine_free(e);
    }
    return vg_test_summary("test_run");
}
