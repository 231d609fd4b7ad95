/* SPDX-License-Identifier: GPL-3.0-or-later */
/* MD exact restart: run 2T equals run T + save + load + run T, bit for bit, for every wall. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "edmd/edmd_impl.h"
#include "vg_test.h"
#include "vibrogas/edmd.h"

static void state(const vg_edmd *s, double *buf)
{
    size_t n = vg_edmd_n_particles(s);
    vg_edmd_state(s, buf, buf + n, buf + 2 * n, buf + 3 * n);
}

static void one(vg_wall_kind kind, const char *dir)
{
    vg_edmd_config c = vg_edmd_config_default();
    c.wall.kind = kind;
    c.ly = 300;
    c.alpha = kind == VG_WALL_PERIODIC ? 0.95 : 0.925;
    c.seed = 4242;
    c.sync_events = 7001; /* syncs (rebase + calendar rebuild) before and after the checkpoint */
    c.reorder = 1;        /* and renumbering */
    vg_edmd *a = NULL, *b = NULL, *r = NULL;
    vg_test_int(vg_edmd_new(&c, &a), VG_OK, "new A");
    vg_test_int(vg_edmd_new(&c, &b), VG_OK, "new B");
    if (!a || !b) return;
    const double t1 = 1234.5, t2 = 2500.0;
    vg_edmd_run_until(a, t2);
    vg_edmd_run_until(b, t1);
    /* stop in the middle of the event stream, not only at a run_until boundary */
    for (int k = 0; k < 777; ++k)
        vg_edmd_step(b);
    char path[4200];
    snprintf(path, sizeof path, "%s/%s.vgck", dir, vg_wall_kind_name(kind));
    vg_test_int(vg_edmd_save(b, path), VG_OK, "%s: save (%s)", vg_wall_kind_name(kind),
                vg_errmsg());
    vg_edmd_run_until(b, t2);
    vg_test_int(vg_edmd_load(path, &r), VG_OK, "%s: load (%s)", vg_wall_kind_name(kind),
                vg_errmsg());
    if (!r) return;
    vg_test_int(vg_edmd_check(r), VG_OK, "%s: restored state passes vg_edmd_check",
                vg_wall_kind_name(kind));
    vg_edmd_run_until(r, t2);
    size_t n = vg_edmd_n_particles(a);
    double *sa = malloc(4 * n * sizeof *sa), *sb = malloc(4 * n * sizeof *sb),
           *sr = malloc(4 * n * sizeof *sr);
    state(a, sa);
    state(b, sb);
    state(r, sr);
    vg_test(!memcmp(sa, sb, 4 * n * sizeof *sa), "%s: saving does not perturb the run",
            vg_wall_kind_name(kind));
    vg_test(!memcmp(sb, sr, 4 * n * sizeof *sa), "%s: restored run is bit-identical",
            vg_wall_kind_name(kind));
    vg_edmd_stats x = vg_edmd_stats_get(b), y = vg_edmd_stats_get(r);
    vg_test(x.events == y.events && x.collisions == y.collisions && x.drive.hits == y.drive.hits &&
                !memcmp(&x.dissipated, &y.dissipated, sizeof(double)) &&
                !memcmp(&x.drive.energy, &y.drive.energy, sizeof(double)),
            "%s: counters and ledgers identical (%llu events)", vg_wall_kind_name(kind),
            (unsigned long long)y.events);
    free(sa);
    free(sb);
    free(sr);
    vg_edmd_free(a);
    vg_edmd_free(b);
    vg_edmd_free(r);
}

int main(void)
{
    gsl_set_error_handler_off();
    const char *dir = vg_test_tmpdir("edmd_restart");
    one(VG_WALL_THERMAL, dir);
    one(VG_WALL_SAWTOOTH, dir);
    one(VG_WALL_PERIODIC, dir);
    /* A damaged file is refused and nothing is returned. */
    char path[4200];
    snprintf(path, sizeof path, "%s/thermal.vgck", dir);
    FILE *f = fopen(path, "r+b");
    if (f) {
        fseek(f, 200, SEEK_SET);
        int ch = fgetc(f);
        fseek(f, 200, SEEK_SET);
        fputc(ch ^ 0x5a, f);
        fclose(f);
    }
    vg_edmd *s = (vg_edmd *)path;
    vg_test(vg_edmd_load(path, &s) != VG_OK && s == NULL,
            "corrupted checkpoint refused, *out = NULL");

    /* A checkpoint with valid checksums but inconsistent links (as a crafted file could
     * have) must be refused by the structural checks on load, not followed later: break a
     * cell-list back link, a calendar heap slot and a bucket link in turn, save, load. */
    for (int what = 0; what < 3; ++what) {
        vg_edmd_config c = vg_edmd_config_default();
        c.ly = 300;
        c.seed = 99;
        vg_edmd *a = NULL;
        vg_edmd_new(&c, &a);
        vg_edmd_run_until(a, 300.0);
        vg_test_int(vg_edmd_check(a), VG_OK, "state consistent before tampering");
        uint32_t i = a->n / 2;
        if (what == 0)
            a->p[i].prev = (a->p[i].prev == UINT32_MAX) ? (i + 1) % a->n : UINT32_MAX;
        else if (what == 1 && a->cal.n_heap > 0)
            a->cal.heap[1].id = (a->cal.heap[1].id + 1) % a->n;
        else
            a->cal.e[i].loc = a->n + 7; /* a heap position beyond the heap */
        vg_test_int(vg_edmd_check(a), VG_EPHYS, "tampered state %d fails vg_edmd_check", what);
        snprintf(path, sizeof path, "%s/tampered%d.vgck", dir, what);
        vg_edmd_save(a, path);
        vg_edmd *t = (vg_edmd *)path;
        vg_test(vg_edmd_load(path, &t) == VG_EFORMAT && t == NULL,
                "checkpoint with broken links %d refused on load", what);
        vg_edmd_free(a);
    }
    return vg_test_summary("test_edmd_restart");
}
