/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Event calendar of the MD engine: a binary heap for the current time bucket, O(1) bucket lists. */
#include <math.h>
#include <stdlib.h>

#include "edmd_impl.h"

vg_status vg_cal_init(vg_cal *c, uint32_t n, uint32_t nb)
{
    *c = (vg_cal){0};
    c->n = n;
    c->nb = nb ? nb : 1;
    /* Zeroed: checkpoints write these arrays whole, unused entries and padding included. */
    c->e = calloc((size_t)n, sizeof *c->e);
    c->heap = calloc((size_t)n + 2, sizeof *c->heap);
    c->head = malloc(((size_t)c->nb + 1) * sizeof *c->head);
    if (!c->e || !c->heap || !c->head) {
        vg_cal_clear(c);
        return VG_FAIL(VG_ENOMEM, "event calendar for %u particles", (unsigned)n);
    }
    vg_cal_reset(c, 0.0, 1.0);
    return VG_OK;
}

void vg_cal_clear(vg_cal *c)
{
    free(c->e);
    free(c->heap);
    free(c->head);
    *c = (vg_cal){0};
}

void vg_cal_reset(vg_cal *c, double t0, double w)
{
    for (uint32_t i = 0; i < c->n; ++i)
        c->e[i].loc = CAL_NONE;
    for (uint32_t b = 0; b <= c->nb; ++b)
        c->head[b] = CAL_NONE;
    c->n_heap = 0;
    c->n_in_slots = 0;
    c->t0 = t0;
    c->w = w > 0 ? w : 1.0;
    c->cur = 0;
    c->cur_slot = 0;
}

uint32_t vg_cal_size(const vg_cal *c)
{
    uint32_t k = 0;
    for (uint32_t i = 0; i < c->n; ++i)
        k += c->e[i].loc != CAL_NONE;
    return k;
}

vg_status vg_cal_check(const vg_cal *c)
{
    if (c->n_heap > c->n)
        return VG_FAIL(VG_EPHYS, "calendar heap holds %u of %u ids", (unsigned)c->n_heap,
                       (unsigned)c->n);
    for (uint32_t k = 1; k <= c->n_heap; ++k) {
        uint32_t id = c->heap[k].id;
        if (id >= c->n || c->e[id].loc != k)
            return VG_FAIL(VG_EPHYS, "calendar heap slot %u is inconsistent", (unsigned)k);
        if (k > 1 && c->heap[k >> 1].t > c->heap[k].t)
            return VG_FAIL(VG_EPHYS, "calendar heap order broken at slot %u", (unsigned)k);
    }
    /* Every listed id is reached exactly once from its bucket head with consistent links. */
    uint32_t listed = 0, in_slots = 0;
    for (uint32_t b = 0; b <= c->nb; ++b) {
        uint32_t prev = CAL_NONE;
        for (uint32_t id = c->head[b]; id != CAL_NONE; id = c->e[id].next) {
            if (id >= c->n || c->e[id].loc != CAL_IN_LIST || c->e[id].bucket != b ||
                c->e[id].prev != prev || ++listed > c->n)
                return VG_FAIL(VG_EPHYS, "calendar bucket list %u is inconsistent", (unsigned)b);
            in_slots += b < c->nb;
            prev = id;
        }
    }
    uint32_t want_listed = 0;
    for (uint32_t i = 0; i < c->n; ++i) {
        uint32_t loc = c->e[i].loc;
        if (loc == CAL_IN_LIST)
            want_listed++;
        else if (loc != CAL_NONE && (loc == 0 || loc > c->n_heap))
            return VG_FAIL(VG_EPHYS, "calendar entry %u has an invalid position", (unsigned)i);
    }
    if (listed != want_listed || in_slots != c->n_in_slots)
        return VG_FAIL(VG_EPHYS, "calendar lists hold %u ids (%u in buckets), entries say %u (%u)",
                       (unsigned)listed, (unsigned)in_slots, (unsigned)want_listed,
                       (unsigned)c->n_in_slots);
    if (!(c->w > 0) || !isfinite(c->w) || !isfinite(c->t0))
        return VG_FAIL(VG_EPHYS, "calendar bucket width %g or origin %g invalid", c->w, c->t0);
    return VG_OK;
}

/* --- heap (1-based implicit binary heap of (key, id)) ----------------------------------------- */

static void sift_up(vg_cal *c, uint32_t k)
{
    cal_node x = c->heap[k];
    while (k > 1 && c->heap[k >> 1].t > x.t) {
        c->heap[k] = c->heap[k >> 1];
        c->e[c->heap[k].id].loc = k;
        k >>= 1;
    }
    c->heap[k] = x;
    c->e[x.id].loc = k;
}

static void sift_down(vg_cal *c, uint32_t k)
{
    cal_node x = c->heap[k];
    uint32_t n = c->n_heap;
    for (;;) {
        uint32_t l = k << 1;
        if (l > n) break;
        /* the smaller child, without a branch (slot n + 1 exists: the array has n + 2) */
        l += (l < n) & (c->heap[l + 1].t < c->heap[l].t);
        if (!(c->heap[l].t < x.t)) break;
        c->heap[k] = c->heap[l];
        c->e[c->heap[k].id].loc = k;
        k = l;
    }
    c->heap[k] = x;
    c->e[x.id].loc = k;
}

static void heap_push(vg_cal *c, uint32_t id, double t)
{
    uint32_t k = ++c->n_heap;
    c->heap[k].t = t;
    c->heap[k].id = id;
    sift_up(c, k);
}

static void heap_remove(vg_cal *c, uint32_t k)
{
    uint32_t last = c->n_heap--;
    if (k != last) {
        double told = c->heap[k].t;
        c->heap[k] = c->heap[last];
        c->e[c->heap[k].id].loc = k;
        if (c->heap[k].t < told)
            sift_up(c, k);
        else
            sift_down(c, k);
    }
}

/* --- buckets -------------------------------------------------------------------------------- */

/* Absolute bucket index of time t (saturating; times before t0 go to bucket 0). */
static uint64_t bucket_of(const vg_cal *c, double t)
{
    double b = floor((t - c->t0) / c->w);
    if (!(b > 0)) return 0;
    if (b > 1.8e19) return UINT64_MAX;
    return (uint64_t)b;
}

static void list_push(vg_cal *c, uint32_t b, uint32_t id)
{
    uint32_t h = c->head[b];
    c->e[id].next = h;
    c->e[id].prev = CAL_NONE;
    if (h != CAL_NONE) c->e[h].prev = id;
    c->head[b] = id;
    c->e[id].bucket = b;
    c->e[id].loc = CAL_IN_LIST;
    if (b != c->nb) c->n_in_slots++;
}

static void list_remove(vg_cal *c, uint32_t id)
{
    uint32_t b = c->e[id].bucket, nx = c->e[id].next, pv = c->e[id].prev;
    if (pv != CAL_NONE)
        c->e[pv].next = nx;
    else
        c->head[b] = nx;
    if (nx != CAL_NONE) c->e[nx].prev = pv;
    c->e[id].loc = CAL_NONE;
    if (b != c->nb) c->n_in_slots--;
}

/* Files id (absent) with key t in bucket b = bucket_of(c, t): heap if in the current bucket or
 * earlier, else its bucket. */
static void place_at(vg_cal *c, uint32_t id, double t, uint64_t b)
{
    if (b <= c->cur)
        heap_push(c, id, t);
    else if (b - c->cur < c->nb) {
        /* slot b mod nb, from the current bucket's slot without a division */
        uint32_t slot = c->cur_slot + (uint32_t)(b - c->cur);
        list_push(c, slot >= c->nb ? slot - c->nb : slot, id);
    } else
        list_push(c, c->nb, id);
}

/* Files id (absent) by its key. */
static void place(vg_cal *c, uint32_t id)
{
    double t = c->e[id].key;
    place_at(c, id, t, bucket_of(c, t));
}

void vg_cal_set(vg_cal *c, uint32_t id, double t)
{
    uint32_t l = c->e[id].loc;
    c->e[id].key = t;
    const uint64_t b = bucket_of(c, t); /* once: the division is on every event's path */
    if (l != CAL_NONE && l != CAL_IN_LIST) {
        if (b <= c->cur) { /* stays in the heap: move it */
            double told = c->heap[l].t;
            c->heap[l].t = t;
            if (t < told)
                sift_up(c, l);
            else
                sift_down(c, l);
            return;
        }
        heap_remove(c, l);
        c->e[id].loc = CAL_NONE;
    } else if (l == CAL_IN_LIST) {
        list_remove(c, id);
    }
    place_at(c, id, t, b);
}

/* Moves the overflow list's entries that now fall inside the window into buckets or the heap. */
static void refile_overflow(vg_cal *c)
{
    uint32_t i = c->head[c->nb];
    c->head[c->nb] = CAL_NONE;
    while (i != CAL_NONE) {
        uint32_t nx = c->e[i].next;
        c->e[i].loc = CAL_NONE;
        place(c, i);
        i = nx;
    }
}

/* Advances the current bucket until the heap is non-empty (or everything is empty). */
static void refill(vg_cal *c)
{
    int force = 0;
    while (c->n_heap == 0) {
        if (c->n_in_slots == 0) {
            /* No bucket holds anything: jump straight to the earliest overflow key. */
            uint32_t h = c->head[c->nb];
            if (h == CAL_NONE) return; /* calendar empty */
            double tmin = INFINITY;
            for (uint32_t i = h; i != CAL_NONE; i = c->e[i].next)
                tmin = fmin(tmin, c->e[i].key);
            if (!isfinite(tmin)) return; /* only never-happening events left */
            uint64_t b = bucket_of(c, tmin);
            if (b > c->cur + 1) {
                c->cur = b - 1;
                c->cur_slot = (uint32_t)(c->cur % c->nb);
            }
            force = 1;
        }
        c->cur++;
        c->cur_slot = c->cur_slot + 1 == c->nb ? 0 : c->cur_slot + 1;
        /* Each time the window has moved on by a full cycle, re-file the overflow. */
        if (c->cur_slot == 0 || force) {
            refile_overflow(c);
            force = 0;
        }
        uint32_t b = c->cur_slot;
        uint32_t i = c->head[b];
        c->head[b] = CAL_NONE;
        while (i != CAL_NONE) {
            uint32_t nx = c->e[i].next;
            c->e[i].loc = CAL_NONE;
            c->n_in_slots--;
            heap_push(c, i, c->e[i].key);
            i = nx;
        }
    }
}

uint32_t vg_cal_top(vg_cal *c, double *t)
{
    if (c->n_heap == 0) refill(c);
    if (c->n_heap == 0) {
        *t = INFINITY;
        return CAL_NONE;
    }
    *t = c->heap[1].t;
    return c->heap[1].id;
}
