/* SPDX-License-Identifier: GPL-3.0-or-later */
/* vibrogas dsmc: usage errors, output files and columns, and 1 vs 2 threads byte-identical. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "vg_test.h"

static int run(const char *args, char *out, size_t cap)
{
    char cmd[4096];
    snprintf(cmd, sizeof cmd, "'%s' dsmc %s 2>&1", VG_CLI, args);
    return vg_test_run(cmd, out, cap);
}

/* Reads a whole file into a malloc'ed buffer (NULL if missing); *len gets its size. */
static char *slurp(const char *dir, const char *name, size_t *len)
{
    char path[2048];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    return vg_test_slurp(path, len);
}

static int exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

static int same_file(const char *d1, const char *d2, const char *name)
{
    size_t l1 = 0, l2 = 0;
    char *a = slurp(d1, name, &l1), *b = slurp(d2, name, &l2);
    int same = a && b && l1 == l2 && memcmp(a, b, l1) == 0 && l1 > 0;
    free(a);
    free(b);
    return same;
}

/* The number after "key": in run.json text @p js (NAN if absent). */
static double json_num(const char *js, const char *key)
{
    char pat[128];
    snprintf(pat, sizeof pat, "\"%s\": ", key);
    const char *p = js ? strstr(js, pat) : NULL;
    return p ? strtod(p + strlen(pat), NULL) : NAN;
}

/* --init-from DIR: the final particles of a dsmc or md run, exactly when box and count agree. */
static void init_from(void)
{
    char a[1024], b[1024], c[1024], m[1024], cmd[4096], out[4096];
    snprintf(a, sizeof a, "%s", vg_test_tmpdir("dsmc_from_a"));
    snprintf(b, sizeof b, "%s", vg_test_tmpdir("dsmc_from_b"));
    snprintf(c, sizeof c, "%s", vg_test_tmpdir("dsmc_from_c"));
    snprintf(m, sizeof m, "%s", vg_test_tmpdir("dsmc_from_md"));
    snprintf(cmd, sizeof cmd,
             "--alpha 0.9 --lx 4 --ly 3 --particles 3000 --time 5 --seed 2 -q -o %s", a);
    vg_test_int(run(cmd, out, sizeof out), 0, "source run");
    char fin[1100];
    snprintf(fin, sizeof fin, "%s/final.vgck", a);
    vg_test(exists(fin), "a run leaves its final state in final.vgck");
    snprintf(cmd, sizeof cmd,
             "--alpha 0.9 --lx 4 --ly 3 --particles 3000 --time 1 --seed 5 --init-from %s -q -o %s",
             a, b);
    vg_test_int(run(cmd, out, sizeof out), 0, "--init-from the source, same box and count");
    size_t l = 0;
    char *ja = slurp(a, "run.json", &l), *jb = slurp(b, "run.json", &l);
    const double ka = json_num(ja, "kinetic_energy_final"),
                 kb = json_num(jb, "kinetic_energy_initial");
    vg_test(ka > 0 && ka == kb,
            "it starts with the source's final kinetic energy exactly (%.17g, %.17g)", ka, kb);
    vg_test(jb && strstr(jb, "\"init\": \"particles\""), "run.json names the particle start");
    free(jb);
    snprintf(cmd, sizeof cmd,
             "--alpha 0.9 --lx 4 --ly 6 --particles 6000 --time 1 --seed 5 --init-from %s -q -o %s",
             a, c);
    vg_test_int(run(cmd, out, sizeof out), 0,
                "--init-from into a box twice as wide, twice the count");
    jb = slurp(c, "run.json", &l);
    const double t0 = json_num(jb, "kinetic_energy_initial") / 6000.0, ta = ka / 3000.0;
    /* 6000 draws from 3000 velocities: the mean kinetic energy within 10 % (about 4 sigma). */
    vg_test(fabs(t0 / ta - 1.0) < 0.1, "resampled start: T = %.4f as the source's %.4f", t0, ta);
    free(ja);
    free(jb);
    char md[4096];
    snprintf(md, sizeof md,
             "'%s' md --alpha 0.9 --nu 0.02 --lx 40 --delta 1 --time 100 --seed 3 -q -o %s 2>&1",
             VG_CLI, m);
    vg_test_int(vg_test_run(md, out, sizeof out), 0, "an MD run");
    snprintf(cmd, sizeof cmd, "--alpha 0.9 --lx 4 --ly 4 --time 1 --init-from %s -q -o %s/d", m, m);
    vg_test_int(run(cmd, out, sizeof out), 0,
                "--init-from an MD run (positions scaled from sigma)");
    snprintf(cmd, sizeof cmd, "--alpha 0.9 --lx 4 --ly 4 --time 1 --init-from %s/none -q -o %s/e",
             m, m);
    vg_test_int(run(cmd, out, sizeof out), 2, "--init-from a directory without final.vgck");
    vg_test(strstr(out, "no final.vgck") && strchr(out, '\n') == out + strlen(out) - 1,
            "one-line error: %s", out);
    snprintf(cmd, sizeof cmd,
             "--alpha 0.9 --lx 4 --ly 4 --time 1 --init refstate --init-from %s -q -o %s/f", a, m);
    vg_test_int(run(cmd, out, sizeof out), 2, "--init-from with --init is a usage error");
}

int main(void)
{
    gsl_set_error_handler_off();
    char out[16384], args[2048];
    vg_test_int(run("--help", out, sizeof out), 0, "--help exits 0");
    vg_test(strstr(out, "usage: vibrogas dsmc") != NULL, "--help prints the usage line");
    vg_test_int(run("--alpha 0.9 -o /nonexistent-unused", out, sizeof out), 2,
                "no box is a usage error");
    vg_test(strncmp(out, "vibrogas: error: give the box", 29) == 0, "one-line error for no box");
    vg_test_int(run("--alpha 1.5 --lx 4 --ly 2 -o x", out, sizeof out), 2, "alpha 1.5 exits 2");
    vg_test(strstr(out, "--alpha must be in (0, 1], got 1.5") != NULL, "alpha domain message");
    vg_test_int(run("--alpha 0.9 --xi 1 --lx 4 --ly 2 -o x", out, sizeof out), 2,
                "mixed --xi and --lx is a usage error");
    vg_test_int(run("--alpha 0.9 --lx 4 --ly 2 --time 3 --steps 4 -o x", out, sizeof out), 2,
                "--time with --steps is a usage error");
    vg_test_int(run("--alpha 1 --xi 1 --delta 1 -o x", out, sizeof out), 2,
                "--xi at alpha = 1 is a usage error");
    vg_test_int(run("--alpha 0.9 --lx 4 --ly 2 --dt-follow --no-dt-follow -o x", out, sizeof out),
                2, "--dt-follow with --no-dt-follow is a usage error");
    /* These two errors need the resolved time step, so they are found after the output
     * directory was created and proved writable: it must not be left behind, empty. */
    char gone_top[1024], gone[1100];
    snprintf(gone_top, sizeof gone_top, "%.1000s/new", vg_test_tmpdir("dsmc_cli_gone"));
    snprintf(gone, sizeof gone, "%.1020s/run", gone_top);
    snprintf(args, sizeof args, "--alpha 0.9 --lx 4 --ly 2 --time 1e12 -o %s", gone);
    vg_test_int(run(args, out, sizeof out), 2,
                "a run of more than 2^32 - 1 steps is a usage error");
    vg_test(strstr(out, "at most 2^32 - 1 are possible") != NULL && strchr(out, '\n') &&
                strchr(out, '\n')[1] == '\0',
            "one-line error for too many steps: %s", out);
    vg_test(!exists(gone) && !exists(gone_top),
            "the usage error leaves no directory it created (%s)", gone_top);
    snprintf(args, sizeof args, "--alpha 0.9 --lx 4 --ly 2 --time 2 --transient 3 -o %s", gone);
    vg_test_int(run(args, out, sizeof out), 2, "--transient longer than the run exits 2");
    vg_test(!exists(gone_top), "nor does the transient error");
    /* A directory that existed before is kept, even empty. */
    char kept[1024];
    snprintf(kept, sizeof kept, "%s", vg_test_tmpdir("dsmc_cli_kept"));
    snprintf(args, sizeof args, "--alpha 0.9 --lx 4 --ly 2 --time 1e12 -o %s", kept);
    vg_test_int(run(args, out, sizeof out), 2, "usage error into an existing directory");
    vg_test(exists(kept), "an existing output directory is not removed");

    /* vg_test_tmpdir returns a static buffer: copy each path before the next call. */
    char d1c[1024], d2[1024];
    snprintf(d1c, sizeof d1c, "%s", vg_test_tmpdir("dsmc_cli_t1"));
    snprintf(d2, sizeof d2, "%s", vg_test_tmpdir("dsmc_cli_t2"));
    vg_test(strcmp(d1c, d2) != 0, "two distinct output directories");
    const char *common = "--alpha 0.87 --lx 4.3 --ly 2.1 --wall thermal --particles 4000 "
                         "--steps 150 --transient 2 --grid 8:4 --seed 4242 --quiet";
    snprintf(args, sizeof args, "%s --threads 1 -o '%s' --force", common, d1c);
    vg_test_int(run(args, out, sizeof out), 0, "run with 1 thread");
    snprintf(args, sizeof args, "%s --threads 2 -o '%s' --force", common, d2);
    vg_test_int(run(args, out, sizeof out), 0, "run with 2 threads");
    vg_test(same_file(d1c, d2, "fields.csv"), "fields.csv identical for 1 and 2 threads");
    vg_test(same_file(d1c, d2, "timeseries.csv"), "timeseries.csv identical for 1 and 2 threads");

    size_t len = 0;
    char *f = slurp(d1c, "fields.csv", &len);
    vg_test(f && strncmp(f, "x,y,n,T,Tx,Ty,ux,uy\n", 20) == 0, "fields.csv header");
    size_t lines = 0;
    for (size_t i = 0; f && i < len; ++i)
        lines += f[i] == '\n';
    vg_test_int((long long)lines, 1 + 8 * 4, "fields.csv has one row per bin");
    free(f);
    char *ts = slurp(d1c, "timeseries.csv", &len);
    vg_test(ts && strncmp(ts, "t,kinetic_energy,wall_power,dissipation,collisions\n0,", 52) == 0,
            "timeseries.csv header and first row at t = 0");
    free(ts);
    char *js = slurp(d1c, "run.json", &len);
    vg_test(js && strstr(js, "\"seed\": 4242") != NULL, "run.json records the seed");
    vg_test(js && strstr(js, "T = kinetic_energy / N") != NULL,
            "run.json says T = kinetic_energy / N");
    vg_test(js && strstr(js, "\"wall\": \"thermal\"") != NULL, "run.json records the wall");
    vg_test(js && strstr(js, "\"dt_follow\": true") != NULL,
            "run.json records the default sub-steps");
    free(js);
    /* This gas stays near its reference state (no cell collides more than 0.5 times per
     * particle and step), so plain steps give the same bytes as the default sub-steps. */
    snprintf(args, sizeof args, "%s --threads 1 --no-dt-follow -o '%s' --force", common, d2);
    vg_test_int(run(args, out, sizeof out), 0, "run with --no-dt-follow");
    vg_test(same_file(d1c, d2, "fields.csv"), "fields.csv identical with --no-dt-follow");
    js = slurp(d2, "run.json", &len);
    vg_test(js && strstr(js, "\"dt_follow\": false") != NULL &&
                strstr(js, "\"substeps_max\": 1") != NULL,
            "run.json records plain steps");
    free(js);

    snprintf(args, sizeof args, "%s -o '%s'", common, d1c);
    vg_test_int(run(args, out, sizeof out), 2, "refuses to overwrite a previous run");

    snprintf(args, sizeof args,
             "--alpha 0.95 --xi 1.015 --delta 0.5 --ppc 5 --steps 40 --quiet -o '%s' --force", d2);
    vg_test_int(run(args, out, sizeof out), 0, "dimensionless parameters accepted");
    js = slurp(d2, "run.json", &len);
    vg_test(js && strstr(js, "\"xi_x\": 1.0149999999999999") != NULL,
            "xi_x* = 1.015 round trip through L_x = xi/sqrt(a)");
    free(js);

    /* A row interval longer than the run gives the rows at t = 0 and at the end only (it
     * once overflowed the conversion to steps and wrote a row every step). */
    snprintf(args, sizeof args,
             "--alpha 0.9 --lx 3 --ly 3 --particles 500 --steps 30 --series-every 1e300 --quiet "
             "-o '%s' --force",
             d2);
    vg_test_int(run(args, out, sizeof out), 0, "--series-every 1e300 accepted");
    ts = slurp(d2, "timeseries.csv", &len);
    lines = 0;
    for (size_t i = 0; ts && i < len; ++i)
        lines += ts[i] == '\n';
    vg_test_int((long long)lines, 3, "--series-every 1e300: header, t = 0 and the last step");
    free(ts);
    init_from();

    /* --enskog: run.json has sigma and the collisional pressure, Henderson's 2 nu chi n T to
     * about 3 % in a short elastic periodic run (tests/test_dsmc_enskog.c checks it to 2 %). */
    snprintf(args, sizeof args,
             "--wall periodic --alpha 1 --lx 6 --ly 6 --enskog 0.2 --time 5 --seed 3 --quiet "
             "-o '%s' --force",
             d2);
    vg_test_int(run(args, out, sizeof out), 0, "--enskog 0.2 accepted");
    js = slurp(d2, "run.json", &len);
    const double chi = (1.0 - 7.0 * 0.2 / 16.0) / 0.64;
    vg_test_rel(json_num(js, "sigma"), 8.0 * sqrt(2.0) / 3.14159265358979 * 0.2, 1e-12,
                "run.json: sigma = 8 sqrt 2 nu / pi");
    vg_test_rel(json_num(js, "collisional_pressure_over_nbar") / json_num(js, "temperature_final"),
                2.0 * 0.2 * chi, 0.03, "run.json: p_c / (n T) = 2 nu chi");
    free(js);
    snprintf(args, sizeof args, "--alpha 0.9 --lx 3 --ly 3 --enskog 0.7 -q -o '%s' --force", d2);
    vg_test_int(run(args, out, sizeof out), 2, "--enskog 0.7: usage error");
    snprintf(args, sizeof args,
             "--alpha 0.9 --lx 3 --ly 3 --enskog 0.1 --subcells -q -o '%s' --force", d2);
    vg_test(run(args, out, sizeof out) != 0 && strstr(out, "subcells") != NULL,
            "--enskog with --subcells: error naming both");
    return vg_test_summary("test_dsmc_cli");
}
