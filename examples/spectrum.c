/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Growth rates of the linearized hydrodynamics: the leading q = 1 rate of the paper's DSMC box
 * (alpha = 0.95, L_x = 10 lambda_bar) at a few aspect ratios, and its zero crossing, which is
 * the exact marginal point of the stationary problem.
 */
#include <math.h>
#include <stdio.h>

#include <vibrogas/vibrogas.h>

int main(void)
{
    double a = vg_transport_a(0.95, VG_SONINE_FULL);
    vg_linear_params p = {.alpha = 0.95,
                          .sonine = VG_SONINE_FULL,
                          .xi_star = 10.0 * sqrt(a), /* L_x = 10 lambda_bar */
                          .wall = VG_STABILITY_VIBRATING,
                          .power = VG_LINEAR_POWER_P,
                          .points = 0}; /* default degree */
    vg_linear *w;
    if (vg_linear_new(&p, &w) != VG_OK) {
        fprintf(stderr, "error: %s\n", vg_errmsg());
        return 1;
    }
    const double deltas[] = {1.5, 2.5, 3.5};
    for (int i = 0; i < 3; ++i) {
        vg_linear_mode m[2];
        size_t n;
        if (vg_linear_spectrum(w, deltas[i], 1, 2, m, &n) != VG_OK) {
            fprintf(stderr, "error: %s\n", vg_errmsg());
            vg_linear_free(w);
            return 1;
        }
        printf("Delta %.1f: s1 = %+.6f (flow %.3f), s2 = %+.6f%+.6fi\n", deltas[i], m[0].re_s,
               m[0].max_u_over_n, m[1].re_s, m[1].im_s);
    }
    double d, slope;
    vg_stability_point sp;
    if (vg_linear_threshold(w, 1, &d, &slope, NULL) != VG_OK ||
        vg_stability_point_eval(VG_STABILITY_VIBRATING, VG_STABILITY_EXACT, p.xi_star, &sp) !=
            VG_OK) {
        fprintf(stderr, "error: %s\n", vg_errmsg());
        vg_linear_free(w);
        return 1;
    }
    printf("Delta_lin = %.6f (exact marginal %.6f), ds/dDelta = %.5f\n", d, sp.delta_c, slope);
    vg_linear_free(w);
    return 0;
}
