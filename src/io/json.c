/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A minimal streaming JSON writer for run.json files. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "vibrogas/io.h"

/* Items at depth d are indented by d + 1 levels (the top-level object is depth 0). */
static void indent(vg_json *j)
{
    for (int i = 0; i <= j->depth; ++i)
        fputs("  ", j->fp);
}

/* Comma, newline, indentation and key for the next item at the current depth. */
static void item(vg_json *j, const char *key)
{
    if (j->n_items[j->depth]++ > 0) fputc(',', j->fp);
    fputc('\n', j->fp);
    indent(j);
    if (key) fprintf(j->fp, "\"%s\": ", key);
}

static void put_string(FILE *fp, const char *s)
{
    fputc('"', fp);
    for (const unsigned char *p = (const unsigned char *)s; *p; ++p) {
        switch (*p) {
        case '"':
            fputs("\\\"", fp);
            break;
        case '\\':
            fputs("\\\\", fp);
            break;
        case '\n':
            fputs("\\n", fp);
            break;
        case '\t':
            fputs("\\t", fp);
            break;
        case '\r':
            fputs("\\r", fp);
            break;
        default:
            if (*p < 0x20)
                fprintf(fp, "\\u%04x", *p);
            else
                fputc(*p, fp);
        }
    }
    fputc('"', fp);
}

void vg_json_begin(vg_json *j, FILE *fp)
{
    memset(j, 0, sizeof *j);
    j->fp = fp;
    fputc('{', fp);
}

void vg_json_end(vg_json *j)
{
    while (j->depth > 0)
        vg_json_close(j);
    fputs("\n}\n", j->fp);
}

static void open_nested(vg_json *j, const char *key, char open, char close)
{
    item(j, key);
    fputc(open, j->fp);
    if (j->depth + 1 < VG_JSON_MAX_DEPTH) j->depth++;
    j->n_items[j->depth] = 0;
    j->closer[j->depth] = close;
}

void vg_json_object(vg_json *j, const char *key)
{
    open_nested(j, key, '{', '}');
}

void vg_json_array(vg_json *j, const char *key)
{
    open_nested(j, key, '[', ']');
}

void vg_json_close(vg_json *j)
{
    if (j->depth == 0) return;
    int had = j->n_items[j->depth];
    char c = j->closer[j->depth];
    j->depth--;
    if (had) {
        fputc('\n', j->fp);
        for (int i = 0; i <= j->depth; ++i)
            fputs("  ", j->fp);
    }
    fputc(c, j->fp);
}

void vg_json_num(vg_json *j, const char *key, double v)
{
    item(j, key);
    if (isfinite(v))
        fprintf(j->fp, "%.17g", v);
    else
        fputs("null", j->fp);
}

void vg_json_int(vg_json *j, const char *key, long long v)
{
    item(j, key);
    fprintf(j->fp, "%lld", v);
}

void vg_json_u64(vg_json *j, const char *key, uint64_t v)
{
    item(j, key);
    fprintf(j->fp, "%llu", (unsigned long long)v);
}

void vg_json_str(vg_json *j, const char *key, const char *s)
{
    item(j, key);
    if (s)
        put_string(j->fp, s);
    else
        fputs("null", j->fp);
}

void vg_json_bool(vg_json *j, const char *key, int v)
{
    item(j, key);
    fputs(v ? "true" : "false", j->fp);
}

void vg_json_provenance(vg_json *j, int argc, char *const *argv)
{
    vg_json_str(j, "program", "vibrogas");
    vg_json_str(j, "version", vg_version());
    vg_json_str(j, "git", vg_githash());
    char stamp[32] = "";
    time_t now = time(NULL);
    struct tm tmv;
    if (gmtime_r(&now, &tmv)) strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", &tmv);
    vg_json_str(j, "created_utc", stamp);
    char line[4096];
    size_t used = 0;
    line[0] = '\0';
    for (int i = 0; i < argc && used + 1 < sizeof line; ++i) {
        int n = snprintf(line + used, sizeof line - used, "%s%s", i ? " " : "", argv[i]);
        if (n < 0) break;
        used += (size_t)n;
    }
    vg_json_str(j, "command_line", line);
}
