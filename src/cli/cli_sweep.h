/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Helpers shared by the sweep and paper commands. */
#ifndef VIBROGAS_CLI_SWEEP_H
#define VIBROGAS_CLI_SWEEP_H

#include <stdio.h>

#include "vibrogas/sweep.h"

/* Lx giving xi_x* = xi: lambda_bar units (DSMC) or sigma at area fraction nu (MD). NaN if a <= 0.
 */
double cli_sweep_lx_for_xi(int engine, double alpha, double xi, double nu);
/* Human-readable table of a sweep and its Delta_c estimates. */
void cli_sweep_print(FILE *fp, const vg_sweep_summary *s);
/* DIR/run.json of a sweep plan. */
vg_status cli_sweep_write_runjson(const char *dir, const vg_sweep_plan *p, double xi);

#endif
