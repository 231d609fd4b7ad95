/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file order.h
 * Order parameter of the transversal instability and steady-state detection
 * (docs/reproduction.md; paper Sec. IV).
 *
 * Definitions (docs/reproduction.md, "Method"). On an M_x x M_y grid of bin densities
 * n(ix, iy) (any positive scale: raw counts or n/n_bar; bins row-major,
 * b = iy*mx + ix as in sample.h):
 *
 *   rho_x(y_j) = n(x, y_j) / <n(x, .)>_y - 1                      (Eq. 4.1)
 *   rho_bar(y_j) = mean of rho_x(y_j) over the columns whose centre lies in
 *                  [strip_lo Lx, strip_hi Lx] (default [3Lx/4, Lx])
 *   f_q = (2/M_y) sum_j rho_bar(y_j) cos(pi q (j - 1/2)/M_y)       (DCT-II,
 *         amplitude convention: rho_bar = eps cos(pi y/Ly) gives f_1 = eps)
 *
 * Noise floor. For a state with no q = 1 modulation the sampled f_1 is pure
 * counting noise. With uncorrelated bin noise every DCT coefficient q >= 1 has
 * the same variance (2/N_strip for Poisson counts), so the expected |f_1| of
 * noise is estimated from the run itself as sqrt(2/pi) * rms(f_q, q >= q_lo)
 * (Gaussian mean absolute value). The block accumulator uses the upper half
 * of the spectrum, q >= max(q_noise_lo, M_y/2), which keeps the low
 * harmonics of a saturated, strongly peaked profile out of the estimate. The Poisson
 * value sqrt(2/pi) sqrt(2/N) = 1.128/sqrt(N) for N strip counts (docs/reproduction.md
 * 7.3) and a block estimate sqrt(2/pi) * (standard error of f_1 over blocks)
 * are reported beside it; the block estimate includes slow, long-wavelength
 * fluctuations that the harmonics miss.
 *
 * Blocks. vg_order accumulates one count array per time block. f_1 of each
 * block gives the time series used by the steady-state test and the error bar
 * of f_1: the standard error of the means of (at most) 10 batches of
 * consecutive blocks, which stays honest when the q = 1 mode fluctuates
 * slowly (critical slowing-down near Delta_c). The floor used by the criteria
 * is the larger of the harmonics and the batch estimates: in DSMC near
 * threshold the slow q = 1 fluctuations exceed the counting noise by an
 * order of magnitude, and only the batch estimate sees them.
 *
 * Steady state (vg_order_mser, vg_order_steady): the MSER-5 rule (White 1997;
 * Hoad, Robinson and Davies 2010): batch the series in groups of 5 and pick
 * the truncation d that minimises the squared standard error of the mean of
 * what is left, MSER(d) = sum_{i>=d} (x_i - mean_d)^2 / (n - d)^2, over all
 * d that leave at least 5 batches. The transient is declared over when the
 * minimum lies in the first half of the series and the two halves of the
 * retained part agree: their
 * means differ by less than 3 combined standard errors (batch means). Several
 * series (kinetic energy, |f_1|) are tested and the latest truncation wins.
 */
#ifndef VIBROGAS_ORDER_H
#define VIBROGAS_ORDER_H

#include <stddef.h>

#include "vibrogas/core.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Largest number of batches of blocks used for the error of f_1. */
#define VG_ORDER_BATCHES 10

/** Expected |f_1| of Poisson noise per strip count: sqrt(2/pi)*sqrt(2) = 2/sqrt(pi). */
#define VG_ORDER_POISSON_COEF 1.1283791670955126

/**
 * rho_x(y) for every bin (Eq. 4.1): @p rho[b] = n[b]/mean_y(n[., ix]) - 1.
 * Columns with zero total get NaN. VG_EINVAL for an empty grid or NULL arrays.
 */
VG_API vg_status vg_order_rho_x(const double *n, size_t mx, size_t my, double *rho);

/**
 * rho_bar(y) (@p my values): mean of rho_x over the columns with centre
 * (ix + 1/2)/mx in [lo, hi] (fractions of Lx, 0 <= lo < hi <= 1). Empty
 * columns are skipped; *n_cols (may be NULL) receives the number used.
 * VG_EINVAL if no column qualifies or all are empty.
 */
VG_API vg_status vg_order_rho_bar(const double *n, size_t mx, size_t my, double lo, double hi,
                                  double *rho_bar, size_t *n_cols);

/** f_q of a profile of @p my values (DCT-II amplitude convention above). q < my. */
VG_API double vg_order_fq(const double *rho_bar, size_t my, size_t q);

/**
 * Noise-floor estimate from the harmonics q_lo..my-1: sqrt(2/pi) * rms(f_q).
 * NaN if fewer than 3 harmonics are available.
 */
VG_API double vg_order_noise_harmonics(const double *rho_bar, size_t my, size_t q_lo);

/** Poisson noise floor 1.128/sqrt(n_counts) (docs/reproduction.md); NaN for n_counts <= 0. */
VG_API double vg_order_noise_poisson(double n_counts);

/** Configuration of a block accumulator. */
typedef struct vg_order_config {
    size_t mx, my;   /**< Grid (as the vg_sample that produced the counts), my >= 2. */
    double strip_lo; /**< Strip start as a fraction of Lx. Default 0.75. */
    double strip_hi; /**< Strip end as a fraction of Lx. Default 1.0. */
    size_t
        q_noise_lo; /**< Lowest harmonic of the noise-floor estimate (max with my/2). Default 4. */
} vg_order_config;

/** Defaults for a grid of mx x my bins. */
VG_API vg_order_config vg_order_config_default(size_t mx, size_t my);

/** Block accumulator (opaque). */
typedef struct vg_order vg_order;

/** Creates an accumulator; VG_EINVAL for a bad configuration. */
VG_API vg_status vg_order_new(const vg_order_config *cfg, vg_order **out);
/** Frees; NULL is a no-op. */
VG_API void vg_order_free(vg_order *o);

/**
 * Appends one time block ending at time @p t: the per-bin counts summed over
 * the block's snapshots (mx*my values, copied) and a scalar monitor (e.g. the
 * mean kinetic energy over the block). VG_EINVAL if the strip is empty in
 * this block.
 */
VG_API vg_status vg_order_add_block(vg_order *o, double t, const double *counts, double monitor);

/** Number of blocks. */
VG_API size_t vg_order_n_blocks(const vg_order *o);
/** End time, f_1 (signed) and monitor of block @p i (NaN out of range). */
VG_API double vg_order_block_t(const vg_order *o, size_t i);
VG_API double vg_order_block_f1(const vg_order *o, size_t i);
VG_API double vg_order_block_monitor(const vg_order *o, size_t i);
/** Harmonics noise floor of block @p i alone (as noise_harm, for one block); NaN out of range.
 *  Uses the accumulator's work buffer, hence not const. */
VG_API double vg_order_block_noise(vg_order *o, size_t i);

/** Order parameter of the blocks first..n_blocks-1 summed together. */
typedef struct vg_order_result {
    double f1, f2, f3; /**< Signed f_q of the summed field. */
    double f1_abs;     /**< |f_1| of the summed field (= |<f_1>|). */
    double f1_err;     /**< Standard error of f_1 from batch means (up to VG_ORDER_BATCHES batches
                            of consecutive blocks); NaN if < 2 blocks. */
    double
        f1_block_abs;   /**< Mean over blocks of |f_1| per block (biased upwards by block noise). */
    double noise_floor; /**< max(noise_harm, noise_block): the floor used by the criteria. */
    double noise_harm;  /**< Harmonics estimate (see file comment), a lower bound. */
    double noise_block; /**< sqrt(2/pi) * f1_err: includes slow long-wavelength fluctuations. */
    double noise_poisson; /**< 1.128/sqrt(strip counts). */
    double snr;           /**< f1_abs / noise_floor. */
    double strip_counts;  /**< Counts summed over the strip and the blocks. */
    size_t n_blocks;      /**< Blocks used. */
} vg_order_result;

/** Fills @p r from blocks first.. (VG_ESTATE if none). */
VG_API vg_status vg_order_result_get(const vg_order *o, size_t first, vg_order_result *r);

/** Counts summed over blocks first.. (mx*my values). VG_ESTATE if none. */
VG_API vg_status vg_order_counts(const vg_order *o, size_t first, double *counts);

/**
 * MSER-@p batch truncation of a series of @p n values: returns in *trunc the
 * number of leading raw values to drop (a multiple of batch), searched over
 * truncations that leave at least 5 batches. VG_EINVAL if fewer than 6
 * batches. A trailing partial batch is ignored.
 */
VG_API vg_status vg_order_mser(const double *x, size_t n, size_t batch, size_t *trunc);

/** Verdict of the steady-state test on one series. */
typedef struct vg_order_steady_result {
    size_t trunc;   /**< Values to drop as transient (MSER-5). */
    int steady;     /**< 1 if the transient is over (see file comment). */
    double mean;    /**< Mean of the retained values. */
    double sem;     /**< Standard error of that mean (batch means of 5 values). */
    double drift_z; /**< |mean(1st half) - mean(2nd half)| / combined std error. */
} vg_order_steady_result;

/**
 * Steady-state test of one series (needs >= 20 values, else steady = 0 and
 * trunc = n): MSER-5 truncation in the first half and no drift (drift_z < 3)
 * between the halves of the retained part.
 */
VG_API vg_status vg_order_steady(const double *x, size_t n, vg_order_steady_result *r);

/*
 * Growth and damping rates of the q = 1 mode from a block series of f_1 (docs/stability.md,
 * "Rates measured in DSMC and MD"; src/order/rates.c).
 */

/** How a rate was measured. */
typedef enum vg_order_rate_kind {
    VG_RATE_NONE = 0,   /**< No estimate (see the functions for why). */
    VG_RATE_GROWTH = 1, /**< Exponential growth of |f_1| through a window of amplitudes. */
    VG_RATE_DAMPING = 2 /**< Decay of the autocorrelation of f_1 in a steady state. */
} vg_order_rate_kind;

/** A measured rate s (f_1 ~ exp(s t)). */
typedef struct vg_order_rate {
    vg_order_rate_kind kind;
    double s;      /**< Rate, 1/time unit of @p t. */
    double s_err;  /**< Standard error (NaN if it cannot be estimated). */
    double t0, t1; /**< Growth: times of the first and last block fitted; damping: the lag
                        window fitted. */
    size_t n_used; /**< Blocks (growth) or lags (damping) in the fit. */
} vg_order_rate;

/**
 * Growth: the first block with |f_1| >= @p f_hi ends the window; going back from the block
 * before it, the window takes every block with |f_1| >= @p k_noise x its noise (@p noise,
 * e.g. vg_order_block_noise) and the sign of f_1 at the end. ln|f_1| = a + s t is fitted by
 * least squares (GSL gsl_fit_linear; s_err from the residual scatter). kind NONE if |f_1|
 * never reaches f_hi or fewer than 4 blocks qualify. VG_EINVAL for bad arguments.
 */
VG_API vg_status vg_order_growth_rate(const double *t, const double *f1, const double *noise,
                                      size_t n, double f_hi, double k_noise, vg_order_rate *out);

/**
 * Damping: the normalised autocorrelation C(k) of the mean-free series @p f1 (n values
 * spaced by @p dt) is fitted as ln C = a + s k dt (s < 0) over the lags k = 1, 2, ... up to
 * the last before C first drops below @p c_min (0.15 is a good choice: the noise of C from
 * n values is about 1/sqrt(n)). s_err is the scatter of the same fit on the four quarters of
 * the series divided by 2 (NaN if a quarter has no estimate). kind NONE with fewer than 3
 * lags above c_min or n < 40. VG_EINVAL for bad arguments.
 */
VG_API vg_status vg_order_damping_rate(const double *f1, size_t n, double dt, double c_min,
                                       vg_order_rate *out);

#ifdef __cplusplus
}
#endif
#endif
