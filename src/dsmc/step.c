/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The DSMC time step: NTC collisions per cell, free streaming with walls, stable counting sort. */
#include <math.h>
#include <sched.h>
#include <stdatomic.h>
#include <string.h>
#include <time.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "../rng/rng_inline.h"
#include "dsmc_impl.h"

/*
 * The per-range passes and the streaming loop are kept out of the OpenMP region's body:
 * inlined, the region is one function with the live values of all of them, and GCC then
 * reloaded the array pointers of the scatter loop from the stack on every particle (641
 * stack accesses in the region; 91 + 86 + 21 + 115 now in the region, sort_range,
 * block_collide_move and stream_cell). Out of line: 8-11 % more particle-steps per second
 * at N = 1e4 on one and two threads (alternated runs, docs/validation-dsmc.md).
 */
#if defined(__GNUC__)
#define VG_NOINLINE __attribute__((noinline))
#else
#define VG_NOINLINE
#endif

/* A hint to the processor that this is a spin-wait loop. */
static inline void spin_pause(void)
{
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#elif defined(__aarch64__)
    __asm__ volatile("yield");
#endif
}

/*
 * Stores that bypass the cache (SSE2 MOVNTI on x86-64), for the emigrant records: the thread
 * owning the records' new cells read the list's lines two steps before, so ordinary stores
 * would first have to take each line back from that core's cache (a round trip between the
 * two vCPUs costs about 480 ns in this VM); streamed lines go to memory, from where the
 * reader fetches them in sequence. They are weakly ordered: stream_fence() after the
 * writing phase, before the barrier that publishes them. Plain stores under the sanitizers,
 * which do not see streaming stores, and on other processors.
 */
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define VG_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) ||                         \
    __has_feature(memory_sanitizer)
#define VG_SANITIZED 1
#endif
#endif
#if defined(__x86_64__) && !defined(VG_SANITIZED)
#include <immintrin.h>
static inline void stream_f64(double *p, double v)
{
    long long q;
    memcpy(&q, &v, sizeof q);
    _mm_stream_si64((long long *)p, q);
}
/* Writes one emigrant record with streaming stores (out of line: inlined, its moves from
 * vector to integer registers cost the streaming loop registers that one thread, which never
 * writes a record, paid for). */
VG_NOINLINE static void put_record(vg_dsmc_emig *e, double x, double y, double vx, double vy,
                                   uint32_t cell)
{
    stream_f64(&e->x, x);
    stream_f64(&e->y, y);
    stream_f64(&e->vx, vx);
    stream_f64(&e->vy, vy);
    _mm_stream_si64((long long *)(void *)&e->cell, (long long)cell); /* cell, pad = 0 */
}
static inline void stream_fence(void)
{
    _mm_sfence();
}
#else
static inline void put_record(vg_dsmc_emig *e, double x, double y, double vx, double vy,
                              uint32_t cell)
{
    e->x = x;
    e->y = y;
    e->vx = vx;
    e->vy = vy;
    e->cell = cell;
    e->pad = 0;
}
static inline void stream_fence(void)
{
}
#endif

/* Monotonic wall time in seconds, for the load balance only (never for results). */
static inline double clock_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* A Philox stream positioned at block 0 of @p step (plain vg_rng data, see rng.h). */
static inline vg_rng stream_at(uint64_t seed, uint64_t stream, uint64_t step)
{
    vg_rng r = {seed, stream, step << 32, {0, 0, 0, 0}, 4};
    return r;
}

/* Partial sums of one block of cells. */
typedef struct block_acc {
    double diss;
    uint64_t coll, cand;
    vg_wall_ledger wall;
} block_acc;

/*
 * The arrays of one step: it reads the particles in order k (the step's cell order),
 * updates them in place (collisions, streaming) and writes them in order k + 1. Steps
 * alternate between two sets, so that a thread can start step k + 1 on its own cells while
 * another still sorts step k (the scratch arrays, emigrant lists and block sums are doubled
 * for the same reason).
 */
typedef struct step_view {
    double *x, *y, *vx, *vy;     /* order k */
    double *x2, *y2, *vx2, *vy2; /* order k + 1 */
    const uint32_t *start;       /* nc + 1 first indices of the cells, order k */
    uint32_t *start2;            /* the same, order k + 1 */
    uint32_t *cell, *rank; /* per particle of order k: new cell (an emigrant: its range's sink,
                              one past the range's cells), rank among its range's stayers there */
    vg_dsmc_emig *emig;    /* emigrant lists, range u's at its first particle */
    int par;               /* parity of the step within the call: ranges[].ne[par] */
    uint32_t gin, gout;    /* gap slots before each range's particles, per range index,
                              in order k and in order k + 1 (run_chunk) */
    size_t blk;            /* offset of this step's block sums */
    uint64_t step;         /* step number k (the random streams' counter) */
} step_view;

/* One sub-step of a cell: its candidate coefficient (coef of the step / 2^j) and the offset of
 * its random blocks within the cell's stream at this step (k 2^(31 - j) for sub-step k of 2^j;
 * 0 for a whole step), the wall streams' offset (k 2^(32 - j)) and its length of time. */
typedef struct sub_step {
    double coef, dt;
    uint64_t off, wall_off;
} sub_step;

/* Cells with more particles than this collide with the majorant of per-particle bounds
 * (collide_levels) where it draws fewer candidates than NTC with the cell's range bound: where
 * that bound is above VG_DSMC_CLASS_GAIN mean relative speeds and the majorant halves the
 * candidates. */
#define VG_DSMC_CLASS_MIN  512
#define VG_DSMC_CLASS_GAIN 8.0

/* Candidates per batch of pre-generated words (two words each). */
#define VG_DSMC_BATCH 64

/* The hard-disk collision of the pair (i, j) with relative velocity (gx, gy): the impact
 * parameter b = sin(theta) uniform in (-1, 1) from @p rb, h = (1 + alpha)/2 (docs/dsmc.md
 * "Algorithm"). Returns cos^2(theta), which times g^2 is the loss of the dissipation ledger. */
static inline double disk_collide(double *restrict vx, double *restrict vy, uint32_t i, uint32_t j,
                                  double gx, double gy, double h, vg_rng *rb)
{
    double b = ((double)vg_rng_u32_i(rb) + 0.5) * (1.0 / 2147483648.0) - 1.0;
    double ct = sqrt(1.0 - b * b);
    double f = h * ct;
    double dx = f * (ct * gx - b * gy), dy = f * (ct * gy + b * gx);
    vx[i] -= dx;
    vy[i] -= dy;
    vx[j] += dx;
    vy[j] += dy;
    return ct * ct;
}

/* Accept-and-collide for the candidate pair (i, j); returns 1 if it collided. */
static inline int try_pair(double *restrict vx, double *restrict vy, uint32_t i, uint32_t j,
                           uint32_t wu, double *gm2, double h, double *diss, vg_rng *rb)
{
    double gx = vx[i] - vx[j], gy = vy[i] - vy[j];
    double g2 = gx * gx + gy * gy;
    double u = (double)wu * (1.0 / 4294967296.0);
    if (g2 > *gm2)
        *gm2 = g2; /* a faster pair than the estimate: raise g_max and accept (Bird) */
    else if (u * u * *gm2 >= g2)
        return 0;
    *diss += disk_collide(vx, vy, i, j, gx, gy, h, rb) * g2;
    return 1;
}

/*
 * NTC collisions in the cell holding particles [s0, s0 + nc) (docs/dsmc.md):
 * candidates = F_N sigma dt / A_c * N_c (N_c - 1) g_max + remainder; a candidate pair
 * (i, j) is accepted with probability |g| / g_max, compared as u^2 g_max^2 < g^2 (no sqrt);
 * the impact parameter b = sin(theta) is uniform in (-1, 1), which gives the hard-disk
 * kernel (density ~ g.sigma on the half circle), and the rule is
 * v_i' = v_i - (1+alpha)/2 (g.s) s, v_j' = v_j + (1+alpha)/2 (g.s) s with
 * |g| s = cos(theta) g + sin(theta) g_perp, so (g.s) s = cos(theta) (cos(theta) g + b g_perp).
 *
 * Random words: the cell's stream at this step has blocks [0, 2^31) for the two words of
 * each candidate (pair, acceptance), generated in batches so that Philox runs at its
 * throughput rather than its latency, and blocks [2^31, 2^32) for the impact parameters.
 */
/*
 * NTC in the k x k transient sub-cells of the cell holding particles [s0, s0 + nc)
 * (vg_dsmc_config.subcells, docs/dsmc.md): the particles are grouped by sub-cell (counting
 * sort of their indices into the range's scratch), and each sub-cell with n_s >= 2 draws
 * coef k^2 n_s (n_s - 1) g_s candidates, g_s the range bound of its own velocities, rounded
 * up or down at random (the remainder of a transient sub-cell cannot be kept). Random words
 * come one by one from the cell's stream at this step in sub-cell order (rounding word, then
 * pair and acceptance words of each candidate); impact parameters from blocks [2^31, 2^32).
 */
static double collide_sub(vg_dsmc *s, const step_view *w, size_t c, size_t s0, uint32_t nc,
                          uint32_t k, uint32_t *restrict idx, uint32_t *restrict cnt,
                          const sub_step *ss, block_acc *acc)
{
    double *restrict vx = w->vx + s0, *restrict vy = w->vy + s0;
    const double *restrict px = w->x + s0, *restrict py = w->y + s0;
    const double cx = (double)(c % s->ncx), cy = (double)(c / s->ncx), kd = (double)k;
    const double fx = kd * s->inv_dx, fy = kd * s->inv_dy, ox = kd * cx, oy = kd * cy;
    const uint32_t ns = k * k;
    memset(cnt, 0, (ns + 1) * sizeof *cnt);
#define SUB_OF(p)                                                                                  \
    do {                                                                                           \
        int64_t qx_ = (int64_t)(px[p] * fx - ox), qy_ = (int64_t)(py[p] * fy - oy);                \
        qx_ = qx_ < 0 ? 0 : (qx_ >= (int64_t)k ? (int64_t)k - 1 : qx_);                            \
        qy_ = qy_ < 0 ? 0 : (qy_ >= (int64_t)k ? (int64_t)k - 1 : qy_);                            \
        q = (uint32_t)(qy_ * (int64_t)k + qx_);                                                    \
    } while (0)
    uint32_t q;
    for (uint32_t p = 0; p < nc; ++p) {
        SUB_OF(p);
        ++cnt[q + 1];
    }
    for (uint32_t a = 0; a < ns; ++a)
        cnt[a + 1] += cnt[a];
    /* cnt[q] is now the first slot of sub-cell q; place, then shift back */
    for (uint32_t p = 0; p < nc; ++p) {
        SUB_OF(p);
        idx[cnt[q]++] = p;
    }
#undef SUB_OF
    const uint64_t stream = VG_DSMC_TAG_COLL | (uint64_t)c, base = (w->step << 32) + ss->off;
    vg_rng r = {s->seed, stream, base, {0, 0, 0, 0}, 4};
    vg_rng rb = {s->seed, stream, base + ((uint64_t)1 << 31), {0, 0, 0, 0}, 4};
    const double coef = ss->coef * kd * kd, h = s->half1pa;
    double diss = 0.0;
    uint64_t coll = 0, cand = 0;
    uint32_t lo = 0;
    double gbig2 = 0.0;
    for (uint32_t a = 0; a < ns; ++a) {
        const uint32_t hi = cnt[a], n_s = hi - lo;
        const uint32_t *restrict l = idx + lo;
        lo = hi;
        if (n_s < 2) continue;
        double xlo = vx[l[0]], xhi = xlo, ylo = vy[l[0]], yhi = ylo;
        for (uint32_t b = 1; b < n_s; ++b) {
            const double u = vx[l[b]], v = vy[l[b]];
            xlo = u < xlo ? u : xlo;
            xhi = u > xhi ? u : xhi;
            ylo = v < ylo ? v : ylo;
            yhi = v > yhi ? v : yhi;
        }
        double gm2 = (xhi - xlo) * (xhi - xlo) + (yhi - ylo) * (yhi - ylo);
        if (!(gm2 > 0.0)) continue; /* equal velocities: no pair can collide */
        const double m = coef * (double)n_s * (double)(n_s - 1) * sqrt(gm2) +
                         (double)vg_rng_u32_i(&r) * (1.0 / 4294967296.0);
        const uint64_t mc = (uint64_t)(int64_t)m;
        for (uint64_t t = 0; t < mc; ++t) {
            uint32_t i = vg_rng_below_i(&r, n_s);
            uint32_t j = vg_rng_below_i(&r, n_s - 1);
            j += (j >= i);
            uint32_t wu = vg_rng_u32_i(&r);
            coll += (uint64_t)try_pair(vx, vy, l[i], l[j], wu, &gm2, h, &diss, &rb);
        }
        cand += mc;
        gbig2 = gm2 > gbig2 ? gm2 : gbig2;
    }
    acc->diss += s->diss_k * diss;
    acc->coll += coll;
    acc->cand += cand;
    return gbig2 > 0.0 ? sqrt(gbig2) : 1e-300;
}

/* Speed levels of the crowded-cell majorant (collide_levels): level L holds the particles with
 * c^2 in [2^(e0 + L), 2^(e0 + L + 1)), level 0 also the slower ones, the top level also the
 * faster ones: 2^(VG_DSMC_NLEV / 2) = 4096 in speed from the fastest down. */
#define VG_DSMC_NLEV 24

/* The binary exponent of c2 > 0 (a normal number: ilogb's value, without the call). */
static inline int exponent_of(double c2)
{
    uint64_t b;
    memcpy(&b, &c2, sizeof b);
    return (int)((b >> 52) & 0x7ff) - 1023;
}

static inline uint32_t speed_level(double c2, int e0)
{
    if (!(c2 >= 0x1p-1022)) return 0; /* zero or subnormal: below every level's bound */
    const int e = exponent_of(c2) - e0;
    return e <= 0 ? 0u : e >= VG_DSMC_NLEV - 1 ? (uint32_t)(VG_DSMC_NLEV - 1) : (uint32_t)e;
}

/* Moves the particle at slot k of a cell's level map (ix: slot -> particle, ps: particle ->
 * slot) from level lf to level lt by swaps across the level boundaries st[] (each swap shifts
 * one boundary by one slot). */
static void move_level(uint32_t *restrict ix, uint32_t *restrict ps, uint32_t *st, uint32_t k,
                       uint32_t lf, uint32_t lt)
{
    while (lf < lt) { /* up: to the last slot of its level, which becomes the next's first */
        const uint32_t q = st[lf + 1] - 1, a = ix[k], b = ix[q];
        ix[k] = b, ix[q] = a, ps[b] = k, ps[a] = q;
        k = q;
        --st[++lf];
    }
    while (lf > lt) { /* down: to the first slot, which becomes the level below's last */
        const uint32_t q = st[lf], a = ix[k], b = ix[q];
        ix[k] = b, ix[q] = a, ps[b] = k, ps[a] = q;
        k = q;
        ++st[lf--];
    }
}

/*
 * Collisions in a crowded cell (more than VG_DSMC_CLASS_MIN particles) with a majorant of
 * per-particle bounds (docs/dsmc.md "Crowded cells"). With c_k = |v_k - u0| (u0 the cell's mean
 * velocity at the start), every pair has |g| <= c_i + c_j, whatever collisions came before in
 * the step (triangle inequality). Each particle gets the bound U_k >= c_k of its speed level
 * (levels a factor sqrt 2 apart in c; speed_level), and the pairs are bounded by
 * B_ij = U_i + U_j. Candidates are a Poisson process over the step of rate
 * coef sum_{i != j} B_ij = 2 coef (N - 1) S, S = sum_k U_k (NTC's coef N (N - 1) g_max with a
 * bound per pair): the first particle drawn with probability U_a / S (its level by weight
 * n_L U_L, then uniform in the level), the second uniform among the others, so that an
 * unordered pair comes with probability (U_a + U_b) / ((N - 1) S); accepted with |g| / B_ab.
 * After a collision the two particles' speeds are recomputed and they move to their new
 * levels (the top level's bound grows with the fastest speed), so the bounds hold at every
 * moment, and the rate of the rest of the step is that of the new levels (the process is
 * memoryless): exact. Where NTC's range bound is set by a few hot particles, most pairs are
 * bounded by their own speeds instead. Returns 0 (and does nothing) when the initial rate is
 * not below half of NTC's with the range bound @p gm (a candidate costs about twice), so that
 * the caller runs NTC. Random words: the cell's stream at this (sub-)step from @p base, one by
 * one (exponential gap, level, slot in the level, partner, acceptance); impact parameters from
 * @p rb. The levels are kept in @p map (2 nc words: slot -> particle, particle -> slot); the
 * particles stay where they are.
 */
static int collide_levels(vg_dsmc *s, const step_view *w, size_t c, size_t s0, uint32_t nc,
                          double coef, double gm, const double sum[3], uint64_t base, vg_rng *rb,
                          uint32_t *map, block_acc *acc)
{
    enum { NL = VG_DSMC_NLEV };
    double *restrict vx = w->vx + s0, *restrict vy = w->vy + s0;
    const double dn = (double)nc, ux = sum[0] / dn, uy = sum[1] / dn, v2 = sum[2];
    /* NTC draws gm / <|g|> candidates per collision, <|g|> = sqrt(pi T) for a Maxwellian of the
     * cell's temperature T; below VG_DSMC_CLASS_GAIN of them it stays the cheaper method */
    const double tc = 0.5 * (v2 / dn - ux * ux - uy * uy);
    if (!(gm * gm > VG_DSMC_CLASS_GAIN * VG_DSMC_CLASS_GAIN * VG_PI * tc)) return 0;
#define C2(k) ((vx[k] - ux) * (vx[k] - ux) + (vy[k] - uy) * (vy[k] - uy))
    double cm2 = 0.0;
    for (uint32_t k = 0; k < nc; ++k) {
        const double c2 = C2(k);
        cm2 = c2 > cm2 ? c2 : cm2;
    }
    if (!(cm2 > 1e-280)) return 0; /* (and so every level's bound is a normal number) */
    const int e0 = exponent_of(cm2) - (NL - 1); /* the fastest particle in the top level */
    uint32_t *restrict ix = map, *restrict ps = map + nc;
    uint32_t st[NL + 1] = {0};
    for (uint32_t k = 0; k < nc; ++k) {
        ps[k] = speed_level(C2(k), e0); /* the level, until it is replaced by the slot */
        ++st[ps[k] + 1];
    }
    double U[NL], cum[NL], S = 0.0;
    for (int l = 0; l < NL; ++l) {
        U[l] = sqrt(ldexp(1.0, e0 + l + 1)); /* c^2 < 2^(e0 + l + 1) in level l */
        S += (double)st[l + 1] * U[l];
        st[l + 1] += st[l];
    }
    if (!(2.0 * coef * (dn - 1.0) * S < 0.5 * coef * dn * (dn - 1.0) * gm)) return 0;
    {
        uint32_t nxt[NL];
        memcpy(nxt, st, sizeof nxt);
        for (uint32_t k = 0; k < nc; ++k) {
            const uint32_t q = nxt[ps[k]]++;
            ix[q] = k;
            ps[k] = q;
        }
    }
    vg_rng r = {s->seed, VG_DSMC_TAG_COLL | (uint64_t)c, base, {0, 0, 0, 0}, 4};
    const double h = s->half1pa;
    double t = 0.0, diss = 0.0;
    uint64_t coll = 0, cand = 0;
    /* The candidates' times: the gaps are exponential, so the m-th candidate after time t comes
     * at t - log(U_1 ... U_m) / rate; it lies in the step while the product P stays above
     * pmin = exp(-(1 - t) rate). One log and one exp per collision, none per candidate. A span
     * of rate-time above 500 (where pmin would underflow) is walked in pieces of 500: the
     * process after a piece's end is a new one (memoryless), so its candidate beyond is not
     * one. */
    double rate = 0.0, p = 1.0, pmin = 1.0, span = 0.0;
    int renew = 1;
    for (;;) {
        if (renew) {
            S = 0.0;
            for (int l = 0; l < NL; ++l)
                cum[l] = S += (double)(st[l + 1] - st[l]) * U[l];
            rate = 2.0 * coef * (dn - 1.0) * S;
            if (!(rate > 0.0) || t >= 1.0) break;
            span = (1.0 - t) * rate;
            span = span > 500.0 ? 500.0 : span;
            pmin = exp(-span);
            p = 1.0;
            renew = 0;
        }
        p *= ((double)vg_rng_u32_i(&r) + 0.5) * (1.0 / 4294967296.0);
        if (p <= pmin) { /* past the step's end, or the piece's */
            if (span < 500.0) break;
            t += span / rate;
            renew = 1;
            continue;
        }
        ++cand;
        /* the first particle's level: the first with cum > q (a level with particles) */
        const double q = ((double)vg_rng_u32_i(&r) + 0.5) * (1.0 / 4294967296.0) * S;
        uint32_t lo = 0, hi = NL - 1;
        while (lo < hi) {
            const uint32_t mid = (lo + hi) / 2;
            if (cum[mid] > q)
                hi = mid;
            else
                lo = mid + 1;
        }
        while (st[lo + 1] == st[lo]) /* rounding of q near a level's end: the next one */
            lo = lo + 1 < NL ? lo + 1 : 0;
        const uint32_t i = ix[st[lo] + vg_rng_below_i(&r, st[lo + 1] - st[lo])];
        uint32_t j = vg_rng_below_i(&r, nc - 1);
        j += (j >= i);
        const uint32_t li = lo, lj = speed_level(C2(j), e0);
        const double bound = U[li] + U[lj];
        const double gx = vx[i] - vx[j], gy = vy[i] - vy[j], g2 = gx * gx + gy * gy;
        const double u = (double)vg_rng_u32_i(&r) * (1.0 / 4294967296.0);
        if (u * u * bound * bound >= g2) continue;
        t -= log(p) / rate; /* the collision's time: the rest of the step has new levels */
        renew = 1;
        diss += disk_collide(vx, vy, i, j, gx, gy, h, rb) * g2;
        ++coll;
        /* the two new speeds: their levels and the top level's bound */
        const double ci2 = C2(i), cj2 = C2(j);
        const uint32_t ni = speed_level(ci2, e0), nj = speed_level(cj2, e0);
        if (ni == NL - 1 && ci2 > U[NL - 1] * U[NL - 1]) U[NL - 1] = sqrt(ci2);
        if (nj == NL - 1 && cj2 > U[NL - 1] * U[NL - 1]) U[NL - 1] = sqrt(cj2);
        move_level(ix, ps, st, ps[i], li, ni);
        move_level(ix, ps, st, ps[j], lj, nj);
    }
#undef C2
    acc->diss += s->diss_k * diss;
    acc->coll += coll;
    acc->cand += cand;
    return 1;
}

static inline void collide_cell(vg_dsmc *s, const step_view *w, size_t c, size_t s0, uint32_t nc,
                                uint32_t *sidx, uint32_t *scnt, uint32_t *lmap, const sub_step *ss,
                                block_acc *acc)
{
    if (nc < 2) return;
    if (sidx) {
        /* A split cell needs only its sub-cells' own bounds; g_max[c] records the largest. */
        const uint32_t k = vg_dsmc_subcells_(s, (double)nc);
        if (k > 1) {
            s->gmax[c] = collide_sub(s, w, c, s0, nc, k, sidx, scnt, ss, acc);
            return;
        }
    }
    double *restrict vx = w->vx + s0, *restrict vy = w->vy + s0;
    /* g_max from the cell's own particles: every relative velocity lies in the box of the
     * component ranges, so |v_i - v_j| <= sqrt((max vx - min vx)^2 + (max vy - min vy)^2).
     * An exact bound at every step (one branch-free pass), so it follows the state: a cold
     * dense cluster gets a small one, where a running maximum keeps the largest speed the cell
     * ever saw and has most candidates rejected. */
    double xlo = vx[0], xhi = vx[0], ylo = vy[0], yhi = vy[0];
    double sum[3] = {0.0, 0.0, 0.0}; /* crowded cells: sum of v and of |v|^2 (collide_levels) */
    if (nc > VG_DSMC_CLASS_MIN) {
        for (uint32_t k = 0; k < nc; ++k) {
            xlo = vx[k] < xlo ? vx[k] : xlo;
            xhi = vx[k] > xhi ? vx[k] : xhi;
            ylo = vy[k] < ylo ? vy[k] : ylo;
            yhi = vy[k] > yhi ? vy[k] : yhi;
            sum[0] += vx[k];
            sum[1] += vy[k];
            sum[2] += vx[k] * vx[k] + vy[k] * vy[k];
        }
    } else {
        for (uint32_t k = 1; k < nc; ++k) {
            xlo = vx[k] < xlo ? vx[k] : xlo;
            xhi = vx[k] > xhi ? vx[k] : xhi;
            ylo = vy[k] < ylo ? vy[k] : ylo;
            yhi = vy[k] > yhi ? vy[k] : yhi;
        }
    }
    double gm = sqrt((xhi - xlo) * (xhi - xlo) + (yhi - ylo) * (yhi - ylo));
    if (!(gm > 0.0)) gm = 1e-300; /* all velocities equal: no pair can collide */
    s->gmax[c] = gm;
    double m = ss->coef * (double)nc * (double)(nc - 1) * gm + s->rem[c];
    /* m >= 0, so truncation is floor (and avoids a libm call on baseline x86-64). */
    uint64_t ncand = (uint64_t)(int64_t)m;
    s->rem[c] = m - (double)ncand;
    if (ncand == 0) return;
    const uint64_t stream = VG_DSMC_TAG_COLL | (uint64_t)c, base = (w->step << 32) + ss->off;
    vg_rng rb = {s->seed, stream, base + ((uint64_t)1 << 31), {0, 0, 0, 0}, 4};
    double gm2 = gm * gm, diss = 0.0;
    const double h = s->half1pa;
    uint64_t coll = 0;
    const uint32_t nc1 = nc - 1;
    if (nc <= 512) {
        uint32_t wd[2 * VG_DSMC_BATCH];
        uint64_t ctr = base;
        for (uint64_t k0 = 0; k0 < ncand; k0 += VG_DSMC_BATCH) {
            const uint64_t mk = ncand - k0 < VG_DSMC_BATCH ? ncand - k0 : VG_DSMC_BATCH;
            const uint64_t nblk = (2 * mk + 3) / 4;
            for (uint64_t q = 0; q < nblk; ++q)
                vg_rng_block_i(s->seed, stream, ctr + q, wd + 4 * q);
            ctr += nblk;
            for (uint64_t k = 0; k < mk; ++k) {
                /* One word picks the ordered pair: i from the high half of wd N_c, j from
                 * the fraction left over; non-uniformity below N_c^2 / 2^32 < 6.2e-5. */
                uint64_t p = (uint64_t)wd[2 * k] * nc;
                uint32_t i = (uint32_t)(p >> 32);
                uint32_t j = (uint32_t)(((p & 0xffffffffu) * nc1) >> 32);
                j += (j >= i);
                coll += (uint64_t)try_pair(vx, vy, i, j, wd[2 * k + 1], &gm2, h, &diss, &rb);
            }
        }
    } else {
        if (nc > VG_DSMC_CLASS_MIN &&
            collide_levels(s, w, c, s0, nc, ss->coef, gm, sum, base, &rb, lmap, acc))
            return;
        /* Crowded cell: exact bounded integers (Lemire), words drawn one by one. */
        vg_rng r = {s->seed, stream, base, {0, 0, 0, 0}, 4};
        for (uint64_t k = 0; k < ncand; ++k) {
            uint32_t i = vg_rng_below_i(&r, nc);
            uint32_t j = vg_rng_below_i(&r, nc1);
            j += (j >= i);
            uint32_t wu = vg_rng_u32_i(&r);
            coll += (uint64_t)try_pair(vx, vy, i, j, wu, &gm2, h, &diss, &rb);
        }
    }
    acc->diss += s->diss_k * diss;
    acc->coll += coll;
    acc->cand += ncand;
}

/*
 * Streams particle i for one dt in the walled box when its straight path leaves the box
 * (docs/dsmc.md): find the first wall crossing, apply the wall rule there, continue with
 * the time left; corners can give several events. Walls at x = L_x, y = 0, y = L_y are
 * specular, the wall at x = 0 is the driving wall (vg_wall_drive). @p id is the particle's
 * position in the order of the cells (its slot less the gaps before its range): the thermal
 * wall's random stream, the same for any thread count.
 */
static void move_walls(const vg_dsmc *s, const step_view *w, size_t i, uint64_t id,
                       const sub_step *ss, block_acc *acc)
{
    double x = w->x[i], y = w->y[i], vx = w->vx[i], vy = w->vy[i];
    const double lx = s->lx, ly = s->ly;
    double tl = ss->dt;
    vg_rng r;
    int have_rng = 0;
    for (int k = 0; k < 10000; ++k) {
        double xn = x + vx * tl, yn = y + vy * tl;
        if (xn >= 0.0 && xn <= lx && yn >= 0.0 && yn <= ly) {
            x = xn;
            y = yn;
            break;
        }
        double tx = INFINITY, ty = INFINITY;
        if (xn < 0.0)
            tx = x / -vx;
        else if (xn > lx)
            tx = (lx - x) / vx;
        if (yn < 0.0)
            ty = y / -vy;
        else if (yn > ly)
            ty = (ly - y) / vy;
        if (!(tx < INFINITY) && !(ty < INFINITY))
            break; /* non-finite velocity: left for vg_dsmc_check to report */
        if (tx <= ty) {
            if (!(tx <= tl)) tx = tl;
            y = fmin(fmax(y + vy * tx, 0.0), ly);
            tl -= tx;
            if (xn < 0.0) {
                x = 0.0;
                if (!have_rng && s->wall.kind == VG_WALL_THERMAL) {
                    r = stream_at(s->seed, VG_DSMC_TAG_WALL | id, w->step);
                    r.counter += ss->wall_off;
                    have_rng = 1;
                }
                vg_wall_drive(&s->wall, 1.0, &vx, &vy, have_rng ? &r : NULL, &acc->wall);
            } else {
                x = lx;
                vx = -vx;
            }
        } else {
            if (!(ty <= tl)) ty = tl;
            x = fmin(fmax(x + vx * ty, 0.0), lx);
            tl -= ty;
            y = yn < 0.0 ? 0.0 : ly;
            vy = -vy;
        }
    }
    w->x[i] = fmin(fmax(x, 0.0), lx);
    w->y[i] = fmin(fmax(y, 0.0), ly);
    w->vx[i] = vx;
    w->vy[i] = vy;
}

/* x mod L in [0, L). */
static inline double wrap(double x, double l)
{
    if (x < 0.0 || x >= l) {
        x -= l * floor(x / l);
        if (x >= l) x -= l;
        if (x < 0.0) x = 0.0;
    }
    return x;
}

/* What phase 1 of one range needs besides the block: the range's counts of particles
 * staying in its own cells, its span of cells [clo, clo + span) and the slot after its last
 * particle in order k (what its sort returned; start[clo + span] only where no gap follows),
 * and its list of emigrants (particles whose new cell lies outside that span, which the range
 * owning the cell will scatter). */
typedef struct range_ctx {
    uint32_t *h;
    uint32_t clo, span, end;
    vg_dsmc_emig *emig;
    uint32_t ne, nlow;     /* emigrants so far, and how many of them go to cells before clo */
    uint32_t shift;        /* gap slots before the range's particles (slot - shift = position) */
    uint32_t *sidx, *scnt; /* the range's sub-cell scratch (NULL: sub-cells off) */
    uint32_t *lmap;        /* the range's crowded-cell level map (collide_levels) */
} range_ctx;

/* Files particle i (new position xn, yn) under its new cell cn: a stayer gets its rank in
 * the range's count of that cell (h), an emigrant is appended to the range's list (emig,
 * ne records so far). Returns the new list length. */
static inline uint32_t file_particle(uint32_t *restrict cell, uint32_t *restrict rank,
                                     uint32_t *restrict h, vg_dsmc_emig *restrict emig, uint32_t ne,
                                     uint32_t clo, uint32_t span, size_t i, uint32_t cn, double xn,
                                     double yn, double vx, double vy, uint32_t *nlow)
{
    if (cn - clo < span) {
        cell[i] = cn;
        rank[i] = h[cn]++;
        return ne;
    }
    cell[i] = clo + span; /* the range's sink (sort_range): no test in its scatter */
    rank[i] = 0;
    *nlow += cn < clo;
    put_record(emig + ne, xn, yn, vx, vy, cn);
    return ne + 1;
}

/* The cell of a position inside the box. */
#define CELL_OF(px, py)                                                                            \
    do {                                                                                           \
        /* signed conversion: one instruction (unsigned needs a branchy sequence on x86-64) */     \
        size_t ix_ = (size_t)(int64_t)((px)*idx), iy_ = (size_t)(int64_t)((py)*idy);               \
        ix_ = ix_ < ncx ? ix_ : ncx - 1;                                                           \
        iy_ = iy_ < ncy ? iy_ : ncy - 1;                                                           \
        cn = (uint32_t)(iy_ * ncx + ix_);                                                          \
    } while (0)

/*
 * Streams the particles [p0, p1) of one cell (just collided) and files each under its new
 * cell. A function of its own, with the range's state in locals, so that the loop keeps
 * its pointers and constants in registers (see VG_NOINLINE).
 */
VG_NOINLINE static void stream_cell(const vg_dsmc *s, const step_view *w, range_ctx *rc, size_t p0,
                                    size_t p1, const sub_step *ss, block_acc *acc)
{
    /* No restrict on the particle arrays: move_walls reaches them through w. */
    double *X = w->x, *Y = w->y;
    const double *VX = w->vx, *VY = w->vy;
    uint32_t *restrict cell = w->cell, *restrict rank = w->rank, *restrict h = rc->h;
    vg_dsmc_emig *restrict emig = rc->emig;
    const uint32_t clo = rc->clo, span = rc->span;
    uint32_t ne = rc->ne, nlow = rc->nlow;
    const double dt = ss->dt, lx = s->lx, ly = s->ly, idx = s->inv_dx, idy = s->inv_dy;
    const size_t ncx = s->ncx, ncy = s->ncy;
    if (s->periodic) {
        for (size_t i = p0; i < p1; ++i) {
            double xn = wrap(X[i] + VX[i] * dt, lx), yn = wrap(Y[i] + VY[i] * dt, ly);
            uint32_t cn;
            X[i] = xn;
            Y[i] = yn;
            CELL_OF(xn, yn);
            ne = file_particle(cell, rank, h, emig, ne, clo, span, i, cn, xn, yn, VX[i], VY[i],
                               &nlow);
        }
    } else {
        for (size_t i = p0; i < p1; ++i) {
            double xn = X[i] + VX[i] * dt, yn = Y[i] + VY[i] * dt;
            uint32_t cn;
            if (xn >= 0.0 && xn <= lx && yn >= 0.0 && yn <= ly) {
                X[i] = xn;
                Y[i] = yn;
            } else {
                move_walls(s, w, i, (uint64_t)(i - rc->shift), ss, acc);
                xn = X[i];
                yn = Y[i];
            }
            CELL_OF(xn, yn);
            ne = file_particle(cell, rank, h, emig, ne, clo, span, i, cn, xn, yn, VX[i], VY[i],
                               &nlow);
        }
    }
    rc->ne = ne;
    rc->nlow = nlow;
}
#undef CELL_OF

/*
 * Enskog collisions (vg_dsmc_config.enskog_nu, docs/dsmc.md "Excluded volume"): Montanero and
 * Santos' Enskog simulation Monte Carlo. A collision of i with j needs j at contact distance
 * sigma in the direction sigma_hat from i, approaching (g . sigma_hat > 0, g = v_i - v_j), at
 * the rate sigma chi n(r_i + sigma sigma_hat) (g . sigma_hat) per unit angle, chi the pair
 * correlation at contact of the density at the midpoint r_i + sigma sigma_hat / 2. Over all
 * particles i (each pair found from both ends, hence 1/2), a cell c holding N_c particles draws
 *     M_c = pi F_N sigma dt / A_c  N_c  W_c chi(W_c) g_c + remainder
 * candidates, W_c and g_c the largest count and the relative-speed bound (velocity-component
 * ranges) over the cells a contact point of one of its particles can fall in; a candidate is
 * i uniform in c, sigma_hat uniform on the circle, j uniform among the N' particles of the
 * contact point's cell (N_c - 1 and j != i in c itself; none beyond a wall), accepted with
 * probability chi (g . sigma_hat)^+ N' / (chi(W_c) g_c W_c), and then
 *     v_i -= (1 + alpha)/2 (g . sigma_hat) sigma_hat,   v_j += (1 + alpha)/2 (g . sigma_hat)
 * sigma_hat. With sigma -> 0 this is NTC within the cell. A collision faster than the bound is
 * accepted and raises it for the rest of the cell (Bird). One serial pass over the cells in order,
 * before the blocks stream, so a pair may lie in two cells (runs with the option use one thread).
 * Random words: the cell's stream (tag VG_DSMC_TAG_ENSK) at this step, one by one (sigma_hat
 * by rejection from the square, without trigonometric functions).
 */
static inline uint32_t ens_count(const step_view *w, uint32_t c)
{
    return w->start[c + 1] - w->start[c];
}

/* Window maxima (or minima) over [i - r, i + r] of @p rows rows of length @p m (element i of
 * row `row` at row rstride + i estride), for k arrays nc = rows m apart: wrapped if periodic,
 * where a window of 2 r + 1 > m cells is the whole row; clamped at walls. */
static void ens_filter(const double *in, double *out, size_t m, size_t rows, size_t rstride,
                       size_t estride, int r, int periodic, int k, const int *take_max)
{
    const int whole = periodic && (size_t)(2 * r + 1) > m;
    for (int q = 0; q < k; ++q) {
        const double *a = in + (size_t)q * (rows * m);
        double *o = out + (size_t)q * (rows * m);
        for (size_t row = 0; row < rows; ++row)
            for (size_t i = 0; i < m; ++i) {
                const long long lo = whole ? 0 : (long long)i - r;
                const long long hi = whole ? (long long)m - 1 : (long long)i + r;
                double v = a[row * rstride + i * estride];
                for (long long ii = lo; ii <= hi; ++ii) {
                    long long jj = ii;
                    if (jj < 0 || jj >= (long long)m) {
                        if (!periodic) continue;
                        jj = jj < 0 ? jj + (long long)m : jj - (long long)m;
                    }
                    const double u = a[row * rstride + (size_t)jj * estride];
                    v = take_max[q] ? (u > v ? u : v) : (u < v ? u : v);
                }
                o[row * rstride + i * estride] = v;
            }
    }
}

/* Per cell: the mean count of the 3 x 3 cells around it (s->ens_rho: the density chi sees,
 * smoothed so that chi of a count fluctuation does not bias the rate; fewer cells at a wall),
 * and over its contact window the largest count W_c, the largest ens_rho and the velocity
 * bounds (s->ens_w, s->ens_vb: rho max, min vx, max vx, min vy, max vy). s->ens_tmp holds
 * 12 nc doubles: six arrays of nc, and the same after the pass along x. */
static void ens_bounds(vg_dsmc *s, const step_view *w)
{
    const size_t nc = s->nc, ncx = s->ncx, ncy = s->ncy;
    double *raw = s->ens_tmp, *xs = s->ens_tmp + 6 * nc;
    for (size_t c = 0; c < nc; ++c) {
        const uint32_t p0 = w->start[c], p1 = w->start[c + 1];
        double xlo = INFINITY, xhi = -INFINITY, ylo = INFINITY, yhi = -INFINITY;
        for (uint32_t p = p0; p < p1; ++p) {
            xlo = w->vx[p] < xlo ? w->vx[p] : xlo;
            xhi = w->vx[p] > xhi ? w->vx[p] : xhi;
            ylo = w->vy[p] < ylo ? w->vy[p] : ylo;
            yhi = w->vy[p] > yhi ? w->vy[p] : yhi;
        }
        raw[c] = (double)(p1 - p0);
        raw[2 * nc + c] = xlo;
        raw[3 * nc + c] = xhi;
        raw[4 * nc + c] = ylo;
        raw[5 * nc + c] = yhi;
    }
    for (size_t iy = 0; iy < ncy; ++iy)
        for (size_t ix = 0; ix < ncx; ++ix) {
            double sum = 0.0, k = 0.0;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    long long jx = (long long)ix + dx, jy = (long long)iy + dy;
                    if (s->periodic) {
                        jx = (jx + (long long)ncx) % (long long)ncx;
                        jy = (jy + (long long)ncy) % (long long)ncy;
                    } else if (jx < 0 || jy < 0 || jx >= (long long)ncx || jy >= (long long)ncy) {
                        continue;
                    }
                    sum += raw[(size_t)jy * ncx + (size_t)jx];
                    k += 1.0;
                }
            s->ens_rho[iy * ncx + ix] = raw[nc + iy * ncx + ix] = sum / k;
        }
    /* a contact point lies within sigma of a point of the cell: 1 + floor(sigma / side) cells */
    const int rx = 1 + (int)floor(s->ens_sigma * s->inv_dx);
    const int ry = 1 + (int)floor(s->ens_sigma * s->inv_dy);
    static const int take[6] = {1, 1, 0, 1, 0, 1};
    ens_filter(raw, xs, ncx, ncy, ncx, 1, rx, s->periodic, 6, take); /* along x: rows */
    ens_filter(xs, raw, ncy, ncx, 1, ncx, ry, s->periodic, 6, take); /* along y: columns */
    for (size_t c = 0; c < nc; ++c) {
        s->ens_w[c] = (uint32_t)raw[c];
        for (int q = 0; q < 5; ++q)
            s->ens_vb[5 * c + (size_t)q] = raw[(size_t)(q + 1) * nc + c];
    }
}

/* The step's Enskog collisions, all cells in order; sums per block into s->ens_*. */
static void ens_pass(vg_dsmc *s, const step_view *w)
{
    ens_bounds(s, w);
    memset(s->ens_diss, 0, s->n_blocks * sizeof *s->ens_diss);
    memset(s->ens_coll, 0, s->n_blocks * sizeof *s->ens_coll);
    memset(s->ens_cand, 0, s->n_blocks * sizeof *s->ens_cand);
    double *restrict X = w->x, *restrict Y = w->y, *restrict VX = w->vx, *restrict VY = w->vy;
    const double sig = s->ens_sigma, lx = s->lx, ly = s->ly, h = s->half1pa, nu1 = s->ens_nu1;
    const double coef = VG_PI * s->coef;
    const int periodic = s->periodic;
    double vir = 0.0;
    for (size_t c = 0; c < s->nc; ++c) {
        const uint32_t n1 = ens_count(w, (uint32_t)c), wn = s->ens_w[c];
        if (n1 == 0 || wn == 0) continue;
        const double *vb = s->ens_vb + 5 * c + 1;
        double gm = sqrt((vb[1] - vb[0]) * (vb[1] - vb[0]) + (vb[3] - vb[2]) * (vb[3] - vb[2]));
        if (!(gm > 0.0)) continue; /* one particle in the window, or equal velocities */
        const double chim = vg_dsmc_chi(nu1 * s->ens_vb[5 * c]);
        double m = coef * (double)n1 * (double)wn * chim * gm + s->rem[c];
        const uint64_t ncand = (uint64_t)(int64_t)m;
        s->rem[c] = m - (double)ncand;
        if (ncand == 0) continue;
        vg_rng r = stream_at(s->seed, VG_DSMC_TAG_ENSK | (uint64_t)c, w->step);
        const uint32_t p0 = w->start[c];
        double bound = chim * gm * (double)wn, diss = 0.0, vc = 0.0;
        uint64_t coll = 0;
        for (uint64_t t = 0; t < ncand; ++t) {
            const uint32_t i = p0 + vg_rng_below_i(&r, n1);
            /* sigma_hat uniform on the circle: a point of the square [-1, 1]^2 inside the unit
             * disc (and not at its centre), normalised; no sine or cosine */
            double cs, sn, r2;
            do {
                cs = ((double)vg_rng_u32_i(&r) + 0.5) * (2.0 / 4294967296.0) - 1.0;
                sn = ((double)vg_rng_u32_i(&r) + 0.5) * (2.0 / 4294967296.0) - 1.0;
                r2 = cs * cs + sn * sn;
            } while (r2 > 1.0 || r2 < 1e-12);
            const double inv = 1.0 / sqrt(r2);
            cs *= inv;
            sn *= inv;
            const uint32_t wu = vg_rng_u32_i(&r);
            double px = X[i] + sig * cs, py = Y[i] + sig * sn;
            if (periodic) {
                px = px < 0.0 ? px + lx : (px >= lx ? px - lx : px);
                py = py < 0.0 ? py + ly : (py >= ly ? py - ly : py);
            } else if (px < 0.0 || px > lx || py < 0.0 || py > ly) {
                continue; /* the contact point is beyond a wall: no partner */
            }
            const uint32_t c2 = vg_dsmc_cell_of_(s, px, py);
            const uint32_t n2 = c2 == c ? n1 - 1 : ens_count(w, c2);
            if (n2 == 0) continue;
            uint32_t j = w->start[c2] + vg_rng_below_i(&r, n2);
            if (c2 == c && j >= i) ++j;
            const double gn = (VX[i] - VX[j]) * cs + (VY[i] - VY[j]) * sn;
            if (!(gn > 0.0)) continue;
            double mx = X[i] + 0.5 * sig * cs, my = Y[i] + 0.5 * sig * sn;
            if (periodic) {
                mx = mx < 0.0 ? mx + lx : (mx >= lx ? mx - lx : mx);
                my = my < 0.0 ? my + ly : (my >= ly ? my - ly : my);
            }
            const uint32_t cm = vg_dsmc_cell_of_(s, mx, my);
            const double want = vg_dsmc_chi(nu1 * s->ens_rho[cm]) * gn * (double)n2;
            if (want > bound)
                bound = want; /* faster than the bound: accept, raise it (Bird) */
            else if ((double)wu * (1.0 / 4294967296.0) * bound >= want)
                continue;
            const double d = h * gn;
            VX[i] -= d * cs;
            VY[i] -= d * sn;
            VX[j] += d * cs;
            VY[j] += d * sn;
            diss += gn * gn;
            vc += d;
            ++coll;
        }
        const size_t b = c / VG_DSMC_BLOCK;
        s->ens_diss[b] += s->diss_k * diss;
        s->ens_coll[b] += coll;
        s->ens_cand[b] += ncand;
        if (s->fol_coll) s->fol_coll[c] += coll;
        vir += vc;
    }
    s->virial += sig * vir;
}

/* Collisions in the cells of block b, then streaming of their particles (stream_cell). */
VG_NOINLINE static void block_collide_move(vg_dsmc *s, const step_view *w, size_t b, range_ctx *rc)
{
    block_acc acc;
    memset(&acc, 0, sizeof acc);
    const int ens = s->ens_w != NULL;
    if (ens) { /* the step's collisions were made by ens_pass */
        acc.diss = s->ens_diss[b];
        acc.coll = s->ens_coll[b];
        acc.cand = s->ens_cand[b];
    }
    const size_t c0 = b * VG_DSMC_BLOCK;
    const size_t c1 = c0 + VG_DSMC_BLOCK < s->nc ? c0 + VG_DSMC_BLOCK : s->nc;
    const uint32_t *start = w->start;
    const size_t chi = (size_t)rc->clo + rc->span;
    if (b == 0 && s->n_fine > 0) { /* the fine pass's sums (fine_pass), one block's worth */
        acc.diss += s->fine_acc.diss;
        acc.coll += s->fine_acc.coll;
        acc.cand += s->fine_acc.cand;
        vg_wall_ledger_add(&acc.wall, &s->fine_acc.wall);
    }
    const sub_step whole = {s->coef, s->dt, 0, 0}, file_only = {s->coef, 0.0, 0, 0};
    /* occupancy per step in units of 2^-VG_DSMC_LV_MAX (local sub-steps, choose_cell_levels) */
    const int occ_shift = s->cell_lv ? VG_DSMC_LV_MAX : 0;
    for (size_t c = c0; c < c1; ++c) {
        const size_t p0 = start[c], p1 = c + 1 < chi ? start[c + 1] : rc->end;
        if (s->cell_lv && s->cell_lv[c] > 0) {
            /* a fine cell: its particles have made the step in fine_pass; file them */
            stream_cell(s, w, rc, p0, p1, &file_only, &acc);
            continue;
        }
        const uint64_t coll0 = acc.coll;
        if (!ens)
            collide_cell(s, w, c, p0, (uint32_t)(p1 - p0), rc->sidx, rc->scnt, rc->lmap, &whole,
                         &acc);
        if (s->fol_coll) {
            s->fol_coll[c] += acc.coll - coll0;
            s->fol_occ[c] += (uint64_t)(p1 - p0) << occ_shift;
        }
        stream_cell(s, w, rc, p0, p1, &whole, &acc);
    }
    s->blk_diss[w->blk + b] = acc.diss;
    s->blk_coll[w->blk + b] = acc.coll;
    s->blk_cand[w->blk + b] = acc.cand;
    s->blk_wall[w->blk + b] = acc.wall;
}

/* Slot of the first particle, in the order of @p start, of the range that starts at block
 * thr_block[t] (start[nc] = n if none is left). */
static inline uint32_t range_first(const vg_dsmc *s, const uint32_t *start, int t)
{
    const size_t c = s->thr_block[t] * VG_DSMC_BLOCK;
    return start[c < s->nc ? c : s->nc];
}

/* Position in the order of the cells (slot less the gaps before it) of the first particle of
 * range u in order k of @p w; n for u = n_threads. */
static inline uint32_t range_pos(const vg_dsmc *s, const step_view *w, int u)
{
    if (u >= s->n_threads) return (uint32_t)s->n;
    return range_first(s, w->start, u) - (uint32_t)u * w->gin;
}

/* Number of particles of range u in order k of @p w. */
static inline uint32_t range_count(const vg_dsmc *s, const step_view *w, int u)
{
    return range_pos(s, w, u + 1) - range_pos(s, w, u);
}

/*
 * Splits the blocks among nt ranges, contiguous and ordered, range t getting about the
 * fraction ranges[t].share of the particles (the split only affects speed, never results).
 * The shares follow the measured speed of each range over the previous run_chunk (up to
 * VG_DSMC_CHUNK steps): a range that took longer per particle gets fewer particles. This balances
 * cores of unequal speed (a shared or virtualised machine, a core busy with interrupts) and unequal
 * work per particle (dense regions collide more), which a split by particle count alone cannot.
 */
static void partition(vg_dsmc *s, int nt)
{
    /* nt <= 1024 (vg_dsmc_new). */
    if (nt > 1) {
        double sum = 0.0, rate[1024];
        int known = 1;
        for (int t = 0; t < nt; ++t) {
            const double np =
                (double)(range_first(s, s->start, t + 1) - range_first(s, s->start, t));
            if (!(s->ranges[t].busy > 0.0) || np < 1.0) known = 0;
            rate[t] = known ? np / s->ranges[t].busy : 0.0;
            sum += rate[t];
        }
        for (int t = 0; t < nt; ++t) {
            double f = known && sum > 0.0 ? rate[t] / sum : 1.0 / nt;
            if (!(s->ranges[t].share > 0.0)) s->ranges[t].share = 1.0 / nt;
            /* Damped update: the timing is noisy; never below a tenth of even. */
            s->ranges[t].share = 0.75 * s->ranges[t].share + 0.25 * f;
            if (s->ranges[t].share < 0.1 / nt) s->ranges[t].share = 0.1 / nt;
        }
    }
    const size_t nb = s->n_blocks;
    double cum = 0.0, tot = 0.0;
    for (int t = 0; t < nt; ++t)
        tot += nt > 1 ? s->ranges[t].share : 1.0;
    size_t b = 0;
    s->thr_block[0] = 0;
    for (int t = 1; t < nt; ++t) {
        cum += s->ranges[t - 1].share;
        const double target = (double)s->n * cum / tot;
        /* First block end at or past the target, then the nearer of it and the one before. */
        while (b < nb) {
            size_t cend = (b + 1) * VG_DSMC_BLOCK < s->nc ? (b + 1) * VG_DSMC_BLOCK : s->nc;
            if ((double)s->start[cend] >= target) {
                if ((double)s->start[cend] - target < target - (double)s->start[b * VG_DSMC_BLOCK])
                    ++b;
                break;
            }
            ++b;
        }
        /* every range keeps a block (nt <= n_blocks, vg_dsmc_new): a range without cells would
         * read the first slot of the next order while its neighbour's sort writes it */
        const size_t lo = s->thr_block[t - 1] + 1, hi = nb - (size_t)(nt - t);
        b = b < lo ? lo : (b > hi ? hi : b);
        s->thr_block[t] = b;
    }
    s->thr_block[nt] = nb;
}

/* First cell of range t and the number of its cells. */
static inline void range_cells(const vg_dsmc *s, int t, uint32_t *clo, uint32_t *span)
{
    size_t c0 = s->thr_block[t] * VG_DSMC_BLOCK, c1 = s->thr_block[t + 1] * VG_DSMC_BLOCK;
    if (c0 > s->nc) c0 = s->nc;
    if (c1 > s->nc) c1 = s->nc;
    *clo = (uint32_t)c0;
    *span = (uint32_t)(c1 - c0);
}

/* Copies an emigrant record to slot d of the target arrays. */
static inline void put_emig(const step_view *w, const vg_dsmc_emig *e, uint32_t d)
{
    w->x2[d] = e->x;
    w->y2[d] = e->y;
    w->vx2[d] = e->vx;
    w->vy2[d] = e->vy;
}

/*
 * Phase 2 of range v: the stable counting sort by new cell of the old order, restricted to
 * the cells of v. The old order is the sequence of ranges, so within a new cell the
 * particles of range 0 come first, then those of range 1, ...; the particles of range u
 * entering a cell of v are the records of u's emigrant list, in old order.
 *
 * Everything v reads that another thread wrote is packed in those lists: the number of
 * particles in cells before v's (its base) is the stayers of the ranges before v plus every
 * emigrant going there, and the immigrants of each own cell are counted from the lists.
 * Then start2 and a cursor per own cell are built, and the particles are written in old
 * order: immigrants from ranges before v, v's own stayers (cursor + rank), immigrants from
 * ranges after v. Each line of the target arrays is so written by one thread only, and no
 * thread touches another's particle arrays: reading the particles that crossed a range
 * boundary in place made those lines travel between the cores' caches twice a step, which
 * cost as much as the whole scatter at N = 1e4. Returns the slot after v's last particle in
 * order k + 1 (start2[clo + span] where no gap follows).
 */
VG_NOINLINE static uint32_t sort_range(vg_dsmc *s, const step_view *w, int v)
{
    const size_t nv = (size_t)s->n_threads;
    uint32_t clo, span;
    range_cells(s, v, &clo, &span);
    const uint32_t chi = clo + span;
    uint32_t *restrict cur = s->off + (size_t)v * s->nc_pad;
    const uint32_t *restrict h = s->hist + (size_t)v * s->nc_pad;
    uint32_t base = 0;
    for (size_t c = clo; c < chi; ++c)
        cur[c] = 0;
    for (size_t u = 0; u < nv; ++u) {
        if (u == (size_t)v) {
            /* Own emigrants never stay in the own span: only their count below it matters,
             * kept during streaming (the list itself went to memory, stream_f64). */
            base += s->ranges[v].nlow[w->par];
            continue;
        }
        const uint32_t f0 = range_first(s, w->start, (int)u), ne = s->ranges[u].ne[w->par];
        const vg_dsmc_emig *restrict em = w->emig + f0;
        if (u < (size_t)v) base += range_count(s, w, (int)u) - ne;
        for (uint32_t k = 0; k < ne; ++k) {
            const uint32_t c = em[k].cell;
            if (c < clo)
                ++base;
            else if (c < chi)
                ++cur[c]; /* u != v: own emigrants are never in the own span */
        }
    }
    uint32_t *restrict start2 = w->start2;
    base += (uint32_t)v * w->gout; /* positions to slots of order k + 1 */
    for (size_t c = clo; c < chi; ++c) {
        start2[c] = base;
        base += cur[c] + h[c];
        cur[c] = start2[c];
    }
    for (size_t u = 0; u < (size_t)v; ++u) {
        const vg_dsmc_emig *restrict em = w->emig + range_first(s, w->start, (int)u);
        for (uint32_t k = 0, ne = s->ranges[u].ne[w->par]; k < ne; ++k)
            if (em[k].cell - clo < span) put_emig(w, em + k, cur[em[k].cell]++);
    }
    /* Emigrants are filed under the sink entry chi, one past the range's cells, whose cursor
     * points into a page of the range's own beyond all particle slots: the loop copies them
     * there instead of branching over them (one misprediction per emigrant: 2.6 us a step of
     * 9.6 per range at N = 1e4; the comparison cost one thread 2 % too). */
    cur[chi] = (uint32_t)(s->sink + (size_t)v * VG_DSMC_GAP);
    const size_t i0 = range_first(s, w->start, v), i1 = i0 + range_count(s, w, v);
    const uint32_t *restrict cell = w->cell, *restrict rank = w->rank;
    const double *restrict X = w->x, *restrict Y = w->y, *restrict VX = w->vx, *restrict VY = w->vy;
    double *restrict X2 = w->x2, *restrict Y2 = w->y2, *restrict VX2 = w->vx2,
                     *restrict VY2 = w->vy2;
    for (size_t i = i0; i < i1; ++i) {
        const uint32_t c = cell[i];    /* an own cell, or the sink */
        uint32_t d = cur[c] + rank[i]; /* no store-to-load chain through cur */
        X2[d] = X[i];
        Y2[d] = Y[i];
        VX2[d] = VX[i];
        VY2[d] = VY[i];
    }
    if (v + 1 < (int)nv) {
        for (size_t c = clo; c < chi; ++c)
            cur[c] += h[c];
        for (size_t u = (size_t)v + 1; u < nv; ++u) {
            const vg_dsmc_emig *restrict em = w->emig + range_first(s, w->start, (int)u);
            for (uint32_t k = 0, ne = s->ranges[u].ne[w->par]; k < ne; ++k)
                if (em[k].cell - clo < span) put_emig(w, em + k, cur[em[k].cell]++);
        }
    }
    return base;
}

/* The arrays of step @p k of a call of @p nsteps steps (k = 0: the current order in s), with
 * @p gap slots per range index in the orders inside the call. */
static step_view view_of(const vg_dsmc *s, uint64_t k, uint64_t nsteps, uint32_t gap)
{
    const int odd = (int)(k & 1);
    step_view w;
    w.x = odd ? s->x2 : s->x;
    w.y = odd ? s->y2 : s->y;
    w.vx = odd ? s->vx2 : s->vx;
    w.vy = odd ? s->vy2 : s->vy;
    w.x2 = odd ? s->x : s->x2;
    w.y2 = odd ? s->y : s->y2;
    w.vx2 = odd ? s->vx : s->vx2;
    w.vy2 = odd ? s->vy : s->vy2;
    w.start = odd ? s->start2 : s->start;
    w.start2 = odd ? s->start : s->start2;
    w.cell = s->cell[odd];
    w.rank = s->rank[odd];
    w.emig = s->emig[odd];
    w.par = odd;
    w.gin = k > 0 ? gap : 0;
    w.gout = k + 1 < nsteps ? gap : 0;
    w.blk = odd ? s->n_blocks : 0;
    w.step = s->step + k;
    return w;
}

/*
 * The meeting of the threads between the two phases of a step. OpenMP's barrier (libgomp) makes a
 * futex system call at every barrier, sleeper or not (the last thread to arrive wakes the
 * others); in a virtual machine a system call costs about 1.1 us, 1.4 % of a two-thread step at
 * N = 1e4, and a one-thread region pays it too. So: no barrier for one thread; for at most one
 * thread per processor, a counting spin barrier (C11 atomics; the last to arrive resets the count
 * and publishes the next generation, with release ordering, so that the others see every write
 * of phase 1) whose waiters give the processor up after about 4096 spins, for a machine busier
 * than the thread count says; with more threads than processors, where a spinning waiter would
 * keep the thread it waits for off the processor, OpenMP's barrier.
 */
static void step_barrier(vg_dsmc *s, int nt, int spin)
{
    if (nt <= 1) return;
    if (!spin) {
#ifdef _OPENMP
#pragma omp barrier
#endif
        return;
    }
    const unsigned gen = atomic_load_explicit(&s->bar_gen, memory_order_relaxed);
    if (atomic_fetch_add_explicit(&s->bar_count, 1u, memory_order_acq_rel) + 1u == (unsigned)nt) {
        atomic_store_explicit(&s->bar_count, 0u, memory_order_relaxed);
        atomic_store_explicit(&s->bar_gen, gen + 1u, memory_order_release);
        return;
    }
    for (unsigned k = 0; atomic_load_explicit(&s->bar_gen, memory_order_acquire) == gen; ++k) {
        if (k < 4096u)
            spin_pause();
        else
            sched_yield();
    }
}

/* The phase-time record of range @p v in step @p step, or NULL if none is being kept
 * (vg_dsmc_profile). Only the range's own thread writes it. */
static inline vg_dsmc_phase_times *profile_record(const vg_dsmc *s, uint64_t step, int v)
{
    if (!s->prof) return NULL;
    const uint64_t r = (step - s->prof_step0) * (uint64_t)s->n_threads + (uint64_t)v;
    return r < s->prof_cap ? s->prof + r : NULL;
}

/* Adds the block sums of one step to the totals, in block order: thread-count independent. */
static void add_block_sums(vg_dsmc *s, const step_view *w)
{
    double diss = 0.0;
    vg_wall_ledger l = {0.0, 0.0, 0};
    for (size_t b = w->blk; b < w->blk + s->n_blocks; ++b) {
        diss += s->blk_diss[b];
        s->collisions += s->blk_coll[b];
        s->candidates += s->blk_cand[b];
        vg_wall_ledger_add(&l, &s->blk_wall[b]);
    }
    s->dissipated += diss;
    vg_wall_ledger_add(&s->ledger, &l);
}

/*
 * Local sub-steps (vg_dsmc_config.dt_follow without Enskog collisions; docs/dsmc.md
 * "Resolution that follows the state"), run by one thread between two barriers before phase 1.
 * The fine cells (level j >= 1) and their particles make the whole step here, in 2^J sub-steps
 * of dt / 2^J (J the largest level): a cell at level j collides at every 2^(J - j)-th sub-step
 * with the coefficient of a step of dt / 2^j, and after every sub-step all of the fine particles
 * move and are sorted again among the fine cells, so that each collides with the particles of
 * the cell it is in at that moment (a particle that leaves the fine cells flies freely until
 * the step ends, as every particle of a coarse cell does). Then they go back to the slots they
 * came from, and phase 1 files them under their new cells without moving them (block_collide_move);
 * the coarse cells collide and move in phase 1 as in a plain step. The particles are gathered in
 * the order of the cells and the pass is serial, so the result does not depend on the threads.
 * Random words: a fine cell at level j uses, at its sub-step k', the blocks from k' 2^(31 - j) of
 * its stream at this step (collide_cell); a particle's thermal wall at fine sub-step k, the blocks
 * from k 2^(32 - J) of its wall stream.
 */
static void fine_pass(vg_dsmc *s, const step_view *w)
{
    block_acc acc;
    memset(&acc, 0, sizeof acc);
    const size_t nf = s->n_fine;
    const uint32_t J = s->lv_now, K = (uint32_t)1 << J;
    uint32_t *restrict cnt = s->fcnt, *restrict cnt2 = s->fcnt2;
    double *X = s->fx, *Y = s->fy, *VX = s->fvx, *VY = s->fvy;
    double *X2 = s->fx2, *Y2 = s->fy2, *VX2 = s->fvx2, *VY2 = s->fvy2;
    uint32_t *slot = s->fslot, *id = s->fid, *slot2 = s->fslot2, *id2 = s->fid2;
    uint32_t *restrict bk = s->fbk;
    /* gather the fine cells' particles, in the order of the cells */
    size_t m = 0;
    for (int v = 0; v < s->n_threads; ++v) {
        uint32_t clo, span;
        range_cells(s, v, &clo, &span);
        const uint32_t shift = (uint32_t)v * w->gin;
        for (uint32_t c = clo; c < clo + span; ++c) {
            const int32_t f = s->fine_of[c];
            if (f < 0) continue;
            const uint32_t p0 = w->start[c];
            const uint32_t p1 = c + 1 < clo + span ? w->start[c + 1] : s->ranges[v].end;
            cnt[f] = (uint32_t)m;
            for (uint32_t p = p0; p < p1; ++p, ++m) {
                X[m] = w->x[p];
                Y[m] = w->y[p];
                VX[m] = w->vx[p];
                VY[m] = w->vy[p];
                slot[m] = p;
                id[m] = p - shift;
            }
        }
    }
    const size_t nfp = m;
    cnt[nf] = cnt[nf + 1] = (uint32_t)nfp; /* bucket nf: particles outside the fine cells */
    const double dt = ldexp(s->dt, -(int)J), lx = s->lx, ly = s->ly;
    for (uint32_t k = 0;; ++k) {
        step_view fw = *w;
        fw.x = X;
        fw.y = Y;
        fw.vx = VX;
        fw.vy = VY;
        for (size_t f = 0; f < nf; ++f) {
            const uint32_t c = s->fine_cells[f], j = s->cell_lv[c];
            if (k & ((1u << (J - j)) - 1u)) continue; /* not one of the cell's sub-steps */
            const sub_step ss = {ldexp(s->coef, -(int)j), 0.0, (uint64_t)(k >> (J - j)) << (31 - j),
                                 0};
            const uint32_t a = cnt[f], n_c = cnt[f + 1] - a;
            const uint64_t coll0 = acc.coll;
            collide_cell(s, &fw, c, a, n_c, s->sub_idx, s->sub_cnt, s->lev_map, &ss, &acc);
            s->fol_coll[c] += acc.coll - coll0;
            s->fol_occ[c] += (uint64_t)n_c << (VG_DSMC_LV_MAX - j);
        }
        const sub_step sw = {0.0, dt, 0, (uint64_t)k << (32 - J)};
        for (size_t i = 0; i < nfp; ++i) {
            if (s->periodic) {
                X[i] = wrap(X[i] + VX[i] * dt, lx);
                Y[i] = wrap(Y[i] + VY[i] * dt, ly);
            } else {
                const double xn = X[i] + VX[i] * dt, yn = Y[i] + VY[i] * dt;
                if (xn >= 0.0 && xn <= lx && yn >= 0.0 && yn <= ly) {
                    X[i] = xn;
                    Y[i] = yn;
                } else {
                    move_walls(s, &fw, i, id[i], &sw, &acc);
                }
            }
            const int32_t f = s->fine_of[vg_dsmc_cell_of_(s, X[i], Y[i])];
            bk[i] = f < 0 ? (uint32_t)nf : (uint32_t)f;
        }
        if (k + 1 == K) break;
        /* stable counting sort by bucket into the second set */
        memset(cnt2, 0, (nf + 2) * sizeof *cnt2);
        for (size_t i = 0; i < nfp; ++i)
            ++cnt2[bk[i] + 1];
        for (size_t f = 0; f <= nf; ++f)
            cnt2[f + 1] += cnt2[f];
        memcpy(cnt, cnt2, (nf + 2) * sizeof *cnt);
        for (size_t i = 0; i < nfp; ++i) {
            const uint32_t d = cnt2[bk[i]]++;
            X2[d] = X[i];
            Y2[d] = Y[i];
            VX2[d] = VX[i];
            VY2[d] = VY[i];
            slot2[d] = slot[i];
            id2[d] = id[i];
        }
        double *tp;
        uint32_t *up;
        tp = X, X = X2, X2 = tp;
        tp = Y, Y = Y2, Y2 = tp;
        tp = VX, VX = VX2, VX2 = tp;
        tp = VY, VY = VY2, VY2 = tp;
        up = slot, slot = slot2, slot2 = up;
        up = id, id = id2, id2 = up;
    }
    /* back to the slots they came from (the same set of slots: phase 1 files them) */
    for (size_t i = 0; i < nfp; ++i) {
        const uint32_t p = slot[i];
        w->x[p] = X[i];
        w->y[p] = Y[i];
        w->vx[p] = VX[i];
        w->vy[p] = VY[i];
    }
    s->fine_acc.diss = acc.diss;
    s->fine_acc.coll = acc.coll;
    s->fine_acc.cand = acc.cand;
    s->fine_acc.wall = acc.wall;
}

/*
 * @p nsteps steps (>= 1) with one partition of the cells: one parallel region, and one
 * barrier per step, between phase 1 (collide and stream each range, list its emigrants)
 * and phase 2 (sort each range). No barrier is needed after phase 2: the next step's
 * phase 1 of a range touches only what that range wrote itself (its cells, their particles
 * in the new order, its histogram, and its end, which phase 2 returns), and everything
 * another range may still read (the old order, the emigrant lists, the scratch arrays and
 * block sums) alternates between two copies; a range can get two steps ahead of another
 * only through a barrier, which it cannot pass alone. Thread 0 adds each step's block sums
 * to the totals in phase 2 (the next writer of those sums is behind the next barrier).
 *
 * The orders between the first and the last of the chunk leave s->gap free slots before the
 * particles of each range after the first (range v's slots are its positions plus v gaps):
 * the last lines of one range and the first of the next then lie a page apart, so that the
 * two cores neither share a cache line there nor prefetch each other's lines (1.02-1.03x at
 * N = 1e4 on two threads, docs/validation-dsmc.md). The chunk's first order is the packed
 * one of the call before, and its last step writes a packed order again, so between calls
 * the particles are the first n slots, in cell order. No gaps if a range has no cells.
 */
static void run_chunk(vg_dsmc *s, uint64_t nsteps)
{
    const size_t nc = s->nc;
    const int nv = s->n_threads; /* work is split into nv ordered ranges ("virtual threads") */
    partition(s, nv);
    s->start[nc] = s->start2[nc] = (uint32_t)s->n;
    uint32_t gap = (uint32_t)s->gap;
    for (int v = 0; v < nv; ++v) {
        uint32_t clo, span;
        range_cells(s, v, &clo, &span);
        s->ranges[v].end = s->start[clo + span];
        s->ranges[v].busy = 0.0;
        if (span == 0) gap = 0;
    }
    const int spin = s->spin_barrier;
#ifdef _OPENMP
#pragma omp parallel num_threads(nv)
#endif
    {
#ifdef _OPENMP
        const int t = omp_get_thread_num(), nt = omp_get_num_threads();
#else
        const int t = 0, nt = 1;
#endif
        for (uint64_t k = 0; k < nsteps; ++k) {
            const step_view w = view_of(s, k, nsteps, gap);
            if (s->n_fine > 0) { /* local sub-steps: every range sorted, then the fine pass */
                step_barrier(s, nt, spin);
                if (t == 0) fine_pass(s, &w);
                step_barrier(s, nt, spin);
            }
            /* Enskog: the step's collisions first, in one pass (one thread, no gaps). */
            if (s->ens_w && t == 0) ens_pass(s, &w);
            /* Phase 1: collide and stream the blocks of each range, listing its emigrants. */
            for (int v = t; v < nv; v += nt) {
                vg_dsmc_range *rg = s->ranges + v;
                const double t0 = clock_now();
                vg_dsmc_phase_times *pr = profile_record(s, w.step, v);
                range_ctx rc;
                range_cells(s, v, &rc.clo, &rc.span);
                rc.end = rg->end;
                rc.h = s->hist + (size_t)v * s->nc_pad;
                memset(rc.h + rc.clo, 0, rc.span * sizeof *rc.h);
                rc.emig = w.emig + range_first(s, w.start, v);
                rc.ne = rc.nlow = 0;
                rc.shift = (uint32_t)v * w.gin;
                rc.sidx = s->sub_idx ? s->sub_idx + (size_t)v * s->n : NULL;
                rc.lmap = s->lev_map + (size_t)v * 2 * s->n;
                rc.scnt = s->sub_cnt
                              ? s->sub_cnt + (size_t)v * (VG_DSMC_SUBMAX * VG_DSMC_SUBMAX + 1)
                              : NULL;
                for (size_t b = s->thr_block[v]; b < s->thr_block[v + 1]; ++b)
                    block_collide_move(s, &w, b, &rc);
                rg->ne[w.par] = rc.ne;
                rg->nlow[w.par] = rc.nlow;
                const double t1 = clock_now();
                rg->busy += t1 - t0;
                if (pr) {
                    pr->step = w.step;
                    pr->range = (uint32_t)v;
                    pr->thread = (uint32_t)t;
                    /* from the range's own entries: the next range's first slot may not be
                     * written yet (no barrier after phase 2) */
                    pr->particles = rc.end - range_first(s, w.start, v);
                    pr->emigrants = rc.ne;
                    pr->collide_start = t0;
                    pr->collide_end = t1;
                }
            }
            stream_fence(); /* the emigrant records, before the barrier publishes them */
            step_barrier(s, nt, spin);
            /* Phase 2: sort each range (the same ranges as in phase 1). */
            for (int v = t; v < nv; v += nt) {
                vg_dsmc_range *rg = s->ranges + v;
                const double t0 = clock_now();
                rg->end = sort_range(s, &w, v);
                const double t1 = clock_now();
                rg->busy += t1 - t0;
                vg_dsmc_phase_times *pr = profile_record(s, w.step, v);
                if (pr) {
                    pr->sort_start = t0;
                    pr->sort_end = t1;
                }
            }
            if (t == 0) add_block_sums(s, &w);
        }
    }
    if (nsteps & 1) {
        double *tp;
        tp = s->x, s->x = s->x2, s->x2 = tp;
        tp = s->y, s->y = s->y2, s->y2 = tp;
        tp = s->vx, s->vx = s->vx2, s->vx2 = tp;
        tp = s->vy, s->vy = s->vy2, s->vy2 = tp;
        uint32_t *sp = s->start;
        s->start = s->start2;
        s->start2 = sp;
    }
    s->step += nsteps;
}

/* Runs @p n sub-steps at the current level. */
static void run_substeps(vg_dsmc *s, uint64_t n)
{
    /* The partition is renewed every VG_DSMC_CHUNK steps from the time each range took. */
    while (n > 0) {
        const uint64_t k = n < VG_DSMC_CHUNK ? n : VG_DSMC_CHUNK;
        run_chunk(s, k);
        n -= k;
    }
}

/* The sub-step level for the next VG_DSMC_FOLLOW steps, from the collisions of the last ones
 * (vg_dsmc_config.dt_follow): a serial pass over the cells' counters, which it clears. */
static void choose_level(vg_dsmc *s)
{
    const double target = 2.5 * s->cfg.dt_frac;
    double pmax = 0.0;
    for (size_t c = 0; c < s->nc; ++c) {
        if (s->fol_coll[c] >= 20) {
            const double p = 2.0 * (double)s->fol_coll[c] / (double)s->fol_occ[c];
            pmax = p > pmax ? p : pmax;
        }
        s->fol_coll[c] = s->fol_occ[c] = 0;
    }
    uint32_t lv = s->level;
    if (pmax > target)
        lv += (uint32_t)ceil(log2(pmax / target));
    else if (lv > 0 && 2.0 * pmax <= target * (2.0 / 3.0))
        --lv;
    if (lv > 20) lv = 20;
    s->level = lv;
    if (lv > s->level_max) s->level_max = lv;
    s->dt = ldexp(s->dt0, -(int)lv);
    s->coef = ldexp(s->coef0, -(int)lv);
}

/*
 * The cells' sub-step levels for the next VG_DSMC_FOLLOW steps (local sub-steps), from the
 * collisions of the last ones: each cell wants the level at which its collisions per particle
 * and sub-step, p, are at most 2.5 dt_frac (counted once it had 20 collisions), and keeps its
 * level while p > 2.5 dt_frac / 3 (it drops one level a window below that), the rule of
 * choose_level per cell; then each cell takes the largest wish of the 3 x 3 cells around it,
 * so that a dense region moving by a cell within the window finds its cells at its level.
 */
static void choose_cell_levels(vg_dsmc *s)
{
    const double target = 2.5 * s->cfg.dt_frac;
    uint8_t *want = s->lv_want, *lv = s->cell_lv;
    for (size_t c = 0; c < s->nc; ++c) {
        /* collisions per particle and step (fol_occ counts particle-steps in 2^-LV_MAX) */
        const double occ = ldexp((double)s->fol_occ[c], -VG_DSMC_LV_MAX);
        const double p = occ > 0.0 ? 2.0 * (double)s->fol_coll[c] / occ : 0.0;
        uint32_t j = 0;
        if (s->fol_coll[c] >= 20 && p > target) j = (uint32_t)ceil(log2(p / target));
        if (lv[c] > 0) {
            const uint32_t keep =
                2.0 * ldexp(p, -(int)lv[c]) > target * (2.0 / 3.0) ? lv[c] : lv[c] - 1u;
            j = keep > j ? keep : j;
        }
        want[c] = (uint8_t)(j > VG_DSMC_LV_MAX ? VG_DSMC_LV_MAX : j);
        s->fol_coll[c] = s->fol_occ[c] = 0;
    }
    const long long ncx = (long long)s->ncx, ncy = (long long)s->ncy;
    for (long long iy = 0; iy < ncy; ++iy)
        for (long long ix = 0; ix < ncx; ++ix) {
            uint32_t m = 0;
            for (long long dy = -1; dy <= 1; ++dy)
                for (long long dx = -1; dx <= 1; ++dx) {
                    long long jx = ix + dx, jy = iy + dy;
                    if (s->periodic) {
                        jx = (jx + ncx) % ncx;
                        jy = (jy + ncy) % ncy;
                    } else if (jx < 0 || jy < 0 || jx >= ncx || jy >= ncy) {
                        continue;
                    }
                    const uint32_t q = want[jy * ncx + jx];
                    m = q > m ? q : m;
                }
            lv[iy * ncx + ix] = (uint8_t)m;
        }
    vg_dsmc_fine_cells_(s);
}

void vg_dsmc_fine_cells_(vg_dsmc *s)
{
    uint32_t top = 0;
    size_t nf = 0;
    for (size_t c = 0; c < s->nc; ++c) {
        const uint32_t l = s->cell_lv[c];
        top = l > top ? l : top;
        s->fine_of[c] = l > 0 ? (int32_t)nf : -1;
        if (l > 0) s->fine_cells[nf++] = (uint32_t)c;
    }
    s->n_fine = nf;
    s->lv_now = top;
    if (top > s->level_max) s->level_max = top;
}

vg_status vg_dsmc_advance(vg_dsmc *s, uint64_t nsteps)
{
    if (s->cell_lv) { /* local sub-steps: every step is one step of the box */
        if (nsteps > UINT32_MAX || s->step + nsteps > UINT32_MAX)
            return VG_FAIL(VG_ESTATE, "DSMC step limit 2^32 - 1 reached");
        while (nsteps > 0) {
            if (s->nominal % VG_DSMC_FOLLOW == 0 && s->nominal > 0) choose_cell_levels(s);
            const uint64_t left = VG_DSMC_FOLLOW - s->nominal % VG_DSMC_FOLLOW;
            const uint64_t k = nsteps < left ? nsteps : left;
            run_substeps(s, k);
            s->nominal += k;
            nsteps -= k;
        }
        return VG_OK;
    }
    if (!s->fol_coll) {
        if (nsteps > UINT32_MAX || s->step + nsteps > UINT32_MAX)
            return VG_FAIL(VG_ESTATE, "DSMC step limit 2^32 - 1 reached");
        run_substeps(s, nsteps);
        s->nominal += nsteps;
        return VG_OK;
    }
    while (nsteps > 0) {
        /* at each boundary once, before its first step (so also after a restart there) */
        if (s->nominal % VG_DSMC_FOLLOW == 0 && s->nominal > 0) choose_level(s);
        const uint64_t left = VG_DSMC_FOLLOW - s->nominal % VG_DSMC_FOLLOW;
        const uint64_t k = nsteps < left ? nsteps : left, sub = k << s->level;
        if (s->step + sub > UINT32_MAX)
            return VG_FAIL(VG_ESTATE, "DSMC step limit 2^32 - 1 reached (sub-steps)");
        run_substeps(s, sub);
        s->nominal += k;
        nsteps -= k;
    }
    return VG_OK;
}

vg_status vg_dsmc_step(vg_dsmc *s)
{
    return vg_dsmc_advance(s, 1);
}
