/* SPDX-License-Identifier: GPL-3.0-or-later */
/* MD pair scans: the buffered two-pairs-per-instruction contact times (src/edmd/edmd.c) give the
 * collision sequence of the scalar pair-by-pair times, bit for bit, in a dilute and a dense
 * periodic box and in the driven boxes (docs/benchmarks.md, "Where the time goes"). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "edmd/edmd_impl.h"
#include "vg_test.h"
#include "vibrogas/edmd.h"

static void one(const char *what, vg_edmd_config c, double t_end)
{
    vg_edmd *a = NULL, *b = NULL;
    vg_test_int(vg_edmd_new(&c, &a), VG_OK, "%s: new", what);
    vg_test_int(vg_edmd_new(&c, &b), VG_OK, "%s: new", what);
    if (!a || !b) {
        vg_edmd_free(a);
        vg_edmd_free(b);
        return;
    }
    int simd = a->simd;
#if defined(__SSE2__)
    /* the comparison below means something only if the engine uses the vector times */
    vg_test(simd, "%s: the engine uses the SSE2 times on this machine", what);
#endif
    b->simd = 0; /* the scalar times */
    vg_test_int(vg_edmd_run_until(a, t_end), VG_OK, "%s: run (%s)", what, vg_errmsg());
    vg_test_int(vg_edmd_run_until(b, t_end), VG_OK, "%s: scalar run (%s)", what, vg_errmsg());
    size_t n = vg_edmd_n_particles(a);
    double *sa = malloc(8 * n * sizeof *sa), *sb = sa + 4 * n;
    vg_edmd_state(a, sa, sa + n, sa + 2 * n, sa + 3 * n);
    vg_edmd_state(b, sb, sb + n, sb + 2 * n, sb + 3 * n);
    vg_edmd_stats x = vg_edmd_stats_get(a), y = vg_edmd_stats_get(b);
    vg_test(x.collisions > 10000, "%s: %llu collisions (enough to diverge if a time differed)",
            what, (unsigned long long)x.collisions);
    vg_test(x.events == y.events && x.collisions == y.collisions && x.stale == y.stale &&
                !memcmp(sa, sb, 4 * n * sizeof *sa),
            "%s: %s times give the scalar collision sequence (%llu and %llu events)", what,
            simd ? "SSE2" : "scalar (no SSE2 here: only two runs agreeing)",
            (unsigned long long)x.events, (unsigned long long)y.events);
    free(sa);
    vg_edmd_free(a);
    vg_edmd_free(b);
}

int main(void)
{
    vg_edmd_config c = vg_edmd_config_default();
    c.wall.kind = VG_WALL_PERIODIC;
    c.alpha = 1.0;
    c.nu = 0.01;
    c.lx = c.ly = 400;
    c.seed = 17;
    one("dilute periodic", c, 400.0);
    /* Cells of 12 sigma at nu = 0.1: about 165 disks per 3x3 block, so the buffer (64) is
     * flushed in the middle of a block, and the lengths are odd and even. */
    c.nu = 0.1;
    c.lx = c.ly = 120;
    c.cell_size = 12;
    c.alpha = 0.9; /* clusters: near-contact pairs and the round-off branches */
    c.tc = 1e-6;
    one("dense periodic, large cells", c, 60.0);
    c = vg_edmd_config_default();
    c.ly = 300;
    c.seed = 5;
    one("sawtooth", c, 1500.0);
    c.wall.kind = VG_WALL_THERMAL;
    one("thermal", c, 1500.0);
    return vg_test_summary("test_edmd_simd");
}
