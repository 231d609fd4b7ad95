/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file rng.h
 * Counter-based random streams on Random123's Philox4x32-10.
 *
 * A number is a pure function of (key = seed, stream id, counter): there is no
 * hidden generator state, streams never overlap, and a checkpoint only needs
 * the (plain-data) struct. Engines derive stream ids from the work item
 * (particle, cell, sweep point) and never from the thread id, so results do
 * not depend on the number of threads.
 */
#ifndef VIBROGAS_RNG_H
#define VIBROGAS_RNG_H

#include <stdint.h>

#include "vibrogas/checkpoint.h"
#include "vibrogas/core.h"

#ifdef __cplusplus
extern "C" {
#endif

/** One stream. Plain data: copy it, save it, compare it. */
typedef struct vg_rng {
    uint64_t seed;    /**< Philox key. */
    uint64_t stream;  /**< Stream id (high 64 bits of the Philox counter). */
    uint64_t counter; /**< Block counter (low 64 bits); each block gives 4 x 32 bits. */
    uint32_t buf[4];  /**< Current block. */
    uint32_t used;    /**< Words of buf already consumed (4 = empty). */
} vg_rng;

/** Starts stream @p stream of @p seed at counter 0. */
VG_API void vg_rng_init(vg_rng *r, uint64_t seed, uint64_t stream);
/** Jumps to block @p counter of the same stream (discards the current block). */
VG_API void vg_rng_seek(vg_rng *r, uint64_t counter);
/** Next 32 random bits. */
VG_API uint32_t vg_rng_u32(vg_rng *r);
/** Uniform double in [0, 1) with 53 random bits. */
VG_API double vg_rng_uniform(vg_rng *r);
/** Uniform double in (0, 1] (safe for log). */
VG_API double vg_rng_uniform_pos(vg_rng *r);
/** Standard normal deviate (Box-Muller on two uniforms; uses 4 words). */
VG_API double vg_rng_normal(vg_rng *r);
/** Uniform integer in [0, n) without modulo bias (n > 0). */
VG_API uint32_t vg_rng_below(vg_rng *r, uint32_t n);
/** Checkpoint record @p tag holding @p n streams (44 bytes each: seed, stream, counter, the
 *  current block and the words used of it). */
VG_API vg_status vg_rng_save_to(const vg_rng *r, size_t n, vg_ckpt_writer *w, uint32_t tag);
/** Restores exactly @p n streams from a record of vg_rng_save_to (VG_EFORMAT otherwise). */
VG_API vg_status vg_rng_load_from(vg_rng *r, size_t n, vg_ckpt_reader *rd, uint32_t tag);
/** Draws a non-zero seed from the operating system's entropy (for seed = 0). */
VG_API uint64_t vg_rng_entropy_seed(void);

/** Raw Philox4x32-10 block: out = philox(ctr, key), for known-answer tests. */
VG_API void vg_rng_philox(const uint32_t ctr[4], const uint32_t key[2], uint32_t out[4]);

#ifdef __cplusplus
}
#endif
#endif
