/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Hydrostatic states of the Enskog gas (vibrogas/hydro.h, docs/hydro.md 7): the discrete 1D
 * state against the shooting solution of the same equations (vg_dense1d_solve, a second
 * method), the particle number, the dilute limit of the branch point (the exact marginal
 * curve), grid convergence of the dense branch point and the bound of the cluster's density.
 */
#include <math.h>
#include <stdlib.h>

#include "vg_test.h"
#include "vibrogas/hydro.h"
#include "vibrogas/refstate.h"
#include "vibrogas/stability.h"
#include "vibrogas/transport.h"

static vg_hydro *mk(double alpha, double lx, double nu, size_t nx, size_t ny)
{
    vg_hydro_params p = vg_hydro_params_default();
    p.alpha = alpha;
    p.xi_star = sqrt(vg_transport_a(alpha, VG_SONINE_FULL)) * lx;
    p.enskog_nu = nu;
    p.nx = nx;
    p.ny = ny;
    vg_hydro *h = NULL;
    vg_status st = vg_hydro_new(&p, &h);
    vg_test(st == VG_OK, "vg_hydro_new(alpha %g, L_x %g, nu %g): %s", alpha, lx, nu,
            st == VG_OK ? "ok" : vg_errmsg());
    return h;
}

/* The discrete 1D state against the shooting solution on 4001 points (linear interpolation
 * error below 1e-8 there). */
static void check_1d(double alpha, double lx, double nu)
{
    vg_hydro *h = mk(alpha, lx, nu, 64, 8);
    if (!h) return;
    enum { M = 4001 };
    double *T = malloc(M * sizeof *T), *n = malloc(M * sizeof *n);
    double *nn = malloc(vg_hydro_size(h) * sizeof *nn);
    vg_dense1d_params dp = {alpha, lx, nu, VG_SONINE_FULL};
    vg_dense1d s;
    vg_test(vg_dense1d_solve(&dp, M, T, n, &s) == VG_OK, "shooting solves");
    vg_test(vg_hydro_n_over_nbar(h, nn) == VG_OK, "n on the nodes");
    const double *x = vg_hydro_xnodes(h), *u = vg_hydro_u(h);
    double et = 0.0, en = 0.0;
    for (size_t i = 0; i < 64; ++i) {
        const double f = x[i] * (M - 1);
        const size_t k = f >= M - 1 ? M - 2 : (size_t)f;
        const double w = f - (double)k;
        const double ts = (1 - w) * T[k] + w * T[k + 1], ns = (1 - w) * n[k] + w * n[k + 1];
        const double th = pow(u[3 * 64 + i], 2.0 / 3.0) * vg_hydro_tscale(h);
        et = fmax(et, fabs(th / ts - 1.0));
        en = fmax(en, fabs(nn[3 * 64 + i] / ns - 1.0));
    }
    vg_test(et < 2e-6 && en < 2e-6,
            "alpha %g nu %g: 1D state = shooting (max rel. error T %.1e, n %.1e < 2e-6)", alpha, nu,
            et, en);
    vg_hydro_obs o;
    vg_test(vg_hydro_observe(h, &o) == VG_OK, "observe");
    vg_test_rel(o.p, s.p, 2e-6, "alpha %g nu %g: pressure = shooting", alpha, nu);
    vg_test_rel(o.max_n_over_nbar, n[M - 1], 2e-6, "max n/n_bar = shooting n(L_x)");
    /* Particle number: the mean of n over bins that tile the box. */
    double nb[40 * 4], sum = 0.0;
    vg_test(vg_hydro_bins(h, 40, 4, nb, NULL) == VG_OK, "bins");
    for (size_t b = 0; b < 160; ++b)
        sum += nb[b];
    vg_test_rel(sum / 160.0, 1.0, 1e-5, "alpha %g nu %g: mean n over the bins = n_bar", alpha, nu);
    free(T);
    free(n);
    free(nn);
    vg_hydro_free(h);
}

typedef struct rec {
    double f1_prev, nmax;
    int monotone, n1;
} rec;

static int rec_fn(void *ctx, int branch, vg_hydro_kind kind, const vg_hydro_obs *o,
                  const vg_hydro *h)
{
    (void)kind;
    (void)h;
    rec *r = ctx;
    if (branch == 1) {
        if (o->f1 < r->f1_prev) r->monotone = 0;
        r->f1_prev = o->f1;
        r->nmax = fmax(r->nmax, o->max_n_over_nbar);
        r->n1++;
    }
    return 0;
}

static double branch_point(double alpha, double lx, double nu, size_t nx, size_t ny, double dmin,
                           double dmax, rec *r)
{
    vg_hydro *h = mk(alpha, lx, nu, nx, ny);
    if (!h) return NAN;
    vg_hydro_cont c = vg_hydro_cont_default(dmin, dmax);
    c.points_1d = 3;
    c.max_points = r ? 60 : 2;
    c.max_n_over_nbar = 0.78 / nu;
    vg_hydro_summary sm;
    vg_status st = vg_hydro_bifurcation(h, &c, r ? rec_fn : NULL, r, &sm);
    vg_test(st == VG_OK, "bifurcation (nu %g, %zu x %zu): %s", nu, nx, ny,
            st == VG_OK ? "ok" : vg_errmsg());
    vg_hydro_free(h);
    return sm.delta_branch;
}

int main(void)
{
    gsl_set_error_handler_off();
    check_1d(0.925, 3.6518932, 0.0533715);
    check_1d(0.9, 6.0, 0.3);

    /* nu -> 0: the exact marginal point of the dilute eigenproblem (Eq. 3.12). */
    {
        const double alpha = 0.95, lx = 10.0, xs = sqrt(vg_transport_a(alpha, VG_SONINE_FULL)) * lx;
        vg_stability_point sp;
        vg_stability_point_eval(VG_STABILITY_VIBRATING, VG_STABILITY_EXACT, xs, &sp);
        double db = branch_point(alpha, lx, 1e-9, 48, 40, 0.8 * sp.delta_c, 1.2 * sp.delta_c, NULL);
        vg_test_rel(db, sp.delta_c, 1e-4, "nu = 1e-9: branch point = exact Delta_c %g", sp.delta_c);
    }
    /* The box of the dense validation runs (docs/hydro.md 7): the branch point converges with
     * the grid, and the cluster's density stays below the area fraction 0.8. */
    {
        const double alpha = 0.925, lx = 3.6257019, nu = 0.0529887;
        rec r = {0.0, 0.0, 1, 0};
        double d1 = branch_point(alpha, lx, nu, 32, 40, 5.0, 9.0, NULL);
        double d2 = branch_point(alpha, lx, nu, 48, 64, 5.0, 9.5, &r);
        vg_test_rel(d1, d2, 2e-4, "dense branch point grid-converged (%.6g, %.6g)", d1, d2);
        double d0 = branch_point(alpha, lx, 1e-9, 32, 40, 5.0, 9.0, NULL);
        vg_test(d2 > 1.1 * d0, "excluded volume raises the branch point (%.4g vs dilute %.4g)", d2,
                d0);
        vg_test(r.n1 > 10 && r.monotone, "branch 1: %d states, |f1| increasing", r.n1);
        vg_test(r.nmax * nu < 0.8, "cluster's area fraction %.3g below 0.8", r.nmax * nu);
    }

    /* Bad input. */
    {
        vg_hydro_params p = vg_hydro_params_default();
        vg_hydro *h = NULL;
        p.enskog_nu = 0.8;
        vg_test_int(vg_hydro_new(&p, &h), VG_EINVAL, "enskog_nu = 0.8 rejected");
        p.enskog_nu = 0.1;
        p.wall = VG_STABILITY_THERMAL;
        vg_test_int(vg_hydro_new(&p, &h), VG_EINVAL, "Enskog with the thermal wall rejected");
        vg_test(h == NULL, "no solver on failure");
    }
    return vg_test_summary("test_hydro_enskog");
}
