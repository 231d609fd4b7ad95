/* SPDX-License-Identifier: GPL-3.0-or-later */
/* vibrogas md: placeholder until the module lands. */
#include "cli.h"

int cmd_md(int argc, char **argv)
{
    (void)argc;
    (void)argv;
    cli_error("command 'md' is not implemented yet");
    return VG_EXIT_RUNTIME;
}
