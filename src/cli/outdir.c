/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Output-directory policy: never overwrite a previous run unless asked; fail early if unwritable.
 */
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "vibrogas/io.h"

/* What the last cli_prepare_outdir created, for cli_outdir_abandon() (in the context): its
 * directory, and the length of the prefix of that path that ends with the first component that
 * did not exist (0: nothing was created). */
static void note_missing(cli_ctx *ctx, const char *dir)
{
    char *made = ctx->made;
    ctx->made_top = 0;
    size_t len = strlen(dir);
    if (len >= sizeof ctx->made) return;
    memcpy(made, dir, len + 1);
    for (size_t i = 1; i <= len; ++i) {
        if (made[i] != '/' && made[i] != '\0') continue;
        char c = made[i];
        made[i] = '\0';
        int missing = !vg_io_exists(made);
        made[i] = c;
        if (missing) {
            ctx->made_top = i;
            return;
        }
    }
}

void cli_outdir_abandon(cli_ctx *ctx)
{
    char *made = ctx->made;
    size_t made_top = ctx->made_top;
    /* Innermost first; rmdir removes only empty directories, so whatever a run wrote stays. */
    size_t len = strlen(made);
    while (len > 1 && made[len - 1] == '/')
        --len;
    while (made_top > 0 && len >= made_top) {
        made[len] = '\0';
        if (rmdir(made) != 0) break;
        while (len > 0 && made[len - 1] != '/')
            --len;
        while (len > 0 && made[len - 1] == '/')
            --len;
    }
    ctx->made_top = 0;
}

int cli_prepare_outdir(cli_ctx *ctx, const char *dir, int force)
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
    note_missing(ctx, dir);
    if (vg_io_check_writable(dir) != VG_OK) {
        cli_error("%s", vg_errmsg());
        cli_outdir_abandon(ctx);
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
