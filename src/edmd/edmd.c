/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Event-driven MD of inelastic hard disks: lazy positions, cell lists, one calendar entry per
 * particle. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "../rng/rng_inline.h"
#include "edmd_impl.h"
#include "vibrogas/refstate.h"
#include "vibrogas/rng.h"

#define NONE UINT32_MAX

vg_edmd_config vg_edmd_config_default(void)
{
    vg_edmd_config c;
    memset(&c, 0, sizeof c);
    c.n_particles = 0;
    c.nu = 0.01;
    c.lx = 100.0;
    c.ly = 640.0;
    c.alpha = 0.925;
    c.wall = vg_wall_config_default();
    c.t_init = 1.0;
    c.tc = 0.0;
    c.cell_size = 0.0;
    c.collapse_dt = 1e-9;
    c.collapse_count = 1000;
    c.sync_events = 0;
    c.debug = 0;
    c.reorder = -1;
    c.seed = 0;
    return c;
}

/* --- cells ----------------------------------------------------------------------------------- */

static void cell_insert(vg_edmd *s, uint32_t i, uint32_t c)
{
    edmd_particle *p = &s->p[i];
    uint32_t h = s->head[c];
    p->cell = c;
    p->prev = NONE;
    p->next = h;
    if (h != NONE) s->p[h].prev = i;
    s->head[c] = i;
}

static void cell_remove(vg_edmd *s, uint32_t i)
{
    edmd_particle *p = &s->p[i];
    if (p->prev != NONE)
        s->p[p->prev].next = p->next;
    else
        s->head[p->cell] = p->next;
    if (p->next != NONE) s->p[p->next].prev = p->prev;
}

static uint32_t cell_coord(double x, double w, uint32_t nc)
{
    double c = floor(x / w);
    if (!(c > 0)) return 0;
    if (c >= nc) return nc - 1;
    return (uint32_t)c;
}

/* --- prediction ------------------------------------------------------------------------------ */

/* Brings particle i to the current time (no velocity change). */
static inline void advance(vg_edmd *s, edmd_particle *p)
{
    double dt = s->now - p->t;
    p->x += p->vx * dt;
    p->y += p->vy * dt;
    p->t = s->now;
}

/* Earliest wall contact or cell crossing of p (already at the current time). */
static void predict_own(vg_edmd *s, uint32_t i)
{
    edmd_particle *p = &s->p[i];
    edmd_cold *pc = &s->c[i];
    uint32_t cx, cy;
    cell_xy(s, p->cell, &cx, &cy);
    double tx = INFINITY, ty = INFINITY;
    uint8_t ex = EV_NONE, ey = EV_NONE;
    if (p->vx > 0) {
        if (s->periodic || cx + 1 < s->ncx) {
            tx = ((cx + 1) * s->cwx - p->x) / p->vx;
            ex = EV_CROSS_XP;
        } else {
            tx = (s->hi_x - p->x) / p->vx;
            ex = EV_WALL_XL;
        }
    } else if (p->vx < 0) {
        if (s->periodic || cx > 0) {
            tx = (cx * s->cwx - p->x) / p->vx;
            ex = EV_CROSS_XM;
        } else {
            tx = (s->lo_x - p->x) / p->vx;
            ex = EV_WALL_X0;
        }
    }
    if (p->vy > 0) {
        if (s->periodic || cy + 1 < s->ncy) {
            ty = ((cy + 1) * s->cwy - p->y) / p->vy;
            ey = EV_CROSS_YP;
        } else {
            ty = (s->hi_y - p->y) / p->vy;
            ey = EV_WALL_YL;
        }
    } else if (p->vy < 0) {
        if (s->periodic || cy > 0) {
            ty = (cy * s->cwy - p->y) / p->vy;
            ey = EV_CROSS_YM;
        } else {
            ty = (s->lo_y - p->y) / p->vy;
            ey = EV_WALL_Y0;
        }
    }
    if (!(tx > 0)) tx = 0; /* round-off: already on the boundary */
    if (!(ty > 0)) ty = 0;
    if (ex == EV_NONE) tx = INFINITY;
    if (ey == EV_NONE) ty = INFINITY;
    if (tx <= ty) {
        pc->t_own = s->now + tx;
        p->own_type = ex;
    } else {
        pc->t_own = s->now + ty;
        p->own_type = ey;
    }
}

/*
 * Contact time now + dt of a pair at separation (rx, ry) and relative velocity (vx, vy) at the
 * current time; INFINITY if they do not meet. Uses dt = c / (-b + sqrt(D)), free of cancellation
 * (docs/md.md).
 *
 * Written without early exits: in a dilute gas the receding (b >= 0) and missing (D < 0)
 * outcomes are about equally likely, and the branches on them were mispredicted about half
 * the time (+12 % collisions/s at nu = 0.01 with the cell_xy change, docs/benchmarks.md).
 * The times are those of the branching form: receding or missing pairs never meet, and
 * touching or overlapping (c <= 0) approaching pairs collide now (round-off).
 */
static inline double contact_time(double rx, double ry, double vx, double vy, double now)
{
    double b = rx * vx + ry * vy;
    double c = rx * rx + ry * ry - 1.0;
    double v2 = vx * vx + vy * vy;
    double d = b * b - v2 * c;
    double dt = c / (sqrt(d > 0 ? d : 0.0) - b);
    dt = c > 0 ? dt : 0.0;
    int meet = (b < 0) & ((c <= 0) | (d >= 0));
    return meet ? now + dt : INFINITY;
}

/* Contact time of p with q (image shifted by (sx, sy)), both brought to the current time. */
static inline double pair_time(const vg_edmd *s, const edmd_particle *p, const edmd_particle *q,
                               double sx, double sy)
{
    double dtq = s->now - q->t;
    double rx = p->x - (q->x + q->vx * dtq + sx);
    double ry = p->y - (q->y + q->vy * dtq + sy);
    return contact_time(rx, ry, p->vx - q->vx, p->vy - q->vy, s->now);
}

/* The cells (cx + dx, cy + dy) of i's cell (cx, cy), dx in [dx0, dx1], dy in [dy0, dy1] (at most
 * 3 x 3), row by row, that exist (walled boxes) or their periodic images: each one's first disk
 * in hd and the image shift in (shx, shy). Returns their number. At N >= VG_EDMD_BIG_N it starts
 * fetching those disks (+3.5 % collisions/s at N = 1e6, nu = 0.1; 3 % slower at N = 1e4). */
static inline __attribute__((always_inline)) int block_cells(const vg_edmd *s, uint32_t i, int dx0,
                                                             int dx1, int dy0, int dy1,
                                                             uint32_t hd[9], double shx[9],
                                                             double shy[9])
{
    uint32_t ucx, ucy;
    cell_xy(s, s->p[i].cell, &ucx, &ucy);
    int cx = (int)ucx, cy = (int)ucy;
    int ncx = (int)s->ncx, ncy = (int)s->ncy;
    int nb = 0;
    for (int dy = dy0; dy <= dy1; ++dy) {
        int jy = cy + dy;
        double sy = 0;
        if (jy < 0) {
            if (!s->periodic) continue;
            jy += ncy;
            sy = -s->ly;
        } else if (jy >= ncy) {
            if (!s->periodic) continue;
            jy -= ncy;
            sy = s->ly;
        }
        for (int dx = dx0; dx <= dx1; ++dx) {
            int jx = cx + dx;
            double sx = 0;
            if (jx < 0) {
                if (!s->periodic) continue;
                jx += ncx;
                sx = -s->lx;
            } else if (jx >= ncx) {
                if (!s->periodic) continue;
                jx -= ncx;
                sx = s->lx;
            }
            hd[nb] = s->head[(uint32_t)jy * s->ncx + (uint32_t)jx];
            shx[nb] = sx;
            shy[nb] = sy;
            nb++;
        }
    }
    if (s->big) /* the lists' first disks, together: at large N each is a cache miss */
        for (int m = 0; m < nb; ++m)
            __builtin_prefetch(&s->p[hd[m] != NONE ? hd[m] : i]);
    return nb;
}

/* Keeps (t, j) as i's candidate if it differs from the kept one. */
static inline void keep_candidate(vg_edmd *s, uint32_t i, double best, uint32_t bj)
{
    edmd_cold *pc = &s->c[i];
    if (bj != pc->cand || best != pc->t_cand) {
        pc->t_cand = best;
        pc->cand = bj;
        if (bj != NONE) pc->cand_count = s->p[bj].count;
    }
}

/* Scans the cells (cx + dx, cy + dy) for dx in [dx0, dx1], dy in [dy0, dy1] for candidates of i,
 * pair by pair: for the row of three cells after a crossing, which holds about three disks in
 * a dilute gas, too few for the buffered scan below to pay (docs/benchmarks.md). */
static void scan_row(vg_edmd *s, uint32_t i, int dx0, int dx1, int dy0, int dy1)
{
    const edmd_particle *p = &s->p[i];
    double best = s->c[i].t_cand;
    uint32_t bj = s->c[i].cand;
    uint32_t hd[9];
    double shx[9], shy[9];
    int nb = block_cells(s, i, dx0, dx1, dy0, dy1, hd, shx, shy);
    for (int m = 0; m < nb; ++m)
        for (uint32_t j = hd[m]; j != NONE; j = s->p[j].next) {
            if (j == i) continue;
            double t = pair_time(s, p, &s->p[j], shx[m], shy[m]);
            if (t < best) {
                best = t;
                bj = j;
            }
        }
    keep_candidate(s, i, best, bj);
}

/*
 * The buffer of a full re-prediction: the partners' positions at the current time (image
 * shifts included), velocities and labels. Gathering them first and computing their times in
 * one counted loop lets the square roots and divisions of successive pairs overlap, where the
 * cell lists' unpredictable lengths (about one disk per cell) interrupted a pair-by-pair scan
 * (docs/md.md "Pair scans", docs/benchmarks.md).
 */
#define SCAN_CHUNK 64
typedef struct scan_buf {
    double qx[SCAN_CHUNK], qy[SCAN_CHUNK], qvx[SCAN_CHUNK], qvy[SCAN_CHUNK];
    uint32_t id[SCAN_CHUNK];
    uint32_t n;
} scan_buf;

/* Contact times t[0..n) of the buffered partners, one pair at a time. */
static void pair_times_scalar(const edmd_particle *p, double now, const scan_buf *b, uint32_t n,
                              double *t)
{
    for (uint32_t k = 0; k < n; ++k)
        t[k] = contact_time(p->x - b->qx[k], p->y - b->qy[k], p->vx - b->qvx[k], p->vy - b->qvy[k],
                            now);
}

#if defined(__SSE2__)
#define VG_EDMD_SSE2 1
/* The same times two pairs per instruction (SSE2, baseline on x86-64). Every operation is the
 * scalar one, lane by lane, and IEEE rounds each alike, so the times are the same bit for bit
 * (no fused multiply-adds: -ffp-contract=off). Reads the buffer up to n rounded up to 2
 * (scan_flush pads it). */
static inline void pair_times_sse2(const edmd_particle *p, double now, const scan_buf *b,
                                   uint32_t n, double *t)
{
    const __m128d vpx = _mm_set1_pd(p->x), vpy = _mm_set1_pd(p->y), vpvx = _mm_set1_pd(p->vx),
                  vpvy = _mm_set1_pd(p->vy), vnow = _mm_set1_pd(now), one = _mm_set1_pd(1.0),
                  zero = _mm_setzero_pd(), inf = _mm_set1_pd(INFINITY);
    for (uint32_t k = 0; k < n; k += 2) {
        __m128d rx = _mm_sub_pd(vpx, _mm_loadu_pd(b->qx + k));
        __m128d ry = _mm_sub_pd(vpy, _mm_loadu_pd(b->qy + k));
        __m128d vx = _mm_sub_pd(vpvx, _mm_loadu_pd(b->qvx + k));
        __m128d vy = _mm_sub_pd(vpvy, _mm_loadu_pd(b->qvy + k));
        __m128d bb = _mm_add_pd(_mm_mul_pd(rx, vx), _mm_mul_pd(ry, vy));
        __m128d c = _mm_sub_pd(_mm_add_pd(_mm_mul_pd(rx, rx), _mm_mul_pd(ry, ry)), one);
        __m128d v2 = _mm_add_pd(_mm_mul_pd(vx, vx), _mm_mul_pd(vy, vy));
        __m128d d = _mm_sub_pd(_mm_mul_pd(bb, bb), _mm_mul_pd(v2, c));
        /* max(d, 0) gives +0 for d = -0 or NaN, as d > 0 ? d : 0 does */
        __m128d dt = _mm_div_pd(c, _mm_sub_pd(_mm_sqrt_pd(_mm_max_pd(d, zero)), bb));
        dt = _mm_and_pd(_mm_cmpgt_pd(c, zero), dt); /* c > 0 ? dt : +0 */
        __m128d meet = _mm_and_pd(_mm_cmplt_pd(bb, zero),
                                  _mm_or_pd(_mm_cmple_pd(c, zero), _mm_cmpge_pd(d, zero)));
        __m128d tt = _mm_add_pd(vnow, dt);
        _mm_storeu_pd(t + k, _mm_or_pd(_mm_and_pd(meet, tt), _mm_andnot_pd(meet, inf)));
    }
}
#endif

/* Picks the earliest contact of the buffered partners into (*best, *bj): the first strict
 * minimum in scan order, as a pair-by-pair scan would. Empties the buffer. */
static inline __attribute__((always_inline)) void
scan_flush(const vg_edmd *s, const edmd_particle *p, scan_buf *b, double *best, uint32_t *bj)
{
    double t[SCAN_CHUNK];
    const uint32_t n = b->n;
#ifdef VG_EDMD_SSE2
    if (s->simd) {
        if (n & 1u) b->qx[n] = b->qy[n] = b->qvx[n] = b->qvy[n] = 0.0;
        pair_times_sse2(p, s->now, b, n, t);
    } else
#endif
        pair_times_scalar(p, s->now, b, n, t);
    double bt = *best;
    uint32_t bi = *bj;
    for (uint32_t k = 0; k < n; ++k) {
        int better = t[k] < bt;
        bt = better ? t[k] : bt;
        bi = better ? b->id[k] : bi;
    }
    *best = bt;
    *bj = bi;
    b->n = 0;
}

/* Scans i's 3 x 3 block of cells for candidates (a full re-prediction): gathers the partners,
 * then computes their times in counted loops (scan_flush). */
static void scan_block(vg_edmd *s, uint32_t i)
{
    const edmd_particle *p = &s->p[i];
    double best = s->c[i].t_cand;
    uint32_t bj = s->c[i].cand;
    const double now = s->now;
    uint32_t hd[9];
    double shx[9], shy[9];
    int nb = block_cells(s, i, -1, 1, -1, 1, hd, shx, shy);
    scan_buf b;
    b.n = 0;
    for (int m = 0; m < nb; ++m)
        for (uint32_t j = hd[m]; j != NONE; j = s->p[j].next) {
            if (j == i) continue;
            const edmd_particle *q = &s->p[j];
            double dtq = now - q->t;
            uint32_t k = b.n++;
            b.qx[k] = q->x + q->vx * dtq + shx[m];
            b.qy[k] = q->y + q->vy * dtq + shy[m];
            b.qvx[k] = q->vx;
            b.qvy[k] = q->vy;
            b.id[k] = j;
            if (b.n == SCAN_CHUNK) scan_flush(s, p, &b, &best, &bj);
        }
    if (b.n) scan_flush(s, p, &b, &best, &bj);
    keep_candidate(s, i, best, bj);
}

static inline void schedule(vg_edmd *s, uint32_t i)
{
    const edmd_cold *pc = &s->c[i];
    vg_cal_set(&s->cal, i, pc->t_cand < pc->t_own ? pc->t_cand : pc->t_own);
}

/* Full re-prediction of i (at the current time): all neighbour cells and its own event. */
static void predict_all(vg_edmd *s, uint32_t i)
{
    edmd_cold *pc = &s->c[i];
    pc->t_cand = INFINITY;
    pc->cand = NONE;
    scan_block(s, i);
    predict_own(s, i);
    schedule(s, i);
}

/* --- events ---------------------------------------------------------------------------------- */

static vg_status collide(vg_edmd *s, uint32_t i, uint32_t j)
{
    edmd_particle *p = &s->p[i], *q = &s->p[j];
    advance(s, p);
    advance(s, q);
    double rx = p->x - q->x, ry = p->y - q->y;
    if (s->periodic) {
        if (rx > 0.5 * s->lx)
            rx -= s->lx;
        else if (rx < -0.5 * s->lx)
            rx += s->lx;
        if (ry > 0.5 * s->ly)
            ry -= s->ly;
        else if (ry < -0.5 * s->ly)
            ry += s->ly;
    }
    double r = sqrt(rx * rx + ry * ry);
    if (s->cfg.debug && fabs(r - 1.0) > 1e-8)
        return VG_FAIL(VG_EPHYS, "collision of %u and %u at distance %.12g sigma (t = %g)",
                       (unsigned)i, (unsigned)j, r, s->t_base + s->now);
    double nx = rx / r, ny = ry / r;
    double gn = (p->vx - q->vx) * nx + (p->vy - q->vy) * ny;
    if (gn < 0) {
        double alpha = s->cfg.alpha;
        edmd_cold *pc = &s->c[i], *qc = &s->c[j];
        if (s->cfg.tc > 0 && (s->now - pc->t_last < s->cfg.tc || s->now - qc->t_last < s->cfg.tc)) {
            alpha = 1.0;
            s->st.tc_collisions++;
        }
        double dv = 0.5 * (1.0 + alpha) * gn;
        p->vx -= dv * nx;
        p->vy -= dv * ny;
        q->vx += dv * nx;
        q->vy += dv * ny;
        s->st.dissipated += 0.25 * (1.0 - alpha * alpha) * gn * gn;
        s->st.virial -= dv * r;
        s->st.collisions++;
        p->count++;
        q->count++;
        /* Collapse watch (docs/md.md): collisions piling up in vanishing time. */
        edmd_particle *pp[2] = {p, q};
        edmd_cold *cc[2] = {pc, qc};
        for (int k = 0; k < 2; ++k) {
            if (s->now - cc[k]->t_last < s->cfg.collapse_dt) {
                if (++pp[k]->rapid >= s->cfg.collapse_count && s->cfg.collapse_count > 0)
                    return VG_FAIL(
                        VG_EPHYS,
                        "inelastic collapse at t = %.10g: %u collisions of one disk within "
                        "%g of each other (try the TC model, --tc)",
                        s->t_base + s->now, (unsigned)pp[k]->rapid, s->cfg.collapse_dt);
            } else {
                pp[k]->rapid = 0;
            }
            cc[k]->t_last = s->now;
        }
    }
    predict_all(s, i);
    predict_all(s, j);
    return VG_OK;
}

static void cross(vg_edmd *s, uint32_t i)
{
    edmd_particle *p = &s->p[i];
    advance(s, p);
    uint32_t cx, cy;
    cell_xy(s, p->cell, &cx, &cy);
    int type = p->own_type;
    cell_remove(s, i);
    switch (type) {
    case EV_CROSS_XP:
        if (++cx == s->ncx) {
            cx = 0;
            p->x -= s->lx;
        }
        break;
    case EV_CROSS_XM:
        if (cx-- == 0) {
            cx = s->ncx - 1;
            p->x += s->lx;
        }
        break;
    case EV_CROSS_YP:
        if (++cy == s->ncy) {
            cy = 0;
            p->y -= s->ly;
        }
        break;
    default: /* EV_CROSS_YM */
        if (cy-- == 0) {
            cy = s->ncy - 1;
            p->y += s->ly;
        }
        break;
    }
    cell_insert(s, i, cy * s->ncx + cx);
    predict_own(s, i);
    /* Only the newly adjacent row or column of cells can hold new partners; the kept
     * candidate stays correct (a stale one is redone when it comes up). */
    switch (type) {
    case EV_CROSS_XP:
        scan_row(s, i, 1, 1, -1, 1);
        break;
    case EV_CROSS_XM:
        scan_row(s, i, -1, -1, -1, 1);
        break;
    case EV_CROSS_YP:
        scan_row(s, i, -1, 1, 1, 1);
        break;
    default:
        scan_row(s, i, -1, 1, -1, -1);
        break;
    }
    schedule(s, i);
    s->st.crossings++;
}

static void wall(vg_edmd *s, uint32_t i)
{
    edmd_particle *p = &s->p[i];
    advance(s, p);
    switch (p->own_type) {
    case EV_WALL_X0:
        p->x = s->lo_x;
        vg_wall_drive(&s->cfg.wall, 1.0, &p->vx, &p->vy, &s->rng_wall, &s->st.drive);
        break;
    case EV_WALL_XL:
        p->x = s->hi_x;
        s->st.impulse_xl += 2.0 * p->vx;
        p->vx = -p->vx;
        s->st.wall_hits++;
        break;
    case EV_WALL_Y0:
        p->y = s->lo_y;
        p->vy = -p->vy;
        s->st.wall_hits++;
        break;
    default: /* EV_WALL_YL */
        p->y = s->hi_y;
        p->vy = -p->vy;
        s->st.wall_hits++;
        break;
    }
    p->count++;
    predict_all(s, i);
}

/* Rebuilds the calendar from the particles' keys, with the bucket width fitted to the spread. */
static void rebuild_calendar(vg_edmd *s)
{
    double sum = 0;
    size_t k = 0;
    for (uint32_t i = 0; i < s->n; ++i) {
        const edmd_cold *pc = &s->c[i];
        double key = pc->t_cand < pc->t_own ? pc->t_cand : pc->t_own;
        if (isfinite(key)) {
            sum += key - s->now;
            ++k;
        }
    }
    double mean = k ? sum / (double)k : 1.0;
    /* The buckets span about three mean look-ahead times, so few keys overflow. */
    double w = 3.0 * mean / s->cal.nb;
    if (!(w > 0)) w = 1.0;
    vg_cal_reset(&s->cal, s->now, w);
    for (uint32_t i = 0; i < s->n; ++i)
        schedule(s, i);
}

/*
 * Renumbers the particles in cell order (row-major cells, list order inside a cell), so that
 * neighbours sit close in memory: at N ~ 1e6 this removes most cache misses of the pair scans.
 * Partner indices, cell lists and the calendar (rebuilt by the caller) follow the new labels.
 */
static vg_status reorder(vg_edmd *s)
{
    uint32_t n = s->n;
    uint32_t *old_of = malloc((size_t)n * sizeof *old_of);
    uint32_t *new_of = malloc((size_t)n * sizeof *new_of);
    if (!old_of || !new_of) {
        free(old_of);
        free(new_of);
        return VG_FAIL(VG_ENOMEM, "reordering %u disks", (unsigned)n);
    }
    uint32_t k = 0;
    size_t nc = (size_t)s->ncx * s->ncy;
    for (size_t c = 0; c < nc; ++c)
        for (uint32_t i = s->head[c]; i != NONE; i = s->p[i].next) {
            old_of[k] = i;
            new_of[i] = k++;
        }
    /* Permute in place by following cycles (no second copy of the particle array). */
    for (uint32_t i = 0; i < n; ++i) {
        if (old_of[i] == i || old_of[i] == NONE) continue;
        edmd_particle tmp = s->p[i];
        edmd_cold tmpc = s->c[i];
        uint32_t j = i;
        for (;;) {
            uint32_t from = old_of[j];
            old_of[j] = NONE;
            if (from == i) {
                s->p[j] = tmp;
                s->c[j] = tmpc;
                break;
            }
            s->p[j] = s->p[from];
            s->c[j] = s->c[from];
            j = from;
        }
    }
    for (uint32_t i = 0; i < n; ++i) {
        edmd_particle *p = &s->p[i];
        if (s->c[i].cand != NONE) s->c[i].cand = new_of[s->c[i].cand];
        if (p->next != NONE) p->next = new_of[p->next];
        if (p->prev != NONE) p->prev = new_of[p->prev];
    }
    for (size_t c = 0; c < nc; ++c)
        if (s->head[c] != NONE) s->head[c] = new_of[s->head[c]];
    free(old_of);
    free(new_of);
    return VG_OK;
}

/* Brings every particle to the current time and moves the clock origin there. */
static vg_status sync_all(vg_edmd *s)
{
    double t0 = s->now;
    for (uint32_t i = 0; i < s->n; ++i) {
        edmd_particle *p = &s->p[i];
        advance(s, p);
        p->t = 0;
        s->c[i].t_cand -= t0;
        s->c[i].t_own -= t0;
        s->c[i].t_last -= t0;
    }
    s->t_base += t0;
    s->now = 0;
    s->view -= t0;
    if (s->reorder) {
        vg_status rc = reorder(s);
        if (rc) return rc;
    }
    rebuild_calendar(s);
    if (s->cfg.debug) {
        double dmin;
        vg_status rc = vg_edmd_check_overlaps(s, 1e-9, &dmin);
        if (rc) return rc;
    }
    return VG_OK;
}

vg_status vg_edmd_step(vg_edmd *s)
{
    if (s->failed) return VG_FAIL(s->failed, "simulation stopped after an earlier error");
    double t;
    uint32_t i = vg_cal_top(&s->cal, &t);
    if (i == CAL_NONE || !isfinite(t))
        return VG_FAIL(VG_ESTATE, "no event left to process (all disks at rest)");
    if (t > s->now) s->now = t;
    if (s->now > s->view) s->view = s->now;
    s->st.events++;
    /* The next event is most often the heap's second or third entry: start fetching their
     * records now, so that at large N their cache misses overlap this event's work (+16 %
     * collisions/s at N = 1e6, docs/benchmarks.md). */
    for (uint32_t k = 2; k <= 3 && k <= s->cal.n_heap; ++k) {
        uint32_t id = s->cal.heap[k].id;
        __builtin_prefetch(&s->p[id]);
        __builtin_prefetch(&s->c[id]);
        __builtin_prefetch(&s->cal.e[id]);
    }
    edmd_particle *p = &s->p[i];
    edmd_cold *pc = &s->c[i];
    vg_status rc = VG_OK;
    if (pc->t_cand <= pc->t_own) {
        uint32_t j = pc->cand;
        if (s->p[j].count != pc->cand_count) {
            /* The partner changed course since the prediction: redo i's collisions. */
            advance(s, p);
            pc->t_cand = INFINITY;
            pc->cand = NONE;
            scan_block(s, i);
            schedule(s, i);
            s->st.stale++;
        } else {
            rc = collide(s, i, j);
        }
    } else if (p->own_type <= EV_CROSS_YP) {
        cross(s, i);
    } else {
        wall(s, i);
    }
    if (rc == VG_OK && s->st.events >= s->next_sync) {
        s->next_sync = s->st.events + s->cfg.sync_events;
        rc = sync_all(s);
    }
    if (rc) s->failed = rc;
    return rc;
}

vg_status vg_edmd_run_until(vg_edmd *s, double t_abs)
{
    for (;;) {
        double t;
        uint32_t i = vg_cal_top(&s->cal, &t);
        if (i == CAL_NONE || s->t_base + t > t_abs) break;
        vg_status rc = vg_edmd_step(s);
        if (rc) return rc;
    }
    double tl = t_abs - s->t_base;
    if (tl > s->view) s->view = tl; /* the dynamics clock stays at the last event */
    return VG_OK;
}

/* --- set-up ---------------------------------------------------------------------------------- */

static vg_status check_config(const vg_edmd_config *c)
{
    if (!(c->alpha > 0.0 && c->alpha <= 1.0))
        return VG_FAIL(VG_EINVAL, "alpha = %g, need 0 < alpha <= 1", c->alpha);
    vg_status rc = vg_wall_config_check(&c->wall);
    if (rc) return rc;
    int periodic = c->wall.kind == VG_WALL_PERIODIC;
    double lmin = periodic ? 3.0 : 1.0;
    /* The upper bound keeps lattice and cell counts far inside integer range (a box of 1e9
     * sigma holds more disks than any machine can store at a useful density). */
    if (!(c->lx > lmin && c->lx <= 1e9) || !(c->ly > lmin && c->ly <= 1e9))
        return VG_FAIL(VG_EINVAL, "box %g x %g sigma, need both in (%g, 1e9] sigma%s", c->lx, c->ly,
                       lmin, periodic ? " in a periodic box" : "");
    if (c->n_particles == 0 && !(c->nu > 0 && c->nu < 0.7))
        return VG_FAIL(VG_EINVAL, "area fraction nu = %g, need 0 < nu < 0.7", c->nu);
    if (!(c->t_init > 0 && isfinite(c->t_init)))
        return VG_FAIL(VG_EINVAL, "initial temperature %g, need > 0", c->t_init);
    if (!(c->tc >= 0 && isfinite(c->tc)))
        return VG_FAIL(VG_EINVAL, "TC contact time %g, need >= 0", c->tc);
    if (!(c->cell_size == 0 || (c->cell_size >= 1.0 && isfinite(c->cell_size))))
        return VG_FAIL(VG_EINVAL, "cell size %g sigma, need 0 (automatic) or >= 1", c->cell_size);
    if (!(c->collapse_dt >= 0 && isfinite(c->collapse_dt)))
        return VG_FAIL(VG_EINVAL, "collapse_dt = %g, need >= 0", c->collapse_dt);
    if (c->init != VG_EDMD_INIT_LATTICE && c->init != VG_EDMD_INIT_REFSTATE)
        return VG_FAIL(VG_EINVAL, "init = %d, need lattice (0) or refstate (1)", (int)c->init);
    if (c->init == VG_EDMD_INIT_REFSTATE && (periodic || !(c->alpha < 1.0)))
        return VG_FAIL(VG_EINVAL, "the reference-state start needs a sawtooth or thermal wall "
                                  "and alpha < 1");
    return VG_OK;
}

/*
 * The NS reference state (VG_EDMD_INIT_REFSTATE): xi = u xi*, the centre at the fraction
 * x(xi)/L_x of [1/2, L_x - 1/2], y uniform, drawn again while it overlaps a disk placed before
 * (a grid of cells of side >= sigma finds the neighbours); velocities Gaussian at T_R(xi).
 */
static vg_status place_refstate(vg_edmd *s, vg_rng *rng)
{
    const vg_edmd_config *c = &s->cfg;
    vg_phys_params pp;
    memset(&pp, 0, sizeof pp);
    pp.alpha = c->alpha;
    pp.n_part = (double)s->n;
    pp.sigma = 1.0;
    pp.m = 1.0;
    pp.lx = c->lx;
    pp.ly = c->ly;
    pp.v_b = c->wall.v_b;
    pp.t_wall = c->wall.t_wall;
    pp.wall = c->wall.kind;
    pp.sonine = VG_SONINE_FULL;
    vg_refstate ref;
    vg_status rc = vg_refstate_new(&pp, &ref);
    if (rc != VG_OK) return rc;
    const double wx = c->lx - 1.0, wy = c->ly - 1.0;
    const uint32_t gx = (uint32_t)fmax(1.0, floor(wx)), gy = (uint32_t)fmax(1.0, floor(wy));
    const double cx = wx / gx, cy = wy / gy;
    if ((double)gx * gy > 4.0 * s->n + 1e6)
        return VG_FAIL(VG_EINVAL, "reference-state start: box too large for its placement grid");
    uint32_t *head = malloc((size_t)gx * gy * sizeof *head), *next = malloc(s->n * sizeof *next);
    if (!head || !next) {
        free(head);
        free(next);
        return VG_FAIL(VG_ENOMEM, "placement of %u disks", (unsigned)s->n);
    }
    for (size_t k = 0; k < (size_t)gx * gy; ++k)
        head[k] = NONE;
    rc = VG_OK;
    for (uint32_t i = 0; i < s->n && rc == VG_OK; ++i) {
        edmd_particle *p = &s->p[i];
        int placed = 0;
        double xi = 0.0;
        for (int tries = 0; tries < 10000 && !placed; ++tries) {
            xi = ref.xi_star * vg_rng_uniform_i(rng);
            p->x = 0.5 + wx * vg_ref_x_over_lx(ref.xi_star, xi);
            p->y = 0.5 + wy * vg_rng_uniform_i(rng);
            const int ix = (int)fmin(gx - 1, floor((p->x - 0.5) / cx));
            const int iy = (int)fmin(gy - 1, floor((p->y - 0.5) / cy));
            placed = 1;
            for (int dy = -1; dy <= 1 && placed; ++dy)
                for (int dx = -1; dx <= 1 && placed; ++dx) {
                    const int jx = ix + dx, jy = iy + dy;
                    if (jx < 0 || jy < 0 || jx >= (int)gx || jy >= (int)gy) continue;
                    for (uint32_t j = head[(size_t)jy * gx + jx]; j != NONE; j = next[j]) {
                        const double ddx = s->p[j].x - p->x, ddy = s->p[j].y - p->y;
                        if (ddx * ddx + ddy * ddy < 1.0) {
                            placed = 0;
                            break;
                        }
                    }
                }
            if (placed) {
                const size_t k = (size_t)iy * gx + ix;
                next[i] = head[k];
                head[k] = i;
            }
        }
        if (!placed) {
            rc = VG_FAIL(VG_EINVAL,
                         "reference-state start: no room for disk %u of %u (too dense near "
                         "x = L_x)",
                         (unsigned)i, (unsigned)s->n);
            break;
        }
        const double sd = sqrt(vg_refstate_T(&ref, xi));
        p->vx = sd * vg_rng_normal_i(rng);
        p->vy = sd * vg_rng_normal_i(rng);
    }
    free(head);
    free(next);
    return rc;
}

/* Places disks on a square lattice, random occupation and jitter: no overlaps by construction. */
static vg_status place_disks(vg_edmd *s, vg_rng *rng)
{
    double wx = s->periodic ? s->lx : s->lx - 1.0, wy = s->periodic ? s->ly : s->ly - 1.0;
    double x0 = s->periodic ? 0.0 : 0.5, y0 = s->periodic ? 0.0 : 0.5;
    /* Sites at x0 + (k + 1/2) a with spacing a >= 1 and jitter below (a - 1)/2 each way: any two
     * centres are >= 1 apart (also across a periodic edge) and inside the allowed range. */
    uint64_t nx = (uint64_t)floor(wx), ny = (uint64_t)floor(wy);
    uint64_t mx = (uint64_t)ceil(sqrt((double)s->n * wx / wy));
    if (mx < 1) mx = 1;
    if (mx > nx) mx = nx;
    uint64_t my = mx ? (s->n + mx - 1) / mx : 0;
    if (my > ny) {
        my = ny;
        mx = my ? (s->n + my - 1) / my : 0;
    }
    if (mx == 0 || my == 0 || mx > nx || mx * my < s->n)
        return VG_FAIL(VG_EINVAL, "%u disks do not fit on a lattice in a %g x %g box",
                       (unsigned)s->n, s->lx, s->ly);
    double ax = wx / (double)mx, ay = wy / (double)my;
    uint64_t n_sites = mx * my;
    uint32_t *site = malloc(n_sites * sizeof *site);
    if (!site) return VG_FAIL(VG_ENOMEM, "placement of %u disks", (unsigned)s->n);
    for (uint64_t k = 0; k < n_sites; ++k)
        site[k] = (uint32_t)k;
    double jx = 0.999 * (ax - 1.0), jy = 0.999 * (ay - 1.0);
    for (uint32_t i = 0; i < s->n; ++i) {
        uint32_t k = i + vg_rng_below_i(rng, (uint32_t)(n_sites - i));
        uint32_t tmp = site[i];
        site[i] = site[k];
        site[k] = tmp;
        uint32_t sx = site[i] % (uint32_t)mx, sy = site[i] / (uint32_t)mx;
        edmd_particle *p = &s->p[i];
        p->x = x0 + (sx + 0.5) * ax + (vg_rng_uniform_i(rng) - 0.5) * jx;
        p->y = y0 + (sy + 0.5) * ay + (vg_rng_uniform_i(rng) - 0.5) * jy;
    }
    free(site);
    return VG_OK;
}

static void draw_velocities(vg_edmd *s, vg_rng *rng)
{
    double sd = sqrt(s->cfg.t_init);
    double mx = 0, my = 0;
    for (uint32_t i = 0; i < s->n; ++i) {
        s->p[i].vx = sd * vg_rng_normal_i(rng);
        s->p[i].vy = sd * vg_rng_normal_i(rng);
        mx += s->p[i].vx;
        my += s->p[i].vy;
    }
    if (s->periodic && s->n > 1) {
        /* Zero total momentum, then exactly E = (N - 1) T_init (2(N-1) degrees of freedom). */
        mx /= s->n;
        my /= s->n;
        double e = 0;
        for (uint32_t i = 0; i < s->n; ++i) {
            s->p[i].vx -= mx;
            s->p[i].vy -= my;
            e += 0.5 * (s->p[i].vx * s->p[i].vx + s->p[i].vy * s->p[i].vy);
        }
        double f = sqrt((s->n - 1) * s->cfg.t_init / e);
        for (uint32_t i = 0; i < s->n; ++i) {
            s->p[i].vx *= f;
            s->p[i].vy *= f;
        }
    }
}

static void predict_everything(vg_edmd *s)
{
    for (uint32_t i = 0; i < s->n; ++i) {
        s->c[i].t_cand = INFINITY;
        s->c[i].cand = NONE;
        s->p[i].count++;
    }
    for (uint32_t i = 0; i < s->n; ++i) {
        edmd_particle *p = &s->p[i];
        advance(s, p);
        scan_block(s, i);
        predict_own(s, i);
    }
    rebuild_calendar(s);
}

vg_status vg_edmd_new(const vg_edmd_config *cfg, vg_edmd **out)
{
    *out = NULL;
    vg_status rc = check_config(cfg);
    if (rc) return rc;
    vg_edmd_config c = *cfg;
    if (c.n_particles == 0) c.n_particles = (size_t)llround(4.0 * c.nu * c.lx * c.ly / VG_PI);
    if (c.n_particles < 1 || c.n_particles > UINT32_MAX - 2)
        return VG_FAIL(VG_EINVAL, "N = %zu disks, need 1 <= N < 2^32 - 2", c.n_particles);
    int periodic = c.wall.kind == VG_WALL_PERIODIC;
    double area_free = periodic ? c.lx * c.ly : (c.lx - 1.0) * (c.ly - 1.0);
    if (c.n_particles * VG_PI / 4.0 > 0.7 * area_free)
        return VG_FAIL(VG_EINVAL, "%zu disks in %g x %g: area fraction above 0.7", c.n_particles,
                       c.lx, c.ly);
    c.nu = c.n_particles * VG_PI / (4.0 * c.lx * c.ly);
    /* Cell side: at least sigma (pairs only in adjacent cells), else one disk per cell on
     * average, 1/sqrt(n_bar): this balances pair checks against crossing events (measured
     * with bench_edmd at N = 1e5: flat optimum around 7 to 14 sigma at nu = 0.01 and 2.5
     * sigma at nu = 0.1; the rule gives 8.9 and 2.8). */
    double ell = c.cell_size;
    if (ell == 0) {
        double nbar = c.n_particles / (c.lx * c.ly);
        ell = fmax(1.0, 1.0 / sqrt(nbar));
        if (periodic) /* at least 3 cells each way (distinct neighbour images) */
            ell = fmin(ell, fmin(c.lx, c.ly) / 3.0);
    }
    double ncx_d = floor(c.lx / ell), ncy_d = floor(c.ly / ell);
    if (ncx_d < 1) ncx_d = 1;
    if (ncy_d < 1) ncy_d = 1;
    if (periodic && (ncx_d < 3 || ncy_d < 3))
        return VG_FAIL(VG_EINVAL,
                       "periodic box %g x %g needs at least 3 cells of %g sigma each way", c.lx,
                       c.ly, ell);
    if (ncx_d * ncy_d > 4.0 * c.n_particles + 1e6 || ncx_d * ncy_d > (double)(UINT32_MAX / 2))
        return VG_FAIL(VG_EINVAL, "cell size %g sigma gives too many cells for %zu disks", ell,
                       c.n_particles);
    if (c.seed == 0) c.seed = vg_rng_entropy_seed();

    vg_edmd *s = calloc(1, sizeof *s);
    if (!s) return VG_FAIL(VG_ENOMEM, "MD simulation handle");
    s->cfg = c;
    s->n = (uint32_t)c.n_particles;
    s->periodic = periodic;
    s->big = s->n >= VG_EDMD_BIG_N;
    s->reorder = c.reorder < 0 ? s->big : c.reorder > 0;
#ifdef VG_EDMD_SSE2
    s->simd = 1;
#endif
    s->lx = c.lx;
    s->ly = c.ly;
    s->ncx = (uint32_t)ncx_d;
    s->ncy = (uint32_t)ncy_d;
    edmd_set_cell_inv(s);
    s->cwx = c.lx / s->ncx;
    s->cwy = c.ly / s->ncy;
    s->lo_x = 0.5;
    s->hi_x = c.lx - 0.5;
    s->lo_y = 0.5;
    s->hi_y = c.ly - 0.5;
    s->p = aligned_alloc(64, (size_t)s->n * sizeof *s->p);
    s->c = malloc((size_t)s->n * sizeof *s->c);
    if (s->p) memset(s->p, 0, (size_t)s->n * sizeof *s->p);
    if (s->c) memset(s->c, 0, (size_t)s->n * sizeof *s->c);
    s->head = malloc((size_t)s->ncx * s->ncy * sizeof *s->head);
    uint32_t nb = s->n / 8 > 64 ? s->n / 8 : 64;
    if (!s->p || !s->c || !s->head || vg_cal_init(&s->cal, s->n, nb) != VG_OK) {
        vg_edmd_free(s);
        return VG_FAIL(VG_ENOMEM, "MD state for %u disks", (unsigned)c.n_particles);
    }
    for (size_t k = 0; k < (size_t)s->ncx * s->ncy; ++k)
        s->head[k] = NONE;
    vg_rng init;
    vg_rng_init(&init, c.seed, 0);
    vg_rng_init(&s->rng_wall, c.seed, 1);
    if (c.init == VG_EDMD_INIT_REFSTATE) {
        rc = place_refstate(s, &init);
    } else if ((rc = place_disks(s, &init)) == VG_OK) {
        draw_velocities(s, &init);
    }
    if (rc) {
        vg_edmd_free(s);
        return rc;
    }
    for (uint32_t i = 0; i < s->n; ++i) {
        edmd_particle *p = &s->p[i];
        p->t = 0;
        s->c[i].t_last = -INFINITY;
        uint32_t cx = cell_coord(p->x, s->cwx, s->ncx), cy = cell_coord(p->y, s->cwy, s->ncy);
        cell_insert(s, i, cy * s->ncx + cx);
    }
    s->now = 0;
    s->view = 0;
    if (s->reorder && (rc = reorder(s)) != VG_OK) {
        vg_edmd_free(s);
        return rc;
    }
    if (c.sync_events == 0) /* automatic: about 20 events per particle, at least 2^20 */
        c.sync_events = s->n > 52428 ? (uint64_t)s->n * 20 : (uint64_t)1 << 20;
    s->cfg.sync_events = c.sync_events;
    s->next_sync = c.sync_events;
    predict_everything(s);
    *out = s;
    return VG_OK;
}

void vg_edmd_free(vg_edmd *s)
{
    if (!s) return;
    free(s->p);
    free(s->c);
    free(s->head);
    vg_cal_clear(&s->cal);
    free(s);
}

/* --- queries --------------------------------------------------------------------------------- */

double vg_edmd_time(const vg_edmd *s)
{
    return s->t_base + s->view;
}
size_t vg_edmd_n_particles(const vg_edmd *s)
{
    return s->n;
}
const vg_edmd_config *vg_edmd_config_get(const vg_edmd *s)
{
    return &s->cfg;
}
uint64_t vg_edmd_seed(const vg_edmd *s)
{
    return s->cfg.seed;
}
vg_edmd_stats vg_edmd_stats_get(const vg_edmd *s)
{
    return s->st;
}

void vg_edmd_state(const vg_edmd *s, double *x, double *y, double *vx, double *vy)
{
    for (uint32_t i = 0; i < s->n; ++i) {
        const edmd_particle *p = &s->p[i];
        double dt = s->view - p->t;
        double xi = p->x + p->vx * dt, yi = p->y + p->vy * dt;
        if (s->periodic) {
            xi -= s->lx * floor(xi / s->lx);
            yi -= s->ly * floor(yi / s->ly);
        }
        if (x) x[i] = xi;
        if (y) y[i] = yi;
        if (vx) vx[i] = p->vx;
        if (vy) vy[i] = p->vy;
    }
}

double vg_edmd_kinetic_energy(const vg_edmd *s)
{
    double e = 0;
    for (uint32_t i = 0; i < s->n; ++i)
        e += s->p[i].vx * s->p[i].vx + s->p[i].vy * s->p[i].vy;
    return 0.5 * e;
}

vg_status vg_edmd_check_overlaps(const vg_edmd *s, double tol, double *min_dist)
{
    double dmin2 = INFINITY;
    uint32_t bi = NONE, bj = NONE;
    int ncx = (int)s->ncx, ncy = (int)s->ncy;
    for (uint32_t i = 0; i < s->n; ++i) {
        const edmd_particle *p = &s->p[i];
        double dti = s->view - p->t;
        double xi = p->x + p->vx * dti, yi = p->y + p->vy * dti;
        int cx = (int)(p->cell % s->ncx), cy = (int)(p->cell / s->ncx);
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                int jx = cx + dx, jy = cy + dy;
                if (!s->periodic && (jx < 0 || jx >= ncx || jy < 0 || jy >= ncy)) continue;
                jx = (jx + ncx) % ncx;
                jy = (jy + ncy) % ncy;
                for (uint32_t j = s->head[(uint32_t)jy * s->ncx + (uint32_t)jx]; j != NONE;
                     j = s->p[j].next) {
                    if (j <= i) continue;
                    const edmd_particle *q = &s->p[j];
                    double dtj = s->view - q->t;
                    double rx = xi - (q->x + q->vx * dtj), ry = yi - (q->y + q->vy * dtj);
                    if (s->periodic) {
                        rx -= s->lx * nearbyint(rx / s->lx);
                        ry -= s->ly * nearbyint(ry / s->ly);
                    }
                    double d2 = rx * rx + ry * ry;
                    if (d2 < dmin2) {
                        dmin2 = d2;
                        bi = i;
                        bj = j;
                    }
                }
            }
    }
    double dmin = sqrt(dmin2);
    if (min_dist) *min_dist = dmin;
    if (dmin < 1.0 - tol)
        return VG_FAIL(VG_EPHYS, "disks %u and %u overlap: centre distance %.12g sigma at t = %g",
                       (unsigned)bi, (unsigned)bj, dmin, s->t_base + s->view);
    return VG_OK;
}

vg_status vg_edmd_inject_fault(vg_edmd *s, size_t i)
{
    if (i >= s->n) return VG_FAIL(VG_EINVAL, "fault injection: disk %zu of %u", i, (unsigned)s->n);
    s->p[i].vx = NAN;
    return VG_OK;
}

vg_status vg_edmd_set_velocities(vg_edmd *s, const double *vx, const double *vy)
{
    for (uint32_t i = 0; i < s->n; ++i) {
        if (!isfinite(vx[i]) || !isfinite(vy[i]))
            return VG_FAIL(VG_EINVAL, "velocity of disk %u is not finite", (unsigned)i);
    }
    s->now = s->view; /* the new velocities hold from the current time on */
    for (uint32_t i = 0; i < s->n; ++i) {
        advance(s, &s->p[i]);
        s->p[i].vx = vx[i];
        s->p[i].vy = vy[i];
    }
    predict_everything(s);
    return VG_OK;
}

vg_status vg_edmd_set_from(vg_edmd *s, size_t n0, const double *x, const double *y,
                           const double *vx, const double *vy, double lx, double ly, double margin)
{
    const size_t n = s->n;
    if (n0 < n)
        return VG_FAIL(VG_EINVAL, "%zu particles are fewer than this run's %zu disks", n0, n);
    if (!(lx > 2.0 * margin && ly > 2.0 * margin))
        return VG_FAIL(VG_EINVAL, "the particles' box %g x %g (margin %g) is empty", lx, ly,
                       margin);
    size_t *idx = malloc(n0 * sizeof *idx);
    double *v = malloc(4 * n * sizeof *v);
    if (!idx || !v) {
        free(idx);
        free(v);
        return VG_FAIL(VG_ENOMEM, "state of %zu disks", n);
    }
    /* The first n of a seeded shuffle (Fisher-Yates; all of them, in order, when n = n0). */
    vg_rng r;
    vg_rng_init(&r, s->cfg.seed, 0x1417u);
    for (size_t i = 0; i < n0; ++i)
        idx[i] = i;
    for (size_t i = 0; n < n0 && i < n; ++i) {
        size_t j = i + (size_t)vg_rng_below(&r, (uint32_t)(n0 - i));
        size_t t = idx[i];
        idx[i] = idx[j];
        idx[j] = t;
    }
    const double m = s->periodic ? 0.0 : 0.5;
    const double sx = (s->lx - 2.0 * m) / (lx - 2.0 * margin);
    const double sy = (s->ly - 2.0 * m) / (ly - 2.0 * margin);
    for (size_t i = 0; i < n; ++i) {
        const size_t j = idx[i];
        v[i] = m + (x[j] - margin) * sx;
        v[n + i] = m + (y[j] - margin) * sy;
        v[2 * n + i] = vx[j];
        v[3 * n + i] = vy[j];
    }
    vg_status st = vg_edmd_set_state(s, v, v + n, v + 2 * n, v + 3 * n);
    free(idx);
    free(v);
    return st;
}

vg_status vg_edmd_set_state(vg_edmd *s, const double *x, const double *y, const double *vx,
                            const double *vy)
{
    for (uint32_t i = 0; i < s->n; ++i) {
        if (!isfinite(x[i]) || !isfinite(y[i]) || !isfinite(vx[i]) || !isfinite(vy[i]))
            return VG_FAIL(VG_EINVAL, "state of disk %u is not finite", (unsigned)i);
        if (s->periodic ? (x[i] < 0 || x[i] >= s->lx || y[i] < 0 || y[i] >= s->ly)
                        : (x[i] < s->lo_x || x[i] > s->hi_x || y[i] < s->lo_y || y[i] > s->hi_y))
            return VG_FAIL(VG_EINVAL, "disk %u at (%g, %g) is outside the allowed range",
                           (unsigned)i, x[i], y[i]);
    }
    s->now = s->view;
    for (size_t c = 0; c < (size_t)s->ncx * s->ncy; ++c)
        s->head[c] = NONE;
    for (uint32_t i = 0; i < s->n; ++i) {
        edmd_particle *p = &s->p[i];
        p->x = x[i];
        p->y = y[i];
        p->vx = vx[i];
        p->vy = vy[i];
        p->t = s->now;
        s->c[i].t_last = -INFINITY;
        p->rapid = 0;
        uint32_t cx = cell_coord(p->x, s->cwx, s->ncx), cy = cell_coord(p->y, s->cwy, s->ncy);
        cell_insert(s, i, cy * s->ncx + cx);
    }
    predict_everything(s);
    vg_status rc = vg_edmd_check_overlaps(s, 1e-12, NULL);
    if (rc) s->failed = rc;
    return rc;
}

vg_status vg_edmd_check(const vg_edmd *s)
{
    size_t nc = (size_t)s->ncx * s->ncy, seen = 0;
    for (uint32_t i = 0; i < s->n; ++i) {
        const edmd_particle *p = &s->p[i];
        if (!isfinite(p->x) || !isfinite(p->y) || !isfinite(p->vx) || !isfinite(p->vy) ||
            !isfinite(p->t))
            return VG_FAIL(VG_EPHYS, "disk %u has a non-finite state", (unsigned)i);
        double dt = s->view - p->t, x = p->x + p->vx * dt, y = p->y + p->vy * dt;
        double tol = 1e-6;
        int out = s->periodic ? (x < -tol || x > s->lx + tol || y < -tol || y > s->ly + tol)
                              : (x < s->lo_x - tol || x > s->hi_x + tol || y < s->lo_y - tol ||
                                 y > s->hi_y + tol);
        if (out)
            return VG_FAIL(VG_EPHYS, "disk %u at (%g, %g) is outside the box", (unsigned)i, x, y);
        if (p->cell >= nc || (s->c[i].cand != NONE && s->c[i].cand >= s->n))
            return VG_FAIL(VG_EPHYS, "disk %u has an invalid cell or partner index", (unsigned)i);
        if (p->own_type > EV_WALL_YL)
            return VG_FAIL(VG_EPHYS, "disk %u has an invalid event type %u", (unsigned)i,
                           (unsigned)p->own_type);
    }
    for (size_t c = 0; c < nc; ++c) {
        uint32_t prev = NONE;
        for (uint32_t i = s->head[c]; i != NONE; i = s->p[i].next) {
            if (i >= s->n || s->p[i].cell != c || s->p[i].prev != prev || ++seen > s->n)
                return VG_FAIL(VG_EPHYS, "cell list %zu is inconsistent", c);
            prev = i;
        }
    }
    if (seen != s->n)
        return VG_FAIL(VG_EPHYS, "cell lists hold %zu of %u disks", seen, (unsigned)s->n);
    /* The calendar too: a checkpoint restores it as stored, and its indices are trusted later. */
    return vg_cal_check(&s->cal);
}

size_t vg_edmd_memory(const vg_edmd *s)
{
    size_t b = sizeof *s + (size_t)s->n * (sizeof *s->p + sizeof *s->c) +
               (size_t)s->ncx * s->ncy * sizeof *s->head;
    b += (size_t)s->cal.n * (sizeof(cal_entry) + sizeof(cal_node));
    b += ((size_t)s->cal.nb + 1) * sizeof(uint32_t);
    return b;
}
