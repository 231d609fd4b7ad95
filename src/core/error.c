/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Status strings, per-thread error messages and the error hook. */
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "vibrogas/core.h"

static _Thread_local char errbuf[1024];

const char *vg_strerror(vg_status code)
{
    switch (code) {
    case VG_OK:
        return "success";
    case VG_EINVAL:
        return "invalid argument";
    case VG_ENOMEM:
        return "out of memory";
    case VG_EIO:
        return "input/output error";
    case VG_EFORMAT:
        return "malformed input";
    case VG_ENOCONV:
        return "no convergence";
    case VG_EGSL:
        return "GSL error";
    case VG_EPHYS:
        return "physical invariant violated";
    case VG_ESTATE:
        return "invalid state";
    case VG_EINTR:
        return "interrupted";
    }
    return "unknown status";
}

const char *vg_errmsg(void)
{
    return errbuf;
}

void vg_clear_error(void)
{
    errbuf[0] = '\0';
}

void vg_error_hook(void)
{
    /* Intentionally empty: set a breakpoint here to catch every failure. */
}

vg_status vg_fail_at(vg_status code, const char *file, int line, const char *fmt, ...)
{
    (void)file;
    (void)line;
    /* Format into a local buffer first: callers may pass vg_errmsg() itself as an
     * argument (wrapping a lower-level message), and vsnprintf must not read the
     * buffer it writes. */
    char tmp[sizeof errbuf];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(tmp, sizeof tmp, fmt, ap);
    va_end(ap);
    memcpy(errbuf, tmp, sizeof errbuf);
    vg_error_hook();
    return code;
}
