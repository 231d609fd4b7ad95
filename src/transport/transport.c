/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Navier-Stokes transport coefficients of the dilute inelastic hard-sphere gas in the first Sonine
 * approximation, general dimension d, specialised to d = 2 (docs/theory.md); their Enskog
 * (dense-gas) extension (docs/theory.md "Dense gas"). */
#include <math.h>

#include "vibrogas/transport.h"

/* HCS fourth cumulant a2(alpha) in d dimensions (van Noije & Ernst 1998; docs/theory.md),
 * convention a2 = 4<c^4>/(d(d+2)) - 1 with c = v/sqrt(2T/m). */
static double a2_dim(double alpha, int d)
{
    const double dd = (double)d;
    const double eps = 1.0 - alpha; /* exact for alpha near 1 (Sterbenz) */
    return 16.0 * eps * (1.0 - 2.0 * alpha * alpha) /
           (9.0 + 24.0 * dd - alpha * (41.0 - 8.0 * dd) + 30.0 * alpha * alpha * eps);
}

/* The dilute cooling rate zeta* = (d+2)/(4d) (1 - alpha^2)(1 + 3 a2/16) (1 - alpha^2 written as
 * eps (1 + alpha)) and heat-flux collision frequency nu_kappa*; the Enskog gas multiplies both
 * by chi. */
static void dilute_rates(double alpha, int d, double a2, double *zeta, double *nu_kappa)
{
    const double dd = (double)d, eps = 1.0 - alpha;
    *zeta = (dd + 2.0) / (4.0 * dd) * eps * (1.0 + alpha) * (1.0 + 3.0 * a2 / 16.0);
    *nu_kappa = (1.0 + alpha) / dd *
                ((dd - 1.0) / 2.0 + 3.0 * (dd + 8.0) * eps / 16.0 +
                 (4.0 + 5.0 * dd - 3.0 * (4.0 - dd) * alpha) * a2 / 512.0);
}

/* Fills every reduced coefficient at alpha in d dimensions; a2 is set to zero for the Maxwellian
 * variant. a and e (Eqs. 2.17, 2.20) are defined for d = 2 only, NaN otherwise. alpha must be
 * valid. */
static void eval_dim(double alpha, int d, vg_sonine sonine, vg_transport *out)
{
    const double dd = (double)d;
    const double eps = 1.0 - alpha;
    const double a2 = sonine == VG_SONINE_MAXWELL ? 0.0 : a2_dim(alpha, d);
    double zeta, nu_kappa;
    dilute_rates(alpha, d, a2, &zeta, &nu_kappa);
    /* Viscosity collision frequency nu_eta and eta = 1/(nu_eta - zeta/2), all reduced. */
    const double nu_eta =
        3.0 / (4.0 * dd) * (eps + 2.0 * dd / 3.0) * (1.0 + alpha) * (1.0 - a2 / 32.0);
    const double eta = 1.0 / (nu_eta - 0.5 * zeta);
    /* kappa* and mu*. */
    const double kappa = (dd - 1.0) / dd * (1.0 + 2.0 * a2) / (nu_kappa - 2.0 * zeta);
    const double mu = (2.0 * zeta * kappa + (dd - 1.0) * a2 / dd) / (2.0 * nu_kappa - 3.0 * zeta);

    out->alpha = alpha;
    out->a2 = a2;
    out->zeta_star = zeta;
    out->kappa_star = kappa;
    out->mu_star = mu;
    out->eta_star = eta;
    if (d == 2) {
        /* Eq. (2.17) and Eq. (2.20) with m = v_b = 1; zeta* = 0 at alpha = 1 gives e = inf. */
        out->a = VG_PI * zeta / (16.0 * (kappa - mu));
        out->e = zeta > 0.0 ? sqrt(2.0 * out->a / VG_PI) / zeta : INFINITY;
    } else {
        out->a = NAN;
        out->e = NAN;
    }
}

static int alpha_ok(double alpha)
{
    return alpha > 0.0 && alpha <= 1.0; /* also rejects NaN */
}

static vg_status check_args(const void *out, double alpha, int d, vg_sonine sonine)
{
    if (!out) return VG_FAIL(VG_EINVAL, "transport: NULL output");
    if (!alpha_ok(alpha)) return VG_FAIL(VG_EINVAL, "alpha = %g, need 0 < alpha <= 1", alpha);
    if (d < 2 || d > 3) return VG_FAIL(VG_EINVAL, "dimension d = %d, need 2 or 3", d);
    if (sonine != VG_SONINE_FULL && sonine != VG_SONINE_MAXWELL)
        return VG_FAIL(VG_EINVAL, "unknown Sonine variant %d", (int)sonine);
    return VG_OK;
}

vg_status vg_transport_eval_dim(double alpha, int d, vg_sonine sonine, vg_transport *out)
{
    vg_status st = check_args(out, alpha, d, sonine);
    if (st != VG_OK) return st;
    eval_dim(alpha, d, sonine, out);
    return VG_OK;
}

vg_status vg_transport_eval(double alpha, vg_sonine sonine, vg_transport *out)
{
    return vg_transport_eval_dim(alpha, 2, sonine, out);
}

double vg_transport_a2(double alpha)
{
    return alpha_ok(alpha) ? a2_dim(alpha, 2) : NAN;
}

double vg_transport_a(double alpha, vg_sonine sonine)
{
    vg_transport t;
    if (!alpha_ok(alpha) || (sonine != VG_SONINE_FULL && sonine != VG_SONINE_MAXWELL)) return NAN;
    eval_dim(alpha, 2, sonine, &t);
    return t.a;
}

double vg_transport_e(double alpha, vg_sonine sonine, double m, double v_b)
{
    vg_transport t;
    if (!alpha_ok(alpha) || !(m > 0.0) || !(v_b > 0.0) || !isfinite(m) || !isfinite(v_b) ||
        (sonine != VG_SONINE_FULL && sonine != VG_SONINE_MAXWELL))
        return NAN;
    eval_dim(alpha, 2, sonine, &t);
    /* Eq. (2.20): e = sqrt(2 a m / pi) v_b / zeta*, i.e. e(1, 1) sqrt(m) v_b. */
    return t.e * sqrt(m) * v_b;
}

/* ------------------------------------------------------------------------ Enskog (dense) */

double vg_transport_chi(double nu, double *dchi)
{
    const double nf = 0.69, nc = 0.82, ncap = 0.8;
    if (dchi) *dchi = 0.0;
    if (!(nu > 0.0)) return 1.0;
    int held = nu > ncap;
    if (held) nu = ncap;
    if (nu <= nf) {
        const double om = 1.0 - nu;
        if (dchi) *dchi = (25.0 / 16.0 - 7.0 * nu / 16.0) / (om * om * om);
        return (1.0 - 7.0 * nu / 16.0) / (om * om);
    }
    const double cf = (1.0 - 7.0 * nf / 16.0) / ((1.0 - nf) * (1.0 - nf)) * (nc - nf);
    if (dchi && !held) *dchi = cf / ((nc - nu) * (nc - nu));
    return cf / (nc - nu);
}

/* Carnahan-Starling contact value of hard spheres and its derivative. */
static double chi_cs(double phi, double *dchi)
{
    const double om = 1.0 - phi;
    *dchi = (2.5 - phi) / (om * om * om * om);
    return (1.0 - 0.5 * phi) / (om * om * om);
}

vg_status vg_transport_enskog(double alpha, double nu, int d, vg_sonine sonine, vg_enskog *out)
{
    vg_status st = check_args(out, alpha, d, sonine);
    if (st != VG_OK) return st;
    const double nu_max = d == 2 ? 0.8 : 0.5;
    if (!(nu >= 0.0 && nu < nu_max))
        return VG_FAIL(VG_EINVAL, "packing fraction %g outside [0, %g)", nu, nu_max);
    const double dd = (double)d, op = 1.0 + alpha, eps = 1.0 - alpha;
    const double a2 = sonine == VG_SONINE_MAXWELL ? 0.0 : a2_dim(alpha, d);
    double dchi, chi;
    if (d == 2)
        chi = vg_transport_chi(nu, &dchi);
    else
        chi = chi_cs(nu, &dchi);
    const double pw = d == 2 ? 1.0 : 2.0; /* 2^(d-2) */
    const double B = pw * op * nu * chi;  /* collisional part of p / (n T) */
    const double p_star = 1.0 + B;
    const double dp = pw * op * (chi + nu * dchi); /* d p* / d nu */
    const double z = 1.0 + nu * dp / p_star;
    const double dlnchi = nu * dchi / chi;
    /* Dilute collision frequencies times chi (the Enskog collision operator at zeroth order). */
    double zeta, nu_kappa;
    dilute_rates(alpha, d, a2, &zeta, &nu_kappa);
    zeta *= chi;
    nu_kappa *= chi;
    /* Kinetic part of kappa: the dilute 1 + 2 a2 with a2 -> (1 + p*) a2 / 2 x 2, and the
     * collisional transfer 3 2^(d-3)/(d+2) nu chi (1+alpha)^2 (2 alpha - 1 + ...). */
    const double ck = 3.0 * pw / (2.0 * (dd + 2.0)); /* 3 2^(d-3) / (d+2) */
    const double kappa_k =
        (dd - 1.0) / dd *
        (1.0 + (1.0 + p_star) * a2 +
         ck * nu * chi * op * op *
             (2.0 * alpha - 1.0 + (0.5 * op - (dd + 2.0) / (dd * op)) * 2.0 * a2)) /
        (nu_kappa - 2.0 * zeta);
    const double fk =
        1.0 + 3.0 * pw / (dd + 2.0) * nu * chi * op; /* 1 + 3 2^(d-2)/(d+2) nu chi (1+a) */
    const double kc = pw * pw * 32.0 * (dd - 1.0) / ((dd + 2.0) * (dd + 2.0) * VG_PI) * nu * nu *
                      chi * op * (1.0 + 7.0 * a2 / 16.0); /* 2^(2d+1) (d-1) / ((d+2)^2 pi) ... */
    const double kappa = kappa_k * fk + kc;
    /* Kinetic part of mu (numerator terms: the density dependence of zeta, the a2 term of the
     * dilute gas with p* z, and the collisional transfer that vanishes at alpha = 1). */
    const double cm = 3.0 * pw * (dd - 1.0) / (dd * (dd + 2.0)); /* 3 2^(d-2) (d-1)/(d(d+2)) */
    const double mu_k =
        2.0 *
        ((1.0 + dlnchi) * zeta * kappa_k + (dd - 1.0) / (2.0 * dd) * p_star * z * a2 -
         cm * nu * chi * (1.0 + 0.5 * dlnchi) * op *
             (alpha * eps + 0.5 * a2 * (2.0 * (dd - 1.0) / dd + alpha * eps))) /
        (2.0 * nu_kappa - 3.0 * zeta);
    const double mu = mu_k * fk;

    out->nu = nu;
    out->chi = chi;
    out->dlnchi = dlnchi;
    out->a2 = a2;
    out->p_star = p_star;
    out->z = z;
    out->zeta_star = zeta;
    out->kappa_star = kappa;
    out->mu_star = mu;
    out->k_eff = kappa - mu / z;
    return VG_OK;
}

vg_status vg_transport_enskog_at(double alpha, vg_sonine sonine, double target, vg_enskog *out)
{
    const double top_nu = 0.8 * (1.0 - 1e-12);
    if (!out || !(target >= 0.0) || !isfinite(target))
        return VG_FAIL(VG_EINVAL, "enskog_at: target %g must be finite and >= 0", target);
    vg_status st = check_args(out, alpha, 2, sonine);
    if (st != VG_OK) return st;
    /* nu p* at the end of chi's range: p* = 1 + (1 + alpha) nu chi in d = 2 */
    if (target >= top_nu * (1.0 + (1.0 + alpha) * top_nu * vg_transport_chi(top_nu, NULL)))
        return VG_FAIL(VG_EPHYS, "area fraction would pass 0.8 (nu p* = %g)", target);
    if (target == 0.0) return vg_transport_enskog(alpha, 0.0, 2, sonine, out);
    /* g(nu) = nu p*(nu) - target, g' = p* z > 0, g convex enough that Newton from the dilute
     * guess rarely leaves the bracket; bisection where it does. */
    double lo = 0.0, hi = top_nu, x = fmin(target, 0.5 * top_nu);
    for (int it = 0; it < 200; ++it) {
        vg_transport_enskog(alpha, x, 2, sonine, out);
        const double g = x * out->p_star - target;
        if (g > 0.0)
            hi = x;
        else
            lo = x;
        double nx = x - g / (out->p_star * out->z);
        if (!(nx > lo && nx < hi)) nx = 0.5 * (lo + hi);
        const int done = fabs(nx - x) <= 4e-16 * x;
        x = nx;
        if (done) break;
    }
    return vg_transport_enskog(alpha, x, 2, sonine, out);
}
