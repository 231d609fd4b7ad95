/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private interface of the sweep module: one particle engine behind a common face. */
#ifndef VG_SWEEP_IMPL_H
#define VG_SWEEP_IMPL_H

#include "vibrogas/sample.h"
#include "vibrogas/sweep.h"

typedef struct sweep_engine sweep_engine;

/* Creates the engine of case @p c (validated here). */
vg_status sweep_engine_new(const vg_sweep_case *c, sweep_engine **out);
void sweep_engine_free(sweep_engine *e);
/* Advances to time t in lambda_bar/v_b. */
vg_status sweep_engine_run_until(sweep_engine *e, double t);
/* Adds a snapshot of the current state to @p s. */
void sweep_engine_sample(sweep_engine *e, vg_sample *s);
/* Kinetic energy per particle (m v_b^2). */
double sweep_engine_ke(const sweep_engine *e);
/* Box in engine length units, lambda_bar in the same units, particle count. */
void sweep_engine_geometry(const sweep_engine *e, double *lx, double *ly, double *lambda, size_t *n);

#endif
