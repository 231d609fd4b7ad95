/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file transport.h
 * Navier-Stokes transport coefficients of the dilute inelastic hard-disk gas
 * (d = 2) in the first Sonine approximation, in the paper's normalisation
 * (Eqs. 2.5-2.8, 2.17, 2.20; docs/theory.md). Pure functions of alpha; and their Enskog
 * (dense-gas) extension, functions of alpha and the area fraction (vg_transport_enskog()).
 */
#ifndef VIBROGAS_TRANSPORT_H
#define VIBROGAS_TRANSPORT_H

#include "vibrogas/core.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Which Sonine treatment to use. */
typedef enum vg_sonine {
    VG_SONINE_FULL = 0,   /**< Full first Sonine approximation with a2(alpha) (default). */
    VG_SONINE_MAXWELL = 1 /**< a2 = 0 everywhere (Maxwellian reference), for sensitivity. */
} vg_sonine;

/** All reduced coefficients at one alpha. */
typedef struct vg_transport {
    double alpha;      /**< Normal restitution coefficient, 0 < alpha <= 1. */
    double a2;         /**< HCS fourth cumulant (Sonine coefficient), a2 = <c^4>/2 - 1 with
                            c = v/sqrt(2T/m); the value the coefficients use, so 0 for
                            VG_SONINE_MAXWELL (vg_transport_a2() always gives the full one). */
    double zeta_star;  /**< Reduced cooling rate zeta* = zeta / (p/eta0). */
    double kappa_star; /**< Reduced thermal conductivity kappa* = kappa / kappa0. */
    double mu_star;    /**< Reduced coefficient mu* = mu n / (T kappa0). */
    double eta_star;   /**< Reduced shear viscosity eta* = eta / eta0. */
    double a; /**< a(alpha) = pi zeta* / (16 (kappa* - mu*)), Eq. (2.17); 0 at alpha = 1. */
    double e; /**< e(alpha) = sqrt(2 a m / pi) v_b / zeta* for m = v_b = 1, Eq. (2.20); inf at alpha
                 = 1. */
} vg_transport;

/**
 * Computes every coefficient at @p alpha. Returns VG_EINVAL (and leaves @p out
 * untouched) unless 0 < alpha <= 1.
 */
VG_API vg_status vg_transport_eval(double alpha, vg_sonine sonine, vg_transport *out);

/**
 * Same as vg_transport_eval() in @p d = 2 or 3 dimensions (docs/theory.md; d = 3 is the
 * BDKS gas, for checks). a and e (Eqs. 2.17, 2.20) are d = 2 results and are NaN for
 * d = 3. VG_EINVAL for a bad alpha, d or @p sonine.
 */
VG_API vg_status vg_transport_eval_dim(double alpha, int d, vg_sonine sonine, vg_transport *out);

/** a2(alpha) (full Sonine); NaN outside (0, 1]. */
VG_API double vg_transport_a2(double alpha);
/** a(alpha) of Eq. (2.17); NaN outside (0, 1]. */
VG_API double vg_transport_a(double alpha, vg_sonine sonine);
/**
 * e(alpha) of Eq. (2.20) for mass @p m and wall speed @p v_b: sqrt(2 a m / pi) v_b / zeta*,
 * in units of sqrt(mass) x velocity (T_0R = (e / tanh xi*)^2 is then in mass x velocity^2).
 * +inf at alpha = 1 (zeta* = 0: no steady state); NaN for alpha outside (0, 1] or m, v_b <= 0.
 */
VG_API double vg_transport_e(double alpha, vg_sonine sonine, double m, double v_b);

/**
 * Pair correlation at contact chi(nu) of hard disks at area fraction @p nu (docs/theory.md
 * "Dense gas"): Henderson's (1 - 7 nu/16)/(1 - nu)^2 up to the freezing point nu_f = 0.69,
 * beyond it Torquato's continuation chi(nu_f) (nu_c - nu_f)/(nu_c - nu), nu_c = 0.82, held at
 * its value at nu = 0.8; 1 for nu <= 0. If @p dchi is not NULL it receives d chi / d nu (0 where
 * chi is held).
 */
VG_API double vg_transport_chi(double nu, double *dchi);

/** Navier-Stokes coefficients of the Enskog gas at one density (vg_transport_enskog()). */
typedef struct vg_enskog {
    double nu;         /**< Area (d = 2) or volume (d = 3) fraction. */
    double chi;        /**< Pair correlation at contact. */
    double dlnchi;     /**< nu d ln chi / d nu. */
    double a2;         /**< The HCS cumulant used (that of the dilute gas; 0 for MAXWELL). */
    double p_star;     /**< p / (n T) = 1 + 2^(d-2) (1 + alpha) nu chi. */
    double z;          /**< (d ln p / d ln n) at fixed T = 1 + nu d ln p* / d nu. */
    double zeta_star;  /**< zeta / (n T / eta0) = chi x the dilute zeta*. */
    double kappa_star; /**< kappa / kappa0 (kinetic and collisional parts). */
    double mu_star;    /**< mu n / (T kappa0) (kinetic and collisional parts). */
    double k_eff;      /**< kappa* - mu* / z: q = -k_eff kappa0 grad T where p is uniform. */
} vg_enskog;

/**
 * Enskog (dense-gas) coefficients of inelastic hard disks (@p d = 2) or spheres (d = 3) at
 * restitution @p alpha and packing fraction @p nu (0 <= nu < 0.8 for d = 2 with vg_transport_chi,
 * 0 <= nu < 0.5 for d = 3 with Carnahan-Starling's chi), first Sonine approximation in the form
 * of Garzo and Dufty (Phys. Rev. E 59, 5895 (1999)) written for general d; docs/theory.md
 * "Dense gas" gives the formulas and which of their terms are checked against independent
 * values. At nu = 0 every coefficient is the dilute one of vg_transport_eval_dim(); at
 * alpha = 1 they are Enskog's elastic ones. Only what the flow-free (hydrostatic) states need:
 * the equation of state, the zeroth-order cooling rate and the heat-flux coefficients.
 * VG_EINVAL for bad arguments.
 */
VG_API vg_status vg_transport_enskog(double alpha, double nu, int d, vg_sonine sonine,
                                     vg_enskog *out);

/**
 * The d = 2 Enskog gas at a given nu p*(nu) = @p target (which is pi sigma^2 p / (4 T), i.e. p/T
 * in units of 4/(pi sigma^2)): the area fraction (increasing in target, found by safeguarded
 * Newton) and the coefficients there. VG_EPHYS if the area fraction would reach 0.8 (the end of
 * vg_transport_chi's range), VG_EINVAL for bad arguments; target = 0 gives nu = 0.
 */
VG_API vg_status vg_transport_enskog_at(double alpha, vg_sonine sonine, double target,
                                        vg_enskog *out);

#ifdef __cplusplus
}
#endif
#endif
