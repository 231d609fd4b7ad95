/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Minimal use of the installed library: transport coefficients and the exact marginal point. */
#include <stdio.h>

#include <vibrogas/vibrogas.h>

int main(void)
{
    vg_transport t;
    vg_stability_point p;
    if (vg_transport_eval(0.95, VG_SONINE_FULL, &t) != VG_OK ||
        vg_stability_point_eval(VG_STABILITY_VIBRATING, VG_STABILITY_EXACT, 1.015, &p) != VG_OK) {
        fprintf(stderr, "error: %s\n", vg_errmsg());
        return 1;
    }
    printf("a(0.95) = %.6e, Delta_c(1.015) = %.4f (libvibrogas %s)\n", t.a, p.delta_c,
           vg_version());
    return 0;
}
