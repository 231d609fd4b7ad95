/* SPDX-License-Identifier: GPL-3.0-or-later */
/* vibrogas refstate: placeholder until the module lands. */
#include "cli.h"

int cmd_refstate(int argc, char **argv)
{
    (void)argc;
    (void)argv;
    cli_error("command 'refstate' is not implemented yet");
    return VG_EXIT_RUNTIME;
}
