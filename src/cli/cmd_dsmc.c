/* SPDX-License-Identifier: GPL-3.0-or-later */
/* vibrogas dsmc: placeholder until the module lands. */
#include "cli.h"

int cmd_dsmc(int argc, char **argv)
{
    (void)argc;
    (void)argv;
    cli_error("command 'dsmc' is not implemented yet");
    return VG_EXIT_RUNTIME;
}
