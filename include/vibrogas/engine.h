/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file engine.h
 * One interface to the particle engines (docs/architecture.md).
 *
 * A vg_engine is a simulation of one of the engines (DSMC, dsmc.h; event-driven MD, edmd.h)
 * behind a constant table of operations, vg_engine_type, in the manner of GSL's solver types:
 * create from the engine's own configuration, run until a time, a view of the particles,
 * cumulative statistics, the invariant check, checkpoint records, and the engine's units. The
 * run driver (run.h) and the sweep see only this interface; a new engine is a new table
 * (vg_engine_type with its functions) and nothing else.
 *
 * Times and lengths are the engine's own code units (DSMC: lambda_bar and lambda_bar over the
 * velocity unit; MD: sigma and sigma over the velocity unit); vg_engine_units() says how they
 * relate to lambda_bar.
 */
#ifndef VIBROGAS_ENGINE_H
#define VIBROGAS_ENGINE_H

#include <stddef.h>
#include <stdint.h>

#include "vibrogas/checkpoint.h"
#include "vibrogas/core.h"
#include "vibrogas/walls.h"

#ifdef __cplusplus
extern "C" {
#endif

/** A simulation behind the common interface (opaque). */
typedef struct vg_engine vg_engine;

/** Positions and velocities of all particles at the current time, borrowed: valid until the
 *  next call that advances or changes the engine. */
typedef struct vg_engine_view {
    size_t n;
    const double *x, *y, *vx, *vy;
} vg_engine_view;

/** Cumulative statistics since t = 0 (engine units, all simulated particles). */
typedef struct vg_engine_stats {
    double kinetic_energy; /**< sum (m/2)|v|^2 now */
    double dissipated;     /**< energy lost in pair collisions */
    uint64_t collisions;   /**< pair collisions */
    vg_wall_ledger wall;   /**< what the wall at x = 0 delivered */
} vg_engine_stats;

/** The engine's units and geometry. */
typedef struct vg_engine_units {
    double lx, ly;      /**< box (engine lengths) */
    double lambda_bar;  /**< mean free path at the mean density, engine lengths (1 for DSMC,
                             L_x L_y / (2 sqrt 2 N) for MD, Eq. (3.4) with sigma = 1) */
    double time_scale;  /**< engine time per lambda_bar / (velocity unit): lambda_bar, since both
                             engines measure velocities in the same unit */
    double dt;          /**< time step of a stepped engine (DSMC); 0 for an event-driven one */
    double margin;      /**< closest approach of a particle centre to a wall: 0 (points, or a
                             periodic box), sigma/2 for disks; the sampler's margin */
    vg_wall_kind wall;  /**< wall at x = 0 */
    const char *length; /**< name of the engine length: "lambda_bar" or "sigma" */
} vg_engine_units;

/**
 * The operations of one engine. Every function gets the engine's own handle (vg_dsmc *,
 * vg_edmd *). A table is constant and shared; vg_engine_dsmc and vg_engine_md are the two
 * the library has.
 */
typedef struct vg_engine_type {
    const char *name;   /**< "dsmc", "md" */
    uint32_t ckpt_kind; /**< checkpoint kind of a file holding this engine (VG_CKPT_KIND_DSMC,
                           VG_CKPT_KIND_EDMD) */
    /** Builds a simulation from the engine's configuration (vg_dsmc_config, vg_edmd_config). */
    vg_status (*create)(const void *config, void **sim);
    void (*destroy)(void *sim);
    /** Advances to time t (a stepped engine: the step nearest t, within dt/2). */
    vg_status (*run_until)(void *sim, double t);
    double (*time)(const void *sim);
    size_t (*n_particles)(const void *sim);
    /** Fills @p v, borrowing the engine's arrays, or copying into @p buf (4 n doubles) when
     *  copies_view is set. */
    void (*view)(const void *sim, double *buf, vg_engine_view *v);
    int copies_view;
    vg_engine_stats (*stats)(const void *sim);
    vg_status (*check)(const void *sim);
    vg_status (*inject_fault)(void *sim, size_t i);
    vg_status (*save_to)(const void *sim, vg_ckpt_writer *w);
    /** Rebuilds a simulation from checkpoint records; @p n_threads > 0 overrides the saved
     *  thread count of a threaded engine (results never depend on it). */
    vg_status (*load_from)(vg_ckpt_reader *r, int n_threads, void **sim);
    vg_engine_units (*units)(const void *sim);
} vg_engine_type;

/** DSMC (dsmc.h): create takes a const vg_dsmc_config *. */
VG_API extern const vg_engine_type vg_engine_dsmc;
/** Event-driven MD (edmd.h): create takes a const vg_edmd_config *. */
VG_API extern const vg_engine_type vg_engine_md;

/** Creates a simulation of @p type from its configuration. VG_EINVAL, VG_ENOMEM; *out = NULL
 *  on failure. */
VG_API vg_status vg_engine_new(const vg_engine_type *type, const void *config, vg_engine **out);
/** Takes ownership of an existing simulation @p sim of @p type (freed with the engine, also
 *  when this fails). */
VG_API vg_status vg_engine_adopt(const vg_engine_type *type, void *sim, vg_engine **out);
/** Rebuilds an engine of @p type from checkpoint records (VG_EFORMAT etc. as the engine's). */
VG_API vg_status vg_engine_load(const vg_engine_type *type, vg_ckpt_reader *r, int n_threads,
                                vg_engine **out);
/** The simulation in the checkpoint file @p path, of whichever engine wrote it (a DSMC or EDMD
 *  checkpoint, e.g. a run's final.vgck). VG_EFORMAT if it holds neither. */
VG_API vg_status vg_engine_load_file(const char *path, vg_engine **out);
/** Frees the engine and its simulation; NULL is a no-op. */
VG_API void vg_engine_free(vg_engine *e);

/** The operations table. */
VG_API const vg_engine_type *vg_engine_type_of(const vg_engine *e);
/** The engine's own handle (vg_dsmc *, vg_edmd *), for engine-specific queries; owned by @p e. */
VG_API void *vg_engine_sim(const vg_engine *e);

VG_API vg_status vg_engine_run_until(vg_engine *e, double t);
VG_API double vg_engine_time(const vg_engine *e);
VG_API size_t vg_engine_n_particles(const vg_engine *e);
/** The particles now (see vg_engine_view for the lifetime). */
VG_API vg_engine_view vg_engine_view_get(vg_engine *e);
VG_API vg_engine_stats vg_engine_stats_get(const vg_engine *e);
VG_API vg_engine_units vg_engine_units_get(const vg_engine *e);
/** The engine's invariant check (vg_dsmc_check, vg_edmd_check). */
VG_API vg_status vg_engine_check(const vg_engine *e);
/** Fault injection for tests: breaks particle @p i so that the next check fails. */
VG_API vg_status vg_engine_inject_fault(vg_engine *e, size_t i);
/** Adds the engine's checkpoint records to @p w. */
VG_API vg_status vg_engine_save_to(const vg_engine *e, vg_ckpt_writer *w);

#ifdef __cplusplus
}
#endif
#endif
