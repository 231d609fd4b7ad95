/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What the simulation commands (dsmc, md) share: wall choices, units, the series row, the
 * loop records of a checkpoint and the writing of a run directory. */
#include <string.h>
#include <time.h>

#include "cli.h"
#include "vibrogas/io.h"

/* Checkpoint records of a run command, beside the engine's (restart.h) and the options'. */
#define TAG_SAMP VG_CKPT_TAG('S', 'A', 'M', 'P')
#define TAG_SERS VG_CKPT_TAG('S', 'E', 'R', 'S')
#define TAG_LOOP VG_CKPT_TAG('L', 'O', 'O', 'P')

double cli_wall_clock(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

const char *const cli_wall_names[] = {"sawtooth", "thermal", "periodic", "vibrating", NULL};

vg_wall_kind cli_wall_kind(int choice)
{
    return choice == 1 ? VG_WALL_THERMAL : choice == 2 ? VG_WALL_PERIODIC : VG_WALL_SAWTOOTH;
}

const char *cli_velocity_unit(vg_wall_kind kind)
{
    return kind == VG_WALL_SAWTOOTH  ? "v_b"
           : kind == VG_WALL_THERMAL ? "sqrt(T_w/m)"
                                     : "initial sqrt(T/m)";
}

vg_status cli_ckpt_add_run(vg_ckpt_writer *w, const vg_sample *smp, const vg_series *ser,
                           const double *loop, size_t n)
{
    vg_ckpt_add_sample(w, TAG_SAMP, smp);
    vg_ckpt_add_series(w, TAG_SERS, ser);
    return vg_ckpt_add_doubles(w, TAG_LOOP, loop, n);
}

int cli_ckpt_get_run(vg_ckpt_reader *r, vg_sample *smp, vg_series *ser, double *loop, size_t n)
{
    if (vg_ckpt_get_sample(r, TAG_SAMP, smp) != VG_OK ||
        vg_ckpt_get_series(r, TAG_SERS, ser) != VG_OK ||
        vg_ckpt_get_doubles(r, TAG_LOOP, loop, n) != VG_OK) {
        cli_error("cannot resume: %s", vg_errmsg());
        return VG_EXIT_RUNTIME;
    }
    return VG_EXIT_OK;
}

void cli_series_row(vg_series *ser, double t, double ke, double wall_energy, double dissipated,
                    uint64_t collisions, double *prev_t, double *prev_w, double *prev_d)
{
    if (!(t > *prev_t)) return;
    vg_series_row row;
    row.t = t;
    row.kinetic_energy = ke;
    row.wall_power = (wall_energy - *prev_w) / (t - *prev_t);
    row.dissipation = (dissipated - *prev_d) / (t - *prev_t);
    row.collisions = collisions;
    vg_series_append(ser, &row);
    *prev_t = t;
    *prev_w = wall_energy;
    *prev_d = dissipated;
}

int cli_write_results(const char *dir, const vg_sample *smp, double x_scale, const vg_series *ser,
                      cli_json_fn json, void *ctx)
{
    char p[4096];
    if (vg_sample_snapshots(smp) > 0) {
        if (vg_io_join(p, sizeof p, dir, "fields.csv") != VG_OK ||
            vg_sample_write_csv(smp, p, x_scale, 1.0) != VG_OK) {
            cli_error("%s", vg_errmsg());
            return VG_EXIT_RUNTIME;
        }
    } else {
        cli_warn("no field snapshot was taken (run ended in the transient): no fields.csv");
    }
    if (vg_io_join(p, sizeof p, dir, "timeseries.csv") != VG_OK ||
        vg_series_write_csv(ser, p) != VG_OK) {
        cli_error("%s", vg_errmsg());
        return VG_EXIT_RUNTIME;
    }
    if (vg_io_join(p, sizeof p, dir, "run.json") != VG_OK) {
        cli_error("%s", vg_errmsg());
        return VG_EXIT_RUNTIME;
    }
    return json(p, ctx);
}

int cli_emit(const char *path, int (*fn)(FILE *fp, const void *ctx), const void *ctx)
{
    FILE *fp = stdout;
    vg_afile *af = NULL;
    if (strcmp(path, "-") != 0) {
        if (vg_afile_open(path, &af) != VG_OK) {
            cli_error("cannot write %s: %s", path, vg_errmsg());
            return VG_EXIT_RUNTIME;
        }
        fp = vg_afile_stream(af);
    }
    int rc = fn(fp, ctx);
    if (af) {
        if (rc != VG_EXIT_OK) {
            vg_afile_abort(af);
        } else if (vg_afile_commit(af) != VG_OK) {
            cli_error("writing %s: %s", path, vg_errmsg());
            rc = VG_EXIT_RUNTIME;
        }
    } else if (fflush(stdout) != 0) {
        cli_error("writing to stdout failed");
        rc = VG_EXIT_RUNTIME;
    }
    return rc;
}
