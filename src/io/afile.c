/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Atomic output files (temporary file, fsync, rename) and output directories. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "vibrogas/io.h"

struct vg_afile {
    FILE *fp;
    char *path;
    char *tmp;
};

vg_status vg_io_join(char *buf, size_t cap, const char *dir, const char *name)
{
    int n = snprintf(buf, cap, "%s/%s", dir, name);
    if (n < 0 || (size_t)n >= cap) return VG_FAIL(VG_EINVAL, "path '%s/%s' is too long", dir, name);
    return VG_OK;
}

vg_status vg_afile_open(const char *path, vg_afile **out)
{
    *out = NULL;
    vg_afile *f = calloc(1, sizeof *f);
    if (!f) return VG_FAIL(VG_ENOMEM, "allocating a file handle");
    size_t len = strlen(path);
    f->path = malloc(len + 1);
    f->tmp = malloc(len + 32);
    if (!f->path || !f->tmp) {
        free(f->path);
        free(f->tmp);
        free(f);
        return VG_FAIL(VG_ENOMEM, "allocating a file name");
    }
    memcpy(f->path, path, len + 1);
    snprintf(f->tmp, len + 32, "%s.tmp.%ld", path, (long)getpid());
    f->fp = fopen(f->tmp, "wb");
    if (!f->fp) {
        int e = errno;
        free(f->path);
        free(f->tmp);
        free(f);
        return VG_FAIL(VG_EIO, "cannot write '%s': %s", path, strerror(e));
    }
    *out = f;
    return VG_OK;
}

FILE *vg_afile_stream(vg_afile *f)
{
    return f->fp;
}

static void afile_release(vg_afile *f)
{
    free(f->path);
    free(f->tmp);
    free(f);
}

vg_status vg_afile_commit(vg_afile *f)
{
    int bad = ferror(f->fp);
    if (fflush(f->fp) != 0) bad = 1;
    if (!bad && fsync(fileno(f->fp)) != 0) bad = 1;
    int e = errno;
    if (fclose(f->fp) != 0) bad = 1;
    if (bad) {
        remove(f->tmp);
        vg_status rc = VG_FAIL(VG_EIO, "writing '%s' failed: %s", f->path, strerror(e ? e : EIO));
        afile_release(f);
        return rc;
    }
    if (rename(f->tmp, f->path) != 0) {
        e = errno;
        remove(f->tmp);
        vg_status rc = VG_FAIL(VG_EIO, "renaming to '%s' failed: %s", f->path, strerror(e));
        afile_release(f);
        return rc;
    }
    afile_release(f);
    return VG_OK;
}

void vg_afile_abort(vg_afile *f)
{
    if (!f) return;
    fclose(f->fp);
    remove(f->tmp);
    afile_release(f);
}

int vg_io_exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

vg_status vg_io_mkdir_p(const char *dir)
{
    size_t len = strlen(dir);
    if (len == 0) return VG_FAIL(VG_EINVAL, "empty directory name");
    char *buf = malloc(len + 1);
    if (!buf) return VG_FAIL(VG_ENOMEM, "allocating a path");
    memcpy(buf, dir, len + 1);
    for (size_t i = 1; i <= len; ++i) {
        if (buf[i] == '/' || buf[i] == '\0') {
            char c = buf[i];
            buf[i] = '\0';
            if (mkdir(buf, 0777) != 0 && errno != EEXIST) {
                int e = errno;
                vg_status rc =
                    VG_FAIL(VG_EIO, "cannot create directory '%s': %s", buf, strerror(e));
                free(buf);
                return rc;
            }
            buf[i] = c;
        }
    }
    free(buf);
    struct stat st;
    if (stat(dir, &st) != 0 || !S_ISDIR(st.st_mode))
        return VG_FAIL(VG_EIO, "'%s' is not a directory", dir);
    return VG_OK;
}

vg_status vg_io_check_writable(const char *dir)
{
    vg_status rc = vg_io_mkdir_p(dir);
    if (rc != VG_OK) return rc;
    char probe[4096];
    char name[64];
    snprintf(name, sizeof name, ".vibrogas-probe.%ld", (long)getpid());
    if ((rc = vg_io_join(probe, sizeof probe, dir, name)) != VG_OK) return rc;
    FILE *fp = fopen(probe, "wb");
    if (!fp) {
        int e = errno;
        return VG_FAIL(VG_EIO, "output directory '%s' is not writable: %s", dir, strerror(e));
    }
    fclose(fp);
    remove(probe);
    return VG_OK;
}
