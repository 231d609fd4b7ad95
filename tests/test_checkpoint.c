/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Checkpoint container: exact round trip, atomic writes, and every corruption class rejected. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "vg_test.h"
#include "vibrogas/checkpoint.h"
#include "vibrogas/io.h"
#include "vibrogas/rng.h"
#include "vibrogas/sample.h"

#define KIND_A VG_CKPT_TAG('D', 'S', 'M', 'C')
#define KIND_B VG_CKPT_TAG('E', 'D', 'M', 'D')
#define T_TIME VG_CKPT_TAG('T', 'I', 'M', 'E')
#define T_STEP VG_CKPT_TAG('S', 'T', 'E', 'P')
#define T_POS  VG_CKPT_TAG('P', 'O', 'S', ' ')
#define T_CNT  VG_CKPT_TAG('C', 'N', 'T', 'S')
#define T_RNG  VG_CKPT_TAG('R', 'N', 'G', 'S')
#define T_NAME VG_CKPT_TAG('N', 'A', 'M', 'E')
#define T_ARGV VG_CKPT_TAG('A', 'R', 'G', 'V')
#define T_SAMP VG_CKPT_TAG('S', 'A', 'M', 'P')
#define T_SER  VG_CKPT_TAG('S', 'E', 'R', 'S')
#define T_RAW  VG_CKPT_TAG('R', 'A', 'W', '3')

enum { NPOS = 37, NRNG = 5 };

static unsigned char *slurp(const char *path, size_t *n)
{
    return (unsigned char *)vg_test_slurp(path, n);
}

static void spit(const char *path, const void *b, size_t n)
{
    FILE *fp = fopen(path, "wb");
    if (fp) {
        fwrite(b, 1, n, fp);
        fclose(fp);
    }
}

/* Opens @p path expecting VG_EFORMAT with @p needle in the message and the file unchanged. */
static void expect_reject(const char *path, uint32_t kind, const char *needle, const char *what)
{
    size_t n0 = 0, n1 = 0;
    unsigned char *before = slurp(path, &n0);
    vg_ckpt_reader *r = NULL;
    vg_status rc = vg_ckpt_reader_open(path, kind, &r);
    unsigned char *after = slurp(path, &n1);
    vg_test_int(rc, VG_EFORMAT, "%s: rejected with VG_EFORMAT", what);
    vg_test(r == NULL, "%s: no reader returned", what);
    vg_test(strstr(vg_errmsg(), needle) != NULL, "%s: message '%s' names '%s'", what, vg_errmsg(),
            needle);
    vg_test(strchr(vg_errmsg(), '\n') == NULL, "%s: message is one line", what);
    vg_test(before && after && n0 == n1 && memcmp(before, after, n0) == 0,
            "%s: file left as it was", what);
    vg_ckpt_reader_free(r);
    free(before);
    free(after);
}

/* Bitwise CRC-32 (ISO-HDLC, reflected polynomial 0xEDB88320), independent of zlib. */
static uint32_t crc32_ref(const unsigned char *p, size_t n)
{
    uint32_t c = 0xffffffffu;
    for (size_t i = 0; i < n; ++i) {
        c ^= p[i];
        for (int k = 0; k < 8; ++k)
            c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
    }
    return ~c;
}

/* Recomputes both checksums of an image (to build crafted files that pass them). */
static void reseal(unsigned char *b, size_t n)
{
    uint32_t pcrc = crc32_ref(b + 64, n - 64);
    memcpy(b + 32, &pcrc, 4);
    uint32_t hcrc = crc32_ref(b, 60);
    memcpy(b + 60, &hcrc, 4);
}

static int n_warnings;
static void count_log(vg_log_level level, const char *msg, void *ud)
{
    (void)msg;
    (void)ud;
    if (level == VG_LOG_WARN) n_warnings++;
}

int main(void)
{
    gsl_set_error_handler_off();
    const char *dir = vg_test_tmpdir("checkpoint");
    vg_test(dir != NULL, "temporary directory");
    if (!dir) return vg_test_summary("test_checkpoint");
    char path[4096], bad[4096];
    vg_io_join(path, sizeof path, dir, "checkpoint.vgck");
    vg_io_join(bad, sizeof bad, dir, "bad.vgck");

    /* State to save: awkward doubles (negative zero, subnormal, NaN payload, huge). */
    double pos[NPOS];
    for (int i = 0; i < NPOS; ++i)
        pos[i] = sin(2.385 * i) * pow(10.0, (i % 7) - 3);
    pos[0] = -0.0;
    pos[1] = 4.9406564584124654e-324;
    pos[2] = nan("0x5a5a");
    pos[3] = 1.7976931348623157e308;
    uint64_t counts[3] = {0, 1, UINT64_MAX};
    vg_rng rng[NRNG];
    for (int i = 0; i < NRNG; ++i) {
        vg_rng_init(&rng[i], 20251214u, (uint64_t)i);
        for (int k = 0; k < i + 1; ++k)
            (void)vg_rng_u32(&rng[i]); /* leave a partly used block */
    }
    vg_sample_config sc = {.mx = 3, .my = 2, .lx = 2.5, .ly = 1.25, .mass = 1.0};
    vg_sample *samp = NULL, *samp2 = NULL;
    vg_sample_new(&sc, &samp);
    vg_sample_new(&sc, &samp2);
    double px[4] = {0.1, 1.2, 2.4, 2.5}, py[4] = {0.3, 0.9, 1.0, 0.0};
    double pvx[4] = {0.7, -1.1, 0.2, 0.05}, pvy[4] = {-0.4, 0.6, 1.3, -0.9};
    vg_sample_add(samp, 4, px, py, pvx, pvy);
    vg_sample_add(samp, 4, py, px, pvy, pvx);
    vg_series *ser = NULL, *ser2 = NULL;
    vg_series_new(&ser);
    vg_series_new(&ser2);
    for (int i = 0; i < 11; ++i) {
        vg_series_row row = {0.1 * i, 1.0 / (i + 1), 0.5 * i, 0.25 * i, (uint64_t)i * 1000003u};
        vg_series_append(ser, &row);
    }
    const char *argv_in[] = {"dsmc", "--alpha", "0.83", "", "--out", "run dir"};

    /* Round trip. */
    vg_ckpt_writer *w = NULL;
    vg_test_int(vg_ckpt_writer_open(path, KIND_A, &w), VG_OK, "writer opens");
    vg_ckpt_add_double(w, T_TIME, 12.375);
    vg_ckpt_add_u64(w, T_STEP, 123456789012345ull);
    vg_ckpt_add_doubles(w, T_POS, pos, NPOS);
    vg_ckpt_add_u64s(w, T_CNT, counts, 3);
    vg_rng_save_to(rng, NRNG, w, T_RNG);
    vg_ckpt_add_str(w, T_NAME, "sawtooth");
    vg_ckpt_add_strings(w, T_ARGV, 6, argv_in);
    vg_sample_save_to(samp, w, T_SAMP);
    vg_ckpt_add(w, T_RAW, "abc", 3); /* odd size: padding */
    vg_test_int(vg_series_save_to(ser, w, T_SER), VG_OK, "records added");
    vg_test(!vg_io_exists(path), "nothing under the final name before commit");
    vg_test_int(vg_ckpt_writer_commit(w), VG_OK, "commit");
    vg_test(vg_io_exists(path), "file exists after commit");
    {
        size_t nf = 0;
        unsigned char *f = slurp(path, &nf);
        uint32_t pc = 0, hc = 0;
        if (f && nf >= 64) {
            memcpy(&pc, f + 32, 4);
            memcpy(&hc, f + 60, 4);
        }
        /* "123456789" -> 0xCBF43926 is the published CRC-32 check value. */
        vg_test(crc32_ref((const unsigned char *)"123456789", 9) == 0xcbf43926u,
                "reference CRC-32 check value");
        vg_test(f && nf >= 64 && !memcmp(f, "VGCK", 4) && pc == crc32_ref(f + 64, nf - 64) &&
                    hc == crc32_ref(f, 60),
                "header: magic and both CRC-32 values as documented");
        free(f);
    }

    vg_ckpt_reader *r = NULL;
    vg_test_int(vg_ckpt_reader_open(path, KIND_A, &r), VG_OK, "reader opens a valid file");
    if (r) {
        vg_test_int(vg_ckpt_reader_kind(r), KIND_A, "kind");
        vg_test(!strcmp(vg_ckpt_reader_version(r), vg_version()), "library version recorded");
        vg_test_int((long long)vg_ckpt_reader_count(r), 10, "record count");
        double t = 0;
        uint64_t step = 0;
        vg_test_int(vg_ckpt_get_double(r, T_TIME, &t), VG_OK, "time read");
        vg_test(t == 12.375, "time exact");
        vg_ckpt_get_u64(r, T_STEP, &step);
        vg_test(step == 123456789012345ull, "step exact");
        double pos2[NPOS];
        vg_test_int(vg_ckpt_get_doubles(r, T_POS, pos2, NPOS), VG_OK, "doubles read");
        vg_test(memcmp(pos, pos2, sizeof pos) == 0, "doubles bit-identical (-0, subnormal, NaN)");
        uint64_t c2[3];
        vg_ckpt_get_u64s(r, T_CNT, c2, 3);
        vg_test(memcmp(counts, c2, sizeof counts) == 0, "u64 array identical");
        vg_rng rng2[NRNG];
        vg_test_int(vg_rng_load_from(rng2, NRNG, r, T_RNG), VG_OK, "streams read");
        int same = 1;
        for (int i = 0; i < NRNG; ++i)
            for (int k = 0; k < 9; ++k)
                same &= vg_rng_u32(&rng[i]) == vg_rng_u32(&rng2[i]);
        vg_test(same, "restored streams continue with the same numbers");
        const char *name = NULL;
        vg_ckpt_get_str(r, T_NAME, &name);
        vg_test(name && !strcmp(name, "sawtooth"), "string");
        size_t na = 0;
        char **av = NULL;
        vg_test_int(vg_ckpt_get_strings(r, T_ARGV, &na, &av), VG_OK, "strings read");
        int ok = na == 6 && av && av[6] == NULL;
        for (size_t i = 0; ok && i < 6; ++i)
            ok = !strcmp(av[i], argv_in[i]);
        vg_test(ok, "string list identical (empty string kept)");
        free(av);
        vg_test_int(vg_sample_load_from(samp2, r, T_SAMP), VG_OK, "sampler restored");
        size_t l1, l2;
        const double *s1 = vg_sample_raw(samp, &l1), *s2 = vg_sample_raw(samp2, &l2);
        vg_test(l1 == l2 && memcmp(s1, s2, l1 * sizeof *s1) == 0 && vg_sample_snapshots(samp2) == 2,
                "sampler sums and snapshot count identical");
        vg_test_int(vg_series_load_from(ser2, r, T_SER), VG_OK, "series restored");
        ok = vg_series_length(ser2) == 11;
        for (size_t i = 0; ok && i < 11; ++i)
            ok = memcmp(vg_series_at(ser, i), vg_series_at(ser2, i), sizeof(vg_series_row)) == 0;
        vg_test(ok, "series rows identical");
        const void *raw;
        size_t rs;
        vg_ckpt_find(r, T_RAW, &raw, &rs);
        vg_test(rs == 3 && !memcmp(raw, "abc", 3), "raw record of odd size");

        /* Getter errors. */
        vg_test_int(vg_ckpt_get_doubles(r, T_POS, pos2, NPOS - 1), VG_EFORMAT, "size mismatch");
        vg_test(strstr(vg_errmsg(), "has 296 bytes, expected 288") != NULL,
                "size mismatch message: %s", vg_errmsg());
        vg_test_int(vg_ckpt_get_double(r, VG_CKPT_TAG('N', 'O', 'N', 'E'), &t), VG_EFORMAT,
                    "missing record");
        vg_test(strstr(vg_errmsg(), "record 'NONE' missing") != NULL, "missing message: %s",
                vg_errmsg());
        vg_test_int(vg_ckpt_get_str(r, T_RAW, &name), VG_EFORMAT, "unterminated string refused");
        vg_sample_config sc3 = sc;
        sc3.mx = 4;
        vg_sample *samp3 = NULL;
        vg_sample_new(&sc3, &samp3);
        vg_test_int(vg_sample_load_from(samp3, r, T_SAMP), VG_EFORMAT, "sampler grid mismatch");
        vg_test(vg_sample_snapshots(samp3) == 0, "mismatched sampler left unchanged");
        vg_sample_free(samp3);
        vg_test_int(vg_rng_load_from(rng2, NRNG + 1, r, T_RNG), VG_EFORMAT, "stream count");

        n_warnings = 0;
        vg_set_log_handler(count_log, NULL);
        vg_ckpt_reader_warn_unused(r);
        vg_set_log_handler(NULL, NULL);
        vg_test_int(n_warnings, 0, "every record was used: no warning");
        vg_ckpt_reader_free(r);
    }
    vg_ckpt_reader_open(path, 0, &r);
    if (r) {
        n_warnings = 0;
        vg_set_log_handler(count_log, NULL);
        vg_ckpt_reader_warn_unused(r);
        vg_set_log_handler(NULL, NULL);
        vg_test_int(n_warnings, 10, "unused records warned about, one each");
        vg_ckpt_reader_free(r);
    }

    /* Atomicity: an aborted or failed write leaves the previous file intact. */
    size_t n = 0;
    unsigned char *good = slurp(path, &n);
    vg_ckpt_writer_open(path, KIND_A, &w);
    vg_ckpt_add_double(w, T_TIME, 99.0);
    vg_ckpt_writer_abort(w);
    size_t n2 = 0;
    unsigned char *again = slurp(path, &n2);
    vg_test(again && n2 == n && !memcmp(good, again, n), "abort leaves the old checkpoint");
    free(again);
    vg_ckpt_writer_open(path, KIND_A, &w);
    vg_ckpt_add_double(w, T_TIME, 99.0);
    vg_ckpt_add_double(w, T_TIME, 98.0);
    vg_test_int(vg_ckpt_writer_commit(w), VG_EINVAL, "duplicate tag fails the commit");
    vg_test(strstr(vg_errmsg(), "'TIME' written twice") != NULL, "duplicate message");
    again = slurp(path, &n2);
    vg_test(again && n2 == n && !memcmp(good, again, n), "failed commit leaves the old checkpoint");
    free(again);
    char cmd[8192];
    snprintf(cmd, sizeof cmd, "ls -a '%s' | grep -c tmp >/dev/null", dir);
    vg_test(system(cmd) != 0, "no temporary file left behind");
    vg_test_int(vg_ckpt_writer_open("/nonexistent-dir/x.vgck", KIND_A, &w), VG_EIO,
                "unwritable directory");

    /* Wrong kind, missing file. */
    expect_reject(path, KIND_B, "is a DSMC checkpoint, expected EDMD", "wrong kind");
    char missing[4096];
    vg_io_join(missing, sizeof missing, dir, "missing.vgck");
    vg_test_int(vg_ckpt_reader_open(missing, 0, &r), VG_EIO, "missing file is VG_EIO");

    /* Truncation at every length. */
    int all = 1;
    for (size_t k = 0; k < n; ++k) {
        spit(bad, good, k);
        vg_status rc = vg_ckpt_reader_open(bad, KIND_A, &r);
        if (rc != VG_EFORMAT || !strstr(vg_errmsg(), "truncated")) {
            all = 0;
            printf("truncated at %zu: %s\n", k, vg_errmsg());
        }
        vg_ckpt_reader_free(r);
    }
    vg_test(all, "truncation at each of %zu lengths: 'truncated'", n);
    spit(bad, good, n / 2);
    expect_reject(bad, KIND_A, "truncated", "truncated file");

    /* A single flipped bit anywhere. CRC-32 detects every 1-bit error, so each is caught. */
    unsigned char *img = malloc(n);
    all = 1;
    for (size_t k = 0; k < n; ++k) {
        memcpy(img, good, n);
        img[k] ^= (unsigned char)(1u << (k % 8));
        vg_status rc = vg_ckpt_reader_open_mem(img, n, "mem", KIND_A, &r);
        const char *want = k < 4    ? "not a vibrogas checkpoint"
                           : k < 8  ? "endianness"
                           : k < 12 ? "format version"
                           : k < 64 ? "header checksum mismatch"
                                    : "(checksum mismatch)";
        if (rc != VG_EFORMAT || !strstr(vg_errmsg(), want)) {
            all = 0;
            printf("bit flip at %zu: %s\n", k, vg_errmsg());
        }
        vg_ckpt_reader_free(r);
    }
    vg_test(all, "bit flip at each of %zu bytes rejected with the right message", n);
    memcpy(img, good, n);
    img[n - 5] ^= 0x10;
    spit(bad, img, n);
    expect_reject(bad, KIND_A, "checksum mismatch", "flipped payload byte");
    memcpy(img, good, n);
    img[40] = 'X';
    spit(bad, img, n);
    expect_reject(bad, KIND_A, "header checksum mismatch", "flipped header byte");

    /* Wrong version, with and without valid checksums. */
    memcpy(img, good, n);
    uint32_t v3 = 3;
    memcpy(img + 8, &v3, 4);
    spit(bad, img, n);
    expect_reject(bad, KIND_A, "format version 3 not supported", "version 3");
    reseal(img, n);
    spit(bad, img, n);
    expect_reject(bad, KIND_A, "format version 3 not supported", "version 3, resealed");

    /* Other byte order: the marker reads reversed. */
    memcpy(img, good, n);
    uint32_t swapped = 0x04030201u;
    memcpy(img + 4, &swapped, 4);
    spit(bad, img, n);
    expect_reject(bad, KIND_A, "other byte order", "foreign byte order");

    /* Foreign files: text, an ELF binary, empty. */
    const char *text = "[dsmc]\nalpha = 0.9\n";
    spit(bad, text, strlen(text));
    expect_reject(bad, KIND_A, "not a vibrogas checkpoint", "INI text");
    size_t ne = 0;
    unsigned char *elf = slurp("/proc/self/exe", &ne);
    if (elf) {
        spit(bad, elf, ne > 4096 ? 4096 : ne);
        expect_reject(bad, KIND_A, "not a vibrogas checkpoint", "ELF binary");
        free(elf);
    }
    spit(bad, "", 0);
    expect_reject(bad, KIND_A, "truncated (empty file)", "empty file");
    spit(bad, "VG", 2);
    expect_reject(bad, KIND_A, "truncated", "two bytes of magic");

    /* Trailing garbage after a complete payload. */
    unsigned char *longer = malloc(n + 8);
    memcpy(longer, good, n);
    memset(longer + n, 0xab, 8);
    spit(bad, longer, n + 8);
    expect_reject(bad, KIND_A, "8 trailing bytes", "trailing bytes");
    free(longer);

    /* Crafted: checksums valid, record table inconsistent. */
    memcpy(img, good, n);
    uint64_t huge = (uint64_t)1 << 60;
    memcpy(img + 64 + 8, &huge, 8); /* size of the first record */
    reseal(img, n);
    spit(bad, img, n);
    expect_reject(bad, KIND_A, "corrupt record table", "record size beyond the file");
    memcpy(img, good, n);
    uint32_t nrec = 11;
    memcpy(img + 20, &nrec, 4);
    reseal(img, n);
    spit(bad, img, n);
    expect_reject(bad, KIND_A, "corrupt record table", "record count too large");
    memcpy(img, good, n);
    nrec = 9;
    memcpy(img + 20, &nrec, 4);
    reseal(img, n);
    spit(bad, img, n);
    expect_reject(bad, KIND_A, "corrupt record table", "record count too small");
    memcpy(img, good, n);
    memcpy(img + 64 + 24 + 0, img + 64, 4); /* second record (at 64+16+8) gets the first tag */
    reseal(img, n);
    spit(bad, img, n);
    expect_reject(bad, KIND_A, "appears twice", "duplicate tag");

    free(img);
    free(good);
    vg_sample_free(samp);
    vg_sample_free(samp2);
    vg_series_free(ser);
    vg_series_free(ser2);
    return vg_test_summary("test_checkpoint");
}
