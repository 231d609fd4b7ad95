/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file io.h
 * Output helpers shared by every command: atomic files (write to a temporary
 * file in the same directory, fsync, rename), output directories, and a small
 * streaming JSON writer for run.json.
 */
#ifndef VIBROGAS_IO_H
#define VIBROGAS_IO_H

#include <stdio.h>

#include "vibrogas/core.h"

#ifdef __cplusplus
extern "C" {
#endif

/** A file being written atomically: invisible under its final name until committed. */
typedef struct vg_afile vg_afile;

/**
 * Opens "<path>.tmp.<pid>" for writing. On success @p out holds a handle whose
 * stream is vg_afile_stream(). Returns VG_EIO if the directory is not writable.
 */
VG_API vg_status vg_afile_open(const char *path, vg_afile **out);

/** The stdio stream to write to; valid until commit or abort. */
VG_API FILE *vg_afile_stream(vg_afile *f);

/**
 * Flushes, fsyncs, closes and renames the temporary file to its final name, and
 * frees the handle (also on failure, after removing the temporary file).
 * Returns VG_EIO if any write failed (for example a full disk).
 */
VG_API vg_status vg_afile_commit(vg_afile *f);

/** Closes and removes the temporary file and frees the handle; NULL is a no-op. */
VG_API void vg_afile_abort(vg_afile *f);

/** Creates @p dir and its parents (mode 0777 & ~umask); existing directories are fine. */
VG_API vg_status vg_io_mkdir_p(const char *dir);

/**
 * Creates @p dir if needed and proves it writable by creating and removing a
 * probe file. Lets a command fail at start, not after hours of computing.
 */
VG_API vg_status vg_io_check_writable(const char *dir);

/** Returns 1 if @p path exists (any type), 0 otherwise. */
VG_API int vg_io_exists(const char *path);

/** Joins "dir/name" into @p buf; VG_EINVAL if it does not fit in @p cap bytes. */
VG_API vg_status vg_io_join(char *buf, size_t cap, const char *dir, const char *name);

/** Maximum nesting depth of a vg_json writer. */
#define VG_JSON_MAX_DEPTH 16

/** Streaming JSON writer (pretty-printed, keys in call order). Plain data; no allocation. */
typedef struct vg_json {
    FILE *fp;                       /**< Destination stream (not owned). */
    int depth;                      /**< Current nesting depth. */
    int n_items[VG_JSON_MAX_DEPTH]; /**< Items written at each depth (for commas). */
    char closer[VG_JSON_MAX_DEPTH]; /**< Bracket that closes each depth. */
} vg_json;

/** Starts the top-level object on @p fp. */
VG_API void vg_json_begin(vg_json *j, FILE *fp);
/** Ends the top-level object and writes a newline. */
VG_API void vg_json_end(vg_json *j);
/** Opens a nested object under @p key (key NULL inside arrays). */
VG_API void vg_json_object(vg_json *j, const char *key);
/** Opens a nested array under @p key (key NULL inside arrays). */
VG_API void vg_json_array(vg_json *j, const char *key);
/** Closes the innermost object or array. */
VG_API void vg_json_close(vg_json *j);
/** A number, printed with %.17g; non-finite values become null. */
VG_API void vg_json_num(vg_json *j, const char *key, double v);
/** An integer. */
VG_API void vg_json_int(vg_json *j, const char *key, long long v);
/** An unsigned 64-bit integer (seeds, counters). */
VG_API void vg_json_u64(vg_json *j, const char *key, uint64_t v);
/** A string, escaped; NULL becomes null. */
VG_API void vg_json_str(vg_json *j, const char *key, const char *s);
/** A boolean. */
VG_API void vg_json_bool(vg_json *j, const char *key, int v);
/**
 * Writes the provenance block every run.json starts with: "program",
 * "version", "git", "created_utc" and "command_line" (argv joined by spaces).
 */
VG_API void vg_json_provenance(vg_json *j, int argc, char *const *argv);

#ifdef __cplusplus
}
#endif
#endif
