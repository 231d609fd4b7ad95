/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file core.h
 * Status codes, per-thread error messages, logging and common constants.
 *
 * Every fallible library function returns a ::vg_status. On failure the library
 * stores a one-line, human-readable description of the cause for the calling
 * thread, retrievable with vg_errmsg() until the next failure on that thread.
 */
#ifndef VIBROGAS_CORE_H
#define VIBROGAS_CORE_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#if defined(__GNUC__)
#define VG_API          __attribute__((visibility("default")))
#define VG_PRINTF(f, a) __attribute__((format(printf, f, a)))
#else
#define VG_API
#define VG_PRINTF(f, a)
#endif

/** pi to double precision (strict C17 has no M_PI). */
#define VG_PI 3.14159265358979323846264338327950288

/** Result codes of fallible library functions. */
typedef enum vg_status {
    VG_OK = 0,  /**< Success. */
    VG_EINVAL,  /**< Invalid argument or parameter out of its domain. */
    VG_ENOMEM,  /**< Allocation failed or size overflow. */
    VG_EIO,     /**< File could not be opened, written, synced or renamed. */
    VG_EFORMAT, /**< Malformed input file (CSV, INI, checkpoint). */
    VG_ENOCONV, /**< Iterative method did not converge. */
    VG_EGSL,    /**< A GSL routine reported an error. */
    VG_EPHYS,   /**< A physical invariant failed (overlap, collapse, NaN). */
    VG_ESTATE,  /**< Call not allowed in the object's current state. */
    VG_EINTR    /**< Interrupted by a signal flag; state is consistent. */
} vg_status;

/** Static description of a status code; never NULL. */
VG_API const char *vg_strerror(vg_status code);

/** Detail of the last failure on the calling thread ("" if none). */
VG_API const char *vg_errmsg(void);

/**
 * Records a failure message for the calling thread and returns @p code.
 * Use through VG_FAIL(). Calls vg_error_hook() so one breakpoint catches all.
 */
VG_API vg_status vg_fail_at(vg_status code, const char *file, int line, const char *fmt, ...)
    VG_PRINTF(4, 5);

/** Called on every failure; a place for a debugger breakpoint. Does nothing. */
VG_API void vg_error_hook(void);

/** Clears the calling thread's error message. */
VG_API void vg_clear_error(void);

#define VG_FAIL(code, ...) vg_fail_at((code), __FILE__, __LINE__, __VA_ARGS__)

/** Log levels. */
typedef enum vg_log_level { VG_LOG_DEBUG = 0, VG_LOG_INFO, VG_LOG_WARN, VG_LOG_ERROR } vg_log_level;

/** Log handler: receives the level and the formatted message (no trailing newline). */
typedef void (*vg_log_fn)(vg_log_level level, const char *msg, void *userdata);

/**
 * Sets the process-wide log handler (NULL restores the default, which prints
 * WARN and ERROR messages to stderr as "vibrogas: warning: ..."). Not thread-safe:
 * call once at start-up.
 */
VG_API void vg_set_log_handler(vg_log_fn fn, void *userdata);

/** Minimum level passed to the handler (default VG_LOG_WARN). */
VG_API void vg_set_log_level(vg_log_level level);

/** Formats and emits a log message. Thread-safe with the default handler. */
VG_API void vg_log(vg_log_level level, const char *fmt, ...) VG_PRINTF(2, 3);

/** Library version "MAJOR.MINOR.PATCH". */
VG_API const char *vg_version(void);

/** Git commit the library was configured from ("unknown" outside a checkout). */
VG_API const char *vg_githash(void);

/** Number of OpenMP threads the library will use (1 without OpenMP). */
VG_API int vg_max_threads(void);

#ifdef __cplusplus
}
#endif
#endif
