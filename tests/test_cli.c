/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Command-line conventions: help, version, exit statuses and one-line errors. */
#include <stdio.h>
#include <string.h>

#include "vg_test.h"

static int run(const char *args, char *out, size_t cap)
{
    char cmd[2048];
    snprintf(cmd, sizeof cmd, "'%s' %s 2>&1", VG_CLI, args);
    return vg_test_run(cmd, out, cap);
}

int main(void)
{
    char out[16384];
    vg_test_int(run("--help", out, sizeof out), 0, "--help exits 0");
    vg_test(strstr(out, "usage: vibrogas") != NULL, "--help prints usage");
    vg_test_int(run("--version", out, sizeof out), 0, "--version exits 0");
    vg_test(strncmp(out, "vibrogas ", 9) == 0, "--version names the program");
    vg_test_int(run("", out, sizeof out), 2, "no command is a usage error");
    vg_test_int(run("frobnicate", out, sizeof out), 2, "unknown command exits 2");
    vg_test(strncmp(out, "vibrogas: error: unknown command 'frobnicate'", 45) == 0,
            "unknown command has a one-line error");
    return vg_test_summary("test_cli");
}
