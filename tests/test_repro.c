/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The reproduction module (repro.h): profiles as data and their consistency, the sweep plan of
 * a series against the profile's numbers and the theory, the figure data of a small real
 * series against its own case files (profiles, mode amplitudes, copies), and the table.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "vg_test.h"
#include "vibrogas/vibrogas.h"

/* Reads a CSV of numbers (header skipped) into rows x cols; returns the row count. */
static size_t read_csv(const char *path, double *v, size_t cols, size_t max_rows)
{
    FILE *fp = fopen(path, "r");
    if (!fp) return 0;
    char line[8192];
    size_t r = 0;
    if (!fgets(line, sizeof line, fp)) {
        fclose(fp);
        return 0;
    }
    while (r < max_rows && fgets(line, sizeof line, fp)) {
        char *p = line;
        for (size_t c = 0; c < cols; ++c) {
            v[r * cols + c] = strtod(p, &p);
            if (*p == ',') ++p;
        }
        ++r;
    }
    fclose(fp);
    return r;
}

static int same_file(const char *a, const char *b)
{
    size_t la = 0, lb = 0;
    char *x = vg_test_slurp(a, &la), *y = vg_test_slurp(b, &lb);
    int same = x && y && la == lb && la > 0 && !memcmp(x, y, la);
    free(x);
    free(y);
    return same;
}

static void profiles_and_plans(void)
{
    const vg_repro_profile *q = vg_repro_profile_get("quick"), *f = vg_repro_profile_get("full");
    vg_test(q && f && !vg_repro_profile_get("medium"), "profiles quick and full, no other");
    if (!q || !f) return;
    vg_test_int(vg_repro_profile_check(q), VG_OK, "quick is consistent");
    vg_test_int(vg_repro_profile_check(f), VG_OK, "full is consistent");
    /* A figure Delta that is not among the series' values, and two series of one name. */
    vg_repro_series bad[2] = {q->series[0], q->series[0]};
    vg_repro_profile p = *q;
    p.series = bad;
    p.n_series = 1;
    bad[0].fig_delta[1] = 2.66;
    vg_test_int(vg_repro_profile_check(&p), VG_EINVAL, "a figure Delta outside the series: %s",
                vg_errmsg());
    bad[0].fig_delta[1] = 2.65;
    p.n_series = 2;
    vg_test_int(vg_repro_profile_check(&p), VG_EINVAL, "two series of one name: %s", vg_errmsg());

    /* Plans: the main quick series with time factor 0.1. */
    vg_repro_options o = vg_repro_options_default();
    o.time_factor = 0.1;
    o.seed = 7;
    double grid[VG_REPRO_MAX_DELTAS];
    vg_sweep_plan pl;
    vg_test_int(vg_repro_plan(q, 0, &o, "x", grid, &pl), VG_OK, "plan of quick series 0");
    vg_test(pl.base.engine == VG_SWEEP_DSMC && pl.base.alpha == 0.95 && pl.base.lx == 10.0 &&
                pl.base.t_max == 150.0 && pl.base.ppc == q->dsmc_ppc && pl.base.mx == 20 &&
                pl.n_deltas == q->series[0].n_deltas && pl.seed == 7 && pl.case_dirs,
            "main series: alpha, box, t_max = 0.1 x 1500, ppc, bins, Deltas, seed");
    vg_test(pl.base.min_blocks == 3, "min_blocks scaled with the time factor (30 -> 3)");
    size_t ir = 0;
    while (ir < q->n_series && q->series[ir].role != VG_REPRO_RATES)
        ++ir;
    vg_test(ir < q->n_series && vg_repro_plan(q, ir, &o, "x", grid, &pl) == VG_OK &&
                pl.base.init_refstate && pl.base.rates && pl.base.t_block == 2.0 &&
                pl.base.stop_f1 == 0.2 && !pl.base.until_steady && pl.seed == 7 + ir,
            "rates series: reference-state start, rates, blocks of 2, stop at |f1| = 0.2");
    /* A full series on a theory grid: L_x from xi_x*, Deltas from 0.8 WKB to 1.05 exact. */
    size_t ig = 0;
    while (ig < f->n_series && f->series[ig].n_deltas != 0)
        ++ig;
    vg_test(ig < f->n_series, "full has a series on a theory grid");
    if (ig < f->n_series && vg_repro_plan(f, ig, &o, "x", grid, &pl) == VG_OK) {
        const vg_repro_series *se = &f->series[ig];
        const double xi = sqrt(vg_transport_a(se->alpha, VG_SONINE_FULL)) * pl.base.lx;
        vg_stability_point w, e;
        vg_stability_point_eval(VG_STABILITY_VIBRATING, VG_STABILITY_WKB, se->xi_target, &w);
        vg_stability_point_eval(VG_STABILITY_VIBRATING, VG_STABILITY_EXACT, se->xi_target, &e);
        vg_test_rel(xi, se->xi_target, 1e-12, "grid series: sqrt(a) L_x = xi_x*");
        vg_test(pl.deltas == grid && pl.n_deltas == se->grid_points, "grid of %zu points",
                se->grid_points);
        vg_test_rel(grid[0], 0.8 * fmin(w.delta_c, e.delta_c), 1e-12, "grid starts at 0.8 WKB");
        vg_test_rel(grid[pl.n_deltas - 1], 1.05 * fmax(w.delta_c, e.delta_c), 1e-12,
                    "grid ends at 1.05 exact");
    }
    vg_test_int(vg_repro_plan(q, q->n_series, &o, "x", grid, &pl), VG_EINVAL,
                "a series index out of range is refused");
}

/* Figs. 3/5 from a known density field. */
static void profiles_csv(void)
{
    const size_t mx = 20, my = 6;
    double n[120];
    for (size_t iy = 0; iy < my; ++iy)
        for (size_t ix = 0; ix < mx; ++ix)
            n[iy * mx + ix] = 1.0 + 0.01 * (double)ix + 0.1 * (double)iy;
    const char *dir = vg_test_tmpdir("repro_profiles");
    char path[1024];
    snprintf(path, sizeof path, "%s/p.csv", dir);
    FILE *fp = fopen(path, "w");
    vg_test(fp && vg_repro_profiles_csv(fp, n, mx, my, 3.0, 1.0) == VG_OK, "profiles written");
    if (fp) fclose(fp);
    double v[6 * 9];
    vg_test_int((long long)read_csv(path, v, 9, 6), 6, "one row per y bin");
    double worst = 0.0;
    for (size_t iy = 0; iy < my; ++iy) {
        const double *r = v + 9 * iy, b = 1.0 + 0.1 * (double)iy;
        worst = fmax(worst, fabs(r[0] - ((double)iy + 0.5) * 0.5));
        worst = fmax(worst, fabs(r[1] - (b + 0.045)) + fabs(r[2] - (b + 0.095)));
        worst = fmax(worst, fabs(r[3] - (b + 0.145)) + fabs(r[4] - (b + 0.19)));
        worst = fmax(worst, fabs(r[5] - vg_ref_n_over_nbar(1.0, vg_ref_xi_of_x(1.0, 0.25))));
        worst = fmax(worst, fabs(r[8] - vg_ref_n_over_nbar(1.0, vg_ref_xi_of_x(1.0, 0.975))));
    }
    vg_test(worst < 1e-12,
            "y at bin centres, n the mean of bins 4-5, 9-10, 14-15 and bin 19, n_R at x/L_x "
            "(worst %.2g)",
            worst);
    vg_test_int(vg_repro_profiles_csv(stdout, n, 10, 12, 3.0, 1.0), VG_EINVAL,
                "profiles need 20 bins along x");
}

/* A small real main series: its figure files against its own case files. */
static void figures(void)
{
    const char *dir = vg_test_tmpdir("repro_series");
    char sdir[1024], data[1024], a[2048], b[2048];
    snprintf(sdir, sizeof sdir, "%s/main", dir);
    snprintf(data, sizeof data, "%s/data", dir);
    vg_io_mkdir_p(sdir);
    vg_io_mkdir_p(data);
    vg_repro_series se = vg_repro_profile_get("quick")->series[0];
    se.n_deltas = 2;
    se.deltas[0] = 2.0;
    se.deltas[1] = 2.65;
    vg_repro_profile p = *vg_repro_profile_get("quick");
    p.series = &se;
    p.n_series = 1;
    p.dsmc_ppc = 5;
    vg_repro_options o = vg_repro_options_default();
    o.time_factor = 0.04; /* 60 lambda_bar/v_b */
    double grid[VG_REPRO_MAX_DELTAS];
    vg_sweep_plan pl;
    vg_sweep_summary *s = NULL;
    vg_test(vg_repro_plan(&p, 0, &o, sdir, grid, &pl) == VG_OK &&
                vg_sweep_plan_run(&pl, &s) == VG_OK,
            "a two-point main series runs");
    if (!s) return;
    int missing = -1;
    missing = 0;
    vg_test_int(vg_repro_figures(&p, 0, &pl, s, data, &missing), VG_OK, "its figure data: %s",
                vg_errmsg());
    vg_test_int(missing, 0, "no figure file missing");
    char cd[1024];
    vg_sweep_case_dir(cd, sizeof cd, sdir, 2.65, 0);
    snprintf(a, sizeof a, "%s/fields.csv", cd);
    snprintf(b, sizeof b, "%s/fig04_fields.csv", data);
    vg_test(same_file(a, b), "fig04_fields.csv is the Delta = 2.65 case's fields.csv");
    snprintf(a, sizeof a, "%s/sweep.csv", sdir);
    snprintf(b, sizeof b, "%s/fig07_f1.csv", data);
    vg_test(same_file(a, b), "fig07_f1.csv is the series' sweep.csv");
    /* fig05 against the case's density, read independently */
    const size_t mx = 20, my = 53;
    double *n = malloc(mx * my * sizeof *n), *v = malloc(my * 9 * sizeof *v);
    snprintf(a, sizeof a, "%s/fields.csv", cd);
    vg_test(n && v && vg_repro_read_density(a, mx, my, n) == VG_OK, "density read back");
    snprintf(b, sizeof b, "%s/fig05_profiles.csv", data);
    vg_test_int(n && v ? (long long)read_csv(b, v, 9, my) : 0, (long long)my,
                "fig05: one row per y bin (53 at Delta = 2.65)");
    double worst = 0.0;
    for (size_t iy = 0; n && v && iy < my; ++iy)
        worst = fmax(worst, fabs(v[9 * iy + 2] - 0.5 * (n[iy * mx + 9] + n[iy * mx + 10])));
    vg_test(worst < 1e-15, "fig05: n at L_x/2 is the mean of bins 9 and 10 (worst %.2g)", worst);
    const double ly = 2.65 * pl.base.lx;
    vg_test(n && v && fabs(v[9 * (my - 1)] - (my - 0.5) * ly / my) < 1e-12,
            "fig05: the last y is the last bin centre of L_y = Delta L_x");
    /* fig12: the measured amplitude of column ix is |f_1| of that column's rho(y) */
    double m[20 * 2], col[53];
    snprintf(b, sizeof b, "%s/fig12_mode_dsmc.csv", data);
    vg_test_int((long long)read_csv(b, m, 2, 20), 20, "fig12: one row per column");
    size_t nc = 0;
    vg_order_rho_bar(n, mx, my, 0.325 - 0.01, 0.325 + 0.01, col, &nc); /* column 6 */
    vg_test(nc == 1 && fabs(m[2 * 6 + 1] - vg_order_fq(col, my, 1)) < 1e-15,
            "fig12: column 6's amplitude is f_1 of its own rho(y)");
    snprintf(b, sizeof b, "%s/fig14_hydro_%s.csv", data, se.name);
    vg_test(vg_io_exists(b), "fig14: the hydrostatic branch of the series");
    free(n);
    free(v);
    /* the table and the points */
    vg_repro_row r = vg_repro_row_of(&se, &pl, s, 1.5);
    snprintf(a, sizeof a, "%s/table.csv", dir);
    snprintf(b, sizeof b, "%s/points.csv", dir);
    vg_test(vg_repro_table_write(a, &r, 1) == VG_OK && vg_repro_points_write(b, &r, 1) == VG_OK,
            "table and points written");
    size_t len = 0;
    char *t = vg_test_slurp(a, &len);
    char want[256];
    snprintf(want, sizeof want, "\"%s\",%.17g,%.17g,%.17g,", se.label, s->xi_star, s->wkb,
             s->exact);
    vg_test(t && strstr(t, want) && strstr(t, ",1.5\n"), "table row: label, xi*, WKB, exact, wall");
    free(t);
    t = vg_test_slurp(b, &len);
    vg_test(t && strstr(t, "\ndsmc,0.94999999999999996,10,nan,") && strstr(t, ",1\n"),
            "points row: engine, alpha, L_x, no nu, role 1");
    free(t);
    vg_sweep_summary_free(s);
}

int main(void)
{
    gsl_set_error_handler_off();
    profiles_and_plans();
    profiles_csv();
    figures();
    return vg_test_summary("test_repro");
}
