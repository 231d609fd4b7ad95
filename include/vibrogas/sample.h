/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file sample.h
 * Engine-agnostic sampling: time-averaged fields on an M_x x M_y grid and
 * energy time series (docs/dsmc.md, docs/md.md). Both engines feed snapshots of
 * particle positions and velocities; nothing here knows how they were made.
 *
 * Bins are row-major, index b = iy * mx + ix, bin (ix, iy) covering
 * [ix lx/mx, (ix+1) lx/mx) x [iy ly/my, (iy+1) ly/my).
 */
#ifndef VIBROGAS_SAMPLE_H
#define VIBROGAS_SAMPLE_H

#include <stddef.h>
#include <stdint.h>

#include "vibrogas/checkpoint.h"
#include "vibrogas/core.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct vg_sample_config {
    size_t mx, my; /**< Number of bins along x and y (>= 1). */
    double lx, ly; /**< Box size in engine length units (> 0). */
    double mass;   /**< Particle mass (> 0). Default 1. */
    double margin; /**< Width of the strip along each wall that no particle centre can enter
                        (sigma/2 for MD disks at walls; 0 for DSMC points or periodic boxes).
                        Densities are counts per reachable bin area. Default 0. */
} vg_sample_config;

/** Field accumulator (opaque). */
typedef struct vg_sample vg_sample;

/** Creates an empty accumulator; VG_EINVAL for an empty grid or box, VG_ENOMEM. */
VG_API vg_status vg_sample_new(const vg_sample_config *cfg, vg_sample **out);
/** Frees; NULL is a no-op. */
VG_API void vg_sample_free(vg_sample *s);
/** Zeroes all sums and the snapshot count. */
VG_API void vg_sample_reset(vg_sample *s);
/** The configuration (borrowed, valid for the sampler's lifetime). */
VG_API const vg_sample_config *vg_sample_config_get(const vg_sample *s);

/**
 * Adds one snapshot of @p n particles. Positions on or outside the box edges are
 * clamped into the edge bins (an engine may report x = lx exactly).
 */
VG_API void vg_sample_add(vg_sample *s, size_t n, const double *x, const double *y,
                          const double *vx, const double *vy);

/** Number of snapshots added since the last reset. */
VG_API uint64_t vg_sample_snapshots(const vg_sample *s);

/** Per-bin time-averaged fields, arrays of mx*my values. Any pointer may be NULL. */
typedef struct vg_fields {
    double *n;  /**< n / n_bar with n_bar = N / (lx ly): bin count over the bin's reachable
                     area (the part at least margin from every wall), relative to N / (lx ly).
                     With margin = 0 the mean over bins is 1. */
    double *T;  /**< Temperature (Tx + Ty)/2, m <|v-u|^2>/2 in 2D; NaN in empty bins. */
    double *Tx; /**< m <(vx-ux)^2>. */
    double *Ty; /**< m <(vy-uy)^2>. */
    double *ux; /**< Mean velocity components. */
    double *uy;
} vg_fields;

/** Fills @p f from the sums. VG_ESTATE if no snapshot was added. */
VG_API vg_status vg_sample_fields(const vg_sample *s, const vg_fields *f);

/** Raw particle counts per bin summed over snapshots (mx*my values copied to @p counts). */
VG_API void vg_sample_counts(const vg_sample *s, double *counts);

/**
 * Writes fields.csv with header x,y,n,T,Tx,Ty,ux,uy: bin centres multiplied by
 * @p length_scale (e.g. 1/lambda_bar to report MD lengths in lambda_bar),
 * temperatures multiplied by @p temp_scale, velocities by sqrt(temp_scale).
 * Atomic (temporary file, rename).
 */
VG_API vg_status vg_sample_write_csv(const vg_sample *s, const char *path, double length_scale,
                                     double temp_scale);

/**
 * Raw state for checkpoints: a contiguous array of doubles (sums) of length
 * *len, plus the snapshot count. Writing the same values back with
 * vg_sample_restore reproduces the sampler bit for bit.
 */
VG_API const double *vg_sample_raw(const vg_sample *s, size_t *len);
VG_API vg_status vg_sample_restore(vg_sample *s, const double *raw, size_t len, uint64_t snapshots);

/** Checkpoint record @p tag: grid and box (u64 mx, my; double lx, ly, mass), snapshot count and
 *  raw sums (u64 snapshots, len; double sums[len]). */
VG_API vg_status vg_sample_save_to(const vg_sample *s, vg_ckpt_writer *w, uint32_t tag);
/** Restores a record of vg_sample_save_to into @p s, which must have the same grid and box
 *  (VG_EFORMAT otherwise, naming both). */
VG_API vg_status vg_sample_load_from(vg_sample *s, vg_ckpt_reader *r, uint32_t tag);

/** Energy time series (opaque): rows t, kinetic_energy, wall_power, dissipation, collisions. */
typedef struct vg_series vg_series;
typedef struct vg_series_row {
    double t;              /**< Time. */
    double kinetic_energy; /**< Total kinetic energy of all simulated particles. */
    double wall_power;     /**< Energy per unit time injected by the wall since the previous row. */
    double dissipation;    /**< Energy per unit time lost in collisions since the previous row. */
    uint64_t collisions;   /**< Cumulative number of collisions. */
} vg_series_row;

VG_API vg_status vg_series_new(vg_series **out);
VG_API void vg_series_free(vg_series *s);
VG_API vg_status vg_series_append(vg_series *s, const vg_series_row *row);
VG_API size_t vg_series_length(const vg_series *s);
/** Row @p i (borrowed; valid until the next append). */
VG_API const vg_series_row *vg_series_at(const vg_series *s, size_t i);
/** Drops all rows. */
VG_API void vg_series_clear(vg_series *s);
/** Writes timeseries.csv (t,kinetic_energy,wall_power,dissipation,collisions), atomically. */
VG_API vg_status vg_series_write_csv(const vg_series *s, const char *path);
/** Checkpoint record @p tag: every row (4 doubles and a u64 each). */
VG_API vg_status vg_series_save_to(const vg_series *s, vg_ckpt_writer *w, uint32_t tag);
/** Replaces the rows of @p s by those of a record of vg_series_save_to. */
VG_API vg_status vg_series_load_from(vg_series *s, vg_ckpt_reader *r, uint32_t tag);

#ifdef __cplusplus
}
#endif
#endif
