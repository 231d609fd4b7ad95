/* SPDX-License-Identifier: GPL-3.0-or-later */
/* vibrogas effective: the effective NS box of a measured 1D state and the threshold it predicts
 * (docs/stability.md 9). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli.h"
#include "vibrogas/effective.h"
#include "vibrogas/io.h"

static const char *const wall_names[] = {"sawtooth", "vibrating", "thermal", NULL};
static const char *const sonine_names[] = {"full", "maxwell", NULL};

static void write_row(FILE *fp, const vg_effective_input *in, const vg_effective *r)
{
    fprintf(fp, "alpha,lx,xi_star,window_lo,window_hi,n_fit,amp,amp_err,fit_rms,pressure,"
                "xi_eff,xi_eff_err,lx_eff,x_wall,delta_exact,delta_eff,delta_pred,"
                "delta_pred_err,pred_over_exact,n_dev_max,tx_ty_bulk\n");
    const double v[] = {in->alpha,
                        in->lx,
                        r->xi_star,
                        in->lo,
                        in->hi,
                        (double)r->n_fit,
                        r->amp,
                        r->amp_err,
                        r->fit_rms,
                        r->pressure,
                        r->xi_eff,
                        r->xi_eff_err,
                        r->lx_eff,
                        r->x_wall,
                        r->delta_exact,
                        r->delta_eff,
                        r->delta_pred,
                        r->delta_pred_err,
                        r->delta_pred / r->delta_exact,
                        r->n_dev_max,
                        r->tx_ty_bulk};
    for (size_t k = 0; k < sizeof v / sizeof v[0]; ++k) {
        if (k) fputc(',', fp);
        if (isfinite(v[k])) fprintf(fp, "%.10g", v[k]); /* empty: not defined */
    }
    fprintf(fp, "\n");
}

int cmd_effective(cli_ctx *ctx, int argc, char **argv)
{
    double alpha = 0.0, lo = 0.4, hi = 1.0;
    int wall = 0, sonine = VG_SONINE_FULL;
    const char *fields = NULL, *out = "-";
    cli_opt opts[] = {
        {"alpha", 'a', CLI_DOUBLE, &alpha, "A", "restitution coefficient of the run (required)",
         CLI_LO_OPEN | CLI_HI_OPEN, 0.0, 1.0, NULL, 0},
        {"fields", 0, CLI_STRING, &fields, "PATH",
         "fields.csv of a dsmc or md run (x in lambda_bar, n/n_bar, T, Tx, Ty), or its run "
         "directory (required)",
         CLI_ANY, 0, 0, NULL, 0},
        {"wall", 0, CLI_CHOICE, &wall, "sawtooth|thermal",
         "driving wall of the run (default sawtooth, v_b = 1; thermal: T_w = 1)", CLI_ANY, 0, 0,
         wall_names, 0},
        {"window-lo", 0, CLI_DOUBLE, &lo, "F",
         "bulk window starts at x/L_x = F (default 0.4: past the Knudsen layer of the driving "
         "wall)",
         CLI_LO_CLOSED | CLI_HI_OPEN, 0.0, 1.0, NULL, 0},
        {"window-hi", 0, CLI_DOUBLE, &hi, "F", "bulk window ends at x/L_x = F (default 1)",
         CLI_LO_OPEN | CLI_HI_CLOSED, 0.0, 1.0, NULL, 0},
        {"sonine", 0, CLI_CHOICE, &sonine, "full|maxwell",
         "transport coefficients with a2 (full, default) or a2 = 0", CLI_ANY, 0, 0, sonine_names,
         0},
        {"out", 'o', CLI_STRING, &out, "FILE",
         "write the CSV to FILE atomically (default '-': stdout)", CLI_ANY, 0, 0, NULL, 0},
    };
    const size_t n_opts = sizeof opts / sizeof opts[0];
    const char *about =
        "The effective Navier-Stokes box of a measured y-homogeneous state (docs/stability.md\n"
        "9). The y-averaged profile gives u(x) = sqrt(a) int_x^L_x n dx'/(n_bar lambda_bar);\n"
        "in the bulk window NS says sqrt T = A cosh u. The NS box with that bulk has its\n"
        "driving wall where sinh u = e/A (sawtooth, Eq. 2.20) or cosh u = 1/A (thermal):\n"
        "xi_eff = that u and L_eff from the bulk pressure. Its exact marginal point,\n"
        "Delta_pred = Delta_c(xi_eff) L_eff/L_x, is the threshold the bulk predicts. Also\n"
        "prints the worst bulk |n/n_R - 1| against the closed form of the box's own xi* and\n"
        "the bulk T_x/T_y. One CSV row; lengths in lambda_bar.";
    int rc = cli_start(ctx, opts, n_opts, argc, argv,
                       "--alpha A --fields PATH [--wall sawtooth|thermal] [--window-lo F] "
                       "[--window-hi F] [-o FILE]",
                       about);
    if (rc >= 0) return rc;
    if (!cli_given(opts, n_opts, "alpha") || !fields) {
        cli_error("give --alpha and --fields (see 'vibrogas effective --help')");
        return VG_EXIT_USAGE;
    }
    if (!(lo < hi)) {
        cli_error("--window-lo %g must be below --window-hi %g", lo, hi);
        return VG_EXIT_USAGE;
    }
    if (!(vg_transport_a(alpha, (vg_sonine)sonine) > 0.0)) {
        cli_error("a(alpha = %g) <= 0 (kappa* < mu*): no reference state", alpha);
        return VG_EXIT_USAGE;
    }
    char path[4096];
    struct stat sb;
    if (stat(fields, &sb) == 0 && S_ISDIR(sb.st_mode)) {
        if (vg_io_join(path, sizeof path, fields, "fields.csv") != VG_OK) {
            cli_error("%s", vg_errmsg());
            return VG_EXIT_USAGE;
        }
    } else {
        snprintf(path, sizeof path, "%s", fields);
    }
    cli_field f;
    if ((rc = cli_read_fields(path, &f)) != VG_EXIT_OK) return rc;
    const size_t mx = f.mx, my = f.my;
    double *col = malloc(3 * mx * sizeof *col);
    if (!col) {
        cli_field_free(&f);
        cli_error("out of memory");
        return VG_EXIT_RUNTIME;
    }
    double *cn = col, *cT = col + mx, *cr = col + 2 * mx;
    int have_r = 1;
    for (size_t i = 0; i < mx; ++i) {
        double s = 0.0, st = 0.0, sr = 0.0, wr = 0.0;
        for (size_t j = 0; j < my; ++j) {
            const size_t b = j * mx + i;
            if (!(f.n[b] > 0.0)) continue;
            s += f.n[b];
            st += f.n[b] * f.T[b];
            if (isfinite(f.Tx[b]) && isfinite(f.Ty[b]) && f.Ty[b] > 0.0) {
                sr += f.n[b] * f.Tx[b] / f.Ty[b];
                wr += f.n[b];
            }
        }
        cn[i] = s / (double)my;
        cT[i] = s > 0.0 ? st / s : NAN;
        cr[i] = wr > 0.0 ? sr / wr : NAN;
        if (!(wr > 0.0)) have_r = 0;
    }
    const double lx = 2.0 * f.x_first * (double)mx;
    cli_field_free(&f);
    vg_effective_input in = {.alpha = alpha,
                             .sonine = (vg_sonine)sonine,
                             .wall = wall == 2 ? VG_STABILITY_THERMAL : VG_STABILITY_VIBRATING,
                             .lx = lx,
                             .m = mx,
                             .n = cn,
                             .T = cT,
                             .tx_ty = have_r ? cr : NULL,
                             .lo = lo,
                             .hi = hi};
    vg_effective r;
    if (vg_effective_eval(&in, &r) != VG_OK) {
        free(col);
        cli_error("%s: %s", path, vg_errmsg());
        return VG_EXIT_USAGE;
    }
    free(col);
    if (!isfinite(r.xi_eff))
        cli_warn("the bulk has no NS wall of this kind (A = %g): no prediction", r.amp);
    else if (!isfinite(r.delta_pred))
        cli_warn("xi_eff = %g has no exact marginal point for this wall: no prediction", r.xi_eff);
    else if (!(r.delta_pred_err < r.delta_pred))
        cli_warn("the prediction's error (%g) is not smaller than the value (%g)", r.delta_pred_err,
                 r.delta_pred);
    if (!strcmp(out, "-")) {
        write_row(stdout, &in, &r);
        if (fflush(stdout) != 0 || ferror(stdout)) {
            cli_error("writing to stdout failed");
            return VG_EXIT_RUNTIME;
        }
        return VG_EXIT_OK;
    }
    vg_afile *af = NULL;
    if (vg_afile_open(out, &af) != VG_OK) {
        cli_error("%s", vg_errmsg());
        return VG_EXIT_RUNTIME;
    }
    write_row(vg_afile_stream(af), &in, &r);
    if (vg_afile_commit(af) != VG_OK) {
        cli_error("%s", vg_errmsg());
        return VG_EXIT_RUNTIME;
    }
    return VG_EXIT_OK;
}
