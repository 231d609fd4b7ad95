/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file run.h
 * The run driver (docs/architecture.md): one time loop for every particle engine (engine.h).
 *
 * A vg_run owns the schedule of a run and its serialisable state besides the engine: the
 * sampler of the time-averaged fields (sample.h), the energy series (timeseries.csv), the
 * averaging window after the transient, the counters of the schedule and the checkpoint
 * cadence. What a caller adds (block accumulation of a sweep, XYZ frames, progress, writing a
 * checkpoint file, a stop request from a signal) goes through hooks, called at the driver's
 * stop points.
 *
 * Schedule (all times in engine units, from t = 0):
 * - the run ends at t_end;
 * - snapshots at transient + k sample_every (k >= 0), into the sampler and the sample hook;
 *   the averaging window (mean wall power, dissipation, wall force) starts at the first;
 * - series rows at t = 0 and k series_every (k >= 1) and at the end: kinetic energy, wall power
 *   and dissipation averaged since the previous row, cumulative collisions;
 * - frames at k frame_every (k >= 0, frame 0 at the start of a fresh run), to the frame hook;
 * - the invariant check at every series row, every checkpoint and every stop;
 * - a checkpoint at the first stop point at or after each multiple of checkpoint_every, and
 *   when the stop hook asks to stop (then the series gets a row at that time after the
 *   checkpoint, and vg_run_execute returns VG_EINTR).
 * A stepped engine (vg_engine_units().dt > 0) runs on its step lattice: t_end, sample_every,
 * series_every and frame_every are rounded to whole steps (t_end to at least one step, at most
 * 2^32 - 1), the first snapshot is at the first step at or after the transient, and every step
 * is a possible stop point (the stop hook is polled at least every 16 steps). An event-driven
 * engine stops only at the schedule's times, and so does a stepped one with nearest_step (each
 * time reached to the nearest step). Results do not depend on where a run was
 * checkpointed and resumed (tested byte for byte).
 */
#ifndef VIBROGAS_RUN_H
#define VIBROGAS_RUN_H

#include <stddef.h>
#include <stdint.h>

#include "vibrogas/checkpoint.h"
#include "vibrogas/core.h"
#include "vibrogas/engine.h"
#include "vibrogas/io.h"
#include "vibrogas/sample.h"

#ifdef __cplusplus
extern "C" {
#endif

/** A run (opaque). */
typedef struct vg_run vg_run;

/** What the caller adds to a run; every member may be NULL. */
typedef struct vg_run_hooks {
    void *ctx; /**< passed to every hook */
    /** After each snapshot (already added to the run's sampler, if it has one). */
    vg_status (*sample)(void *ctx, vg_run *run, const vg_engine_view *v);
    /** Frame @p k (k = 0 at the start of a fresh run), every frame_every. */
    vg_status (*frame)(void *ctx, vg_run *run, uint64_t k);
    /** A checkpoint is due (or the run stops): write it; vg_run_save_to() adds the records. */
    vg_status (*checkpoint)(void *ctx, vg_run *run);
    /** Polled at every stop point: non-zero stops the run (after a checkpoint). */
    int (*stop)(void *ctx);
    /** At every stop point, e.g. a progress line. */
    void (*progress)(void *ctx, const vg_run *run);
    /** Just before each invariant check (fault injection in the reliability tests). */
    void (*before_check)(void *ctx, vg_run *run);
} vg_run_hooks;

/** The schedule and sampling of a run (engine units). */
typedef struct vg_run_config {
    double t_end;            /**< end of the run (> 0) */
    double transient;        /**< time of the first snapshot, 0 <= transient < t_end */
    double sample_every;     /**< time between snapshots (> 0) */
    double series_every;     /**< time between series rows; 0 = no series */
    double frame_every;      /**< time between frames; 0 = no frames */
    double checkpoint_every; /**< time between checkpoints; 0 = only when stopped */
    size_t mx, my;           /**< sampling bins over the box; 0 = no sampler (hooks only) */
    int nearest_step;        /**< 1: a stepped engine follows the schedule's times to the
                                  nearest step (vg_engine_run_until) instead of running on its
                                  step lattice, as an event-driven engine does; the sweep's
                                  schedules, in lambda_bar/v_b for both engines, run so. */
    uint64_t first_sample;   /**< time-driven schedule: snapshots already taken by an earlier
                                  part of the run, which continues at k = first_sample (for a
                                  caller that keeps its own record of a run, as a sweep case's
                                  checkpoint does). Default 0. */
    vg_run_hooks hooks;
} vg_run_config;

/** The defaults: everything 0 (set t_end and sample_every). */
VG_API vg_run_config vg_run_config_default(void);

/** The schedule as resolved for the engine (a stepped engine's times are whole steps). */
typedef struct vg_run_schedule {
    double t_end, transient, sample_every, series_every, frame_every;
    double dt;             /**< the engine's step, 0 for an event-driven engine */
    uint64_t n_steps;      /**< stepped: steps of the run */
    uint64_t first_sample; /**< stepped: step of the first snapshot */
    uint64_t sample_steps; /**< stepped: steps between snapshots */
    uint64_t series_steps; /**< stepped: steps between series rows (0: none) */
    uint64_t frame_steps;  /**< stepped: steps between frames (0: none) */
} vg_run_schedule;

/** Averages and totals of a run (engine units, all simulated particles). */
typedef struct vg_run_summary {
    double t;                /**< time reached */
    double ke_initial;       /**< kinetic energy at t = 0 */
    double ke_final;         /**< kinetic energy now */
    int window_started;      /**< 1 once the first snapshot was taken */
    double window_start;     /**< time of the first snapshot (0 before it) */
    double mean_wall_power;  /**< energy per unit time from the wall at x = 0 over the window */
    double mean_dissipation; /**< energy per unit time lost in collisions over the window */
    double mean_wall_force;  /**< normal momentum per unit time from the wall over the window */
    uint64_t snapshots;      /**< snapshots taken */
    uint64_t frames;         /**< frames written (frame 0 included) */
    int stopped;             /**< 1 if the stop hook ended the run */
} vg_run_summary;

/**
 * A run of the engine @p e (borrowed; it must outlive the run) with schedule @p cfg. Fresh
 * (@p resume NULL): the series gets its row at t = 0. Resumed: the sampler, series and loop
 * state come from the records of @p resume (a checkpoint written through vg_run_save_to, with
 * @p e loaded from the same file). VG_EINVAL for an invalid schedule or sampling grid (the
 * message names it), VG_EFORMAT for records that do not fit, VG_ENOMEM.
 */
VG_API vg_status vg_run_new(vg_engine *e, const vg_run_config *cfg, vg_ckpt_reader *resume,
                            vg_run **out);
/** Frees the run (not the engine); NULL is a no-op. */
VG_API void vg_run_free(vg_run *r);

/**
 * Runs the schedule to its end. VG_OK at t_end; VG_EINTR when the stop hook ended it (after the
 * checkpoint hook); a hook's error, the engine's (VG_EPHYS, VG_ESTATE), or VG_EPHYS from a
 * failing invariant check ("invariant check failed at t = ...: ... (last checkpoint kept)": no
 * checkpoint is written after it).
 */
VG_API vg_status vg_run_execute(vg_run *r);

/** Ends the run at the current stop point as if it had reached its end (a hook's decision,
 *  e.g. a sweep case that is steady): vg_run_execute returns VG_OK after it. */
VG_API void vg_run_finish(vg_run *r);

/** Adds the engine's records and the run's (sampler 'SAMP', series 'SERS', loop 'LOOP') to
 *  @p w, the records vg_run_new reads back. */
VG_API vg_status vg_run_save_to(const vg_run *r, vg_ckpt_writer *w);

VG_API vg_engine *vg_run_engine(const vg_run *r);
/** The sampler (NULL without one) and the series (NULL without one). */
VG_API const vg_sample *vg_run_sample(const vg_run *r);
VG_API const vg_series *vg_run_series(const vg_run *r);
VG_API vg_run_schedule vg_run_schedule_get(const vg_run *r);
VG_API vg_run_summary vg_run_summary_get(const vg_run *r);

#ifdef __cplusplus
}
#endif
#endif
