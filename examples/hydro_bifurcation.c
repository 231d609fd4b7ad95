/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Hydrostatic states past the instability: the bifurcation diagram of the 2D hydrostatic
 * problem at xi_x* = 1.5 (vibrating wall), where the nonuniform branch is subcritical. Prints
 * the branch point (which is the exact marginal point), the fold (the smallest aspect ratio
 * with a nonuniform state) and a few states of the branch; exits 1 if the branch point
 * misses the exact marginal curve or the branch is not subcritical.
 */
#include <math.h>
#include <stdio.h>

#include <vibrogas/vibrogas.h>

static int show(void *ctx, int branch, vg_hydro_kind kind, const vg_hydro_obs *o, const vg_hydro *h)
{
    (void)h;
    int *count = ctx;
    if (branch == 1 && (kind != VG_HYDRO_REGULAR || (*count)++ % 5 == 0))
        printf("  %-12s Delta %.5f  |f1| %.3f  max n/n_bar %6.2f  %s\n",
               kind == VG_HYDRO_FOLD ? "fold" : "state", o->delta, o->f1, o->max_n_over_nbar,
               o->n_unstable == 0 ? "stable" : (o->n_unstable > 0 ? "unstable" : ""));
    return 0;
}

int main(void)
{
    vg_hydro_params p = vg_hydro_params_default(); /* alpha 0.95, vibrating wall */
    p.xi_star = 1.5;
    p.nx = 48;
    p.ny = 32;
    p.stretch_x = 3.0;
    p.stretch_y = 2.0;
    vg_hydro *h;
    if (vg_hydro_new(&p, &h) != VG_OK) {
        fprintf(stderr, "error: %s\n", vg_errmsg());
        return 1;
    }
    vg_hydro_cont c = vg_hydro_cont_default(1.3, 1.8);
    c.points_1d = 3;
    c.max_n_over_nbar = 30.0;
    vg_hydro_summary sm;
    int count = 0;
    vg_stability_point sp;
    if (vg_hydro_bifurcation(h, &c, show, &count, &sm) != VG_OK ||
        vg_stability_point_eval(VG_STABILITY_VIBRATING, VG_STABILITY_EXACT, 1.5, &sp) != VG_OK) {
        fprintf(stderr, "error: %s\n", vg_errmsg());
        vg_hydro_free(h);
        return 1;
    }
    printf("branch point %.5f (exact marginal %.5f), %s, fold at Delta %.4f (|f1| %.3f)\n",
           sm.delta_branch, sp.delta_c, sm.subcritical ? "subcritical" : "supercritical",
           sm.delta_fold, sm.f1_fold);
    vg_hydro_free(h);
    return fabs(sm.delta_branch / sp.delta_c - 1.0) < 1e-4 && sm.subcritical == 1 ? 0 : 1;
}
