/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Excluded volume in the Navier-Stokes description: the Enskog coefficients at one density, the
 * driven 1D state of the Enskog gas by shooting, the same state from the 2D hydrostatic
 * solver, and the branch point of the transversal instability with and without excluded
 * volume in the box of the dense validation runs (alpha = 0.925, L_x = 3.626 lambda_bar,
 * area fraction 0.053; docs/hydro.md 7). Exits 1 unless the two 1D states agree to 1e-5 and the
 * excluded volume raises the branch point.
 */
#include <math.h>
#include <stdio.h>

#include <vibrogas/vibrogas.h>

static double branch_point(double alpha, double lx, double nu, double *T0)
{
    vg_hydro_params p = vg_hydro_params_default();
    p.alpha = alpha;
    p.xi_star = sqrt(vg_transport_a(alpha, VG_SONINE_FULL)) * lx;
    p.enskog_nu = nu; /* 0: the dilute gas */
    p.nx = 32;
    p.ny = 40;
    vg_hydro *h;
    if (vg_hydro_new(&p, &h) != VG_OK) return NAN;
    *T0 = pow(vg_hydro_u(h)[0], 2.0 / 3.0) * vg_hydro_tscale(h); /* T at the vibrating wall */
    vg_hydro_cont c = vg_hydro_cont_default(5.0, 9.0);
    c.points_1d = 3;
    c.max_points = 2; /* only the branch point is wanted */
    vg_hydro_summary sm;
    vg_status st = vg_hydro_bifurcation(h, &c, NULL, NULL, &sm);
    vg_hydro_free(h);
    return st == VG_OK ? sm.delta_branch : NAN;
}

int main(void)
{
    const double alpha = 0.925, lx = 3.6257019, nu = 0.0529887;
    vg_enskog e;
    if (vg_transport_enskog(alpha, nu, 2, VG_SONINE_FULL, &e) != VG_OK) return 1;
    printf("nu = %.4f: chi %.4f  p* %.4f  zeta* %.4f  kappa* %.4f  mu* %.4f  k_eff %.4f\n", nu,
           e.chi, e.p_star, e.zeta_star, e.kappa_star, e.mu_star, e.k_eff);
    vg_dense1d_params dp = {alpha, lx, nu, VG_SONINE_FULL};
    vg_dense1d s;
    if (vg_dense1d_solve(&dp, 0, NULL, NULL, &s) != VG_OK) {
        fprintf(stderr, "error: %s\n", vg_errmsg());
        return 1;
    }
    printf("1D state (shooting): p/n_bar %.6f  T(0) %.6f  T(L_x) %.6f  nu(L_x) %.4f\n", s.p, s.t0,
           s.t1, s.nu_max);
    double t0_dense, t0_dilute;
    const double db = branch_point(alpha, lx, nu, &t0_dense);
    const double d0 = branch_point(alpha, lx, 0.0, &t0_dilute);
    printf("1D state (2D solver): T(0) %.6f\n", t0_dense);
    printf("branch point: Enskog gas %.4f, dilute gas %.4f (T(0) %.4f)\n", db, d0, t0_dilute);
    return fabs(t0_dense / s.t0 - 1.0) < 1e-5 && db > d0 ? 0 : 1;
}
