/* SPDX-License-Identifier: GPL-3.0-or-later */
/* End-to-end sweep: a small DSMC case crosses the transversal instability; output is
 * seed-deterministic. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "vg_test.h"
#include "vibrogas/io.h"
#include "vibrogas/stability.h"
#include "vibrogas/sweep.h"
#include "vibrogas/transport.h"

/* A hysteresis chain down in Delta: each case starts from the final state of the one before
 * it, as a case given that state by hand does, bit for bit. */
static void hysteresis(void)
{
    vg_sweep_plan p = vg_sweep_plan_default();
    p.base.alpha = 0.8;
    p.base.lx = 5.0;
    p.base.ppc = 5.0;
    p.base.t_max = 60.0;
    p.base.t_block = 10.0;
    const double d[3] = {2.0, 3.2, 2.6};
    p.deltas = d;
    p.n_deltas = 3;
    p.seed = 99;
    p.hysteresis = -1;
    char dir[4096], one[4096];
    snprintf(dir, sizeof dir, "%s", vg_test_tmpdir("sweep_hys"));
    snprintf(one, sizeof one, "%s", vg_test_tmpdir("sweep_hys_one"));
    p.dir = dir;
    vg_sweep_summary *s = NULL;
    vg_test_int(vg_sweep_plan_run(&p, &s), VG_EINVAL, "a chain without case directories: refused");
    p.case_dirs = 1;
    p.bisect_rounds = 1;
    vg_test_int(vg_sweep_plan_run(&p, &s), VG_EINVAL, "a chain with refinement: refused");
    p.bisect_rounds = 0;
    vg_test_int(vg_sweep_plan_run(&p, &s), VG_OK, "a chain down from Delta = 3.2 runs");
    if (!s) return;
    char f[4200], g[4200];
    int finals = 0;
    for (int i = 0; i < 3; ++i) {
        vg_sweep_case_dir(f, sizeof f, dir, d[i], 0);
        strcat(f, "/final.vgck");
        finals += vg_io_exists(f);
    }
    vg_test_int(finals, 3, "every case of the chain leaves its final state");
    /* The case at 2.6 by hand, from the state at 3.2 (the chain's order: 3.2, 2.6, 2.0). */
    const vg_sweep_result *chain = NULL;
    for (size_t i = 0; i < s->n_cases; ++i)
        if (s->cases[i].delta == 2.6) chain = &s->results[i];
    vg_sweep_case c = s->cases[0];
    for (size_t i = 0; i < s->n_cases; ++i)
        if (s->cases[i].delta == 2.6) c = s->cases[i];
    vg_sweep_case_dir(g, sizeof g, dir, 3.2, 0);
    strcat(g, "/final.vgck");
    c.init_from = g;
    c.save_final = 1;
    c.resume = 0;
    vg_sweep_result r, r0;
    vg_test(chain && vg_sweep_run_case(&c, one, &r) == VG_OK &&
                r.order.f1_abs == chain->order.f1_abs && r.samples == chain->samples &&
                r.ke_mean == chain->ke_mean,
            "the chain's Delta = 2.6 case is the case started from Delta = 3.2's final state");
    c.init_from = NULL;
    vg_test(chain && vg_sweep_run_case(&c, NULL, &r0) == VG_OK && r0.ke_mean != chain->ke_mean,
            "and not the same case from the uniform start");
    vg_sweep_summary_free(s);
    /* Through the tool: --hysteresis down keeps the case directories and says so in run.json. */
    char cmd[8192], out[4096];
    snprintf(cmd, sizeof cmd,
             "'%s' sweep --engine dsmc --alpha 0.8 --lx 5 --deltas 2.0,2.6 --hysteresis down "
             "--t-max 30 --t-block 10 --ppc 5 -q -o '%s/cli' 2>&1",
             VG_CLI, dir);
    vg_test_int(vg_test_run(cmd, out, sizeof out), 0, "sweep --hysteresis down runs");
    snprintf(f, sizeof f, "%s/cli/run.json", dir);
    char *js = vg_test_slurp(f, NULL);
    vg_test(js && strstr(js, "\"hysteresis\": \"down\"") != NULL, "run.json records the chain");
    free(js);
    snprintf(f, sizeof f, "%s/cli/cases/d2.000000_s0/final.vgck", dir);
    vg_test(vg_io_exists(f), "the chain's cases leave their final states");
}

/* Two plans run as one job give each plan's own outputs. */
static void plans_together(void)
{
    char base[4096], a[4200], b[4200], c[4200], d[4200], fa[4300], fc[4300];
    snprintf(base, sizeof base, "%s", vg_test_tmpdir("plans"));
    vg_sweep_plan p[2];
    const double dl[2] = {1.5, 3.0};
    for (int k = 0; k < 2; ++k) {
        p[k] = vg_sweep_plan_default();
        p[k].base.alpha = k ? 0.85 : 0.8;
        p[k].base.lx = 5.0;
        p[k].base.ppc = 5.0;
        p[k].base.t_max = 80.0;
        p[k].base.t_block = 10.0;
        p[k].deltas = dl;
        p[k].n_deltas = 2;
        p[k].n_seeds = 2;
        p[k].bisect_rounds = 1;
        p[k].seed = 5 + (uint64_t)k;
    }
    snprintf(a, sizeof a, "%s/a", base);
    snprintf(b, sizeof b, "%s/b", base);
    snprintf(c, sizeof c, "%s/c", base);
    snprintf(d, sizeof d, "%s/d", base);
    vg_sweep_summary *s1 = NULL, *s2 = NULL, *t[2] = {NULL, NULL};
    p[0].dir = a;
    p[1].dir = b;
    vg_test(vg_sweep_plan_run(&p[0], &s1) == VG_OK && vg_sweep_plan_run(&p[1], &s2) == VG_OK,
            "two plans, one after the other");
    p[0].dir = c;
    p[1].dir = d;
    vg_test_int(vg_sweep_plans_run(p, 2, t), VG_OK, "the same two plans as one job");
    int same =
        t[0] && t[1] && s1 && s2 && t[0]->n_cases == s1->n_cases && t[1]->n_cases == s2->n_cases;
    const char *pairs[2][2] = {{a, c}, {b, d}};
    for (int k = 0; k < 2 && same; ++k) {
        snprintf(fa, sizeof fa, "%s/sweep.csv", pairs[k][0]);
        snprintf(fc, sizeof fc, "%s/sweep.csv", pairs[k][1]);
        size_t la = 0, lc = 0;
        char *x = vg_test_slurp(fa, &la), *y = vg_test_slurp(fc, &lc);
        same = x && y && la == lc && !memcmp(x, y, la);
        free(x);
        free(y);
    }
    vg_test(same, "each plan's sweep.csv and case count as when run alone (with its refinement)");
    vg_sweep_summary_free(s1);
    vg_sweep_summary_free(s2);
    vg_sweep_summary_free(t[0]);
    vg_sweep_summary_free(t[1]);
}

/* vibrogas atlas: one row per point, with the theory values of the point and its sweep. */
static void atlas(void)
{
    char dir[4096], cmd[8192], out[8192], f[4200];
    snprintf(dir, sizeof dir, "%s", vg_test_tmpdir("atlas"));
    snprintf(cmd, sizeof cmd,
             "'%s' atlas --alpha 0.9 --xi 0.8,1.2 --points 3 --bisect 0 --seeds 1 --t-max 100 "
             "--t-block 10 --ppc 5 -q --force -o '%s/a' 2>&1",
             VG_CLI, dir);
    vg_test_int(vg_test_run(cmd, out, sizeof out), 0, "atlas runs");
    snprintf(f, sizeof f, "%s/a/atlas.csv", dir);
    FILE *fp = fopen(f, "r");
    char line[2048];
    int rows = 0, good = 0;
    if (fp && fgets(line, sizeof line, fp))
        while (fgets(line, sizeof line, fp)) {
            double al, xi, lx, wkb, ex;
            if (sscanf(line, "%lf,%lf,%lf,%lf,%lf", &al, &xi, &lx, &wkb, &ex) != 5) continue;
            ++rows;
            vg_stability_point w, e;
            vg_stability_point_eval(VG_STABILITY_VIBRATING, VG_STABILITY_WKB, xi, &w);
            vg_stability_point_eval(VG_STABILITY_VIBRATING, VG_STABILITY_EXACT, xi, &e);
            const double a = vg_transport_a(al, VG_SONINE_FULL);
            good += fabs(wkb - w.delta_c) < 1e-12 * w.delta_c &&
                    fabs(ex - e.delta_c) < 1e-12 * e.delta_c && fabs(sqrt(a) * lx - xi) < 1e-12 &&
                    strstr(line, ",3,") != NULL;
        }
    if (fp) fclose(fp);
    vg_test(rows == 2 && good == 2,
            "atlas.csv: two points with their L_x, WKB and exact values and 3 cases each (%d, %d)",
            rows, good);
    snprintf(f, sizeof f, "%s/a/a0.9000_xi1.2000/sweep.csv", dir);
    vg_test(vg_io_exists(f), "each point keeps its sweep");
}

int main(void)
{
    gsl_set_error_handler_off();
#ifdef _OPENMP
    /* The library run uses two threads even on a one-CPU machine, so that the comparison with
       the one-thread CLI run below tests thread independence. */
    omp_set_num_threads(2);
#endif
    /* The CI case: alpha = 0.8, Lx = 5 lambda_bar (xi_x* = 1.090; Delta_c = 2.38 WKB, 2.69 exact
       NS), few particles (5 per cell), 250 lambda_bar/v_b per case (about 3 s of CPU in all).
       Delta = 1.2 is far below both thresholds, Delta = 3.2 above both, and there the q = 1
       mode grows to a strong corner cluster within about 150 time units. The test asserts what
       the theory predicts independently of the simulation: |f1| is at the noise floor below,
       far above it beyond, and the 5x-floor crossing is bracketed by the two. */
    vg_sweep_plan p = vg_sweep_plan_default();
    p.base.alpha = 0.8;
    p.base.lx = 5.0;
    p.base.ppc = 5.0;
    p.base.t_max = 250.0;
    p.base.t_block = 10.0;
    p.delta_min = 1.2;
    p.delta_max = 3.2;
    p.delta_step = 2.0;
    p.seed = 2024;
    char dir[4096], dir2[4096];
    snprintf(dir, sizeof dir, "%s", vg_test_tmpdir("sweep")); /* the helper's buffer is static */
    p.dir = dir;
    vg_sweep_summary *s = NULL;
    vg_test_int(vg_sweep_plan_run(&p, &s), VG_OK, "sweep plan runs");
    if (!s) return vg_test_summary("test_sweep");
    vg_test_int((long long)s->n_points, 2, "two Delta points");
    vg_test_abs(s->xi_star, 1.0904, 1e-3,
                "xi_x* = sqrt(a(0.8)) * 5 = 1.0904 (docs/theory.md table)");
    const vg_sweep_point *lo = &s->points[0], *hi = &s->points[1];
    vg_test(lo->f1 < 5.0 * lo->noise_floor, "Delta = 1.2: |f1| = %g below 5x floor %g", lo->f1,
            lo->noise_floor);
    vg_test(hi->f1 > 5.0 * hi->noise_floor && hi->f1 > 0.1,
            "Delta = 3.2: |f1| = %g well above floor %g", hi->f1, hi->noise_floor);
    vg_test(s->thr[0].found && s->thr[0].lo == 1.2 && s->thr[0].hi == 3.2,
            "5x-floor threshold bracketed by [1.2, 3.2]");
    vg_stability_point w, e;
    vg_stability_point_eval(VG_STABILITY_VIBRATING, VG_STABILITY_WKB, s->xi_star, &w);
    vg_stability_point_eval(VG_STABILITY_VIBRATING, VG_STABILITY_EXACT, s->xi_star, &e);
    vg_test(w.delta_c > 1.2 && e.delta_c < 3.2, "theory thresholds (%g, %g) inside the bracket",
            w.delta_c, e.delta_c);
    vg_test(s->results[0].n_particles > 1000, "DSMC particles from ppc (%zu)",
            s->results[0].n_particles);
    vg_test(s->samples[0] > 0 && s->steady_time[0] < 250.0, "transient cut and samples kept");
    /* Outputs exist with the documented header. */
    char path[8192];
    snprintf(path, sizeof path, "%s/sweep.csv", dir);
    char *csv = vg_test_slurp(path, NULL);
    vg_test(csv && !strncmp(csv, "delta,f1,f1_err,noise_floor,steady_time,samples", 47),
            "sweep.csv header");
    snprintf(path, sizeof path, "%s/delta_c.json", dir);
    char *js = vg_test_slurp(path, NULL);
    vg_test(js && strstr(js, "\"pitchfork\"") && strstr(js, "\"threshold\""),
            "delta_c.json written");
    free(js);
    vg_sweep_summary_free(s);
    /* Same seed, one thread: identical sweep.csv bytes (streams derive from seed and Delta,
       never from the thread). */
    char cmd[8192], out[4096];
    snprintf(dir2, sizeof dir2, "%s", vg_test_tmpdir("sweep1t"));
    snprintf(cmd, sizeof cmd,
             "OMP_NUM_THREADS=1 '%s' sweep --alpha 0.8 --lx 5 --ppc 5 --t-max 250 --t-block 10 "
             "--delta 1.2:3.2:2 --seed 2024 --force -o '%s' >/dev/null 2>&1",
             VG_CLI, dir2);
    vg_test_int(vg_test_run(cmd, out, sizeof out), 0, "vibrogas sweep with one thread");
    snprintf(path, sizeof path, "%s/sweep.csv", dir2);
    char *csv1 = vg_test_slurp(path, NULL);
    vg_test(csv && csv1 && !strcmp(csv, csv1),
            "sweep.csv identical for 1 thread and the library run");
    free(csv);
    free(csv1);
    /* Usage errors. */
    snprintf(cmd, sizeof cmd, "'%s' sweep --delta 2:3:0.5 --xi 1 --lx 10 -o '%s' 2>&1", VG_CLI,
             dir2);
    vg_test_int(vg_test_run(cmd, out, sizeof out), 2, "--xi with --lx is a usage error");
    snprintf(cmd, sizeof cmd, "'%s' sweep --delta 2:3:0.5 --alpha 1.5 -o '%s' 2>&1", VG_CLI, dir2);
    vg_test_int(vg_test_run(cmd, out, sizeof out), 2, "alpha out of range exits 2");
    vg_test(strstr(out, "vibrogas: error: --alpha") != NULL, "one-line error names --alpha");
    snprintf(cmd, sizeof cmd, "'%s' sweep --delta 2:3:0.5 --dt-follow --no-dt-follow -o '%s' 2>&1",
             VG_CLI, dir2);
    vg_test_int(vg_test_run(cmd, out, sizeof out), 2, "--dt-follow with --no-dt-follow exits 2");
    vg_test(strstr(out, "exclude each other") != NULL, "one-line error: %s", out);
    hysteresis();
    atlas();
    plans_together();
    return vg_test_summary("test_sweep");
}
