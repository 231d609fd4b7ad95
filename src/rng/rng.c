/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Counter-based random streams (Random123 Philox4x32-10). */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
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

/* --- checkpoint records (checkpoint.h container) ------------------------------------------ */

#define RNG_BYTES 44u /* seed, stream, counter (3 x 8), buf (4 x 4), used (4) */

vg_status vg_rng_save_to(const vg_rng *r, size_t n, vg_ckpt_writer *w, uint32_t tag)
{
    if (n > SIZE_MAX / RNG_BYTES) return VG_FAIL(VG_ENOMEM, "checkpoint record too large");
    unsigned char *b = malloc(n ? n * RNG_BYTES : 1);
    if (!b) return VG_FAIL(VG_ENOMEM, "random-stream checkpoint of %zu streams", n);
    for (size_t i = 0; i < n; ++i) {
        unsigned char *p = b + i * RNG_BYTES;
        memcpy(p, &r[i].seed, 8);
        memcpy(p + 8, &r[i].stream, 8);
        memcpy(p + 16, &r[i].counter, 8);
        memcpy(p + 24, r[i].buf, 16);
        memcpy(p + 40, &r[i].used, 4);
    }
    vg_status st = vg_ckpt_add(w, tag, b, n * RNG_BYTES);
    free(b);
    return st;
}

vg_status vg_rng_load_from(vg_rng *r, size_t n, vg_ckpt_reader *rd, uint32_t tag)
{
    const void *data;
    size_t have;
    vg_status rc = vg_ckpt_find(rd, tag, &data, &have);
    if (rc != VG_OK) return rc;
    char tn[5];
    vg_ckpt_tag_name(tag, tn);
    if (n > SIZE_MAX / RNG_BYTES || have != n * RNG_BYTES)
        return VG_FAIL(VG_EFORMAT, "checkpoint '%s': record '%s' has %zu bytes, expected %zu",
                       vg_ckpt_reader_name(rd), tn, have, n * RNG_BYTES);
    const unsigned char *b = data;
    for (size_t i = 0; i < n; ++i) {
        uint32_t used;
        memcpy(&used, b + i * RNG_BYTES + 40, 4);
        if (used > 4)
            return VG_FAIL(VG_EFORMAT, "checkpoint '%s': record '%s': bad random stream state",
                           vg_ckpt_reader_name(rd), tn);
    }
    for (size_t i = 0; i < n; ++i, b += RNG_BYTES) {
        memcpy(&r[i].seed, b, 8);
        memcpy(&r[i].stream, b + 8, 8);
        memcpy(&r[i].counter, b + 16, 8);
        memcpy(r[i].buf, b + 24, 16);
        memcpy(&r[i].used, b + 40, 4);
    }
    return VG_OK;
}
