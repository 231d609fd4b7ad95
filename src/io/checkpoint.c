/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Checkpoint container: tagged binary records behind a checked header, written atomically. */
#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <zlib.h>

#include "vibrogas/checkpoint.h"
#include "vibrogas/io.h"

#define CK_MAGIC       "VGCK"
#define CK_ENDIAN      0x01020304u
#define CK_ENDIAN_SWAP 0x04030201u
#define CK_RECHEAD     16u
#define CK_VERSION_LEN 12u
#define CK_MAX_RECORDS 4096u

/* Header field offsets (see checkpoint.h). */
enum {
    H_MAGIC = 0,
    H_ENDIAN = 4,
    H_VERSION = 8,
    H_HSIZE = 12,
    H_KIND = 16,
    H_NREC = 20,
    H_PSIZE = 24,
    H_PCRC = 32,
    H_LIBVER = 36,
    H_GIT = 48,
    H_HCRC = 60
};

void vg_ckpt_tag_name(uint32_t tag, char buf[5])
{
    for (int i = 0; i < 4; ++i) {
        unsigned c = (tag >> (8 * i)) & 0xffu;
        buf[i] = (c >= 0x20 && c < 0x7f) ? (char)c : '?';
    }
    buf[4] = '\0';
}

/* zlib's crc32 takes uInt lengths; feed large buffers in chunks. */
static uint32_t crc_update(uint32_t crc, const void *data, size_t n)
{
    const unsigned char *p = data;
    uLong c = crc;
    while (n > 0) {
        uInt chunk = n > (size_t)(UINT_MAX / 2) ? (uInt)(UINT_MAX / 2) : (uInt)n;
        c = crc32(c, p, chunk);
        p += chunk;
        n -= chunk;
    }
    return (uint32_t)c;
}

static void put_u32(unsigned char *b, size_t off, uint32_t v)
{
    memcpy(b + off, &v, 4);
}

static void put_u64(unsigned char *b, size_t off, uint64_t v)
{
    memcpy(b + off, &v, 8);
}

static uint32_t get_u32(const unsigned char *b, size_t off)
{
    uint32_t v;
    memcpy(&v, b + off, 4);
    return v;
}

static uint64_t get_u64(const unsigned char *b, size_t off)
{
    uint64_t v;
    memcpy(&v, b + off, 8);
    return v;
}

/* ------------------------------------------------------------------ writer */

struct vg_ckpt_writer {
    vg_afile *af;
    FILE *fp;
    uint32_t kind;
    uint32_t n_records;
    uint64_t payload_size;
    uint32_t crc;
    vg_status err;
    uint32_t *tags;
    size_t cap_tags;
};

vg_status vg_ckpt_writer_open(const char *path, uint32_t kind, vg_ckpt_writer **out)
{
    *out = NULL;
    vg_ckpt_writer *w = calloc(1, sizeof *w);
    if (!w) return VG_FAIL(VG_ENOMEM, "allocating a checkpoint writer");
    vg_status rc = vg_afile_open(path, &w->af);
    if (rc != VG_OK) {
        free(w);
        return rc;
    }
    w->fp = vg_afile_stream(w->af);
    w->kind = kind;
    w->crc = (uint32_t)crc32(0L, Z_NULL, 0);
    unsigned char zero[VG_CKPT_HEADER_SIZE] = {0};
    if (fwrite(zero, 1, sizeof zero, w->fp) != sizeof zero)
        w->err = VG_FAIL(VG_EIO, "writing checkpoint '%s' failed", path);
    *out = w;
    return VG_OK;
}

static void writer_bytes(vg_ckpt_writer *w, const void *data, size_t n)
{
    if (w->err != VG_OK || n == 0) return;
    if (fwrite(data, 1, n, w->fp) != n) {
        w->err = VG_FAIL(VG_EIO, "writing a checkpoint record failed: %s", strerror(errno));
        return;
    }
    w->crc = crc_update(w->crc, data, n);
    w->payload_size += n;
}

/* Starts a record of @p size bytes: checks the tag, writes the record header. */
static int writer_begin(vg_ckpt_writer *w, uint32_t tag, size_t size)
{
    if (w->err != VG_OK) return 0;
    char name[5];
    vg_ckpt_tag_name(tag, name);
    for (size_t i = 0; i < w->n_records; ++i) {
        if (w->tags[i] == tag) {
            w->err = VG_FAIL(VG_EINVAL, "checkpoint record '%s' written twice", name);
            return 0;
        }
    }
    if (w->n_records >= CK_MAX_RECORDS) {
        w->err = VG_FAIL(VG_EINVAL, "more than %u checkpoint records", CK_MAX_RECORDS);
        return 0;
    }
    if (w->n_records == w->cap_tags) {
        size_t cap = w->cap_tags ? 2 * w->cap_tags : 32;
        uint32_t *t = realloc(w->tags, cap * sizeof *t);
        if (!t) {
            w->err = VG_FAIL(VG_ENOMEM, "allocating checkpoint tags");
            return 0;
        }
        w->tags = t;
        w->cap_tags = cap;
    }
    w->tags[w->n_records++] = tag;
    unsigned char h[CK_RECHEAD];
    put_u32(h, 0, tag);
    put_u32(h, 4, 0);
    put_u64(h, 8, (uint64_t)size);
    writer_bytes(w, h, sizeof h);
    return w->err == VG_OK;
}

/* Pads the record of @p size bytes to a multiple of 8. */
static vg_status writer_end(vg_ckpt_writer *w, size_t size)
{
    static const unsigned char zero[8] = {0};
    writer_bytes(w, zero, (8 - size % 8) % 8);
    return w->err;
}

vg_status vg_ckpt_add(vg_ckpt_writer *w, uint32_t tag, const void *data, size_t size)
{
    if (size > 0 && !data && w->err == VG_OK)
        w->err = VG_FAIL(VG_EINVAL, "checkpoint record with no data");
    if (!writer_begin(w, tag, size)) return w->err;
    writer_bytes(w, data, size);
    return writer_end(w, size);
}

vg_status vg_ckpt_add_doubles(vg_ckpt_writer *w, uint32_t tag, const double *v, size_t n)
{
    if (n > SIZE_MAX / sizeof *v && w->err == VG_OK)
        w->err = VG_FAIL(VG_ENOMEM, "checkpoint record too large");
    return vg_ckpt_add(w, tag, v, n * sizeof *v);
}

vg_status vg_ckpt_add_u64s(vg_ckpt_writer *w, uint32_t tag, const uint64_t *v, size_t n)
{
    if (n > SIZE_MAX / sizeof *v && w->err == VG_OK)
        w->err = VG_FAIL(VG_ENOMEM, "checkpoint record too large");
    return vg_ckpt_add(w, tag, v, n * sizeof *v);
}

vg_status vg_ckpt_add_double(vg_ckpt_writer *w, uint32_t tag, double v)
{
    return vg_ckpt_add(w, tag, &v, sizeof v);
}

vg_status vg_ckpt_add_u64(vg_ckpt_writer *w, uint32_t tag, uint64_t v)
{
    return vg_ckpt_add(w, tag, &v, sizeof v);
}

vg_status vg_ckpt_add_parts(vg_ckpt_writer *w, uint32_t tag, size_t n, const void *const *data,
                            const size_t *size)
{
    size_t total = 0;
    for (size_t i = 0; i < n; ++i) {
        if (size[i] > SIZE_MAX - total) {
            if (w->err == VG_OK) w->err = VG_FAIL(VG_ENOMEM, "checkpoint record too large");
            return w->err;
        }
        if (size[i] > 0 && !data[i] && w->err == VG_OK)
            w->err = VG_FAIL(VG_EINVAL, "checkpoint record with no data");
        total += size[i];
    }
    if (!writer_begin(w, tag, total)) return w->err;
    for (size_t i = 0; i < n; ++i)
        writer_bytes(w, data[i], size[i]);
    return writer_end(w, total);
}

vg_status vg_ckpt_add_str(vg_ckpt_writer *w, uint32_t tag, const char *s)
{
    return vg_ckpt_add(w, tag, s, strlen(s) + 1);
}

vg_status vg_ckpt_add_strings(vg_ckpt_writer *w, uint32_t tag, size_t n, const char *const *s)
{
    size_t size = 0;
    for (size_t i = 0; i < n; ++i)
        size += strlen(s[i]) + 1;
    if (!writer_begin(w, tag, size)) return w->err;
    for (size_t i = 0; i < n; ++i)
        writer_bytes(w, s[i], strlen(s[i]) + 1);
    return writer_end(w, size);
}

static void writer_free(vg_ckpt_writer *w)
{
    free(w->tags);
    free(w);
}

vg_status vg_ckpt_writer_commit(vg_ckpt_writer *w)
{
    vg_status rc = w->err;
    if (rc == VG_OK) {
        unsigned char h[VG_CKPT_HEADER_SIZE] = {0};
        memcpy(h + H_MAGIC, CK_MAGIC, 4);
        put_u32(h, H_ENDIAN, CK_ENDIAN);
        put_u32(h, H_VERSION, VG_CKPT_FORMAT_VERSION);
        put_u32(h, H_HSIZE, VG_CKPT_HEADER_SIZE);
        put_u32(h, H_KIND, w->kind);
        put_u32(h, H_NREC, w->n_records);
        put_u64(h, H_PSIZE, w->payload_size);
        put_u32(h, H_PCRC, w->crc);
        strncpy((char *)h + H_LIBVER, vg_version(), CK_VERSION_LEN - 1);
        strncpy((char *)h + H_GIT, vg_githash(), CK_VERSION_LEN - 1);
        put_u32(h, H_HCRC, crc_update((uint32_t)crc32(0L, Z_NULL, 0), h, H_HCRC));
        if (fseek(w->fp, 0L, SEEK_SET) != 0 || fwrite(h, 1, sizeof h, w->fp) != sizeof h)
            rc = VG_FAIL(VG_EIO, "writing the checkpoint header failed: %s", strerror(errno));
    }
    if (rc != VG_OK) {
        vg_afile_abort(w->af);
        writer_free(w);
        return rc;
    }
    rc = vg_afile_commit(w->af);
    writer_free(w);
    return rc;
}

void vg_ckpt_writer_abort(vg_ckpt_writer *w)
{
    if (!w) return;
    vg_afile_abort(w->af);
    writer_free(w);
}

/* ------------------------------------------------------------------ reader */

typedef struct ck_record {
    uint32_t tag;
    int used;
    size_t offset; /* of the data within buf */
    size_t size;
} ck_record;

struct vg_ckpt_reader {
    unsigned char *buf; /* whole file */
    size_t size;
    uint32_t kind;
    char version[CK_VERSION_LEN + 1];
    char githash[CK_VERSION_LEN + 1];
    ck_record *rec;
    size_t n_rec;
    char *name;
};

void vg_ckpt_reader_free(vg_ckpt_reader *r)
{
    if (!r) return;
    free(r->buf);
    free(r->rec);
    free(r->name);
    free(r);
}

/* Validates r->buf[0..size) and builds the record table. */
static vg_status reader_validate(vg_ckpt_reader *r, uint32_t expected_kind)
{
    const unsigned char *b = r->buf;
    const size_t n = r->size;
    const char *name = r->name;
    if (n < 4) {
        if (n > 0 && memcmp(b, CK_MAGIC, n) == 0)
            return VG_FAIL(VG_EFORMAT, "checkpoint '%s' is truncated (%zu bytes)", name, n);
        if (n == 0) return VG_FAIL(VG_EFORMAT, "checkpoint '%s' is truncated (empty file)", name);
        return VG_FAIL(VG_EFORMAT, "'%s' is not a vibrogas checkpoint (bad magic)", name);
    }
    if (memcmp(b, CK_MAGIC, 4) != 0)
        return VG_FAIL(VG_EFORMAT, "'%s' is not a vibrogas checkpoint (bad magic)", name);
    if (n < 12)
        return VG_FAIL(VG_EFORMAT, "checkpoint '%s' is truncated (%zu bytes, header needs %u)",
                       name, n, VG_CKPT_HEADER_SIZE);
    uint32_t endian = get_u32(b, H_ENDIAN);
    if (endian == CK_ENDIAN_SWAP)
        return VG_FAIL(VG_EFORMAT,
                       "checkpoint '%s' was written on a machine of the other byte order", name);
    if (endian != CK_ENDIAN)
        return VG_FAIL(VG_EFORMAT, "checkpoint '%s' is corrupted (bad endianness marker 0x%08x)",
                       name, (unsigned)endian);
    uint32_t version = get_u32(b, H_VERSION);
    if (version != VG_CKPT_FORMAT_VERSION)
        return VG_FAIL(VG_EFORMAT,
                       "checkpoint '%s': format version %u not supported (this build reads "
                       "version %u)",
                       name, (unsigned)version, VG_CKPT_FORMAT_VERSION);
    if (n < VG_CKPT_HEADER_SIZE)
        return VG_FAIL(VG_EFORMAT, "checkpoint '%s' is truncated (%zu bytes, header needs %u)",
                       name, n, VG_CKPT_HEADER_SIZE);
    uint32_t hcrc = crc_update((uint32_t)crc32(0L, Z_NULL, 0), b, H_HCRC);
    if (hcrc != get_u32(b, H_HCRC))
        return VG_FAIL(VG_EFORMAT, "checkpoint '%s' is corrupted (header checksum mismatch)", name);
    if (get_u32(b, H_HSIZE) != VG_CKPT_HEADER_SIZE)
        return VG_FAIL(VG_EFORMAT, "checkpoint '%s' is corrupted (header size %u)", name,
                       (unsigned)get_u32(b, H_HSIZE));
    uint64_t psize = get_u64(b, H_PSIZE);
    uint64_t have = (uint64_t)(n - VG_CKPT_HEADER_SIZE);
    if (psize > have)
        return VG_FAIL(VG_EFORMAT, "checkpoint '%s' is truncated (%zu bytes, header says %llu)",
                       name, n, (unsigned long long)(psize + VG_CKPT_HEADER_SIZE));
    if (psize < have)
        return VG_FAIL(VG_EFORMAT, "checkpoint '%s' has %llu trailing bytes after the payload",
                       name, (unsigned long long)(have - psize));
    uint32_t pcrc =
        crc_update((uint32_t)crc32(0L, Z_NULL, 0), b + VG_CKPT_HEADER_SIZE, (size_t)psize);
    if (pcrc != get_u32(b, H_PCRC))
        return VG_FAIL(VG_EFORMAT, "checkpoint '%s' is corrupted (checksum mismatch)", name);

    /* Checksums match; the record table can still be inconsistent in a crafted file. */
    r->kind = get_u32(b, H_KIND);
    memcpy(r->version, b + H_LIBVER, CK_VERSION_LEN);
    r->version[CK_VERSION_LEN] = '\0';
    memcpy(r->githash, b + H_GIT, CK_VERSION_LEN);
    r->githash[CK_VERSION_LEN] = '\0';
    uint32_t nrec = get_u32(b, H_NREC);
    if (nrec > CK_MAX_RECORDS || (uint64_t)nrec * CK_RECHEAD > psize)
        return VG_FAIL(VG_EFORMAT, "checkpoint '%s': corrupt record table (%u records)", name,
                       (unsigned)nrec);
    r->rec = calloc(nrec ? nrec : 1, sizeof *r->rec);
    if (!r->rec) return VG_FAIL(VG_ENOMEM, "allocating %u checkpoint records", (unsigned)nrec);
    size_t pos = VG_CKPT_HEADER_SIZE;
    for (uint32_t i = 0; i < nrec; ++i) {
        if (n - pos < CK_RECHEAD)
            return VG_FAIL(VG_EFORMAT, "checkpoint '%s': corrupt record table (record %u)", name,
                           (unsigned)i);
        uint32_t tag = get_u32(b, pos);
        uint64_t size = get_u64(b, pos + 8);
        pos += CK_RECHEAD;
        uint64_t padded = size + (8 - size % 8) % 8;
        if (size > n - pos || padded > n - pos || get_u32(b, pos - CK_RECHEAD + 4) != 0)
            return VG_FAIL(VG_EFORMAT, "checkpoint '%s': corrupt record table (record %u)", name,
                           (unsigned)i);
        for (size_t j = 0; j < r->n_rec; ++j) {
            if (r->rec[j].tag == tag) {
                char tn[5];
                vg_ckpt_tag_name(tag, tn);
                return VG_FAIL(VG_EFORMAT, "checkpoint '%s': record '%s' appears twice", name, tn);
            }
        }
        r->rec[r->n_rec].tag = tag;
        r->rec[r->n_rec].offset = pos;
        r->rec[r->n_rec].size = (size_t)size;
        r->n_rec++;
        pos += (size_t)padded;
    }
    if (pos != n)
        return VG_FAIL(VG_EFORMAT, "checkpoint '%s': corrupt record table (%zu unused bytes)", name,
                       n - pos);
    if (expected_kind != 0 && r->kind != expected_kind) {
        char got[5], want[5];
        vg_ckpt_tag_name(r->kind, got);
        vg_ckpt_tag_name(expected_kind, want);
        return VG_FAIL(VG_EFORMAT, "checkpoint '%s' is a %s checkpoint, expected %s", name, got,
                       want);
    }
    return VG_OK;
}

static vg_status reader_new(const char *name, vg_ckpt_reader **out)
{
    vg_ckpt_reader *r = calloc(1, sizeof *r);
    size_t len = strlen(name);
    if (r) r->name = malloc(len + 1);
    if (!r || !r->name) {
        free(r);
        return VG_FAIL(VG_ENOMEM, "allocating a checkpoint reader");
    }
    memcpy(r->name, name, len + 1);
    *out = r;
    return VG_OK;
}

static vg_status reader_finish(vg_ckpt_reader *r, uint32_t expected_kind, vg_ckpt_reader **out)
{
    vg_status rc = reader_validate(r, expected_kind);
    if (rc != VG_OK) {
        vg_ckpt_reader_free(r);
        return rc;
    }
    *out = r;
    return VG_OK;
}

vg_status vg_ckpt_reader_open_mem(const void *data, size_t size, const char *name,
                                  uint32_t expected_kind, vg_ckpt_reader **out)
{
    *out = NULL;
    vg_ckpt_reader *r = NULL;
    vg_status rc = reader_new(name ? name : "(memory)", &r);
    if (rc != VG_OK) return rc;
    r->buf = malloc(size ? size : 1);
    if (!r->buf) {
        vg_ckpt_reader_free(r);
        return VG_FAIL(VG_ENOMEM, "allocating %zu bytes for a checkpoint", size);
    }
    if (size) memcpy(r->buf, data, size);
    r->size = size;
    return reader_finish(r, expected_kind, out);
}

vg_status vg_ckpt_reader_open(const char *path, uint32_t expected_kind, vg_ckpt_reader **out)
{
    *out = NULL;
    FILE *fp = fopen(path, "rb");
    if (!fp) return VG_FAIL(VG_EIO, "cannot read checkpoint '%s': %s", path, strerror(errno));
    struct stat st;
    if (fstat(fileno(fp), &st) != 0 || !S_ISREG(st.st_mode)) {
        fclose(fp);
        return VG_FAIL(VG_EIO, "checkpoint '%s' is not a regular file", path);
    }
    if ((uintmax_t)st.st_size > (uintmax_t)SIZE_MAX / 2) {
        fclose(fp);
        return VG_FAIL(VG_ENOMEM, "checkpoint '%s' is too large", path);
    }
    vg_ckpt_reader *r = NULL;
    vg_status rc = reader_new(path, &r);
    if (rc != VG_OK) {
        fclose(fp);
        return rc;
    }
    size_t size = (size_t)st.st_size;
    r->buf = malloc(size ? size : 1);
    if (!r->buf) {
        fclose(fp);
        vg_ckpt_reader_free(r);
        return VG_FAIL(VG_ENOMEM, "allocating %zu bytes for checkpoint '%s'", size, path);
    }
    r->size = fread(r->buf, 1, size, fp);
    int bad = ferror(fp);
    fclose(fp);
    if (bad) {
        vg_ckpt_reader_free(r);
        return VG_FAIL(VG_EIO, "reading checkpoint '%s' failed", path);
    }
    return reader_finish(r, expected_kind, out);
}

uint32_t vg_ckpt_reader_kind(const vg_ckpt_reader *r)
{
    return r->kind;
}

const char *vg_ckpt_reader_name(const vg_ckpt_reader *r)
{
    return r->name;
}

const char *vg_ckpt_reader_version(const vg_ckpt_reader *r)
{
    return r->version;
}

const char *vg_ckpt_reader_githash(const vg_ckpt_reader *r)
{
    return r->githash;
}

size_t vg_ckpt_reader_count(const vg_ckpt_reader *r)
{
    return r->n_rec;
}

uint32_t vg_ckpt_reader_tag(const vg_ckpt_reader *r, size_t i)
{
    return i < r->n_rec ? r->rec[i].tag : 0;
}

static ck_record *reader_lookup(const vg_ckpt_reader *r, uint32_t tag)
{
    for (size_t i = 0; i < r->n_rec; ++i)
        if (r->rec[i].tag == tag) return &r->rec[i];
    return NULL;
}

int vg_ckpt_has(const vg_ckpt_reader *r, uint32_t tag)
{
    return reader_lookup(r, tag) != NULL;
}

vg_status vg_ckpt_find(vg_ckpt_reader *r, uint32_t tag, const void **data, size_t *size)
{
    ck_record *rec = reader_lookup(r, tag);
    if (!rec) {
        char tn[5];
        vg_ckpt_tag_name(tag, tn);
        return VG_FAIL(VG_EFORMAT, "checkpoint '%s': record '%s' missing", r->name, tn);
    }
    rec->used = 1;
    *data = r->buf + rec->offset;
    *size = rec->size;
    return VG_OK;
}

static vg_status size_mismatch(const vg_ckpt_reader *r, uint32_t tag, size_t got, size_t want)
{
    char tn[5];
    vg_ckpt_tag_name(tag, tn);
    return VG_FAIL(VG_EFORMAT, "checkpoint '%s': record '%s' has %zu bytes, expected %zu", r->name,
                   tn, got, want);
}

vg_status vg_ckpt_get(vg_ckpt_reader *r, uint32_t tag, void *dst, size_t size)
{
    const void *data;
    size_t have;
    vg_status rc = vg_ckpt_find(r, tag, &data, &have);
    if (rc != VG_OK) return rc;
    if (have != size) return size_mismatch(r, tag, have, size);
    if (size) memcpy(dst, data, size);
    return VG_OK;
}

vg_status vg_ckpt_count(vg_ckpt_reader *r, uint32_t tag, size_t elem_size, size_t *n)
{
    const void *data;
    size_t have;
    vg_status rc = vg_ckpt_find(r, tag, &data, &have);
    if (rc != VG_OK) return rc;
    if (elem_size == 0 || have % elem_size != 0) {
        char tn[5];
        vg_ckpt_tag_name(tag, tn);
        return VG_FAIL(VG_EFORMAT,
                       "checkpoint '%s': record '%s' has %zu bytes, not a multiple of %zu", r->name,
                       tn, have, elem_size);
    }
    *n = have / elem_size;
    return VG_OK;
}

vg_status vg_ckpt_get_doubles(vg_ckpt_reader *r, uint32_t tag, double *v, size_t n)
{
    if (n > SIZE_MAX / sizeof *v) return VG_FAIL(VG_EINVAL, "too many doubles requested");
    return vg_ckpt_get(r, tag, v, n * sizeof *v);
}

vg_status vg_ckpt_get_u64s(vg_ckpt_reader *r, uint32_t tag, uint64_t *v, size_t n)
{
    if (n > SIZE_MAX / sizeof *v) return VG_FAIL(VG_EINVAL, "too many integers requested");
    return vg_ckpt_get(r, tag, v, n * sizeof *v);
}

vg_status vg_ckpt_get_double(vg_ckpt_reader *r, uint32_t tag, double *v)
{
    return vg_ckpt_get(r, tag, v, sizeof *v);
}

vg_status vg_ckpt_get_u64(vg_ckpt_reader *r, uint32_t tag, uint64_t *v)
{
    return vg_ckpt_get(r, tag, v, sizeof *v);
}

vg_status vg_ckpt_get_str(vg_ckpt_reader *r, uint32_t tag, const char **s)
{
    const void *data;
    size_t have;
    vg_status rc = vg_ckpt_find(r, tag, &data, &have);
    if (rc != VG_OK) return rc;
    const char *p = data;
    if (have == 0 || memchr(p, '\0', have) != p + have - 1) {
        char tn[5];
        vg_ckpt_tag_name(tag, tn);
        return VG_FAIL(VG_EFORMAT, "checkpoint '%s': record '%s' is not a string", r->name, tn);
    }
    *s = p;
    return VG_OK;
}

vg_status vg_ckpt_get_strings(vg_ckpt_reader *r, uint32_t tag, size_t *n, char ***out)
{
    *out = NULL;
    *n = 0;
    const void *data;
    size_t have;
    vg_status rc = vg_ckpt_find(r, tag, &data, &have);
    if (rc != VG_OK) return rc;
    const char *p = data;
    if (have > 0 && p[have - 1] != '\0') {
        char tn[5];
        vg_ckpt_tag_name(tag, tn);
        return VG_FAIL(VG_EFORMAT, "checkpoint '%s': record '%s' is not a list of strings", r->name,
                       tn);
    }
    size_t count = 0;
    for (size_t i = 0; i < have; ++i)
        count += p[i] == '\0';
    size_t ptr_bytes = (count + 1) * sizeof(char *);
    char **v = malloc(ptr_bytes + have + 1);
    if (!v) return VG_FAIL(VG_ENOMEM, "allocating %zu strings", count);
    char *text = (char *)v + ptr_bytes;
    if (have) memcpy(text, p, have);
    size_t k = 0;
    for (size_t i = 0; i < have; i += strlen(text + i) + 1)
        v[k++] = text + i;
    v[k] = NULL;
    *n = count;
    *out = v;
    return VG_OK;
}

void vg_ckpt_reader_warn_unused(const vg_ckpt_reader *r)
{
    for (size_t i = 0; i < r->n_rec; ++i) {
        if (!r->rec[i].used) {
            char tn[5];
            vg_ckpt_tag_name(r->rec[i].tag, tn);
            vg_log(VG_LOG_WARN, "checkpoint '%s': record '%s' not used by this version (skipped)",
                   r->name, tn);
        }
    }
}
