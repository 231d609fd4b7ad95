/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Test assertions: GSL's gsl_test reports each check (FAIL lines always,
 * PASS lines with GSL_TEST_VERBOSE=1); these wrappers add the pass/fail count
 * that vg_test_summary prints as "name: N passed, N failed".
 */
#ifndef VG_TEST_H
#define VG_TEST_H

#include <gsl/gsl_errno.h>
#include <gsl/gsl_test.h>

#define VG_TEST_PRINTF(f, a) __attribute__((format(printf, f, a)))

/* Passes when ok is non-zero. */
void vg_test(int ok, const char *fmt, ...) VG_TEST_PRINTF(2, 3);
/* Passes when |result - expected| <= tol * |expected| (or |result| <= tol if expected is 0). */
void vg_test_rel(double result, double expected, double tol, const char *fmt, ...)
    VG_TEST_PRINTF(4, 5);
/* Passes when |result - expected| <= tol. */
void vg_test_abs(double result, double expected, double tol, const char *fmt, ...)
    VG_TEST_PRINTF(4, 5);
/* Passes when result == expected. */
void vg_test_int(long long result, long long expected, const char *fmt, ...) VG_TEST_PRINTF(3, 4);
/* Prints "name: N passed, N failed" and returns the exit status (1 if any failed or none ran). */
int vg_test_summary(const char *name);
/* Runs a shell command, returns its exit status (or -1), capturing stdout into buf if non-NULL. */
int vg_test_run(const char *cmd, char *buf, size_t cap);
/* Reads a whole file into a malloc'ed, NUL-terminated buffer (NULL if it cannot be read);
 * *len (if not NULL) gets its size in bytes. */
char *vg_test_slurp(const char *path, size_t *len);
/* Creates a fresh empty temporary directory under the build tree; returns its path (static). */
const char *vg_test_tmpdir(const char *tag);

#endif
