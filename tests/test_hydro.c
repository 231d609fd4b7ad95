/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Hydrostatic 2D states (vibrogas/hydro.h): the discrete 1D state against the closed form
 * (Eqs. 2.14, 2.19, 2.20), particle number along the branches, the branch point against the
 * exact marginal curve (an independent shooting solver), the pitchfork's |f1|^2 law at two
 * resolutions, super- and subcritical cases with their folds and the stability exchange, and
 * grid convergence of the fold.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "vg_test.h"
#include "vibrogas/hydro.h"
#include "vibrogas/refstate.h"
#include "vibrogas/stability.h"
#include "vibrogas/transport.h"

static vg_hydro *mk(double xi, vg_stability_wall wall, size_t nx, size_t ny, double bx, double by)
{
    vg_hydro_params p = vg_hydro_params_default();
    p.xi_star = xi;
    p.wall = wall;
    p.nx = nx;
    p.ny = ny;
    p.stretch_x = bx;
    p.stretch_y = by;
    vg_hydro *h = NULL;
    vg_status st = vg_hydro_new(&p, &h);
    vg_test(st == VG_OK, "vg_hydro_new(xi* %g, wall %d, %zu x %zu): %s", xi, (int)wall, nx, ny,
            st == VG_OK ? "ok" : vg_errmsg());
    return h;
}

/* The discrete 1D state: theta, L and p against the closed form. */
static void check_1d(double xi, vg_stability_wall wall)
{
    vg_hydro *h = mk(xi, wall, 48, 12, 2.0, 0.0);
    if (!h) return;
    const double *x = vg_hydro_xnodes(h), *u = vg_hydro_u(h);
    const double sh = sinh(xi), ch = cosh(xi), s2 = 2.0 * xi + sinh(2.0 * xi);
    const double c0 = wall == VG_STABILITY_VIBRATING ? sh * sh : ch * ch;
    double err = 0.0;
    for (size_t j = 0; j < 12; ++j)
        for (size_t i = 0; i < 48; ++i) {
            double z = vg_ref_xi_of_x(xi, x[i]), c = cosh(xi - z), th = c * c / c0;
            double t = pow(u[j * 48 + i], 2.0 / 3.0);
            if (fabs(t / th - 1.0) > err) err = fabs(t / th - 1.0);
        }
    vg_test(err < 1e-6, "1D state xi* %g wall %d: max |theta/theta_R - 1| = %.2e < 1e-6", xi,
            (int)wall, err);
    vg_test_rel(vg_hydro_L(h), s2 / (4.0 * c0), 1e-6, "L of the 1D state (xi* %g, wall %d)", xi,
                (int)wall);
    vg_hydro_obs o;
    vg_test(vg_hydro_observe(h, &o) == VG_OK, "observe the 1D state");
    /* Eq. 2.19 with T_0R = (e/tanh xi*)^2 (Eq. 2.20) or T_w = 1 */
    double e = vg_transport_e(0.95, VG_SONINE_FULL, 1.0, 1.0);
    double t0 = wall == VG_STABILITY_VIBRATING ? e * e / (tanh(xi) * tanh(xi)) : 1.0;
    vg_test_rel(o.p, t0 * s2 / (4.0 * xi * ch * ch), 1e-6, "p/n_bar of the 1D state (Eq. 2.19)");
    vg_test_rel(o.max_n_over_nbar, s2 / (4.0 * xi), 1e-6,
                "max n/n_bar = (2 xi* + sinh 2 xi*)/(4 xi*) at x = L_x");
    vg_test_abs(o.f1, 0.0, 1e-10, "|f1| of the 1D state");
    vg_test_rel(vg_hydro_L(h) * vg_hydro_mean_inv_theta(h), xi, 1e-10,
                "particle number: L mean(1/theta) = xi*");
    vg_hydro_free(h);
}

typedef struct rec {
    vg_hydro_obs o[400];
    int branch[400], kind[400];
    size_t n;
    double worst_number; /* largest |L mean(1/theta) / xi* - 1| */
    double xi;
} rec;

static int rec_fn(void *ctx, int branch, vg_hydro_kind kind, const vg_hydro_obs *o,
                  const vg_hydro *h)
{
    rec *r = ctx;
    if (r->n < 400) {
        r->o[r->n] = *o;
        r->branch[r->n] = branch;
        r->kind[r->n] = (int)kind;
        r->n++;
    }
    double m = vg_hydro_L(h) * vg_hydro_mean_inv_theta(h) / r->xi - 1.0;
    if (fabs(m) > r->worst_number) r->worst_number = fabs(m);
    return 0;
}

static rec *run(vg_hydro *h, double xi, double dmin, double dmax, double nmax, vg_hydro_summary *sm)
{
    rec *r = calloc(1, sizeof *r);
    r->xi = xi;
    vg_hydro_cont c = vg_hydro_cont_default(dmin, dmax);
    c.points_1d = 5;
    c.max_points = 120;
    c.max_n_over_nbar = nmax;
    vg_status st = vg_hydro_bifurcation(h, &c, rec_fn, r, sm);
    vg_test(st == VG_OK, "bifurcation (xi* %g): %s", xi, st == VG_OK ? "ok" : vg_errmsg());
    return r;
}

static void check_branch_point(double xi, vg_stability_wall wall, size_t nx, double bx)
{
    vg_stability_point sp;
    vg_test(vg_stability_point_eval(wall, VG_STABILITY_EXACT, xi, &sp) == VG_OK,
            "exact marginal point xi* %g", xi);
    /* the q = 1 mode is confined near x = L_x when Delta_c is small: refine there */
    vg_hydro *h = mk(xi, wall, nx, 40, bx, 1.5);
    if (!h) return;
    vg_hydro_summary sm;
    rec *r = run(h, xi, 0.8 * sp.delta_c, 1.2 * sp.delta_c, 20.0, &sm);
    vg_test_rel(sm.delta_branch, sp.delta_c, 1e-4,
                "branch point = exact marginal Delta_c (xi* %g, wall %d)", xi, (int)wall);
    vg_test(r->worst_number < 1e-10, "particle number on every state to 1e-10 (%.1e)",
            r->worst_number);
    free(r);
    vg_hydro_free(h);
}

/* Supercritical at xi* = 0.5: |f1|^2 linear in Delta - Delta_b, the slope grid-independent. */
static void check_pitchfork(void)
{
    double slope[2];
    for (int g = 0; g < 2; ++g) {
        size_t nx = g ? 56 : 36, ny = g ? 48 : 32;
        vg_hydro *h = mk(0.5, VG_STABILITY_VIBRATING, nx, ny, 2.0, 1.5);
        if (!h) return;
        vg_hydro_summary sm;
        rec *r = run(h, 0.5, 5.0, 7.0, 3.0, &sm);
        vg_test_int(sm.subcritical, 0, "xi* = 0.5 vibrating is supercritical (grid %zu)", nx);
        slope[g] = sm.f1sq_slope;
        /* the first states of branch 1: f1^2/(Delta - Delta_b) constant to 3 % */
        double q[3] = {NAN, NAN, NAN};
        size_t k = 0;
        for (size_t i = 0; i < r->n && k < 3; ++i)
            if (r->branch[i] == 1 && r->kind[i] == VG_HYDRO_REGULAR)
                q[k++] = r->o[i].f1 * r->o[i].f1 / (r->o[i].delta - sm.delta_branch);
        vg_test(k == 3 && fabs(q[2] / q[0] - 1.0) < 0.03,
                "|f1|^2 / (Delta - Delta_b) constant near the branch point: %g, %g, %g", q[0], q[1],
                q[2]);
        int stable = 1;
        for (size_t i = 0; i < r->n; ++i)
            if (r->branch[i] == 1 && r->kind[i] == VG_HYDRO_REGULAR && r->o[i].n_unstable != 0)
                stable = 0;
        vg_test(stable, "the supercritical branch is stable");
        free(r);
        vg_hydro_free(h);
    }
    vg_test_rel(slope[1], slope[0], 0.01, "d|f1|^2/dDelta at two resolutions (%g, %g)", slope[0],
                slope[1]);
    vg_test(slope[0] > 0.0, "slope positive (supercritical)");
}

/* Subcritical: the branch leaves toward smaller Delta, unstable, and turns at a fold where it
 * becomes stable; the fold converges with the grid. */
static void check_subcritical(double xi, vg_stability_wall wall, double dmin, double dmax)
{
    double fold[2];
    for (int g = 0; g < 2; ++g) {
        size_t nx = g ? 96 : 64, ny = g ? 72 : 48;
        vg_hydro *h = mk(xi, wall, nx, ny, 3.0, 2.0);
        if (!h) return;
        vg_hydro_summary sm;
        rec *r = run(h, xi, dmin, dmax, 60.0, &sm);
        vg_test_int(sm.subcritical, 1, "xi* %g wall %d is subcritical", xi, (int)wall);
        vg_test(sm.f1sq_slope < 0.0, "d|f1|^2/dDelta < 0 (%g)", sm.f1sq_slope);
        vg_test(isfinite(sm.delta_fold) && sm.delta_fold < sm.delta_branch,
                "fold %g below the branch point %g", sm.delta_fold, sm.delta_branch);
        fold[g] = sm.delta_fold;
        int before = 1, after = 1, seen = 0;
        for (size_t i = 0; i < r->n; ++i) {
            if (r->branch[i] != 1) continue;
            if (r->kind[i] == VG_HYDRO_FOLD) seen = 1;
            if (r->kind[i] != VG_HYDRO_REGULAR) continue;
            if (!seen && r->o[i].n_unstable != 1) before = 0;
            if (seen && r->o[i].n_unstable != 0) after = 0;
        }
        vg_test(seen && before && after,
                "one unstable mode between branch point and fold, none beyond (xi* %g)", xi);
        free(r);
        vg_hydro_free(h);
    }
    vg_test_rel(fold[1], fold[0], 1e-3, "fold at two resolutions (%g, %g)", fold[0], fold[1]);
}

static void check_errors(void)
{
    vg_hydro_params p = vg_hydro_params_default();
    vg_hydro *h = NULL;
    p.xi_star = 6.0;
    vg_test(vg_hydro_new(&p, &h) == VG_EINVAL && !h, "xi* = 6 refused");
    p.xi_star = 1.0;
    p.nx = 4;
    vg_test(vg_hydro_new(&p, &h) == VG_EINVAL, "4 nodes refused");
    p.nx = 16;
    p.alpha = 0.2;
    vg_test(vg_hydro_new(&p, &h) == VG_EINVAL, "a(alpha) <= 0 refused");
    p.alpha = 0.95;
    p.stretch_x = -1.0;
    vg_test(vg_hydro_new(&p, &h) == VG_EINVAL, "negative stretch refused");
    p.stretch_x = 2.0;
    p.ny = 16;
    vg_test(vg_hydro_new(&p, &h) == VG_OK, "valid parameters");
    vg_hydro_cont c = vg_hydro_cont_default(3.0, 2.0);
    vg_hydro_summary sm;
    vg_test(vg_hydro_bifurcation(h, &c, NULL, NULL, &sm) == VG_EINVAL, "empty Delta range");
    vg_test(vg_hydro_solve(h, -1.0) == VG_EINVAL, "Delta < 0 refused");
    vg_hydro_free(h);
}

int main(void)
{
    check_1d(1.0221, VG_STABILITY_VIBRATING);
    check_1d(0.5, VG_STABILITY_VIBRATING);
    check_1d(1.5, VG_STABILITY_THERMAL);
    check_branch_point(0.5, VG_STABILITY_VIBRATING, 40, 2.0);
    check_branch_point(1.0221, VG_STABILITY_VIBRATING, 40, 2.0);
    check_branch_point(2.0, VG_STABILITY_VIBRATING, 80, 3.0);
    check_branch_point(1.5, VG_STABILITY_THERMAL, 40, 2.0);
    check_branch_point(2.5, VG_STABILITY_THERMAL, 80, 3.0);
    check_pitchfork();
    check_subcritical(1.5, VG_STABILITY_VIBRATING, 1.2, 2.0);
    check_subcritical(2.0, VG_STABILITY_THERMAL, 0.5, 0.9);
    check_errors();
    return vg_test_summary("test_hydro");
}
