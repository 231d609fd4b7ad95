/* SPDX-License-Identifier: GPL-3.0-or-later */
/* vibrogas hydro and vibrogas bifurcation: steady 2D hydrostatic states (docs/hydro.md). */
/* mallopt's M_MMAP_MAX and M_TRIM_THRESHOLD (glibc) */
#define _DEFAULT_SOURCE 1
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif

#include "cli.h"
#include "vibrogas/hydro.h"
#include "vibrogas/io.h"

static const char *const wall_names[] = {"vibrating", "thermal", NULL};
static const char *const sonine_names[] = {"full", "maxwell", NULL};
static const char *const kind_names[] = {"state", "branch_point", "fold"};

/* Options both commands share. */
typedef struct hy_common {
    double alpha, xi, lx, bx, by, max_density, enskog;
    int wall, sonine, force, quiet;
    size_t grid[2], bins[2];
    const char *out;
    cli_ctx *cli; /* the invocation (provenance, directories made) */
} hy_common;

#define HY_COMMON_OPTS(c)                                                                           \
    {"alpha",                                                                                       \
     0,                                                                                             \
     CLI_DOUBLE,                                                                                    \
     &(c).alpha,                                                                                    \
     "A",                                                                                           \
     "restitution coefficient (default 0.95)",                                                      \
     CLI_LO_OPEN | CLI_HI_OPEN,                                                                     \
     0.0,                                                                                           \
     1.0,                                                                                           \
     NULL,                                                                                          \
     0},                                                                                            \
        {"xi",                                                                                      \
         0,                                                                                         \
         CLI_DOUBLE,                                                                                \
         &(c).xi,                                                                                   \
         "X",                                                                                       \
         "xi_x* of the box, in (0, 5]",                                                             \
         CLI_LO_OPEN | CLI_HI_CLOSED,                                                               \
         0.0,                                                                                       \
         5.0,                                                                                       \
         NULL,                                                                                      \
         0},                                                                                        \
        {"lx",        0,   CLI_DOUBLE, &(c).lx, "LX", "or L_x in lambda_bar (xi_x* = sqrt(a) L_x)", \
         CLI_LO_OPEN, 0.0, 0.0,        NULL,    0},                                                 \
        {"wall",                                                                                    \
         0,                                                                                         \
         CLI_CHOICE,                                                                                \
         &(c).wall,                                                                                 \
         "vibrating|thermal",                                                                       \
         "driving wall (default vibrating)",                                                        \
         0,                                                                                         \
         0,                                                                                         \
         0,                                                                                         \
         wall_names,                                                                                \
         0},                                                                                        \
        {"sonine",                                                                                  \
         0,                                                                                         \
         CLI_CHOICE,                                                                                \
         &(c).sonine,                                                                               \
         "full|maxwell",                                                                            \
         "a(alpha), e(alpha) with a2 (default) or a2 = 0",                                          \
         0,                                                                                         \
         0,                                                                                         \
         0,                                                                                         \
         sonine_names,                                                                              \
         0},                                                                                        \
        {"grid", 0, CLI_GRID, (c).grid, "NX:NY", "nodes in x and y, 8..4000 (default 64:64)",       \
         0,      0, 0,        NULL,     0},                                                         \
        {"stretch-x",                                                                               \
         0,                                                                                         \
         CLI_DOUBLE,                                                                                \
         &(c).bx,                                                                                   \
         "B",                                                                                       \
         "node refinement toward x = L_x, 0..8 (default 2)",                                        \
         CLI_LO_CLOSED | CLI_HI_CLOSED,                                                             \
         0.0,                                                                                       \
         8.0,                                                                                       \
         NULL,                                                                                      \
         0},                                                                                        \
        {"stretch-y",                                                                               \
         0,                                                                                         \
         CLI_DOUBLE,                                                                                \
         &(c).by,                                                                                   \
         "B",                                                                                       \
         "node refinement toward both side walls, 0..8 (default 1.5)",                              \
         CLI_LO_CLOSED | CLI_HI_CLOSED,                                                             \
         0.0,                                                                                       \
         8.0,                                                                                       \
         NULL,                                                                                      \
         0},                                                                                        \
        {"max-density",                                                                             \
         0,                                                                                         \
         CLI_DOUBLE,                                                                                \
         &(c).max_density,                                                                          \
         "N",                                                                                       \
         "follow the nonuniform branch up to max n/n_bar = N (default 10x the uniform state's, "    \
         ">= 200)",                                                                                 \
         CLI_LO_OPEN,                                                                               \
         1.0,                                                                                       \
         0.0,                                                                                       \
         NULL,                                                                                      \
         0},                                                                                        \
        {"bins",   0,       CLI_GRID,                                                               \
         (c).bins, "MX:MY", "bins of fields.csv (default the engines': round(2 L_x):round(2 L_y))", \
         0,        0,       0,                                                                      \
         NULL,     0},                                                                              \
        {"enskog",                                                                                  \
         0,                                                                                         \
         CLI_DOUBLE,                                                                                \
         &(c).enskog,                                                                               \
         "NU",                                                                                      \
         "the Enskog (dense) gas at mean area fraction NU, 0 <= NU < 0.8 (docs/hydro.md 7; "        \
         "vibrating wall)",                                                                         \
         CLI_LO_CLOSED | CLI_HI_OPEN,                                                               \
         0.0,                                                                                       \
         0.8,                                                                                       \
         NULL,                                                                                      \
         0},                                                                                        \
        {"quiet", 'q', CLI_FLAG, &(c).quiet, NULL, "no progress line on the terminal",              \
         0,       0,   0,        NULL,       0},                                                    \
        {"force", 0, CLI_FLAG, &(c).force, NULL, "overwrite a previous run in DIR",                 \
         0,       0, 0,        NULL,       0},                                                      \
    {                                                                                               \
        "out", 'o', CLI_STRING, &(c).out, "DIR", "output directory (required)", 0, 0, 0, NULL, 0    \
    }

static hy_common common_default(void)
{
    hy_common c = {0.95, NAN, NAN, 2.0, 1.5, 200.0, 0.0, 0, 0, 0, 0, {64, 64}, {0, 0}, NULL, NULL};
    return c;
}

/*
 * Each Newton step factorises a sparse matrix whose LU (tens of MB on the larger grids)
 * UMFPACK allocates and frees again. glibc serves such blocks by mmap, so every factorisation
 * pays for fresh zeroed pages: on a 100 x 300 grid that doubled the time of a branch
 * (bench/bench_hydro.c). These commands keep them in the heap instead.
 */
static void heap_for_factorisations(void)
{
#ifdef __GLIBC__
    mallopt(M_MMAP_MAX, 0);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
}

/* Checks the shared options and makes the solver; an exit status. */
static int make_solver(hy_common *c, cli_opt *opts, size_t n_opts, vg_hydro **h)
{
    int have_xi = cli_find(opts, n_opts, "xi")->seen, have_lx = cli_find(opts, n_opts, "lx")->seen;
    if (have_xi == have_lx) {
        cli_error("give exactly one of --xi X and --lx LX");
        return VG_EXIT_USAGE;
    }
    if (!c->out) {
        cli_error("-o DIR is required");
        return VG_EXIT_USAGE;
    }
    double a = vg_transport_a(c->alpha, (vg_sonine)c->sonine);
    if (!(a > 0.0)) {
        cli_error("a(alpha) <= 0 at alpha = %g: no reference state", c->alpha);
        return VG_EXIT_USAGE;
    }
    if (have_lx) c->xi = sqrt(a) * c->lx;
    if (!(c->xi > 0.0 && c->xi <= 5.0)) {
        cli_error("--lx %g gives xi_x* = %g, outside (0, 5]", c->lx, c->xi);
        return VG_EXIT_USAGE;
    }
    vg_hydro_params p = vg_hydro_params_default();
    p.alpha = c->alpha;
    p.sonine = (vg_sonine)c->sonine;
    p.xi_star = c->xi;
    p.wall = (vg_stability_wall)c->wall;
    p.nx = c->grid[0];
    p.ny = c->grid[1];
    p.stretch_x = c->bx;
    p.stretch_y = c->by;
    p.enskog_nu = c->enskog;
    if (c->enskog > 0.0 && c->wall != 0) {
        cli_error("--enskog is implemented for the vibrating wall only");
        return VG_EXIT_USAGE;
    }
    if (p.nx < 8 || p.ny < 8 || p.nx > 4000 || p.ny > 4000) {
        cli_error("--grid %zu:%zu: each of NX, NY must be in 8..4000", p.nx, p.ny);
        return VG_EXIT_USAGE;
    }
    int rc = cli_prepare_outdir(c->cli, c->out, c->force);
    if (rc != VG_EXIT_OK) return rc;
    heap_for_factorisations();
    if (vg_hydro_new(&p, h) != VG_OK) {
        cli_error("%s", vg_errmsg());
        return VG_EXIT_RUNTIME;
    }
    /* The uniform state itself is dense at the far wall for large xi* ((2 xi* + sinh 2 xi*) /
     * (4 xi*): 551 at xi* = 5); the limit must lie above it. By default 10 times it, at least
     * 200. */
    vg_hydro_obs o;
    if (vg_hydro_observe(*h, &o) != VG_OK) {
        cli_error("%s", vg_errmsg());
        vg_hydro_free(*h);
        *h = NULL;
        return VG_EXIT_RUNTIME;
    }
    if (!cli_find(opts, n_opts, "max-density")->seen) {
        c->max_density = fmax(200.0, 10.0 * o.max_n_over_nbar);
        /* The Enskog gas cannot pass the area fraction 0.8: stop just below it. */
        if (c->enskog > 0.0) c->max_density = fmin(c->max_density, 0.78 / c->enskog);
    } else if (!(c->max_density > o.max_n_over_nbar)) {
        cli_error("--max-density %g is below the uniform state's own max n/n_bar = %g at "
                  "xi_x* = %g",
                  c->max_density, o.max_n_over_nbar, c->xi);
        vg_hydro_free(*h);
        *h = NULL;
        return VG_EXIT_USAGE;
    }
    return VG_EXIT_OK;
}

/* ---------------------------------------------------------------- picking states at Delta */

/* The branch-1 states next to one Delta (up to 8: a subcritical branch crosses it twice). */
typedef struct hy_pick {
    double target;
    size_t n;
    struct {
        double *u, L, delta, f1;
        int unstable;
    } c[8];
} hy_pick;

typedef struct hy_watch {
    hy_pick *picks;
    size_t n_picks;
    double *prev_u, prev_L, prev_d, prev_f1;
    int prev_unst, have_prev;
    FILE *rows;    /* bifurcation.csv, or NULL */
    int progress;  /* progress line on stderr */
    size_t states; /* branch-1 states seen */
    size_t max_states;
    double t0;
} hy_watch;

static int keep(hy_pick *pk, const double *u, size_t n, double L, double d, double f1, int unst)
{
    if (pk->n == 8) return 0;
    double *cp = malloc(n * sizeof *cp);
    if (!cp) return -1;
    memcpy(cp, u, n * sizeof *cp);
    pk->c[pk->n].u = cp;
    pk->c[pk->n].L = L;
    pk->c[pk->n].delta = d;
    pk->c[pk->n].f1 = f1;
    pk->c[pk->n].unstable = unst;
    pk->n++;
    return 0;
}

static void num(FILE *fp, double v)
{
    if (isfinite(v)) fprintf(fp, "%.10g", v);
}

static void write_row(FILE *fp, int branch, vg_hydro_kind kind, const vg_hydro_obs *o)
{
    const double head[4] = {o->delta, o->f1, o->max_n_over_nbar, o->p};
    const double tail[4] = {o->sigma_c, o->L, o->min_T, o->nodes_per_half_width};
    for (int k = 0; k < 4; ++k) {
        num(fp, head[k]);
        fputc(',', fp);
    }
    fprintf(fp, "%d,", branch);
    if (o->n_unstable >= 0) fprintf(fp, "%d", o->n_unstable == 0);
    fprintf(fp, ",%s,", kind_names[kind]);
    if (o->n_unstable >= 0) fprintf(fp, "%d", o->n_unstable);
    for (int k = 0; k < 4; ++k) {
        fputc(',', fp);
        num(fp, tail[k]);
    }
    fputc('\n', fp);
}

static int watch_fn(void *ctx, int branch, vg_hydro_kind kind, const vg_hydro_obs *o,
                    const vg_hydro *h)
{
    hy_watch *w = ctx;
    if (w->rows) write_row(w->rows, branch, kind, o);
    if (branch != 1 || kind != VG_HYDRO_REGULAR) return 0;
    const size_t n = vg_hydro_size(h);
    const double *u = vg_hydro_u(h);
    ++w->states;
    if (w->progress)
        fprintf(stderr,
                "\rbifurcation: nonuniform state %zu (at most %zu), Delta = %.6f, |f1| = %.4f, "
                "max n/n_bar = %.4g, %.0f s   ",
                w->states, w->max_states, o->delta, o->f1, o->max_n_over_nbar,
                cli_wall_clock() - w->t0);
    for (size_t i = 0; i < w->n_picks && w->have_prev; ++i) {
        hy_pick *pk = &w->picks[i];
        if ((w->prev_d - pk->target) * (o->delta - pk->target) > 0.0) continue;
        int near_new = fabs(o->delta - pk->target) <= fabs(w->prev_d - pk->target);
        int rc = near_new ? keep(pk, u, n, o->L, o->delta, o->f1, o->n_unstable)
                          : keep(pk, w->prev_u, n, w->prev_L, w->prev_d, w->prev_f1, w->prev_unst);
        if (rc) return 1;
    }
    if (w->n_picks) {
        memcpy(w->prev_u, u, n * sizeof *u);
        w->prev_L = o->L;
        w->prev_d = o->delta;
        w->prev_f1 = o->f1;
        w->prev_unst = o->n_unstable;
    }
    w->have_prev = 1;
    return 0;
}

static void picks_free(hy_pick *p, size_t n)
{
    for (size_t i = 0; i < n; ++i)
        for (size_t k = 0; k < p[i].n; ++k)
            free(p[i].c[k].u);
}

/* Sets the solver to the nonuniform state at pk->target: the stable crossing with the largest
 * |f1| (or the largest |f1|), refined by Newton at exactly that Delta. 1 if there is none. */
static int settle_pick(vg_hydro *h, const hy_pick *pk, int *unstable)
{
    int best = -1;
    for (size_t k = 0; k < pk->n; ++k) {
        int better = best < 0 || (pk->c[k].unstable == 0 && pk->c[best].unstable != 0) ||
                     ((pk->c[k].unstable == 0) == (pk->c[best].unstable == 0) &&
                      pk->c[k].f1 > pk->c[best].f1);
        if (better) best = (int)k;
    }
    if (best < 0) return 1;
    *unstable = pk->c[best].unstable;
    if (vg_hydro_set_state(h, pk->c[best].u, pk->c[best].L, pk->c[best].delta) != VG_OK ||
        vg_hydro_solve(h, pk->target) != VG_OK)
        return -1;
    return 0;
}

/* ---------------------------------------------------------------- outputs */

typedef struct fields_job {
    const vg_hydro *h;
    size_t mx, my;
} fields_job;

static void default_bins(const vg_hydro *h, const size_t bins[2], size_t *mx, size_t *my)
{
    double lx = vg_hydro_lx(h), ly = lx * vg_hydro_delta(h);
    *mx = bins[0] ? bins[0] : (size_t)lround(2.0 * lx);
    *my = bins[1] ? bins[1] : (size_t)lround(2.0 * ly);
    if (*mx < 1) *mx = 1;
    if (*my < 1) *my = 1;
}

static int write_fields(FILE *fp, const void *ctx)
{
    const fields_job *jb = ctx;
    const size_t nb = jb->mx * jb->my;
    double *n = malloc(2 * nb * sizeof *n);
    if (!n) {
        cli_error("out of memory");
        return VG_EXIT_RUNTIME;
    }
    double *T = n + nb;
    if (vg_hydro_bins(jb->h, jb->mx, jb->my, n, T) != VG_OK) {
        free(n);
        cli_error("%s", vg_errmsg());
        return VG_EXIT_RUNTIME;
    }
    double lx = vg_hydro_lx(jb->h), ly = lx * vg_hydro_delta(jb->h);
    fprintf(fp, "x,y,n,T,Tx,Ty,ux,uy\n");
    for (size_t iy = 0; iy < jb->my; ++iy)
        for (size_t ix = 0; ix < jb->mx; ++ix) {
            size_t b = iy * jb->mx + ix;
            fprintf(fp, "%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,0,0\n",
                    ((double)ix + 0.5) / (double)jb->mx * lx,
                    ((double)iy + 0.5) / (double)jb->my * ly, n[b], T[b], T[b], T[b]);
        }
    free(n);
    return VG_EXIT_OK;
}

static int write_nodes(FILE *fp, const void *ctx)
{
    const fields_job *jb = ctx;
    const vg_hydro *h = jb->h;
    const double *xs = vg_hydro_xnodes(h), *ys = vg_hydro_ynodes(h), *u = vg_hydro_u(h);
    const size_t n = vg_hydro_size(h), nx = n / vg_hydro_ny(h);
    double lx = vg_hydro_lx(h), ly = lx * vg_hydro_delta(h);
    double *nn = malloc(n * sizeof *nn);
    if (!nn || vg_hydro_n_over_nbar(h, nn) != VG_OK) {
        free(nn);
        cli_error("nodes: %s", vg_errmsg());
        return VG_EXIT_RUNTIME;
    }
    fprintf(fp, "x,y,n,T\n");
    for (size_t b = 0; b < n; ++b) {
        double th = pow(u[b], 2.0 / 3.0);
        fprintf(fp, "%.10g,%.10g,%.10g,%.10g\n", xs[b % nx] * lx, ys[b / nx] * ly, nn[b],
                th * vg_hydro_tscale(h));
    }
    free(nn);
    return VG_EXIT_OK;
}

static int emit_in(const char *dir, const char *name, int (*fn)(FILE *, const void *),
                   const void *ctx)
{
    char path[4096];
    if (vg_io_join(path, sizeof path, dir, name) != VG_OK) {
        cli_error("%s", vg_errmsg());
        return VG_EXIT_RUNTIME;
    }
    return cli_emit(path, fn, ctx);
}

static void json_params(vg_json *j, const hy_common *c, const vg_hydro *h)
{
    vg_json_object(j, "parameters");
    vg_json_num(j, "alpha", c->alpha);
    vg_json_str(j, "sonine", sonine_names[c->sonine]);
    vg_json_str(j, "wall", wall_names[c->wall]);
    vg_json_num(j, "xi_x", c->xi);
    vg_json_num(j, "lx", vg_hydro_lx(h));
    vg_json_int(j, "grid_x", (long long)c->grid[0]);
    vg_json_int(j, "grid_y", (long long)c->grid[1]);
    vg_json_num(j, "stretch_x", c->bx);
    vg_json_num(j, "stretch_y", c->by);
    vg_json_num(j, "max_density", c->max_density);
    vg_json_num(j, "enskog_nu", c->enskog);
    vg_json_close(j);
}

static void json_units(vg_json *j, const hy_common *c)
{
    const char *tu = c->wall == 0 ? "m v_b^2" : "T_w";
    vg_json_object(j, "units");
    vg_json_str(j, "x", "lambda_bar");
    vg_json_str(j, "y", "lambda_bar");
    vg_json_str(j, "lx", "lambda_bar");
    vg_json_str(j, "n", "n_bar");
    vg_json_str(j, "T", tu);
    vg_json_str(j, "Tx", tu);
    vg_json_str(j, "Ty", tu);
    vg_json_str(j, "ux", c->wall == 0 ? "v_b" : "sqrt(T_w/m)");
    vg_json_str(j, "uy", c->wall == 0 ? "v_b" : "sqrt(T_w/m)");
    vg_json_str(j, "p", c->wall == 0 ? "n_bar m v_b^2" : "n_bar T_w");
    vg_json_str(j, "min_T", tu);
    vg_json_str(j, "max_n_over_nbar", "1");
    vg_json_str(j, "f1", "1");
    vg_json_str(j, "L", "1 (X(L_x), docs/hydro.md 1)");
    vg_json_str(j, "sigma", "pseudo-time of docs/hydro.md 3 (sign only is physical)");
    vg_json_close(j);
}

static void json_obs(vg_json *j, const char *key, const vg_hydro_obs *o)
{
    vg_json_object(j, key);
    vg_json_num(j, "delta", o->delta);
    vg_json_num(j, "f1", o->f1);
    vg_json_num(j, "max_n_over_nbar", o->max_n_over_nbar);
    vg_json_num(j, "min_T", o->min_T);
    vg_json_num(j, "p", o->p);
    vg_json_num(j, "L", o->L);
    vg_json_num(j, "nodes_per_half_width", o->nodes_per_half_width);
    vg_json_int(j, "newton_iterations", o->newton_iterations);
    vg_json_num(j, "residual", o->residual);
    if (o->n_unstable >= 0) vg_json_int(j, "n_unstable", o->n_unstable);
    vg_json_close(j);
}

typedef int (*hy_json_body)(vg_json *j, const void *ctx);

static int write_run_json(const char *dir, const char *command, const hy_common *c,
                          const vg_hydro *h, hy_json_body body, const void *ctx)
{
    char path[4096];
    vg_afile *af = NULL;
    if (vg_io_join(path, sizeof path, dir, "run.json") != VG_OK ||
        vg_afile_open(path, &af) != VG_OK) {
        cli_error("%s", vg_errmsg());
        return VG_EXIT_RUNTIME;
    }
    vg_json j;
    vg_json_begin(&j, vg_afile_stream(af));
    vg_json_provenance(&j, c->cli->argc, c->cli->argv);
    vg_json_str(&j, "command", command);
    json_params(&j, c, h);
    int rc = body(&j, ctx);
    json_units(&j, c);
    vg_json_end(&j);
    if (rc != VG_EXIT_OK) {
        vg_afile_abort(af);
        return rc;
    }
    if (vg_afile_commit(af) != VG_OK) {
        cli_error("%s", vg_errmsg());
        return VG_EXIT_RUNTIME;
    }
    return VG_EXIT_OK;
}

/* Writes fields.csv (or fields_<tag>.csv) and nodes.csv of the solver's state. */
static int write_state(const char *dir, const hy_common *c, const vg_hydro *h, const char *tag)
{
    fields_job jb = {h, 0, 0};
    default_bins(h, c->bins, &jb.mx, &jb.my);
    char f[96], nn[96];
    snprintf(f, sizeof f, "fields%s%s.csv", tag ? "_" : "", tag ? tag : "");
    snprintf(nn, sizeof nn, "nodes%s%s.csv", tag ? "_" : "", tag ? tag : "");
    int rc = emit_in(dir, f, write_fields, &jb);
    if (rc == VG_EXIT_OK) rc = emit_in(dir, nn, write_nodes, &jb);
    return rc;
}

/* Runs the continuation with the watcher; an exit status. */
static int run_continuation(vg_hydro *h, const vg_hydro_cont *ct, hy_watch *w, vg_hydro_summary *sm)
{
    w->prev_u = malloc(vg_hydro_size(h) * sizeof *w->prev_u);
    if (!w->prev_u) {
        cli_error("out of memory");
        return VG_EXIT_RUNTIME;
    }
    w->t0 = cli_wall_clock();
    vg_status st = vg_hydro_bifurcation(h, ct, watch_fn, w, sm);
    if (w->progress && w->states) fputc('\n', stderr);
    free(w->prev_u);
    w->prev_u = NULL;
    if (st != VG_OK) {
        cli_error("continuation: %s", vg_errmsg());
        return VG_EXIT_RUNTIME;
    }
    return VG_EXIT_OK;
}

/* ---------------------------------------------------------------- vibrogas hydro */

typedef struct hydro_result {
    const vg_hydro_obs *o;
    const vg_hydro_summary *sm;
    const char *branch;
} hydro_result;

static int hydro_body(vg_json *j, const void *ctx)
{
    const hydro_result *r = ctx;
    vg_json_object(j, "results");
    vg_json_str(j, "branch", r->branch);
    if (r->sm) {
        vg_json_num(j, "delta_branch", r->sm->delta_branch);
        vg_json_num(j, "delta_fold", r->sm->delta_fold);
    }
    vg_json_close(j);
    json_obs(j, "state", r->o);
    return VG_EXIT_OK;
}

int cmd_hydro(cli_ctx *ctx, int argc, char **argv)
{
    hy_common c = common_default();
    c.cli = ctx;
    double delta = NAN;
    int only_1d = 0;
    cli_opt opts[] = {
        {"delta", 0, CLI_DOUBLE, &delta, "D", "aspect ratio L_y/L_x in (0, 1e4] (required)",
         CLI_LO_OPEN | CLI_HI_CLOSED, 0.0, 1e4, NULL, 0},
        {"uniform", 0, CLI_FLAG, &only_1d, NULL,
         "the y-independent state (the 1D reference state on the grid) even past the branch "
         "point",
         0, 0, 0, NULL, 0},
        HY_COMMON_OPTS(c),
    };
    const size_t n_opts = sizeof opts / sizeof opts[0];
    int rc =
        cli_start(ctx, opts, n_opts, argc, argv,
                  "[--alpha A] (--xi X | --lx LX) --delta D [--wall vibrating|thermal]\n"
                  "       [--grid NX:NY] [--stretch-x B] [--stretch-y B] [--uniform] -o DIR",
                  "One steady hydrostatic state of the 2D granular Navier-Stokes equations\n"
                  "(uniform pressure, no flow; docs/hydro.md). Below the branch point of the\n"
                  "q = 1 mode it is the 1D reference state. Above it the state on the\n"
                  "nonuniform branch (cluster at y = 0), found by continuation from the branch\n"
                  "point; where that branch crosses D twice (subcritical) the stable one. Writes\n"
                  "fields.csv (the engines' format and bins), nodes.csv (the solver's nodes) and\n"
                  "run.json (observables, units).");
    if (rc >= 0) return rc;
    if (!cli_find(opts, n_opts, "delta")->seen) {
        cli_error("--delta D is required");
        return VG_EXIT_USAGE;
    }
    vg_hydro *h = NULL;
    if ((rc = make_solver(&c, opts, n_opts, &h)) != VG_EXIT_OK) return rc;
    vg_hydro_summary sm = {0};
    const char *branch = "uniform";
    int unstable = -1;
    if (!only_1d) {
        hy_pick pk = {delta, 0, {{0}}};
        hy_watch w = {&pk, 1, NULL, 0, 0, 0, 0, 0, NULL, !c.quiet && isatty(2), 0, 400, 0};
        vg_hydro_cont ct = vg_hydro_cont_default(0.06, delta > 1.0 ? 4.0 * delta : 4.0);
        ct.points_1d = 2;
        ct.max_points = 400;
        ct.max_n_over_nbar = c.max_density;
        rc = run_continuation(h, &ct, &w, &sm);
        if (rc == VG_EXIT_OK) {
            int s = settle_pick(h, &pk, &unstable);
            if (s < 0) {
                cli_error("Newton failed at Delta = %g from the nearest state: %s", delta,
                          vg_errmsg());
                rc = VG_EXIT_RUNTIME;
            } else if (s == 0) {
                branch = "nonuniform";
            } else if (isfinite(sm.delta_branch) && delta > sm.delta_branch &&
                       strstr(sm.stop, "max n/n_bar")) {
                cli_error("the nonuniform branch reaches max n/n_bar = %g before Delta = %g "
                          "(the cluster collapses toward the corner; raise --max-density, or "
                          "--uniform for the 1D state)",
                          c.max_density, delta);
                rc = VG_EXIT_RUNTIME;
            }
        }
        picks_free(&pk, 1);
    }
    if (rc == VG_EXIT_OK && strcmp(branch, "uniform") == 0) vg_hydro_reset_1d(h, delta);
    vg_hydro_obs o;
    if (rc == VG_EXIT_OK && vg_hydro_observe(h, &o) != VG_OK) {
        cli_error("%s", vg_errmsg());
        rc = VG_EXIT_RUNTIME;
    }
    if (rc == VG_EXIT_OK) {
        o.n_unstable = unstable;
        hydro_result r = {&o, only_1d ? NULL : &sm, branch};
        rc = write_state(c.out, &c, h, NULL);
        if (rc == VG_EXIT_OK) rc = write_run_json(c.out, "hydro", &c, h, hydro_body, &r);
    }
    vg_hydro_free(h);
    return rc;
}

/* ---------------------------------------------------------------- vibrogas bifurcation */

typedef struct bif_result {
    const vg_hydro_summary *sm;
    const hy_pick *picks;
    size_t n_picks;
    const int *written;
} bif_result;

static int bif_body(vg_json *j, const void *ctx)
{
    const bif_result *r = ctx;
    const vg_hydro_summary *sm = r->sm;
    vg_json_object(j, "results");
    vg_json_num(j, "delta_branch", sm->delta_branch);
    if (sm->subcritical >= 0)
        vg_json_str(j, "bifurcation", sm->subcritical ? "subcritical" : "supercritical");
    vg_json_num(j, "delta_fold", sm->delta_fold);
    vg_json_num(j, "f1_fold", sm->f1_fold);
    vg_json_num(j, "f1_squared_slope", sm->f1sq_slope);
    vg_json_u64(j, "nonuniform_states", sm->points);
    vg_json_str(j, "stop", sm->stop);
    vg_json_array(j, "states_written");
    for (size_t i = 0; i < r->n_picks; ++i)
        if (r->written[i]) vg_json_num(j, NULL, r->picks[i].target);
    vg_json_close(j);
    vg_json_close(j);
    return VG_EXIT_OK;
}

static int parse_list(const char *s, double *v, size_t cap, size_t *n)
{
    *n = 0;
    const char *q = s;
    for (;;) {
        char *end;
        double x = strtod(q, &end);
        if (end == q || !(x > 0.0 && x <= 1e4) || *n == cap || (*end && *end != ',')) return -1;
        v[(*n)++] = x;
        if (!*end) return 0;
        q = end + 1;
    }
}

typedef struct bif_rows {
    const vg_hydro_cont *ct;
    hy_watch *w;
    vg_hydro *h;
    vg_hydro_summary *sm;
    int rc;
} bif_rows;

static int bif_table(FILE *fp, const void *ctx)
{
    bif_rows *br = (bif_rows *)(uintptr_t)ctx;
    fprintf(fp, "delta,f1,max_n_over_nbar,p,branch,stable,kind,n_unstable,sigma,L,min_T,"
                "nodes_per_half_width\n");
    br->w->rows = fp;
    br->rc = run_continuation(br->h, br->ct, br->w, br->sm);
    br->w->rows = NULL;
    return br->rc;
}

/* fields_<D>.csv and nodes_<D>.csv of each requested Delta on branch 1. */
static int write_picks(vg_hydro *h, const hy_common *c, hy_pick *picks, size_t n, int *written)
{
    for (size_t i = 0; i < n; ++i) {
        int unst;
        int s = settle_pick(h, &picks[i], &unst);
        if (s > 0) {
            cli_warn("--states: the nonuniform branch does not reach Delta = %g", picks[i].target);
            continue;
        }
        if (s < 0) {
            cli_warn("--states: Newton failed at Delta = %g", picks[i].target);
            continue;
        }
        char tag[64];
        snprintf(tag, sizeof tag, "%.6g", picks[i].target);
        int rc = write_state(c->out, c, h, tag);
        if (rc != VG_EXIT_OK) return rc;
        written[i] = 1;
    }
    return VG_EXIT_OK;
}

int cmd_bifurcation(cli_ctx *ctx, int argc, char **argv)
{
    hy_common c = common_default();
    c.cli = ctx;
    double range[2] = {NAN, NAN}, ds = 0.02, ds_max = 0.1;
    size_t points_1d = 41, max_states = 200;
    int eigen = 0;
    const char *dr = NULL, *states = NULL;
    cli_opt opts[] = {
        {"delta", 0, CLI_STRING, &dr, "MIN:MAX", "range of Delta followed (required)", 0, 0, 0,
         NULL, 0},
        {"points-1d", 0, CLI_SIZE, &points_1d, "N",
         "states of the uniform branch reported, 2..10000 (default 41)",
         CLI_LO_CLOSED | CLI_HI_CLOSED, 2.0, 1e4, NULL, 0},
        {"max-states", 0, CLI_SIZE, &max_states, "M",
         "most states on the nonuniform branch, 2..100000 (default 200)",
         CLI_LO_CLOSED | CLI_HI_CLOSED, 2.0, 1e5, NULL, 0},
        {"ds", 0, CLI_DOUBLE, &ds, "S", "first arclength step (relative change, default 0.02)",
         CLI_LO_OPEN | CLI_HI_CLOSED, 0.0, 1.0, NULL, 0},
        {"ds-max", 0, CLI_DOUBLE, &ds_max, "S", "largest arclength step (default 0.1)",
         CLI_LO_OPEN | CLI_HI_CLOSED, 0.0, 1.0, NULL, 0},
        {"eigen", 0, CLI_FLAG, &eigen, NULL,
         "also follow the critical mode's eigenvalue (column sigma)", 0, 0, 0, NULL, 0},
        {"states", 0, CLI_STRING, &states, "D1,D2,...",
         "write fields_D.csv, nodes_D.csv of the nonuniform state at these Delta", 0, 0, 0, NULL,
         0},
        HY_COMMON_OPTS(c),
    };
    const size_t n_opts = sizeof opts / sizeof opts[0];
    int rc =
        cli_start(ctx, opts, n_opts, argc, argv,
                  "[--alpha A] (--xi X | --lx LX) --delta MIN:MAX [--wall vibrating|thermal]\n"
                  "       [--grid NX:NY] [--stretch-x B] [--stretch-y B] [--max-states M]\n"
                  "       [--max-density N] [--states D1,D2,...] [--eigen] [--quiet] -o DIR",
                  "Bifurcation diagram of the hydrostatic states (docs/hydro.md): the uniform\n"
                  "branch (0) with its stability, the branch point of the q = 1 mode, and the\n"
                  "nonuniform branch (1) followed by pseudo-arclength continuation through\n"
                  "folds. bifurcation.csv: delta, f1, max_n_over_nbar, p, branch, stable (1/0),\n"
                  "kind (state, branch_point, fold), n_unstable, sigma, L, min_T,\n"
                  "nodes_per_half_width (resolution of the densest region). run.json: the branch\n"
                  "point, super- or subcritical, the fold, d|f1|^2/dDelta, units.");
    if (rc >= 0) return rc;
    char *end;
    if (!dr || (range[0] = strtod(dr, &end), *end != ':') ||
        (range[1] = strtod(end + 1, &end), *end) || !(range[0] > 0.0) || !(range[1] > range[0]) ||
        !(range[1] <= 1e4)) {
        cli_error("--delta expects MIN:MAX with 0 < MIN < MAX <= 1e4, got '%s'", dr ? dr : "");
        return VG_EXIT_USAGE;
    }
    if (ds_max < ds) {
        cli_error("--ds-max %g is below --ds %g", ds_max, ds);
        return VG_EXIT_USAGE;
    }
    double list[64];
    size_t n_list = 0;
    if (states && parse_list(states, list, 64, &n_list) != 0) {
        cli_error("--states expects up to 64 positive numbers separated by commas, got '%s'",
                  states);
        return VG_EXIT_USAGE;
    }
    vg_hydro *h = NULL;
    if ((rc = make_solver(&c, opts, n_opts, &h)) != VG_EXIT_OK) return rc;
    hy_pick picks[64];
    int written[64] = {0};
    for (size_t i = 0; i < n_list; ++i) {
        picks[i].target = list[i];
        picks[i].n = 0;
    }
    vg_hydro_cont ct = vg_hydro_cont_default(range[0], range[1]);
    ct.points_1d = points_1d;
    ct.max_points = max_states;
    ct.ds = ds;
    ct.ds_max = ds_max;
    ct.max_n_over_nbar = c.max_density;
    ct.eigen = eigen;
    hy_watch w = {picks, n_list,     NULL, 0, 0, 0, 0, 0, NULL, !c.quiet && isatty(2),
                  0,     max_states, 0};
    vg_hydro_summary sm = {0};
    bif_rows br = {&ct, &w, h, &sm, VG_EXIT_OK};
    char path[4096];
    if (vg_io_join(path, sizeof path, c.out, "bifurcation.csv") != VG_OK) {
        cli_error("%s", vg_errmsg());
        rc = VG_EXIT_RUNTIME;
    } else {
        rc = cli_emit(path, bif_table, &br);
    }
    if (rc == VG_EXIT_OK && !isfinite(sm.delta_branch))
        cli_warn("no branch point of the q = 1 mode in [%g, %g]", range[0], range[1]);
    if (rc == VG_EXIT_OK) rc = write_picks(h, &c, picks, n_list, written);
    if (rc == VG_EXIT_OK) {
        bif_result r = {&sm, picks, n_list, written};
        rc = write_run_json(c.out, "bifurcation", &c, h, bif_body, &r);
    }
    picks_free(picks, n_list);
    vg_hydro_free(h);
    return rc;
}
