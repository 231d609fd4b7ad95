/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The effective Navier-Stokes box of a measured 1D state (docs/stability.md 9): the bulk's
 * sqrt T = A cosh u fixes the wall of an NS box with the same bulk; its exact marginal point,
 * rescaled to the real box, predicts the threshold.
 */
#include <math.h>
#include <stdlib.h>

#include "vibrogas/effective.h"
#include "vibrogas/refstate.h"

#define EFF_LO 0.4
#define EFF_HI 1.0

/* The NS box whose bulk is sqrt T = amp cosh u, with bulk pressure p (p / n_bar): its xi*, its
 * length in lambda_bar and its exact marginal Delta_c in the real box's units. */
static void eff_box(const vg_effective_input *in, double sa, double e, double amp, double p,
                    double *xi, double *lx_eff, double *delta_eff, double *delta_pred)
{
    double u = NAN;
    if (amp > 0.0) {
        if (in->wall == VG_STABILITY_THERMAL)
            u = amp < 1.0 ? acosh(1.0 / amp) : NAN;
        else
            u = asinh(e / amp);
    }
    *xi = u;
    *lx_eff = *delta_eff = *delta_pred = NAN;
    if (!(u > 0.0) || !(u <= 20.0)) return;
    *lx_eff = amp * amp * (2.0 * u + sinh(2.0 * u)) / (4.0 * sa * p);
    vg_stability_point sp;
    if (vg_stability_point_eval(in->wall, VG_STABILITY_EXACT, u, &sp) == VG_OK &&
        sp.kase != VG_STABILITY_NONE) {
        *delta_eff = sp.delta_c;
        *delta_pred = sp.delta_c * *lx_eff / in->lx;
    }
}

vg_status vg_effective_eval(const vg_effective_input *in, vg_effective *out)
{
    if (!in || !out) return VG_FAIL(VG_EINVAL, "effective: NULL argument");
    const double nan = NAN;
    *out = (vg_effective){.xi_star = nan,
                          .amp = nan,
                          .amp_err = nan,
                          .fit_rms = nan,
                          .pressure = nan,
                          .xi_eff = nan,
                          .xi_eff_err = nan,
                          .lx_eff = nan,
                          .x_wall = nan,
                          .delta_exact = nan,
                          .delta_eff = nan,
                          .delta_pred = nan,
                          .delta_pred_err = nan,
                          .n_dev_max = nan,
                          .tx_ty_bulk = nan};
    if (!(in->alpha > 0.0 && in->alpha < 1.0))
        return VG_FAIL(VG_EINVAL, "effective: alpha = %g is not in (0, 1)", in->alpha);
    if (in->wall != VG_STABILITY_VIBRATING && in->wall != VG_STABILITY_THERMAL)
        return VG_FAIL(VG_EINVAL, "effective: bad wall");
    const double a = vg_transport_a(in->alpha, in->sonine);
    if (!(a > 0.0)) return VG_FAIL(VG_EINVAL, "effective: a(alpha = %g) <= 0", in->alpha);
    if (!(in->lx > 0.0 && isfinite(in->lx)))
        return VG_FAIL(VG_EINVAL, "effective: L_x = %g must be positive", in->lx);
    if (in->m < 8 || !in->n || !in->T)
        return VG_FAIL(VG_EINVAL, "effective: need at least 8 bins with n and T");
    double lo = in->lo, hi = in->hi;
    if (lo == 0.0 && hi == 0.0) lo = EFF_LO, hi = EFF_HI;
    if (!(lo >= 0.0 && lo < hi && hi <= 1.0))
        return VG_FAIL(VG_EINVAL, "effective: window %g:%g is not inside [0, 1]", lo, hi);
    const size_t m = in->m;
    double nsum = 0.0;
    for (size_t i = 0; i < m; ++i) {
        if (!(in->n[i] > 0.0 && isfinite(in->n[i]) && in->T[i] > 0.0 && isfinite(in->T[i])))
            return VG_FAIL(VG_EINVAL, "effective: bin %zu has n = %g, T = %g", i, in->n[i],
                           in->T[i]);
        nsum += in->n[i];
    }
    const double sa = sqrt(a), dx = in->lx / (double)m, nbar = nsum / (double)m;
    const double xi_star = sa * in->lx;
    out->xi_star = xi_star;

    /* u at the bin centres, from the elastic wall: sqrt(a) int n/n_bar dx (midpoint sums). */
    double *u = malloc(m * sizeof *u);
    if (!u) return VG_FAIL(VG_ENOMEM, "effective: out of memory");
    double acc = 0.0;
    for (size_t k = m; k-- > 0;) {
        const double nk = in->n[k] / nbar;
        u[k] = sa * dx * (acc + 0.5 * nk);
        acc += nk;
    }

    double sc = 0.0, cc = 0.0, psum = 0.0, wsum = 0.0, twsum = 0.0, dev = 0.0;
    size_t nf = 0;
    for (size_t i = 0; i < m; ++i) {
        const double xr = ((double)i + 0.5) / (double)m;
        if (xr < lo || xr > hi) continue;
        const double c = cosh(u[i]), s = sqrt(in->T[i]), ni = in->n[i] / nbar;
        sc += s * c;
        cc += c * c;
        psum += ni * in->T[i];
        ++nf;
        const double nr = vg_ref_n_over_nbar(xi_star, vg_ref_xi_of_x(xi_star, xr));
        if (isfinite(nr) && fabs(ni / nr - 1.0) > dev) dev = fabs(ni / nr - 1.0);
        if (in->tx_ty && isfinite(in->tx_ty[i])) {
            wsum += ni;
            twsum += ni * in->tx_ty[i];
        }
    }
    if (nf < 3) {
        free(u);
        return VG_FAIL(VG_EINVAL, "effective: window %g:%g holds %zu bins (need 3)", lo, hi, nf);
    }
    const double amp = sc / cc, p = psum / (double)nf;
    double r2 = 0.0, rel2 = 0.0;
    for (size_t i = 0; i < m; ++i) {
        const double xr = ((double)i + 0.5) / (double)m;
        if (xr < lo || xr > hi) continue;
        const double s = sqrt(in->T[i]), r = s - amp * cosh(u[i]);
        r2 += r * r;
        rel2 += (r / s) * (r / s);
    }
    free(u);
    out->n_fit = nf;
    out->amp = amp;
    out->amp_err = sqrt(r2 / (double)(nf - 1) / cc);
    out->fit_rms = sqrt(rel2 / (double)nf);
    out->pressure = p;
    out->n_dev_max = dev;
    out->tx_ty_bulk = wsum > 0.0 ? twsum / wsum : nan;
    vg_stability_point sp;
    if (vg_stability_point_eval(in->wall, VG_STABILITY_EXACT, xi_star, &sp) == VG_OK &&
        sp.kase != VG_STABILITY_NONE)
        out->delta_exact = sp.delta_c;

    const double e = vg_transport_e(in->alpha, in->sonine, 1.0, 1.0);
    eff_box(in, sa, e, amp, p, &out->xi_eff, &out->lx_eff, &out->delta_eff, &out->delta_pred);
    out->x_wall = in->lx - out->lx_eff;
    double xp, xm, lp, lm, dp, dm, pp, pm;
    eff_box(in, sa, e, amp + out->amp_err, p, &xp, &lp, &dp, &pp);
    eff_box(in, sa, e, amp - out->amp_err, p, &xm, &lm, &dm, &pm);
    out->xi_eff_err = 0.5 * fabs(xp - xm);
    out->delta_pred_err = 0.5 * fabs(pp - pm);
    return VG_OK;
}
