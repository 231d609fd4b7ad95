/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file repro.h
 * The reproduction of the paper as data and functions (docs/reproduction.md,
 * docs/architecture.md): the Delta series of each profile (`vibrogas paper --quick`, `--full`),
 * the sweep plan of a series, the figure data of a finished series (from its sweep summary and
 * its case directories), the theory curves and the Delta_c table. `vibrogas paper` adds the
 * options, the progress lines and the gnuplot rendering (the gnuplot scripts in figures/).
 *
 * Figure files (in the data directory): fig01_theory.csv, fig01_points.csv (one row per series
 * with a Delta_c), fig02/04/08/09_fields.csv (the fields of a case at the series' figure Delta
 * values), fig03/05_profiles.csv (n/n_bar against y at four x and the NS reference),
 * fig06_rhox.csv, fig07_f1.csv, fig10_rhobar.csv, fig11_md_f1_*.csv, fig12_mode_*.csv,
 * fig13_rates_*.csv and fig14_*.csv (docs/reproduction.md says what each figure shows).
 */
#ifndef VIBROGAS_REPRO_H
#define VIBROGAS_REPRO_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "vibrogas/core.h"
#include "vibrogas/sweep.h"

#ifdef __cplusplus
extern "C" {
#endif

/** What a series contributes to the paper. */
typedef enum vg_repro_role {
    VG_REPRO_POINT = 0,    /**< a DSMC point of Fig. 1 (and its Fig. 14 branch) */
    VG_REPRO_MAIN = 1,     /**< the main DSMC series: Figs. 1-7, 12 and 14 */
    VG_REPRO_MD = 2,       /**< MD at the paper's nu = 0.01: Figs. 8-11 */
    VG_REPRO_MD_OTHER = 3, /**< MD at another density: Fig. 11 */
    VG_REPRO_RATES = 4     /**< measured q = 1 rates from the reference state: Fig. 13 */
} vg_repro_role;

#define VG_REPRO_MAX_DELTAS 16

/** One Delta series: one sweep. */
typedef struct vg_repro_series {
    const char *name;  /**< sub-directory of the output */
    const char *label; /**< row of the Delta_c table */
    vg_sweep_engine engine;
    double alpha;
    double lx;        /**< L_x (lambda_bar for DSMC, sigma for MD) unless xi_target > 0 */
    double nu;        /**< MD area fraction */
    double xi_target; /**< > 0: L_x from xi_x* (DSMC) */
    double deltas[VG_REPRO_MAX_DELTAS];
    size_t n_deltas;    /**< 0: a grid of grid_points from 0.8 WKB to 1.05 exact */
    size_t grid_points; /**< see n_deltas */
    size_t bisect;      /**< refinement rounds of Delta_c */
    vg_repro_role role;
    size_t seeds;        /**< seeds per Delta; 0: the profile's */
    double t_max;        /**< run cap per case (lambda_bar/v_b); 0: the profile's */
    double fig_delta[2]; /**< Delta values whose fields the figures show (MAIN: Figs. 2-3 and
                              4-6, 12; MD: Figs. 8 and 9); each must be one of deltas */
} vg_repro_series;

/** A set of series with their run lengths. */
typedef struct vg_repro_profile {
    const char *name; /**< "quick", "full" */
    size_t seeds;
    double dsmc_ppc, dsmc_t_max, dsmc_t_block, dsmc_t_sample, dsmc_target;
    double md_t_max, md_t_block, md_t_sample, md_target;
    size_t min_blocks;
    const vg_repro_series *series;
    size_t n_series;
} vg_repro_profile;

/** The profile called @p name ("quick" or "full"), NULL for another name. */
VG_API const vg_repro_profile *vg_repro_profile_get(const char *name);

/**
 * Consistency of a profile: every figure Delta is one of its series' Delta values, the series
 * names are distinct, a role that makes figures from fields (MAIN, MD) has its figure Deltas
 * and an explicit Delta list. VG_EINVAL names the first problem.
 */
VG_API vg_status vg_repro_profile_check(const vg_repro_profile *p);

/** How a profile runs. */
typedef struct vg_repro_options {
    uint64_t seed;      /**< base seed; series i uses seed + i. Default 1. */
    double time_factor; /**< multiplies every run length (> 0). Default 1. */
    int resume;         /**< continue an interrupted run (finished cases read back). */
    int dt_follow;      /**< DSMC sub-steps that follow the state (vg_sweep_case.dt_follow);
                             0: plain steps, as in runs made before they were the default.
                             Default 1. */
} vg_repro_options;

VG_API vg_repro_options vg_repro_options_default(void);

/**
 * The sweep plan of series @p i of @p p: the case (engine, box, run lengths, stopping rule),
 * the Delta values (into @p grid when the series takes them from the theory), seeds and
 * refinement, case directories kept under @p dir (the series' directory, borrowed by the plan).
 * VG_EINVAL for an index out of range or a theory that fails at the series' xi_x*.
 */
VG_API vg_status vg_repro_plan(const vg_repro_profile *p, size_t i, const vg_repro_options *o,
                               const char *dir, double grid[VG_REPRO_MAX_DELTAS],
                               vg_sweep_plan *plan);

/** The marginal curves of Fig. 1 on xi_x* in [0.2, 2.2] into DATA/fig01_theory.csv. */
VG_API vg_status vg_repro_theory(const char *data);

/**
 * The figure data of a finished series (@p i of @p p, run with @p plan, summary @p s) into
 * DATA. Files that need a case's outputs (fields.csv, rhobar.csv) read them from the series'
 * case directories; *missing (may be NULL) counts the files that could not be made (the first
 * reason is in vg_errmsg()). VG_EIO only for a data directory that cannot be written.
 */
VG_API vg_status vg_repro_figures(const vg_repro_profile *p, size_t i, const vg_sweep_plan *plan,
                                  const vg_sweep_summary *s, const char *data, int *missing);

/**
 * Figs. 3 and 5 from one case's time-averaged density: n/n_bar against y at x = L_x/4, L_x/2,
 * 3L_x/4 (mean of the two bins around each) and in the last bin, with the NS reference n_R at
 * the same x (at xi_x* = @p xi). @p n is mx x my (row-major, x fastest, mx = 20), the box L_y
 * wide. Writes the CSV to @p fp (header y,n_lx4,n_lx2,n_3lx4,n_lx,ns_lx4,ns_lx2,ns_3lx4,ns_lx).
 */
VG_API vg_status vg_repro_profiles_csv(FILE *fp, const double *n, size_t mx, size_t my, double ly,
                                       double xi);

/** Reads the n column of a fields.csv of mx x my bins into @p n (VG_EFORMAT if the file does
 *  not hold exactly that grid, VG_EIO if it cannot be read). */
VG_API vg_status vg_repro_read_density(const char *path, size_t mx, size_t my, double *n);

/** One row of the Delta_c table (and of fig01_points.csv). */
typedef struct vg_repro_row {
    const char *label;
    vg_sweep_engine engine;
    double alpha, lx, nu; /**< the series' box (lx resolved; nu MD only) */
    vg_repro_role role;
    double xi, wkb, exact;
    vg_sweep_dc thr10, thr5, thr20, fit;
    double wall; /**< seconds the series took */
} vg_repro_row;

/** The row of a series run with @p plan from its summary. */
VG_API vg_repro_row vg_repro_row_of(const vg_repro_series *se, const vg_sweep_plan *plan,
                                    const vg_sweep_summary *s, double wall);
/** fig01_points.csv (engine,alpha,lx,nu,xi,delta_c,err,delta_c_fit,fit_err,role), atomically. */
VG_API vg_status vg_repro_points_write(const char *path, const vg_repro_row *rows, size_t n);
/** table.csv (series,xi_star,delta_c_wkb,delta_c_exact,delta_c_10x,err_10x,...,wall_seconds),
 *  atomically. */
VG_API vg_status vg_repro_table_write(const char *path, const vg_repro_row *rows, size_t n);
/** The table as text, one line per row ("not bracketed" where a Delta_c was not found). */
VG_API void vg_repro_table_print(FILE *fp, const vg_repro_row *rows, size_t n);

#ifdef __cplusplus
}
#endif
#endif
