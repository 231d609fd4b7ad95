/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * libFuzzer harness: the engine checkpoint loaders (vg_dsmc_load_from, vg_edmd_load_from) on
 * arbitrary bytes. The container is "sealed" first (valid header for the length, both
 * checksums recomputed) so that mutations reach the engines' own validation: configuration,
 * sizes, particle and cell state, the MD event calendar. The loaders' contract, asserted
 * here: never crash or leak, and accept only a state that passes the engine's invariant
 * check (an accepted state that fails it is a loader bug: abort).
 */
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz_util.h"
#include "vibrogas/checkpoint.h"
#include "vibrogas/dsmc.h"
#include "vibrogas/edmd.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerInitialize(int *argc, char ***argv);

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc;
    (void)argv;
    vg_set_log_handler(fuzz_quiet, NULL);
    return 0;
}

static void load(const uint8_t *data, size_t size)
{
    vg_ckpt_reader *r = NULL;
    if (vg_ckpt_reader_open_mem(data, size, "fuzz.vgck", 0, &r) != VG_OK) return;
    const uint32_t kind = vg_ckpt_reader_kind(r);
    if (kind == VG_CKPT_KIND_DSMC) {
        vg_dsmc *s = NULL;
        if (vg_dsmc_load_from(r, 1, &s) == VG_OK) {
            if (!s || vg_dsmc_check(s) != VG_OK) abort();
            /* Reading the state back must be safe too. */
            (void)vg_dsmc_kinetic_energy(s);
            const double *x, *y, *vx, *vy;
            vg_dsmc_particles(s, &x, &y, &vx, &vy);
            double acc = 0.0;
            for (size_t i = 0; i < vg_dsmc_n_particles(s); ++i)
                acc += x[i] + y[i] + vx[i] + vy[i];
            if (acc != acc) abort(); /* finite by the invariant check */
            vg_dsmc_free(s);
        } else if (s) {
            abort(); /* a failed load must leave *out NULL */
        }
    } else if (kind == VG_CKPT_KIND_EDMD) {
        vg_edmd *s = NULL;
        if (vg_edmd_load_from(r, &s) == VG_OK) {
            if (!s || vg_edmd_check(s) != VG_OK) abort();
            (void)vg_edmd_kinetic_energy(s);
            (void)vg_edmd_stats_get(s);
            vg_edmd_free(s);
        } else if (s) {
            abort();
        }
    }
    vg_ckpt_reader_free(r);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < VG_CKPT_HEADER_SIZE) return 0;
    uint8_t *b = malloc(size);
    if (!b) return 0;
    memcpy(b, data, size);
    fuzz_seal(b, size);
    load(b, size);
    free(b);
    return 0;
}
