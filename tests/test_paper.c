/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Smoke test of vibrogas paper: every data file, figure and the table appear with a tiny time
 * factor. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <gsl/gsl_errno.h>

#include "vg_test.h"

static int exists(const char *dir, const char *name)
{
    char p[8192];
    struct stat sb;
    snprintf(p, sizeof p, "%s/%s", dir, name);
    return stat(p, &sb) == 0 && sb.st_size > 0;
}

int main(void)
{
    gsl_set_error_handler_off();
    char dir[4096], cmd[16384], out[65536];
    snprintf(dir, sizeof dir, "%s", vg_test_tmpdir("paper"));
    /* 2 % of the quick run lengths: only the plumbing is tested here (the physics of the
       sweeps is tested in test_sweep and measured in docs/reproduction.md). */
    snprintf(cmd, sizeof cmd,
             "cd '%s' && '%s' paper --quick --time-factor 0.02 --force -o '%s' 2>/dev/null",
             VG_SOURCE_DIR, VG_CLI, dir);
    vg_test_int(vg_test_run(cmd, out, sizeof out), 0, "vibrogas paper --quick runs");
    vg_test(strstr(out, "xi_x*") && strstr(out, "DSMC alpha=0.95 Lx=10"), "prints the table");
    const char *files[] = {"table.csv",
                           "run.json",
                           "data/fig01_theory.csv",
                           "data/fig01_points.csv",
                           "data/fig02_fields.csv",
                           "data/fig03_profiles.csv",
                           "data/fig06_rhox.csv",
                           "data/fig07_f1.csv",
                           "data/fig10_rhobar.csv",
                           "data/fig13_rates_theory.csv",
                           "data/fig13_rates_dsmc.csv",
                           "data/fig14_hydro_dsmc_a0.95_lx10.csv",
                           "data/fig14_dsmc_dsmc_a0.95_lx10.csv",
                           "dsmc_a0.95_lx10/delta_c.json"};
    for (size_t i = 0; i < sizeof files / sizeof files[0]; ++i)
        vg_test(exists(dir, files[i]), "%s written", files[i]);
    if (system("gnuplot --version >/dev/null 2>&1") == 0) {
        char name[32];
        for (int k = 1; k <= 10; ++k) {
            snprintf(name, sizeof name, "fig%02d.png", k);
            vg_test(exists(dir, name), "%s rendered", name);
        }
    }
    /* figure 14: the hydrostatic branch starts at the exact marginal point (Delta/Delta_c = 1)
       and rises within a few per cent of it (supercritical at xi* = 1.022, docs/hydro.md) */
    char hp[8192];
    snprintf(hp, sizeof hp, "%s/data/fig14_hydro_dsmc_a0.95_lx10.csv", dir);
    FILE *hf = fopen(hp, "r");
    double r0 = NAN, f0 = NAN, rl = NAN, fl = NAN;
    char line[256];
    if (hf) {
        int k = 0;
        while (fgets(line, sizeof line, hf))
            if (k++ > 0 && sscanf(line, "%lf,%lf", &rl, &fl) == 2 && isnan(r0)) {
                r0 = rl;
                f0 = fl;
            }
        fclose(hf);
    }
    vg_test(fabs(r0 - 1.0) < 1e-4 && f0 < 0.05 && rl < 1.06 && fl > 0.8,
            "figure 14 branch: from (%g, %g) to (%g, %g)", r0, f0, rl, fl);
    /* --resume over the finished run reads every case back: the same results, byte for byte
       (table.csv also holds wall-clock times, so the Fig. 1 points are compared). */
    char path[8192];
    snprintf(path, sizeof path, "%s/data/fig01_points.csv", dir);
    char *t1 = vg_test_slurp(path, NULL);
    snprintf(cmd, sizeof cmd,
             "cd '%s' && '%s' paper --quick --time-factor 0.02 --resume -o '%s' 2>/dev/null",
             VG_SOURCE_DIR, VG_CLI, dir);
    vg_test_int(vg_test_run(cmd, out, sizeof out), 0, "vibrogas paper --resume runs");
    char *t2 = vg_test_slurp(path, NULL);
    vg_test(t1 && t2 && !strcmp(t1, t2), "--resume: the same fig01_points.csv");
    free(t1);
    free(t2);
    snprintf(cmd, sizeof cmd, "'%s' paper --resume --force -o '%s' 2>&1", VG_CLI, dir);
    vg_test_int(vg_test_run(cmd, out, sizeof out), 2, "--resume with --force is a usage error");
    snprintf(cmd, sizeof cmd, "'%s' paper --quick --full -o '%s' 2>&1", VG_CLI, dir);
    vg_test_int(vg_test_run(cmd, out, sizeof out), 2, "--quick with --full is a usage error");
    return vg_test_summary("test_paper");
}
