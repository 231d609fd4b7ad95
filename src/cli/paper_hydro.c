/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * vibrogas paper, extra figure 14: the hydrostatic bifurcation branch (vibrogas/hydro.h,
 * docs/hydro.md) at the xi_x* of each DSMC series beside the series' |f1|(Delta).
 */
#include <math.h>
#include <stdio.h>

#include "cli.h"
#include "cli_sweep.h"
#include "vibrogas/hydro.h"
#include "vibrogas/io.h"

typedef struct hy_rows {
    FILE *fp;
    double db, xi;
} hy_rows;

static int row_fn(void *ctx, int branch, vg_hydro_kind kind, const vg_hydro_obs *o,
                  const vg_hydro *h)
{
    (void)h;
    hy_rows *r = ctx;
    if (branch == 1 && kind == VG_HYDRO_REGULAR)
        fprintf(r->fp, "%.8g,%.6g,%d,%.6g,%.8g\n", o->delta / r->db, o->f1, o->n_unstable == 0,
                r->xi, o->delta);
    return 0;
}

/* Writes DATA/fig14_hydro_NAME.csv and DATA/fig14_dsmc_NAME.csv; 0, or -1 after a warning. */
int cli_paper_hydro_figure(const char *data, const char *name, const vg_sweep_summary *s)
{
    char path[4200];
    vg_hydro_params p = vg_hydro_params_default();
    p.xi_star = s->xi_star;
    p.nx = 48;
    p.ny = 40;
    p.stretch_x = 3.0;
    p.stretch_y = 2.0;
    vg_hydro *h = NULL;
    vg_afile *af = NULL;
    int bad = 0;
    if (!(s->exact > 0.0) || vg_hydro_new(&p, &h) != VG_OK) {
        cli_warn("figure 14, %s: no hydrostatic branch (%s)", name, vg_errmsg());
        return -1;
    }
    snprintf(path, sizeof path, "%s/fig14_hydro_%s.csv", data, name);
    vg_hydro_cont c = vg_hydro_cont_default(0.8 * s->exact, 1.3 * s->exact);
    c.points_1d = 2;
    c.max_n_over_nbar = 100.0;
    vg_hydro_summary sm;
    hy_rows r = {NULL, s->exact, s->xi_star};
    if (vg_afile_open(path, &af) != VG_OK) {
        bad = 1;
    } else {
        r.fp = vg_afile_stream(af);
        fprintf(r.fp, "delta_over_db,f1,stable,xi,delta\n");
        if (vg_hydro_bifurcation(h, &c, row_fn, &r, &sm) != VG_OK || !isfinite(sm.delta_branch)) {
            vg_afile_abort(af);
            bad = 1;
        } else if (vg_afile_commit(af) != VG_OK) {
            bad = 1;
        }
    }
    vg_hydro_free(h);
    snprintf(path, sizeof path, "%s/fig14_dsmc_%s.csv", data, name);
    if (!bad && vg_afile_open(path, &af) == VG_OK) {
        FILE *fp = vg_afile_stream(af);
        fprintf(fp, "delta_over_dexact,f1,f1_err,xi,delta\n");
        for (size_t i = 0; i < s->n_points; ++i)
            fprintf(fp, "%.8g,%.6g,%.6g,%.6g,%.8g\n", s->points[i].delta / s->exact,
                    s->points[i].f1, s->points[i].f1_err, s->xi_star, s->points[i].delta);
        if (vg_afile_commit(af) != VG_OK) bad = 1;
    } else {
        bad = 1;
    }
    if (bad) cli_warn("figure 14, %s: %s", name, vg_errmsg());
    return bad ? -1 : 0;
}
