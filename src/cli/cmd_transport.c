/* SPDX-License-Identifier: GPL-3.0-or-later */
/* vibrogas transport: CSV table of the reduced transport coefficients at one alpha or a range. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "vibrogas/io.h"
#include "vibrogas/transport.h"

static const char *const sonine_names[] = {"full", "maxwell", NULL};

static int write_rows(FILE *fp, const cli_range *alpha, vg_sonine sonine)
{
    fprintf(fp, "alpha,kappa_star,mu_star,zeta_star,a2,a,e\n");
    for (size_t i = 0; i < alpha->n; ++i) {
        vg_transport t;
        const double al = cli_range_at(alpha, i);
        if (vg_transport_eval(al, sonine, &t) != VG_OK) {
            cli_error("transport at alpha = %g: %s", al, vg_errmsg());
            return VG_EXIT_RUNTIME;
        }
        fprintf(fp, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", t.alpha, t.kappa_star, t.mu_star,
                t.zeta_star, t.a2, t.a, t.e);
    }
    return VG_EXIT_OK;
}

int cmd_transport(cli_ctx *ctx, int argc, char **argv)
{
    cli_range alpha = {0};
    int sonine = VG_SONINE_FULL;
    const char *out = "-";
    cli_opt opts[] = {
        {"alpha", 'a', CLI_RANGE, &alpha, "A|MIN:MAX:N",
         "restitution coefficient, one value or N points from MIN to MAX (required)",
         CLI_LO_OPEN | CLI_HI_CLOSED, 0.0, 1.0, NULL, 0},
        {"sonine", 0, CLI_CHOICE, &sonine, "full|maxwell",
         "first Sonine coefficients with a2 (full, default) or with a2 = 0", CLI_ANY, 0, 0,
         sonine_names, 0},
        {"out", 'o', CLI_STRING, &out, "FILE",
         "write the CSV to FILE atomically (default '-': stdout)", CLI_ANY, 0, 0, NULL, 0},
    };
    const size_t n_opts = sizeof opts / sizeof opts[0];
    const char *about =
        "Reduced Navier-Stokes coefficients of the dilute inelastic hard-disk gas (first Sonine\n"
        "approximation, docs/theory.md): kappa* and mu* (heat flux, Eq. 2.5), zeta* (cooling\n"
        "rate, Eq. 2.7), a2 (HCS fourth cumulant, a2 = <c^4>/2 - 1; 0 with --sonine maxwell),\n"
        "a = pi zeta*/(16 (kappa* - mu*)) (Eq. 2.17) and e = sqrt(2a/pi)/zeta* (Eq. 2.20, in\n"
        "units of sqrt(m) v_b; inf at alpha = 1). One CSV row per alpha. a < 0 (e = nan) below\n"
        "alpha = 0.3186 (full) or 0.2 (maxwell): kappa* < mu* there and no reference state exists.";
    int rc = cli_start(ctx, opts, n_opts, argc, argv,
                       "--alpha A|MIN:MAX:N [--sonine full|maxwell] [-o FILE]", about);
    if (rc >= 0) return rc;
    if (!cli_given(opts, n_opts, "alpha")) {
        cli_error("--alpha is required (see 'vibrogas transport --help')");
        return VG_EXIT_USAGE;
    }
    if (vg_transport_a(alpha.min, (vg_sonine)sonine) < 0.0)
        cli_warn("a(alpha) < 0 for alpha = %g: kappa* < mu*, no reference state there", alpha.min);

    if (!strcmp(out, "-")) {
        rc = write_rows(stdout, &alpha, (vg_sonine)sonine);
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
    rc = write_rows(vg_afile_stream(f), &alpha, (vg_sonine)sonine);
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
