/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The effective NS box (docs/stability.md 9) of closed-form profiles: the NS reference state
 * gives back its own xi*, length and exact threshold; the part of an NS box beyond a cut gives
 * back the whole box (its wall behind the cut) and the whole box's threshold rescaled; a
 * perturbed layer next to the wall outside the window changes nothing; bad input is refused. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "vg_test.h"
#include "vibrogas/effective.h"
#include "vibrogas/refstate.h"

#define M 400

static double n_[M], T_[M], r_[M];

/* The NS box of xi' (sawtooth: T0 = (e/tanh xi')^2; thermal: T0 = 1) in lambda_bar' units,
 * sampled at the bin centres of [cut L', L']; n normalised to its mean over the bins. Returns
 * the mean (n_bar of the cut box over n_bar'). */
static double profile(vg_stability_wall wall, double alpha, double xi1, double cut)
{
    const double e = vg_transport_e(alpha, VG_SONINE_FULL, 1.0, 1.0);
    const double t0 = wall == VG_STABILITY_THERMAL ? 1.0 : pow(e / tanh(xi1), 2.0);
    double s = 0.0;
    for (int i = 0; i < M; ++i) {
        const double xr = cut + (1.0 - cut) * (i + 0.5) / M; /* x / L' */
        const double xi = vg_ref_xi_of_x(xi1, xr);
        n_[i] = vg_ref_n_over_nbar(xi1, xi);
        T_[i] = t0 * vg_ref_T_over_T0(xi1, xi);
        r_[i] = 1.0;
        s += n_[i];
    }
    s /= M;
    for (int i = 0; i < M; ++i)
        n_[i] /= s;
    return s;
}

static double exact(vg_stability_wall wall, double xi)
{
    vg_stability_point sp;
    if (vg_stability_point_eval(wall, VG_STABILITY_EXACT, xi, &sp) != VG_OK) return NAN;
    return sp.delta_c;
}

int main(void)
{
    vg_effective_input in = {.alpha = 0.95,
                             .sonine = VG_SONINE_FULL,
                             .wall = VG_STABILITY_VIBRATING,
                             .m = M,
                             .n = n_,
                             .T = T_,
                             .tx_ty = r_};
    const double a95 = vg_transport_a(0.95, VG_SONINE_FULL);
    vg_effective r;

    /* 1. The reference state of the paper's main box: its own xi*, L_x and 2.916 (closed form
     *    and exact marginal point; the midpoint sums over 400 bins err by ~1e-6). */
    const double xi1 = 1.0221;
    profile(VG_STABILITY_VIBRATING, 0.95, xi1, 0.0);
    in.lx = xi1 / sqrt(a95);
    vg_test(vg_effective_eval(&in, &r) == VG_OK, "NS profile: evaluated");
    vg_test_rel(r.xi_star, xi1, 1e-12, "NS profile: xi* = sqrt(a) L_x");
    vg_test_rel(r.xi_eff, xi1, 2e-5, "NS profile: xi_eff = xi* (%.8f)", r.xi_eff);
    vg_test_rel(r.lx_eff, in.lx, 2e-5, "NS profile: L_eff = L_x (%.6f)", r.lx_eff);
    vg_test_abs(r.x_wall, 0.0, 2e-4, "NS profile: wall at x = 0 (%.2e)", r.x_wall);
    vg_test_rel(r.delta_exact, 2.9161124, 1e-6, "NS profile: exact Delta_c(1.0221) = 2.9161124");
    vg_test_rel(r.delta_pred, r.delta_exact, 1e-4, "NS profile: Delta_pred = Delta_exact (%.6f)",
                r.delta_pred);
    vg_test(r.fit_rms < 1e-5, "NS profile: sqrt T = A cosh u exactly (rms %.1e)", r.fit_rms);
    vg_test(r.n_dev_max < 1e-5, "NS profile: n = n_R (max dev %.1e)", r.n_dev_max);
    vg_test_rel(r.tx_ty_bulk, 1.0, 1e-14, "NS profile: T_x/T_y = 1");
    vg_test_int((long long)r.n_fit, 240, "window 0.4:1 holds 240 of 400 bins");
    vg_test_rel(r.amp,
                sqrt(pow(vg_transport_e(0.95, VG_SONINE_FULL, 1, 1) / tanh(xi1), 2)) / cosh(xi1),
                2e-5, "NS profile: A = sqrt(T_0R) / cosh xi* (Eq. 2.14, 2.20)");

    /* 2. The part x > 0.15 L' of an NS box of xi' = 1.3: the effective box is the whole box. */
    const double xi2 = 1.3, cut = 0.15, l2 = xi2 / sqrt(a95);
    const double nb = profile(VG_STABILITY_VIBRATING, 0.95, xi2, cut);
    in.lx = (1.0 - cut) * l2 * nb;
    vg_test(vg_effective_eval(&in, &r) == VG_OK, "cut box: evaluated");
    vg_test_rel(r.xi_star, sqrt(a95) * in.lx, 1e-12, "cut box: xi* of the cut box");
    vg_test(r.xi_star < xi2 - 0.05, "cut box: its own xi* (%.4f) is well below 1.3", r.xi_star);
    vg_test_rel(r.xi_eff, xi2, 2e-5, "cut box: xi_eff = 1.3 (%.8f)", r.xi_eff);
    vg_test_rel(r.lx_eff, l2 * nb, 2e-5, "cut box: L_eff = the whole box (%.6f)", r.lx_eff);
    vg_test_rel(r.x_wall, -cut * l2 * nb, 2e-4, "cut box: wall at -0.15 L' (%.6f)", r.x_wall);
    vg_test_rel(r.delta_pred, exact(VG_STABILITY_VIBRATING, xi2) / (1.0 - cut), 1e-4,
                "cut box: Delta_pred = Delta_c(1.3) L'/L (%.6f)", r.delta_pred);
    /* The density shape of an NS bulk is that of its own xi* whatever the wall: only the
     * temperature level tells the cut box from a whole one. */
    vg_test(r.n_dev_max < 1e-5, "cut box: n = the closed form of its own xi* (%.1e)", r.n_dev_max);

    /* 3. A layer next to the wall, outside the window, leaves the effective box alone. */
    profile(VG_STABILITY_VIBRATING, 0.95, xi1, 0.0);
    in.lx = xi1 / sqrt(a95);
    for (int i = 0; i < M / 5; ++i) {
        T_[i] *= 0.7 + 0.3 * (i + 0.5) / (M / 5);
        r_[i] = 2.0;
    }
    vg_test(vg_effective_eval(&in, &r) == VG_OK, "layer: evaluated");
    vg_test_rel(r.xi_eff, xi1, 2e-5, "layer at x < 0.2 L_x: xi_eff = xi* (%.8f)", r.xi_eff);
    vg_test_rel(r.tx_ty_bulk, 1.0, 1e-14, "layer: T_x/T_y of the window only");
    in.lo = 0.0;
    in.hi = 1.0;
    vg_test(vg_effective_eval(&in, &r) == VG_OK && fabs(r.xi_eff - xi1) > 1e-3 && r.fit_rms > 1e-3,
            "window 0:1 sees the layer (xi_eff %.4f, rms %.1e)", r.xi_eff, r.fit_rms);
    in.lo = in.hi = 0.0;

    /* 4. Thermal wall (T_w = 1), xi* = 1.5 above the thermal threshold 1.1997. */
    in.wall = VG_STABILITY_THERMAL;
    profile(VG_STABILITY_THERMAL, 0.95, 1.5, 0.0);
    in.lx = 1.5 / sqrt(a95);
    vg_test(vg_effective_eval(&in, &r) == VG_OK, "thermal: evaluated");
    vg_test_rel(r.xi_eff, 1.5, 2e-5, "thermal: xi_eff = 1.5 (%.8f)", r.xi_eff);
    vg_test_rel(r.delta_pred, exact(VG_STABILITY_THERMAL, 1.5), 1e-4, "thermal: Delta_pred (%.4f)",
                r.delta_pred);
    for (int i = 0; i < M; ++i)
        T_[i] = 4.0;
    vg_test(vg_effective_eval(&in, &r) == VG_OK && isnan(r.xi_eff) && isnan(r.delta_pred),
            "thermal: a bulk hotter than the wall has no effective box (NaN)");
    in.wall = VG_STABILITY_VIBRATING;

    /* 5. Bad input. */
    profile(VG_STABILITY_VIBRATING, 0.95, xi1, 0.0);
    in.lx = xi1 / sqrt(a95);
    vg_effective_input b = in;
    b.alpha = 1.0;
    vg_test(vg_effective_eval(&b, &r) == VG_EINVAL, "alpha = 1 refused");
    b = in;
    b.alpha = 0.2;
    vg_test(vg_effective_eval(&b, &r) == VG_EINVAL, "alpha below alpha_c (a < 0) refused");
    b = in;
    b.m = 4;
    vg_test(vg_effective_eval(&b, &r) == VG_EINVAL, "4 bins refused");
    b = in;
    b.lo = 0.6;
    b.hi = 0.5;
    vg_test(vg_effective_eval(&b, &r) == VG_EINVAL, "window 0.6:0.5 refused");
    b.lo = 0.999;
    b.hi = 1.0;
    vg_test(vg_effective_eval(&b, &r) == VG_EINVAL, "window with fewer than 3 bins refused");
    b = in;
    b.lx = -1.0;
    vg_test(vg_effective_eval(&b, &r) == VG_EINVAL, "L_x < 0 refused");
    n_[7] = 0.0;
    vg_test(vg_effective_eval(&in, &r) == VG_EINVAL, "an empty bin refused");
    n_[7] = 1.0;
    T_[9] = NAN;
    vg_test(vg_effective_eval(&in, &r) == VG_EINVAL, "a NaN temperature refused");
    return vg_test_summary("test_effective");
}
