/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file walls.h
 * Wall rules shared by the DSMC and MD engines (docs/theory.md, docs/dsmc.md, docs/md.md).
 *
 * The driving wall sits at x = 0: a zero-amplitude sawtooth wall of speed v_b
 * (v_x' = 2 v_b - v_x, v_y unchanged) or a thermal wall at T_w (outgoing
 * velocity drawn from the flux-weighted half-Maxwellian). The walls at x = L_x,
 * y = 0 and y = L_y are specular. A periodic box has no walls.
 */
#ifndef VIBROGAS_WALLS_H
#define VIBROGAS_WALLS_H

#include <stdint.h>

#include "vibrogas/core.h"
#include "vibrogas/rng.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Kind of energy-injecting wall at x = 0. */
typedef enum vg_wall_kind {
    VG_WALL_SAWTOOTH = 0, /**< Zero-amplitude sawtooth wall of speed v_b (the paper's). */
    VG_WALL_THERMAL = 1,  /**< Thermal wall at temperature T_w. */
    VG_WALL_PERIODIC = 2  /**< No wall: fully periodic box (simulations only). */
} vg_wall_kind;

/** Name of a wall kind ("sawtooth", "thermal", "periodic"); "vibrating" is accepted by the parser
 * as sawtooth. */
VG_API const char *vg_wall_kind_name(vg_wall_kind kind);

/** The driving wall. */
typedef struct vg_wall_config {
    vg_wall_kind kind; /**< Default VG_WALL_SAWTOOTH. */
    double v_b;        /**< Sawtooth speed (velocity unit). Default 1. */
    double t_wall;     /**< Thermal-wall temperature (m v^2 units). Default 1. */
} vg_wall_config;

/** Default: sawtooth wall with v_b = 1, t_wall = 1. */
VG_API vg_wall_config vg_wall_config_default(void);

/** Validates a wall config (v_b > 0, t_wall > 0, finite). */
VG_API vg_status vg_wall_config_check(const vg_wall_config *w);

/** What the driving wall delivered: sums since the ledger was zeroed. */
typedef struct vg_wall_ledger {
    double energy;   /**< Kinetic energy delivered, sum of (m/2)(|v'|^2 - |v|^2). */
    double momentum; /**< Normal momentum delivered, sum of m (v_x' - v_x). */
    uint64_t hits;   /**< Number of particle-wall collisions. */
} vg_wall_ledger;

/**
 * Applies the driving-wall rule to a particle of mass @p m that reaches x = 0
 * with *vx < 0, and books the energy and momentum in @p ledger (may be NULL).
 * Sawtooth: deterministic, @p rng unused (may be NULL). Thermal: draws three
 * words-worth from @p rng. The outgoing *vx is > 0.
 */
VG_API void vg_wall_drive(const vg_wall_config *w, double m, double *vx, double *vy, vg_rng *rng,
                          vg_wall_ledger *ledger);

/** Sum of two ledgers into @p acc (for per-thread ledgers combined in fixed order). */
VG_API void vg_wall_ledger_add(vg_wall_ledger *acc, const vg_wall_ledger *part);

#ifdef __cplusplus
}
#endif
#endif
