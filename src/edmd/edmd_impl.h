/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private interface of the event-driven MD engine: the event calendar and the particle record. */
#ifndef VIBROGAS_EDMD_IMPL_H
#define VIBROGAS_EDMD_IMPL_H

#include <stddef.h>
#include <stdint.h>

#include "../rng/rng_inline.h"
#include "vibrogas/edmd.h"

/* ---------------------------------------------------------------------------------------------
 * Event calendar: one key (event time) per id 0..n-1, smallest key first.
 *
 * Two levels, after Paul (2007) and Smallenburg (2022): keys earlier than the end of the
 * current bucket live in a small binary heap; later keys sit in unsorted time buckets of width
 * w (intrusive doubly linked lists, O(1) insert/remove), and keys beyond the last bucket in an
 * overflow list. When the heap runs dry the next bucket is poured into it. With w chosen so
 * that a bucket holds a few dozen events, every operation is amortised O(1) and the heap
 * stays in cache. The pop order depends on the keys only (ties aside), never on w or nb, so
 * the dynamics do not depend on the calendar's tuning.
 * ------------------------------------------------------------------------------------------- */
typedef struct cal_node {
    double t;
    uint32_t id;
} cal_node;

/* Per-id record, one cache access per id: key, where it is, list links. */
typedef struct cal_entry {
    double key;    /* key */
    uint32_t loc;  /* heap position, CAL_IN_LIST or CAL_NONE */
    uint32_t next; /* bucket list links */
    uint32_t prev;
    uint32_t bucket; /* bucket index of a listed id (nb = overflow) */
} cal_entry;

typedef struct vg_cal {
    uint32_t n;     /* number of ids */
    cal_entry *e;   /* per id */
    cal_node *heap; /* binary heap of the current window */
    uint32_t n_heap;
    uint32_t *head;      /* nb + 1 list heads (last one = overflow) */
    uint32_t nb;         /* number of buckets (>= 1) */
    uint32_t n_in_slots; /* ids in the nb bucket lists (overflow not counted) */
    double w;            /* bucket width */
    double t0;           /* time origin of bucket 0 */
    uint64_t cur; /* absolute index of the current bucket: keys with index <= cur are in the heap */
    uint32_t cur_slot; /* cur % nb */
} vg_cal;

#define CAL_NONE    UINT32_MAX
#define CAL_IN_LIST (UINT32_MAX - 1)

/* Allocates for n ids with nb buckets; all ids start absent. VG_ENOMEM. */
vg_status vg_cal_init(vg_cal *c, uint32_t n, uint32_t nb);
void vg_cal_clear(vg_cal *c);
/* Empties the calendar and restarts the buckets at time t0 with width w (> 0). */
void vg_cal_reset(vg_cal *c, double t0, double w);
/* Inserts id with key t, or moves it to key t if present. */
void vg_cal_set(vg_cal *c, uint32_t id, double t);
/* Id with the smallest key (CAL_NONE if empty); the key in *t. Does not remove it. */
uint32_t vg_cal_top(vg_cal *c, double *t);
/* Number of ids present. */
uint32_t vg_cal_size(const vg_cal *c);
/* Structural check of a calendar (heap positions and order, list links, buckets, counts), for
 * states read from checkpoints: VG_EPHYS with a message on the first inconsistency. O(n + nb). */
vg_status vg_cal_check(const vg_cal *c);

/* ---------------------------------------------------------------------------------------------
 * Particle records. Lubachevsky's lazy positions: (x, y) is the position at the particle's own
 * time t; between events the particle moves on a straight line. The hot record (one 64-byte
 * cache line) holds what a neighbour's pair scan reads; the event record holds the particle's
 * earliest predicted collision ("candidate": time, partner, partner's counter at prediction
 * time) and its earliest own event (cell crossing or wall). Its calendar key is the earlier.
 * ------------------------------------------------------------------------------------------- */
enum {
    EV_NONE = 0,
    EV_CROSS_XM,
    EV_CROSS_XP,
    EV_CROSS_YM,
    EV_CROSS_YP, /* cell crossings (periodic wrap included) */
    EV_WALL_X0,
    EV_WALL_XL,
    EV_WALL_Y0,
    EV_WALL_YL /* wall contacts at sigma/2 from a wall */
};

typedef struct edmd_particle {
    double x, y, vx, vy, t; /* position at own time t, velocity */
    uint32_t next, prev;    /* intrusive cell list */
    uint32_t count;         /* changes whenever the velocity changes */
    uint32_t cell;          /* cell index */
    uint16_t rapid;         /* consecutive collisions closer than collapse_dt (collapse watch) */
    uint8_t own_type;       /* EV_* of the own event */
    uint8_t pad_[5];
} edmd_particle;
_Static_assert(sizeof(edmd_particle) == 64, "hot particle record is one cache line");

typedef struct edmd_cold {
    double t_cand;       /* candidate collision time (INFINITY if none) */
    double t_own;        /* crossing or wall time */
    double t_last;       /* time of the last pair collision (TC model, collapse watch) */
    uint32_t cand;       /* candidate partner */
    uint32_t cand_count; /* partner's counter when predicted */
} edmd_cold;

/* From this many disks on the records no longer fit in cache: the automatic renumbering in
 * cell order (vg_edmd_config.reorder) and the scans' prefetches (big) start here. */
#define VG_EDMD_BIG_N 32768u

/* The simulation (src/edmd/edmd.c; edmd_ckpt.c saves and restores it). */
struct vg_edmd {
    vg_edmd_config cfg;
    uint32_t n;
    edmd_particle *p;  /* hot records (64-byte aligned) */
    edmd_cold *c;      /* event records */
    uint32_t *head;    /* first particle of each cell */
    uint32_t ncx, ncy; /* cells along x and y */
    uint64_t ncx_inv;  /* 2^64 / ncx rounded up (cell_xy; 0 when ncx = 1) */
    double cwx, cwy;   /* cell sides */
    double lx, ly;
    double lo_x, hi_x, lo_y, hi_y; /* range of disk centres (walls) */
    int periodic;
    int reorder; /* renumber in cell order at each sync */
    int big;     /* N >= VG_EDMD_BIG_N: the records do not fit in cache (scans prefetch) */
    int simd;    /* full re-predictions two pairs per instruction (SSE2; 0: scalar, for tests) */
    vg_cal cal;
    double now;  /* dynamics clock: time of the last event (local; absolute = t_base + now) */
    double view; /* time that state queries report (>= now; set by run_until) */
    double t_base;
    uint64_t next_sync;
    vg_rng rng_wall; /* thermal wall draws (stream 1) */
    vg_edmd_stats st;
    vg_status failed; /* sticky error after collapse or overlap */
};

/* Sets s->ncx_inv from s->ncx. */
static inline void edmd_set_cell_inv(struct vg_edmd *s)
{
    s->ncx_inv = s->ncx > 1 ? UINT64_MAX / s->ncx + 1 : 0;
}

/*
 * Column and row of cell index c (row-major, c = cy ncx + cx) without an integer division,
 * on every scan and crossing (about 2 % of the run at nu = 0.01): q = floor(M c / 2^64) with M =
 * ceil(2^64 / ncx) is exact for every 32-bit c and divisor (Lemire, Kaser and Kurz, Softw. Pract.
 * Exp. 49, 2019).
 */
static inline void cell_xy(const struct vg_edmd *s, uint32_t c, uint32_t *cx, uint32_t *cy)
{
    if (s->ncx == 1) {
        *cx = 0;
        *cy = c;
        return;
    }
    __extension__ typedef unsigned __int128 u128;
    uint32_t q = (uint32_t)(((u128)s->ncx_inv * c) >> 64);
    *cy = q;
    *cx = c - q * s->ncx;
}

#endif
