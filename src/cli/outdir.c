/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Output-directory policy: never overwrite a previous run unless asked; fail early if unwritable.
 */
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "vibrogas/io.h"

/* The directories cli_prepare_outdir created, outermost first, for cli_outdir_abandon(). */
#define MAX_CREATED 32
static char created[MAX_CREATED][4096];
static size_t n_created;

/* Records the components of @p dir that do not exist yet (before they are created). */
static void note_missing(const char *dir)
{
    n_created = 0;
    char buf[4096];
    size_t len = strlen(dir);
    if (len >= sizeof buf) return;
    memcpy(buf, dir, len + 1);
    for (size_t i = 1; i <= len && n_created < MAX_CREATED; ++i) {
        if (buf[i] != '/' && buf[i] != '\0') continue;
        if (buf[i - 1] == '/') continue; /* "a//b" */
        char c = buf[i];
        buf[i] = '\0';
        if (!vg_io_exists(buf)) memcpy(created[n_created++], buf, i + 1);
        buf[i] = c;
    }
}

void cli_outdir_abandon(void)
{
    /* rmdir removes only empty directories: whatever a run wrote stays. */
    while (n_created > 0 && rmdir(created[n_created - 1]) == 0)
        n_created--;
    n_created = 0;
}

int cli_prepare_outdir(const char *dir, int force)
{
    if (!dir || !*dir) {
        cli_error("the output directory name is empty");
        return VG_EXIT_USAGE;
    }
    char run[4096], ckpt[4096];
    if (vg_io_join(run, sizeof run, dir, "run.json") != VG_OK ||
        vg_io_join(ckpt, sizeof ckpt, dir, "checkpoint.vgck") != VG_OK) {
        cli_error("output directory name '%s' is too long", dir);
        return VG_EXIT_USAGE;
    }
    if (!force && vg_io_exists(run)) {
        cli_error("'%s' holds the results of a previous run (%s); use --force to overwrite them, "
                  "or another --out",
                  dir, run);
        return VG_EXIT_USAGE;
    }
    if (!force && vg_io_exists(ckpt)) {
        cli_error("'%s' holds the checkpoint of an unfinished run (%s); use --resume %s to "
                  "continue it, or --force to start afresh",
                  dir, ckpt, dir);
        return VG_EXIT_USAGE;
    }
    note_missing(dir);
    if (vg_io_check_writable(dir) != VG_OK) {
        cli_error("%s", vg_errmsg());
        cli_outdir_abandon();
        return VG_EXIT_RUNTIME;
    }
    /* A stale checkpoint must not be resumed into the new run's results. */
    if (force && remove(ckpt) != 0 && errno != ENOENT) {
        cli_error("cannot remove the previous run's checkpoint '%s': %s", ckpt, strerror(errno));
        return VG_EXIT_RUNTIME;
    }
    return VG_EXIT_OK;
}

int cli_prepare_resume(const char *dir)
{
    if (!dir || !*dir) {
        cli_error("--resume needs a run directory");
        return VG_EXIT_USAGE;
    }
    if (!vg_io_exists(dir)) {
        cli_error("cannot resume: run directory '%s' does not exist", dir);
        return VG_EXIT_RUNTIME;
    }
    if (vg_io_check_writable(dir) != VG_OK) {
        cli_error("%s", vg_errmsg());
        return VG_EXIT_RUNTIME;
    }
    return VG_EXIT_OK;
}
