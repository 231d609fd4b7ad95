/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Counter-based random streams (Random123 Philox4x32-10). */
#include <stdio.h>
#include <time.h>
#include <unistd.h>

#include "rng_inline.h"

void vg_rng_init(vg_rng *r, uint64_t seed, uint64_t stream)
{
    r->seed = seed;
    r->stream = stream;
    r->counter = 0;
    r->used = 4;
    r->buf[0] = r->buf[1] = r->buf[2] = r->buf[3] = 0;
}

void vg_rng_seek(vg_rng *r, uint64_t counter)
{
    r->counter = counter;
    r->used = 4;
}

uint32_t vg_rng_u32(vg_rng *r)
{
    return vg_rng_u32_i(r);
}

double vg_rng_uniform(vg_rng *r)
{
    return vg_rng_uniform_i(r);
}

double vg_rng_uniform_pos(vg_rng *r)
{
    return vg_rng_uniform_pos_i(r);
}

double vg_rng_normal(vg_rng *r)
{
    return vg_rng_normal_i(r);
}

uint32_t vg_rng_below(vg_rng *r, uint32_t n)
{
    return vg_rng_below_i(r, n);
}

void vg_rng_philox(const uint32_t ctr[4], const uint32_t key[2], uint32_t out[4])
{
    philox4x32_ctr_t c = {{ctr[0], ctr[1], ctr[2], ctr[3]}};
    philox4x32_key_t k = {{key[0], key[1]}};
    philox4x32_ctr_t o = philox4x32(c, k);
    for (int i = 0; i < 4; ++i)
        out[i] = o.v[i];
}

uint64_t vg_rng_entropy_seed(void)
{
    uint64_t s = 0;
    FILE *fp = fopen("/dev/urandom", "rb");
    if (fp) {
        if (fread(&s, sizeof s, 1, fp) != 1) s = 0;
        fclose(fp);
    }
    if (s == 0) {
        struct timespec ts;
        clock_gettime(CLOCK_REALTIME, &ts);
        s = ((uint64_t)ts.tv_sec * 1000000007ull) ^ (uint64_t)ts.tv_nsec ^
            ((uint64_t)getpid() << 32);
    }
    return s ? s : 1;
}
