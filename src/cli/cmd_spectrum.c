/* SPDX-License-Identifier: GPL-3.0-or-later */
/* vibrogas spectrum: growth rates of the linearized hydrodynamics (docs/stability.md). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "vibrogas/linear.h"

static const char *const wall_names[] = {"vibrating", "thermal", NULL};
static const char *const power_names[] = {"p", "pxx", NULL};
static const char *const sonine_names[] = {"full", "maxwell", NULL};

static void num(FILE *fp, double v)
{
    if (isfinite(v)) fprintf(fp, "%.10g", v);
}

typedef struct spec_job {
    vg_linear *w;
    double xi;
    const cli_range *delta;
    size_t q0, q1, modes;
    vg_stability_wall wall;
} spec_job;

static int write_spectrum(FILE *fp, const void *ctx)
{
    const spec_job *jb = ctx;
    vg_linear_mode *m = malloc(jb->modes * sizeof *m);
    if (!m) {
        cli_error("out of memory");
        return VG_EXIT_RUNTIME;
    }
    fprintf(fp, "xi_star,delta,q,rank,re_s,im_s,max_u_over_n,kind\n");
    int rc = VG_EXIT_OK;
    for (size_t i = 0; i < jb->delta->n && rc == VG_EXIT_OK; ++i) {
        double d = cli_range_at(jb->delta, i);
        for (size_t q = jb->q0; q <= jb->q1; ++q) {
            size_t n = 0;
            if (vg_linear_spectrum(jb->w, d, (int)q, jb->modes, m, &n) != VG_OK) {
                cli_error("Delta = %g, q = %zu: %s", d, q, vg_errmsg());
                rc = VG_EXIT_RUNTIME;
                break;
            }
            for (size_t r = 0; r < n; ++r) {
                fprintf(fp, "%.10g,%.10g,%zu,%zu,", jb->xi, d, q, r + 1);
                num(fp, m[r].re_s);
                fputc(',', fp);
                num(fp, m[r].im_s);
                fputc(',', fp);
                num(fp, m[r].max_u_over_n);
                fprintf(fp, ",%s\n", m[r].continuum ? "continuum" : "mode");
            }
        }
    }
    free(m);
    return rc;
}

static int write_threshold(FILE *fp, const void *ctx)
{
    const spec_job *jb = ctx;
    vg_stability_point sp;
    if (vg_stability_point_eval(jb->wall, VG_STABILITY_EXACT, jb->xi, &sp) != VG_OK) {
        cli_error("exact marginal point: %s", vg_errmsg());
        return VG_EXIT_RUNTIME;
    }
    fprintf(fp, "xi_star,q,delta_lin,ds_ddelta,im_s,max_u_over_n,delta_exact\n");
    for (size_t q = jb->q0; q <= jb->q1; ++q) {
        double d, slope;
        vg_linear_mode m = {NAN, NAN, NAN, 0};
        if (vg_linear_threshold(jb->w, (int)q, &d, &slope, &m) != VG_OK) {
            cli_error("q = %zu: %s", q, vg_errmsg());
            return VG_EXIT_RUNTIME;
        }
        fprintf(fp, "%.10g,%zu,", jb->xi, q);
        num(fp, d);
        fputc(',', fp);
        num(fp, slope);
        fputc(',', fp);
        num(fp, isnan(d) ? NAN : m.im_s);
        fputc(',', fp);
        num(fp, isnan(d) ? NAN : m.max_u_over_n);
        fputc(',', fp);
        num(fp, (double)q * sp.delta_c); /* k_c = q pi / L_y: Delta_c(q) = q Delta_c(1) */
        fputc('\n', fp);
    }
    return VG_EXIT_OK;
}

static int write_efuns(FILE *fp, const void *ctx)
{
    const spec_job *jb = ctx;
    size_t np = vg_linear_nodes(jb->w);
    double *b = malloc(10 * np * sizeof *b);
    if (!b) {
        cli_error("out of memory");
        return VG_EXIT_RUNTIME;
    }
    vg_linear_efun ef = {b,          b + np,     b + 2 * np, b + 3 * np, b + 4 * np,
                         b + 5 * np, b + 6 * np, b + 7 * np, b + 8 * np, b + 9 * np};
    fprintf(fp, "delta,q,rank,re_s,im_s,x,xi,dn_re,dn_im,dT_re,dT_im,ux_re,ux_im,uy_re,uy_im\n");
    int rc = VG_EXIT_OK;
    for (size_t i = 0; i < jb->delta->n && rc == VG_EXIT_OK; ++i) {
        double d = cli_range_at(jb->delta, i);
        for (size_t q = jb->q0; q <= jb->q1 && rc == VG_EXIT_OK; ++q)
            for (size_t r = 1; r <= jb->modes; ++r) {
                vg_linear_mode m;
                if (vg_linear_eigenfunction(jb->w, d, (int)q, r, &ef, &m) != VG_OK) break;
                for (size_t j = 0; j < np; ++j) {
                    fprintf(fp, "%.10g,%zu,%zu,%.10g,%.10g,%.10g,%.10g", d, q, r, m.re_s, m.im_s,
                            ef.x[j], ef.xi[j]);
                    for (size_t c = 2; c < 10; ++c)
                        fprintf(fp, ",%.10g", b[c * np + j]);
                    fputc('\n', fp);
                }
            }
    }
    free(b);
    return rc;
}

/* "Q" or "Q1:Q2" with 1 <= Q1 <= Q2 <= 1000. */
static int parse_q(const char *s, size_t q[2])
{
    char *end;
    long a = strtol(s, &end, 10), b = a;
    if (end == s) return -1;
    if (*end == ':') {
        const char *t = end + 1;
        b = strtol(t, &end, 10);
        if (end == t) return -1;
    }
    if (*end != '\0' || a < 1 || b < a || b > 1000) return -1;
    q[0] = (size_t)a;
    q[1] = (size_t)b;
    return 0;
}

int cmd_spectrum(cli_ctx *ctx, int argc, char **argv)
{
    double alpha = 0.95, xi = NAN, lx = NAN, delta = NAN;
    int wall = 0, power = 0, sonine = 0, threshold = 0;
    size_t q[2] = {1, 1}, modes = 4, points = 0;
    cli_range range = {0};
    const char *out = "-", *efun = NULL, *qs = "1";
    cli_opt opts[] = {
        {"alpha", 0, CLI_DOUBLE, &alpha, "A", "restitution coefficient (default 0.95)",
         CLI_LO_OPEN | CLI_HI_OPEN, 0.0, 1.0, NULL, 0},
        {"xi", 0, CLI_DOUBLE, &xi, "X", "xi_x* of the box, in (0, 5]", CLI_LO_OPEN | CLI_HI_CLOSED,
         0.0, 5.0, NULL, 0},
        {"lx", 0, CLI_DOUBLE, &lx, "LX", "or L_x in lambda_bar (xi_x* = sqrt(a) L_x)", CLI_LO_OPEN,
         0.0, 0.0, NULL, 0},
        {"delta", 0, CLI_DOUBLE, &delta, "D", "one aspect ratio L_y/L_x in (0, 1e4]",
         CLI_LO_OPEN | CLI_HI_CLOSED, 0.0, 1e4, NULL, 0},
        {"delta-range", 0, CLI_RANGE, &range, "MIN:MAX:N", "N aspect ratios in (0, 1e4]",
         CLI_LO_OPEN | CLI_HI_CLOSED, 0.0, 1e4, NULL, 0},
        {"q", 0, CLI_STRING, &qs, "Q|Q1:Q2",
         "transverse mode(s) q in 1..1000, k = q pi / L_y (default 1)", 0, 0, 0, NULL, 0},
        {"wall", 0, CLI_CHOICE, &wall, "vibrating|thermal", "driving wall (default vibrating)", 0,
         0, 0, wall_names, 0},
        {"power", 0, CLI_CHOICE, &power, "p|pxx",
         "sawtooth wall's perturbed power v_b dp (default) or v_b dP_xx", 0, 0, 0, power_names, 0},
        {"sonine", 0, CLI_CHOICE, &sonine, "full|maxwell",
         "transport coefficients with a2 (default) or a2 = 0", 0, 0, 0, sonine_names, 0},
        {"modes", 0, CLI_SIZE, &modes, "K", "entries per (Delta, q), 1..64 (default 4)",
         CLI_LO_CLOSED | CLI_HI_CLOSED, 1.0, 64.0, NULL, 0},
        {"points", 0, CLI_SIZE, &points, "N",
         "Chebyshev degree, 16..400 (default 24 + 8 xi*^2, at least 32)",
         CLI_LO_CLOSED | CLI_HI_CLOSED, 16.0, 400.0, NULL, 0},
        {"threshold", 0, CLI_FLAG, &threshold, NULL,
         "print the zero crossings Delta_lin of the leading rate instead (no --delta)", 0, 0, 0,
         NULL, 0},
        {"eigenfunctions", 0, CLI_STRING, &efun, "FILE",
         "also write the modes' eigenfunctions at the nodes to FILE (CSV)", 0, 0, 0, NULL, 0},
        {"out", 'o', CLI_STRING, &out, "FILE", "output CSV (default - = stdout)", 0, 0, 0, NULL, 0},
    };
    const size_t n_opts = sizeof opts / sizeof opts[0];
    int rc = cli_start(
        ctx, opts, n_opts, argc, argv,
        "[--alpha A] (--xi X | --lx LX) (--delta D | --delta-range MIN:MAX:N | --threshold)\n"
        "       [--wall vibrating|thermal] [--power p|pxx] [--q Q1:Q2] [--modes K]\n"
        "       [--points N] [--eigenfunctions FILE] [-o FILE]",
        "Growth rates s of the 2D granular Navier-Stokes equations linearized about the 1D\n"
        "reference state; perturbations ~ cos(k y) exp(s t), k = q pi / L_y. Units of the\n"
        "DSMC engine: lambda_bar = m = 1, v_b = 1 (vibrating) or T_w = 1 (thermal); s in\n"
        "v_b/lambda_bar. CSV columns: xi_star, delta, q, rank (1 = largest Re s), re_s,\n"
        "im_s (>= 0: a complex pair once), max_u_over_n (max|du| / (max|dn|/n_bar): the\n"
        "flow a mode carries, in v_b), kind (mode, or continuum: the upper end of the\n"
        "continuous spectrum). Only eigenvalues resolved by the collocation are listed.\n"
        "--threshold: xi_star, q, delta_lin, ds_ddelta, im_s, max_u_over_n of the mode at\n"
        "the crossing, delta_exact (q times the exact marginal Delta_c); empty if none.");
    if (rc >= 0) return rc;
    int have_d = cli_find(opts, n_opts, "delta")->seen;
    int have_r = cli_find(opts, n_opts, "delta-range")->seen;
    int have_xi = cli_find(opts, n_opts, "xi")->seen, have_lx = cli_find(opts, n_opts, "lx")->seen;
    if (have_xi == have_lx) {
        cli_error("give exactly one of --xi X and --lx LX");
        return VG_EXIT_USAGE;
    }
    if (threshold ? (have_d || have_r) : (have_d == have_r)) {
        cli_error(threshold ? "--threshold takes no --delta or --delta-range"
                            : "give exactly one of --delta D and --delta-range MIN:MAX:N");
        return VG_EXIT_USAGE;
    }
    if (threshold && efun) {
        cli_error("--eigenfunctions needs --delta or --delta-range, not --threshold");
        return VG_EXIT_USAGE;
    }
    if (parse_q(qs, q) != 0) {
        cli_error("--q expects Q or Q1:Q2 with 1 <= Q1 <= Q2 <= 1000, got '%s'", qs);
        return VG_EXIT_USAGE;
    }
    if (have_lx) {
        double a = vg_transport_a(alpha, (vg_sonine)sonine);
        if (!(a > 0.0)) {
            cli_error("a(alpha) <= 0 at alpha = %g: no reference state", alpha);
            return VG_EXIT_USAGE;
        }
        xi = sqrt(a) * lx;
        if (!(xi <= 5.0)) {
            cli_error("--lx %g gives xi_x* = %g, above 5", lx, xi);
            return VG_EXIT_USAGE;
        }
    }
    if (have_d) {
        range.min = range.max = delta;
        range.n = 1;
    }
    vg_linear_params p = {
        alpha, (vg_sonine)sonine, xi, (vg_stability_wall)wall, (vg_linear_power)power, points};
    spec_job jb = {NULL, xi, &range, q[0], q[1], modes, (vg_stability_wall)wall};
    if (vg_linear_new(&p, &jb.w) != VG_OK) {
        cli_error("%s", vg_errmsg());
        return VG_EXIT_USAGE;
    }
    rc = cli_emit(out, threshold ? write_threshold : write_spectrum, &jb);
    if (rc == VG_EXIT_OK && efun) rc = cli_emit(efun, write_efuns, &jb);
    vg_linear_free(jb.w);
    return rc;
}
