/* SPDX-License-Identifier: GPL-3.0-or-later */
/* vibrogas marginal: placeholder until the module lands. */
#include "cli.h"

int cmd_marginal(int argc, char **argv)
{
    (void)argc;
    (void)argv;
    cli_error("command 'marginal' is not implemented yet");
    return VG_EXIT_RUNTIME;
}
