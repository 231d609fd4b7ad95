/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file dsmc.h
 * Direct simulation Monte Carlo of the inelastic Boltzmann equation for smooth
 * hard disks with constant restitution alpha in an L_x x L_y box
 * (docs/dsmc.md).
 *
 * One step of length dt: collisions in every cell (Bird's no-time-counter
 * selection with the hard-disk kernel, inelastic rule), free streaming with the
 * wall rules, then a stable counting sort that keeps the particle arrays in
 * cell order. Units (DSMC code units): lambda_bar = 1, m = 1, velocities in
 * units of v_b (sawtooth wall), sqrt(T_w/m) (thermal wall) or the initial
 * sqrt(T/m) (periodic box, initial T = 1); time in lambda_bar over that unit.
 *
 * Random numbers are Philox streams keyed by (seed, cell or particle, step),
 * and every floating-point reduction is summed over fixed blocks of cells in a
 * fixed order, so a run gives the same bytes for any number of threads.
 */
#ifndef VIBROGAS_DSMC_H
#define VIBROGAS_DSMC_H

#include <stddef.h>
#include <stdint.h>

#include "vibrogas/checkpoint.h"
#include "vibrogas/core.h"
#include "vibrogas/walls.h"

#ifdef __cplusplus
extern "C" {
#endif

/** A DSMC simulation (opaque). */
typedef struct vg_dsmc vg_dsmc;

/** Initial state of a run. */
typedef enum vg_dsmc_init {
    VG_DSMC_INIT_UNIFORM = 0,  /**< Uniform positions, Gaussian velocities at t_init (default). */
    VG_DSMC_INIT_REFSTATE = 1, /**< The NS reference state (Eqs. 2.14, 2.19, 2.20; homogeneous
                                   in y): x drawn from n_R(x) (xi_x / xi_x* is the fraction of
                                   the particles left of x), Gaussian velocities at T_R(x). Needs
                                   a sawtooth or thermal wall and alpha < 1. */
    VG_DSMC_INIT_FIELDS = 2,   /**< A given density and temperature field on an init_mx x
                                    init_my grid of bins covering the box (row-major, b = iy*mx +
                                    ix, as fields.csv): each particle picks a bin with probability
                                    proportional to n_b, a uniform position inside it and Gaussian
                                    velocities at T_b. The grid is in fractions of the box, so a
                                    field of another aspect ratio is stretched to this one (the
                                    hysteresis runs start a case from the state of another Delta,
                                    or from a hydrostatic state, docs/hydro.md). */
    VG_DSMC_INIT_PARTICLES = 3 /**< Given particles (init_np of them, in a box init_lx x init_ly of
                                    any length unit, e.g. the final state of another DSMC or MD
                                    run): particle i takes the state of particle j = i when the
                                    counts are equal, else of j = floor(init_np u_i) with u_i
                                    uniform from its own random stream; its position scaled by
                                    (L_x / init_lx, L_y / init_ly), its velocity unchanged (and
                                    the mean velocity is not subtracted). */
} vg_dsmc_init;

/** Parameters of a run. Lengths in lambda_bar, velocities in the unit above. */
typedef struct vg_dsmc_config {
    double alpha;            /**< Normal restitution, 0 < alpha <= 1. Default: 0.95. */
    double lx, ly;           /**< Box size in lambda_bar (> 0). Default: 10 x 5. */
    vg_wall_config wall;     /**< Wall at x = 0 (sawtooth, thermal) or VG_WALL_PERIODIC for a
                                  fully periodic box. Default: sawtooth, v_b = 1. The velocity
                                  unit is v_b or sqrt(T_w), so v_b = 1 or t_wall = 1 is the
                                  natural choice; other values are accepted. */
    size_t n_particles;      /**< Simulated particles (>= 2). 0 = ppc x number of cells.
                                  Default: 0. */
    double ppc;              /**< Mean particles per cell used when n_particles = 0. Default: 20. */
    double cell_frac;        /**< Cell side as a fraction of the smallest mean free path expected in
                                  the box (reference-state lambda at x = L_x; lambda_bar for the
                                  periodic box). Cells are square up to rounding: n_cx =
                                  ceil(L_x / (cell_frac lambda_min)). Default: 1/3 (Bird). */
    double dt_frac;          /**< Time step as a fraction of the smallest mean free time expected
                                  (reference state at x = L_x; the initial state for the periodic
                                  box). Default: 0.2. */
    int subcells;            /**< 1: collision partners from transient sub-cells where a cell is
                                  wider than half the local mean free path (docs/dsmc.md,
                                  "Resolution that follows the state"): a cell holding N_c of
                                  its mean N/n_cells particles, whose local mean free path is
                                  lambda_c = lambda_bar (N/n_cells) / N_c, is divided into k x k
                                  sub-cells, k = ceil(2 max(dx, dy) / lambda_c), at most
                                  floor(sqrt(N_c / 2)) (two particles per sub-cell on average)
                                  and 64, and each sub-cell with two or more particles runs NTC
                                  with its own area, particle count and relative-speed bound.
                                  A cell with k = 1 collides as with 0. 0: whole cells.
                                  Default: 0. */
    int dt_follow;           /**< 1: sub-steps where the state needs them (docs/dsmc.md,
                                  "Resolution that follows the state"): each cell has a level
                                  j_c, re-chosen every 16 steps from its collisions of the 16
                                  before so that its collisions per particle and sub-step stay
                                  <= 2.5 dt_frac (0.5 at the default, the accurate range; the
                                  largest level wanted in the 3 x 3 cells around it; j_c <= 10),
                                  and its particles collide and move in 2^j_c sub-steps of
                                  dt / 2^j_c, sorted among the sub-stepping cells after each;
                                  the other cells take plain steps. With Enskog collisions the
                                  whole box takes 2^j sub-steps instead, j the largest level
                                  wanted (j <= 20). The time stays a multiple of dt; near the
                                  reference state every j_c = 0 (plain steps, bit for bit).
                                  0: plain steps everywhere. Default: 1 (84 bytes per
                                  particle of scratch). */
    double enskog_nu;        /**< > 0: the Enskog equation instead of Boltzmann's (docs/dsmc.md,
                                  "Excluded volume"): disks of diameter sigma given by the area
                                  fraction nu of the mean density (sigma = 8 sqrt 2 nu / pi
                                  lambda_bar), collision partners at contact distance sigma
                                  in a random direction, the rate scaled by the hard-disk pair
                                  correlation at contact chi (vg_dsmc_chi) of the density at the
                                  contact point's midpoint (Montanero and Santos' Enskog
                                  simulation Monte Carlo). Cells and dt are sized from the
                                  Enskog mean free path lambda/chi of the densest expected
                                  point. Runs on one thread; not with subcells. In [0, 0.6].
                                  0: the Boltzmann equation. Default: 0. */
    double t_init;           /**< Initial temperature (Gaussian velocities, uniform positions).
                                  0 = automatic: 1 for the periodic box, p_R/n_bar of the NS reference
                                  state otherwise (its density-weighted mean temperature). Default 0. */
    vg_dsmc_init init;       /**< Initial state. Default: VG_DSMC_INIT_UNIFORM. Only the initial
                                  state depends on it (it is not part of a checkpoint). */
    const double *init_n;    /**< VG_DSMC_INIT_FIELDS: density per bin (any positive scale,
                                  >= 0, finite, not all 0); read by vg_dsmc_new only (the
                                  simulation keeps no pointer). Default NULL. */
    const double *init_T;    /**< VG_DSMC_INIT_FIELDS: temperature per bin in the velocity unit
                                  squared (> 0 where init_n > 0). Default NULL. */
    size_t init_mx, init_my; /**< VG_DSMC_INIT_FIELDS: the bins (>= 1 each). Default 0. */
    size_t init_np;          /**< VG_DSMC_INIT_PARTICLES: the given particles (>= 1). Default 0. */
    const double *init_x, *init_y;   /**< VG_DSMC_INIT_PARTICLES: positions in
                                          [0, init_lx] x [0, init_ly]; read by vg_dsmc_new only.
                                          Default NULL. */
    const double *init_vx, *init_vy; /**< VG_DSMC_INIT_PARTICLES: velocities (finite), in the
                                          velocity unit. Default NULL. */
    double init_lx, init_ly;         /**< VG_DSMC_INIT_PARTICLES: their box (> 0). Default 0. */
    uint64_t seed; /**< Philox key. 0 = draw one from the OS (vg_dsmc_info_get().seed).
                        Default: 0. */
    int n_threads; /**< OpenMP threads, 0 = automatic: the OpenMP default (and thread
                        limit), at most one thread per 5000 particles, one inside a
                        parallel region whose nested regions get one thread. Never more
                        than one per 16 cells (each thread's range keeps a block of cells).
                        Results do not depend on it. Default: 0. */
} vg_dsmc_config;

/** The defaults documented above. */
VG_API vg_dsmc_config vg_dsmc_config_default(void);

/** Resolved parameters of a simulation (all in DSMC code units). */
typedef struct vg_dsmc_info {
    size_t n_particles;      /**< Simulated particles. */
    size_t n_cx, n_cy;       /**< Collision cells along x and y. */
    double cell_dx, cell_dy; /**< Cell sides. */
    double dt;               /**< Time step. */
    double lambda_min;       /**< Smallest expected mean free path used to size the cells. */
    double t_min;            /**< Temperature expected where lambda is smallest (x = L_x). */
    double tau_min;  /**< Smallest expected mean free time lambda_min / sqrt(pi T_min / 2). */
    double t_init;   /**< Initial temperature used. */
    double fn_sigma; /**< Effective F_N sigma = L_x L_y / (N 2 sqrt 2) (docs/dsmc.md). */
    double xi_star;  /**< xi_x* = sqrt(a(alpha)) L_x (0 for the periodic box). */
    double sigma;    /**< Disk diameter in lambda_bar with enskog_nu > 0 (else 0). */
    double chi_max;  /**< chi at the densest expected point with enskog_nu > 0 (else 1). */
    uint64_t seed;   /**< Seed actually used. */
    int n_threads;   /**< Threads used. */
} vg_dsmc_info;

/**
 * Validates @p cfg (copied) and builds a simulation at t = 0: uniform positions,
 * Gaussian velocities at t_init with the mean velocity subtracted (zero total
 * momentum), particles sorted by cell. Warns through vg_log when the cell
 * size exceeds lambda_min/2, dt exceeds 0.5 tau_min or there are fewer than 5
 * particles per cell (outside the accurate range, docs/dsmc.md).
 * Returns VG_EINVAL for an invalid config, VG_ENOMEM; on failure *out = NULL.
 */
VG_API vg_status vg_dsmc_new(const vg_dsmc_config *cfg, vg_dsmc **out);

/** Frees @p sim; NULL is a no-op. */
VG_API void vg_dsmc_free(vg_dsmc *sim);

/**
 * One time step dt: collisions, free streaming with walls, sort by cell.
 * VG_ESTATE after 2^32 - 1 steps (the RNG counter layout's limit).
 */
VG_API vg_status vg_dsmc_step(vg_dsmc *sim);

/**
 * @p nsteps time steps, the same as as many calls of vg_dsmc_step (bit for bit) but with
 * fewer synchronisations of the threads: use it between samples. VG_ESTATE, and no step
 * done, if the total would pass 2^32 - 1 steps.
 */
VG_API vg_status vg_dsmc_advance(vg_dsmc *sim, uint64_t nsteps);

/** Steps until the time is within dt/2 of @p t (no step if it already is or t is earlier). */
VG_API vg_status vg_dsmc_run_until(vg_dsmc *sim, double t);

/** The configuration as given (borrowed, valid for the simulation's lifetime). */
VG_API const vg_dsmc_config *vg_dsmc_config_get(const vg_dsmc *sim);
/** Resolved parameters. */
VG_API vg_dsmc_info vg_dsmc_info_get(const vg_dsmc *sim);

/** Current time (steps x dt). */
VG_API double vg_dsmc_time(const vg_dsmc *sim);
/** Steps done (of length dt: the sub-steps of dt_follow count as one). */
VG_API uint64_t vg_dsmc_steps(const vg_dsmc *sim);
/** Sub-steps per step now, 2^j (1 without dt_follow), and the largest 2^j so far: of the box
 *  (Enskog collisions), else of the cell with the most (docs/dsmc.md). */
VG_API uint64_t vg_dsmc_substeps_now(const vg_dsmc *sim);
VG_API uint64_t vg_dsmc_substeps_max(const vg_dsmc *sim);
/** Fewest sub-steps per step now among the cells that overlap [x0, x1] x [y0, y1] (the
 *  largest local step there): with dt_follow each cell has its own 2^j (docs/dsmc.md), with
 *  Enskog collisions the whole box takes vg_dsmc_substeps_now; 1 without dt_follow. */
VG_API uint64_t vg_dsmc_substeps_in(const vg_dsmc *sim, double x0, double y0, double x1, double y1);
/** Number of simulated particles (constant). */
VG_API size_t vg_dsmc_n_particles(const vg_dsmc *sim);
/** Total kinetic energy sum (m/2)|v|^2 over all simulated particles (summed in index order). */
VG_API double vg_dsmc_kinetic_energy(const vg_dsmc *sim);
/** Cumulative number of accepted collisions. */
VG_API uint64_t vg_dsmc_collisions(const vg_dsmc *sim);
/** Cumulative number of collision candidates tested. */
VG_API uint64_t vg_dsmc_candidates(const vg_dsmc *sim);
/** Cumulative wall ledger (energy and normal momentum delivered by the wall at x = 0, hits). */
VG_API vg_wall_ledger vg_dsmc_wall_ledger(const vg_dsmc *sim);
/** Cumulative energy lost in collisions, sum of (m/4)(1 - alpha^2)(g.sigma)^2. */
VG_API double vg_dsmc_dissipated(const vg_dsmc *sim);

/** Counters and sums since creation, as vg_edmd_stats for the MD engine. */
typedef struct vg_dsmc_stats {
    uint64_t steps;       /**< Time steps done. */
    uint64_t substeps;    /**< Sub-steps of the box done (= steps unless dt_follow sub-steps the
                               whole box, with Enskog collisions). */
    uint64_t collisions;  /**< Accepted collisions. */
    uint64_t candidates;  /**< Collision candidates tested. */
    double dissipated;    /**< Energy lost in collisions. */
    vg_wall_ledger drive; /**< What the wall at x = 0 delivered. */
    double virial;        /**< Enskog only (else 0): sum over collisions of r_ij . Delta p_j =
                               sigma (1 + alpha)/2 |g . sigma_hat|, simulated pairs, so that in
                               a homogeneous periodic box p / n_bar = (E_kin + virial / (2 t))
                               / N over a time t (as vg_edmd_stats.virial). */
} vg_dsmc_stats;

/** The counters (the getters above, in one call). */
VG_API vg_dsmc_stats vg_dsmc_stats_get(const vg_dsmc *sim);

/**
 * Borrowed pointers to the particle arrays (positions, velocities), in the
 * current (cell-sorted) order, valid until the next mutating call. Any output
 * pointer may be NULL. Feed a sampler with
 * vg_sample_add(s, vg_dsmc_n_particles(sim), x, y, vx, vy).
 */
VG_API void vg_dsmc_particles(const vg_dsmc *sim, const double **x, const double **y,
                              const double **vx, const double **vy);

/** Copies min(n, cap) (x, y) pairs into @p xy; returns the number copied. */
VG_API size_t vg_dsmc_positions(const vg_dsmc *sim, double *xy, size_t cap);
/** Copies min(n, cap) (v_x, v_y) pairs into @p v; returns the number copied. */
VG_API size_t vg_dsmc_velocities(const vg_dsmc *sim, double *v, size_t cap);

/**
 * Replaces all velocities (arrays of n values in the current particle order),
 * e.g. to start from a non-Maxwellian distribution. VG_EINVAL if a value is
 * not finite. Positions and cells are unchanged.
 */
VG_API vg_status vg_dsmc_set_velocities(vg_dsmc *sim, const double *vx, const double *vy);

/**
 * Checks the internal invariants: particle count, every particle inside the box
 * and in the cell it is filed under, cells contiguous and ordered, finite
 * velocities, g_max > 0. Returns VG_OK or VG_EPHYS / VG_ESTATE with a message.
 */
VG_API vg_status vg_dsmc_check(const vg_dsmc *sim);

/**
 * Fault injection, for tests of what happens when an invariant breaks during a
 * run: makes the velocity of particle @p i (current order) non-finite, a state
 * no valid run reaches and that vg_dsmc_check reports (VG_EPHYS). The
 * simulation must not be stepped afterwards. VG_EINVAL if i >= N.
 */
VG_API vg_status vg_dsmc_inject_fault(vg_dsmc *sim, size_t i);

/**
 * Wall-clock times of one range of cells in one step, for performance diagnostics
 * (bench/bench_dsmc --profile, docs/validation-dsmc.md); never part of the results.
 * Times are CLOCK_MONOTONIC seconds, the clock the engine's load balance reads around
 * each phase anyway (recording adds no clock reads). A step has two phases: collisions
 * and streaming of each range (phase 1), then, after all ranges have finished phase 1,
 * the counting sort of each range into the next cell order (phase 2). 64 bytes.
 */
typedef struct vg_dsmc_phase_times {
    uint64_t step;        /**< step number (vg_dsmc_steps() before the step) */
    uint32_t range;       /**< range of cells, 0 .. n_threads - 1, in cell order */
    uint32_t thread;      /**< OpenMP thread that ran the range in this step */
    uint64_t particles;   /**< particles in the range at the start of the step */
    uint64_t emigrants;   /**< of them, those whose new cell belongs to another range */
    double collide_start; /**< phase 1: start of the range's collisions and streaming */
    double collide_end;   /**< phase 1: its end (then the range's thread waits for the others) */
    double sort_start;    /**< phase 2: start of the range's sort (after the barrier) */
    double sort_end;      /**< phase 2: its end */
} vg_dsmc_phase_times;

/**
 * Records the phase times of the steps that follow into @p buf: record
 * (k - k0) n_threads + r for range r of step k, where k0 = vg_dsmc_steps() now, as long
 * as that index is below @p cap (later steps are not recorded). Each range's thread
 * writes its own records; a buffer aligned to 64 bytes keeps two threads off each other's
 * cache lines. Calling again restarts recording (@p buf NULL and @p cap 0 stop it); the
 * caller owns the buffer and must keep it until recording stops or the simulation is
 * freed. VG_EINVAL if @p buf is NULL and @p cap is not 0.
 */
VG_API vg_status vg_dsmc_profile(vg_dsmc *sim, vg_dsmc_phase_times *buf, size_t cap);

/** Records written since the last vg_dsmc_profile call: min(cap, steps since x n_threads). */
VG_API size_t vg_dsmc_profile_count(const vg_dsmc *sim);

/**
 * Exact restarts (checkpoint.h container, kind VG_CKPT_KIND_DSMC, tags 'D...'): everything the
 * simulation needs to continue bit for bit (the seed-keyed streams, particle order, per-cell
 * state and counters). vg_dsmc_save_to adds its records to a writer the caller owns, so a
 * caller can add its own records (sampler sums, series, options) to the same file; loading
 * validates sizes and re-checks the invariants (VG_EFORMAT names the problem; *out = NULL).
 */
#define VG_CKPT_KIND_DSMC VG_CKPT_TAG('D', 'S', 'M', 'C')
/** Adds the complete state of @p sim to @p w (VG_EIO, VG_ENOMEM, VG_EINVAL on a tag clash). */
VG_API vg_status vg_dsmc_save_to(const vg_dsmc *sim, vg_ckpt_writer *w);
/** Rebuilds a simulation from the records vg_dsmc_save_to() wrote. @p n_threads overrides the
 *  saved thread count when > 0 (results do not depend on it). VG_EFORMAT, VG_ENOMEM. */
VG_API vg_status vg_dsmc_load_from(vg_ckpt_reader *r, int n_threads, vg_dsmc **out);
/** Writes a checkpoint file holding only @p sim (kind DSMC), atomically. */
VG_API vg_status vg_dsmc_save(const vg_dsmc *sim, const char *path);
/** Reads a checkpoint written by vg_dsmc_save() (or any DSMC checkpoint). */
VG_API vg_status vg_dsmc_load(const char *path, vg_dsmc **out);

/**
 * Side of the region collision partners are drawn from where the mean density is
 * @p n_rel n_bar (a cell that holds n_rel N / n_cells particles): the cell side max(dx, dy)
 * without sub-cells, that over k with them (vg_dsmc_config.subcells). The mean collision
 * separation is about 0.52 of it (two uniform points in a square).
 */
VG_API double vg_dsmc_partner_side(const vg_dsmc *sim, double n_rel);

/** Mean free time at temperature @p t and density ratio n/n_bar = @p n_rel in DSMC units:
 *  1 / nu_coll with nu_coll = 2 sigma n sqrt(pi T/m) = n_rel sqrt(pi T / 2) (docs/dsmc.md). */
VG_API double vg_dsmc_tau(double t, double n_rel);

/**
 * Pair correlation at contact of hard disks at area fraction @p nu, the chi of the Enskog
 * option: Henderson's (1 - 7 nu/16)/(1 - nu)^2 up to the freezing point nu_f = 0.69, and
 * beyond it Torquato's continuation chi(nu_f) (nu_c - nu_f)/(nu_c - nu), which diverges at
 * random close packing nu_c = 0.82 (Torquato, PRE 51, 3170 (1995)). Evaluated at min(nu, 0.8)
 * (chi(0.8) = 47); 1 for nu <= 0.
 */
VG_API double vg_dsmc_chi(double nu);

#ifdef __cplusplus
}
#endif
#endif
