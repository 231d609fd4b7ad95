/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Counting wrappers over GSL's test reporters, and small helpers for CLI tests. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "vg_test.h"

static int n_pass, n_fail;

static void record(int ok, const char *text)
{
    if (ok)
        n_pass++;
    else
        n_fail++;
    gsl_test(!ok, "%s", text);
}

void vg_test(int ok, const char *fmt, ...)
{
    char buf[1024];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    record(ok, buf);
}

void vg_test_rel(double result, double expected, double tol, const char *fmt, ...)
{
    char buf[1024];
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    double err = expected != 0.0 ? fabs(result - expected) / fabs(expected) : fabs(result);
    int ok = isfinite(result) && err <= tol;
    if (n >= 0 && (size_t)n < sizeof buf)
        snprintf(buf + n, sizeof buf - (size_t)n, " (%.12g vs %.12g, rel %.2e, tol %.1e)", result,
                 expected, err, tol);
    record(ok, buf);
}

void vg_test_abs(double result, double expected, double tol, const char *fmt, ...)
{
    char buf[1024];
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    double err = fabs(result - expected);
    int ok = isfinite(result) && err <= tol;
    if (n >= 0 && (size_t)n < sizeof buf)
        snprintf(buf + n, sizeof buf - (size_t)n, " (%.12g vs %.12g, abs %.2e, tol %.1e)", result,
                 expected, err, tol);
    record(ok, buf);
}

void vg_test_int(long long result, long long expected, const char *fmt, ...)
{
    char buf[1024];
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    if (n >= 0 && (size_t)n < sizeof buf)
        snprintf(buf + n, sizeof buf - (size_t)n, " (%lld vs %lld)", result, expected);
    record(result == expected, buf);
}

int vg_test_summary(const char *name)
{
    printf("%s: %d passed, %d failed\n", name, n_pass, n_fail);
    return (n_fail > 0 || n_pass == 0) ? 1 : 0;
}

int vg_test_run(const char *cmd, char *buf, size_t cap)
{
    FILE *p = popen(cmd, "r");
    if (!p) return -1;
    size_t used = 0;
    char tmp[4096];
    size_t got;
    while ((got = fread(tmp, 1, sizeof tmp, p)) > 0) {
        if (buf && used + 1 < cap) {
            size_t take = got < cap - 1 - used ? got : cap - 1 - used;
            memcpy(buf + used, tmp, take);
            used += take;
        }
    }
    if (buf && cap) buf[used] = '\0';
    int st = pclose(p);
    if (st == -1 || !WIFEXITED(st)) return -1;
    return WEXITSTATUS(st);
}

const char *vg_test_tmpdir(const char *tag)
{
    static char path[4096];
    snprintf(path, sizeof path, "%s/tmp-tests/%s.%ld", VG_BINARY_DIR, tag, (long)getpid());
    char cmd[2 * sizeof path + 64];
    snprintf(cmd, sizeof cmd, "rm -rf '%s' && mkdir -p '%s'", path, path);
    if (system(cmd) != 0) return NULL;
    return path;
}

char *vg_test_slurp(const char *path, size_t *len)
{
    if (len) *len = 0;
    FILE *fp = fopen(path, "rb");
    if (!fp) return NULL;
    char *buf = NULL;
    size_t used = 0, cap = 0, got;
    do {
        if (used + 4096 + 1 > cap) {
            size_t ncap = cap ? 2 * cap : 65536;
            char *nb = realloc(buf, ncap);
            if (!nb) {
                free(buf);
                fclose(fp);
                return NULL;
            }
            buf = nb;
            cap = ncap;
        }
        got = fread(buf + used, 1, cap - used - 1, fp);
        used += got;
    } while (got > 0);
    fclose(fp);
    buf[used] = '\0';
    if (len) *len = used;
    return buf;
}
