/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Measured q = 1 rates of sweep cases (vg_sweep_case.rates): a DSMC case from the reference
 * state above the threshold grows through |f1| = 0.1 and stops there; one below it gives a
 * damping rate; rates and block series survive the result file; the plan fits Delta_lin.
 * The case: alpha = 0.8, L_x = 5 lambda_bar (xi* = 1.090, exact NS Delta_c = 2.69), 5 particles
 * per cell.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "vg_test.h"
#include "vibrogas/io.h"
#include "vibrogas/sweep.h"

static vg_sweep_case base(void)
{
    vg_sweep_case c = vg_sweep_case_default();
    c.alpha = 0.8;
    c.lx = 5.0;
    c.ppc = 5.0;
    c.t_block = 2.0;
    c.init_refstate = 1;
    c.stop_f1 = 0.1;
    c.rates = 1;
    c.series = 1;
    c.seed = 7;
    return c;
}

int main(void)
{
    gsl_set_error_handler_off();
    const char *dir = vg_test_tmpdir("sweep_rates");
    char d1[1024], d2[1024];
    snprintf(d1, sizeof d1, "%s/grow", dir);
    snprintf(d2, sizeof d2, "%s/damp", dir);
    vg_io_mkdir_p(d1);
    vg_io_mkdir_p(d2);

    /* Delta = 5: about twice the threshold; the mode grows within a few hundred time units */
    vg_sweep_case g = base();
    g.delta = 5.0;
    g.t_max = 1500.0;
    vg_sweep_result r;
    vg_test_int(vg_sweep_run_case(&g, d1, &r), VG_OK, "growth case runs");
    vg_test(r.rate.kind == VG_RATE_GROWTH && r.rate.s > 0.0 && r.rate.n_used >= 4,
            "growth rate measured and positive (%.4g over %zu blocks)", r.rate.s, r.rate.n_used);
    vg_test(r.t_end < g.t_max, "the case stopped once |f1| reached 0.1 (t = %g)", r.t_end);
    vg_test(r.n_series == (size_t)llround(r.t_end / g.t_block), "one series entry per block");
    int last3 = r.n_series >= 3;
    for (size_t i = r.n_series - 3; last3 && i < r.n_series; ++i)
        last3 = fabs(r.series[r.n_series + i]) >= 0.1;
    vg_test(last3, "the last three blocks have |f1| >= 0.1");
    vg_test(r.rate.t1 < r.t_end && r.rate.t0 < r.rate.t1, "fit window before the stop");
    /* read back from the result file: same rate, same series */
    vg_sweep_case g2 = g;
    g2.resume = 1;
    vg_sweep_result rb;
    vg_test_int(vg_sweep_run_case(&g2, d1, &rb), VG_OK, "growth case read back");
    vg_test(rb.rate.kind == r.rate.kind && rb.rate.s == r.rate.s && rb.rate.s_err == r.rate.s_err,
            "rate read back bit for bit");
    vg_test(rb.n_series == r.n_series && rb.series &&
                !memcmp(rb.series, r.series, 3 * r.n_series * sizeof *r.series),
            "series read back bit for bit");
    free(rb.series);
    free(r.series);

    /* Delta = 1: far below the threshold; the autocorrelation of f1 decays */
    vg_sweep_case dm = base();
    dm.delta = 1.0;
    dm.ppc = 20.0;
    dm.t_max = 800.0;
    vg_test_int(vg_sweep_run_case(&dm, d2, &r), VG_OK, "damping case runs");
    vg_test(r.rate.kind == VG_RATE_DAMPING && r.rate.s < 0.0,
            "damping rate measured and negative (%.4g)", r.rate.s);
    vg_test(r.t_end == dm.t_max, "a damping case runs to t_max");
    free(r.series);

    /* the plan: rates per Delta, zero crossing inside [1, 5] */
    char d3[1024];
    snprintf(d3, sizeof d3, "%s/plan", dir);
    vg_sweep_plan p = vg_sweep_plan_default();
    p.base = base();
    p.base.series = 0;
    p.base.ppc = 20.0;
    p.base.t_max = 800.0;
    static const double ds[3] = {1.0, 3.0, 5.0};
    p.deltas = ds;
    p.n_deltas = 3;
    p.n_seeds = 2;
    p.dir = d3;
    vg_sweep_summary *s = NULL;
    vg_test_int(vg_sweep_plan_run(&p, &s), VG_OK, "plan with rates runs");
    if (s) {
        /* a damping fit of one short run can fail (its autocorrelation stays above c_min
         * within the noise); the plan averages the seeds that gave one */
        vg_test(s->n_points == 3 && s->n_rate[0] >= 1 && s->n_rate[2] >= 1,
                "Delta = 1 and 5 gave a rate (%d and %d of 2 seeds)", s->n_rate[0], s->n_rate[2]);
        vg_test(s->rate[0] < 0.0 && s->rate[2] > 0.0, "rate negative at 1, positive at 5");
        vg_test(s->rate_kind[0] == VG_RATE_DAMPING && s->rate_kind[2] == VG_RATE_GROWTH,
                "damping at 1, growth at 5");
        vg_test(!s->lin.found || (s->lin.value > 1.0 && s->lin.value < 5.0),
                "a zero, if found, lies inside the data (%g)", s->lin.value);
        vg_sweep_summary_free(s);
    }
    char f[1200];
    snprintf(f, sizeof f, "%s/rates.csv", d3);
    char *txt = vg_test_slurp(f, NULL);
    vg_test(txt && !strncmp(txt, "delta,rate,rate_err,n_rate,n_seeds,kind\n", 40),
            "rates.csv header");
    free(txt);
    /* progress on a terminal (script(1) gives the command a pty), and --quiet */
    if (vg_test_run("command -v script >/dev/null 2>&1", NULL, 0) == 0) {
        static char out[1 << 16];
        char cmd[4096];
        for (int q = 0; q < 2; ++q) {
            snprintf(cmd, sizeof cmd,
                     "script -qec \"'%s' sweep --alpha 0.8 --lx 5 --delta 1:2:1 --t-max 40 "
                     "--t-block 10 --ppc 5 --force %s -o '%s/progress'\" /dev/null 2>&1",
                     VG_CLI, q ? "--quiet" : "", dir);
            vg_test_int(vg_test_run(cmd, out, sizeof out), 0, "sweep on a terminal%s exits 0",
                        q ? " with --quiet" : "");
            int shown = strstr(out, "2/2 cases done, 0 running") != NULL;
            vg_test(q ? !shown : shown, "progress line %s", q ? "silenced by --quiet" : "shown");
        }
    }
    return vg_test_summary("test_sweep_rates");
}
