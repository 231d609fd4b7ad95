/* SPDX-License-Identifier: GPL-3.0-or-later */
/* vibrogas marginal: the marginal stability curve Delta_c(xi_x*) (WKB or exact) and its landmarks.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "vibrogas/stability.h"

static const char *const wall_names[] = {"vibrating", "thermal", NULL};
static const char *const method_names[] = {"wkb", "exact", "chebyshev", NULL};

static void num(FILE *fp, double v)
{
    if (isfinite(v)) fprintf(fp, "%.17g", v);
}

static void landmark(FILE *fp, const char *name, double v, double paper, const char *what)
{
    fprintf(fp, "%s,", name);
    num(fp, v);
    fputc(',', fp);
    num(fp, paper);
    fprintf(fp, ",%s\n", what);
}

static int write_landmarks(FILE *fp, const void *ctx)
{
    (void)ctx;
    vg_stability_landmarks L;
    vg_status st = vg_stability_landmarks_eval(&L);
    if (st != VG_OK) {
        cli_error("landmarks: %s", vg_errmsg());
        return VG_EXIT_RUNTIME;
    }
    fprintf(fp, "landmark,value,paper,description\n");
    landmark(fp, "wkb_bc_junction_xi", L.xi_bc, 0.555,
             "WKB vibrating: xi* where case b ends and case c starts (Eq. 3.30 equality)");
    landmark(fp, "wkb_bc_delta_case_b", L.delta_b_at_bc, NAN,
             "WKB vibrating: Delta_c at the junction from case b (k = k1)");
    landmark(fp, "wkb_bc_delta_case_c", L.delta_c_at_bc, NAN,
             "WKB vibrating: Delta_c at the junction from case c");
    landmark(fp, "wkb_bc_step_percent", 100.0 * (L.delta_c_at_bc / L.delta_b_at_bc - 1.0), NAN,
             "WKB vibrating: jump of Delta_c across the junction in percent");
    landmark(fp, "wkb_thermal_threshold_xi", L.xi_th_wkb, 1.181,
             "WKB thermal: no solution below this xi* (first solution in case c)");
    landmark(fp, "wkb_thermal_threshold_k", L.k_th_wkb, NAN,
             "WKB thermal: k_c at the threshold (= k0 there)");
    landmark(fp, "wkb_thermal_case_a_onset_xi", L.xi_th_wkb_a, NAN,
             "WKB thermal: case a (Eq. 3.20) has solutions only above this xi* (sqrt2 gd = pi/2)");
    landmark(fp, "exact_thermal_threshold_xi", L.xi_th_exact, NAN,
             "exact thermal: Delta_c -> inf here and no instability below (xi tanh xi = 1)");
    landmark(fp, "exact_vibrating_case_a_to_c_xi", L.xi_exact_ac, NAN,
             "exact vibrating: k_c < k0 (f > 0 everywhere) below this xi*; turning point above");
    landmark(fp, "wkb_small_xi_delta_times_xi", L.wkb_small_xi, 1.63,
             "WKB vibrating: Delta_c xi* at xi* = 1e-3 (limit pi/sqrt(2+sqrt3))");
    landmark(fp, "wkb_small_xi_limit", VG_PI / sqrt(2.0 + sqrt(3.0)), 1.63,
             "closed form of the WKB small-xi* limit of Delta_c xi*");
    landmark(fp, "exact_small_xi_delta_times_xi", L.exact_small_xi, NAN,
             "exact vibrating: Delta_c xi* at xi* = 1e-3 (limit pi)");
    landmark(
        fp, "lms_small_xi_delta_times_xi2", NAN, 1.6,
        "Livne-Meerson-Sasorov asymptote Delta_c xi*^2 as quoted by the paper (not this model)");
    return VG_EXIT_OK;
}

typedef struct curve_job {
    vg_stability_wall wall;
    vg_stability_method method;
    const cli_range *r;
} curve_job;

static int write_curve(FILE *fp, const void *ctx)
{
    const curve_job *jb = ctx;
    const vg_stability_wall wall = jb->wall;
    const vg_stability_method method = jb->method;
    const cli_range *r = jb->r;
    fprintf(fp, "xi_x_star,k_c,xi_y_star,delta_c,case\n");
    for (size_t i = 0; i < r->n; ++i) {
        double xs = cli_range_at(r, i);
        vg_stability_point p;
        vg_status st = vg_stability_point_eval(wall, method, xs, &p);
        if (st != VG_OK) {
            cli_error("xi* = %g: %s", xs, vg_errmsg());
            return VG_EXIT_RUNTIME;
        }
        num(fp, xs);
        fputc(',', fp);
        num(fp, p.k_c);
        fputc(',', fp);
        num(fp, p.xi_y);
        fputc(',', fp);
        num(fp, p.delta_c);
        fprintf(fp, ",%s\n", vg_stability_case_name(p.kase));
    }
    return VG_EXIT_OK;
}

int cmd_marginal(cli_ctx *ctx, int argc, char **argv)
{
    int wall = 0, method = 0, landmarks = 0;
    double xi = NAN;
    cli_range range = {0};
    const char *out = "-";
    cli_opt opts[] = {
        {"wall", 0, CLI_CHOICE, &wall, "vibrating|thermal",
         "condition at xi = 0 (default vibrating)", 0, 0, 0, wall_names, 0},
        {"method", 0, CLI_CHOICE, &method, "wkb|exact|chebyshev",
         "WKB (paper), exact shooting, or exact Chebyshev check (default wkb)", 0, 0, 0,
         method_names, 0},
        {"xi", 0, CLI_DOUBLE, &xi, "X", "one point xi_x* in (0, 20]", CLI_LO_OPEN | CLI_HI_CLOSED,
         0.0, 20.0, NULL, 0},
        {"xi-range", 0, CLI_RANGE, &range, "MIN:MAX:N", "N points xi_x* in (0, 20]",
         CLI_LO_OPEN | CLI_HI_CLOSED, 0.0, 20.0, NULL, 0},
        {"out", 'o', CLI_STRING, &out, "FILE", "output CSV (default - = stdout)", 0, 0, 0, NULL, 0},
        {"landmarks", 0, CLI_FLAG, &landmarks, NULL,
         "print the landmarks of the curves instead (CSV landmark,value,paper,description)", 0, 0,
         0, NULL, 0},
    };
    const size_t n_opts = sizeof opts / sizeof opts[0];
    int rc =
        cli_start(ctx, opts, n_opts, argc, argv,
                  "[--wall vibrating|thermal] [--method wkb|exact|chebyshev] "
                  "(--xi X | --xi-range MIN:MAX:N | --landmarks) [-o FILE]",
                  "Critical aspect ratio Delta_c = xi_y*/xi_x* of the transversal instability\n"
                  "(paper Sec. 3). CSV columns: xi_x_star, k_c (1/xi_y), xi_y_star, delta_c\n"
                  "(dimensionless), case (a, b, c: WKB case; exact; none: no instability,\n"
                  "numeric fields empty).");
    if (rc >= 0) return rc;
    int have_xi = cli_given(opts, n_opts, "xi"), have_range = cli_given(opts, n_opts, "xi-range");
    if (landmarks && (have_xi || have_range)) {
        cli_error("--landmarks takes no --xi or --xi-range");
        return VG_EXIT_USAGE;
    }
    if (!landmarks && have_xi == have_range) {
        cli_error("give exactly one of --xi X and --xi-range MIN:MAX:N (or --landmarks)");
        return VG_EXIT_USAGE;
    }
    if (have_xi) {
        range.min = range.max = xi;
        range.n = 1;
    }
    curve_job jb = {(vg_stability_wall)wall, (vg_stability_method)method, &range};
    rc = landmarks ? cli_emit(out, write_landmarks, NULL) : cli_emit(out, write_curve, &jb);
    return rc;
}
