/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Exact restarts: a run of 2N steps and a run of N steps, saved, loaded and
 * continued for N more must end in bit-identical states (library level), and
 * through the tool a run killed with SIGKILL after a checkpoint and resumed
 * must write the same fields.csv and timeseries.csv bytes as an uninterrupted
 * run. Corrupted checkpoints are refused and left untouched.
 */
#include <glob.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "dsmc/dsmc_impl.h"
#include "vg_test.h"
#include "vibrogas/edmd.h"
#include "vibrogas/io.h"
#include "vibrogas/sweep.h"

static unsigned char *slurp(const char *path, size_t *n)
{
    return (unsigned char *)vg_test_slurp(path, n);
}

static int same_file(const char *a, const char *b)
{
    size_t na, nb;
    unsigned char *x = slurp(a, &na), *y = slurp(b, &nb);
    int same = x && y && na == nb && memcmp(x, y, na) == 0;
    free(x);
    free(y);
    return same;
}

/* Bit-for-bit comparison of two DSMC states: clock, counters, sums, particles, cells. */
static int dsmc_same(const vg_dsmc *a, const vg_dsmc *b)
{
    size_t n = vg_dsmc_n_particles(a);
    if (n != vg_dsmc_n_particles(b) || vg_dsmc_steps(a) != vg_dsmc_steps(b) ||
        vg_dsmc_collisions(a) != vg_dsmc_collisions(b) ||
        vg_dsmc_candidates(a) != vg_dsmc_candidates(b))
        return 0;
    double ea = vg_dsmc_dissipated(a), eb = vg_dsmc_dissipated(b);
    vg_wall_ledger la = vg_dsmc_wall_ledger(a), lb = vg_dsmc_wall_ledger(b);
    if (memcmp(&ea, &eb, sizeof ea) || memcmp(&la.energy, &lb.energy, sizeof la.energy) ||
        memcmp(&la.momentum, &lb.momentum, sizeof la.momentum) || la.hits != lb.hits)
        return 0;
    const double *pa[4], *pb[4];
    vg_dsmc_particles(a, &pa[0], &pa[1], &pa[2], &pa[3]);
    vg_dsmc_particles(b, &pb[0], &pb[1], &pb[2], &pb[3]);
    for (int k = 0; k < 4; ++k)
        if (memcmp(pa[k], pb[k], n * sizeof(double))) return 0;
    return memcmp(a->gmax, b->gmax, a->nc * sizeof(double)) == 0 &&
           memcmp(a->rem, b->rem, a->nc * sizeof(double)) == 0 &&
           memcmp(a->start, b->start, (a->nc + 1) * sizeof(uint32_t)) == 0;
}

static void dsmc_library_restart(const char *dir, vg_wall_kind kind, int dt_follow,
                                 const char *what)
{
    vg_dsmc_config cfg = vg_dsmc_config_default();
    cfg.dt_follow = dt_follow;
    cfg.alpha = 0.83;
    cfg.lx = 6.5;
    cfg.ly = 3.25;
    cfg.ppc = 12.0;
    cfg.wall.kind = kind;
    cfg.seed = 0x5eed2385u;
    cfg.n_threads = 2;
    const int n_steps = 40;
    char path[4096];
    vg_io_join(path, sizeof path, dir, "dsmc.vgck");

    vg_dsmc *a = NULL, *b = NULL, *c = NULL;
    vg_test_int(vg_dsmc_new(&cfg, &a), VG_OK, "%s: run A created", what);
    vg_dsmc_new(&cfg, &b);
    if (!a || !b) return;
    for (int i = 0; i < 2 * n_steps; ++i)
        vg_dsmc_step(a);
    for (int i = 0; i < n_steps; ++i)
        vg_dsmc_step(b);
    vg_test_int(vg_dsmc_save(b, path), VG_OK, "%s: saved after %d steps", what, n_steps);
    vg_dsmc_free(b);
    vg_test_int(vg_dsmc_load(path, &c), VG_OK, "%s: loaded: %s", what, vg_errmsg());
    if (c) {
        vg_test(vg_dsmc_steps(c) == (uint64_t)n_steps, "%s: loaded at step %d", what, n_steps);
        /* without a resolution record (plain steps) the loaded run has plain steps, whatever
         * the default of vg_dsmc_config */
        vg_test_int(vg_dsmc_config_get(c)->dt_follow, dt_follow, "%s: dt_follow restored", what);
        for (int i = 0; i < n_steps; ++i)
            vg_dsmc_step(c);
        vg_test(vg_dsmc_collisions(a) > 1000, "%s: the runs collide (%llu collisions)", what,
                (unsigned long long)vg_dsmc_collisions(a));
        vg_test(dsmc_same(a, c), "%s: 2N steps == N + save/load + N, bit for bit", what);
        vg_test_int(vg_dsmc_check(c), VG_OK, "%s: invariants hold after restart", what);
    }
    vg_dsmc_free(a);
    vg_dsmc_free(c);
}

/* Splits a space-separated command line (no quoting) into a NULL-terminated argv of the CLI. */
static int split_args(char *line, char **argv, int cap)
{
    int argc = 0;
    argv[argc++] = (char *)(uintptr_t)VG_CLI;
    for (char *tok = strtok(line, " "); tok && argc < cap - 1; tok = strtok(NULL, " "))
        argv[argc++] = tok;
    argv[argc] = NULL;
    return argc;
}

/* Starts the tool with @p args (stdout and stderr to @p log), returns its pid. */
static pid_t spawn(const char *args, const char *log)
{
    pid_t pid = fork();
    if (pid == 0) {
        static char line[4096];
        char *argv[64];
        snprintf(line, sizeof line, "%s", args);
        split_args(line, argv, 64);
        FILE *fp = fopen(log, "w");
        if (fp) {
            dup2(fileno(fp), 1);
            dup2(fileno(fp), 2);
        }
        execv(VG_CLI, argv);
        _exit(127);
    }
    return pid;
}

/* Runs the tool to completion; returns its exit status (128 + signal if killed). */
static int run_cli(const char *args, const char *log)
{
    int st = 0;
    pid_t pid = spawn(args, log);
    if (pid < 0 || waitpid(pid, &st, 0) != pid) return -1;
    return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

static void sleep_ms(long ms)
{
    struct timespec ts = {ms / 1000, (ms % 1000) * 1000000L};
    nanosleep(&ts, NULL);
}

/*
 * The tool-level test of the issue: run A to the end; run B with the same
 * options, killed by @p sig as soon as its first checkpoint exists, then
 * resumed; fields.csv and timeseries.csv of A and B must be byte-identical.
 */
static void cli_kill_resume(const char *dir, const char *engine, const char *options, int sig,
                            const char *what)
{
    char a[1024], b[1024], log[1024], args[4096], pa[2048], pb[2048], ck[2048], done[2048];
    snprintf(a, sizeof a, "%s/%s-%d-a", dir, engine, sig);
    snprintf(b, sizeof b, "%s/%s-%d-b", dir, engine, sig);
    snprintf(log, sizeof log, "%s/%s-%d.log", dir, engine, sig);
    snprintf(args, sizeof args, "%s %s -q -o %s", engine, options, a);
    vg_test_int(run_cli(args, log), 0, "%s: uninterrupted run exits 0", what);

    snprintf(args, sizeof args, "%s %s -q -o %s", engine, options, b);
    snprintf(ck, sizeof ck, "%s/checkpoint.vgck", b);
    snprintf(done, sizeof done, "%s/run.json", b);
    pid_t pid = spawn(args, log);
    int waited_ms = 0;
    while (!vg_io_exists(ck) && waited_ms < 60000) {
        int st;
        if (waitpid(pid, &st, WNOHANG) == pid) {
            pid = -1; /* ended before writing a checkpoint */
            break;
        }
        sleep_ms(2);
        waited_ms += 2;
    }
    vg_test(pid > 0 && vg_io_exists(ck), "%s: a checkpoint appeared (after %d ms)", what,
            waited_ms);
    int st = 0;
    if (pid > 0) {
        kill(pid, sig);
        waitpid(pid, &st, 0);
    }
    if (sig == SIGKILL)
        vg_test(WIFSIGNALED(st) && WTERMSIG(st) == SIGKILL && !vg_io_exists(done),
                "%s: run killed by SIGKILL before it finished", what);
    else
        vg_test(WIFEXITED(st) && WEXITSTATUS(st) == 130 && vg_io_exists(ck),
                "%s: SIGTERM: checkpoint written, exit status 130 (status %d)", what, st);

    snprintf(args, sizeof args, "%s --resume %s -q", engine, b);
    vg_test_int(run_cli(args, log), 0, "%s: resumed run exits 0", what);
    snprintf(pa, sizeof pa, "%s/fields.csv", a);
    snprintf(pb, sizeof pb, "%s/fields.csv", b);
    vg_test(vg_io_exists(pa) && same_file(pa, pb), "%s: fields.csv byte-identical", what);
    snprintf(pa, sizeof pa, "%s/timeseries.csv", a);
    snprintf(pb, sizeof pb, "%s/timeseries.csv", b);
    vg_test(vg_io_exists(pa) && same_file(pa, pb), "%s: timeseries.csv byte-identical", what);
}

/*
 * A runtime invariant that breaks during a run (injected through VIBROGAS_FAULT_AT, see
 * docs/reliability.md) stops it with exit status 1 and a message, writes no results, and
 * keeps the last good checkpoint: resuming from it gives the uninterrupted run's files
 * byte for byte (run A of cli_kill_resume with SIGKILL).
 */
static void cli_fault_stop(const char *dir, const char *engine, const char *options,
                           const char *fault_at, const char *what)
{
    char f[1024], log[1024], args[4096], pa[2048], pb[2048];
    snprintf(f, sizeof f, "%s/%s-fault", dir, engine);
    snprintf(log, sizeof log, "%s/%s-fault.log", dir, engine);
    snprintf(args, sizeof args, "%s %s -q -o %s", engine, options, f);
    setenv("VIBROGAS_FAULT_AT", fault_at, 1);
    int rc = run_cli(args, log);
    unsetenv("VIBROGAS_FAULT_AT");
    vg_test_int(rc, 1, "%s: invariant violation at t >= %s: exit status 1", what, fault_at);
    size_t nl = 0;
    char *msg = (char *)slurp(log, &nl);
    vg_test(msg && strstr(msg, "invariant check failed") && strstr(msg, "last checkpoint kept"),
            "%s: message: %s", what, msg ? msg : "(none)");
    free(msg);
    snprintf(pb, sizeof pb, "%s/fields.csv", f);
    snprintf(pa, sizeof pa, "%s/run.json", f);
    vg_test(!vg_io_exists(pb) && !vg_io_exists(pa), "%s: no results written", what);
    snprintf(pb, sizeof pb, "%s/checkpoint.vgck", f);
    vg_test(vg_io_exists(pb), "%s: last good checkpoint kept", what);
    snprintf(args, sizeof args, "%s --resume %s -q", engine, f);
    vg_test_int(run_cli(args, log), 0, "%s: resumed from the kept checkpoint", what);
    snprintf(pa, sizeof pa, "%s/%s-%d-a/fields.csv", dir, engine, SIGKILL);
    snprintf(pb, sizeof pb, "%s/fields.csv", f);
    vg_test(vg_io_exists(pa) && same_file(pa, pb), "%s: fields.csv as the uninterrupted run's",
            what);
    snprintf(pa, sizeof pa, "%s/%s-%d-a/timeseries.csv", dir, engine, SIGKILL);
    snprintf(pb, sizeof pb, "%s/timeseries.csv", f);
    vg_test(vg_io_exists(pa) && same_file(pa, pb), "%s: timeseries.csv as the uninterrupted run's",
            what);
}

/* Resume refusals through the tool: corrupted checkpoint (exit 1, one line, file untouched),
 * changed physics option (exit 2), missing directory (exit 1). */
static void cli_resume_refusals(const char *dir, const char *engine, int sig)
{
    char b[1024], ck[2048], log[1024], args[4096];
    snprintf(b, sizeof b, "%s/%s-%d-b", dir, engine, sig);
    snprintf(ck, sizeof ck, "%s/checkpoint.vgck", b);
    snprintf(log, sizeof log, "%s/%s-refuse.log", dir, engine);
    size_t n = 0;
    unsigned char *img = slurp(ck, &n);
    if (!img || n < 200) {
        vg_test(0, "%s: checkpoint to corrupt", engine);
        free(img);
        return;
    }
    img[n / 2] ^= 0x20;
    FILE *fp = fopen(ck, "wb");
    fwrite(img, 1, n, fp);
    fclose(fp);
    snprintf(args, sizeof args, "%s --resume %s -q", engine, b);
    vg_test_int(run_cli(args, log), 1, "%s: corrupted checkpoint: exit status 1", engine);
    size_t nl = 0;
    unsigned char *msg = slurp(log, &nl);
    int lines = 0;
    for (size_t i = 0; i < nl; ++i)
        lines += msg[i] == '\n';
    vg_test(msg && lines == 1 && strstr((char *)msg, "vibrogas: error: cannot resume") &&
                strstr((char *)msg, "checksum mismatch"),
            "%s: one-line error naming the problem: %.*s", engine, (int)nl, msg ? (char *)msg : "");
    free(msg);
    size_t n2 = 0;
    unsigned char *after = slurp(ck, &n2);
    vg_test(after && n2 == n && !memcmp(after, img, n), "%s: corrupted checkpoint left as it was",
            engine);
    free(after);
    /* Truncated. */
    fp = fopen(ck, "wb");
    fwrite(img, 1, n - 7, fp);
    fclose(fp);
    vg_test_int(run_cli(args, log), 1, "%s: truncated checkpoint: exit status 1", engine);
    msg = slurp(log, &nl);
    vg_test(msg && strstr((char *)msg, "truncated"), "%s: message names truncation", engine);
    free(msg);
    free(img);
    snprintf(args, sizeof args, "%s --resume %s --alpha 0.5 -q", engine, b);
    vg_test_int(run_cli(args, log), 2, "%s: changing --alpha on resume is a usage error", engine);
    snprintf(args, sizeof args, "%s --resume %s/nowhere -q", engine, dir);
    vg_test_int(run_cli(args, log), 1, "%s: missing run directory: exit status 1", engine);
}

/* Paths of the files NAME under DIR/cases/<case>/ (glob), at most cap. */
static size_t case_files(const char *dir, const char *name, char paths[][1024], size_t cap)
{
    char pat[1024];
    snprintf(pat, sizeof pat, "%s/cases/*/%s", dir, name);
    glob_t g;
    size_t n = 0;
    if (glob(pat, 0, NULL, &g) == 0) {
        for (size_t i = 0; i < g.gl_pathc && n < cap; ++i)
            snprintf(paths[n++], 1024, "%s", g.gl_pathv[i]);
        globfree(&g);
    }
    return n;
}

/*
 * Sweep resume: a sweep killed with SIGKILL once one case has finished and
 * another has written its checkpoint, then rerun with --resume, gives the same
 * sweep.csv and per-case fields.csv as an uninterrupted sweep; finished cases
 * are not rerun (their result files are untouched); a corrupted case
 * checkpoint makes that case fail with a message naming the problem.
 */
static void cli_sweep_resume(const char *dir)
{
    const char *opts = "sweep --engine dsmc --alpha 0.8 --lx 5 --delta 1:2:0.5 --t-max 600 "
                       "--t-block 10 --ppc 10 --case-dirs";
    char a[1024], b[1024], log[1024], args[4096], pa[2048], pb[2048];
    snprintf(a, sizeof a, "%s/sweep-a", dir);
    snprintf(b, sizeof b, "%s/sweep-b", dir);
    snprintf(log, sizeof log, "%s/sweep.log", dir);
    snprintf(args, sizeof args, "%s -o %s", opts, a);
    vg_test_int(run_cli(args, log), 0, "sweep: uninterrupted sweep exits 0");

    snprintf(args, sizeof args, "%s -o %s", opts, b);
    pid_t pid = spawn(args, log);
    char done[8][1024], ckpt[8][1024];
    size_t n_done = 0, n_ckpt = 0;
    int waited = 0, st = 0;
    for (; waited < 120000; waited += 2) {
        n_done = case_files(b, "result.vgck", done, 8);
        n_ckpt = case_files(b, "case.vgck", ckpt, 8);
        if (n_done >= 1 && n_ckpt >= 1) break;
        if (waitpid(pid, &st, WNOHANG) == pid) {
            pid = -1;
            break;
        }
        sleep_ms(2);
    }
    if (pid > 0) {
        kill(pid, SIGKILL);
        waitpid(pid, &st, 0);
    }
    vg_test(pid > 0 && WIFSIGNALED(st) && n_done >= 1 && n_ckpt >= 1 && n_done < 3,
            "sweep: killed with %zu case(s) finished and %zu checkpointed (after %d ms)", n_done,
            n_ckpt, waited);
    struct stat before[8];
    for (size_t i = 0; i < n_done; ++i)
        stat(done[i], &before[i]);

    snprintf(args, sizeof args, "%s --resume -o %s", opts, b);
    vg_test_int(run_cli(args, log), 0, "sweep: resumed sweep exits 0");
    snprintf(pa, sizeof pa, "%s/sweep.csv", a);
    snprintf(pb, sizeof pb, "%s/sweep.csv", b);
    vg_test(vg_io_exists(pa) && same_file(pa, pb), "sweep: sweep.csv byte-identical");
    char fa[8][1024], fb[8][1024];
    size_t na = case_files(a, "fields.csv", fa, 8), nb = case_files(b, "fields.csv", fb, 8);
    int same = na == 3 && nb == 3;
    for (size_t i = 0; same && i < na; ++i)
        same = same_file(fa[i], fb[i]);
    vg_test(same, "sweep: fields.csv of every case byte-identical (%zu cases)", na);
    int untouched = 1;
    for (size_t i = 0; i < n_done; ++i) {
        struct stat now;
        untouched &= stat(done[i], &now) == 0 && now.st_ino == before[i].st_ino &&
                     now.st_mtim.tv_sec == before[i].st_mtim.tv_sec &&
                     now.st_mtim.tv_nsec == before[i].st_mtim.tv_nsec;
    }
    vg_test(untouched, "sweep: finished cases were not rerun (result files untouched)");

    /* A corrupted case checkpoint: that case fails, naming the file and the problem. */
    char c1[2048];
    snprintf(c1, sizeof c1, "%s/cases/d1.500000_s0/result.vgck", b);
    size_t n = 0;
    unsigned char *img = slurp(c1, &n);
    if (img && n > 80) {
        char c2[2048];
        snprintf(c2, sizeof c2, "%s/cases/d1.500000_s0/case.vgck", b);
        img[n - 3] ^= 1;
        FILE *fp = fopen(c2, "wb");
        fwrite(img, 1, n, fp);
        fclose(fp);
        remove(c1);
        snprintf(args, sizeof args, "%s --resume -o %s", opts, b);
        vg_test_int(run_cli(args, log), 1, "sweep: corrupted case checkpoint: exit status 1");
        size_t nl = 0;
        unsigned char *msg = slurp(log, &nl);
        vg_test(msg && strstr((char *)msg, "case.vgck") && strstr((char *)msg, "corrupted"),
                "sweep: the message names the file and the problem");
        free(msg);
        size_t n2 = 0;
        unsigned char *after = slurp(c2, &n2);
        vg_test(after && n2 == n && !memcmp(after, img, n), "sweep: corrupted file left as it was");
        free(after);
    } else {
        vg_test(0, "sweep: result file to corrupt");
    }
    free(img);
}

/*
 * A finished sweep case is read back only for the very same case: changing any one field
 * of vg_sweep_case makes resume refuse the old result (VG_EINVAL, "other parameters", or for
 * dt_follow alone the hint "--no-dt-follow"),
 * while the stop flag and the resume flag, which are not parameters, change nothing.
 */
#if UINTPTR_MAX == UINT64_MAX
_Static_assert(sizeof(vg_sweep_case) == 224,
               "vg_sweep_case changed: add the new field to the table in sweep_case_identity "
               "and to case_pack in src/sweep/resume.c");
#endif
static void sweep_case_identity(const char *dir)
{
    char d[1024];
    snprintf(d, sizeof d, "%s/sweep-identity", dir);
    vg_io_mkdir_p(d);
    vg_sweep_case c = vg_sweep_case_default();
    c.alpha = 0.8;
    c.lx = 5.0;
    c.delta = 1.0;
    c.ppc = 5.0;
    c.t_max = 40.0;
    c.t_block = 10.0;
    c.seed = 77;
    vg_sweep_result r0, r1;
    vg_test_int(vg_sweep_run_case(&c, d, &r0), VG_OK, "identity: the case runs");
    c.resume = 1;
    volatile sig_atomic_t never = 0;
    c.stop = &never;
    vg_test_int(vg_sweep_run_case(&c, d, &r1), VG_OK, "identity: the same case is read back");
    vg_test(r1.order.f1_abs == r0.order.f1_abs && r1.t_end == r0.t_end && r1.samples == r0.samples,
            "identity: read-back result equals the run's");
    vg_sweep_case m[28];
    const char *name[28];
    size_t k = 0;
#define MUT(f, val)                                                                                \
    do {                                                                                           \
        m[k] = c;                                                                                  \
        m[k].f = val;                                                                              \
        name[k++] = #f;                                                                            \
    } while (0)
    MUT(engine, VG_SWEEP_MD);
    MUT(alpha, 0.81);
    MUT(lx, 5.0 * (1.0 + 1e-15));
    MUT(delta, 1.01);
    MUT(nu, 0.011);
    MUT(n_particles, 4000);
    MUT(ppc, 5.5);
    MUT(dt_frac, 0.1);
    MUT(cell_frac, 0.25);
    MUT(subcells, 1);
    MUT(dt_follow, 0); /* the default is 1 */
    MUT(enskog_nu, 0.05);
    MUT(strip_lo, 0.7);
    MUT(strip_hi, 0.99);
    MUT(mx, 21);
    MUT(t_max, 50.0);
    MUT(t_block, 5.0);
    MUT(t_sample, 0.25);
    MUT(until_steady, 1);
    MUT(min_blocks, 21);
    MUT(target_err, 2e-3);
    MUT(seed, 78);
    MUT(init_refstate, 1);
    MUT(stop_f1, 0.2);
    MUT(rates, 1);
    MUT(series, 1);
    MUT(init_from, "elsewhere/final.vgck");
    MUT(save_final, 1);
#undef MUT
    for (size_t i = 0; i < k; ++i) {
        vg_sweep_result r;
        vg_status st = vg_sweep_run_case(&m[i], d, &r);
        /* dt_follow alone gets its own message: sweeps made before it was the default. */
        const char *why = strcmp(name[i], "dt_follow") ? "other parameters" : "--no-dt-follow";
        vg_test(st == VG_EINVAL && strstr(vg_errmsg(), why) != NULL,
                "identity: changed %s: old result refused (status %d: %s)", name[i], (int)st,
                vg_errmsg());
    }
}

/*
 * SIGINT during a sweep: every running case checkpoints at the end of its block, the tool
 * exits with status 130 and says how to continue; --resume then gives the uninterrupted
 * sweep's files (sweep-a of cli_sweep_resume) byte for byte.
 */
static void cli_sweep_sigint(const char *dir)
{
    const char *opts = "sweep --engine dsmc --alpha 0.8 --lx 5 --delta 1:2:0.5 --t-max 600 "
                       "--t-block 10 --ppc 10 --case-dirs";
    char b[1024], log[1024], args[4096], pa[2048], pb[2048], ck[8][1024];
    snprintf(b, sizeof b, "%s/sweep-int", dir);
    snprintf(log, sizeof log, "%s/sweep-int.log", dir);
    snprintf(args, sizeof args, "%s -o %s", opts, b);
    pid_t pid = spawn(args, log);
    int waited = 0, st = 0;
    for (; waited < 120000; waited += 2) {
        if (case_files(b, "case.vgck", ck, 8) >= 1) break;
        if (waitpid(pid, &st, WNOHANG) == pid) {
            pid = -1;
            break;
        }
        sleep_ms(2);
    }
    if (pid > 0) {
        kill(pid, SIGINT);
        waitpid(pid, &st, 0);
    }
    vg_test(pid > 0 && WIFEXITED(st) && WEXITSTATUS(st) == 130,
            "sweep SIGINT: exit status 130 (status %d, after %d ms)", st, waited);
    size_t nl = 0;
    char *msg = (char *)slurp(log, &nl);
    vg_test(msg && strstr(msg, "interrupted") && strstr(msg, "--resume"),
            "sweep SIGINT: message says how to continue: %s", msg ? msg : "(none)");
    free(msg);
    snprintf(pb, sizeof pb, "%s/sweep.csv", b);
    vg_test(!vg_io_exists(pb), "sweep SIGINT: no sweep.csv from the interrupted run");
    snprintf(args, sizeof args, "%s --resume -o %s", opts, b);
    vg_test_int(run_cli(args, log), 0, "sweep SIGINT: resumed sweep exits 0");
    snprintf(pa, sizeof pa, "%s/sweep-a/sweep.csv", dir);
    vg_test(vg_io_exists(pa) && same_file(pa, pb), "sweep SIGINT: sweep.csv byte-identical");
    char fa[8][1024], fb[8][1024];
    snprintf(pa, sizeof pa, "%s/sweep-a", dir);
    size_t na = case_files(pa, "fields.csv", fa, 8), nb = case_files(b, "fields.csv", fb, 8);
    int same = na == 3 && nb == 3;
    for (size_t i = 0; same && i < na; ++i)
        same = same_file(fa[i], fb[i]);
    vg_test(same, "sweep SIGINT: fields.csv of every case byte-identical");
}

int main(void)
{
    gsl_set_error_handler_off();
    const char *tmp = vg_test_tmpdir("restart");
    vg_test(tmp != NULL, "temporary directory");
    if (!tmp) return vg_test_summary("test_restart");
    char dir[512];
    snprintf(dir, sizeof dir, "%s", tmp);

    /* Library level: DSMC with the sawtooth wall, the thermal wall (random draws at the wall)
     * and the periodic box. */
    dsmc_library_restart(dir, VG_WALL_SAWTOOTH, 0, "dsmc sawtooth, plain steps");
    dsmc_library_restart(dir, VG_WALL_SAWTOOTH, 1, "dsmc sawtooth");
    dsmc_library_restart(dir, VG_WALL_THERMAL, 1, "dsmc thermal");
    dsmc_library_restart(dir, VG_WALL_PERIODIC, 1, "dsmc periodic");

    /* A DSMC checkpoint is refused as an EDMD one, and a truncated one is refused untouched. */
    char path[4096], bad[4096];
    vg_io_join(path, sizeof path, dir, "dsmc.vgck");
    vg_io_join(bad, sizeof bad, dir, "bad.vgck");
    vg_ckpt_reader *r = NULL;
    vg_test_int(vg_ckpt_reader_open(path, VG_CKPT_KIND_EDMD, &r), VG_EFORMAT,
                "DSMC checkpoint refused where an EDMD one is expected");
    size_t n;
    unsigned char *img = slurp(path, &n);
    if (img) {
        FILE *fp = fopen(bad, "wb");
        fwrite(img, 1, n - 100, fp);
        fclose(fp);
        vg_dsmc *s = (vg_dsmc *)1;
        vg_test_int(vg_dsmc_load(bad, &s), VG_EFORMAT, "truncated DSMC checkpoint refused");
        vg_test(s == NULL, "no simulation from a truncated checkpoint");
        vg_test(strstr(vg_errmsg(), "truncated") != NULL, "message: %s", vg_errmsg());
        size_t n2;
        unsigned char *after = slurp(bad, &n2);
        vg_test(after && n2 == n - 100 && !memcmp(after, img, n2), "truncated file untouched");
        free(after);
        free(img);
    }

    /* A checkpoint whose checksum is right but whose state breaks an invariant. */
    {
        vg_dsmc_config cfg = vg_dsmc_config_default();
        cfg.seed = 99;
        cfg.lx = 4.0;
        cfg.ly = 2.0;
        vg_dsmc *s = NULL;
        vg_dsmc_new(&cfg, &s);
        if (s) {
            s->x[3] = -0.25; /* outside the box */
            vg_dsmc_save(s, bad);
            vg_dsmc_free(s);
            s = NULL;
            vg_test_int(vg_dsmc_load(bad, &s), VG_EFORMAT, "state outside the box refused");
            vg_test(strstr(vg_errmsg(), "outside the box") != NULL, "message: %s", vg_errmsg());
        }
    }
    /* Through the tool: SIGKILL (the test) and SIGTERM (clean stop, exit 130). Options
     * give ~500 DSMC steps; the first checkpoint comes after ~40. */
    const char *dsmc_opts = "--alpha 0.83 --lx 6 --ly 3 --ppc 10 --seed 2385 --time 80 "
                            "--transient 20 --series-every 2 --checkpoint-every 5 -j 2";
    cli_kill_resume(dir, "dsmc", dsmc_opts, SIGKILL, "dsmc SIGKILL");
    cli_kill_resume(dir, "dsmc", dsmc_opts, SIGTERM, "dsmc SIGTERM");
    cli_resume_refusals(dir, "dsmc", SIGKILL);
    cli_fault_stop(dir, "dsmc", dsmc_opts, "42", "dsmc fault");
    /* MD: ~1300 disks, ~5e5 collisions; checkpoints every 50 time units of 1000. */
    const char *md_opts = "--alpha 0.9 --nu 0.05 --lx 100 --delta 2 --seed 2385 --time 1000 "
                          "--transient 200 --series-every 10 --checkpoint-every 50";
    cli_kill_resume(dir, "md", md_opts, SIGKILL, "md SIGKILL");
    cli_kill_resume(dir, "md", md_opts, SIGTERM, "md SIGTERM");
    cli_resume_refusals(dir, "md", SIGKILL);
    cli_fault_stop(dir, "md", md_opts, "420", "md fault");
    cli_sweep_resume(dir);
    cli_sweep_sigint(dir);
    sweep_case_identity(dir);
    return vg_test_summary("test_restart");
}
