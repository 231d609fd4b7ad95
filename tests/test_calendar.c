/* SPDX-License-Identifier: GPL-3.0-or-later */
/* MD event calendar: pops come out in key order under random updates, against a brute-force
 * minimum. */
#include <math.h>
#include <stdlib.h>

#include "edmd/edmd_impl.h"
#include "rng/rng_inline.h"
#include "vg_test.h"

/* Brute force: the id with the smallest key among those present (ties: any of them). */
static double brute_min(const double *key, const int *present, uint32_t n)
{
    double m = INFINITY;
    for (uint32_t i = 0; i < n; ++i)
        if (present[i] && key[i] < m) m = key[i];
    return m;
}

/*
 * Event-driven use: pop the earliest id, advance the clock to its key, give it a new key in
 * the future (exponential spread, sometimes far beyond the bucket horizon, sometimes
 * infinite), and move a few random other ids as a collision does. After every pop the key
 * must equal the brute-force minimum and never lie before the clock.
 */
static void run(uint32_t n, uint32_t nb, double w, double far_prob, uint64_t seed)
{
    vg_cal c;
    vg_test_int(vg_cal_init(&c, n, nb), VG_OK, "calendar init n=%u nb=%u", (unsigned)n,
                (unsigned)nb);
    vg_rng r;
    vg_rng_init(&r, seed, 0);
    double *key = malloc(n * sizeof *key);
    int *present = calloc(n, sizeof *present);
    vg_cal_reset(&c, 0.0, w);
    for (uint32_t i = 0; i < n; ++i) {
        key[i] = -log(vg_rng_uniform_pos_i(&r));
        present[i] = 1;
        vg_cal_set(&c, i, key[i]);
    }
    int order_ok = 1, key_ok = 1;
    double now = 0;
    for (int step = 0; step < 200000; ++step) {
        double t;
        uint32_t id = vg_cal_top(&c, &t);
        double bm = brute_min(key, present, n);
        if (id == CAL_NONE || t != bm || key[id] != t) order_ok = 0;
        if (t < now) key_ok = 0;
        now = t;
        /* new key for the popped id */
        double u = vg_rng_uniform_i(&r);
        double nk = u < far_prob ? now + 1e3 * (1 + vg_rng_uniform_i(&r))
                                 : now - log(vg_rng_uniform_pos_i(&r));
        if (u > 0.999) nk = INFINITY;
        key[id] = nk;
        vg_cal_set(&c, id, nk);
        /* two other ids move (earlier or later, never before now) */
        for (int k = 0; k < 2; ++k) {
            uint32_t j = vg_rng_below_i(&r, n);
            double jk = now + 2.0 * vg_rng_uniform_i(&r);
            if (vg_rng_uniform_i(&r) < 0.01)
                jk = now; /* an event right now, in the current bucket */
            key[j] = jk;
            vg_cal_set(&c, j, jk);
        }
        if (!order_ok) break;
    }
    vg_test(order_ok, "n=%u nb=%u w=%g far=%g: every pop is the minimum key", (unsigned)n,
            (unsigned)nb, w, far_prob);
    vg_test(key_ok, "n=%u nb=%u w=%g: keys never go back in time", (unsigned)n, (unsigned)nb, w);
    vg_test_int(vg_cal_size(&c), n, "all ids still present");
    free(key);
    free(present);
    vg_cal_clear(&c);
}

int main(void)
{
    gsl_set_error_handler_off();
    /* Narrow buckets (most keys in lists), wide buckets (everything in the heap), a single
     * bucket, and many far keys that go through the overflow list. */
    run(1000, 128, 0.01, 0.0, 1);
    run(1000, 128, 100.0, 0.0, 2);
    run(300, 1, 0.5, 0.05, 3);
    run(2000, 64, 0.003, 0.2, 4);
    run(200, 8, 0.01, 0.5, 5); /* mostly in the overflow list: long jumps */

    /* Empty and all-infinite calendars report nothing to do. */
    vg_cal c;
    vg_cal_init(&c, 4, 8);
    double t;
    vg_test_int(vg_cal_top(&c, &t), CAL_NONE, "empty calendar has no top");
    for (uint32_t i = 0; i < 4; ++i)
        vg_cal_set(&c, i, INFINITY);
    vg_test(vg_cal_top(&c, &t) == CAL_NONE || !isfinite(t),
            "only infinite keys: nothing finite to pop");
    vg_cal_set(&c, 2, 5.5);
    vg_test_int(vg_cal_top(&c, &t), 2, "finite key found among infinite ones");
    vg_test_rel(t, 5.5, 0, "its key");
    vg_cal_clear(&c);
    return vg_test_summary("test_calendar");
}
