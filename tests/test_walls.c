/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Driving-wall rules: sawtooth identity Q = v_b * momentum flux, thermal-wall flux distribution. */
#include <math.h>

#include "vg_test.h"
#include "vibrogas/rng.h"
#include "vibrogas/walls.h"

int main(void)
{
    gsl_set_error_handler_off();
    vg_wall_config w = vg_wall_config_default();
    vg_test_int(w.kind, VG_WALL_SAWTOOTH, "default wall is the sawtooth");
    vg_test_int(vg_wall_config_check(&w), VG_OK, "default wall is valid");
    w.v_b = -0.3;
    vg_test_int(vg_wall_config_check(&w), VG_EINVAL, "negative v_b rejected");
    w.v_b = NAN;
    vg_test_int(vg_wall_config_check(&w), VG_EINVAL, "NaN v_b rejected");

    /* Sawtooth (docs/dsmc.md): v_x' = 2 v_b - v_x, v_y unchanged, and for every single
     * hit the energy gain equals v_b times the momentum transfer, so the ledger ratio is v_b
     * to rounding. v_b = 0.731 and m = 1.37 are arbitrary non-trivial values. */
    w.kind = VG_WALL_SAWTOOTH;
    w.v_b = 0.731;
    const double m = 1.37;
    vg_rng rng;
    vg_rng_init(&rng, 77, 0);
    vg_wall_ledger led = {0};
    int rule_ok = 1, out_ok = 1;
    for (int i = 0; i < 10000; ++i) {
        double vx = -fabs(vg_rng_normal(&rng)) * 2.1, vy = vg_rng_normal(&rng);
        double vx0 = vx, vy0 = vy;
        vg_wall_drive(&w, m, &vx, &vy, NULL, &led);
        rule_ok &= vx == 2 * w.v_b - vx0 && vy == vy0;
        out_ok &= vx > w.v_b;
    }
    vg_test(rule_ok, "sawtooth rule v_x' = 2 v_b - v_x, v_y kept");
    vg_test(out_ok, "outgoing particle is faster than the wall");
    vg_test_int((long long)led.hits, 10000, "ledger counts hits");
    vg_test_rel(led.energy / led.momentum, w.v_b, 1e-13, "energy / momentum delivered = v_b");

    /* Thermal wall at T_w = 2.3: flux-weighted half-Maxwellian. For m = 1.37,
     * <v_x> = sqrt(pi T/(2m)), <v_x^2> = 2T/m, <v_y> = 0, <v_y^2> = T/m (closed forms of
     * p(v_x) ~ v_x exp(-m v_x^2 / 2T)). Tolerance: 5 standard errors of the mean. */
    w.kind = VG_WALL_THERMAL;
    w.t_wall = 2.3;
    vg_test_int(vg_wall_config_check(&w), VG_OK, "thermal wall valid");
    const int n = 400000;
    double sx = 0, sxx = 0, sy = 0, syy = 0;
    int positive = 1;
    vg_wall_ledger tl = {0};
    for (int i = 0; i < n; ++i) {
        double vx = -0.5, vy = 0.25;
        vg_wall_drive(&w, m, &vx, &vy, &rng, &tl);
        positive &= vx > 0;
        sx += vx;
        sxx += vx * vx;
        sy += vy;
        syy += vy * vy;
    }
    const double T = w.t_wall, s2x = 2 * T / m, mx = sqrt(VG_PI * T / (2 * m));
    vg_test(positive, "thermal wall sends particles into the box");
    vg_test_abs(sx / n, mx, 5 * sqrt((s2x - mx * mx) / n), "thermal <v_x> = sqrt(pi T / 2m)");
    vg_test_abs(sxx / n, s2x, 5 * sqrt(8 * T * T / (m * m) - s2x * s2x) / sqrt(n),
                "thermal <v_x^2> = 2T/m"); /* <v_x^4> = 8 T^2/m^2 */
    vg_test_abs(sy / n, 0.0, 5 * sqrt(T / m / n), "thermal <v_y> = 0");
    vg_test_abs(syy / n, T / m, 5 * sqrt(2.0 / n) * T / m, "thermal <v_y^2> = T/m");
    /* Energy booked = sum of (m/2)(|v'|^2 - |v|^2) with |v|^2 = 0.3125 before each hit. */
    vg_test_rel(tl.energy, 0.5 * m * (sxx + syy) - n * 0.5 * m * 0.3125, 1e-9,
                "thermal ledger energy matches the velocities drawn");
    return vg_test_summary("test_walls");
}
