/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Philox known answers (Random123's kat_vectors) and the statistics of the draws. */
#include <math.h>

#include "vg_test.h"
#include "vibrogas/rng.h"

int main(void)
{
    gsl_set_error_handler_off();
    /* Random123 1.14 examples/kat_vectors, philox4x32 10 rounds. */
    struct {
        uint32_t ctr[4], key[2], out[4];
    } kat[] = {
        {{0, 0, 0, 0}, {0, 0}, {0x6627e8d5u, 0xe169c58du, 0xbc57ac4cu, 0x9b00dbd8u}},
        {{0xffffffffu, 0xffffffffu, 0xffffffffu, 0xffffffffu},
         {0xffffffffu, 0xffffffffu},
         {0x408f276du, 0x41c83b0eu, 0xa20bc7c6u, 0x6d5451fdu}},
        {{0x243f6a88u, 0x85a308d3u, 0x13198a2eu, 0x03707344u},
         {0xa4093822u, 0x299f31d0u},
         {0xd16cfe09u, 0x94fdccebu, 0x5001e420u, 0x24126ea1u}},
    };
    for (int t = 0; t < 3; ++t) {
        uint32_t out[4];
        vg_rng_philox(kat[t].ctr, kat[t].key, out);
        int ok = 1;
        for (int i = 0; i < 4; ++i)
            ok &= out[i] == kat[t].out[i];
        vg_test(ok, "Philox4x32-10 known-answer vector %d", t);
    }

    /* Same (seed, stream) gives the same sequence; another stream differs. */
    vg_rng a, b, c;
    vg_rng_init(&a, 12345, 7);
    vg_rng_init(&b, 12345, 7);
    vg_rng_init(&c, 12345, 8);
    int same = 1, diff = 0;
    for (int i = 0; i < 1000; ++i) {
        uint32_t x = vg_rng_u32(&a), y = vg_rng_u32(&b), z = vg_rng_u32(&c);
        same &= x == y;
        diff += x != z;
    }
    vg_test(same, "same seed and stream reproduce");
    vg_test(diff > 990, "different streams differ (%d of 1000)", diff);

    /* Seek: block k of a stream is reachable directly. */
    vg_rng_init(&a, 99, 3);
    for (int i = 0; i < 40; ++i)
        vg_rng_u32(&a);
    uint32_t want = vg_rng_u32(&a); /* word 40 = block 10, word 0 */
    vg_rng_init(&b, 99, 3);
    vg_rng_seek(&b, 10);
    vg_test_int(vg_rng_u32(&b), want, "seek to block 10");

    /* Moments of uniform and normal draws: errors well inside 5 standard errors. */
    const int n = 1000000;
    double s1 = 0, s2 = 0, g1 = 0, g2 = 0, g4 = 0, umin = 1, upmin = 1;
    vg_rng_init(&a, 2024, 1);
    for (int i = 0; i < n; ++i) {
        double u = vg_rng_uniform(&a);
        double up = vg_rng_uniform_pos(&a);
        double g = vg_rng_normal(&a);
        s1 += u;
        s2 += u * u;
        g1 += g;
        g2 += g * g;
        g4 += g * g * g * g;
        umin = u < umin ? u : umin;
        upmin = up < upmin ? up : upmin;
    }
    vg_test_abs(s1 / n, 0.5, 5 * sqrt(1.0 / 12 / n), "uniform mean");
    vg_test_abs(s2 / n, 1.0 / 3, 5 * sqrt(4.0 / 45 / n), "uniform second moment");
    vg_test(umin >= 0.0 && upmin > 0.0, "uniform in [0,1), uniform_pos in (0,1]");
    vg_test_abs(g1 / n, 0.0, 5 / sqrt(n), "normal mean");
    vg_test_abs(g2 / n, 1.0, 5 * sqrt(2.0 / n), "normal variance");
    vg_test_abs(g4 / n, 3.0, 5 * sqrt(96.0 / n), "normal fourth moment");

    /* Bounded integers: uniform over 7 values (chi-square, 6 dof, 99.99% < 27.9). */
    long cnt[7] = {0};
    for (int i = 0; i < 700000; ++i)
        cnt[vg_rng_below(&a, 7)]++;
    double chi2 = 0;
    for (int k = 0; k < 7; ++k)
        chi2 += (cnt[k] - 100000.0) * (cnt[k] - 100000.0) / 100000.0;
    vg_test(chi2 < 27.9, "vg_rng_below(7) chi-square %.2f < 27.9", chi2);
    vg_test(vg_rng_entropy_seed() != 0, "entropy seed is non-zero");
    return vg_test_summary("test_rng");
}
