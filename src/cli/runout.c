/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What the simulation commands (dsmc, md) share: wall choices, units, the series row, the
 * loop records of a checkpoint and the writing of a run directory. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cli.h"
#include "vibrogas/io.h"
#include "vibrogas/order.h"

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

void cli_field_free(cli_field *f)
{
    free(f->n);
    free(f->T);
    f->n = f->T = NULL;
    f->mx = f->my = 0;
}

/* One data row: x, y, n and T (T may be empty or NaN where n = 0). 0 on success. */
static int field_row(const char *line, double v[4])
{
    const char *p = line;
    for (int k = 0; k < 4; ++k) {
        char *end;
        v[k] = strtod(p, &end);
        if (end == p) {
            if (k == 3 && (*p == ',' || *p == '\n' || *p == '\r' || *p == '\0')) {
                v[3] = NAN; /* empty T of an empty bin */
            } else {
                return -1;
            }
        }
        p = end;
        if (k < 3) {
            if (*p != ',') return -1;
            ++p;
        }
    }
    return 0;
}

int cli_read_fields(const char *path, cli_field *f)
{
    memset(f, 0, sizeof *f);
    FILE *fp = fopen(path, "r");
    if (!fp) {
        cli_error("cannot read %s", path);
        return VG_EXIT_USAGE;
    }
    char line[1024];
    size_t cap = 0, n = 0, lineno = 1;
    double y0 = NAN;
    int rc = VG_EXIT_OK;
    if (!fgets(line, sizeof line, fp) || strncmp(line, "x,y,n,T", 7) != 0) {
        cli_error("%s: not a fields.csv (header x,y,n,T,...)", path);
        rc = VG_EXIT_USAGE;
    }
    while (rc == VG_EXIT_OK && fgets(line, sizeof line, fp)) {
        ++lineno;
        double v[4];
        if (field_row(line, v) != 0 || !(v[2] >= 0.0) || !isfinite(v[2])) {
            cli_error("%s:%zu: malformed row", path, lineno);
            rc = VG_EXIT_USAGE;
            break;
        }
        if (n == 0) y0 = v[1];
        if (v[1] == y0) f->mx = n + 1;
        if (n == cap) {
            cap = cap ? 2 * cap : 1024;
            double *a = realloc(f->n, cap * sizeof *a),
                   *b = a ? realloc(f->T, cap * sizeof *b) : NULL;
            if (a) f->n = a;
            if (!a || !b) {
                cli_error("out of memory reading %s", path);
                rc = VG_EXIT_RUNTIME;
                break;
            }
            f->T = b;
        }
        f->n[n] = v[2];
        f->T[n] = v[2] > 0.0 ? v[3] : 0.0;
        if (++n > 1000000) {
            cli_error("%s: more than 1e6 bins", path);
            rc = VG_EXIT_USAGE;
        }
    }
    fclose(fp);
    if (rc == VG_EXIT_OK && (n == 0 || f->mx == 0 || n % f->mx != 0)) {
        cli_error("%s: %zu rows do not form a grid of %zu columns", path, n, f->mx);
        rc = VG_EXIT_USAGE;
    }
    if (rc != VG_EXIT_OK) {
        cli_field_free(f);
        return rc;
    }
    f->my = n / f->mx;
    return VG_EXIT_OK;
}

void cli_json_order(vg_json *j, const vg_sample *smp)
{
    if (!smp || vg_sample_snapshots(smp) == 0) return;
    const vg_sample_config *sc = vg_sample_config_get(smp);
    size_t nb = sc->mx * sc->my;
    double *n = malloc(nb * sizeof *n), *rb = malloc(sc->my * sizeof *rb);
    vg_fields f = {n, NULL, NULL, NULL, NULL, NULL};
    if (n && rb && sc->my >= 2 && vg_sample_fields(smp, &f) == VG_OK &&
        vg_order_rho_bar(n, sc->mx, sc->my, 0.75, 1.0, rb, NULL) == VG_OK) {
        vg_json_num(j, "f1", fabs(vg_order_fq(rb, sc->my, 1)));
    }
    free(n);
    free(rb);
}
