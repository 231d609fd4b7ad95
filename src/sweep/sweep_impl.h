/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private interface of the sweep module: one particle engine behind a common face. */
#ifndef VG_SWEEP_IMPL_H
#define VG_SWEEP_IMPL_H

#include "vibrogas/sample.h"
#include "vibrogas/sweep.h"

#include "vibrogas/checkpoint.h"
#include "vibrogas/engine.h"
#include "vibrogas/order.h"

/* The engine of case @p c (validated here; engines.c). */
vg_status sweep_engine_new(const vg_sweep_case *c, vg_engine **out);
/* Replaces *e by the engine of the same kind in @p r (a checkpoint of the same case). */
vg_status sweep_engine_load(vg_engine **e, vg_ckpt_reader *r);

/*
 * Finished case: if DIR/result.vgck exists, fills *res from it and sets *found.
 * A file of another case or a corrupted one is an error (VG_EINVAL, VG_EFORMAT;
 * the file is left as it was).
 */
vg_status sweep_result_load(const char *dir, const vg_sweep_case *c, vg_sweep_result *res,
                            int *found);
/* Writes DIR/result.vgck atomically and removes DIR/case.vgck. */
vg_status sweep_result_save(const char *dir, const vg_sweep_case *c, const vg_sweep_result *res);

/* State of a case between blocks: what sweep.c needs to continue exactly. */
typedef struct sweep_blocks {
    double t;     /* time reached (end of the last block) */
    double **raw; /* raw sampler sums of each block */
    size_t n_raw, cap_raw, raw_len;
    uint64_t per_block; /* snapshots per block */
} sweep_blocks;

/* Writes DIR/case.vgck atomically: the case, the engine, the blocks. */
vg_status sweep_case_save(const char *dir, const vg_sweep_case *c, const vg_engine *e,
                          const vg_order *ord, const sweep_blocks *b);
/*
 * Interrupted case: if DIR/case.vgck exists, restores the engine, the blocks
 * (re-added to @p ord through @p blk and @p cnt, scratch of the case's grid)
 * and sets *found. Another case's or a corrupted file is an error.
 */
vg_status sweep_case_load(const char *dir, const vg_sweep_case *c, vg_engine **e, vg_order *ord,
                          vg_sample *blk, double *cnt, sweep_blocks *b, int *found);

#endif
