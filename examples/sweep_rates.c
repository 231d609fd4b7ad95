/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * A small DSMC sweep in Delta with the measured q = 1 rate of every case (alpha = 0.8,
 * L_x = 5 lambda_bar, exact NS threshold 2.69): below the threshold the rate is a damping
 * rate (autocorrelation of f1), above it a growth rate from the reference state; the plan
 * also reports |f1| and the zero of the fitted rate (docs/stability.md 8). Exit status 1 if
 * the rate is not negative at Delta = 1 and positive at Delta = 5.
 */
#include <stdio.h>

#include <vibrogas/vibrogas.h>

int main(void)
{
    vg_sweep_plan p = vg_sweep_plan_default();
    p.base.alpha = 0.8;
    p.base.lx = 5.0;
    p.base.ppc = 20.0;
    p.base.t_block = 2.0;
    p.base.t_max = 800.0;
    p.base.init_refstate = 1;
    p.base.stop_f1 = 0.1;
    p.base.rates = 1;
    static const double deltas[] = {1.0, 5.0};
    p.deltas = deltas;
    p.n_deltas = 2;
    p.seed = 3;
    vg_sweep_summary *s;
    if (vg_sweep_plan_run(&p, &s) != VG_OK) {
        fprintf(stderr, "error: %s\n", vg_errmsg());
        return 1;
    }
    for (size_t i = 0; i < s->n_points; ++i)
        printf("Delta %.1f: |f1| = %.3f, rate %+.4f v_b/lambda_bar (%s)\n", s->points[i].delta,
               s->points[i].f1, s->rate[i],
               s->results[i].rate.kind == VG_RATE_GROWTH ? "growth" : "damping");
    int ok = s->n_points == 2 && s->rate[0] < 0.0 && s->rate[1] > 0.0;
    vg_sweep_summary_free(s);
    return ok ? 0 : 1;
}
