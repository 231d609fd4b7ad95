/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The run driver (include/vibrogas/run.h): one schedule, one loop, for every engine. */
#include "vibrogas/run.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Checkpoint records of a run, beside the engine's. */
#define TAG_SAMP VG_CKPT_TAG('S', 'A', 'M', 'P')
#define TAG_SERS VG_CKPT_TAG('S', 'E', 'R', 'S')
#define TAG_LOOP VG_CKPT_TAG('L', 'O', 'O', 'P')

/* A stepped engine's stop points are at most this many steps apart (stop-hook latency). */
#define STEPS_MAX 16

/* Loop state besides the engine, sampler and series. */
typedef struct run_loop {
    double ke0;                      /* kinetic energy at t = 0 */
    double started;                  /* 1 once the window after the transient began */
    double avg_t0, w_at, m_at, d_at; /* window start: time, wall energy and momentum, dissipation */
    double prev_t, prev_w, prev_d;   /* previous series row: time, wall energy, dissipation */
    double k_sample, k_series, k_frame, frames; /* event-driven schedule's counters */
} run_loop;

/*
 * The LOOP record. A stepped schedule derives its counters from the step count, so its record
 * holds the first nine values; an event-driven one stores the counters too. Each layout is the
 * one `vibrogas dsmc` and `vibrogas md` wrote before the driver existed, so their checkpoints
 * still resume.
 */
enum { N_STEPPED = 9, N_EVENT = 13 };

static size_t pack(const run_loop *l, int stepped, double *v)
{
    if (stepped) {
        const double s[N_STEPPED] = {l->ke0,  l->started, l->avg_t0, l->w_at,  l->m_at,
                                     l->d_at, l->prev_t,  l->prev_w, l->prev_d};
        memcpy(v, s, sizeof s);
        return N_STEPPED;
    }
    const double s[N_EVENT] = {l->ke0,     l->avg_t0,   l->w_at,     l->d_at,    l->m_at,
                               l->started, l->k_sample, l->k_series, l->k_frame, l->frames,
                               l->prev_w,  l->prev_d,   l->prev_t};
    memcpy(v, s, sizeof s);
    return N_EVENT;
}

static void unpack(run_loop *l, int stepped, const double *v)
{
    memset(l, 0, sizeof *l);
    l->ke0 = v[0];
    if (stepped) {
        l->started = v[1];
        l->avg_t0 = v[2];
        l->w_at = v[3];
        l->m_at = v[4];
        l->d_at = v[5];
        l->prev_t = v[6];
        l->prev_w = v[7];
        l->prev_d = v[8];
        return;
    }
    l->avg_t0 = v[1];
    l->w_at = v[2];
    l->d_at = v[3];
    l->m_at = v[4];
    l->started = v[5];
    l->k_sample = v[6];
    l->k_series = v[7];
    l->k_frame = v[8];
    l->frames = v[9];
    l->prev_w = v[10];
    l->prev_d = v[11];
    l->prev_t = v[12];
}

struct vg_run {
    vg_engine *e;
    vg_run_config c;
    vg_run_schedule s;
    int stepped, fresh, stopped, finish;
    vg_sample *smp;
    vg_series *ser;
    run_loop lp;
    double next_ckpt;
};

vg_run_config vg_run_config_default(void)
{
    vg_run_config c;
    memset(&c, 0, sizeof c);
    return c;
}

/* Whole steps of a time interval: round(t / dt), clamped to [1, 2^32]. */
static uint64_t steps_of(double t, double dt)
{
    const double q = floor(t / dt + 0.5);
    return q < 1.0 ? 1 : q > 4294967296.0 ? (uint64_t)1 << 32 : (uint64_t)q;
}

static vg_status resolve(vg_run *r)
{
    const vg_run_config *c = &r->c;
    vg_run_schedule *s = &r->s;
    memset(s, 0, sizeof *s);
    if (!(c->t_end > 0.0) || !isfinite(c->t_end))
        return VG_FAIL(VG_EINVAL, "run: the end time must be > 0, got %g", c->t_end);
    if (!(c->sample_every > 0.0))
        return VG_FAIL(VG_EINVAL, "run: the sampling interval must be > 0, got %g",
                       c->sample_every);
    if (!(c->series_every >= 0.0 && c->frame_every >= 0.0 && c->checkpoint_every >= 0.0))
        return VG_FAIL(VG_EINVAL, "run: series, frame and checkpoint intervals must be >= 0");
    s->dt = vg_engine_units_get(r->e).dt;
    /* "stepped" below: the step-lattice schedule */
    r->stepped = s->dt > 0.0 && !c->nearest_step;
    if (r->stepped && c->first_sample)
        return VG_FAIL(VG_EINVAL, "run: first_sample continues a time-driven schedule only");
    s->transient = c->transient;
    if (r->stepped) {
        const double q = floor(c->t_end / s->dt + 0.5);
        if (!(q <= 4294967295.0))
            return VG_FAIL(VG_EINVAL,
                           "run: the run needs %.4g steps of dt = %g; at most 2^32 - 1 are "
                           "possible",
                           q, s->dt);
        s->n_steps = q < 1.0 ? 1 : (uint64_t)q;
        s->t_end = (double)s->n_steps * s->dt;
        s->first_sample = (uint64_t)ceil(c->transient / s->dt - 1e-9);
        s->sample_steps = steps_of(c->sample_every, s->dt);
        s->sample_every = (double)s->sample_steps * s->dt;
        if (c->series_every > 0.0) {
            s->series_steps = steps_of(c->series_every, s->dt);
            s->series_every = (double)s->series_steps * s->dt;
        }
        if (c->frame_every > 0.0) {
            s->frame_steps = steps_of(c->frame_every, s->dt);
            s->frame_every = (double)s->frame_steps * s->dt;
        }
    } else {
        s->t_end = c->t_end;
        s->sample_every = c->sample_every;
        s->series_every = c->series_every;
        s->frame_every = c->frame_every;
    }
    if (!(c->transient >= 0.0 && c->transient < s->t_end))
        return VG_FAIL(VG_EINVAL, "run: the transient %g must be in [0, %g), the run's length",
                       c->transient, s->t_end);
    return VG_OK;
}

vg_status vg_run_new(vg_engine *e, const vg_run_config *cfg, vg_ckpt_reader *resume, vg_run **out)
{
    *out = NULL;
    if (!e || !cfg) return VG_FAIL(VG_EINVAL, "run: NULL engine or configuration");
    vg_run *r = calloc(1, sizeof *r);
    if (!r) return VG_FAIL(VG_ENOMEM, "run: allocation");
    r->e = e;
    r->c = *cfg;
    vg_status st = resolve(r);
    if (st == VG_OK && cfg->mx > 0) {
        vg_engine_units u = vg_engine_units_get(e);
        vg_sample_config sc = {cfg->mx, cfg->my, u.lx, u.ly, 1.0, u.margin};
        st = vg_sample_new(&sc, &r->smp);
    }
    if (st == VG_OK && cfg->series_every > 0.0) st = vg_series_new(&r->ser);
    if (st == VG_OK && resume) {
        double v[N_EVENT];
        size_t n = r->stepped ? N_STEPPED : N_EVENT;
        if (r->smp) st = vg_sample_load_from(r->smp, resume, TAG_SAMP);
        if (st == VG_OK && r->ser) st = vg_series_load_from(r->ser, resume, TAG_SERS);
        if (st == VG_OK) st = vg_ckpt_get_doubles(resume, TAG_LOOP, v, n);
        if (st == VG_OK) unpack(&r->lp, r->stepped, v);
    } else if (st == VG_OK) {
        r->fresh = 1;
        r->lp.ke0 = vg_engine_stats_get(e).kinetic_energy;
        r->lp.started = r->stepped && r->s.first_sample == 0;
        r->lp.k_series = 1;
        r->lp.k_sample = (double)cfg->first_sample;
        if (r->ser) {
            vg_series_row row0 = {0.0, r->lp.ke0, 0.0, 0.0, 0};
            st = vg_series_append(r->ser, &row0);
        }
    }
    if (st != VG_OK) {
        vg_run_free(r);
        return st;
    }
    /* The next checkpoint: the first multiple of the interval after the current time. */
    r->next_ckpt = INFINITY;
    if (cfg->checkpoint_every > 0.0)
        r->next_ckpt =
            (floor(vg_engine_time(e) / cfg->checkpoint_every) + 1.0) * cfg->checkpoint_every;
    *out = r;
    return VG_OK;
}

void vg_run_free(vg_run *r)
{
    if (!r) return;
    vg_sample_free(r->smp);
    vg_series_free(r->ser);
    free(r);
}

vg_status vg_run_save_to(const vg_run *r, vg_ckpt_writer *w)
{
    double v[N_EVENT];
    size_t n = pack(&r->lp, r->stepped, v);
    vg_status st = vg_engine_save_to(r->e, w);
    if (st != VG_OK) return st;
    if (r->smp && (st = vg_sample_save_to(r->smp, w, TAG_SAMP)) != VG_OK) return st;
    if (r->ser && (st = vg_series_save_to(r->ser, w, TAG_SERS)) != VG_OK) return st;
    return vg_ckpt_add_doubles(w, TAG_LOOP, v, n);
}

/* Non-zero when time t reached the next checkpoint time; advances it. */
static int ckpt_due(vg_run *r, double t)
{
    if (!(t >= r->next_ckpt)) return 0;
    while (r->next_ckpt <= t)
        r->next_ckpt += r->c.checkpoint_every;
    return 1;
}

/* The series row at time t: averages since the previous row. Nothing if t is not later. */
static vg_status series_row(vg_run *r, double t, const vg_engine_stats *es)
{
    run_loop *l = &r->lp;
    if (!r->ser || !(t > l->prev_t)) return VG_OK;
    vg_series_row row = {t, es->kinetic_energy, (es->wall.energy - l->prev_w) / (t - l->prev_t),
                         (es->dissipated - l->prev_d) / (t - l->prev_t), es->collisions};
    l->prev_t = t;
    l->prev_w = es->wall.energy;
    l->prev_d = es->dissipated;
    return vg_series_append(r->ser, &row);
}

static void window_start(vg_run *r, double t, const vg_engine_stats *es)
{
    r->lp.avg_t0 = t;
    r->lp.w_at = es->wall.energy;
    r->lp.m_at = es->wall.momentum;
    r->lp.d_at = es->dissipated;
    r->lp.started = 1;
}

static vg_status take_sample(vg_run *r)
{
    vg_engine_view v = vg_engine_view_get(r->e);
    if (r->smp) vg_sample_add(r->smp, v.n, v.x, v.y, v.vx, v.vy);
    return r->c.hooks.sample ? r->c.hooks.sample(r->c.hooks.ctx, r, &v) : VG_OK;
}

static vg_status check(vg_run *r, double t)
{
    if (r->c.hooks.before_check) r->c.hooks.before_check(r->c.hooks.ctx, r);
    vg_status st = vg_engine_check(r->e);
    if (st != VG_OK)
        return VG_FAIL(st, "invariant check failed at t = %g: %s (last checkpoint kept)", t,
                       vg_errmsg());
    return VG_OK;
}

/* What every stop point ends with: check, checkpoint, the stop's series row, progress. */
static vg_status stop_point(vg_run *r, double t, int regular, int due, int stop)
{
    const vg_run_hooks *h = &r->c.hooks;
    vg_status st = VG_OK;
    vg_engine_stats es = {0};
    if (regular || stop) es = vg_engine_stats_get(r->e); /* O(N): only for a series row */
    if (regular && (st = series_row(r, t, &es)) != VG_OK) return st;
    if ((due || stop || regular) && (st = check(r, t)) != VG_OK) return st;
    if ((due || stop) && h->checkpoint && (st = h->checkpoint(h->ctx, r)) != VG_OK) return st;
    if (stop && !regular && (st = series_row(r, t, &es)) != VG_OK) return st;
    if (h->progress) h->progress(h->ctx, r);
    if (stop) {
        r->stopped = 1;
        return VG_FAIL(VG_EINTR, "run stopped at t = %g", t);
    }
    return VG_OK;
}

/* The first multiple of m at or after k (m >= 1). */
static uint64_t next_multiple(uint64_t k, uint64_t m)
{
    return (k + m - 1) / m * m;
}

/* Stepped: the first step at or after k where anything happens, at most STEPS_MAX - 1 on. */
static uint64_t next_stop(const vg_run *r, uint64_t k)
{
    const vg_run_schedule *s = &r->s;
    uint64_t e = s->n_steps;
    if (k + STEPS_MAX - 1 < e) e = k + STEPS_MAX - 1;
    uint64_t ns = k <= s->first_sample
                      ? s->first_sample
                      : s->first_sample + next_multiple(k - s->first_sample, s->sample_steps);
    if (ns < e) e = ns;
    if (s->series_steps && next_multiple(k, s->series_steps) < e)
        e = next_multiple(k, s->series_steps);
    if (s->frame_steps && next_multiple(k, s->frame_steps) < e)
        e = next_multiple(k, s->frame_steps);
    if (isfinite(r->next_ckpt))
        for (uint64_t j = k; j < e; ++j)
            if ((double)j * s->dt >= r->next_ckpt) {
                e = j;
                break;
            }
    return e;
}

static vg_status execute_stepped(vg_run *r)
{
    const vg_run_schedule *s = &r->s;
    const vg_run_hooks *h = &r->c.hooks;
    vg_status st;
    uint64_t k = (uint64_t)floor(vg_engine_time(r->e) / s->dt + 0.5);
    while (k < s->n_steps) {
        k = next_stop(r, k + 1);
        if ((st = vg_engine_run_until(r->e, (double)k * s->dt)) != VG_OK) return st;
        const double t = vg_engine_time(r->e);
        if (!r->lp.started && k == s->first_sample) {
            vg_engine_stats es = vg_engine_stats_get(r->e);
            window_start(r, t, &es);
        }
        if (k >= s->first_sample && (k - s->first_sample) % s->sample_steps == 0 &&
            (st = take_sample(r)) != VG_OK)
            return st;
        if (s->frame_steps && k % s->frame_steps == 0 && h->frame &&
            (st = h->frame(h->ctx, r, k / s->frame_steps)) != VG_OK)
            return st;
        const int stop = h->stop && h->stop(h->ctx);
        const int regular = (s->series_steps && k % s->series_steps == 0) || k == s->n_steps;
        if ((st = stop_point(r, t, regular, ckpt_due(r, t), stop)) != VG_OK) return st;
        if (r->finish) return VG_OK;
    }
    return VG_OK;
}

static vg_status execute_events(vg_run *r)
{
    const vg_run_schedule *s = &r->s;
    const vg_run_hooks *h = &r->c.hooks;
    run_loop *l = &r->lp;
    vg_status st;
    for (;;) {
        const double t_s = s->transient + l->k_sample * s->sample_every;
        const double t_r = s->series_every > 0 ? l->k_series * s->series_every : INFINITY;
        const double t_d = s->frame_every > 0 ? l->k_frame * s->frame_every : INFINITY;
        double t = fmin(fmin(t_s, t_r), fmin(t_d, s->t_end));
        if (t < vg_engine_time(r->e)) t = vg_engine_time(r->e); /* resumed exactly at the end */
        if ((st = vg_engine_run_until(r->e, t)) != VG_OK) return st;
        if (!l->started && t >= s->transient) {
            vg_engine_stats es = vg_engine_stats_get(r->e);
            window_start(r, t, &es);
        }
        if (t == t_s) {
            if ((st = take_sample(r)) != VG_OK) return st;
            l->k_sample++;
        }
        if (t == t_d) {
            if (h->frame && (st = h->frame(h->ctx, r, (uint64_t)l->k_frame)) != VG_OK) return st;
            l->frames++;
            l->k_frame++;
        }
        const int stop = h->stop && h->stop(h->ctx);
        const int last = t >= s->t_end;
        if (t == t_r) l->k_series++;
        if ((st = stop_point(r, t, t == t_r || last, ckpt_due(r, t), stop)) != VG_OK) return st;
        if (last || r->finish) return VG_OK;
    }
}

vg_status vg_run_execute(vg_run *r)
{
    const vg_run_hooks *h = &r->c.hooks;
    vg_status st;
    if (r->fresh && r->s.frame_every > 0) {
        if (h->frame && (st = h->frame(h->ctx, r, 0)) != VG_OK) return st;
        r->lp.frames = 1;
        r->lp.k_frame = 1;
    }
    r->fresh = 0;
    return r->stepped ? execute_stepped(r) : execute_events(r);
}

void vg_run_finish(vg_run *r)
{
    r->finish = 1;
}

vg_engine *vg_run_engine(const vg_run *r)
{
    return r->e;
}
const vg_sample *vg_run_sample(const vg_run *r)
{
    return r->smp;
}
const vg_series *vg_run_series(const vg_run *r)
{
    return r->ser;
}
vg_run_schedule vg_run_schedule_get(const vg_run *r)
{
    return r->s;
}

vg_run_summary vg_run_summary_get(const vg_run *r)
{
    vg_run_summary m;
    memset(&m, 0, sizeof m);
    vg_engine_stats es = vg_engine_stats_get(r->e);
    const run_loop *l = &r->lp;
    m.t = vg_engine_time(r->e);
    m.ke_initial = l->ke0;
    m.ke_final = es.kinetic_energy;
    m.window_started = l->started != 0;
    m.window_start = l->avg_t0;
    if (l->started && m.t > l->avg_t0) {
        const double d = m.t - l->avg_t0;
        m.mean_wall_power = (es.wall.energy - l->w_at) / d;
        m.mean_dissipation = (es.dissipated - l->d_at) / d;
        m.mean_wall_force = (es.wall.momentum - l->m_at) / d;
    }
    m.snapshots = r->smp ? vg_sample_snapshots(r->smp) : 0;
    if (r->stepped)
        m.frames =
            r->s.frame_steps ? 1 + (uint64_t)floor(m.t / r->s.dt + 0.5) / r->s.frame_steps : 0;
    else
        m.frames = (uint64_t)l->frames;
    m.stopped = r->stopped;
    return m;
}
