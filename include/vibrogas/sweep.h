/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file sweep.h
 * Sweeps of the aspect ratio Delta = Ly/Lx with DSMC or MD, the order
 * parameter |f_1| per case and the critical aspect ratio Delta_c
 * (docs/reproduction.md; paper Sec. IV).
 *
 * Units. Lengths of a DSMC case are in lambda_bar, of an MD case in sigma;
 * times of both are in lambda_bar/v_b (about two collisions per particle at
 * the temperatures of these runs), so the same run-length settings mean the
 * same physical time for both engines. m = v_b = 1.
 *
 * A case runs in blocks of t_block. Each block's snapshots (every t_sample)
 * go into a vg_order block; the kinetic energy is averaged per block. The
 * transient is the longer of the MSER-5 truncations of the block series of
 * kinetic energy and |f_1| (vg_order_steady); every result uses only blocks
 * after it. With until_steady the case stops when both series are steady and
 * at least min_blocks blocks follow the transient and either
 * f1_err <= target_err or |f_1| >= 5 f1_err (the sign of the mode is
 * established); otherwise, and in any case at t_max, it stops at t_max.
 *
 * Delta_c. (1) Threshold criterion of the paper: the smallest Delta above
 * which |f_1| stays above factor x noise floor (factor 10 in the paper; 5 and
 * 20 reported for sensitivity), found by interpolating ln(|f_1|/floor)
 * linearly between the bracketing points. (2) Supercritical pitchfork:
 * |f_1|^2 - (pi/2) floor^2 (noise bias removed) = A (Delta - Delta_c) fitted
 * by weighted least squares (GSL gsl_fit_wlinear) to the first points above
 * min_ratio x floor.
 */
#ifndef VIBROGAS_SWEEP_H
#define VIBROGAS_SWEEP_H

#include <signal.h>
#include <stddef.h>
#include <stdint.h>

#include "vibrogas/core.h"
#include "vibrogas/order.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Particle method of a case. */
typedef enum vg_sweep_engine { VG_SWEEP_DSMC = 0, VG_SWEEP_MD = 1 } vg_sweep_engine;

/** One simulation of a sweep (plain data). */
typedef struct vg_sweep_case {
    vg_sweep_engine engine; /**< DSMC or MD. Default DSMC. */
    double alpha;           /**< Restitution, 0 < alpha <= 1. Default 0.95. */
    double lx;              /**< Lx: lambda_bar (DSMC) or sigma (MD). Default 10. */
    double delta;           /**< Aspect ratio Ly/Lx > 0. Default 2. */
    double nu;              /**< MD area fraction (N = 4 nu Lx Ly/(pi sigma^2)). Default 0.01. */
    size_t n_particles;     /**< DSMC simulated particles (0 = from ppc). MD ignores it. */
    double ppc;     /**< DSMC mean particles per cell when n_particles = 0 (0 = engine default). */
    double dt_frac; /**< DSMC time step / smallest mean free time (0 = engine default). */
    double cell_frac; /**< DSMC cell side / smallest mean free path (0 = engine default). */
    int subcells;     /**< DSMC transient sub-cells (vg_dsmc_config.subcells). Default 0. */
    int dt_follow;    /**< DSMC sub-steps that follow the state (vg_dsmc_config.dt_follow).
                           Default 1. */
    double enskog_nu; /**< DSMC: the Enskog equation at this mean area fraction
                           (vg_dsmc_config.enskog_nu); 0: Boltzmann. Default 0. */
    double strip_lo;  /**< Order-parameter strip [strip_lo, strip_hi] Lx. Default 0.75. */
    double strip_hi;  /**< Default 1. */
    size_t mx;      /**< Sampling bins along x; along y my = max(2, round(mx Delta)). Default 20. */
    double t_max;   /**< Time cap, lambda_bar/v_b. Default 2000. */
    double t_block; /**< Block length, lambda_bar/v_b. Default 25. */
    double t_sample;   /**< Sampling interval, lambda_bar/v_b. Default 0.5. */
    int until_steady;  /**< Stop on the steady/enough-samples test (see file comment). Default 0. */
    size_t min_blocks; /**< Blocks required after the transient. Default 20. */
    double target_err; /**< Absolute target for f1_err (until_steady). Default 1e-3. */
    uint64_t seed;     /**< Seed of the case (derive one per case). Default 1. */
    int init_refstate; /**< Start from the NS reference state (VG_DSMC_INIT_REFSTATE,
                            VG_EDMD_INIT_REFSTATE) instead of a uniform gas (DSMC) or a lattice
                            (MD). Default 0. */
    double stop_f1;    /**< > 0: stop once three consecutive blocks have |f_1| >= stop_f1 and
                            >= 5 x their noise (the growth criterion; a growth run then ends
                            before the cluster forms). Default 0. */
    int rates;         /**< Measure the q = 1 rate (vg_sweep_result.rate): where the growth
                            criterion holds at f_hi = stop_f1 (0.1 if stop_f1 = 0), the growth
                            of |f_1| through [3 x block noise, f_hi] (vg_order_growth_rate on
                            the blocks up to there); else the damping of the autocorrelation
                            of the post-transient f_1 (c_min 0.15). Default 0. */
    int series;        /**< Keep the block series (t, f_1, block noise) in the result. Default
                            0. */
    int resume;        /**< With a case directory: 1 = read back a finished case
                            (dir/result.vgck) and continue an interrupted one (dir/case.vgck,
                            written every 4 blocks, at least 100 lambda_bar/v_b apart) when the
                            file holds this very case; 0 = start
                            afresh. Default 0. Not a physical parameter. */
    const char *init_from; /**< Not NULL: the case starts from the particles of this state file
                            (a DSMC or MD checkpoint, e.g. the final.vgck of the previous case
                            of a hysteresis chain): positions scaled to the case's box, DSMC
                            resampled to its particle count, MD a seeded subset (an error if
                            the file holds fewer disks). Default NULL. */
    int save_final;        /**< With a directory: write dir/final.vgck (the engine at the end) as
                                the start of the next case of a chain. Default 0. */
    const volatile sig_atomic_t *stop; /**< Not NULL: polled after every block; once *stop is
                            non-zero the case writes dir/case.vgck (with a directory), stops
                            and returns VG_EINTR, so that resume continues it. A case not yet
                            started returns VG_EINTR at once. Default NULL. Not a parameter
                            of the case: resume ignores it. */
} vg_sweep_case;

/** Defaults as documented in ::vg_sweep_case. */
VG_API vg_sweep_case vg_sweep_case_default(void);

/** Outcome of one case. */
typedef struct vg_sweep_result {
    vg_status status;      /**< VG_OK or the engine's failure (the sweep goes on). */
    double delta;          /**< Copied from the case. */
    double lambda_bar;     /**< lambda_bar in engine length units (1 for DSMC). */
    size_t n_particles;    /**< Particles simulated. */
    vg_order_result order; /**< Order parameter after the transient. */
    double steady_time;    /**< End of the detected transient, lambda_bar/v_b. */
    int steady;            /**< 1 if both monitored series passed the steady test. */
    double t_end;          /**< Time reached, lambda_bar/v_b. */
    uint64_t samples;      /**< Snapshots after the transient. */
    double ke_mean;        /**< Mean kinetic energy per particle after the transient (m v_b^2). */
    double cpu_seconds;    /**< Thread CPU time of the case. */
    vg_order_rate rate;    /**< With vg_sweep_case.rates: the q = 1 rate in v_b/lambda_bar. */
    size_t n_series;       /**< With vg_sweep_case.series: blocks in the series below. */
    double *series;        /**< 3 x n_series values: block end times (lambda_bar/v_b), f_1,
                                block noise; malloc'd (free it, or vg_sweep_summary_free). */
} vg_sweep_result;

/**
 * Runs one case. If @p dir is not NULL (existing, writable directory) writes
 * there fields.csv (post-transient fields, lengths in lambda_bar, n in units
 * of n_bar), blocks.csv (t, kinetic_energy, f1 per block) and rhobar.csv
 * (y, rho_bar, one column per strip x for rho_x). Failures of the
 * simulation are returned and also stored in res->status.
 */
VG_API vg_status vg_sweep_run_case(const vg_sweep_case *c, const char *dir, vg_sweep_result *res);

/**
 * Runs @p n cases in parallel (OpenMP, dynamic schedule; each case has its own
 * engine and seed, so results do not depend on the thread count). @p dirs may
 * be NULL or hold NULL entries. Returns VG_OK when every case was attempted;
 * per-case failures are in res[i].status. VG_EINTR if a case's stop flag ended
 * one or more cases early (their res[i].status is VG_EINTR).
 */
VG_API vg_status vg_sweep_run(const vg_sweep_case *cases, size_t n, const char *const *dirs,
                              vg_sweep_result *res);

/** Progress of a batch of cases, for a monitor (vg_sweep_monitor). */
typedef struct vg_sweep_progress {
    size_t done;    /**< Cases finished (successfully or not) in this batch. */
    size_t total;   /**< Cases in this batch. */
    size_t running; /**< Cases running now. */
    size_t batch;   /**< 0 for the grid, r for refinement round r. */
    double delta;   /**< Delta of the case that just started or finished. */
    int finished;   /**< 1 if that case finished, 0 if it started. */
    double elapsed; /**< Wall-clock seconds since the batch started. */
} vg_sweep_progress;

/** Called once when each case starts and once when it finishes, from the thread that runs it,
 *  never concurrently with itself. Must not call back into the sweep. */
typedef void (*vg_sweep_monitor)(const vg_sweep_progress *p, void *ctx);

/** As vg_sweep_run(), reporting to @p monitor (may be NULL) with @p ctx; @p batch is copied
 *  into the progress records. */
VG_API vg_status vg_sweep_run_monitored(const vg_sweep_case *cases, size_t n,
                                        const char *const *dirs, vg_sweep_result *res, size_t batch,
                                        vg_sweep_monitor monitor, void *ctx);

/** xi_x* = sqrt(a(alpha)) Lx/lambda_bar of a case (full first Sonine a). NaN on failure. */
VG_API double vg_sweep_case_xi(const vg_sweep_case *c);

/** L_x giving xi_x* = @p xi at restitution @p alpha (full first Sonine): in lambda_bar for
 *  DSMC, in sigma at area fraction @p nu for MD (L_x/lambda_bar = (8 sqrt 2/pi) nu L_x/sigma).
 *  NaN if a(alpha) <= 0. */
VG_API double vg_sweep_lx_for_xi(vg_sweep_engine engine, double alpha, double xi, double nu);

/** Sampling bins of a case along y: round(mx Delta), at least 2 (mx along x). */
VG_API size_t vg_sweep_case_my(const vg_sweep_case *c);

/** DIR/cases/d<Delta>_s<k>: the directory vg_sweep_plan_run keeps case k (seed index) at
 *  @p delta in (case_dirs). VG_EINVAL if it does not fit @p cap. */
VG_API vg_status vg_sweep_case_dir(char *buf, size_t cap, const char *dir, double delta, size_t k);

/** One point of |f_1| vs Delta. */
typedef struct vg_sweep_point {
    double delta;       /**< Aspect ratio. */
    double f1;          /**< |f_1|. */
    double f1_err;      /**< Its standard error. */
    double noise_floor; /**< Expected |f_1| of noise. */
} vg_sweep_point;

/** A Delta_c estimate. */
typedef struct vg_sweep_dc {
    int found;       /**< 1 if an estimate exists. */
    double value;    /**< Delta_c. */
    double err;      /**< One-sigma uncertainty. */
    size_t n_used;   /**< Points used (2 for the bracket, fit points for the fit). */
    double slope;    /**< Pitchfork: A in |f1|^2 = A (Delta - Delta_c). */
    double chi2_dof; /**< Pitchfork: chi^2 per degree of freedom (NaN for 2 points). */
    double lo, hi;   /**< Threshold: the bracketing Delta values; fit: range of points used. */
} vg_sweep_dc;

/**
 * Threshold criterion. Points need not be sorted. The crossing is between the
 * last point with |f_1| < factor*floor and the next one; the error combines
 * the crossings of |f_1| +- f1_err and the bracket width / sqrt(12). found = 0
 * if no point is below or none above after it.
 */
VG_API vg_status vg_sweep_dc_threshold(const vg_sweep_point *p, size_t n, double factor,
                                       vg_sweep_dc *out);

/**
 * Pitchfork fit on the first (lowest-Delta) up to @p max_points consecutive
 * points with |f_1| >= min_ratio*floor that follow the last point below it.
 * Error from the fit covariance (scaled by chi^2/dof when that exceeds 1).
 * found = 0 (value and err NaN) with fewer than 2 points, a non-positive slope, a root
 * outside the Delta values of @p p, or an error not below the root's value: the data do not
 * support an estimate. With 2 or more points n_used, lo, hi, slope and chi2_dof describe
 * the fit in every case.
 */
VG_API vg_status vg_sweep_dc_pitchfork(const vg_sweep_point *p, size_t n, double min_ratio,
                                       size_t max_points, vg_sweep_dc *out);

/**
 * Zero crossing of a measured rate s(Delta): weighted least squares (GSL gsl_multifit_wlinear,
 * weights 1/err^2; points without a finite positive error are left out) of a quadratic in
 * Delta with 4 or more points, a straight line with 3; the root where the fit rises through
 * zero inside [min, max] of the points used. err = sqrt(g^T C g) / s'(root), g = (1, D, D^2),
 * C the covariance (scaled by chi^2/dof when that exceeds 1). found = 0 with fewer than 3
 * points or no such root inside the data (no extrapolation). slope = s'(root).
 */
VG_API vg_status vg_sweep_dc_rate_zero(const double *delta, const double *s, const double *err,
                                       size_t n, vg_sweep_dc *out);

/**
 * Runs a batch of cases somewhere else than this process's threads (the tool's MPI runner):
 * fills res[i] as vg_sweep_run_case(&cases[i], dirs[i], &res[i]) would (dirs may be NULL or hold
 * NULL entries), in any order and on any machine; returns as vg_sweep_run_monitored does
 * (VG_EINTR if cases were left unfinished by a stop request).
 */
typedef vg_status (*vg_sweep_runner)(void *ctx, const vg_sweep_case *cases, size_t n,
                                     const char *const *dirs, vg_sweep_result *res, size_t batch);

/** A whole sweep: a Delta grid, seeds per point, optional refinement of Delta_c. */
typedef struct vg_sweep_plan {
    vg_sweep_case base;                      /**< Every case copies it and sets delta and seed. */
    double delta_min, delta_max, delta_step; /**< Grid (step > 0; one point if min = max). */
    const double *deltas; /**< Explicit list of Delta values instead of the grid (NULL = grid). */
    size_t n_deltas;      /**< Length of @p deltas. */
    size_t n_seeds;       /**< Independent runs per Delta (>= 1). Default 1. */
    uint64_t seed;        /**< Base seed; case seeds are derived from it, Delta and the
                               replica index (splitmix64). Default 1. */
    size_t bisect_rounds; /**< Refinement rounds after the grid (0 = none). Default 0. */
    size_t bisect_points; /**< New Delta values per round, equally spaced inside the current
                               10x-floor bracket. Default 2. */
    int hysteresis;       /**< +1 (-1): run the Delta values in increasing (decreasing) order as
                               one chain per seed, each case starting from the final state of
                               the one before it (vg_sweep_case.init_from; the first from the
                               base case's start): the branch followed up (down) in Delta, for
                               hysteresis. Needs a directory with case_dirs and no refinement.
                               Default 0 (independent cases). */
    const char *dir;      /**< Output directory (created); NULL = write nothing. */
    int case_dirs;        /**< 1 = keep DIR/cases/d<Delta>_s<k>/ with each case's outputs. */
    vg_sweep_monitor monitor; /**< Progress of every case (NULL = none). Default NULL. */
    void *monitor_ctx;        /**< Passed to monitor. */
    vg_sweep_runner runner;   /**< Runs the batches (NULL = this process, OpenMP over the
                                   cases). Results do not depend on it. Default NULL. */
    void *runner_ctx;         /**< Passed to runner. */
} vg_sweep_plan;

/** Defaults of a plan (base = vg_sweep_case_default()). */
VG_API vg_sweep_plan vg_sweep_plan_default(void);

/** Result of a plan. */
typedef struct vg_sweep_summary {
    size_t n_points;          /**< Distinct Delta values, sorted. */
    vg_sweep_point *points;   /**< Seed-averaged |f_1| per Delta (mean of |f_1| over seeds). */
    double *steady_time;      /**< Per point: latest transient end over seeds. */
    uint64_t *samples;        /**< Per point: snapshots after the transient, all seeds. */
    int *n_ok;                /**< Per point: seeds that ran without error. */
    int *n_steady;            /**< Per point: seeds that passed the steady test. */
    size_t n_cases;           /**< All cases run. */
    vg_sweep_case *cases;     /**< Their configurations ... */
    vg_sweep_result *results; /**< ... and results. */
    double xi_star;           /**< xi_x* of the series (full first Sonine). */
    double ref_floor;   /**< Reference floor of the threshold criterion (see vg_sweep_plan_run). */
    vg_sweep_dc thr[3]; /**< Threshold estimates at 5x, 10x, 20x the reference floor. */
    vg_sweep_dc pitchfork;   /**< Pitchfork fit (points above 3x floor, at most 5). */
    double *rate, *rate_err; /**< With rates: per point, mean rate over the seeds that gave one
                                  of the majority kind (rate_kind) and its error: the larger of
                                scatter / sqrt(n) (n >= 2) and sqrt(sum of the cases' squared
                                errors) / n; NaN where none. */
    int *n_rate;             /**< Seeds whose rate entered (those of the kind below). */
    vg_order_rate_kind *rate_kind; /**< Per point, the kind most seeds gave (growth or damping;
                                        only those seeds are averaged), NONE without a rate. */
    vg_sweep_dc lin;               /**< With rates: zero crossing Delta_lin of a weighted quadratic
                                        (linear with 3 points) fit of rate(Delta); found = 0 if it lies
                                        outside the points or fewer than 3 points have a rate. */
    double wkb, exact;             /**< Theory at xi_star (vibrating wall), NaN if unavailable. */
} vg_sweep_summary;

/**
 * Runs a plan: the grid (cases in parallel), then the refinement rounds,
 * then the Delta_c estimates. The threshold criterion compares |f_1| with
 * the paper's "reference-state value": the median noise floor of the points
 * whose |f_1| is below 3x their own floor (each point's floor if there is no
 * such point); the pitchfork fit uses each point's floor. With p->dir writes sweep.csv (delta, f1,
 * f1_err, noise_floor, steady_time, samples, then n_seeds, n_ok, n_steady),
 * cases.csv (one row per case) and delta_c.json. Per-case failures do not
 * stop the sweep; they show as n_ok < n_seeds.
 */
VG_API vg_status vg_sweep_plan_run(const vg_sweep_plan *p, vg_sweep_summary **out);

/**
 * Runs @p n plans as one job: the grids of all of them as one batch, then refinement round r of
 * every plan that has one as one batch, so that the cases of many plans keep many workers busy
 * (the atlas on MPI). Each plan's outputs and summary (@p out[i]) are those of
 * vg_sweep_plan_run(&plans[i]); the runner and monitor of plans[0] run every batch. No
 * hysteresis chains. On failure every out[i] is NULL.
 */
VG_API vg_status vg_sweep_plans_run(const vg_sweep_plan *plans, size_t n, vg_sweep_summary **out);

/** Frees a summary; NULL is a no-op. */
VG_API void vg_sweep_summary_free(vg_sweep_summary *s);

#ifdef __cplusplus
}
#endif
#endif
