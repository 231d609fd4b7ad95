/* SPDX-License-Identifier: GPL-3.0-or-later */
/* vibrogas sweep: placeholder until the module lands. */
#include "cli.h"

int cmd_sweep(int argc, char **argv)
{
    (void)argc;
    (void)argv;
    cli_error("command 'sweep' is not implemented yet");
    return VG_EXIT_RUNTIME;
}
