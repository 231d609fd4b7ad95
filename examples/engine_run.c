/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The engine interface and the run driver (docs/architecture.md): an MD run of the vibrated
 * box through vg_engine and vg_run, with a sample hook that records the centre of mass of the
 * disks. After the transient the wall's power balances the collisions' dissipation (exit 1 if
 * they differ by more than 10 %), and the centre of mass sits on the dense side, x > L_x/2.
 */
#include <stdio.h>

#include <vibrogas/vibrogas.h>

typedef struct com {
    double sum_x;
    size_t snaps;
    double lx;
} com;

/* The sample hook: the mean x of the disks in each snapshot, in units of L_x. */
static vg_status on_sample(void *ctx, vg_run *r, const vg_engine_view *v)
{
    com *c = ctx;
    (void)r;
    double s = 0.0;
    for (size_t i = 0; i < v->n; ++i)
        s += v->x[i];
    c->sum_x += s / (double)v->n / c->lx;
    c->snaps++;
    return VG_OK;
}

int main(void)
{
    vg_edmd_config mc = vg_edmd_config_default();
    mc.alpha = 0.9;
    mc.lx = 60.0;
    mc.ly = 60.0;
    mc.nu = 0.03;
    mc.seed = 7;
    mc.init = VG_EDMD_INIT_REFSTATE; /* start from the NS reference state */
    vg_engine *e = NULL;
    if (vg_engine_new(&vg_engine_md, &mc, &e) != VG_OK) {
        fprintf(stderr, "error: %s\n", vg_errmsg());
        return 1;
    }
    const vg_engine_units u = vg_engine_units_get(e);
    com c = {0.0, 0, u.lx};
    vg_run_config rc = vg_run_config_default();
    rc.t_end = 3000.0 * u.time_scale; /* 3000 lambda_bar/v_b in engine time */
    rc.transient = 500.0 * u.time_scale;
    rc.sample_every = 0.5 * u.time_scale;
    rc.series_every = 100.0 * u.time_scale;
    rc.mx = 12;
    rc.my = 12;
    rc.hooks.ctx = &c;
    rc.hooks.sample = on_sample;
    vg_run *r = NULL;
    if (vg_run_new(e, &rc, NULL, &r) != VG_OK || vg_run_execute(r) != VG_OK) {
        fprintf(stderr, "error: %s\n", vg_errmsg());
        vg_run_free(r);
        vg_engine_free(e);
        return 1;
    }
    const vg_run_summary m = vg_run_summary_get(r);
    const double x_mean = c.sum_x / (double)c.snaps;
    printf("MD (%zu disks, lambda_bar = %.3g sigma): %llu snapshots; wall power %.4g, dissipation "
           "%.4g (ratio %.4f); centre of mass at x = %.3f L_x\n",
           vg_engine_n_particles(e), u.lambda_bar, (unsigned long long)m.snapshots,
           m.mean_wall_power, m.mean_dissipation, m.mean_wall_power / m.mean_dissipation, x_mean);
    const int ok = m.snapshots == c.snaps && x_mean > 0.5 &&
                   m.mean_wall_power / m.mean_dissipation > 0.9 &&
                   m.mean_wall_power / m.mean_dissipation < 1.1;
    vg_run_free(r);
    vg_engine_free(e);
    return ok ? 0 : 1;
}
