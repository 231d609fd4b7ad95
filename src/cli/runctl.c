/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Run control shared by long commands: checkpoint files with their options, --resume, signals. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "vibrogas/io.h"

#define TAG_ARGV  VG_CKPT_TAG('A', 'R', 'G', 'V')
#define CKPT_NAME "checkpoint.vgck"

static int skip_in_dump(const char *name)
{
    return !strcmp(name, "resume") || !strcmp(name, "force") || !strcmp(name, "config");
}

/* Formats the current value of @p o; returns 0 if it has none to give. */
static int format_value(const cli_opt *o, char *buf, size_t cap)
{
    switch (o->type) {
    case CLI_FLAG:
        if (!*(const int *)o->dest) return 0;
        buf[0] = '\0';
        return 1;
    case CLI_STRING: {
        const char *s = *(const char *const *)o->dest;
        if (!s) return 0;
        return snprintf(buf, cap, "%s", s) < (int)cap;
    }
    case CLI_DOUBLE:
        snprintf(buf, cap, "%.17g", *(const double *)o->dest);
        return 1;
    case CLI_SIZE:
        snprintf(buf, cap, "%zu", *(const size_t *)o->dest);
        return 1;
    case CLI_U64:
        snprintf(buf, cap, "%llu", (unsigned long long)*(const uint64_t *)o->dest);
        return 1;
    case CLI_CHOICE:
        snprintf(buf, cap, "%s", o->choices[*(const int *)o->dest]);
        return 1;
    case CLI_RANGE:
    case CLI_STEPS: {
        const cli_range *r = o->dest;
        if (r->n <= 1)
            snprintf(buf, cap, "%.17g", r->min);
        else if (o->type == CLI_RANGE)
            snprintf(buf, cap, "%.17g:%.17g:%zu", r->min, r->max, r->n);
        else
            snprintf(buf, cap, "%.17g:%.17g:%.17g", r->min, r->max, r->step);
        return 1;
    }
    case CLI_GRID: {
        const size_t *g = o->dest;
        snprintf(buf, cap, "%zu:%zu", g[0], g[1]);
        return 1;
    }
    }
    return 0;
}

char **cli_opts_dump(const cli_opt *opts, size_t n_opts, size_t *n)
{
    *n = 0;
    size_t total = 0, count = 0;
    char val[4096];
    for (size_t i = 0; i < n_opts; ++i) {
        if (!opts[i].seen || skip_in_dump(opts[i].name) || !format_value(&opts[i], val, sizeof val))
            continue;
        total += strlen(opts[i].name) + strlen(val) + 4;
        count++;
    }
    char **v = malloc((count + 1) * sizeof *v + total + 1);
    if (!v) return NULL;
    char *p = (char *)(v + count + 1);
    size_t k = 0;
    for (size_t i = 0; i < n_opts; ++i) {
        if (!opts[i].seen || skip_in_dump(opts[i].name) || !format_value(&opts[i], val, sizeof val))
            continue;
        v[k++] = p;
        if (opts[i].type == CLI_FLAG)
            p += sprintf(p, "--%s", opts[i].name) + 1;
        else
            p += sprintf(p, "--%s=%s", opts[i].name, val) + 1;
    }
    v[k] = NULL;
    *n = k;
    return v;
}

static int in_list(const char *name, const char *const *list)
{
    for (size_t i = 0; list && list[i]; ++i)
        if (!strcmp(name, list[i])) return 1;
    return 0;
}

int cli_run_start(cli_ctx *ctx, cli_run *run, cli_opt *opts, size_t n_opts, int argc, char **argv,
                  const char **out_dir, uint32_t kind, const char *const *may_change,
                  vg_ckpt_reader **reader)
{
    const char *command = ctx->command;
    *reader = NULL;
    if (!run->resume) {
        int rc = cli_prepare_outdir(ctx, *out_dir, run->force);
        if (rc != VG_EXIT_OK) return rc;
        cli_signals_install();
        run->signals = 1;
        return VG_EXIT_OK;
    }

    /* Resuming: only the listed options may differ from the checkpoint's. */
    const char *dir = run->resume;
    for (size_t i = 0; i < n_opts; ++i) {
        const char *name = opts[i].name;
        if (opts[i].seen && !skip_in_dump(name) && strcmp(name, "checkpoint-every") != 0 &&
            !in_list(name, may_change)) {
            cli_error("--%s cannot be changed when resuming (the checkpoint in '%s' fixes it)",
                      name, dir);
            return VG_EXIT_USAGE;
        }
    }
    if (run->force) {
        cli_error("--force and --resume exclude each other");
        return VG_EXIT_USAGE;
    }
    int rc = cli_prepare_resume(dir);
    if (rc != VG_EXIT_OK) return rc;
    char path[4096];
    if (vg_io_join(path, sizeof path, dir, CKPT_NAME) != VG_OK) {
        cli_error("%s", vg_errmsg());
        return VG_EXIT_USAGE;
    }
    vg_ckpt_reader *r = NULL;
    if (vg_ckpt_reader_open(path, kind, &r) != VG_OK) {
        cli_error("cannot resume: %s", vg_errmsg());
        return VG_EXIT_RUNTIME;
    }
    size_t n_saved = 0;
    char **saved = NULL;
    if (vg_ckpt_get_strings(r, TAG_ARGV, &n_saved, &saved) != VG_OK) {
        cli_error("cannot resume: %s", vg_errmsg());
        vg_ckpt_reader_free(r);
        return VG_EXIT_RUNTIME;
    }
    /* argv for cli_parse: the command name, then the stored options. */
    char **av = malloc((n_saved + 2) * sizeof *av);
    if (!av) {
        free(saved);
        vg_ckpt_reader_free(r);
        cli_error("out of memory");
        return VG_EXIT_RUNTIME;
    }
    av[0] = (char *)(uintptr_t)command; /* getopt does not write to argv[0] */
    for (size_t i = 0; i < n_saved; ++i)
        av[i + 1] = saved[i];
    av[n_saved + 1] = NULL;
    /* Stored options first, then the command line's overrides. Stored strings must outlive
     * this call (CLI_STRING options point into them): they stay allocated until exit. */
    if (cli_parse(ctx, opts, n_opts, (int)n_saved + 1, av) != CLI_PARSE_OK ||
        cli_parse(ctx, opts, n_opts, argc, argv) != CLI_PARSE_OK) {
        cli_error("cannot resume: the options stored in '%s' are not valid for this build", path);
        free(av);
        free(saved);
        vg_ckpt_reader_free(r);
        return VG_EXIT_RUNTIME;
    }
    free(av);
    if (cli_keep(ctx, saved) != 0) {
        vg_ckpt_reader_free(r);
        cli_error("out of memory");
        return VG_EXIT_RUNTIME;
    }
    *out_dir = dir;
    cli_signals_install();
    run->signals = 1;
    *reader = r;
    return VG_EXIT_OK;
}

int cli_run_save(const cli_run *run, const char *dir, uint32_t kind, const char *command,
                 const cli_opt *opts, size_t n_opts, cli_ckpt_fill fill, void *ctx)
{
    (void)run;
    (void)command;
    char path[4096];
    if (vg_io_join(path, sizeof path, dir, CKPT_NAME) != VG_OK) {
        cli_error("%s", vg_errmsg());
        return VG_EXIT_RUNTIME;
    }
    size_t n = 0;
    char **args = cli_opts_dump(opts, n_opts, &n);
    if (!args) {
        cli_error("out of memory writing a checkpoint");
        return VG_EXIT_RUNTIME;
    }
    vg_ckpt_writer *w = NULL;
    if (vg_ckpt_writer_open(path, kind, &w) != VG_OK) {
        free(args);
        cli_error("checkpoint not written: %s", vg_errmsg());
        return VG_EXIT_RUNTIME;
    }
    vg_ckpt_add_strings(w, TAG_ARGV, n, (const char *const *)args);
    free(args);
    if (fill && fill(w, ctx) != VG_OK) {
        char msg[512];
        snprintf(msg, sizeof msg, "%s", vg_errmsg());
        vg_ckpt_writer_abort(w);
        cli_error("checkpoint not written: %s", msg);
        return VG_EXIT_RUNTIME;
    }
    if (vg_ckpt_writer_commit(w) != VG_OK) {
        cli_error("checkpoint not written: %s", vg_errmsg());
        return VG_EXIT_RUNTIME;
    }
    return VG_EXIT_OK;
}

int cli_check_memory(const char *what, double value, double bytes)
{
    long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
    if (pages <= 0 || page <= 0) return VG_EXIT_OK; /* unknown: nothing to compare with */
    double have = (double)pages * (double)page;
    if (!(bytes <= have)) {
        const double gib = 1024.0 * 1024.0 * 1024.0;
        cli_error("%s %g needs %.3g GiB, more than this machine's %.3g GiB of memory", what, value,
                  bytes / gib, have / gib);
        return VG_EXIT_USAGE;
    }
    return VG_EXIT_OK;
}

int cli_fault_due(double t)
{
    static int done = 0;
    if (done) return 0;
    const char *v = getenv("VIBROGAS_FAULT_AT");
    if (!v || !*v) return 0;
    char *end = NULL;
    double at = strtod(v, &end);
    if (end == v || *end != '\0' || !(t >= at)) return 0;
    done = 1;
    return 1;
}
