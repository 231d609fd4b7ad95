/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file edmd.h
 * Event-driven molecular dynamics of smooth inelastic hard disks in a box
 * (docs/md.md).
 *
 * Code units: sigma = 1 (disk diameter), m = 1. The velocity unit is fixed
 * by the caller through the wall (v_b = 1 for the sawtooth wall, T_w = 1 for
 * the thermal wall) or the initial temperature (periodic box). Time is in
 * sigma / (velocity unit). L_x and L_y are wall-to-wall distances; a disk
 * centre is confined to [1/2, L_x - 1/2] x [1/2, L_y - 1/2] (the wall
 * contact is at sigma/2 from the wall). In a periodic box the centre lives in
 * [0, L_x) x [0, L_y).
 *
 * Dynamics: exact free flight between events, pair collisions with constant
 * normal restitution alpha (or 1 under the TC model), specular walls at
 * x = L_x, y = 0, y = L_y, and the driving wall at x = 0 (vg_wall_drive).
 * Events: pair collisions, wall contacts, cell crossings, kept in a two-level
 * calendar (heap + time buckets) with one entry per particle and counter
 * invalidation; amortised O(1) per event, memory O(N) (about 140 bytes per
 * particle).
 *
 * Thread safety: a vg_edmd may be used by one thread at a time; different
 * simulations are independent.
 */
#ifndef VIBROGAS_EDMD_H
#define VIBROGAS_EDMD_H

#include <stddef.h>
#include <stdint.h>

#include "vibrogas/checkpoint.h"
#include "vibrogas/core.h"
#include "vibrogas/walls.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Simulation handle (opaque). */
typedef struct vg_edmd vg_edmd;

/** Initial state of a run. */
typedef enum vg_edmd_init {
    VG_EDMD_INIT_LATTICE = 0, /**< Square lattice, random occupation and jitter, Gaussian
                                   velocities at t_init (default). */
    VG_EDMD_INIT_REFSTATE = 1 /**< The NS reference state (Eqs. 2.14, 2.19, 2.20; homogeneous in
                                   y): the fraction of disks left of x is xi_x/xi_x* (Eq. 2.18),
                                   centres mapped onto [sigma/2, L_x - sigma/2], y uniform,
                                   placed at random without overlap; Gaussian velocities at
                                   T_R(x). Needs a sawtooth or thermal wall and alpha < 1; t_init
                                   is not used. */
} vg_edmd_init;

/** Configuration. Lengths in sigma, times in sigma / (velocity unit). */
typedef struct vg_edmd_config {
    size_t n_particles; /**< Number of disks N; 0 = derive from nu. Default 0. */
    double nu;          /**< Area fraction N pi / (4 L_x L_y), used when n_particles = 0
                             (N = round(4 nu L_x L_y / pi)). Default 0.01. */
    double lx, ly; /**< Wall-to-wall box lengths (> 1; >= 3 when periodic). Default 100 x 640. */
    double alpha;  /**< Normal restitution, 0 < alpha <= 1. Default 0.925. */
    vg_wall_config wall; /**< Wall at x = 0 (sawtooth, thermal) or a fully periodic box. Default
                            sawtooth, v_b = 1. */
    double t_init;       /**< Initial temperature (Gaussian velocities, m v^2 units). Default 1. */
    vg_edmd_init init;   /**< Initial state. Default VG_EDMD_INIT_LATTICE. Not part of a
                              checkpoint (only the initial state depends on it). */
    double tc;           /**< TC model contact time: a collision within tc of either partner's
                              previous collision is elastic. 0 = off (default). */
    double cell_size;    /**< Minimum cell side (>= 1); 0 = automatic (1/sqrt(n_bar): one disk per
                            cell). */
    double collapse_dt;  /**< Inelastic-collapse watch: a particle whose successive collisions are
                              closer than this in time ... Default 1e-9. */
    unsigned collapse_count; /**< ... collapse_count times in a row stops the run with VG_EPHYS.
                                Default 1000. */
    uint64_t sync_events; /**< Every this many events all particles are brought to the current time
                               and the clock is rebased (bounds round-off).
                               0 = automatic, max(2^20, 20 N) (default). */
    int reorder;   /**< Renumber the disks in cell order at each sync (cache locality at large N):
                        1 yes, 0 no, -1 = automatic (N >= 32768). Default -1. State arrays
                        (vg_edmd_state) follow the current numbering. */
    int debug;     /**< 1 = check contact distance at every collision and for overlaps at every
                        sync (slow). Default 0. */
    uint64_t seed; /**< Random seed; 0 = draw one (see vg_edmd_seed). Default 0. */
} vg_edmd_config;

/** Defaults (see the field comments). */
VG_API vg_edmd_config vg_edmd_config_default(void);

/**
 * Creates a simulation: validates @p cfg (copied), places the disks without
 * overlap (square lattice with random occupation and jitter), draws Gaussian
 * velocities at t_init (zero total momentum in a periodic box) and predicts
 * all events. VG_EINVAL on an invalid config (message says which field),
 * VG_ENOMEM. On failure *out = NULL.
 */
VG_API vg_status vg_edmd_new(const vg_edmd_config *cfg, vg_edmd **out);

/** Frees; NULL is a no-op. */
VG_API void vg_edmd_free(vg_edmd *sim);

/**
 * Processes one event (a collision, wall contact, cell crossing or the
 * re-prediction of an invalidated event). VG_EPHYS on inelastic collapse or
 * (debug) an overlap; the simulation is then unusable.
 */
VG_API vg_status vg_edmd_step(vg_edmd *sim);

/**
 * Processes every event up to time @p t and sets the clock to t (particles
 * are not moved: state queries extrapolate). Does not change the dynamics:
 * any sequence of run_until calls gives the same trajectory.
 */
VG_API vg_status vg_edmd_run_until(vg_edmd *sim, double t);

/** Current time. */
VG_API double vg_edmd_time(const vg_edmd *sim);
/** Number of disks. */
VG_API size_t vg_edmd_n_particles(const vg_edmd *sim);
/** The resolved configuration (n_particles and seed filled in; borrowed). */
VG_API const vg_edmd_config *vg_edmd_config_get(const vg_edmd *sim);
/** Seed used. */
VG_API uint64_t vg_edmd_seed(const vg_edmd *sim);

/**
 * Copies positions and velocities at the current time into the caller's arrays
 * (each of length >= N; any pointer may be NULL).
 */
VG_API void vg_edmd_state(const vg_edmd *sim, double *x, double *y, double *vx, double *vy);

/** Total kinetic energy sum (m/2)|v|^2 (exact, no time extrapolation needed). */
VG_API double vg_edmd_kinetic_energy(const vg_edmd *sim);

/** Counters and sums since creation. */
typedef struct vg_edmd_stats {
    uint64_t events;        /**< Every processed calendar entry. */
    uint64_t collisions;    /**< Pair collisions. */
    uint64_t tc_collisions; /**< Pair collisions made elastic by the TC model. */
    uint64_t wall_hits;     /**< Contacts with the specular walls. */
    uint64_t crossings;     /**< Cell crossings. */
    uint64_t stale;         /**< Invalidated collision predictions redone. */
    double dissipated;      /**< Energy lost in pair collisions, sum of (m/4)(1-alpha^2)(g.n)^2. */
    double virial; /**< Sum over pair collisions of r_ij . Delta p_i (= sigma m (1+alpha)/2 |g.n|);
                        p A = E_kin + virial / (2 t) in 2D (elastic, periodic). */
    vg_wall_ledger drive; /**< What the driving wall at x = 0 delivered. */
    double
        impulse_xl; /**< Normal momentum given to the wall at x = L_x (its pressure times L_y t). */
} vg_edmd_stats;

/** The counters. */
VG_API vg_edmd_stats vg_edmd_stats_get(const vg_edmd *sim);

/**
 * Checks every pair of neighbouring disks at the current time; VG_EPHYS if any
 * centre distance is below sigma (1 - @p tol). *min_dist (may be NULL) gets the
 * smallest centre distance found (INFINITY if no pair is within a cell).
 */
VG_API vg_status vg_edmd_check_overlaps(const vg_edmd *sim, double tol, double *min_dist);

/**
 * Sets all velocities (arrays of length N, code units) at the current time and
 * re-predicts all events. For tests and prepared initial states.
 */
VG_API vg_status vg_edmd_set_velocities(vg_edmd *sim, const double *vx, const double *vy);

/**
 * Replaces the whole state at the current time (arrays of length N): positions
 * inside the allowed range, finite velocities, then re-predicts all events.
 * VG_EINVAL (state unchanged) for out-of-range or non-finite values; VG_EPHYS
 * if two disks overlap (the simulation is then unusable).
 */
VG_API vg_status vg_edmd_set_state(vg_edmd *sim, const double *x, const double *y, const double *vx,
                                   const double *vy);

/**
 * Replaces the state with given particles (@p n of them: positions in a box @p lx x @p ly of
 * any length unit whose centres stay @p margin from its walls, velocities in the velocity
 * unit), e.g. the final state of another run: all of them in order when n equals this run's N,
 * else the first N of a shuffle seeded by this run's seed; positions mapped linearly onto this
 * box's reachable range, velocities kept. VG_EINVAL (state unchanged) if n < N or a box is
 * empty; as vg_edmd_set_state otherwise (VG_EPHYS if the mapped disks overlap).
 */
VG_API vg_status vg_edmd_set_from(vg_edmd *sim, size_t n, const double *x, const double *y,
                                  const double *vx, const double *vy, double lx, double ly,
                                  double margin);

/**
 * Invariant check: finite states, every centre inside the box, consistent cell
 * lists and partner indices. VG_EPHYS names the first violation.
 */
VG_API vg_status vg_edmd_check(const vg_edmd *sim);

/**
 * Fault injection, for tests of what happens when an invariant breaks during a
 * run: makes the velocity of disk @p i non-finite, a state no valid run
 * reaches and that vg_edmd_check reports (VG_EPHYS). The simulation must not
 * be advanced afterwards. VG_EINVAL if i >= N.
 */
VG_API vg_status vg_edmd_inject_fault(vg_edmd *sim, size_t i);

/** Checkpoint kind of a file holding an EDMD simulation. */
#define VG_CKPT_KIND_EDMD VG_CKPT_TAG('E', 'D', 'M', 'D')

/**
 * Exact restarts (checkpoint.h container, kind VG_CKPT_KIND_EDMD, tags 'M...').
 * vg_edmd_save_to adds the complete state (configuration, clocks, counters,
 * particle and event records, cell lists, calendar, thermal-wall stream) to a
 * writer the caller owns; vg_edmd_load_from rebuilds a simulation that
 * continues bit for bit as the saved one would have (tested). VG_EFORMAT for
 * missing, inconsistent or foreign-build records (*out = NULL); VG_ESTATE when
 * saving a simulation stopped by an error.
 */
VG_API vg_status vg_edmd_save_to(const vg_edmd *sim, vg_ckpt_writer *w);
VG_API vg_status vg_edmd_load_from(vg_ckpt_reader *r, vg_edmd **out);
/** A checkpoint file holding only @p sim, written atomically. */
VG_API vg_status vg_edmd_save(const vg_edmd *sim, const char *path);
/** Reads a file written by vg_edmd_save (or any EDMD checkpoint holding the engine records). */
VG_API vg_status vg_edmd_load(const char *path, vg_edmd **out);

/** Bytes of heap memory held by the simulation. */
VG_API size_t vg_edmd_memory(const vg_edmd *sim);

#ifdef __cplusplus
}
#endif
#endif
