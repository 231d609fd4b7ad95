/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Table-driven option parsing with domain checks, shared by every command. */
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

void cli_error(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fputs("vibrogas: error: ", stderr);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
}

void cli_warn(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fputs("vibrogas: warning: ", stderr);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
}

double cli_range_at(const cli_range *r, size_t i)
{
    if (r->n <= 1) return r->min;
    if (r->step > 0.0) return r->min + (double)i * r->step;
    if (i + 1 == r->n) return r->max; /* exact end point */
    return r->min + (r->max - r->min) * (double)i / (double)(r->n - 1);
}

cli_opt *cli_find(cli_opt *opts, size_t n_opts, const char *name)
{
    for (size_t i = 0; i < n_opts; ++i)
        if (!strcmp(opts[i].name, name)) return &opts[i];
    return NULL;
}

/* "(0, 1]", "[1, inf)" etc. */
static void domain_text(const cli_opt *o, char *buf, size_t cap)
{
    char lo[32] = "-inf", hi[32] = "inf";
    if (o->bounds & (CLI_LO_OPEN | CLI_LO_CLOSED)) snprintf(lo, sizeof lo, "%g", o->lo);
    if (o->bounds & (CLI_HI_OPEN | CLI_HI_CLOSED)) snprintf(hi, sizeof hi, "%g", o->hi);
    snprintf(buf, cap, "%c%s, %s%c", (o->bounds & CLI_LO_CLOSED) ? '[' : '(', lo, hi,
             (o->bounds & CLI_HI_CLOSED) ? ']' : ')');
}

static int in_domain(const cli_opt *o, double v)
{
    if (!isfinite(v)) return 0;
    if ((o->bounds & CLI_LO_OPEN) && !(v > o->lo)) return 0;
    if ((o->bounds & CLI_LO_CLOSED) && !(v >= o->lo)) return 0;
    if ((o->bounds & CLI_HI_OPEN) && !(v < o->hi)) return 0;
    if ((o->bounds & CLI_HI_CLOSED) && !(v <= o->hi)) return 0;
    return 1;
}

static int parse_double(const char *s, double *out)
{
    if (!s || !*s) return 0;
    char *end = NULL;
    errno = 0;
    double v = strtod(s, &end);
    if (end == s || *end != '\0' || errno == ERANGE || !isfinite(v)) return 0;
    *out = v;
    return 1;
}

static int parse_size(const char *s, size_t *out)
{
    if (!s || !*s) return 0;
    /* Accept plain integers and exact floating forms such as 1e6. */
    char *end = NULL;
    errno = 0;
    unsigned long long v = strtoull(s, &end, 10);
    if (s[0] != '-' && end != s && *end == '\0' && errno == 0) {
        *out = (size_t)v;
        return v <= (unsigned long long)SIZE_MAX;
    }
    double d;
    if (!parse_double(s, &d) || d < 0 || d > 9.007199254740992e15 || d != floor(d)) return 0;
    *out = (size_t)d;
    return 1;
}

static int check_value(const cli_opt *o, double v, const char *origin, const char *text)
{
    if (in_domain(o, v)) return 1;
    char dom[96];
    domain_text(o, dom, sizeof dom);
    cli_error("%s must be in %s, got %s", origin, dom, text);
    return 0;
}

/* Splits "A:B[:C]" into at most 3 fields; returns the number of fields. */
static int split_colon(const char *value, char parts[3][64])
{
    int n = 0;
    const char *p = value;
    for (;;) {
        const char *q = strchr(p, ':');
        size_t len = q ? (size_t)(q - p) : strlen(p);
        if (n >= 3 || len >= 64) return -1;
        memcpy(parts[n], p, len);
        parts[n][len] = '\0';
        n++;
        if (!q) break;
        p = q + 1;
    }
    return n;
}

/* CLI_CHOICE: the index of @p value among the choices. */
static int set_choice(cli_opt *o, const char *value, const char *origin)
{
    for (int i = 0; o->choices[i]; ++i) {
        if (value && !strcmp(value, o->choices[i])) {
            *(int *)o->dest = i;
            return 0;
        }
    }
    char list[256] = "";
    for (int i = 0; o->choices[i]; ++i) {
        strncat(list, i ? "|" : "", sizeof list - strlen(list) - 1);
        strncat(list, o->choices[i], sizeof list - strlen(list) - 1);
    }
    cli_error("%s must be one of %s, got '%s'", origin, list, value ? value : "");
    return -1;
}

/* CLI_RANGE, CLI_STEPS: "X", "MIN:MAX:N" or "MIN:MAX:STEP". */
static int set_range(cli_opt *o, const char *value, const char *origin)
{
    char parts[3][64];
    int n = value ? split_colon(value, parts) : -1;
    cli_range r = {0};
    const char *form = o->type == CLI_RANGE ? "X or MIN:MAX:N" : "X or MIN:MAX:STEP";
    if (n == 1) {
        if (!parse_double(parts[0], &r.min)) {
            cli_error("%s expects %s, got '%s'", origin, form, value);
            return -1;
        }
        r.max = r.min;
        r.n = 1;
    } else if (n == 3) {
        if (!parse_double(parts[0], &r.min) || !parse_double(parts[1], &r.max)) {
            cli_error("%s expects %s, got '%s'", origin, form, value);
            return -1;
        }
        if (!(r.max >= r.min)) {
            cli_error("%s: MAX must not be below MIN, got '%s'", origin, value);
            return -1;
        }
        if (o->type == CLI_RANGE) {
            size_t np;
            if (!parse_size(parts[2], &np) || np < 1 || np > 1000000 ||
                (np == 1 && r.max != r.min)) {
                cli_error("%s: N must be an integer in [1, 1e6] (and > 1 when MAX > MIN), "
                          "got '%s'",
                          origin, parts[2]);
                return -1;
            }
            r.n = np;
        } else {
            if (!parse_double(parts[2], &r.step) || !(r.step > 0)) {
                cli_error("%s: STEP must be a positive number, got '%s'", origin, parts[2]);
                return -1;
            }
            double cnt = floor((r.max - r.min) / r.step + 1e-9) + 1.0;
            if (cnt > 1e6) {
                cli_error("%s: more than 1e6 points in '%s'", origin, value);
                return -1;
            }
            r.n = (size_t)cnt;
        }
    } else {
        cli_error("%s expects %s, got '%s'", origin, form, value ? value : "");
        return -1;
    }
    if (!check_value(o, r.min, origin, value) || !check_value(o, r.max, origin, value)) return -1;
    *(cli_range *)o->dest = r;
    return 0;
}

/* CLI_GRID: "MX:MY". */
static int set_grid(cli_opt *o, const char *value, const char *origin)
{
    char parts[3][64];
    int n = value ? split_colon(value, parts) : -1;
    size_t g[2];
    if (n != 2 || !parse_size(parts[0], &g[0]) || !parse_size(parts[1], &g[1])) {
        cli_error("%s expects MX:MY (two positive integers), got '%s'", origin, value ? value : "");
        return -1;
    }
    if (!check_value(o, (double)g[0], origin, value) ||
        !check_value(o, (double)g[1], origin, value))
        return -1;
    ((size_t *)o->dest)[0] = g[0];
    ((size_t *)o->dest)[1] = g[1];
    return 0;
}

/* CLI_U64: a non-negative integer (decimal, 0x hex or 0 octal). */
static int set_u64(cli_opt *o, const char *value, const char *origin)
{
    char *end = NULL;
    errno = 0;
    if (!value || !*value || value[0] == '-') {
        cli_error("%s expects a non-negative integer, got '%s'", origin, value ? value : "");
        return -1;
    }
    unsigned long long v = strtoull(value, &end, 0);
    if (*end != '\0' || errno == ERANGE) {
        cli_error("%s expects a non-negative integer, got '%s'", origin, value);
        return -1;
    }
    *(uint64_t *)o->dest = (uint64_t)v;
    return 0;
}

int cli_set(cli_opt *o, const char *value, const char *origin)
{
    int rc = 0;
    switch (o->type) {
    case CLI_FLAG:
        *(int *)o->dest = 1;
        break;
    case CLI_STRING:
        if (!value || !*value) {
            cli_error("%s needs a non-empty value", origin);
            return -1;
        }
        *(const char **)o->dest = value;
        break;
    case CLI_DOUBLE: {
        double v;
        if (!parse_double(value, &v)) {
            cli_error("%s expects a number, got '%s'", origin, value ? value : "");
            return -1;
        }
        if (!check_value(o, v, origin, value)) return -1;
        *(double *)o->dest = v;
        break;
    }
    case CLI_SIZE: {
        size_t v;
        if (!parse_size(value, &v)) {
            cli_error("%s expects a non-negative integer, got '%s'", origin, value ? value : "");
            return -1;
        }
        if (!check_value(o, (double)v, origin, value)) return -1;
        *(size_t *)o->dest = v;
        break;
    }
    case CLI_U64:
        rc = set_u64(o, value, origin);
        break;
    case CLI_CHOICE:
        rc = set_choice(o, value, origin);
        break;
    case CLI_RANGE:
    case CLI_STEPS:
        rc = set_range(o, value, origin);
        break;
    case CLI_GRID:
        rc = set_grid(o, value, origin);
        break;
    }
    if (rc == 0) o->seen = 1;
    return rc;
}

/* One option occurrence on the command line, applied after the config file. */
typedef struct parsed_arg {
    cli_opt *opt;
    const char *value;
} parsed_arg;

int cli_given(const cli_opt *opts, size_t n_opts, const char *name)
{
    for (size_t i = 0; i < n_opts; ++i)
        if (!strcmp(opts[i].name, name)) return opts[i].seen;
    return 0;
}

int cli_parse(cli_ctx *ctx, cli_opt *opts, size_t n_opts, int argc, char **argv)
{
    const char *command = ctx->command;
    /* "--config FILE" is built in unless the table has its own "config" option. */
    const int builtin_config = cli_find(opts, n_opts, "config") == NULL;
    struct option *lo = calloc(n_opts + 3, sizeof *lo);
    /* Each option occurrence uses at least one character of argv ("-vvv" holds three). */
    size_t cap_args = 1;
    for (int i = 0; i < argc; ++i)
        cap_args += strlen(argv[i]);
    parsed_arg *args = calloc(cap_args, sizeof *args);
    char shorts[2 * 64 + 4] = "+h";
    if (!lo || !args) {
        free(lo);
        free(args);
        cli_error("out of memory parsing options");
        return CLI_PARSE_ERROR;
    }
    size_t ns = 2;
    for (size_t i = 0; i < n_opts; ++i) {
        lo[i].name = opts[i].name;
        lo[i].has_arg = opts[i].type == CLI_FLAG ? no_argument : required_argument;
        lo[i].flag = NULL;
        lo[i].val = 256 + (int)i;
        if (opts[i].short_name && ns + 3 < sizeof shorts) {
            shorts[ns++] = (char)opts[i].short_name;
            if (opts[i].type != CLI_FLAG) shorts[ns++] = ':';
        }
    }
    shorts[ns] = '\0';
    lo[n_opts].name = "help";
    lo[n_opts].has_arg = no_argument;
    lo[n_opts].val = 'h';
    if (builtin_config) {
        lo[n_opts + 1].name = "config";
        lo[n_opts + 1].has_arg = required_argument;
        lo[n_opts + 1].val = 255;
    }
    optind = 0;
    opterr = 0;
    int rc = CLI_PARSE_OK;
    int c;
    size_t n_args = 0;
    const char *config = NULL;
    /* Pass 1: getopt semantics decide what is an option and what is its value. */
    while ((c = getopt_long(argc, argv, shorts, lo, NULL)) != -1) {
        if (c == 'h') {
            rc = CLI_PARSE_HELP;
            break;
        }
        if (c == 255) {
            if (config) {
                cli_error("--config given twice ('%s' and '%s')", config, optarg);
                rc = CLI_PARSE_ERROR;
                break;
            }
            if (!optarg || !*optarg) {
                cli_error("--config needs a file name");
                rc = CLI_PARSE_ERROR;
                break;
            }
            config = optarg;
            continue;
        }
        cli_opt *o = NULL;
        if (c >= 256)
            o = &opts[c - 256];
        else if (c != '?' && c != ':')
            for (size_t i = 0; i < n_opts; ++i)
                if (opts[i].short_name == c) o = &opts[i];
        if (!o) {
            const char *bad = argv[optind - 1];
            if (c == ':' || (optopt && strchr(shorts, optopt) && optopt != '?'))
                cli_error("option '%s' needs a value (see 'vibrogas %s --help')", bad, command);
            else if (optopt)
                cli_error("unknown option '-%c' (see 'vibrogas %s --help')", optopt, command);
            else
                cli_error("unknown or incomplete option '%s' (see 'vibrogas %s --help')", bad,
                          command);
            rc = CLI_PARSE_ERROR;
            break;
        }
        args[n_args].opt = o;
        args[n_args].value = optarg;
        n_args++;
    }
    if (rc == CLI_PARSE_OK && optind < argc) {
        cli_error("unexpected argument '%s' (see 'vibrogas %s --help')", argv[optind], command);
        rc = CLI_PARSE_ERROR;
    }
    /* Pass 2: the config file first, then the command line, so the command line wins. */
    if (rc == CLI_PARSE_OK && config && cli_config_file(ctx, opts, n_opts, config) != 0)
        rc = CLI_PARSE_ERROR;
    for (size_t i = 0; rc == CLI_PARSE_OK && i < n_args; ++i) {
        char origin[80];
        snprintf(origin, sizeof origin, "--%s", args[i].opt->name);
        if (cli_set(args[i].opt, args[i].value, origin) != 0) rc = CLI_PARSE_ERROR;
    }
    free(args);
    free(lo);
    return rc;
}

int cli_start(cli_ctx *ctx, cli_opt *opts, size_t n_opts, int argc, char **argv,
              const char *synopsis, const char *about)
{
    int rc = cli_parse(ctx, opts, n_opts, argc, argv);
    if (rc == CLI_PARSE_HELP) {
        cli_help(stdout, ctx->command, synopsis, about, opts, n_opts);
        return VG_EXIT_OK;
    }
    return rc == CLI_PARSE_OK ? -1 : VG_EXIT_USAGE;
}

int cli_main(cli_ctx *ctx, const cli_spec *spec, int argc, char **argv)
{
    void *args = calloc(1, spec->size);
    if (!args) {
        cli_error("out of memory");
        return VG_EXIT_RUNTIME;
    }
    size_t n = 0;
    cli_opt *opts = spec->options(args, &n);
    int rc = cli_start(ctx, opts, n, argc, argv, spec->synopsis, spec->about);
    if (rc < 0) rc = spec->run(ctx, args, argc, argv);
    free(args);
    return rc;
}

void cli_help(FILE *fp, const char *command, const char *synopsis, const char *about,
              const cli_opt *opts, size_t n_opts)
{
    fprintf(fp, "usage: vibrogas %s %s\n\n%s\n\noptions:\n", command, synopsis, about);
    for (size_t i = 0; i < n_opts; ++i) {
        char left[64];
        if (opts[i].short_name)
            snprintf(left, sizeof left, "-%c, --%s%s%s", opts[i].short_name, opts[i].name,
                     opts[i].metavar ? " " : "", opts[i].metavar ? opts[i].metavar : "");
        else
            snprintf(left, sizeof left, "    --%s%s%s", opts[i].name, opts[i].metavar ? " " : "",
                     opts[i].metavar ? opts[i].metavar : "");
        fprintf(fp, "  %-28s %s\n", left, opts[i].help);
    }
    int own_config = 0;
    for (size_t i = 0; i < n_opts; ++i)
        own_config |= !strcmp(opts[i].name, "config");
    if (!own_config)
        fprintf(fp, "  %-28s %s\n", "    --config FILE",
                "read options from an INI file (keys = long option names; command line wins)");
    fprintf(fp, "  %-28s %s\n", "-h, --help", "show this help and exit");
}
