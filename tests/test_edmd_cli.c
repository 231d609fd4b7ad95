/* SPDX-License-Identifier: GPL-3.0-or-later */
/* vibrogas md through the tool: option errors, output files, energy bookkeeping of timeseries.csv,
 * reproducibility. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vg_test.h"

/* The number after "key": in run.json text @p js (NAN if absent). */
static double json_num(const char *js, const char *key)
{
    char pat[128];
    snprintf(pat, sizeof pat, "\"%s\": ", key);
    const char *p = js ? strstr(js, pat) : NULL;
    return p ? strtod(p + strlen(pat), NULL) : NAN;
}

static int md(const char *args, char *out, size_t cap)
{
    char cmd[4096];
    snprintf(cmd, sizeof cmd, "'%s' md %s 2>&1", VG_CLI, args);
    return vg_test_run(cmd, out, cap);
}

/* --init-from DIR: the same disks (same box and count: the source's final kinetic energy
 * exactly), a random half of them in a box half as wide, and a refusal when too few. */
static void init_from(void)
{
    char a[1024], cmd[4096], out[4096], p[2048];
    snprintf(a, sizeof a, "%s", vg_test_tmpdir("md_from"));
    snprintf(cmd, sizeof cmd,
             "--alpha 0.9 --nu 0.02 --lx 60 --delta 1 --time 300 --seed 5 -q -o %s/a", a);
    vg_test_int(md(cmd, out, sizeof out), 0, "source run");
    snprintf(
        cmd, sizeof cmd,
        "--alpha 0.9 --nu 0.02 --lx 60 --delta 1 --time 10 --seed 6 --init-from %s/a -q -o %s/b", a,
        a);
    vg_test_int(md(cmd, out, sizeof out), 0, "--init-from the source, same box");
    snprintf(p, sizeof p, "%s/a/run.json", a);
    char *ja = vg_test_slurp(p, NULL);
    snprintf(p, sizeof p, "%s/b/run.json", a);
    char *jb = vg_test_slurp(p, NULL);
    const double ka = json_num(ja, "kinetic_energy_final"),
                 kb = json_num(jb, "kinetic_energy_initial");
    vg_test(ka > 0 && ka == kb, "it starts with the source's final kinetic energy exactly (%.17g)",
            kb);
    vg_test(jb && strstr(jb, "\"init\": \"particles\""), "run.json names the particle start");
    free(ja);
    free(jb);
    snprintf(cmd, sizeof cmd,
             "--alpha 0.9 --nu 0.02 --lx 60 --delta 0.5 --time 10 --seed 6 --init-from %s/a -q -o "
             "%s/c",
             a, a);
    vg_test_int(md(cmd, out, sizeof out), 0,
                "--init-from into a box half as wide (half the disks)");
    snprintf(cmd, sizeof cmd,
             "--alpha 0.9 --nu 0.02 --lx 60 --delta 2 --time 10 --init-from %s/a -q -o %s/d", a, a);
    vg_test_int(md(cmd, out, sizeof out), 2, "--init-from a run with fewer disks is refused");
    vg_test(strstr(out, "fewer than this run's") && strchr(out, '\n') == out + strlen(out) - 1,
            "one-line error: %s", out);
    snprintf(cmd, sizeof cmd,
             "--alpha 0.9 --nu 0.02 --lx 60 --delta 1 --time 20 --init refstate -q -o %s/r", a);
    vg_test_int(md(cmd, out, sizeof out), 0, "--init refstate runs");
    snprintf(p, sizeof p, "%s/r/run.json", a);
    char *jr = vg_test_slurp(p, NULL);
    vg_test(jr && strstr(jr, "\"init\": \"refstate\""), "run.json names the reference-state start");
    free(jr);
    snprintf(cmd, sizeof cmd,
             "--alpha 0.9 --nu 0.02 --lx 60 --delta 1 --wall periodic --time 20 --init refstate -q "
             "-o %s/rp",
             a);
    vg_test_int(md(cmd, out, sizeof out), 2, "--init refstate in a periodic box is a usage error");
}

int main(void)
{
    gsl_set_error_handler_off();
    char cmd[8192], buf[65536];
    snprintf(cmd, sizeof cmd, "%s md --help", VG_CLI);
    vg_test_int(vg_test_run(cmd, buf, sizeof buf), 0, "md --help exits 0");
    vg_test(strstr(buf, "--alpha") && strstr(buf, "--tc"), "help lists the options");
    const char *dir = vg_test_tmpdir("edmd_cli");
    snprintf(cmd, sizeof cmd, "%s md --alpha 1.5 -o %s/x 2>&1", VG_CLI, dir);
    vg_test_int(vg_test_run(cmd, buf, sizeof buf), 2, "alpha out of range: exit 2");
    vg_test(strstr(buf, "vibrogas: error: --alpha") != NULL, "one-line error names --alpha");
    snprintf(cmd, sizeof cmd, "%s md --nu 0.01 --particles 10 -o %s/x 2>&1", VG_CLI, dir);
    vg_test_int(vg_test_run(cmd, buf, sizeof buf), 2, "--nu with --particles: exit 2");
    snprintf(cmd, sizeof cmd, "%s md --alpha 0.9 2>&1", VG_CLI);
    vg_test_int(vg_test_run(cmd, buf, sizeof buf), 2, "missing -o: exit 2");
    snprintf(cmd, sizeof cmd, "%s md --alpha 0.9 --grid 100000:100000 --time 1 -o %s/g 2>&1",
             VG_CLI, dir);
    vg_test_int(vg_test_run(cmd, buf, sizeof buf), 2, "grid too large for memory: exit 2");
    vg_test(strstr(buf, "vibrogas: error: --grid") != NULL, "one-line error names --grid");
    /* Found after the output directory was created: the empty directory is removed. */
    snprintf(cmd, sizeof cmd,
             "%s md --alpha 0.9 --nu 0.01 --lx 50 --delta 2 --time 100 --transient 200 "
             "-o %s/t/u 2>&1",
             VG_CLI, dir);
    vg_test_int(vg_test_run(cmd, buf, sizeof buf), 2, "--transient longer than the run: exit 2");
    snprintf(cmd, sizeof cmd, "test ! -e '%s/t'", dir);
    vg_test_int(system(cmd), 0, "the usage error leaves no empty output directory");

    /* A short thermal-wall run (N = 64, 50 x 100 sigma) twice with the same seed. */
    char d1[4096], d2[4096], p[4200];
    snprintf(d1, sizeof d1, "%s/run1", dir);
    snprintf(d2, sizeof d2, "%s/run2", dir);
    for (int k = 0; k < 2; ++k) {
        snprintf(cmd, sizeof cmd,
                 "%s md --alpha 0.9 --nu 0.01 --lx 50 --delta 2 --wall thermal --time 4000 "
                 "--transient 1000 --grid 10:4 --seed 7 --dump-every 1000 -q -o %s 2>&1",
                 VG_CLI, k ? d2 : d1);
        vg_test_int(vg_test_run(cmd, buf, sizeof buf), 0, "md run %d exits 0 (%s)", k, buf);
    }
    snprintf(p, sizeof p, "%s/timeseries.csv", d1);
    FILE *f = fopen(p, "r");
    vg_test(f != NULL, "timeseries.csv written");
    if (f) {
        char line[1024];
        vg_test(fgets(line, sizeof line, f) &&
                    !strcmp(line, "t,kinetic_energy,wall_power,dissipation,collisions\n"),
                "timeseries header");
        double t, e, w, d, tp = 0, ep = 0;
        unsigned long long c, cp = 0;
        int rows = 0, balance = 1, mono = 1;
        double worst = 0;
        while (fscanf(f, "%lf,%lf,%lf,%lf,%llu", &t, &e, &w, &d, &c) == 5) {
            if (rows == 0) {
                vg_test(t == 0 && w == 0 && d == 0 && c == 0, "first row at t = 0 with zero rates");
            } else {
                /* E(t_k) - E(t_k-1) = (wall_power - dissipation) (t_k - t_k-1), exactly up to
                 * the printed digits: both sides come from the same ledger. */
                double lhs = e - ep, rhs = (w - d) * (t - tp);
                double err = fabs(lhs - rhs) / (fabs(e) + 1e-300);
                worst = fmax(worst, err);
                balance &= err < 1e-10;
                mono &= c >= cp && t > tp;
            }
            tp = t;
            ep = e;
            cp = c;
            rows++;
        }
        fclose(f);
        vg_test(rows == 201, "%d rows (200 intervals + t = 0)", rows);
        vg_test(balance, "energy balance per row (worst %.2g of E)", worst);
        vg_test(mono, "time and collisions increase");
        vg_test_rel(tp, 4000, 1e-12, "last row at the end of the run");
    }
    snprintf(p, sizeof p, "%s/fields.csv", d1);
    f = fopen(p, "r");
    vg_test(f != NULL, "fields.csv written");
    if (f) {
        char line[1024];
        vg_test(fgets(line, sizeof line, f) && !strcmp(line, "x,y,n,T,Tx,Ty,ux,uy\n"),
                "fields header");
        double v[8], sna = 0, xmax = 0;
        int rows = 0;
        while (fscanf(f, "%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &v[0], &v[1], &v[2], &v[3], &v[4],
                      &v[5], &v[6], &v[7]) == 8) {
            /* Reachable area of the bin (5 x 25 sigma bins; centres stay 0.5 from the walls). */
            int ix = rows % 10, iy = rows / 10;
            double ax = (ix == 0 || ix == 9) ? 4.5 : 5.0, ay = (iy == 0 || iy == 3) ? 24.5 : 25.0;
            sna += v[2] * ax * ay;
            xmax = fmax(xmax, v[0]);
            rows++;
        }
        fclose(f);
        vg_test_int(rows, 40, "10 x 4 bins");
        /* n is the count per reachable area over n_bar = N/(L_x L_y), so the reachable-area
         * weighted sum of n/n_bar is L_x L_y = 5000 exactly (every disk is counted once). */
        vg_test_rel(sna, 5000.0, 1e-12, "sum of n/n_bar times reachable bin area is L_x L_y");
        /* x in lambda_bar: last bin centre at 0.95 L_x / lambda_bar, lambda_bar = 1/(2 sqrt 2
         * n_bar), n_bar = 64/(50*100) (N = round(4 * 0.01 * 5000 / pi) = 64). */
        double lam = 1.0 / (2.0 * sqrt(2.0) * 64.0 / 5000.0);
        vg_test_rel(xmax, 0.95 * 50.0 / lam, 1e-12, "x reported in lambda_bar");
    }
    snprintf(p, sizeof p, "%s/run.json", d1);
    char *js = vg_test_slurp(p, NULL);
    vg_test(js && strstr(js, "\"xi_x\"") && strstr(js, "\"tc_fraction\"") &&
                strstr(js, "\"units\""),
            "run.json has xi_x, tc_fraction and units");
    free(js);
    /* frames 0..4 at t = 0, 1000, ..., 4000 as numbered files, N + 2 lines each */
    int frames_ok = 1;
    for (int k = 0; k < 5; ++k) {
        snprintf(p, sizeof p, "%s/snapshot_%06d.xyz", d1, k);
        char *xyz = vg_test_slurp(p, NULL);
        int lines = 0;
        for (char *q = xyz; q && *q; ++q)
            lines += *q == '\n';
        frames_ok &=
            xyz && lines == 64 + 2 && strstr(xyz, "Lattice=\"50 0 0 0 100 0 0 0 1\"") != NULL;
        free(xyz);
    }
    vg_test(frames_ok, "5 extended-XYZ frames of N + 2 lines with the lattice line");
    char q1[4200], q2[4200];
    snprintf(q1, sizeof q1, "%s/fields.csv", d1);
    snprintf(q2, sizeof q2, "%s/fields.csv", d2);
    char *a = vg_test_slurp(q1, NULL), *b = vg_test_slurp(q2, NULL);
    vg_test(a && b && !strcmp(a, b), "same seed: identical fields.csv");
    free(a);
    free(b);
    /* Resumed: a run with --checkpoint-every 1500 leaves its last checkpoint at t = 3000;
     * --resume continues from there to t = 4000 and rewrites the outputs, which must be the
     * same bytes as those of the uninterrupted run (run1). */
    char d3[4096];
    snprintf(d3, sizeof d3, "%s/run3", dir);
    snprintf(cmd, sizeof cmd,
             "%s md --alpha 0.9 --nu 0.01 --lx 50 --delta 2 --wall thermal --time 4000 "
             "--transient 1000 --grid 10:4 --seed 7 --checkpoint-every 1500 -q -o %s 2>&1",
             VG_CLI, d3);
    vg_test_int(vg_test_run(cmd, buf, sizeof buf), 0, "run with checkpoints exits 0 (%s)", buf);
    snprintf(p, sizeof p, "%s/checkpoint.vgck", d3);
    FILE *ckf = fopen(p, "rb");
    vg_test(ckf != NULL, "checkpoint.vgck written");
    if (ckf) fclose(ckf);
    snprintf(cmd, sizeof cmd, "%s md --resume %s -q 2>&1", VG_CLI, d3);
    int rrc = vg_test_run(cmd, buf, sizeof buf);
    vg_test_int(rrc, 0, "--resume from the last checkpoint exits 0 (%s)", buf);
    snprintf(q1, sizeof q1, "%s/fields.csv", d3);
    snprintf(q2, sizeof q2, "%s/timeseries.csv", d3);
    char p1[4200];
    snprintf(p1, sizeof p1, "%s/timeseries.csv", d1);
    a = vg_test_slurp(q2, NULL);
    b = vg_test_slurp(p1, NULL);
    vg_test(a && b && !strcmp(a, b),
            "resumed run: timeseries.csv identical to the uninterrupted run");
    free(a);
    free(b);
    snprintf(p1, sizeof p1, "%s/fields.csv", d1);
    a = vg_test_slurp(q1, NULL);
    b = vg_test_slurp(p1, NULL);
    vg_test(a && b && !strcmp(a, b), "resumed run: fields.csv identical to the uninterrupted run");
    free(a);
    free(b);
    init_from();
    return vg_test_summary("test_edmd_cli");
}
