/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Writes the seed corpus of the checkpoint harness: small valid files of each record kind. */
#include <stdio.h>

#include "vibrogas/checkpoint.h"
#include "vibrogas/io.h"
#include "vibrogas/rng.h"
#include "vibrogas/sample.h"

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: seed_checkpoint DIR\n");
        return 2;
    }
    char path[4096];
    vg_ckpt_writer *w = NULL;
    int bad = 0;

    /* 1: every typed record. */
    vg_io_join(path, sizeof path, argv[1], "all-records.vgck");
    bad |= vg_ckpt_writer_open(path, VG_CKPT_TAG('D', 'S', 'M', 'C'), &w) != VG_OK;
    if (!bad) {
        vg_rng rng[2];
        vg_rng_init(&rng[0], 7, 0);
        vg_rng_init(&rng[1], 7, 1);
        (void)vg_rng_u32(&rng[1]);
        double x[6] = {0.5, 1.25, -0.0, 3.0, 1e-300, 2.0};
        uint64_t c[2] = {3, 99};
        const char *args[] = {"--alpha=0.83", "--particles=400"};
        vg_sample_config sc = {.mx = 2, .my = 2, .lx = 2.0, .ly = 1.0, .mass = 1.0};
        vg_sample *s = NULL;
        vg_series *ser = NULL;
        vg_sample_new(&sc, &s);
        vg_series_new(&ser);
        double vx[3] = {0.1, -0.2, 0.3}, vy[3] = {0.0, 0.4, -0.5};
        vg_sample_add(s, 3, x, x + 3, vx, vy);
        vg_series_row row = {0.5, 1.5, 0.25, 0.125, 42};
        vg_series_append(ser, &row);
        vg_ckpt_add_double(w, VG_CKPT_TAG('T', 'I', 'M', 'E'), 2.5);
        vg_ckpt_add_u64s(w, VG_CKPT_TAG('C', 'N', 'T', 'S'), c, 2);
        vg_ckpt_add_doubles(w, VG_CKPT_TAG('P', 'O', 'S', ' '), x, 6);
        vg_rng_save_to(rng, 2, w, VG_CKPT_TAG('R', 'N', 'G', 'S'));
        vg_ckpt_add_str(w, VG_CKPT_TAG('N', 'A', 'M', 'E'), "sawtooth");
        vg_ckpt_add_strings(w, VG_CKPT_TAG('A', 'R', 'G', 'V'), 2, args);
        vg_sample_save_to(s, w, VG_CKPT_TAG('S', 'A', 'M', 'P'));
        vg_series_save_to(ser, w, VG_CKPT_TAG('S', 'E', 'R', 'S'));
        vg_ckpt_add(w, VG_CKPT_TAG('R', 'A', 'W', ' '), "xyz", 3);
        bad |= vg_ckpt_writer_commit(w) != VG_OK;
        vg_sample_free(s);
        vg_series_free(ser);
    }
    /* 2: no records at all. */
    vg_io_join(path, sizeof path, argv[1], "empty.vgck");
    bad |= vg_ckpt_writer_open(path, VG_CKPT_TAG('E', 'D', 'M', 'D'), &w) != VG_OK;
    if (!bad) bad |= vg_ckpt_writer_commit(w) != VG_OK;
    /* 3: one record of each size class 0..9 bytes (padding). */
    vg_io_join(path, sizeof path, argv[1], "padding.vgck");
    bad |= vg_ckpt_writer_open(path, VG_CKPT_TAG('S', 'W', 'E', 'P'), &w) != VG_OK;
    if (!bad) {
        for (int k = 0; k < 10; ++k)
            vg_ckpt_add(w, VG_CKPT_TAG('P', 'A', 'D', '0' + k), "0123456789", (size_t)k);
        bad |= vg_ckpt_writer_commit(w) != VG_OK;
    }
    if (bad) fprintf(stderr, "seed_checkpoint: %s\n", vg_errmsg());
    return bad;
}
