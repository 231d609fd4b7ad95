/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Distributed sweeps (docs/architecture.md, docs/reproduction.md): under mpirun, rank 0 runs
 * the command and hands the sweep's cases to the other ranks one at a time (dynamic
 * scheduling, the most expensive expected cases first); each of them runs vg_sweep_run_case
 * and sends the result back. Results do not depend on where a case runs, so the outputs are
 * those of the single-process run. Built with VG_MPI; without it these are stubs and the tool
 * runs as one process.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cli.h"
#include "vibrogas/io.h"
#include "vibrogas/sweep.h"

#ifdef VG_HAVE_MPI
#include <mpi.h>

enum { TAG_CASE = 1, TAG_RESULT = 2, TAG_STOP = 3 };

/* A growing byte buffer for one message. */
typedef struct msg {
    unsigned char *b;
    size_t n, cap;
    int failed;
} msg;

static void put(msg *m, const void *data, size_t n)
{
    if (m->failed) return;
    if (m->n + n > m->cap) {
        size_t cap = m->cap ? 2 * m->cap : 4096;
        while (cap < m->n + n)
            cap *= 2;
        unsigned char *b = realloc(m->b, cap);
        if (!b) {
            m->failed = 1;
            return;
        }
        m->b = b;
        m->cap = cap;
    }
    memcpy(m->b + m->n, data, n);
    m->n += n;
}

static void put_str(msg *m, const char *s)
{
    uint64_t len = s ? strlen(s) + 1 : 0;
    put(m, &len, sizeof len);
    if (len) put(m, s, len);
}

/* Reads @p n bytes at *pos of a received message; 0 if it is too short. */
static int get(const unsigned char *b, size_t size, size_t *pos, void *out, size_t n)
{
    if (*pos + n > size) return 0;
    memcpy(out, b + *pos, n);
    *pos += n;
    return 1;
}

static const char *get_str(const unsigned char *b, size_t size, size_t *pos)
{
    uint64_t len = 0;
    if (!get(b, size, pos, &len, sizeof len) || len == 0 || *pos + len > size) return NULL;
    const char *s = (const char *)b + *pos;
    *pos += len;
    return s[len - 1] == '\0' ? s : NULL;
}

/* Receives the next message from @p src (MPI_ANY_SOURCE) with @p tag into a malloc'd buffer.
 * Waits by polling every millisecond: a blocking probe spins on a core, which the ranks that
 * compute need (a rank waits for most of a job). */
static unsigned char *receive(int src, int tag, int *from, int *got_tag, size_t *size)
{
    MPI_Status ms;
    int flag = 0;
    const struct timespec ms1 = {0, 1000000};
    for (;;) {
        MPI_Iprobe(src, tag, MPI_COMM_WORLD, &flag, &ms);
        if (flag) break;
        nanosleep(&ms1, NULL);
    }
    int count = 0;
    MPI_Get_count(&ms, MPI_BYTE, &count);
    unsigned char *b = malloc(count > 0 ? (size_t)count : 1);
    MPI_Recv(b, count, MPI_BYTE, ms.MPI_SOURCE, ms.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    *from = ms.MPI_SOURCE;
    *got_tag = ms.MPI_TAG;
    *size = (size_t)count;
    return b;
}

int cli_mpi_init(cli_ctx *ctx, int *argc, char ***argv)
{
    int provided = 0;
    if (MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) return -1;
    MPI_Comm_rank(MPI_COMM_WORLD, &ctx->mpi_rank);
    MPI_Comm_size(MPI_COMM_WORLD, &ctx->mpi_size);
    return 0;
}

void cli_mpi_finish(cli_ctx *ctx)
{
    if (ctx->mpi_rank == 0)
        for (int w = 1; w < ctx->mpi_size; ++w)
            MPI_Send(NULL, 0, MPI_BYTE, w, TAG_STOP, MPI_COMM_WORLD);
    MPI_Finalize();
}

int cli_mpi_worker(cli_ctx *ctx)
{
    (void)ctx;
    cli_signals_install();
    for (;;) {
        int from = 0, tag = 0;
        size_t size = 0, pos = 0;
        unsigned char *b = receive(0, MPI_ANY_TAG, &from, &tag, &size);
        if (tag == TAG_STOP) {
            free(b);
            return VG_EXIT_OK;
        }
        uint64_t idx = 0;
        vg_sweep_case c;
        const char *init = NULL, *dir = NULL;
        int ok = get(b, size, &pos, &idx, sizeof idx) && get(b, size, &pos, &c, sizeof c);
        if (ok) {
            /* The pointers of the case are the master's: replaced by this rank's. */
            init = get_str(b, size, &pos);
            dir = get_str(b, size, &pos);
            c.init_from = init;
            c.stop = &cli_signal_flag;
        }
        vg_sweep_result r;
        memset(&r, 0, sizeof r);
        if (ok)
            vg_sweep_run_case(&c, dir, &r);
        else
            r.status = VG_FAIL(VG_EFORMAT, "MPI: a malformed case message");
        msg m = {NULL, 0, 0, 0};
        put(&m, &idx, sizeof idx);
        put(&m, &r, sizeof r);
        if (r.n_series) put(&m, r.series, 3 * r.n_series * sizeof *r.series);
        put_str(&m, r.status == VG_OK ? "" : vg_errmsg());
        free(r.series);
        free(b);
        MPI_Send(m.b, m.failed ? 0 : (int)m.n, MPI_BYTE, 0, TAG_RESULT, MPI_COMM_WORLD);
        free(m.b);
    }
}

/* Expected cost of a case: particles times run length (the particle count grows with the box
 * area, a clustered case above the threshold costs more still). */
static double cost(const vg_sweep_case *c)
{
    double n = c->engine == VG_SWEEP_MD ? c->nu * c->lx * c->lx * c->delta
                                        : c->lx * c->lx * c->delta * (c->ppc > 0 ? c->ppc : 20.0);
    return n * c->t_max * (1.0 + c->delta);
}

typedef struct ranked {
    double cost;
    size_t i;
} ranked;

/* Most expensive first; ties in the order of the cases. */
static int by_cost(const void *a, const void *b)
{
    const ranked *x = a, *y = b;
    if (x->cost != y->cost) return x->cost < y->cost ? 1 : -1;
    return x->i < y->i ? -1 : x->i > y->i;
}

static int send_case(int w, const vg_sweep_case *cases, const char *const *dirs, size_t i)
{
    msg m = {NULL, 0, 0, 0};
    uint64_t idx = i;
    put(&m, &idx, sizeof idx);
    put(&m, &cases[i], sizeof cases[i]);
    put_str(&m, cases[i].init_from);
    put_str(&m, dirs ? dirs[i] : NULL);
    if (m.failed) {
        free(m.b);
        return -1;
    }
    MPI_Send(m.b, (int)m.n, MPI_BYTE, w, TAG_CASE, MPI_COMM_WORLD);
    free(m.b);
    return 0;
}

/* The result message of a case into res[]; the index of the case, or SIZE_MAX. */
static size_t take_result(const unsigned char *b, size_t size, size_t n, vg_sweep_result *res)
{
    size_t pos = 0;
    uint64_t idx = 0;
    vg_sweep_result r;
    if (!get(b, size, &pos, &idx, sizeof idx) || idx >= n || !get(b, size, &pos, &r, sizeof r))
        return SIZE_MAX;
    r.series = NULL;
    if (r.n_series) {
        r.series = malloc(3 * r.n_series * sizeof *r.series);
        if (!r.series || !get(b, size, &pos, r.series, 3 * r.n_series * sizeof *r.series)) {
            free(r.series);
            r.series = NULL;
            r.n_series = 0;
        }
    }
    const char *err = get_str(b, size, &pos);
    if (r.status != VG_OK && r.status != VG_EINTR)
        vg_log(VG_LOG_WARN, "sweep case Delta = %g failed: %s", r.delta, err ? err : "?");
    res[idx] = r;
    return (size_t)idx;
}

/* DIR/running.txt: the cases in flight, one line per rank ("rank R: Delta = D, seed S, case
 * directory C"), rewritten at every hand-out and return; removed at the end. If a rank dies,
 * MPI ends the job (mpirun names the rank) and this file names its case. */
static void note_running(const cli_ctx *ctx, const vg_sweep_case *cases, const char *const *dirs,
                         const size_t *at, int done)
{
    if (!ctx->mpi_dir) return;
    char path[4096];
    if (vg_io_join(path, sizeof path, ctx->mpi_dir, "running.txt") != VG_OK) return;
    if (done) {
        remove(path);
        return;
    }
    vg_afile *af = NULL;
    if (vg_afile_open(path, &af) != VG_OK) return;
    for (int w = 1; w < ctx->mpi_size; ++w)
        if (at[w] != SIZE_MAX)
            fprintf(vg_afile_stream(af), "rank %d: Delta = %.17g, seed %llu, case directory %s\n",
                    w, cases[at[w]].delta, (unsigned long long)cases[at[w]].seed,
                    dirs && dirs[at[w]] ? dirs[at[w]] : "(none)");
    vg_afile_commit(af);
}

static vg_status runner(void *vctx, const vg_sweep_case *cases, size_t n, const char *const *dirs,
                        vg_sweep_result *res, size_t batch)
{
    cli_ctx *ctx = vctx;
    (void)batch;
    ranked *order = malloc((n ? n : 1) * sizeof *order);
    if (!order) return VG_FAIL(VG_ENOMEM, "MPI: allocation");
    for (size_t i = 0; i < n; ++i) {
        order[i].cost = cost(&cases[i]);
        order[i].i = i;
        memset(&res[i], 0, sizeof res[i]);
        res[i].delta = cases[i].delta;
        res[i].status =
            VG_FAIL(VG_EINTR, "sweep case Delta = %g not started (stopped)", cases[i].delta);
    }
    qsort(order, n, sizeof *order, by_cost);
    size_t next = 0, running = 0, done = 0;
    size_t *at = malloc((size_t)ctx->mpi_size * sizeof *at); /* each rank's case */
    if (!at) {
        free(order);
        return VG_FAIL(VG_ENOMEM, "MPI: allocation");
    }
    for (int w = 0; w < ctx->mpi_size; ++w)
        at[w] = SIZE_MAX;
    const double t0 = cli_wall_clock();
    for (int w = 1; w < ctx->mpi_size && next < n; ++w) {
        if (send_case(w, cases, dirs, order[next].i) != 0) break;
        at[w] = order[next].i;
        ++next;
        ++running;
    }
    note_running(ctx, cases, dirs, at, 0);
    int told = 0;
    while (running > 0) {
        if (!told && cli_interrupted()) {
            /* SIGTERM: from the user or Slurm, or mpirun ending the job because a rank died.
             * Name the cases in flight now (a dead rank's case is among them). */
            told = 1;
            for (int w = 1; w < ctx->mpi_size; ++w)
                if (at[w] != SIZE_MAX)
                    cli_warn("stopping: rank %d runs the case Delta = %g, seed %llu (%s)", w,
                             cases[at[w]].delta, (unsigned long long)cases[at[w]].seed,
                             dirs && dirs[at[w]] ? dirs[at[w]] : "no case directory");
        }
        int from = 0, tag = 0;
        size_t size = 0;
        unsigned char *b = receive(MPI_ANY_SOURCE, TAG_RESULT, &from, &tag, &size);
        size_t i = take_result(b, size, n, res);
        free(b);
        --running;
        ++done;
        at[from] = SIZE_MAX;
        if (ctx->monitor && i != SIZE_MAX) {
            vg_sweep_progress pg = {
                done, n, running, batch, cases[i].delta, 1, cli_wall_clock() - t0};
            ctx->monitor(&pg, ctx->monitor_ctx);
        }
        if (next < n && !cli_interrupted() && send_case(from, cases, dirs, order[next].i) == 0) {
            at[from] = order[next].i;
            ++next;
            ++running;
        }
        note_running(ctx, cases, dirs, at, 0);
    }
    note_running(ctx, cases, dirs, at, 1);
    free(at);
    free(order);
    for (size_t i = 0; i < n; ++i)
        if (res[i].status == VG_EINTR)
            return VG_FAIL(VG_EINTR, "sweep stopped before its cases finished");
    return VG_OK;
}

void cli_mpi_plan(cli_ctx *ctx, vg_sweep_plan *p)
{
    if (ctx->mpi_size < 2) return;
    /* The monitor now reports from here, as cases come back. */
    ctx->monitor = p->monitor;
    ctx->monitor_ctx = p->monitor_ctx;
    p->runner = runner;
    p->runner_ctx = ctx;
}

#else /* no MPI: one process */

int cli_mpi_init(cli_ctx *ctx, int *argc, char ***argv)
{
    (void)argc;
    (void)argv;
    ctx->mpi_rank = 0;
    ctx->mpi_size = 1;
    return 0;
}

void cli_mpi_finish(cli_ctx *ctx)
{
    (void)ctx;
}

int cli_mpi_worker(cli_ctx *ctx)
{
    (void)ctx;
    return VG_EXIT_OK;
}

void cli_mpi_plan(cli_ctx *ctx, vg_sweep_plan *p)
{
    (void)ctx;
    (void)p;
}

#endif
