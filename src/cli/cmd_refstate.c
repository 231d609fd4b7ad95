/* SPDX-License-Identifier: GPL-3.0-or-later */
/* vibrogas refstate: CSV profiles of the closed-form 1D reference state at equally spaced x/L_x. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "vibrogas/io.h"
#include "vibrogas/refstate.h"

static const char *const wall_names[] = {"vibrating", "sawtooth", "thermal", NULL};
static const char *const sonine_names[] = {"full", "maxwell", NULL};

/* The Enskog gas (--enskog): absolute profiles in units m = v_b = 1, from vg_dense1d_solve(). */
static int write_dense(FILE *fp, double alpha, double lx, double nu, int sonine, size_t points)
{
    double *T = malloc(points * sizeof *T), *n = malloc(points * sizeof *n);
    if (!T || !n) {
        free(T);
        free(n);
        cli_error("out of memory");
        return VG_EXIT_RUNTIME;
    }
    vg_dense1d_params dp = {alpha, lx, nu, (vg_sonine)sonine};
    vg_dense1d s;
    if (vg_dense1d_solve(&dp, points, T, n, &s) != VG_OK) {
        cli_error("%s", vg_errmsg());
        free(T);
        free(n);
        return VG_EXIT_RUNTIME;
    }
    fprintf(fp, "x_over_lx,x_over_lambda,T,n_over_nbar,nu,p_over_nbar\n");
    for (size_t i = 0; i < points; ++i) {
        const double x = i + 1 == points ? 1.0 : (double)i / (double)(points - 1);
        fprintf(fp, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", x, x * lx, T[i], n[i], nu * n[i], s.p);
    }
    free(T);
    free(n);
    return VG_EXIT_OK;
}

static int write_rows(FILE *fp, double xi_star, size_t points)
{
    fprintf(fp, "x_over_lx,xi,T_over_T0,n_over_nbar,lambda_over_lambdabar\n");
    for (size_t i = 0; i < points; ++i) {
        const double x = i + 1 == points ? 1.0 : (double)i / (double)(points - 1);
        const double xi = vg_ref_xi_of_x(xi_star, x);
        const double n = vg_ref_n_over_nbar(xi_star, xi);
        if (!isfinite(xi) || !isfinite(n)) {
            cli_error("no profile at x/L_x = %g for xi_x* = %g", x, xi_star);
            return VG_EXIT_RUNTIME;
        }
        fprintf(fp, "%.17g,%.17g,%.17g,%.17g,%.17g\n", x, xi, vg_ref_T_over_T0(xi_star, xi), n,
                1.0 / n);
    }
    return VG_EXIT_OK;
}

int cmd_refstate(cli_ctx *ctx, int argc, char **argv)
{
    double alpha = 0.95, xi = 0.0, lx_over_lambda = 0.0, enskog = -1.0;
    int wall = 0, sonine = VG_SONINE_FULL;
    size_t points = 101;
    const char *out = "-";
    cli_opt opts[] = {
        {"alpha", 'a', CLI_DOUBLE, &alpha, "A",
         "restitution coefficient (default 0.95; enters only through a(alpha) with "
         "--lx-over-lambda)",
         CLI_LO_OPEN | CLI_HI_CLOSED, 0.0, 1.0, NULL, 0},
        {"xi", 0, CLI_DOUBLE, &xi, "XI", "scaled box length xi_x* (Eq. 2.18)",
         CLI_LO_OPEN | CLI_HI_CLOSED, 0.0, 300.0, NULL, 0},
        {"lx-over-lambda", 0, CLI_DOUBLE, &lx_over_lambda, "L",
         "box length in mean free paths L_x/lambda_bar; xi_x* = sqrt(a(alpha)) L", CLI_LO_OPEN, 0.0,
         0.0, NULL, 0},
        {"wall", 0, CLI_CHOICE, &wall, "vibrating|sawtooth|thermal",
         "driving wall at x = 0 (default vibrating = sawtooth); the profiles are the same", CLI_ANY,
         0, 0, wall_names, 0},
        {"points", 'n', CLI_SIZE, &points, "N",
         "number of equally spaced x/L_x in [0, 1] (default 101)", CLI_LO_CLOSED | CLI_HI_CLOSED,
         2.0, 1e7, NULL, 0},
        {"sonine", 0, CLI_CHOICE, &sonine, "full|maxwell",
         "a(alpha) with a2 (full, default) or a2 = 0 (used with --lx-over-lambda)", CLI_ANY, 0, 0,
         sonine_names, 0},
        {"enskog", 0, CLI_DOUBLE, &enskog, "NU",
         "the dense (Enskog) gas at mean area fraction NU (with --lx-over-lambda; sawtooth wall): "
         "columns x/L_x, x/lambda_bar, T/(m v_b^2), n/n_bar, local area fraction, p/(n_bar m "
         "v_b^2); NU = 0 is the dilute state in the same units",
         CLI_LO_CLOSED | CLI_HI_OPEN, 0.0, 0.8, NULL, 0},
        {"out", 'o', CLI_STRING, &out, "FILE",
         "write the CSV to FILE atomically (default '-': stdout)", CLI_ANY, 0, 0, NULL, 0},
    };
    const size_t n_opts = sizeof opts / sizeof opts[0];
    const char *about =
        "Closed-form Navier-Stokes reference state (Eqs. 2.14, 2.19; docs/theory.md) as\n"
        "functions of x/L_x: xi_x(x), T_R/T_0R = [cosh(xi* - xi)/cosh xi*]^2,\n"
        "n_R/n_bar = (2xi* + sinh 2xi*)/(4 xi* cosh^2(xi* - xi)) and lambda_R/lambda_bar =\n"
        "n_bar/n_R. Give xi_x* with --xi, or L_x/lambda_bar with --lx-over-lambda (then\n"
        "xi_x* = sqrt(a(alpha)) L_x/lambda_bar). The shapes depend on xi_x* only: they are\n"
        "the same for both walls (T_0R is (e/tanh xi*)^2 m v_b^2 for the vibrating wall, T_w\n"
        "for the thermal one). At alpha = 1, a = 0, so no box has xi_x* > 0: --xi still prints\n"
        "the shapes (with a warning), --lx-over-lambda is an error. With --enskog NU the\n"
        "state of the dense gas (Enskog equation of state and transport coefficients,\n"
        "docs/theory.md \"Dense gas\"; no closed form: shooting), in absolute units.";
    int rc = cli_start(ctx, opts, n_opts, argc, argv,
                       "(--xi XI | --lx-over-lambda L [--enskog NU]) [--alpha A] "
                       "[--wall vibrating|thermal] [--points N] [-o FILE]",
                       about);
    if (rc >= 0) return rc;
    const int have_xi = cli_given(opts, n_opts, "xi"),
              have_l = cli_given(opts, n_opts, "lx-over-lambda");
    if (have_xi == have_l) {
        cli_error("give exactly one of --xi and --lx-over-lambda (see 'vibrogas refstate --help')");
        return VG_EXIT_USAGE;
    }
    const int dense = cli_given(opts, n_opts, "enskog");
    if (dense && (!have_l || wall == 2 || alpha == 1.0)) {
        cli_error("--enskog needs --lx-over-lambda, alpha < 1 and the vibrating wall");
        return VG_EXIT_USAGE;
    }
    const double a = vg_transport_a(alpha, (vg_sonine)sonine);
    if (have_l) {
        if (alpha == 1.0) {
            cli_error("--lx-over-lambda with alpha = 1: a(1) = 0, so xi_x* = 0 and the profiles "
                      "are uniform; use --xi for the shapes");
            return VG_EXIT_USAGE;
        }
        if (!(a > 0.0)) {
            cli_error("a(alpha = %g) = %g <= 0 (kappa* < mu*): no reference state", alpha, a);
            return VG_EXIT_USAGE;
        }
        xi = sqrt(a) * lx_over_lambda;
        if (!(xi <= 300.0)) {
            cli_error("xi_x* = sqrt(a) L = %g exceeds 300", xi);
            return VG_EXIT_USAGE;
        }
    } else if (alpha == 1.0) {
        cli_warn("alpha = 1 gives a = 0 and %s, so no box has xi_x* = %g; printing the shape "
                 "functions of xi_x* only",
                 wall == 2 ? "a uniform state" : "no steady state", xi);
    } else if (cli_given(opts, n_opts, "alpha") && !(a > 0.0)) {
        cli_warn("a(alpha = %g) = %g <= 0: no box has this reference state; printing the shape "
                 "functions of xi_x* only",
                 alpha, a);
    }

    if (!strcmp(out, "-")) {
        rc = dense ? write_dense(stdout, alpha, lx_over_lambda, enskog, sonine, points)
                   : write_rows(stdout, xi, points);
        if (rc == VG_EXIT_OK && (fflush(stdout) != 0 || ferror(stdout))) {
            cli_error("writing to stdout failed");
            return VG_EXIT_RUNTIME;
        }
        return rc;
    }
    vg_afile *f = NULL;
    if (vg_afile_open(out, &f) != VG_OK) {
        cli_error("%s", vg_errmsg());
        return VG_EXIT_RUNTIME;
    }
    rc = dense ? write_dense(vg_afile_stream(f), alpha, lx_over_lambda, enskog, sonine, points)
               : write_rows(vg_afile_stream(f), xi, points);
    if (rc != VG_EXIT_OK) {
        vg_afile_abort(f);
        return rc;
    }
    if (vg_afile_commit(f) != VG_OK) {
        cli_error("%s", vg_errmsg());
        return VG_EXIT_RUNTIME;
    }
    return VG_EXIT_OK;
}
