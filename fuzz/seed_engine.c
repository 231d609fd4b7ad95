/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Writes the seed corpus of the engine-loader harness: small valid DSMC and MD checkpoints
 * (each wall kind), taken after a few steps so that counters, ledgers and the MD event
 * calendar are in a running state. */
#include <stdio.h>

#include "fuzz_util.h"
#include "vibrogas/dsmc.h"
#include "vibrogas/edmd.h"
#include "vibrogas/io.h"

static int dsmc_seed(const char *dir, const char *name, vg_wall_kind kind)
{
    char path[4096];
    vg_dsmc_config c = vg_dsmc_config_default();
    c.alpha = 0.9;
    c.wall.kind = kind;
    c.lx = 2.0;
    c.ly = 1.0;
    c.n_particles = 24;
    c.cell_frac = 0.5;
    c.seed = 11;
    c.n_threads = 1;
    vg_dsmc *s = NULL;
    if (vg_dsmc_new(&c, &s) != VG_OK) return 1;
    for (int k = 0; k < 5; ++k)
        vg_dsmc_step(s);
    vg_io_join(path, sizeof path, dir, name);
    int bad = vg_dsmc_save(s, path) != VG_OK;
    vg_dsmc_free(s);
    return bad;
}

static int edmd_seed(const char *dir, const char *name, vg_wall_kind kind)
{
    char path[4096];
    vg_edmd_config c = vg_edmd_config_default();
    c.alpha = 0.9;
    c.wall.kind = kind;
    c.lx = 8.0;
    c.ly = 8.0;
    c.n_particles = 12;
    c.seed = 11;
    vg_edmd *s = NULL;
    if (vg_edmd_new(&c, &s) != VG_OK) return 1;
    vg_edmd_run_until(s, 3.0);
    vg_io_join(path, sizeof path, dir, name);
    int bad = vg_edmd_save(s, path) != VG_OK;
    vg_edmd_free(s);
    return bad;
}

int main(int argc, char **argv)
{
    vg_set_log_handler(fuzz_quiet, NULL); /* the tiny boxes are outside the accurate range */
    if (argc != 2) {
        fprintf(stderr, "usage: seed_engine DIR\n");
        return 2;
    }
    int bad = 0;
    bad |= dsmc_seed(argv[1], "dsmc-sawtooth.vgck", VG_WALL_SAWTOOTH);
    bad |= dsmc_seed(argv[1], "dsmc-thermal.vgck", VG_WALL_THERMAL);
    bad |= dsmc_seed(argv[1], "dsmc-periodic.vgck", VG_WALL_PERIODIC);
    bad |= edmd_seed(argv[1], "md-sawtooth.vgck", VG_WALL_SAWTOOTH);
    bad |= edmd_seed(argv[1], "md-periodic.vgck", VG_WALL_PERIODIC);
    if (bad) fprintf(stderr, "seed_engine: %s\n", vg_errmsg());
    return bad;
}
