/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Shared pieces of the checkpoint harnesses: a silent log handler and "sealing" an input. */
#ifndef VIBROGAS_FUZZ_UTIL_H
#define VIBROGAS_FUZZ_UTIL_H

#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <zlib.h>

#include "vibrogas/checkpoint.h"

static inline void fuzz_quiet(vg_log_level level, const char *msg, void *ud)
{
    (void)level;
    (void)msg;
    (void)ud;
}

/*
 * Gives @p b (size >= VG_CKPT_HEADER_SIZE) a valid header for its length and recomputes both
 * checksums, so that mutations reach the record table and what reads the records instead of
 * dying at the checksum.
 */
static inline void fuzz_seal(uint8_t *b, size_t size)
{
    const uint32_t endian = 0x01020304u, version = VG_CKPT_FORMAT_VERSION,
                   hsize = VG_CKPT_HEADER_SIZE;
    const uint64_t psize = size - VG_CKPT_HEADER_SIZE;
    memcpy(b, "VGCK", 4);
    memcpy(b + 4, &endian, 4);
    memcpy(b + 8, &version, 4);
    memcpy(b + 12, &hsize, 4);
    memcpy(b + 24, &psize, 8);
    uint32_t pcrc = (uint32_t)crc32(0L, b + 64, (uInt)psize);
    memcpy(b + 32, &pcrc, 4);
    uint32_t hcrc = (uint32_t)crc32(0L, b, 60);
    memcpy(b + 60, &hcrc, 4);
}

#endif
