/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Runs sweep cases in blocks, detects the steady state and measures the order parameter. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "sweep_impl.h"
#include "vibrogas/io.h"
#include "vibrogas/refstate.h"
#include "vibrogas/run.h"
#include "vibrogas/transport.h"

vg_sweep_case vg_sweep_case_default(void)
{
    vg_sweep_case c = {.engine = VG_SWEEP_DSMC,
                       .alpha = 0.95,
                       .lx = 10.0,
                       .delta = 2.0,
                       .nu = 0.01,
                       .n_particles = 0,
                       .ppc = 0.0,
                       .dt_frac = 0.0,
                       .cell_frac = 0.0,
                       .dt_follow = 1,
                       .strip_lo = 0.75,
                       .strip_hi = 1.0,
                       .mx = 20,
                       .t_max = 2000.0,
                       .t_block = 25.0,
                       .t_sample = 0.5,
                       .until_steady = 0,
                       .min_blocks = 20,
                       .target_err = 1e-3,
                       .seed = 1,
                       .init_refstate = 0,
                       .stop_f1 = 0.0,
                       .rates = 0,
                       .series = 0};
    return c;
}

double vg_sweep_case_xi(const vg_sweep_case *c)
{
    if (!c) return NAN;
    double a = vg_transport_a(c->alpha, VG_SONINE_FULL);
    if (!(a > 0.0)) return NAN;
    double lx_over_lambda = c->lx;
    /* MD: the series' nominal nu (each case rounds N to an integer, which moves its own
     * xi_x* by about 1/N; run.json of the case reports that value). */
    if (c->engine == VG_SWEEP_MD) lx_over_lambda = vg_lx_over_lambda_md(c->nu, c->lx);
    return sqrt(a) * lx_over_lambda;
}

static double thread_cpu(void)
{
    struct timespec ts;
    if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts) != 0) return NAN;
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

double vg_sweep_lx_for_xi(vg_sweep_engine engine, double alpha, double xi, double nu)
{
    double a = vg_transport_a(alpha, VG_SONINE_FULL);
    if (!(a > 0.0)) return NAN;
    double lx_lambda = xi / sqrt(a);
    if (engine == VG_SWEEP_MD) /* Lx/lambda_bar = (8 sqrt 2/pi) nu Lx/sigma */
        return lx_lambda / (8.0 * sqrt(2.0) / VG_PI * nu);
    return lx_lambda;
}

size_t vg_sweep_case_my(const vg_sweep_case *c)
{
    double my = floor((double)c->mx * c->delta + 0.5);
    return my < 2.0 ? 2 : (size_t)my;
}

static vg_status check_case(const vg_sweep_case *c)
{
    if (!(c->t_block > 0.0 && c->t_sample > 0.0 && c->t_sample <= c->t_block))
        return VG_FAIL(VG_EINVAL, "sweep case: need 0 < t_sample <= t_block, got %g and %g",
                       c->t_sample, c->t_block);
    if (!(c->t_max >= c->t_block))
        return VG_FAIL(VG_EINVAL, "sweep case: t_max = %g shorter than one block (%g)", c->t_max,
                       c->t_block);
    if (c->mx < 4)
        return VG_FAIL(VG_EINVAL, "sweep case: mx = %zu, need >= 4 (the strip needs a column)",
                       c->mx);
    if (!(c->delta > 0.0)) return VG_FAIL(VG_EINVAL, "sweep case: delta = %g, need > 0", c->delta);
    if (!(c->stop_f1 >= 0.0 && c->stop_f1 < 1.0))
        return VG_FAIL(VG_EINVAL, "sweep case: stop_f1 = %g, need 0 <= stop_f1 < 1", c->stop_f1);
    return VG_OK;
}

/* Transient end (in blocks) from the kinetic-energy and |f1| block series. */
static size_t transient_blocks(const vg_order *o, int *steady)
{
    size_t nb = vg_order_n_blocks(o);
    double *ke = malloc((nb ? nb : 1) * sizeof *ke), *f = malloc((nb ? nb : 1) * sizeof *f);
    size_t d = nb / 2;
    *steady = 0;
    if (ke && f) {
        for (size_t i = 0; i < nb; ++i) {
            ke[i] = vg_order_block_monitor(o, i);
            f[i] = fabs(vg_order_block_f1(o, i));
        }
        vg_order_steady_result a, b;
        if (nb >= 20 && vg_order_steady(ke, nb, &a) == VG_OK &&
            vg_order_steady(f, nb, &b) == VG_OK) {
            d = a.trunc > b.trunc ? a.trunc : b.trunc;
            *steady = a.steady && b.steady;
        }
    }
    free(ke);
    free(f);
    return d;
}

static vg_status write_outputs(const char *dir, const vg_sweep_case *c, const vg_order *ord,
                               size_t first, vg_sample *acc, double lambda, size_t mx, size_t my,
                               double ly)
{
    char path[4096];
    vg_status st;
    /* fields.csv: lengths in lambda_bar. */
    if ((st = vg_io_join(path, sizeof path, dir, "fields.csv")) != VG_OK) return st;
    if ((st = vg_sample_write_csv(acc, path, 1.0 / lambda, 1.0)) != VG_OK) return st;
    /* blocks.csv */
    if ((st = vg_io_join(path, sizeof path, dir, "blocks.csv")) != VG_OK) return st;
    vg_afile *af = NULL;
    if ((st = vg_afile_open(path, &af)) != VG_OK) return st;
    FILE *fp = vg_afile_stream(af);
    fprintf(fp, "t,kinetic_energy,f1,transient\n");
    for (size_t i = 0; i < vg_order_n_blocks(ord); ++i)
        fprintf(fp, "%.17g,%.17g,%.17g,%d\n", vg_order_block_t(ord, i),
                vg_order_block_monitor(ord, i), vg_order_block_f1(ord, i), i < first);
    if ((st = vg_afile_commit(af)) != VG_OK) return st;
    /* rhobar.csv: y (lambda_bar), rho_bar and rho_x of every strip column. */
    double *cnt = malloc(mx * my * sizeof *cnt), *rho = malloc(mx * my * sizeof *rho),
           *rb = malloc(my * sizeof *rb);
    if (!cnt || !rho || !rb) {
        free(cnt);
        free(rho);
        free(rb);
        return VG_FAIL(VG_ENOMEM, "sweep: allocation");
    }
    vg_order_counts(ord, first, cnt);
    vg_order_rho_x(cnt, mx, my, rho);
    st = vg_order_rho_bar(cnt, mx, my, c->strip_lo, c->strip_hi, rb, NULL);
    if (st == VG_OK && (st = vg_io_join(path, sizeof path, dir, "rhobar.csv")) == VG_OK &&
        (st = vg_afile_open(path, &af)) == VG_OK) {
        fp = vg_afile_stream(af);
        fprintf(fp, "y,rho_bar");
        for (size_t ix = 0; ix < mx; ++ix) {
            double xc = ((double)ix + 0.5) / (double)mx;
            if (xc >= c->strip_lo && xc <= c->strip_hi) fprintf(fp, ",x=%.4g", xc * c->lx / lambda);
        }
        fprintf(fp, "\n");
        for (size_t iy = 0; iy < my; ++iy) {
            fprintf(fp, "%.17g,%.17g", ((double)iy + 0.5) * ly / (double)my / lambda, rb[iy]);
            for (size_t ix = 0; ix < mx; ++ix)
                if (((double)ix + 0.5) / (double)mx >= c->strip_lo &&
                    ((double)ix + 0.5) / (double)mx <= c->strip_hi)
                    fprintf(fp, ",%.17g", rho[iy * mx + ix]);
            fprintf(fp, "\n");
        }
        st = vg_afile_commit(af);
    }
    free(cnt);
    free(rho);
    free(rb);
    return st;
}

/* Growth criterion: blocks i-2..i all have |f_1| >= f_hi and >= 5 x their noise (so that
 * counting noise in a small box cannot fake it). */
static int grown_at(const double *f, const double *z, size_t i, double f_hi)
{
    if (i < 2) return 0;
    for (size_t k = i - 2; k <= i; ++k)
        if (!(fabs(f[k]) >= f_hi && fabs(f[k]) >= 5.0 * z[k])) return 0;
    return 1;
}

/* Stop rule of growth runs: the last three blocks meet the growth criterion at stop_f1. */
static int grown(const vg_sweep_case *c, vg_order *o)
{
    size_t nb = vg_order_n_blocks(o);
    if (!(c->stop_f1 > 0.0) || nb < 3) return 0;
    double f[3], z[3];
    for (size_t k = 0; k < 3; ++k) {
        f[k] = vg_order_block_f1(o, nb - 3 + k);
        z[k] = vg_order_block_noise(o, nb - 3 + k);
    }
    return grown_at(f, z, 2, c->stop_f1);
}

/* The block series (t, f_1, noise) and, with c->rates, the rate of the q = 1 mode: growth if
 * |f_1| reached f_hi, else damping of the post-transient series (from block @p first). */
static vg_status case_series(const vg_sweep_case *c, vg_order *o, size_t first,
                             vg_sweep_result *res)
{
    size_t nb = vg_order_n_blocks(o);
    double *sr = malloc(3 * (nb ? nb : 1) * sizeof *sr);
    if (!sr) return VG_FAIL(VG_ENOMEM, "sweep: series allocation");
    double *t = sr, *f = sr + nb, *z = sr + 2 * nb;
    for (size_t i = 0; i < nb; ++i) {
        t[i] = vg_order_block_t(o, i);
        f[i] = vg_order_block_f1(o, i);
        z[i] = vg_order_block_noise(o, i);
    }
    vg_status st = VG_OK;
    res->rate = (vg_order_rate){VG_RATE_NONE, NAN, NAN, NAN, NAN, 0};
    if (c->rates) {
        /* growth if the growth criterion holds somewhere (fit up to there), else damping */
        double f_hi = c->stop_f1 > 0.0 ? c->stop_f1 : 0.1;
        size_t g = 2;
        while (g < nb && !grown_at(f, z, g, f_hi))
            ++g;
        if (g < nb)
            st = vg_order_growth_rate(t, f, z, g + 1, f_hi, 3.0, &res->rate);
        else if (first < nb)
            st = vg_order_damping_rate(f + first, nb - first, c->t_block, 0.15, &res->rate);
    }
    if (st == VG_OK && c->series) {
        /* stored as three consecutive arrays of n_series */
        res->series = sr;
        res->n_series = nb;
    } else {
        free(sr);
    }
    return st;
}

/* A case in a directory checkpoints every SWEEP_CKPT_BLOCKS blocks, and at least
 * SWEEP_CKPT_TIME lambda_bar/v_b apart (src/sweep/resume.c); a checkpoint holds every block
 * so far, so beyond that the gap grows with the case: after block n the next one comes
 * max(gap, n / SWEEP_CKPT_GROWTH) blocks later. The bytes written over a case are then a few
 * times its last checkpoint instead of growing with the square of its length (a case of 5000
 * blocks of 2 lambda_bar/v_b writes ~200 MB per checkpoint), and a killed case loses at most
 * an eighth of its blocks. Where the checkpoints fall does not change any result. */
#define SWEEP_CKPT_GROWTH 8
#define SWEEP_CKPT_BLOCKS 4
#define SWEEP_CKPT_TIME   100.0

/* DIR/final.vgck: the engine at the end of a case, the start of the next case of a chain. */
static vg_status save_final(const char *dir, const vg_engine *e)
{
    char path[4096];
    vg_ckpt_writer *w = NULL;
    vg_status st = vg_io_join(path, sizeof path, dir, "final.vgck");
    if (st == VG_OK) st = vg_ckpt_writer_open(path, vg_engine_type_of(e)->ckpt_kind, &w);
    if (st != VG_OK) return st;
    if ((st = vg_engine_save_to(e, w)) != VG_OK) {
        vg_ckpt_writer_abort(w);
        return st;
    }
    return vg_ckpt_writer_commit(w);
}

/* A case's blocks, filled by the run driver's sample hook (below). */
typedef struct case_loop {
    const vg_sweep_case *c;
    const char *dir;
    vg_sample *blk; /* the current block's snapshots */
    vg_order *ord;
    double *cnt;
    double **raw; /* raw sampler sums of every block (to rebuild the post-transient fields) */
    size_t n_raw, cap_raw, raw_len;
    uint64_t per_block;
    size_t ns, every, j; /* snapshots per block, blocks between checks, in this block */
    size_t next_ck;      /* blocks done at the next checkpoint */
    double t, ke;        /* end of the last block (lambda_bar/v_b), kinetic energy sum */
} case_loop;

/* Blocks done at the checkpoint after the one at @p nb blocks (SWEEP_CKPT_GROWTH). */
static size_t ckpt_next(size_t every, size_t nb)
{
    const size_t g = nb / SWEEP_CKPT_GROWTH;
    return nb + (g > every ? g : every);
}

/* Keeps a copy of the block's raw sums. */
static vg_status keep_raw(case_loop *L)
{
    size_t len;
    const double *r = vg_sample_raw(L->blk, &len);
    if (L->n_raw == L->cap_raw) {
        size_t nc = L->cap_raw ? 2 * L->cap_raw : 64;
        double **nr = realloc(L->raw, nc * sizeof *nr);
        if (!nr) return VG_FAIL(VG_ENOMEM, "sweep: allocation");
        L->raw = nr;
        L->cap_raw = nc;
    }
    L->raw[L->n_raw] = malloc(len * sizeof **L->raw);
    if (!L->raw[L->n_raw]) return VG_FAIL(VG_ENOMEM, "sweep: allocation");
    memcpy(L->raw[L->n_raw++], r, len * sizeof *r);
    L->raw_len = len;
    return VG_OK;
}

/*
 * The sample hook of a case: snapshots into the block; at a block's end its |f_q| and kinetic
 * energy into the order accumulator, then the case's stopping rules (grown, steady), the
 * checkpoint every few blocks and on a stop request (after a passing invariant check: a
 * failing one ends the case and keeps the last good checkpoint).
 */
static vg_status case_sample(void *ctx, vg_run *r, const vg_engine_view *v)
{
    case_loop *L = ctx;
    const vg_sweep_case *c = L->c;
    vg_engine *e = vg_run_engine(r);
    if (L->j == 0) vg_sample_reset(L->blk); /* a new block (the scratch of a resume, too) */
    vg_sample_add(L->blk, v->n, v->x, v->y, v->vx, v->vy);
    L->ke += vg_engine_stats_get(e).kinetic_energy / (double)v->n;
    if (++L->j < L->ns) return VG_OK;
    L->j = 0;
    L->t += c->t_block;
    L->per_block = vg_sample_snapshots(L->blk);
    vg_sample_counts(L->blk, L->cnt);
    vg_status st = vg_order_add_block(L->ord, L->t, L->cnt, L->ke / (double)L->ns);
    L->ke = 0.0;
    if (st == VG_OK) st = keep_raw(L);
    if (st != VG_OK) return st;
    const size_t nb = vg_order_n_blocks(L->ord);
    if (grown(c, L->ord)) {
        vg_run_finish(r);
        return VG_OK;
    }
    if (c->until_steady && nb >= 20 && nb % 4 == 0) {
        int steady = 0;
        size_t d = transient_blocks(L->ord, &steady);
        vg_order_result orr;
        if (steady && nb - d >= c->min_blocks && vg_order_result_get(L->ord, d, &orr) == VG_OK &&
            (orr.f1_err <= c->target_err || orr.f1_abs >= 5.0 * orr.f1_err)) {
            vg_run_finish(r);
            return VG_OK;
        }
    }
    const int stop = c->stop && *c->stop;
    if ((nb % L->every == 0 || stop) && (st = vg_engine_check(e)) != VG_OK)
        return VG_FAIL(st, "sweep case Delta = %g, t = %g: %s (last checkpoint kept)", c->delta,
                       L->t, vg_errmsg());
    if (L->dir && (nb >= L->next_ck || stop)) {
        sweep_blocks b = {L->t, L->raw, L->n_raw, L->cap_raw, L->raw_len, L->per_block};
        if ((st = sweep_case_save(L->dir, c, e, L->ord, &b)) != VG_OK) return st;
        L->next_ck = ckpt_next(L->every, nb);
    }
    if (stop)
        return VG_FAIL(VG_EINTR, "sweep case Delta = %g stopped at t = %g%s", c->delta, L->t,
                       L->dir ? " (checkpoint written)" : "");
    return VG_OK;
}

vg_status vg_sweep_run_case(const vg_sweep_case *c, const char *dir, vg_sweep_result *res)
{
    if (!c || !res) return VG_FAIL(VG_EINVAL, "sweep: NULL argument");
    memset(res, 0, sizeof *res);
    res->delta = c->delta;
    res->steady_time = res->t_end = res->ke_mean = NAN;
    double cpu0 = thread_cpu();
    vg_status st = check_case(c);
    if (st != VG_OK) return res->status = st;
    if (c->stop && *c->stop)
        return res->status =
                   VG_FAIL(VG_EINTR, "sweep case Delta = %g not started (stopped)", c->delta);
    if (dir && c->resume) {
        /* Finished in an earlier run (same case, bit for bit): read back, not rerun. */
        int found = 0;
        if ((st = sweep_result_load(dir, c, res, &found)) != VG_OK) return res->status = st;
        if (found) return res->status;
    }
    vg_engine *e = NULL;
    if ((st = sweep_engine_new(c, &e)) != VG_OK) return res->status = st;
    const vg_engine_units u = vg_engine_units_get(e);
    const double lx = u.lx, ly = u.ly, lambda = u.lambda_bar;
    const size_t np = vg_engine_n_particles(e);
    res->lambda_bar = lambda;
    res->n_particles = np;
    size_t mx = c->mx, my = vg_sweep_case_my(c);
    /* The engine's margin: MD disk centres stay sigma/2 from every wall. */
    vg_sample_config sc = {.mx = mx, .my = my, .lx = lx, .ly = ly, .mass = 1.0, .margin = u.margin};
    vg_sample *blk = NULL, *acc = NULL;
    vg_order_config oc = vg_order_config_default(mx, my);
    oc.strip_lo = c->strip_lo;
    oc.strip_hi = c->strip_hi;
    vg_order *ord = NULL;
    vg_run *run = NULL;
    case_loop L = {c, dir, NULL, NULL, malloc(mx * my * sizeof(double)), NULL, 0, 0, 0, 0, 0, 0,
                   0, 0,   0.0,  0.0};
    if (!L.cnt) {
        st = VG_FAIL(VG_ENOMEM, "sweep: allocation");
        goto done;
    }
    if ((st = vg_sample_new(&sc, &blk)) != VG_OK || (st = vg_sample_new(&sc, &acc)) != VG_OK ||
        (st = vg_order_new(&oc, &ord)) != VG_OK)
        goto done;
    L.blk = blk;
    L.ord = ord;
    L.every = (size_t)ceil(SWEEP_CKPT_TIME / c->t_block - 1e-9);
    if (L.every < SWEEP_CKPT_BLOCKS) L.every = SWEEP_CKPT_BLOCKS;
    L.ns = (size_t)floor(c->t_block / c->t_sample + 0.5);
    if (L.ns < 1) L.ns = 1;
    size_t first = 0;
    int steady = 0;
    if (dir && c->resume) {
        /* Interrupted in an earlier run: continue from the case's checkpoint, bit for bit. */
        sweep_blocks b = {0};
        int found = 0;
        st = sweep_case_load(dir, c, &e, ord, blk, L.cnt, &b, &found);
        if (b.raw) {
            L.raw = b.raw;
            L.cap_raw = b.cap_raw;
            L.n_raw = b.n_raw;
            L.raw_len = b.raw_len;
            L.per_block = b.per_block;
            L.t = b.t;
        }
        if (st != VG_OK) goto done;
    }
    /* Blocks of t_block while a block's middle lies within t_max; ns snapshots each, at
     * k t_block/ns (k >= 1) in lambda_bar/v_b, each reached to the engine's nearest step. */
    size_t n_blocks = 0;
    for (double tb = 0.0; tb + 0.5 * c->t_block <= c->t_max; tb += c->t_block)
        ++n_blocks;
    const size_t done_blocks = vg_order_n_blocks(ord);
    L.next_ck = done_blocks ? ckpt_next(L.every, done_blocks) : L.every;
    if (n_blocks > done_blocks) {
        const double se = c->t_block / (double)L.ns * u.time_scale;
        vg_run_config rc = vg_run_config_default();
        rc.sample_every = se;
        rc.transient = se;
        rc.t_end = se + (double)(n_blocks * L.ns - 1) * se;
        rc.nearest_step = 1;
        rc.first_sample = done_blocks * L.ns;
        rc.hooks.ctx = &L;
        rc.hooks.sample = case_sample;
        if ((st = vg_run_new(e, &rc, NULL, &run)) != VG_OK || (st = vg_run_execute(run)) != VG_OK)
            goto done;
    }
    const double t = L.t;
    double **raw = L.raw;
    const size_t raw_len = L.raw_len;
    const uint64_t per_block = L.per_block;
    if ((st = vg_engine_check(e)) != VG_OK) {
        st = VG_FAIL(st, "sweep case Delta = %g, t = %g: %s", c->delta, t, vg_errmsg());
        goto done;
    }
    size_t nb = vg_order_n_blocks(ord);
    first = transient_blocks(ord, &steady);
    if (first >= nb) first = nb - 1;
    if ((st = vg_order_result_get(ord, first, &res->order)) != VG_OK) goto done;
    res->steady = steady;
    res->steady_time = first ? vg_order_block_t(ord, first - 1) : 0.0;
    res->t_end = t;
    res->samples = per_block * (uint64_t)(nb - first);
    double kes = 0.0;
    for (size_t i = first; i < nb; ++i)
        kes += vg_order_block_monitor(ord, i);
    res->ke_mean = kes / (double)(nb - first);
    if ((c->rates || c->series) && (st = case_series(c, ord, first, res)) != VG_OK) goto done;
    if (dir) {
        double *sum = calloc(raw_len, sizeof *sum);
        if (!sum) {
            st = VG_FAIL(VG_ENOMEM, "sweep: allocation");
            goto done;
        }
        for (size_t i = first; i < nb; ++i)
            for (size_t k = 0; k < raw_len; ++k)
                sum[k] += raw[i][k];
        st = vg_sample_restore(acc, sum, raw_len, res->samples);
        free(sum);
        if (st == VG_OK) st = write_outputs(dir, c, ord, first, acc, lambda, mx, my, ly);
    }
    if (dir && st == VG_OK && c->save_final) st = save_final(dir, e);
    if (dir && st == VG_OK) {
        res->cpu_seconds = thread_cpu() - cpu0;
        res->status = VG_OK;
        st = sweep_result_save(dir, c, res);
    }
done:
    vg_run_free(run);
    if (L.raw) {
        for (size_t i = 0; i < L.n_raw; ++i)
            free(L.raw[i]);
        free(L.raw);
    }
    free(L.cnt);
    vg_order_free(ord);
    vg_sample_free(blk);
    vg_sample_free(acc);
    vg_engine_free(e);
    res->cpu_seconds = thread_cpu() - cpu0;
    return res->status = st;
}

static double mono_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Reports one progress record under the monitor's lock (an own lock, not an unnamed critical
 * section, which the callback might use itself). */
static void report(void *lock, vg_sweep_monitor monitor, void *ctx, size_t *done, size_t *running,
                   size_t n, size_t batch, double delta, int finished, double t0)
{
#ifdef _OPENMP
    omp_set_lock((omp_lock_t *)lock);
#else
    (void)lock;
#endif
    if (finished) {
        --*running;
        ++*done;
    } else {
        ++*running;
    }
    vg_sweep_progress pg = {*done, n, *running, batch, delta, finished, mono_now() - t0};
    monitor(&pg, ctx);
#ifdef _OPENMP
    omp_unset_lock((omp_lock_t *)lock);
#endif
}

vg_status vg_sweep_run_monitored(const vg_sweep_case *cases, size_t n, const char *const *dirs,
                                 vg_sweep_result *res, size_t batch, vg_sweep_monitor monitor,
                                 void *ctx)
{
    if ((!cases || !res) && n) return VG_FAIL(VG_EINVAL, "sweep: NULL argument");
    long long ni = (long long)n;
    size_t done = 0, running = 0;
    const double t0 = mono_now();
#ifdef _OPENMP
    omp_lock_t lk;
    omp_init_lock(&lk);
    void *lock = &lk;
#else
    void *lock = NULL;
#endif
#pragma omp parallel for schedule(dynamic, 1)
    for (long long i = 0; i < ni; ++i) {
        if (monitor) report(lock, monitor, ctx, &done, &running, n, batch, cases[i].delta, 0, t0);
        vg_status st = vg_sweep_run_case(&cases[i], dirs ? dirs[i] : NULL, &res[i]);
        if (st != VG_OK && st != VG_EINTR)
            vg_log(VG_LOG_WARN, "sweep case Delta = %g failed: %s", cases[i].delta, vg_errmsg());
        if (monitor) report(lock, monitor, ctx, &done, &running, n, batch, cases[i].delta, 1, t0);
    }
#ifdef _OPENMP
    omp_destroy_lock(&lk);
#endif
    for (size_t i = 0; i < n; ++i)
        if (res[i].status == VG_EINTR)
            return VG_FAIL(VG_EINTR, "sweep stopped before its cases finished");
    return VG_OK;
}

vg_status vg_sweep_run(const vg_sweep_case *cases, size_t n, const char *const *dirs,
                       vg_sweep_result *res)
{
    return vg_sweep_run_monitored(cases, n, dirs, res, 0, NULL, NULL);
}
