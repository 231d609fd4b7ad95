/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Library logging through a replaceable handler. */
#include <stdarg.h>
#include <stdio.h>

#include "vibrogas/core.h"

static void default_handler(vg_log_level level, const char *msg, void *userdata)
{
    (void)userdata;
    const char *tag = level >= VG_LOG_ERROR  ? "error"
                      : level >= VG_LOG_WARN ? "warning"
                      : level >= VG_LOG_INFO ? "info"
                                             : "debug";
    fprintf(stderr, "vibrogas: %s: %s\n", tag, msg);
}

static vg_log_fn handler = default_handler;
static void *handler_data = NULL;
static vg_log_level min_level = VG_LOG_WARN;

void vg_set_log_handler(vg_log_fn fn, void *userdata)
{
    handler = fn ? fn : default_handler;
    handler_data = fn ? userdata : NULL;
}

void vg_set_log_level(vg_log_level level)
{
    min_level = level;
}

void vg_log(vg_log_level level, const char *fmt, ...)
{
    if (level < min_level) return;
    char msg[1024];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    handler(level, msg, handler_data);
}
