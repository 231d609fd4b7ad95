/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private state of the DSMC engine, shared by dsmc.c (set-up, queries) and step.c (kernel). */
#ifndef VIBROGAS_DSMC_IMPL_H
#define VIBROGAS_DSMC_IMPL_H

#include <math.h>
#include <stdatomic.h>
#include <stddef.h>
#include <stdint.h>

#include "vibrogas/dsmc.h"
#include "vibrogas/walls.h"

/* Cells per reduction block: per-block partial sums are combined in block order,
 * so floating-point totals do not depend on how blocks are shared among threads. */
#define VG_DSMC_BLOCK 16

/* Steps run with one partition of the cells (and one parallel region) at most. */
#define VG_DSMC_CHUNK 16

/* Random stream ids: tag in the top byte, work item (cell or particle index) below.
 * The Philox counter is (step << 32) + block number within the step. */
#define VG_DSMC_TAG_INIT ((uint64_t)1 << 56)
#define VG_DSMC_TAG_COLL ((uint64_t)2 << 56)
#define VG_DSMC_TAG_WALL ((uint64_t)3 << 56)
#define VG_DSMC_TAG_ENSK ((uint64_t)4 << 56)

/* Free particle slots left between the ranges of two threads inside vg_dsmc_advance (4 KiB of
 * doubles, one page: no cache line and no prefetched page then holds particles of two threads;
 * step.c, run_chunk). */
#define VG_DSMC_GAP ((size_t)512)

/* Largest particle count (slot indices and cell counts are 32-bit; the gaps and the sink
 * pages of up to 1024 ranges after the particles need fewer than 2^20 more slots). */
#define VG_DSMC_MAX_PARTICLES ((size_t)UINT32_MAX - ((size_t)1 << 20))

/* Largest number of sub-cells per side of a cell (vg_dsmc_config.subcells). */
#define VG_DSMC_SUBMAX 64

/* A particle that leaves the cell range of its thread in a step, copied out by that thread
 * so that the thread owning its new cell reads one packed record instead of six arrays
 * (lines the owner writes again in the next step). */
typedef struct vg_dsmc_emig {
    double x, y, vx, vy;
    uint32_t cell, pad;
} vg_dsmc_emig;

/* Per-range scheduling state, one cache line each (written by its thread only). */
typedef struct vg_dsmc_range {
    _Alignas(64) double share; /* fraction of the particles the range gets (sum 1) */
    double busy;               /* seconds the range took in the last call's steps (0: unknown) */
    uint32_t ne[2];            /* length of its emigrant list, per step parity */
    uint32_t nlow[2];          /* how many of those go to cells before the range's */
    uint32_t end;              /* end of its particles in the current order */
} vg_dsmc_range;

struct vg_dsmc {
    vg_dsmc_config cfg; /* as given */
    vg_dsmc_info info;  /* resolved */
    int periodic;
    vg_wall_config wall;
    size_t n, nc, ncx, ncy, n_blocks;
    size_t nc_pad; /* stride of the per-range rows of hist and off (whole cache lines) */
    size_t gap;    /* VG_DSMC_GAP, or 0 where the slots would cost too much memory */
    size_t sink;   /* first sink slot of the particle arrays: range v's is sink + v VG_DSMC_GAP */
    int n_threads;
    int spin_barrier; /* at most one thread per processor: run_chunk may spin (step.c) */
    double lx, ly, inv_dx, inv_dy, dt;
    double coef;    /* F_N sigma dt / A_c: candidates = coef N_c (N_c - 1) g_max + remainder */
    double half1pa; /* (1 + alpha) / 2 */
    double diss_k;  /* (1 - alpha^2) / 4 */
    uint64_t seed;

    /* Particles in cell order (structure of arrays) and the scatter target; n + (n_threads - 1)
     * gap slots each, of which the first n hold the particles between calls, then a page per
     * range from slot sink on, where its scatter sends its emigrants' stale copies. */
    double *x, *y, *vx, *vy;
    double *x2, *y2, *vx2, *vy2;
    /* Per step parity (scratch of step k is [k & 1]): */
    uint32_t *cell[2];     /* cell of each particle after the move */
    uint32_t *rank[2];     /* its rank among the particles of its range staying in that range */
    vg_dsmc_emig *emig[2]; /* emigrant records, range t's list at its first particle's slot */
    uint32_t *start;       /* nc + 1 first indices of the cells, current order */
    uint32_t *start2;      /* the same for the order being built */
    uint32_t *hist;    /* n_threads x nc_pad: particles of each range staying in each own cell */
    uint32_t *off;     /* n_threads x nc_pad: immigrant counts, then scatter cursors */
    size_t *thr_block; /* n_threads + 1 block boundaries of the current partition */
    vg_dsmc_range *ranges; /* n_threads per-range slots */

    /* Per-cell collision state (part of the exact state of a run). */
    double *gmax; /* estimate of the largest relative speed */
    double *rem;  /* fractional remainder of the candidate number, in [0, 1) */

    /* Transient sub-cells (vg_dsmc_config.subcells; NULL when off): per range, the indices of
     * a cell's particles grouped by sub-cell (n each) and the sub-cell counts
     * (VG_DSMC_SUBMAX^2 + 1 each). */
    uint32_t *sub_idx, *sub_cnt;
    /* Per range, the crowded-cell majorant's slot -> particle and particle -> slot maps
     * (collide_levels; 2 n each). */
    uint32_t *lev_map;
    double sub_k; /* 2 max(dx, dy) n_cells / N: k = ceil(sub_k N_c) before the caps */

    /* Sub-steps (vg_dsmc_config.dt_follow; NULL when off): per cell, collisions and summed
     * particle counts since the last choice of the level j (sub-steps 2^j per step). */
    uint64_t *fol_coll, *fol_occ;
    uint32_t level, level_max;
    double dt0, coef0; /* dt and coef of a plain step (dt = dt0 / 2^level) */
    /* Local sub-steps (dt_follow without Enskog collisions; NULL otherwise, and then the whole
     * box sub-steps at s->level): per cell its level j_c, the cell's particles colliding and
     * moving in 2^j_c sub-steps of each step (step.c, substep_cell); lv_want is scratch of
     * the choice. level stays 0 then, and lv_now is the largest j_c. */
    uint8_t *cell_lv, *lv_want;
    uint32_t lv_now;
    /* The fine pass of local sub-steps (step.c, fine_pass): per cell its index among the fine
     * cells (level >= 1) or -1, the fine cells in order, and the pass's scratch: the fine
     * particles (n slots each, two sets), their slots and positions in the order of the cells,
     * their buckets, bucket offsets (two sets of nc + 2), and the step's sums. */
    int32_t *fine_of;
    uint32_t *fine_cells;
    size_t n_fine;
    double *fx, *fy, *fvx, *fvy, *fx2, *fy2, *fvx2, *fvy2;
    uint32_t *fslot, *fid, *fslot2, *fid2, *fbk, *fcnt, *fcnt2;
    struct {
        double diss;
        uint64_t coll, cand;
        vg_wall_ledger wall;
    } fine_acc;

    /* Enskog collisions (vg_dsmc_config.enskog_nu > 0; NULL when off; step.c, ens_bounds):
     * per cell the 3 x 3 mean count (ens_rho), and over the cells a contact point of one of its
     * particles can fall in the largest count (ens_w) and ens_vb[5 c ..]: the largest ens_rho,
     * min vx, max vx, min vy, max vy; per block the step's collision sums. */
    uint32_t *ens_w;
    double *ens_vb, *ens_rho, *ens_tmp;
    double *ens_diss;
    uint64_t *ens_coll, *ens_cand;
    double ens_sigma; /* disk diameter in lambda_bar */
    double ens_nu1;   /* area fraction of one particle per cell: nu_bar n_cells / N */
    double virial;    /* cumulative sum of sigma (1 + alpha)/2 |g . sigma_hat| */

    /* Per-block partial sums of one step, 2 x n_blocks (per step parity). */
    double *blk_diss;
    vg_wall_ledger *blk_wall;
    uint64_t *blk_coll, *blk_cand;

    /* Phase-time recording (vg_dsmc_profile): buffer, capacity, first recorded step. */
    vg_dsmc_phase_times *prof;
    size_t prof_cap;
    uint64_t prof_step0;

    /* Cumulative totals (written by thread 0 every step: a cache line of their own). */
    _Alignas(64) uint64_t step; /* sub-steps done: the random streams' step counter */
    uint64_t nominal;           /* steps of length dt0 done (= step without dt_follow) */
    uint64_t collisions, candidates;
    double dissipated;
    vg_wall_ledger ledger;

    /* The spin barrier of run_chunk (step.c), one cache line each. */
    _Alignas(64) atomic_uint bar_count; /* threads arrived */
    _Alignas(64) atomic_uint bar_gen;   /* barriers completed */
};

/* Validates @p cfg and resolves it (particle count, cells, dt, threads) without allocating:
 * what vg_dsmc_new would build. */
vg_status vg_dsmc_resolve_(const vg_dsmc_config *cfg, vg_dsmc_info *out);

/* Counting sort of all particles by their cell[] entries into the x2.. arrays,
 * serial (used once at set-up); swaps the buffers. */
void vg_dsmc_sort_serial_(vg_dsmc *s);

/* The fine cells of local sub-steps from s->cell_lv (fine_of, fine_cells, n_fine, lv_now). */
void vg_dsmc_fine_cells_(vg_dsmc *s);

/* Steps of length dt between two choices of the sub-step level (vg_dsmc_config.dt_follow). */
#define VG_DSMC_FOLLOW 16

/* Largest sub-step level of one cell (local sub-steps): 2^j sub-steps share the random blocks
 * of a step, 2^(31 - j) each for the candidates and for the impact parameters. */
#define VG_DSMC_LV_MAX 10

/* Sub-cells per side of a cell holding @p nc particles (1: collide the whole cell). */
static inline uint32_t vg_dsmc_subcells_(const vg_dsmc *s, double nc)
{
    if (!s->sub_idx || nc < 8.0) return 1;
    double k = ceil(s->sub_k * nc), cap = floor(sqrt(0.5 * nc));
    if (k > cap) k = cap;
    if (k > VG_DSMC_SUBMAX) k = VG_DSMC_SUBMAX;
    return k < 2.0 ? 1 : (uint32_t)k;
}

/* Cell index of a position inside the box. */
static inline uint32_t vg_dsmc_cell_of_(const vg_dsmc *s, double x, double y)
{
    size_t ix = (size_t)(int64_t)(x * s->inv_dx), iy = (size_t)(int64_t)(y * s->inv_dy);
    if (ix >= s->ncx) ix = s->ncx - 1;
    if (iy >= s->ncy) iy = s->ncy - 1;
    return (uint32_t)(iy * s->ncx + ix);
}

#endif
