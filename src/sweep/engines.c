/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The DSMC and MD engines behind the sweep's common engine interface (units lambda_bar/v_b). */
#include <math.h>
#include <stdlib.h>

#include "sweep_impl.h"
#include "vibrogas/dsmc.h"
#include "vibrogas/edmd.h"
#include "vibrogas/restart.h"

struct sweep_engine {
    vg_sweep_engine kind;
    vg_edmd *md;
    vg_dsmc *dsmc;
    double tscale; /* engine time per lambda_bar/v_b */
    double lambda; /* lambda_bar in engine length units */
    double lx, ly;
    size_t n;
    double *x, *y, *vx, *vy;
};

static vg_status alloc_state(sweep_engine *e)
{
    e->x = malloc(e->n * sizeof *e->x);
    e->y = malloc(e->n * sizeof *e->y);
    e->vx = malloc(e->n * sizeof *e->vx);
    e->vy = malloc(e->n * sizeof *e->vy);
    if (!e->x || !e->y || !e->vx || !e->vy)
        return VG_FAIL(VG_ENOMEM, "sweep: %zu particle buffers", e->n);
    return VG_OK;
}

vg_status sweep_engine_new(const vg_sweep_case *c, sweep_engine **out)
{
    *out = NULL;
    if (!(c->alpha > 0.0 && c->alpha <= 1.0))
        return VG_FAIL(VG_EINVAL, "sweep case: alpha = %g, need 0 < alpha <= 1", c->alpha);
    if (!(c->lx > 0.0 && c->delta > 0.0))
        return VG_FAIL(VG_EINVAL, "sweep case: need lx > 0 and delta > 0");
    sweep_engine *e = calloc(1, sizeof *e);
    if (!e) return VG_FAIL(VG_ENOMEM, "sweep: engine allocation");
    e->kind = c->engine;
    e->lx = c->lx;
    e->ly = c->delta * c->lx;
    vg_status st;
    if (c->engine == VG_SWEEP_MD && c->init_refstate) {
        free(e);
        return VG_FAIL(VG_EINVAL, "sweep case: the reference-state start is a DSMC option");
    }
    if (c->engine == VG_SWEEP_MD) {
        vg_edmd_config mc = vg_edmd_config_default();
        mc.lx = e->lx;
        mc.ly = e->ly;
        mc.nu = c->nu;
        mc.n_particles = 0;
        mc.alpha = c->alpha;
        mc.seed = c->seed;
        st = vg_edmd_new(&mc, &e->md);
        if (st != VG_OK) {
            free(e);
            return st;
        }
        e->n = vg_edmd_n_particles(e->md);
        /* lambda_bar = 1/(2 sqrt 2 nbar sigma), nbar = N/(Lx Ly), sigma = 1. */
        e->lambda = e->lx * e->ly / (2.0 * sqrt(2.0) * (double)e->n);
        e->tscale = e->lambda;
    } else {
        vg_dsmc_config dc = vg_dsmc_config_default();
        dc.alpha = c->alpha;
        dc.lx = e->lx;
        dc.ly = e->ly;
        if (c->n_particles) dc.n_particles = c->n_particles;
        if (c->ppc > 0.0) dc.ppc = c->ppc;
        if (c->dt_frac > 0.0) dc.dt_frac = c->dt_frac;
        if (c->cell_frac > 0.0) dc.cell_frac = c->cell_frac;
        dc.seed = c->seed;
        dc.init = c->init_refstate ? VG_DSMC_INIT_REFSTATE : VG_DSMC_INIT_UNIFORM;
        st = vg_dsmc_new(&dc, &e->dsmc);
        if (st != VG_OK) {
            free(e);
            return st;
        }
        e->n = vg_dsmc_n_particles(e->dsmc);
        e->lambda = 1.0;
        e->tscale = 1.0;
    }
    if (e->kind == VG_SWEEP_MD && (st = alloc_state(e)) != VG_OK) {
        sweep_engine_free(e);
        return st;
    }
    *out = e;
    return VG_OK;
}

void sweep_engine_free(sweep_engine *e)
{
    if (!e) return;
    vg_edmd_free(e->md);
    vg_dsmc_free(e->dsmc);
    free(e->x);
    free(e->y);
    free(e->vx);
    free(e->vy);
    free(e);
}

vg_status sweep_engine_run_until(sweep_engine *e, double t)
{
    if (e->kind == VG_SWEEP_MD) return vg_edmd_run_until(e->md, t * e->tscale);
    return vg_dsmc_run_until(e->dsmc, t * e->tscale);
}

vg_status sweep_engine_check(const sweep_engine *e)
{
    return e->kind == VG_SWEEP_MD ? vg_edmd_check(e->md) : vg_dsmc_check(e->dsmc);
}

void sweep_engine_sample(sweep_engine *e, vg_sample *s)
{
    if (e->kind == VG_SWEEP_MD) {
        vg_edmd_state(e->md, e->x, e->y, e->vx, e->vy);
        vg_sample_add(s, e->n, e->x, e->y, e->vx, e->vy);
    } else {
        const double *x, *y, *vx, *vy;
        vg_dsmc_particles(e->dsmc, &x, &y, &vx, &vy);
        vg_sample_add(s, e->n, x, y, vx, vy);
    }
}

double sweep_engine_ke(const sweep_engine *e)
{
    double k =
        e->kind == VG_SWEEP_MD ? vg_edmd_kinetic_energy(e->md) : vg_dsmc_kinetic_energy(e->dsmc);
    return k / (double)e->n;
}

void sweep_engine_geometry(const sweep_engine *e, double *lx, double *ly, double *lambda, size_t *n)
{
    *lx = e->lx;
    *ly = e->ly;
    *lambda = e->lambda;
    *n = e->n;
}

/* --- checkpoints (src/sweep/resume.c) ------------------------------------------------------ */

vg_status sweep_engine_save_to(const sweep_engine *e, vg_ckpt_writer *w)
{
    return e->kind == VG_SWEEP_MD ? vg_edmd_save_to(e->md, w) : vg_dsmc_save_to(e->dsmc, w);
}

vg_status sweep_engine_load_from(sweep_engine *e, vg_ckpt_reader *r)
{
    vg_status st;
    if (e->kind == VG_SWEEP_MD) {
        vg_edmd *md = NULL;
        if ((st = vg_edmd_load_from(r, &md)) != VG_OK) return st;
        if (vg_edmd_n_particles(md) != e->n) {
            vg_edmd_free(md);
            return VG_FAIL(VG_EFORMAT, "sweep checkpoint: particle count differs from the case");
        }
        vg_edmd_free(e->md);
        e->md = md;
    } else {
        vg_dsmc *ds = NULL;
        if ((st = vg_dsmc_load_from(r, 0, &ds)) != VG_OK) return st;
        if (vg_dsmc_n_particles(ds) != e->n) {
            vg_dsmc_free(ds);
            return VG_FAIL(VG_EFORMAT, "sweep checkpoint: particle count differs from the case");
        }
        vg_dsmc_free(e->dsmc);
        e->dsmc = ds;
    }
    return VG_OK;
}
