/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Navier-Stokes transport coefficients of the dilute inelastic hard-sphere gas in the first Sonine
 * approximation, general dimension d, specialised to d = 2 (docs/theory.md). */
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

/* Fills every reduced coefficient at alpha in d dimensions; a2 is set to zero for the Maxwellian
 * variant. a and e (Eqs. 2.17, 2.20) are defined for d = 2 only, NaN otherwise. alpha must be
 * valid. */
static void eval_dim(double alpha, int d, vg_sonine sonine, vg_transport *out)
{
    const double dd = (double)d;
    const double eps = 1.0 - alpha;
    const double a2 = sonine == VG_SONINE_MAXWELL ? 0.0 : a2_dim(alpha, d);
    /* Cooling rate: (d+2)/(4d) (1 - alpha^2)(1 + 3 a2/16); 1 - alpha^2 = eps (1 + alpha). */
    const double zeta = (dd + 2.0) / (4.0 * dd) * eps * (1.0 + alpha) * (1.0 + 3.0 * a2 / 16.0);
    /* Viscosity collision frequency nu_eta and eta = 1/(nu_eta - zeta/2), all reduced. */
    const double nu_eta =
        3.0 / (4.0 * dd) * (eps + 2.0 * dd / 3.0) * (1.0 + alpha) * (1.0 - a2 / 32.0);
    const double eta = 1.0 / (nu_eta - 0.5 * zeta);
    /* Heat-flux collision frequency, kappa* and mu*. */
    const double nu_kappa = (1.0 + alpha) / dd *
                            ((dd - 1.0) / 2.0 + 3.0 * (dd + 8.0) * eps / 16.0 +
                             (4.0 + 5.0 * dd - 3.0 * (4.0 - dd) * alpha) * a2 / 512.0);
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

vg_status vg_transport_eval_dim(double alpha, int d, vg_sonine sonine, vg_transport *out)
{
    if (!out) return VG_FAIL(VG_EINVAL, "transport: NULL output");
    if (!alpha_ok(alpha)) return VG_FAIL(VG_EINVAL, "alpha = %g, need 0 < alpha <= 1", alpha);
    if (d < 2 || d > 3) return VG_FAIL(VG_EINVAL, "dimension d = %d, need 2 or 3", d);
    if (sonine != VG_SONINE_FULL && sonine != VG_SONINE_MAXWELL)
        return VG_FAIL(VG_EINVAL, "unknown Sonine variant %d", (int)sonine);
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
