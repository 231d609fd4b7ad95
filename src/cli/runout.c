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
#include "vibrogas/run.h"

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

/* --- the run driver's hooks for dsmc and md ------------------------------------------- */

int cli_sim_engine(const vg_engine_type *type, const void *cfg, vg_ckpt_reader *ck, int threads,
                   vg_engine **out)
{
    vg_status st = ck ? vg_engine_load(type, ck, threads, out) : vg_engine_new(type, cfg, out);
    if (st == VG_OK) return VG_EXIT_OK;
    cli_error("%s%s", ck ? "cannot resume: " : "", vg_errmsg());
    return st == VG_EINVAL ? VG_EXIT_USAGE : VG_EXIT_RUNTIME;
}

static vg_status sim_fill(vg_ckpt_writer *w, void *ctx)
{
    return vg_run_save_to(ctx, w);
}

static vg_status sim_checkpoint(void *ctx, vg_run *r)
{
    cli_sim *s = ctx;
    if (cli_run_save(s->run, s->out, vg_engine_type_of(vg_run_engine(r))->ckpt_kind, s->command,
                     s->opts, s->n_opts, sim_fill, r) == VG_EXIT_OK)
        return VG_OK;
    s->reported = 1; /* cli_run_save printed the reason */
    return VG_FAIL(VG_EIO, "checkpoint not written");
}

static int sim_stop(void *ctx)
{
    (void)ctx;
    return cli_interrupted() != 0;
}

static void sim_fault(void *ctx, vg_run *r)
{
    (void)ctx;
    if (cli_fault_due(vg_engine_time(vg_run_engine(r))))
        vg_engine_inject_fault(vg_run_engine(r), 0);
}

/* "dsmc [####......]  42.0%  t = 84  1.2e+06 coll/s  T = 0.31  ETA 12 s", at most once a second
 * and at the end. */
static void sim_progress(void *ctx, const vg_run *r)
{
    cli_sim *s = ctx;
    if (!s->show) return;
    const vg_engine *e = vg_run_engine(r);
    const double t = vg_engine_time(e), t_end = vg_run_schedule_get(r).t_end,
                 now = cli_wall_clock();
    if (now - s->last_show < 1.0 && t < t_end) return;
    s->last_show = now;
    vg_engine_stats es = vg_engine_stats_get(e);
    double el = now - s->t0_wall, frac = t_end > 0 ? t / t_end : 1.0;
    double eta = frac > 0 ? el * (1.0 - frac) / frac : 0.0;
    char bar[21];
    int filled = (int)(20.0 * (frac < 1.0 ? frac : 1.0));
    for (int i = 0; i < 20; ++i)
        bar[i] = i < filled ? '#' : '.';
    bar[20] = '\0';
    fprintf(stderr, "\r%s [%s] %5.1f%%  t = %-9.4g %.3g coll/s  T = %-9.4g ETA %5.0f s ",
            s->command, bar, 100.0 * frac, t, el > 0 ? (double)es.collisions / el : 0.0,
            es.kinetic_energy / (double)vg_engine_n_particles(e), eta);
}

vg_status cli_sim_hooks(cli_sim *s, vg_run_hooks *h)
{
    memset(h, 0, sizeof *h);
    h->ctx = s;
    h->checkpoint = sim_checkpoint;
    h->stop = sim_stop;
    h->progress = sim_progress;
    h->before_check = sim_fault;
    s->t0_wall = cli_wall_clock();
    s->last_show = -1.0;
    return VG_OK;
}

int cli_sim_start(cli_sim *s, vg_engine *eng, vg_run_config *rc, vg_ckpt_reader *ck,
                  vg_status (*frame)(void *, vg_run *, uint64_t), vg_run **out)
{
    *out = NULL;
    cli_sim_hooks(s, &rc->hooks);
    rc->hooks.frame = frame;
    const int resumed = ck != NULL;
    vg_status st = vg_run_new(eng, rc, ck, out);
    vg_ckpt_reader_free(ck);
    if (st == VG_OK) return VG_EXIT_OK;
    /* The schedule was checked already: VG_EINVAL is a sampling grid that does not fit. */
    if (st == VG_EINVAL)
        cli_error("--grid %zu:%zu: %s", rc->mx, rc->my, vg_errmsg());
    else
        cli_error("%s%s", resumed ? "cannot resume: " : "", vg_errmsg());
    return st == VG_EINVAL ? VG_EXIT_USAGE : VG_EXIT_RUNTIME;
}

int cli_sim_execute(cli_sim *s, vg_run *r)
{
    vg_status st = vg_run_execute(r);
    if (s->show) fputc('\n', stderr);
    if (st == VG_OK || st == VG_EINTR) return VG_EXIT_OK;
    if (!s->reported) cli_error("%s", vg_errmsg());
    return VG_EXIT_RUNTIME;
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
    free(f->Tx);
    free(f->Ty);
    f->n = f->T = f->Tx = f->Ty = NULL;
    f->mx = f->my = 0;
}

/* One data row: x, y, n, T and, where the file has them, Tx and Ty (a temperature may be empty
 * or NaN where n = 0). v[4], v[5] are NaN without Tx, Ty. 0 on success. */
static int field_row(const char *line, double v[6])
{
    const char *p = line;
    v[4] = v[5] = NAN;
    for (int k = 0; k < 6; ++k) {
        char *end;
        v[k] = strtod(p, &end);
        if (end == p) {
            if (k >= 3 && (*p == ',' || *p == '\n' || *p == '\r' || *p == '\0')) {
                v[k] = NAN; /* empty temperature of an empty bin */
            } else {
                return -1;
            }
        }
        p = end;
        if (k == 3 && *p != ',') return 0; /* x,y,n,T only */
        if (k < 5) {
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
        double v[6];
        if (field_row(line, v) != 0 || !(v[2] >= 0.0) || !isfinite(v[2])) {
            cli_error("%s:%zu: malformed row", path, lineno);
            rc = VG_EXIT_USAGE;
            break;
        }
        if (n == 0) y0 = v[1], f->x_first = v[0];
        if (v[1] == y0) f->mx = n + 1;
        if (n == cap) {
            cap = cap ? 2 * cap : 1024;
            double *a = realloc(f->n, cap * sizeof *a);
            if (a) f->n = a;
            double *b = a ? realloc(f->T, cap * sizeof *b) : NULL;
            if (b) f->T = b;
            double *c = b ? realloc(f->Tx, cap * sizeof *c) : NULL;
            if (c) f->Tx = c;
            double *d = c ? realloc(f->Ty, cap * sizeof *d) : NULL;
            if (d) f->Ty = d;
            if (!d) {
                cli_error("out of memory reading %s", path);
                rc = VG_EXIT_RUNTIME;
                break;
            }
        }
        f->n[n] = v[2];
        f->T[n] = v[2] > 0.0 ? v[3] : 0.0;
        f->Tx[n] = v[2] > 0.0 ? v[4] : NAN;
        f->Ty[n] = v[2] > 0.0 ? v[5] : NAN;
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

void cli_json_run_energy(vg_json *j, const vg_run *r, double force_scale)
{
    const vg_run_summary m = vg_run_summary_get(r);
    const vg_engine *e = vg_run_engine(r);
    const vg_engine_stats es = vg_engine_stats_get(e);
    vg_json_num(j, "kinetic_energy_initial", m.ke_initial);
    vg_json_num(j, "kinetic_energy_final", m.ke_final);
    vg_json_num(j, "temperature_final", m.ke_final / (double)vg_engine_n_particles(e));
    vg_json_num(j, "wall_energy", es.wall.energy);
    vg_json_num(j, "wall_momentum", es.wall.momentum);
    vg_json_u64(j, "wall_hits", es.wall.hits);
    vg_json_num(j, "dissipated", es.dissipated);
    /* CPU time of this process, all threads (a resumed run counts only its own part) */
    vg_json_num(j, "cpu_seconds", (double)clock() / (double)CLOCKS_PER_SEC);
    vg_json_num(j, "energy_balance_residual",
                (m.ke_final - m.ke_initial) - (es.wall.energy - es.dissipated));
    vg_json_num(j, "sampled_from", m.window_start);
    vg_json_num(j, "mean_wall_power", m.mean_wall_power);
    vg_json_num(j, "mean_dissipation", m.mean_dissipation);
    if (vg_engine_units_get(e).wall != VG_WALL_PERIODIC)
        vg_json_num(j, "wall_pressure_over_nbar", m.mean_wall_force * force_scale);
}

#define FINAL_NAME "final.vgck"

int cli_write_final(const char *dir, const vg_engine *e)
{
    char p[4096];
    vg_ckpt_writer *w = NULL;
    if (vg_io_join(p, sizeof p, dir, FINAL_NAME) != VG_OK ||
        vg_ckpt_writer_open(p, vg_engine_type_of(e)->ckpt_kind, &w) != VG_OK) {
        cli_error("%s", vg_errmsg());
        return VG_EXIT_RUNTIME;
    }
    if (vg_engine_save_to(e, w) != VG_OK) {
        char msg[512];
        snprintf(msg, sizeof msg, "%s", vg_errmsg());
        vg_ckpt_writer_abort(w);
        cli_error("%s not written: %s", p, msg);
        return VG_EXIT_RUNTIME;
    }
    if (vg_ckpt_writer_commit(w) != VG_OK) {
        cli_error("%s", vg_errmsg());
        return VG_EXIT_RUNTIME;
    }
    return VG_EXIT_OK;
}

void cli_state_free(cli_state *s)
{
    free(s->xyv);
    memset(s, 0, sizeof *s);
}

int cli_read_state(const char *dir, cli_state *s)
{
    memset(s, 0, sizeof *s);
    char p[4096];
    if (vg_io_join(p, sizeof p, dir, FINAL_NAME) != VG_OK) {
        cli_error("%s", vg_errmsg());
        return VG_EXIT_USAGE;
    }
    if (!vg_io_exists(p)) {
        cli_error("--init-from %s: no %s there (a dsmc or md run directory holds one at its end)",
                  dir, FINAL_NAME);
        return VG_EXIT_USAGE;
    }
    vg_engine *e = NULL;
    if (vg_engine_load_file(p, &e) != VG_OK) {
        cli_error("--init-from %s: %s", dir, vg_errmsg());
        return VG_EXIT_USAGE;
    }
    const vg_engine_units u = vg_engine_units_get(e);
    const vg_engine_view v = vg_engine_view_get(e);
    s->xyv = malloc(4 * v.n * sizeof *s->xyv);
    if (!s->xyv) {
        vg_engine_free(e);
        cli_error("out of memory reading %s", p);
        return VG_EXIT_RUNTIME;
    }
    s->n = v.n;
    s->lx = u.lx;
    s->ly = u.ly;
    s->margin = u.margin;
    memcpy(s->xyv, v.x, v.n * sizeof *v.x);
    memcpy(s->xyv + v.n, v.y, v.n * sizeof *v.y);
    memcpy(s->xyv + 2 * v.n, v.vx, v.n * sizeof *v.vx);
    memcpy(s->xyv + 3 * v.n, v.vy, v.n * sizeof *v.vy);
    vg_engine_free(e);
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
