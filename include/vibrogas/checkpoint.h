/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file checkpoint.h
 * Versioned binary checkpoint container for exact restarts.
 *
 * A checkpoint file is a 64-byte header followed by a payload of tagged
 * records. All integers and doubles are stored in the writer's native byte
 * order (a checkpoint is for continuing a run, not for exchange); the header
 * carries an endianness marker so a file from a machine of the other byte
 * order is refused instead of misread. Doubles are stored bit for bit, so a
 * restored run continues exactly.
 *
 * Header (offsets in bytes):
 *   0  char[4]  magic "VGCK"
 *   4  uint32   endianness marker 0x01020304
 *   8  uint32   format version (::VG_CKPT_FORMAT_VERSION)
 *  12  uint32   header size (64)
 *  16  uint32   kind: fourcc of the writer ('DSMC', 'EDMD', ...)
 *  20  uint32   number of records
 *  24  uint64   payload size in bytes
 *  32  uint32   zlib crc32 of the payload
 *  36  char[12] library version, NUL-padded
 *  48  char[12] git hash, NUL-padded
 *  60  uint32   zlib crc32 of header bytes 0..59
 * Record: uint32 tag (fourcc), uint32 reserved (0), uint64 size, then size
 * bytes of data and zero padding to a multiple of 8 bytes.
 *
 * Writing goes through vg_afile (temporary file, fsync, rename), so the file
 * under its final name is always either the previous checkpoint or the new
 * one, complete. Reading validates magic, endianness, version, sizes and both
 * checksums before any record is handed out, and never modifies the file.
 *
 * A writer or reader handle is used by one thread at a time.
 */
#ifndef VIBROGAS_CHECKPOINT_H
#define VIBROGAS_CHECKPOINT_H

#include <stddef.h>
#include <stdint.h>

#include "vibrogas/core.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Format version written by this build; the reader accepts exactly this version. */
#define VG_CKPT_FORMAT_VERSION 1u

/** Size of the fixed header in bytes. */
#define VG_CKPT_HEADER_SIZE 64u

/**
 * Four-character code as a uint32 whose bytes in memory (and in the file) on a
 * little-endian machine spell a, b, c, d: VG_CKPT_TAG('P','A','R','T').
 */
#define VG_CKPT_TAG(a, b, c, d)                                                                    \
    ((uint32_t)(unsigned char)(a) | ((uint32_t)(unsigned char)(b) << 8) |                          \
     ((uint32_t)(unsigned char)(c) << 16) | ((uint32_t)(unsigned char)(d) << 24))

/** Writes the printable form of @p tag ("PART", non-printable bytes as '?') into buf[5]. */
VG_API void vg_ckpt_tag_name(uint32_t tag, char buf[5]);

/* ------------------------------------------------------------------ writer */

/** A checkpoint being written (opaque). */
typedef struct vg_ckpt_writer vg_ckpt_writer;

/**
 * Starts writing a checkpoint of kind @p kind (a VG_CKPT_TAG fourcc naming
 * the engine) to @p path. Nothing appears under @p path until
 * vg_ckpt_writer_commit() succeeds; a previous checkpoint there stays intact
 * until then. Returns VG_EIO if the directory is not writable, VG_ENOMEM.
 */
VG_API vg_status vg_ckpt_writer_open(const char *path, uint32_t kind, vg_ckpt_writer **out);

/**
 * Appends a record of @p size bytes. Tags must be unique within a file
 * (VG_EINVAL otherwise). Errors are sticky: after a failure every further call
 * and the commit return the first error.
 */
VG_API vg_status vg_ckpt_add(vg_ckpt_writer *w, uint32_t tag, const void *data, size_t size);
/** Appends @p n doubles, bit for bit. */
VG_API vg_status vg_ckpt_add_doubles(vg_ckpt_writer *w, uint32_t tag, const double *v, size_t n);
/** Appends @p n unsigned 64-bit integers. */
VG_API vg_status vg_ckpt_add_u64s(vg_ckpt_writer *w, uint32_t tag, const uint64_t *v, size_t n);
/** Appends one double. */
VG_API vg_status vg_ckpt_add_double(vg_ckpt_writer *w, uint32_t tag, double v);
/** Appends one unsigned 64-bit integer. */
VG_API vg_status vg_ckpt_add_u64(vg_ckpt_writer *w, uint32_t tag, uint64_t v);
/** Appends a NUL-terminated string (stored with its terminator). */
VG_API vg_status vg_ckpt_add_str(vg_ckpt_writer *w, uint32_t tag, const char *s);
/** Appends @p n strings as consecutive NUL-terminated strings (e.g. a command line). */
VG_API vg_status vg_ckpt_add_strings(vg_ckpt_writer *w, uint32_t tag, size_t n,
                                     const char *const *s);
/** Appends one record made of @p n byte ranges, in order (a header and an array, say). */
VG_API vg_status vg_ckpt_add_parts(vg_ckpt_writer *w, uint32_t tag, size_t n,
                                   const void *const *data, const size_t *size);

/**
 * Finishes the header, flushes, fsyncs and renames the file to its final name,
 * and frees the writer (also on failure, when the temporary file is removed
 * and any previous checkpoint under the name is left untouched). Returns the
 * first error of any add call, or VG_EIO (e.g. disk full).
 */
VG_API vg_status vg_ckpt_writer_commit(vg_ckpt_writer *w);

/** Discards the checkpoint being written and frees the writer; NULL is a no-op. */
VG_API void vg_ckpt_writer_abort(vg_ckpt_writer *w);

/* ------------------------------------------------------------------ reader */

/** A validated checkpoint held in memory (opaque). */
typedef struct vg_ckpt_reader vg_ckpt_reader;

/**
 * Reads and validates the checkpoint at @p path. On failure returns VG_EIO
 * (cannot open or read) or VG_EFORMAT with a one-line message (vg_errmsg())
 * naming the file and the problem: "not a vibrogas checkpoint", "truncated",
 * "written on a machine of the other byte order", "format version 3 not
 * supported", "header checksum mismatch", "checksum mismatch", "trailing
 * bytes", "corrupt record table". @p expected_kind, if not 0, must equal the
 * kind in the header ("is a EDMD checkpoint, expected DSMC"). The file is
 * opened read-only and never modified.
 */
VG_API vg_status vg_ckpt_reader_open(const char *path, uint32_t expected_kind,
                                     vg_ckpt_reader **out);

/**
 * As vg_ckpt_reader_open() on @p size bytes at @p data (copied); @p name
 * stands for the file name in messages. For tests and fuzzing.
 */
VG_API vg_status vg_ckpt_reader_open_mem(const void *data, size_t size, const char *name,
                                         uint32_t expected_kind, vg_ckpt_reader **out);

/** Frees; NULL is a no-op. */
VG_API void vg_ckpt_reader_free(vg_ckpt_reader *r);

/** Kind fourcc from the header. */
VG_API uint32_t vg_ckpt_reader_kind(const vg_ckpt_reader *r);
/** Library version that wrote the file (borrowed, NUL-terminated). */
VG_API const char *vg_ckpt_reader_version(const vg_ckpt_reader *r);
/** The file name (or the name given to vg_ckpt_reader_open_mem), for messages. */
VG_API const char *vg_ckpt_reader_name(const vg_ckpt_reader *r);
/** Git hash of the build that wrote the file (borrowed, NUL-terminated). */
VG_API const char *vg_ckpt_reader_githash(const vg_ckpt_reader *r);
/** Number of records. */
VG_API size_t vg_ckpt_reader_count(const vg_ckpt_reader *r);
/** Tag of record @p i (< count), in file order. */
VG_API uint32_t vg_ckpt_reader_tag(const vg_ckpt_reader *r, size_t i);

/** Returns 1 if a record with @p tag exists. */
VG_API int vg_ckpt_has(const vg_ckpt_reader *r, uint32_t tag);

/**
 * Borrows the bytes of record @p tag (8-byte aligned, valid until the reader
 * is freed). VG_EFORMAT "record 'PART' missing" if absent.
 */
VG_API vg_status vg_ckpt_find(vg_ckpt_reader *r, uint32_t tag, const void **data, size_t *size);

/** Copies record @p tag into @p dst; its size must be exactly @p size (VG_EFORMAT). */
VG_API vg_status vg_ckpt_get(vg_ckpt_reader *r, uint32_t tag, void *dst, size_t size);

/**
 * Number of elements of @p elem_size bytes in record @p tag; VG_EFORMAT if the
 * record is missing or its size is not a multiple of @p elem_size.
 */
VG_API vg_status vg_ckpt_count(vg_ckpt_reader *r, uint32_t tag, size_t elem_size, size_t *n);

/** Copies exactly @p n doubles (VG_EFORMAT on a size mismatch). */
VG_API vg_status vg_ckpt_get_doubles(vg_ckpt_reader *r, uint32_t tag, double *v, size_t n);
/** Copies exactly @p n unsigned 64-bit integers. */
VG_API vg_status vg_ckpt_get_u64s(vg_ckpt_reader *r, uint32_t tag, uint64_t *v, size_t n);
/** Reads one double. */
VG_API vg_status vg_ckpt_get_double(vg_ckpt_reader *r, uint32_t tag, double *v);
/** Reads one unsigned 64-bit integer. */
VG_API vg_status vg_ckpt_get_u64(vg_ckpt_reader *r, uint32_t tag, uint64_t *v);
/**
 * Borrows a string written by vg_ckpt_add_str() (VG_EFORMAT if it is not
 * NUL-terminated or contains a NUL before the end).
 */
VG_API vg_status vg_ckpt_get_str(vg_ckpt_reader *r, uint32_t tag, const char **s);
/**
 * Reads strings written by vg_ckpt_add_strings(): *out is one malloc'd block
 * holding a NULL-terminated array of *n pointers and the strings; free() it.
 */
VG_API vg_status vg_ckpt_get_strings(vg_ckpt_reader *r, uint32_t tag, size_t *n, char ***out);

/**
 * Logs a warning (vg_log) for each record no getter asked for: a newer minor
 * writer may add records an older reader does not know; they are skipped.
 */
VG_API void vg_ckpt_reader_warn_unused(const vg_ckpt_reader *r);

#ifdef __cplusplus
}
#endif
#endif
