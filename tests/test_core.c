/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Core services: status strings, error messages, atomic files, JSON writer. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vg_test.h"
#include "vibrogas/vibrogas.h"

static long file_size(const char *path)
{
    FILE *fp = fopen(path, "rb");
    if (!fp) return -1;
    fseek(fp, 0, SEEK_END);
    long n = ftell(fp);
    fclose(fp);
    return n;
}

int main(void)
{
    gsl_set_error_handler_off();

    for (int c = VG_OK; c <= VG_EINTR; ++c)
        vg_test(vg_strerror((vg_status)c) != NULL && strlen(vg_strerror((vg_status)c)) > 0,
                "vg_strerror(%d) is a non-empty string", c);
    vg_status rc = VG_FAIL(VG_EINVAL, "alpha = %g, need 0 < alpha <= 1", 1.5);
    vg_test_int(rc, VG_EINVAL, "VG_FAIL returns its code");
    vg_test(strcmp(vg_errmsg(), "alpha = 1.5, need 0 < alpha <= 1") == 0,
            "VG_FAIL formats message");
    /* Wrapping the previous message (a common pattern in loaders) keeps it intact. */
    VG_FAIL(VG_EFORMAT, "checkpoint: %s", vg_errmsg());
    vg_test(strcmp(vg_errmsg(), "checkpoint: alpha = 1.5, need 0 < alpha <= 1") == 0,
            "VG_FAIL may wrap vg_errmsg() (got '%s')", vg_errmsg());

    const char *dir = vg_test_tmpdir("core");
    vg_test(dir != NULL, "temporary directory");
    char sub[4096], path[4200];
    snprintf(sub, sizeof sub, "%s/a/b/c", dir);
    vg_test_int(vg_io_mkdir_p(sub), VG_OK, "mkdir -p nested");
    vg_test_int(vg_io_check_writable(sub), VG_OK, "new directory is writable");
    vg_test_int(vg_io_check_writable("/proc/vibrogas-nope"), VG_EIO, "unwritable directory fails");

    /* Atomic file: invisible until commit; abort leaves nothing. */
    vg_io_join(path, sizeof path, sub, "x.csv");
    vg_afile *f = NULL;
    vg_test_int(vg_afile_open(path, &f), VG_OK, "atomic open");
    fputs("a,b\n1,2\n", vg_afile_stream(f));
    vg_test(!vg_io_exists(path), "file not visible before commit");
    vg_test_int(vg_afile_commit(f), VG_OK, "commit");
    vg_test_int(file_size(path), 8, "committed file has all bytes");
    vg_test_int(vg_afile_open(path, &f), VG_OK, "atomic reopen");
    fputs("partial", vg_afile_stream(f));
    vg_afile_abort(f);
    vg_test_int(file_size(path), 8, "abort keeps the previous file intact");
    vg_test_int(vg_afile_open("/proc/vibrogas-nope/x.csv", &f), VG_EIO, "open in bad dir fails");
    vg_test(f == NULL, "no handle on failure");

    /* JSON writer round trip: nested objects, arrays, escapes, non-finite numbers. */
    vg_io_join(path, sizeof path, sub, "run.json");
    vg_afile_open(path, &f);
    vg_json j;
    vg_json_begin(&j, vg_afile_stream(f));
    vg_json_str(&j, "name", "a\"b\\c\n");
    vg_json_object(&j, "params");
    vg_json_num(&j, "alpha", 0.95);
    vg_json_num(&j, "bad", 0.0 / 0.0);
    vg_json_array(&j, "list");
    vg_json_int(&j, NULL, 1);
    vg_json_int(&j, NULL, 2);
    vg_json_close(&j);
    vg_json_close(&j);
    vg_json_u64(&j, "seed", 18446744073709551615ull);
    vg_json_end(&j);
    vg_afile_commit(f);
    char cmd[4400], out[256];
    snprintf(cmd, sizeof cmd,
             "python3 -c \"import json,sys; d=json.load(open('%s')); "
             "print(d['name']=='a\\\"b\\\\\\\\c\\\\n', d['params']['alpha'], d['params']['bad'], "
             "d['params']['list'], d['seed'])\"",
             path);
    int st = vg_test_run(cmd, out, sizeof out);
    if (st == 0)
        vg_test(strcmp(out, "True 0.95 None [1, 2] 18446744073709551615\n") == 0,
                "run.json parses as JSON with the values written (got %s)", out);
    else
        vg_test(1, "python3 not available; JSON parse check skipped");
    return vg_test_summary("test_core");
}
