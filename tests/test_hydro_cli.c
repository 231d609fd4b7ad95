/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * vibrogas hydro and bifurcation through the tool: outputs and their units, fields.csv in the
 * engines' layout (the order parameter recomputed from it with vibrogas/order.h equals the
 * reported |f1|), the uniform state below the branch point against the closed form, the
 * stable state of a subcritical branch, and usage errors.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vg_test.h"
#include "vibrogas/order.h"
#include "vibrogas/refstate.h"

static int run(const char *cmd_args, char *out, size_t cap)
{
    static char cmd[8192];
    snprintf(cmd, sizeof cmd, "OPENBLAS_NUM_THREADS=1 '%s' %s 2>&1", VG_CLI, cmd_args);
    return vg_test_run(cmd, out, cap);
}

/* A number after "key": in a JSON text (first occurrence after @p from, if given). */
static double json_num(const char *text, const char *from, const char *key)
{
    const char *p = from ? strstr(text, from) : text;
    char pat[128];
    snprintf(pat, sizeof pat, "\"%s\": ", key);
    p = p ? strstr(p, pat) : NULL;
    return p ? strtod(p + strlen(pat), NULL) : NAN;
}

/* Reads fields.csv: bins (mx from the distinct x), n column; returns the number of rows. */
static size_t read_fields(const char *path, double *n, size_t cap, size_t *mx)
{
    FILE *fp = fopen(path, "r");
    if (!fp) return 0;
    char line[512];
    size_t k = 0;
    double x0 = NAN;
    *mx = 0;
    if (!fgets(line, sizeof line, fp)) {
        fclose(fp);
        return 0;
    }
    while (k < cap && fgets(line, sizeof line, fp)) {
        double x, y, nn;
        if (sscanf(line, "%lf,%lf,%lf", &x, &y, &nn) != 3) break;
        if (k == 0) x0 = y;
        if (y == x0) ++*mx;
        n[k++] = nn;
    }
    fclose(fp);
    return k;
}

int main(void)
{
    gsl_set_error_handler_off();
    static char out[1 << 16], cmd[4096], path[2048];
    static double n[200000];
    const char *dir = vg_test_tmpdir("hydro_cli");

    /* below the branch point (2.916 at L_x = 10 lambda_bar): the closed form */
    snprintf(cmd, sizeof cmd, "hydro --lx 10 --delta 2.5 --grid 40:16 -o %s/below", dir);
    vg_test_int(run(cmd, out, sizeof out), 0, "hydro below the threshold exits 0");
    snprintf(path, sizeof path, "%s/below/run.json", dir);
    char *js = vg_test_slurp(path, NULL);
    vg_test(js && strstr(js, "\"branch\": \"uniform\""), "uniform branch below Delta_b");
    double xs = 10.0 * sqrt(vg_transport_a(0.95, VG_SONINE_FULL));
    vg_test_rel(json_num(js, "\"state\"", "max_n_over_nbar"),
                (2.0 * xs + sinh(2.0 * xs)) / (4.0 * xs), 1e-6, "max n/n_bar of the 1D state");
    vg_test(js && strstr(js, "\"n\": \"n_bar\"") && strstr(js, "\"x\": \"lambda_bar\""),
            "run.json states the units");
    free(js);
    size_t mx;
    snprintf(path, sizeof path, "%s/below/fields.csv", dir);
    size_t rows = read_fields(path, n, 200000, &mx);
    vg_test_int((long long)rows, 20 * 50, "fields.csv on the engines' bins (20 x 50)");
    vg_test_int((long long)mx, 20, "20 bins in x");

    /* above it: the nonuniform state; |f1| from fields.csv with the engines' tools */
    snprintf(cmd, sizeof cmd, "hydro --lx 10 --delta 2.95 --grid 40:40 -o %s/above", dir);
    vg_test_int(run(cmd, out, sizeof out), 0, "hydro above the threshold exits 0");
    snprintf(path, sizeof path, "%s/above/run.json", dir);
    js = vg_test_slurp(path, NULL);
    vg_test(js && strstr(js, "\"branch\": \"nonuniform\""), "nonuniform branch above Delta_b");
    double f1 = json_num(js, "\"state\"", "f1");
    vg_test_rel(json_num(js, "\"state\"", "delta"), 2.95, 1e-12, "state at the asked Delta");
    free(js);
    snprintf(path, sizeof path, "%s/above/fields.csv", dir);
    rows = read_fields(path, n, 200000, &mx);
    double rb[200];
    size_t my = rows / (mx ? mx : 1);
    vg_test(mx == 20 && my == 59 && vg_order_rho_bar(n, mx, my, 0.75, 1.0, rb, NULL) == VG_OK,
            "strip profile from fields.csv (%zu x %zu)", mx, my);
    vg_test_rel(fabs(vg_order_fq(rb, my, 1)), f1, 1e-6, "|f1| from fields.csv = run.json (%g)", f1);
    vg_test(f1 > 0.3, "a modulated state (|f1| = %g)", f1);

    /* a DSMC run started from that state (--init-fields) keeps its |f1| at first */
    snprintf(cmd, sizeof cmd,
             "dsmc --lx 10 --ly 29.5 --ppc 10 --init-fields %s/above/fields.csv --time 2 "
             "--transient 0 --seed 4 -q -o %s/dsmc_from_hydro",
             dir, dir);
    vg_test_int(run(cmd, out, sizeof out), 0, "dsmc --init-fields from a hydro state exits 0");
    snprintf(path, sizeof path, "%s/dsmc_from_hydro/run.json", dir);
    js = vg_test_slurp(path, NULL);
    vg_test(js && strstr(js, "\"init\": \"fields\""), "run.json records the field start");
    double f1d = json_num(js, "\"results\"", "f1");
    vg_test_abs(f1d, f1, 0.1, "DSMC |f1| after 2 lambda_bar/v_b (%g) near the hydro state's", f1d);
    free(js);
    snprintf(path, sizeof path, "%s/bad_fields.csv", dir);
    FILE *bf = fopen(path, "w");
    if (bf) {
        fputs("x,y,n,T,Tx,Ty,ux,uy\n0.5,0.5,1,1,1,1,0,0\n1.5,0.5,oops,1,1,1,0,0\n", bf);
        fclose(bf);
    }
    snprintf(cmd, sizeof cmd, "dsmc --lx 10 --ly 20 --init-fields %s --time 1 -q -o %s/e5", path,
             dir);
    vg_test_int(run(cmd, out, sizeof out), 2, "malformed --init-fields file refused");
    vg_test(strstr(out, "bad_fields.csv:3: malformed row") != NULL, "message names file and line");
    snprintf(cmd, sizeof cmd,
             "dsmc --lx 10 --ly 20 --init refstate --init-fields %s/above/fields.csv --time 1 -q "
             "-o %s/e6",
             dir, dir);
    vg_test_int(run(cmd, out, sizeof out), 2, "--init with --init-fields refused");

    /* the branch: bifurcation.csv, the summary, states written */
    snprintf(cmd, sizeof cmd,
             "bifurcation --xi 1.5 --delta 1.3:1.8 --grid 40:32 --stretch-x 3 --stretch-y 2 "
             "--max-density 40 --states 1.6 --points-1d 6 --quiet -o %s/bif",
             dir);
    vg_test_int(run(cmd, out, sizeof out), 0, "bifurcation exits 0");
    snprintf(path, sizeof path, "%s/bif/bifurcation.csv", dir);
    char *csv = vg_test_slurp(path, NULL);
    vg_test(csv && !strncmp(csv,
                            "delta,f1,max_n_over_nbar,p,branch,stable,kind,n_unstable,sigma,L,"
                            "min_T,nodes_per_half_width\n",
                            strlen("delta,f1,max_n_over_nbar,p,branch,stable,kind,n_unstable,"
                                   "sigma,L,min_T,nodes_per_half_width\n")),
            "bifurcation.csv header");
    vg_test(csv && strstr(csv, ",branch_point,") && strstr(csv, ",fold,"),
            "branch point and fold rows");
    free(csv);
    snprintf(path, sizeof path, "%s/bif/run.json", dir);
    js = vg_test_slurp(path, NULL);
    vg_test(js && strstr(js, "\"bifurcation\": \"subcritical\""), "xi* = 1.5 is subcritical");
    double db = json_num(js, "\"results\"", "delta_branch");
    double dfold = json_num(js, "\"results\"", "delta_fold");
    vg_test_rel(db, 1.6110927, 2e-4, "branch point (exact marginal 1.6110927)");
    vg_test(dfold < db && dfold > 1.5, "fold %g below the branch point", dfold);
    free(js);
    snprintf(path, sizeof path, "%s/bif/fields_1.6.csv", dir);
    FILE *fp = fopen(path, "r");
    vg_test(fp != NULL, "--states 1.6 wrote fields_1.6.csv");
    if (fp) fclose(fp);

    /* The Enskog gas: run.json records the area fraction; its branch point lies above the dilute
     * gas's in this box (docs/hydro.md 7: 7.750 against 6.817 on 48 x 64 nodes). */
    snprintf(cmd, sizeof cmd,
             "bifurcation --alpha 0.925 --lx 3.6257019 --enskog 0.0529887 --delta 5:8 --grid 32:40 "
             "--max-states 8 --quiet -o %s/ens",
             dir);
    vg_test_int(run(cmd, out, sizeof out), 0, "bifurcation --enskog exits 0");
    snprintf(path, sizeof path, "%s/ens/run.json", dir);
    js = vg_test_slurp(path, NULL);
    vg_test_rel(json_num(js, "\"parameters\"", "enskog_nu"), 0.0529887, 1e-12,
                "run.json: enskog_nu");
    vg_test_rel(json_num(js, "\"results\"", "delta_branch"), 7.7503, 2e-3,
                "Enskog branch point near 7.750");
    free(js);
    snprintf(cmd, sizeof cmd, "hydro --lx 10 --delta 2 --enskog 0.1 --wall thermal -o %s/e7", dir);
    vg_test_int(run(cmd, out, sizeof out), 2, "--enskog with the thermal wall refused");
    snprintf(cmd, sizeof cmd, "hydro --lx 10 --delta 2 --enskog 0.8 -o %s/e8", dir);
    vg_test_int(run(cmd, out, sizeof out), 2, "--enskog 0.8 refused");

    /* errors: one line, non-zero exit, no output directory left behind */
    snprintf(cmd, sizeof cmd, "hydro --lx 10 -o %s/e1", dir);
    vg_test_int(run(cmd, out, sizeof out), 2, "missing --delta: usage error");
    vg_test(strstr(out, "--delta D is required") != NULL, "message names --delta");
    snprintf(cmd, sizeof cmd, "hydro --lx 10 --xi 1 --delta 2 -o %s/e2", dir);
    vg_test_int(run(cmd, out, sizeof out), 2, "--xi and --lx together refused");
    snprintf(cmd, sizeof cmd, "hydro --lx 10 --delta 2 --grid 4:40 -o %s/e3", dir);
    vg_test_int(run(cmd, out, sizeof out), 2, "--grid 4:40 refused");
    snprintf(cmd, sizeof cmd, "bifurcation --lx 10 --delta 3:2 -o %s/e4", dir);
    vg_test_int(run(cmd, out, sizeof out), 2, "empty --delta range refused");
    vg_test(strstr(out, "MIN:MAX") != NULL, "message shows the form");
    snprintf(cmd, sizeof cmd, "hydro --lx 10 --delta 2 -o /proc/vibrogas_no");
    vg_test(run(cmd, out, sizeof out) != 0, "unwritable output refused");
    snprintf(path, sizeof path, "%s/below", dir);
    snprintf(cmd, sizeof cmd, "hydro --lx 10 --delta 2.5 --grid 40:16 -o %s", path);
    vg_test_int(run(cmd, out, sizeof out), 2, "a previous run is not overwritten without --force");
    return vg_test_summary("test_hydro_cli");
}
