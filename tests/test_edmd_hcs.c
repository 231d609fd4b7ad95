/* SPDX-License-Identifier: GPL-3.0-or-later */
/* MD homogeneous cooling: Haff's law with the first-Sonine cooling rate and the Enskog factor. */
#include <math.h>
#include <stdlib.h>

#include "vg_test.h"
#include "vibrogas/edmd.h"
#include "vibrogas/transport.h"

/*
 * Homogeneous cooling state at nu = 0.01, alpha = 0.9 (periodic box, N = 20000, L = 1253
 * sigma = 45 mean free paths). Theory: dT/dt = -zeta T with zeta = zeta*(alpha) chi nu0,
 * nu0 = 2 sqrt(pi) n sigma sqrt(T/m) (docs/theory.md), zeta* from the first Sonine
 * approximation (vg_transport_eval: (1 - alpha^2)(1 + 3 a2/16)/2) and chi = (1 - 7 nu/16) /
 * (1 - nu)^2 (Henderson's contact value). Then 1/sqrt(T) grows linearly in time with slope
 * zeta* chi sqrt(pi) n sigma / sqrt(m). The slope is fitted between 3 collisions per disk
 * (the Maxwellian start has relaxed to a2(alpha)) and T = T0/9 (about 23 collisions per disk,
 * before any clustering: the shear and clustering instabilities need many more collisions
 * to grow at this alpha and box size). Expected statistical error of the slope ~0.3 %
 * (about 2.3e5 collisions); tolerance 2 % (the issue's).
 */
int main(void)
{
    gsl_set_error_handler_off();
    const double nu = 0.01, alpha = 0.9;
    const size_t n = 20000;
    vg_edmd_config c = vg_edmd_config_default();
    c.wall.kind = VG_WALL_PERIODIC;
    c.alpha = alpha;
    c.n_particles = n;
    c.lx = c.ly = sqrt(n * VG_PI / (4.0 * nu));
    c.seed = 2024;
    vg_edmd *s = NULL;
    vg_test_int(vg_edmd_new(&c, &s), VG_OK, "new");
    if (!s) return vg_test_summary("test_edmd_hcs");
    vg_transport tr;
    vg_test_int(vg_transport_eval(alpha, VG_SONINE_FULL, &tr), VG_OK, "transport at alpha = 0.9");
    double nbar = n / (c.lx * c.ly);
    double chi = (1.0 - 7.0 * nu / 16.0) / ((1.0 - nu) * (1.0 - nu));
    double slope_th = tr.zeta_star * chi * sqrt(VG_PI) * nbar;
    double t0 = vg_edmd_kinetic_energy(s) / (n - 1.0);
    /* least squares of y = 1/sqrt(T) on t */
    double sw = 0, st = 0, sy = 0, stt = 0, sty = 0;
    vg_status rc = VG_OK;
    for (double t = 0; rc == VG_OK; t += 2.0) {
        rc = vg_edmd_run_until(s, t);
        double T = vg_edmd_kinetic_energy(s) / (n - 1.0);
        double per_disk = 2.0 * vg_edmd_stats_get(s).collisions / (double)n;
        if (T < t0 / 9.0) break;
        if (per_disk < 3.0) continue;
        double y = 1.0 / sqrt(T);
        sw += 1;
        st += t;
        sy += y;
        stt += t * t;
        sty += t * y;
    }
    vg_test_int(rc, VG_OK, "cooling run");
    double slope = (sw * sty - st * sy) / (sw * stt - st * st);
    vg_test(sw > 100, "%g samples in the fit window", sw);
    /* The issue asks for 2 %; the statistical error of this fit is about 0.3 %, and the
     * Enskog factor itself is a 1.6 % effect at nu = 0.01, so 1 % is used: it would fail
     * without chi (the no-chi prediction is checked to be outside the band below). */
    vg_test_rel(slope, slope_th, 0.01,
                "d(1/sqrt T)/dt vs zeta*(alpha) chi sqrt(pi) n (Haff's law with Enskog factor)");
    vg_test(fabs(slope / (slope_th / chi) - 1.0) > 0.01,
            "the run distinguishes the Enskog factor (no-chi prediction off by %.2f %%)",
            100.0 * fabs(slope / (slope_th / chi) - 1.0));
    vg_log(VG_LOG_INFO, "slope %.6g, theory %.6g (ratio %.4f), without chi %.6g", slope, slope_th,
           slope / slope_th, slope_th / chi);
    vg_edmd_free(s);
    return vg_test_summary("test_edmd_hcs");
}
