/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Entry point of the vibrogas tool: global options and command dispatch. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "cli.h"
#include "vibrogas/core.h"

/*
 * OpenBLAS (Debian's LAPACK/BLAS when installed) starts a thread per core for every call; the
 * tool's matrices are small (the linearized hydrodynamics: a few hundred rows) and its own
 * parallelism is OpenMP over particles or cases, so those threads only cost CPU time (2.5x
 * for a 200-point spectrum, and slower in wall time). The tool asks for one BLAS thread unless
 * OPENBLAS_NUM_THREADS is set; other BLAS libraries lack the symbol and are left alone.
 */
extern void openblas_set_num_threads(int n) __attribute__((weak));

static void blas_one_thread(void)
{
    if (openblas_set_num_threads && !getenv("OPENBLAS_NUM_THREADS")) openblas_set_num_threads(1);
}

static const cli_command commands[] = {
    {"transport", cmd_transport, "transport coefficients kappa*, mu*, zeta*, a2, a, e"},
    {"refstate", cmd_refstate, "closed-form 1D reference state profiles"},
    {"marginal", cmd_marginal, "marginal stability curve Delta_c(xi_x*) (WKB, exact)"},
    {"spectrum", cmd_spectrum, "growth rates of the linearized hydrodynamics"},
    {"effective", cmd_effective, "the effective NS box of a measured 1D state, and its threshold"},
    {"hydro", cmd_hydro, "one steady 2D hydrostatic state (nonuniform past the threshold)"},
    {"bifurcation", cmd_bifurcation, "bifurcation diagram of the hydrostatic states"},
    {"dsmc", cmd_dsmc, "DSMC of the inelastic Boltzmann equation in the box"},
    {"md", cmd_md, "event-driven MD of inelastic hard disks in the box"},
    {"sweep", cmd_sweep, "sweep Delta, measure |f1| and locate Delta_c"},
    {"paper", cmd_paper, "regenerate the data and figures of the paper"},
    {"atlas", cmd_atlas, "the marginal curve from simulation: Delta_c at many (alpha, xi*)"},
};
static const size_t n_commands = sizeof commands / sizeof commands[0];

static void usage(FILE *fp)
{
    fprintf(fp, "usage: vibrogas [--help] [--version] COMMAND [OPTIONS]\n\n"
                "Dilute granular gas driven by a vibrating wall: theory, DSMC and MD.\n\n"
                "commands:\n");
    for (size_t i = 0; i < n_commands; ++i)
        fprintf(fp, "  %-12s %s\n", commands[i].name, commands[i].summary);
    fprintf(fp, "\nRun 'vibrogas COMMAND --help' for the options of a command.\n");
}

/* Runs one command in @p ctx. */
static int run_command(cli_ctx *ctx, int argc, char **argv)
{
    const char *name = argv[1];
    if (!strcmp(name, "--help") || !strcmp(name, "-h") || !strcmp(name, "help")) {
        usage(stdout);
        return VG_EXIT_OK;
    }
    if (!strcmp(name, "--version") || !strcmp(name, "-V")) {
        printf("vibrogas %s (git %s, %s, max threads %d%s)\n", vg_version(), vg_githash(),
#ifdef _OPENMP
               "OpenMP",
#else
               "no OpenMP",
#endif
               vg_max_threads(),
#ifdef VG_HAVE_MPI
               ", MPI"
#else
               ""
#endif
        );
        return VG_EXIT_OK;
    }
    for (size_t i = 0; i < n_commands; ++i)
        if (!strcmp(name, commands[i].name)) {
            ctx->command = commands[i].name;
            int rc = commands[i].run(ctx, argc - 1, argv + 1);
            if (rc != VG_EXIT_OK) cli_outdir_abandon(ctx);
            return rc;
        }
    if (name[0] == '-')
        cli_error("unknown option '%s' (see 'vibrogas --help')", name);
    else
        cli_error("unknown command '%s' (see 'vibrogas --help')", name);
    return VG_EXIT_USAGE;
}

int main(int argc, char **argv)
{
    gsl_set_error_handler_off();
    blas_one_thread();
    if (argc < 2) {
        usage(stderr);
        return VG_EXIT_USAGE;
    }
    cli_ctx ctx;
    cli_ctx_init(&ctx, argc, argv, commands, n_commands);
    if (cli_mpi_init(&ctx, &argc, &argv) != 0) {
        cli_error("MPI could not be started");
        return VG_EXIT_RUNTIME;
    }
    /* Under mpirun the other ranks run the cases rank 0 hands them (sweep, paper) and
     * nothing else. */
    int rc = ctx.mpi_rank == 0 ? run_command(&ctx, argc, argv) : cli_mpi_worker(&ctx);
    cli_mpi_finish(&ctx);
    cli_ctx_free(&ctx);
    return rc;
}
