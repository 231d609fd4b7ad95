/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Helpers shared by the sweep and paper commands. */
#ifndef VIBROGAS_CLI_SWEEP_H
#define VIBROGAS_CLI_SWEEP_H

#include <stdio.h>

#include "cli.h"
#include "vibrogas/sweep.h"

/* Human-readable table of a sweep and its Delta_c estimates. */
void cli_sweep_print(FILE *fp, const vg_sweep_summary *s);
/* Progress line on stderr for vg_sweep_plan.monitor (ctx: a cli_sweep_progress_ctx), redrawn in
 * place; cases done of total, running cases, the last case, elapsed time and an ETA from the
 * mean time per finished case (which the cases deeper in the clustered regime exceed). */
typedef struct cli_sweep_progress_ctx {
    const char *label; /* e.g. the series name; NULL for none */
    int shown;         /* set once a line was drawn (finish it with cli_sweep_progress_end) */
} cli_sweep_progress_ctx;
void cli_sweep_progress(const vg_sweep_progress *p, void *ctx);
/* Ends a progress line drawn by cli_sweep_progress (a newline), if any. */
void cli_sweep_progress_end(cli_sweep_progress_ctx *c);
/* DIR/run.json of a sweep plan. */
vg_status cli_sweep_write_runjson(const cli_ctx *ctx, const char *dir, const vg_sweep_plan *p,
                                  double xi);

#endif
