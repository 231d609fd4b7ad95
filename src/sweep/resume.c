/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Sweep resume: finished cases read back from their result file, interrupted ones from their
 * checkpoint. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sweep_impl.h"
#include "vibrogas/io.h"

#define KIND_CASE VG_CKPT_TAG('S', 'W', 'P', 'C') /* case checkpoint */
#define KIND_RES  VG_CKPT_TAG('S', 'W', 'P', 'R') /* finished case */
#define T_CASD    VG_CKPT_TAG('C', 'A', 'S', 'D') /* case parameters, doubles */
#define T_CASU    VG_CKPT_TAG('C', 'A', 'S', 'U') /* case parameters, integers */
#define T_RESD    VG_CKPT_TAG('R', 'E', 'S', 'D') /* result doubles */
#define T_RESU    VG_CKPT_TAG('R', 'E', 'S', 'U') /* result integers */
#define T_BLKN    VG_CKPT_TAG('B', 'L', 'K', 'N') /* n blocks, raw length, snapshots per block */
#define T_BLKT    VG_CKPT_TAG('B', 'L', 'K', 'T') /* time at the end of the case so far */
#define T_BLTS    VG_CKPT_TAG('B', 'L', 'T', 'S') /* block end times */
#define T_BLKE    VG_CKPT_TAG('B', 'L', 'K', 'E') /* block monitors (kinetic energy) */
#define T_BLKR    VG_CKPT_TAG('B', 'L', 'K', 'R') /* raw sums of every block */
/* Optional records, present only when the case uses the options they hold, so that the files
 * of every other case are what they were before these options existed. */
#define T_CASX VG_CKPT_TAG('C', 'A', 'S', 'X') /* init_refstate, stop_f1, rates, series */
#define T_RATE VG_CKPT_TAG('R', 'A', 'T', 'E') /* kind, s, s_err, t0, t1, n_used */
#define T_BSER VG_CKPT_TAG('B', 'S', 'E', 'R') /* block series t, f1, noise */

enum { N_CASD = 13, N_CASU = 6, N_RESD = 18, N_RESU = 5 };

/* Every field of the case, so that only a bit-identical case reuses a file. */
static void case_pack(const vg_sweep_case *c, double *d, uint64_t *u)
{
    const double dd[N_CASD] = {c->alpha,   c->lx,        c->delta,     c->nu,       c->ppc,
                               c->dt_frac, c->cell_frac, c->strip_lo,  c->strip_hi, c->t_max,
                               c->t_block, c->t_sample,  c->target_err};
    const uint64_t uu[N_CASU] = {(uint64_t)c->engine,     (uint64_t)c->n_particles,
                                 (uint64_t)c->mx,         (uint64_t)c->until_steady,
                                 (uint64_t)c->min_blocks, c->seed};
    memcpy(d, dd, sizeof dd);
    memcpy(u, uu, sizeof uu);
}

static int case_has_extra(const vg_sweep_case *c)
{
    return c->init_refstate || c->stop_f1 != 0.0 || c->rates || c->series;
}

static void case_extra(const vg_sweep_case *c, double x[4])
{
    x[0] = c->init_refstate;
    x[1] = c->stop_f1;
    x[2] = c->rates;
    x[3] = c->series;
}

/* DSMC resolution options (subcells, dt_follow), present only when one is on (MD cases
 * ignore both, so their key has neither). */
#define T_CASR VG_CKPT_TAG('C', 'A', 'S', 'R')
static void case_reso(const vg_sweep_case *c, double x[2])
{
    const int dsmc = c->engine == VG_SWEEP_DSMC;
    x[0] = dsmc ? c->subcells : 0;
    x[1] = dsmc ? c->dt_follow : 0;
}

/* DSMC excluded volume (enskog_nu), present only when on. */
#define T_CASE VG_CKPT_TAG('C', 'A', 'S', 'E')

/* The start of a chain case: from another case's state (init_from) and saving its own. */
#define T_CASI VG_CKPT_TAG('S', 'C', 'S', 'I')
static void case_chain(const vg_sweep_case *c, double x[2])
{
    x[0] = c->init_from != NULL;
    x[1] = c->save_final;
}

static void case_add(vg_ckpt_writer *w, const vg_sweep_case *c)
{
    double d[N_CASD];
    uint64_t u[N_CASU];
    case_pack(c, d, u);
    vg_ckpt_add_doubles(w, T_CASD, d, N_CASD);
    vg_ckpt_add_u64s(w, T_CASU, u, N_CASU);
    if (case_has_extra(c)) {
        double x[4];
        case_extra(c, x);
        vg_ckpt_add_doubles(w, T_CASX, x, 4);
    }
    double ch[2];
    case_chain(c, ch);
    if (ch[0] != 0.0 || ch[1] != 0.0) vg_ckpt_add_doubles(w, T_CASI, ch, 2);
    double rs[2];
    case_reso(c, rs);
    if (rs[0] != 0.0 || rs[1] != 0.0) vg_ckpt_add_doubles(w, T_CASR, rs, 2);
    if (c->enskog_nu != 0.0) vg_ckpt_add_doubles(w, T_CASE, &c->enskog_nu, 1);
}

static vg_status case_check(vg_ckpt_reader *r, const vg_sweep_case *c, const char *path)
{
    double d[N_CASD], d2[N_CASD];
    uint64_t u[N_CASU], u2[N_CASU];
    vg_status st;
    if ((st = vg_ckpt_get_doubles(r, T_CASD, d2, N_CASD)) != VG_OK ||
        (st = vg_ckpt_get_u64s(r, T_CASU, u2, N_CASU)) != VG_OK)
        return st;
    case_pack(c, d, u);
    double x[4], x2[4] = {0.0, 0.0, 0.0, 0.0};
    case_extra(c, x);
    if (vg_ckpt_has(r, T_CASX) && (st = vg_ckpt_get_doubles(r, T_CASX, x2, 4)) != VG_OK) return st;
    double ch[2], ch2[2] = {0.0, 0.0};
    case_chain(c, ch);
    if (vg_ckpt_has(r, T_CASI) && (st = vg_ckpt_get_doubles(r, T_CASI, ch2, 2)) != VG_OK) return st;
    double rs[2], rs2[2] = {0.0, 0.0};
    case_reso(c, rs);
    if (vg_ckpt_has(r, T_CASR) && (st = vg_ckpt_get_doubles(r, T_CASR, rs2, 2)) != VG_OK) return st;
    double en2 = 0.0;
    if (vg_ckpt_has(r, T_CASE) && (st = vg_ckpt_get_doubles(r, T_CASE, &en2, 1)) != VG_OK)
        return st;
    const int same_but_reso = memcmp(d, d2, sizeof d) == 0 && memcmp(u, u2, sizeof u) == 0 &&
                              memcmp(x, x2, sizeof x) == 0 && memcmp(ch, ch2, sizeof ch) == 0 &&
                              memcmp(&c->enskog_nu, &en2, sizeof en2) == 0;
    if (same_but_reso && rs[0] == rs2[0] && rs[1] != rs2[1])
        /* Sweeps before dt_follow was the default ran plain steps. */
        return VG_FAIL(VG_EINVAL,
                       "'%s' was run %s sub-steps that follow the state; resume it with%s "
                       "--no-dt-follow, or use another output directory",
                       path, rs2[1] != 0.0 ? "with" : "without", rs2[1] != 0.0 ? "out" : "");
    if (!same_but_reso || memcmp(rs, rs2, sizeof rs) != 0)
        return VG_FAIL(VG_EINVAL,
                       "'%s' belongs to a case with other parameters (Delta = %g, seed %llu); "
                       "use another output directory",
                       path, d2[2], (unsigned long long)u2[5]);
    return VG_OK;
}

/* The rate and series records of a finished case (written when the case asks for them). */
static void extras_add(vg_ckpt_writer *w, const vg_sweep_case *c, const vg_sweep_result *res)
{
    if (c->rates) {
        const vg_order_rate *q = &res->rate;
        const double d[6] = {(double)q->kind, q->s, q->s_err, q->t0, q->t1, (double)q->n_used};
        vg_ckpt_add_doubles(w, T_RATE, d, 6);
    }
    if (c->series && res->n_series) vg_ckpt_add_doubles(w, T_BSER, res->series, 3 * res->n_series);
}

static vg_status extras_get(vg_ckpt_reader *r, const vg_sweep_case *c, vg_sweep_result *res)
{
    vg_status st;
    if (c->rates) {
        double d[6];
        if ((st = vg_ckpt_get_doubles(r, T_RATE, d, 6)) != VG_OK) return st;
        res->rate = (vg_order_rate){(vg_order_rate_kind)d[0], d[1], d[2], d[3], d[4], (size_t)d[5]};
    }
    if (c->series && vg_ckpt_has(r, T_BSER)) {
        const void *data;
        size_t size;
        if ((st = vg_ckpt_find(r, T_BSER, &data, &size)) != VG_OK) return st;
        size_t nv = size / sizeof(double);
        if (nv % 3 != 0) return VG_FAIL(VG_EFORMAT, "sweep result: series of %zu values", nv);
        res->series = malloc((nv ? nv : 1) * sizeof *res->series);
        if (!res->series) return VG_FAIL(VG_ENOMEM, "sweep result: series");
        if ((st = vg_ckpt_get_doubles(r, T_BSER, res->series, nv)) != VG_OK) return st;
        res->n_series = nv / 3;
    }
    return VG_OK;
}

vg_status sweep_result_load(const char *dir, const vg_sweep_case *c, vg_sweep_result *res,
                            int *found)
{
    *found = 0;
    char path[4096];
    vg_status st = vg_io_join(path, sizeof path, dir, "result.vgck");
    if (st != VG_OK || !vg_io_exists(path)) return st;
    vg_ckpt_reader *r = NULL;
    if ((st = vg_ckpt_reader_open(path, KIND_RES, &r)) != VG_OK) return st;
    double d[N_RESD];
    uint64_t u[N_RESU];
    vg_sweep_result ex;
    memset(&ex, 0, sizeof ex);
    if ((st = case_check(r, c, path)) == VG_OK &&
        (st = vg_ckpt_get_doubles(r, T_RESD, d, N_RESD)) == VG_OK &&
        (st = vg_ckpt_get_u64s(r, T_RESU, u, N_RESU)) == VG_OK)
        st = extras_get(r, c, &ex);
    vg_ckpt_reader_free(r);
    if (st != VG_OK) {
        free(ex.series);
        return st;
    }
    memset(res, 0, sizeof *res);
    res->rate = ex.rate;
    res->series = ex.series;
    res->n_series = ex.n_series;
    res->status = (vg_status)u[0];
    res->n_particles = (size_t)u[1];
    res->order.n_blocks = (size_t)u[2];
    res->steady = (int)u[3];
    res->samples = u[4];
    size_t k = 0;
    res->delta = d[k++];
    res->lambda_bar = d[k++];
    res->order.f1 = d[k++];
    res->order.f2 = d[k++];
    res->order.f3 = d[k++];
    res->order.f1_abs = d[k++];
    res->order.f1_err = d[k++];
    res->order.f1_block_abs = d[k++];
    res->order.noise_floor = d[k++];
    res->order.noise_harm = d[k++];
    res->order.noise_block = d[k++];
    res->order.noise_poisson = d[k++];
    res->order.snr = d[k++];
    res->order.strip_counts = d[k++];
    res->steady_time = d[k++];
    res->t_end = d[k++];
    res->ke_mean = d[k++];
    res->cpu_seconds = d[k++];
    *found = 1;
    return VG_OK;
}

vg_status sweep_result_save(const char *dir, const vg_sweep_case *c, const vg_sweep_result *res)
{
    char path[4096], ck[4096];
    vg_status st;
    if ((st = vg_io_join(path, sizeof path, dir, "result.vgck")) != VG_OK ||
        (st = vg_io_join(ck, sizeof ck, dir, "case.vgck")) != VG_OK)
        return st;
    const vg_order_result *o = &res->order;
    const double d[N_RESD] = {
        res->delta,     res->lambda_bar,  o->f1,           o->f2,           o->f3,
        o->f1_abs,      o->f1_err,        o->f1_block_abs, o->noise_floor,  o->noise_harm,
        o->noise_block, o->noise_poisson, o->snr,          o->strip_counts, res->steady_time,
        res->t_end,     res->ke_mean,     res->cpu_seconds};
    const uint64_t u[N_RESU] = {(uint64_t)res->status, (uint64_t)res->n_particles,
                                (uint64_t)o->n_blocks, (uint64_t)res->steady, res->samples};
    vg_ckpt_writer *w = NULL;
    if ((st = vg_ckpt_writer_open(path, KIND_RES, &w)) != VG_OK) return st;
    case_add(w, c);
    vg_ckpt_add_doubles(w, T_RESD, d, N_RESD);
    vg_ckpt_add_u64s(w, T_RESU, u, N_RESU);
    extras_add(w, c, res);
    if ((st = vg_ckpt_writer_commit(w)) != VG_OK) return st;
    /* The result is safe; the case's checkpoint is not needed any more. */
    if (remove(ck) != 0 && errno != ENOENT)
        return VG_FAIL(VG_EIO, "removing '%s': %s", ck, strerror(errno));
    return VG_OK;
}

vg_status sweep_case_save(const char *dir, const vg_sweep_case *c, const vg_engine *e,
                          const vg_order *ord, const sweep_blocks *b)
{
    char path[4096];
    vg_status st = vg_io_join(path, sizeof path, dir, "case.vgck");
    if (st != VG_OK) return st;
    size_t nb = b->n_raw;
    double *ts = malloc((nb ? nb : 1) * sizeof *ts), *ke = malloc((nb ? nb : 1) * sizeof *ke);
    if (!ts || !ke) {
        free(ts);
        free(ke);
        return VG_FAIL(VG_ENOMEM, "sweep checkpoint: allocation");
    }
    for (size_t i = 0; i < nb; ++i) {
        ts[i] = vg_order_block_t(ord, i);
        ke[i] = vg_order_block_monitor(ord, i);
    }
    vg_ckpt_writer *w = NULL;
    if ((st = vg_ckpt_writer_open(path, KIND_CASE, &w)) == VG_OK) {
        const uint64_t n3[3] = {nb, b->raw_len, b->per_block};
        case_add(w, c);
        vg_engine_save_to(e, w);
        vg_ckpt_add_u64s(w, T_BLKN, n3, 3);
        vg_ckpt_add_double(w, T_BLKT, b->t);
        vg_ckpt_add_doubles(w, T_BLTS, ts, nb);
        vg_ckpt_add_doubles(w, T_BLKE, ke, nb);
        /* Raw sums of all blocks as one record, block after block. */
        size_t n_all = nb * b->raw_len;
        double *all = malloc((n_all > 0 ? n_all : 1) * sizeof *all);
        if (!all) {
            vg_ckpt_writer_abort(w);
            st = VG_FAIL(VG_ENOMEM, "sweep checkpoint: allocation");
        } else {
            for (size_t i = 0; i < nb; ++i)
                memcpy(all + i * b->raw_len, b->raw[i], b->raw_len * sizeof *all);
            vg_ckpt_add_doubles(w, T_BLKR, all, nb * b->raw_len);
            free(all);
            st = vg_ckpt_writer_commit(w);
        }
    }
    free(ts);
    free(ke);
    return st;
}

vg_status sweep_case_load(const char *dir, const vg_sweep_case *c, vg_engine **e, vg_order *ord,
                          vg_sample *blk, double *cnt, sweep_blocks *b, int *found)
{
    *found = 0;
    char path[4096];
    vg_status st = vg_io_join(path, sizeof path, dir, "case.vgck");
    if (st != VG_OK || !vg_io_exists(path)) return st;
    vg_ckpt_reader *r = NULL;
    if ((st = vg_ckpt_reader_open(path, KIND_CASE, &r)) != VG_OK) return st;
    uint64_t n3[3];
    const void *raw_all = NULL, *ts = NULL, *ke = NULL;
    size_t raw_bytes = 0, ts_bytes = 0, ke_bytes = 0;
    double t = 0;
    if ((st = case_check(r, c, path)) != VG_OK ||
        (st = vg_ckpt_get_u64s(r, T_BLKN, n3, 3)) != VG_OK ||
        (st = vg_ckpt_get_double(r, T_BLKT, &t)) != VG_OK ||
        (st = vg_ckpt_find(r, T_BLTS, &ts, &ts_bytes)) != VG_OK ||
        (st = vg_ckpt_find(r, T_BLKE, &ke, &ke_bytes)) != VG_OK ||
        (st = vg_ckpt_find(r, T_BLKR, &raw_all, &raw_bytes)) != VG_OK) {
        vg_ckpt_reader_free(r);
        return st;
    }
    size_t len = 0;
    (void)vg_sample_raw(blk, &len);
    const uint64_t nb = n3[0];
    if (n3[1] != len || ts_bytes != nb * sizeof(double) || ke_bytes != nb * sizeof(double) ||
        nb > raw_bytes / sizeof(double) || raw_bytes != nb * len * sizeof(double)) {
        vg_ckpt_reader_free(r);
        return VG_FAIL(VG_EFORMAT, "sweep checkpoint '%s': block records do not fit the case",
                       path);
    }
    if ((st = sweep_engine_load(e, r)) != VG_OK) {
        vg_ckpt_reader_free(r);
        return st;
    }
    /* Re-add the blocks to the order accumulator exactly as they were added the first time. */
    b->raw = malloc((nb ? nb : 1) * sizeof *b->raw);
    b->cap_raw = nb ? nb : 1;
    b->n_raw = 0;
    b->raw_len = len;
    b->per_block = n3[2];
    b->t = t;
    if (!b->raw) {
        vg_ckpt_reader_free(r);
        return VG_FAIL(VG_ENOMEM, "sweep checkpoint: allocation");
    }
    const double *all = raw_all, *tsd = ts, *ked = ke;
    for (size_t i = 0; i < nb && st == VG_OK; ++i) {
        double tb, kb;
        memcpy(&tb, tsd + i, sizeof tb);
        memcpy(&kb, ked + i, sizeof kb);
        b->raw[i] = malloc((len ? len : 1) * sizeof **b->raw);
        if (!b->raw[i]) {
            st = VG_FAIL(VG_ENOMEM, "sweep checkpoint: allocation");
            break;
        }
        memcpy(b->raw[i], all + i * len, len * sizeof **b->raw);
        b->n_raw++;
        if ((st = vg_sample_restore(blk, b->raw[i], len, n3[2])) == VG_OK) {
            vg_sample_counts(blk, cnt);
            st = vg_order_add_block(ord, tb, cnt, kb);
        }
    }
    vg_ckpt_reader_free(r);
    if (st == VG_OK) *found = 1;
    return st;
}
