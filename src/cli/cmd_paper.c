/* SPDX-License-Identifier: GPL-3.0-or-later */
/* vibrogas paper: placeholder until the module lands. */
#include "cli.h"

int cmd_paper(int argc, char **argv)
{
    (void)argc;
    (void)argv;
    cli_error("command 'paper' is not implemented yet");
    return VG_EXIT_RUNTIME;
}
