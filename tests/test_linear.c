/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Linearized hydrodynamics (vibrogas/linear.h): the zero crossing of the leading q = 1 rate
 * against the exact marginal curve (a second, independent solver), the stationary mode's
 * shape against the marginal eigenfunction, a uniform closed gas against the analytic
 * dispersion relation of linearized NS, convergence in the degree, and the reference values of
 * docs/stability.md (an independent implementation).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_poly.h>

#include "stability/linear_impl.h"
#include "vg_test.h"
#include "vibrogas/linear.h"
#include "vibrogas/refstate.h"
#include "vibrogas/stability.h"

static vg_linear *mk(double alpha, double xs, vg_stability_wall wall, vg_linear_power pw,
                     size_t points)
{
    vg_linear_params p = {alpha, VG_SONINE_FULL, xs, wall, pw, points};
    vg_linear *w = NULL;
    vg_status st = vg_linear_new(&p, &w);
    vg_test(st == VG_OK, "vg_linear_new(alpha %g, xi* %g, wall %d): %s", alpha, xs, (int)wall,
            st == VG_OK ? "ok" : vg_errmsg());
    return w;
}

static double lead(vg_linear *w, double delta, int q)
{
    vg_linear_mode m[4];
    size_t n = 0;
    if (vg_linear_spectrum(w, delta, q, 4, m, &n) != VG_OK || n == 0) {
        vg_test(0, "spectrum at Delta %g: %s", delta, vg_errmsg());
        return NAN;
    }
    return m[0].re_s;
}

/* The zero crossing of the leading q = 1 rate is the exact marginal point; the mode there is
 * stationary (real) and carries no flow. */
static void test_threshold_vs_marginal(void)
{
    static const struct {
        vg_stability_wall wall;
        double xs;
    } pts[] = {{VG_STABILITY_VIBRATING, 0.3},     {VG_STABILITY_VIBRATING, 0.5},
               {VG_STABILITY_VIBRATING, 1.02212}, {VG_STABILITY_VIBRATING, 2.0},
               {VG_STABILITY_THERMAL, 1.4},       {VG_STABILITY_THERMAL, 2.5}};
    for (size_t i = 0; i < sizeof pts / sizeof pts[0]; ++i) {
        vg_stability_point sp;
        vg_status st = vg_stability_point_eval(pts[i].wall, VG_STABILITY_EXACT, pts[i].xs, &sp);
        vg_test(st == VG_OK, "exact marginal point");
        vg_linear *w = mk(0.95, pts[i].xs, pts[i].wall, VG_LINEAR_POWER_P, 0);
        if (!w) continue;
        double d = NAN, slope = NAN;
        vg_linear_mode m;
        st = vg_linear_threshold(w, 1, &d, &slope, &m);
        vg_test(st == VG_OK, "threshold (wall %d, xi* %g): %s", (int)pts[i].wall, pts[i].xs,
                st == VG_OK ? "ok" : vg_errmsg());
        vg_test_rel(d, sp.delta_c, 1e-6, "wall %d xi* %g: Delta_lin = exact Delta_c",
                    (int)pts[i].wall, pts[i].xs);
        vg_test(m.im_s == 0.0 && !m.continuum, "wall %d xi* %g: the crossing mode is real",
                (int)pts[i].wall, pts[i].xs);
        vg_test(m.max_u_over_n < 1e-6, "wall %d xi* %g: no flow at the crossing (%.2e)",
                (int)pts[i].wall, pts[i].xs, m.max_u_over_n);
        vg_test(slope > 0.0, "wall %d xi* %g: growth rate increases with Delta", (int)pts[i].wall,
                pts[i].xs);
        vg_linear_free(w);
    }
    /* thermal wall below its threshold xi* tanh xi* = 1: no crossing */
    vg_linear *w = mk(0.95, 1.1, VG_STABILITY_THERMAL, VG_LINEAR_POWER_P, 0);
    if (w) {
        double d = 0.0;
        vg_status st = vg_linear_threshold(w, 1, &d, NULL, NULL);
        vg_test(st == VG_OK && isnan(d), "thermal wall at xi* = 1.1: no instability");
        vg_linear_free(w);
    }
}

/* At the threshold dT of the stationary mode is the marginal eigenfunction phi(xi). */
static void test_mode_shape(void)
{
    const double xs = 1.02212;
    vg_stability_point sp;
    vg_stability_point_eval(VG_STABILITY_VIBRATING, VG_STABILITY_EXACT, xs, &sp);
    vg_linear *w = mk(0.95, xs, VG_STABILITY_VIBRATING, VG_LINEAR_POWER_P, 0);
    if (!w) return;
    size_t np = vg_linear_nodes(w);
    double *buf = calloc(11 * np, sizeof *buf);
    double *xi = buf + 9 * np, *phi = buf + 10 * np;
    vg_linear_efun ef = {buf,          xi,           buf + np,     buf + 2 * np, buf + 3 * np,
                         buf + 4 * np, buf + 5 * np, buf + 6 * np, buf + 7 * np, buf + 8 * np};
    vg_linear_mode m;
    vg_status st = vg_linear_eigenfunction(w, sp.delta_c, 1, 1, &ef, &m);
    vg_test(st == VG_OK, "eigenfunction at the threshold: %s", st == VG_OK ? "ok" : vg_errmsg());
    if (st == VG_OK) {
        vg_test_abs(m.re_s, 0.0, 1e-10, "the mode at Delta_c is neutral");
        double lx = vg_linear_lx(w);
        vg_test_abs(ef.x[0], 0.0, 1e-12, "first node at x = 0");
        vg_test_rel(ef.x[np - 1], lx, 1e-12, "last node at x = L_x");
        int incr = 1;
        for (size_t j = 1; j < np; ++j)
            incr &= ef.x[j] > ef.x[j - 1] && xi[j] > xi[j - 1];
        vg_test(incr, "nodes in increasing x and xi");
        st = vg_stability_mode(VG_STABILITY_VIBRATING, xs, sp.k_c, np, xi, phi, NULL, NULL);
        vg_test(st == VG_OK, "marginal mode: %s", st == VG_OK ? "ok" : vg_errmsg());
        double e = vg_transport_e(0.95, VG_SONINE_FULL, 1.0, 1.0) / tanh(xs), T0 = e * e;
        double worst = 0.0, worst_n = 0.0, imax = 0.0;
        for (size_t j = 0; j < np; ++j) {
            double r = ef.T_re[j] / ef.T_re[np - 1];
            worst = fmax(worst, fabs(r - phi[j]));
            imax = fmax(imax, fabs(ef.T_im[j]) + fabs(ef.n_im[j]));
            /* dp = 0: dn / n = -dT / T, with n/n_bar, T/T_0R of the reference state and
             * T_0R = (e / tanh xi*)^2 (Eq. 2.20, m = v_b = 1) */
            double nr = vg_ref_n_over_nbar(xs, xi[j]), tr = vg_ref_T_over_T0(xs, xi[j]);
            worst_n = fmax(worst_n, fabs(ef.n_re[j] + nr * ef.T_re[j] / (T0 * tr)));
        }
        vg_test(worst < 1e-7, "dT / dT(L_x) = phi(xi) to %.1e", worst);
        vg_test(worst_n < 1e-7, "dn / n = -dT / T (no pressure perturbation) to %.1e", worst_n);
        vg_test(imax < 1e-9, "the neutral mode is real (%.1e)", imax);
    }
    free(buf);
    vg_linear_free(w);
}

/* Reference values from an independent implementation (docs/stability.md, check values). */
static void test_reference_values(void)
{
    vg_linear *w = mk(0.95, 1.0221200683, VG_STABILITY_VIBRATING, VG_LINEAR_POWER_P, 64);
    if (!w) return;
    vg_test_rel(vg_linear_lx(w), 10.0, 1e-9, "L_x = 10 lambda_bar at alpha 0.95, xi* 1.02212");
    vg_test_abs(lead(w, 2.0, 1), -0.025890, 5e-7, "s(Delta = 2.0)");
    vg_test_abs(lead(w, 2.9, 1), -0.000248, 5e-7, "s(Delta = 2.9)");
    vg_test_abs(lead(w, 3.5, 1), 0.006728, 5e-7, "s(Delta = 3.5)");
    double d, slope;
    vg_linear_threshold(w, 1, &d, &slope, NULL);
    vg_test_abs(d, 2.91604, 5e-6, "threshold 2.91604");
    vg_test_abs(slope, 0.0153, 5e-5, "ds/dDelta at the threshold");
    /* the P_xx wall condition: rates move by a few per cent, the threshold does not */
    vg_linear *wx = mk(0.95, 1.0221200683, VG_STABILITY_VIBRATING, VG_LINEAR_POWER_PXX, 64);
    if (wx) {
        double dx;
        vg_linear_threshold(wx, 1, &dx, NULL, NULL);
        vg_test_rel(dx, d, 1e-9, "P_xx wall condition: same threshold");
        double r = lead(wx, 2.0, 1) / lead(w, 2.0, 1);
        vg_test(fabs(r - 1.0) > 0.01 && fabs(r - 1.0) < 0.1,
                "P_xx wall condition changes s(2.0) by a few per cent (ratio %.4f)", r);
        vg_linear_free(wx);
    }
    vg_linear_free(w);
}

/* Convergence in the degree; every reported mode is an eigenvalue of a finer discretisation. */
static void test_convergence(void)
{
    static const struct {
        vg_stability_wall wall;
        double xs, delta;
    } cs[] = {{VG_STABILITY_VIBRATING, 1.02212, 2.5},
              {VG_STABILITY_THERMAL, 2.0, 0.5},
              {VG_STABILITY_VIBRATING, 3.0, 0.08}};
    for (size_t c = 0; c < sizeof cs / sizeof cs[0]; ++c) {
        vg_linear *fine = mk(0.9, cs[c].xs, cs[c].wall, VG_LINEAR_POWER_P, 160);
        vg_linear *dflt = mk(0.9, cs[c].xs, cs[c].wall, VG_LINEAR_POWER_P, 0);
        if (!fine || !dflt) {
            vg_linear_free(fine);
            vg_linear_free(dflt);
            continue;
        }
        for (int q = 1; q <= 3; ++q) {
            vg_linear_mode mf[12], md[6];
            size_t nf = 0, nd = 0;
            vg_linear_spectrum(fine, cs[c].delta, q, 12, mf, &nf);
            vg_linear_spectrum(dflt, cs[c].delta, q, 6, md, &nd);
            vg_test(nd >= 3, "xi* %g q %d: at least 3 entries at the default degree (%zu)",
                    cs[c].xs, q, nd);
            double worst = 0.0;
            for (size_t i = 0; i < nd; ++i) {
                if (md[i].continuum) continue;
                double best = INFINITY;
                for (size_t j = 0; j < nf; ++j)
                    best = fmin(best, hypot(md[i].re_s - mf[j].re_s, md[i].im_s - mf[j].im_s));
                worst = fmax(worst, best / (hypot(md[i].re_s, md[i].im_s) + 1e-3));
            }
            vg_test(worst < 1e-6,
                    "xi* %g q %d: every mode at the default degree is one at N = 160 (%.1e)",
                    cs[c].xs, q, worst);
            vg_test_rel(md[0].re_s, mf[0].re_s, 1e-8, "xi* %g q %d: leading rate converged",
                        cs[c].xs, q);
        }
        vg_linear_free(fine);
        vg_linear_free(dflt);
    }
}

/* ---- uniform closed gas: analytic modes of linearized NS ---------------------------------- */

typedef struct uni {
    double n, T;
} uni;

static void uni_base(void *ctx, double s, double out[5])
{
    const uni *u = ctx;
    (void)s;
    out[0] = 1.0;
    out[1] = u->n;
    out[2] = u->T;
    out[3] = out[4] = 0.0;
}

/*
 * Modes cos(K x) (dn, dT, du_y), sin(K x) (du_x), K = j pi / L, satisfy every boundary
 * condition of the closed box; with kt^2 = K^2 + k^2 and W = K U + k V: shear
 * s = -eta kt^2 / n (j >= 1), and the eigenvalues of
 *   s N = -n W,  n s Th = -p W - kt^2 (kappa Th + mu N),  n s W = kt^2 (T N + n Th - eta W).
 */
static size_t uni_analytic(const uni *u, double sigma, double ks, double ms, double es, double L,
                           double k, size_t jmax, double *re, double *im)
{
    double eta0 = sqrt(u->T / VG_PI) / (2.0 * sigma), eta = es * eta0, kap = ks * 4.0 * eta0;
    double mu = ms * u->T * 4.0 * eta0 / u->n, n = u->n, T = u->T, p = n * T;
    size_t c = 0;
    for (size_t j = 0; j <= jmax; ++j) {
        double K = (double)j * VG_PI / L, kt2 = K * K + k * k;
        if (j > 0) {
            re[c] = -eta * kt2 / n;
            im[c++] = 0.0;
        }
        /* M (rows N, Th, W) */
        double a[3][3] = {{0.0, 0.0, -n},
                          {-kt2 * mu / n, -kt2 * kap / n, -p / n},
                          {kt2 * T / n, kt2, -eta * kt2 / n}};
        double tr = a[0][0] + a[1][1] + a[2][2];
        double m2 = a[0][0] * a[1][1] - a[0][1] * a[1][0] + a[0][0] * a[2][2] - a[0][2] * a[2][0] +
                    a[1][1] * a[2][2] - a[1][2] * a[2][1];
        double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
                     a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                     a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
        double coef[4] = {-det, m2, -tr, 1.0}, z[6];
        gsl_poly_complex_workspace *ws = gsl_poly_complex_workspace_alloc(4);
        gsl_poly_complex_solve(coef, 4, ws, z);
        gsl_poly_complex_workspace_free(ws);
        for (int r = 0; r < 3; ++r) {
            if (z[2 * r + 1] < 0.0) continue; /* one of each pair */
            re[c] = z[2 * r];
            im[c++] = z[2 * r + 1];
        }
    }
    return c;
}

static void test_uniform_gas(void)
{
    uni u = {1.0, 1.0};
    const double sigma = 1.0 / (2.0 * sqrt(2.0)), L = 10.0, k = VG_PI / 20.0;
    const double ks = 1.1, ms = 0.2, es = 1.05;
    lin_problem pb = {.S = L,
                      .base = uni_base,
                      .ctx = &u,
                      .p = 1.0,
                      .sigma = sigma,
                      .v_b = 1.0,
                      .kappa_s = ks,
                      .mu_s = ms,
                      .eta_s = es,
                      .zeta_s = 0.0,
                      .wall = LIN_WALL_ADIABATIC,
                      .power = VG_LINEAR_POWER_P};
    lin_disc *hi = lin_disc_new(&pb, 48), *lo = lin_disc_new(&pb, 37);
    vg_test(hi && lo, "uniform gas discretisations");
    if (!hi || !lo) {
        lin_disc_free(hi);
        lin_disc_free(lo);
        return;
    }
    double eta = es * sqrt(1.0 / VG_PI) / (2.0 * sigma);
    double edge = -(1.0 / eta) * (1.0 - ms / ks);
    vg_linear_mode m[10];
    size_t nm = 0;
    vg_status st = lin_spectrum(hi, lo, k, edge, edge, 10, m, &nm);
    vg_test(st == VG_OK && nm == 10, "uniform gas spectrum (%zu entries)", nm);
    double are[64], aim[64];
    size_t na = uni_analytic(&u, sigma, ks, ms, es, L, k, 12, are, aim);
    size_t checked = 0;
    for (size_t i = 0; i < nm; ++i) {
        if (m[i].continuum) {
            vg_test_rel(m[i].re_s, edge, 1e-15, "continuum entry at -(p/eta)(1 - mu*/kappa*)");
            continue;
        }
        double best = INFINITY;
        for (size_t j = 0; j < na; ++j)
            best = fmin(best, hypot(m[i].re_s - are[j], m[i].im_s - aim[j]));
        vg_test(best <= 1e-8 * fmax(1.0, hypot(m[i].re_s, m[i].im_s)),
                "uniform gas: s = %.10f%+.10fi is an analytic mode (off by %.1e)", m[i].re_s,
                m[i].im_s, best);
        ++checked;
    }
    /* and no analytic mode above the lowest reported one is missing */
    double lowest = m[nm - 1].re_s;
    for (size_t j = 0; j < na; ++j) {
        if (are[j] <= lowest + 1e-9) continue;
        int found = 0;
        for (size_t i = 0; i < nm; ++i)
            found |= hypot(m[i].re_s - are[j], m[i].im_s - aim[j]) <= 1e-8;
        vg_test(found, "uniform gas: analytic mode %.8f%+.8fi is reported", are[j], aim[j]);
    }
    vg_test(checked >= 8, "uniform gas: %zu modes checked", checked);
    lin_disc_free(hi);
    lin_disc_free(lo);
}

static void test_bad_input(void)
{
    vg_linear *w = NULL;
    vg_linear_params p = {0.95, VG_SONINE_FULL, 0.0, VG_STABILITY_VIBRATING, 0, 0};
    vg_test(vg_linear_new(&p, &w) == VG_EINVAL && !w, "xi* = 0 refused");
    p.xi_star = 1.0;
    p.points = 8;
    vg_test(vg_linear_new(&p, &w) == VG_EINVAL && !w, "8 points refused");
    p.points = 0;
    p.alpha = 1.0;
    vg_test(vg_linear_new(&p, &w) == VG_EINVAL && !w, "alpha = 1 refused");
    p.alpha = 0.2;
    vg_test(vg_linear_new(&p, &w) == VG_EINVAL && !w, "a(alpha) < 0 refused");
    p.alpha = 0.95;
    vg_test(vg_linear_new(&p, &w) == VG_OK, "valid parameters accepted");
    vg_linear_mode m[2];
    size_t n = 5;
    vg_test(vg_linear_spectrum(w, 0.0, 1, 2, m, &n) == VG_EINVAL && n == 0, "Delta = 0 refused");
    vg_test(vg_linear_spectrum(w, 1.0, 0, 2, m, &n) == VG_EINVAL, "q = 0 refused");
    vg_linear_free(w);
}

int main(void)
{
    test_threshold_vs_marginal();
    test_mode_shape();
    test_reference_values();
    test_convergence();
    test_uniform_gas();
    test_bad_input();
    return vg_test_summary("test_linear");
}
