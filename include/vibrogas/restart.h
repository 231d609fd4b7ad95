/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file restart.h
 * Exact restarts of the engines through the checkpoint container
 * (checkpoint.h): everything a simulation needs to continue bit for bit.
 *
 * The _save_to/_load_from pairs write or read the engine's records in a
 * checkpoint the caller owns, so a command can add its own records (sampler
 * sums, time series, options) to the same file. Engine records use tags
 * starting with 'D' (DSMC) or 'M' (EDMD); other tags are free for callers.
 * A loaded simulation continues exactly as the saved one would have: the
 * same seed-keyed random streams, particle order, per-cell state and
 * counters. Loading validates sizes and re-checks the engine's invariants;
 * on any failure *out is NULL and VG_EFORMAT names the problem.
 */
#ifndef VIBROGAS_RESTART_H
#define VIBROGAS_RESTART_H

#include "vibrogas/checkpoint.h"
#include "vibrogas/core.h"
#include "vibrogas/dsmc.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Checkpoint kinds (header field) of the two engines. */
#define VG_CKPT_KIND_DSMC VG_CKPT_TAG('D', 'S', 'M', 'C')
#define VG_CKPT_KIND_EDMD VG_CKPT_TAG('E', 'D', 'M', 'D')

/** Adds the complete state of @p sim to @p w (VG_EIO, VG_ENOMEM, VG_EINVAL on a tag clash). */
VG_API vg_status vg_dsmc_save_to(const vg_dsmc *sim, vg_ckpt_writer *w);

/**
 * Rebuilds a simulation from the records vg_dsmc_save_to() wrote. @p n_threads
 * overrides the saved thread count when > 0 (results do not depend on it).
 * VG_EFORMAT for missing or inconsistent records, VG_ENOMEM.
 */
VG_API vg_status vg_dsmc_load_from(vg_ckpt_reader *r, int n_threads, vg_dsmc **out);

/** Writes a checkpoint file holding only @p sim (kind DSMC), atomically. */
VG_API vg_status vg_dsmc_save(const vg_dsmc *sim, const char *path);
/** Reads a checkpoint written by vg_dsmc_save() (or any DSMC checkpoint). */
VG_API vg_status vg_dsmc_load(const char *path, vg_dsmc **out);

#ifdef __cplusplus
}
#endif
#endif
