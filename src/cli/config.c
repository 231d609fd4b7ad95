/* SPDX-License-Identifier: GPL-3.0-or-later */
/* INI configuration files (--config FILE) read with libinih into the same option tables as argv. */
#include <errno.h>
#include <stdlib.h>
#include <string.h>

#include <ini.h>

#include "cli.h"

void cli_ctx_init(cli_ctx *c, int argc, char **argv, const cli_command *commands, size_t n)
{
    memset(c, 0, sizeof *c);
    c->argc = argc;
    c->argv = argv;
    c->commands = commands;
    c->n_commands = n;
    c->command = "vibrogas";
    c->mpi_size = 1;
}

void cli_ctx_free(cli_ctx *c)
{
    for (size_t i = 0; i < c->n_store; ++i)
        free(c->store[i]);
    free(c->store);
    c->store = NULL;
    c->n_store = c->cap_store = 0;
}

int cli_keep(cli_ctx *c, void *block)
{
    if (c->n_store == c->cap_store) {
        size_t cap = c->cap_store ? 2 * c->cap_store : 16;
        char **p = realloc(c->store, cap * sizeof *p);
        if (!p) {
            free(block);
            return -1;
        }
        c->store = p;
        c->cap_store = cap;
    }
    c->store[c->n_store++] = block;
    return 0;
}

static char *store_copy(cli_ctx *ctx, const char *s)
{
    size_t len = strlen(s);
    char *c = malloc(len + 1);
    if (!c) return NULL;
    memcpy(c, s, len + 1);
    return cli_keep(ctx, c) == 0 ? c : NULL;
}

/* The input, read line by line so that errors can name the line. */
typedef struct cfg_input {
    FILE *fp;         /* file input, or */
    const char *text; /* string input (may contain NUL only at its end) */
    size_t len, pos;
    int line;         /* number of the line last handed to inih (1-based) */
    int too_long;     /* a line did not fit inih's buffer */
    int section_line; /* line of the last "[section]" header */
} cfg_input;

typedef struct cfg_state {
    cli_ctx *ctx;
    const char *command;
    cli_opt *opts;
    size_t n_opts;
    const char *name; /* file name for messages */
    cfg_input *in;
    int *key_line; /* line where each option was set, 0 if not yet */
    int failed;    /* an error was reported */
} cfg_state;

/* inih reader: one line per call (like fgets), counting lines. */
static char *cfg_reader(char *buf, int num, void *stream)
{
    cfg_input *in = stream;
    if (in->too_long || num < 2) return NULL;
    size_t cap = (size_t)num - 1, k = 0;
    if (in->fp) {
        if (!fgets(buf, num, in->fp)) return NULL;
        k = strlen(buf);
        /* A line filling the buffer without its newline is longer than inih accepts. */
        if (k == cap && buf[k - 1] != '\n' && !feof(in->fp)) {
            int c = fgetc(in->fp);
            if (c != EOF) {
                in->too_long = 1;
                in->line++;
                return NULL;
            }
        }
    } else {
        if (in->pos >= in->len) return NULL;
        while (k < cap && in->pos < in->len) {
            char c = in->text[in->pos++];
            if (c == '\0') c = ' '; /* an embedded NUL would end the line early: treat as a blank */
            buf[k++] = c;
            if (c == '\n') break;
        }
        buf[k] = '\0';
        if (k == cap && buf[k - 1] != '\n' && in->pos < in->len) {
            in->too_long = 1;
            in->line++;
            return NULL;
        }
    }
    in->line++;
    const char *p = buf;
    while (*p == ' ' || *p == '\t')
        ++p;
    if (*p == '[') in->section_line = in->line;
    return buf;
}

/* A section of another command: a shared file may hold [dsmc] and [md] sections side by side,
 * each command reading its own. */
static int section_known(const cli_ctx *ctx, const char *section)
{
    for (size_t i = 0; i < ctx->n_commands; ++i)
        if (!strcmp(section, ctx->commands[i].name)) return 1;
    return 0;
}

static int cfg_handler(void *user, const char *section, const char *key, const char *value)
{
    cfg_state *st = user;
    if (st->failed) return 1; /* only the first error is reported */
    const int line = st->in->line;
    if (section[0] != '\0' && strcmp(section, st->command) != 0) {
        if (section_known(st->ctx, section)) return 1; /* another command's section */
        cli_error("%s:%d: unknown section [%s] (expected [%s] or none)", st->name,
                  st->in->section_line ? st->in->section_line : line, section, st->command);
        st->failed = 1;
        return 0;
    }
    /* Keys are long option names; '_' may stand for '-'. */
    char name[64];
    size_t len = strlen(key);
    if (len == 0 || len >= sizeof name) {
        cli_error("%s:%d: unknown key '%s'", st->name, line, key);
        st->failed = 1;
        return 0;
    }
    for (size_t i = 0; i <= len; ++i)
        name[i] = key[i] == '_' ? '-' : key[i];
    cli_opt *o = cli_find(st->opts, st->n_opts, name);
    if (!o || !strcmp(name, "config")) {
        cli_error("%s:%d: unknown key '%s'%s", st->name, line, key,
                  o ? " (a config file cannot name another)" : "");
        st->failed = 1;
        return 0;
    }
    size_t idx = (size_t)(o - st->opts);
    if (st->key_line[idx]) {
        cli_error("%s:%d: key '%s' set twice (first on line %d)", st->name, line, key,
                  st->key_line[idx]);
        st->failed = 1;
        return 0;
    }
    st->key_line[idx] = line;
    char origin[128];
    snprintf(origin, sizeof origin, "%s:%d: %s", st->name, line, o->name);
    if (o->type == CLI_FLAG) {
        static const char *const yes[] = {"1", "true", "yes", "on", NULL};
        static const char *const no[] = {"0", "false", "no", "off", NULL};
        for (int i = 0; yes[i]; ++i) {
            if (!strcmp(value, yes[i])) {
                *(int *)o->dest = 1;
                o->seen = 1;
                return 1;
            }
        }
        for (int i = 0; no[i]; ++i) {
            if (!strcmp(value, no[i])) {
                *(int *)o->dest = 0;
                o->seen = 1;
                return 1;
            }
        }
        cli_error("%s must be true or false, got '%s'", origin, value);
        st->failed = 1;
        return 0;
    }
    const char *v = value;
    if (o->type == CLI_STRING) {
        v = store_copy(st->ctx, value);
        if (!v) {
            cli_error("%s: out of memory", origin);
            st->failed = 1;
            return 0;
        }
    }
    if (cli_set(o, v, origin) != 0) {
        st->failed = 1;
        return 0;
    }
    return 1;
}

static int cfg_run(cli_ctx *ctx, cli_opt *opts, size_t n_opts, cfg_input *in, const char *name)
{
    cfg_state st = {ctx, ctx->command, opts, n_opts, name, in, NULL, 0};
    st.key_line = calloc(n_opts ? n_opts : 1, sizeof *st.key_line);
    if (!st.key_line) {
        cli_error("out of memory reading '%s'", name);
        return -1;
    }
    int rc = ini_parse_stream(cfg_reader, in, cfg_handler, &st);
    free(st.key_line);
    if (st.failed) return -1;
    if (in->too_long) {
        cli_error("%s:%d: line too long (at most %d characters)", name, in->line, INI_MAX_LINE - 2);
        return -1;
    }
    if (rc == -2) {
        cli_error("out of memory reading '%s'", name);
        return -1;
    }
    if (rc != 0) {
        cli_error("%s:%d: syntax error (expected 'key = value', '[section]' or a comment)", name,
                  rc);
        return -1;
    }
    return 0;
}

int cli_config_file(cli_ctx *ctx, cli_opt *opts, size_t n_opts, const char *path)
{
    FILE *fp = fopen(path, "r");
    if (!fp) {
        cli_error("cannot read config file '%s': %s", path, strerror(errno));
        return -1;
    }
    cfg_input in = {0};
    in.fp = fp;
    int rc = cfg_run(ctx, opts, n_opts, &in, path);
    if (rc == 0 && ferror(fp)) {
        cli_error("reading config file '%s' failed", path);
        rc = -1;
    }
    fclose(fp);
    return rc;
}

int cli_config_string(cli_ctx *ctx, cli_opt *opts, size_t n_opts, const char *text, size_t len,
                      const char *name)
{
    cfg_input in = {0};
    in.text = text;
    in.len = len;
    return cfg_run(ctx, opts, n_opts, &in, name);
}
