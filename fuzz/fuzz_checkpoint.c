/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libFuzzer harness: the checkpoint reader and every record getter on arbitrary bytes. */
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz_util.h"
#include "vibrogas/checkpoint.h"
#include "vibrogas/rng.h"
#include "vibrogas/sample.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerInitialize(int *argc, char ***argv);

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc;
    (void)argv;
    vg_set_log_handler(fuzz_quiet, NULL);
    return 0;
}

static void exercise(const uint8_t *data, size_t size)
{
    vg_ckpt_reader *r = NULL;
    if (vg_ckpt_reader_open_mem(data, size, "fuzz.vgck", 0, &r) != VG_OK) return;
    for (size_t i = 0; i < vg_ckpt_reader_count(r); ++i) {
        uint32_t tag = vg_ckpt_reader_tag(r, i);
        const void *p;
        size_t n = 0;
        if (vg_ckpt_find(r, tag, &p, &n) != VG_OK) abort(); /* a listed tag must be found */
        const char *s;
        if (vg_ckpt_get_str(r, tag, &s) == VG_OK && strlen(s) + 1 != n) abort();
        char **strs = NULL;
        size_t ns = 0;
        if (vg_ckpt_get_strings(r, tag, &ns, &strs) == VG_OK) {
            for (size_t k = 0; k < ns; ++k)
                (void)strlen(strs[k]);
            free(strs);
        }
        size_t nd = 0;
        if (vg_ckpt_count(r, tag, sizeof(double), &nd) == VG_OK && nd <= (1u << 20)) {
            double *d = malloc((nd ? nd : 1) * sizeof *d);
            if (d && vg_ckpt_get_doubles(r, tag, d, nd) != VG_OK) abort();
            free(d);
        }
        vg_rng rng[4];
        for (size_t k = 0; k <= 4; ++k)
            (void)vg_rng_load_from(rng, k, r, tag);
        double one;
        (void)vg_ckpt_get_double(r, tag, &one);
        vg_series *ser = NULL;
        if (vg_series_new(&ser) == VG_OK) {
            (void)vg_series_load_from(ser, r, tag);
            vg_series_free(ser);
        }
        /* A sampler shaped like the record claims, when that is small. */
        if (n >= 56) {
            uint64_t mx, my;
            vg_sample_config sc;
            memcpy(&mx, p, 8);
            memcpy(&my, (const char *)p + 8, 8);
            memcpy(&sc.lx, (const char *)p + 16, 8);
            memcpy(&sc.ly, (const char *)p + 24, 8);
            memcpy(&sc.mass, (const char *)p + 32, 8);
            sc.mx = (size_t)mx;
            sc.my = (size_t)my;
            vg_sample *smp = NULL;
            if (mx >= 1 && my >= 1 && mx <= 1024 && my <= 1024 &&
                vg_sample_new(&sc, &smp) == VG_OK) {
                (void)vg_sample_load_from(smp, r, tag);
                vg_sample_free(smp);
            }
        }
    }
    vg_ckpt_reader_warn_unused(r);
    vg_ckpt_reader_free(r);
}

/*
 * Each input is tried as it is (exercising the header and checksum checks)
 * and "sealed": with a valid header for its length and both checksums
 * recomputed, so that mutations reach the record table and the getters
 * instead of dying at the checksum.
 */
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    exercise(data, size);
    if (size < VG_CKPT_HEADER_SIZE) return 0;
    uint8_t *b = malloc(size);
    if (!b) return 0;
    memcpy(b, data, size);
    fuzz_seal(b, size);
    exercise(b, size);
    free(b);
    return 0;
}
