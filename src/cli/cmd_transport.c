/* SPDX-License-Identifier: GPL-3.0-or-later */
/* vibrogas transport: placeholder until the module lands. */
#include "cli.h"

int cmd_transport(int argc, char **argv)
{
    (void)argc;
    (void)argv;
    cli_error("command 'transport' is not implemented yet");
    return VG_EXIT_RUNTIME;
}
