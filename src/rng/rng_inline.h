/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Inline versions of the vg_rng draws for engine hot loops (same streams as rng.c). */
#ifndef VIBROGAS_RNG_INLINE_H
#define VIBROGAS_RNG_INLINE_H

#include <math.h>

#include <Random123/philox.h>

#include "vibrogas/rng.h"

/* Block @p ctr of stream @p stream of @p seed: the four words a vg_rng at that counter yields. */
static inline void vg_rng_block_i(uint64_t seed, uint64_t stream, uint64_t ctr, uint32_t out[4])
{
    philox4x32_ctr_t c = {
        {(uint32_t)ctr, (uint32_t)(ctr >> 32), (uint32_t)stream, (uint32_t)(stream >> 32)}};
    philox4x32_key_t k = {{(uint32_t)seed, (uint32_t)(seed >> 32)}};
    philox4x32_ctr_t o = philox4x32(c, k);
    out[0] = o.v[0];
    out[1] = o.v[1];
    out[2] = o.v[2];
    out[3] = o.v[3];
}

static inline void vg_rng_refill_(vg_rng *r)
{
    vg_rng_block_i(r->seed, r->stream, r->counter, r->buf);
    r->counter++;
    r->used = 0;
}

static inline uint32_t vg_rng_u32_i(vg_rng *r)
{
    if (r->used >= 4) vg_rng_refill_(r);
    return r->buf[r->used++];
}

/* [0, 1) with 53 bits. */
static inline double vg_rng_uniform_i(vg_rng *r)
{
    uint64_t hi = vg_rng_u32_i(r) >> 5, lo = vg_rng_u32_i(r) >> 6;
    return ((double)hi * 67108864.0 + (double)lo) * (1.0 / 9007199254740992.0);
}

/* (0, 1]. */
static inline double vg_rng_uniform_pos_i(vg_rng *r)
{
    return 1.0 - vg_rng_uniform_i(r);
}

static inline double vg_rng_normal_i(vg_rng *r)
{
    double u1 = vg_rng_uniform_pos_i(r), u2 = vg_rng_uniform_i(r);
    return sqrt(-2.0 * log(u1)) * cos(2.0 * 3.14159265358979323846 * u2);
}

/* Lemire's nearly divisionless bounded integer, exact (no bias). */
static inline uint32_t vg_rng_below_i(vg_rng *r, uint32_t n)
{
    uint64_t m = (uint64_t)vg_rng_u32_i(r) * n;
    uint32_t l = (uint32_t)m;
    if (l < n) {
        uint32_t t = (uint32_t)(-n) % n;
        while (l < t) {
            m = (uint64_t)vg_rng_u32_i(r) * n;
            l = (uint32_t)m;
        }
    }
    return (uint32_t)(m >> 32);
}

#endif
