/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The engine of a sweep case (engine.h): its configuration from the case, and its reload from
 * a case checkpoint. The sweep's times are in lambda_bar/v_b for both engines:
 * vg_engine_units().time_scale converts. */
#include <math.h>
#include <stdlib.h>

#include "sweep_impl.h"
#include "vibrogas/dsmc.h"
#include "vibrogas/edmd.h"

/* The case's engine built from its configuration (and, with init_from, the given state). */
static vg_status engine_from(const vg_sweep_case *c, vg_engine *from, vg_engine **out);

vg_status sweep_engine_new(const vg_sweep_case *c, vg_engine **out)
{
    *out = NULL;
    if (c->init_from) {
        vg_engine *from = NULL;
        vg_status st = vg_engine_load_file(c->init_from, &from);
        if (st == VG_OK) st = engine_from(c, from, out);
        vg_engine_free(from);
        return st;
    }
    return engine_from(c, NULL, out);
}

static vg_status engine_from(const vg_sweep_case *c, vg_engine *from, vg_engine **out)
{
    vg_engine_view v = {0, NULL, NULL, NULL, NULL};
    vg_engine_units fu = {0, 0, 0, 0, 0, 0, VG_WALL_SAWTOOTH, ""};
    if (from) {
        v = vg_engine_view_get(from);
        fu = vg_engine_units_get(from);
    }
    if (!(c->alpha > 0.0 && c->alpha <= 1.0))
        return VG_FAIL(VG_EINVAL, "sweep case: alpha = %g, need 0 < alpha <= 1", c->alpha);
    if (!(c->lx > 0.0 && c->delta > 0.0))
        return VG_FAIL(VG_EINVAL, "sweep case: need lx > 0 and delta > 0");
    if (c->engine == VG_SWEEP_MD) {
        vg_edmd_config mc = vg_edmd_config_default();
        mc.lx = c->lx;
        mc.ly = c->delta * c->lx;
        mc.nu = c->nu;
        mc.n_particles = 0;
        mc.alpha = c->alpha;
        mc.seed = c->seed;
        mc.init = c->init_refstate ? VG_EDMD_INIT_REFSTATE : VG_EDMD_INIT_LATTICE;
        vg_status st = vg_engine_new(&vg_engine_md, &mc, out);
        if (st == VG_OK && from &&
            (st = vg_edmd_set_from(vg_engine_sim(*out), v.n, v.x, v.y, v.vx, v.vy, fu.lx, fu.ly,
                                   fu.margin)) != VG_OK) {
            vg_engine_free(*out);
            *out = NULL;
        }
        return st;
    }
    vg_dsmc_config dc = vg_dsmc_config_default();
    dc.alpha = c->alpha;
    dc.lx = c->lx;
    dc.ly = c->delta * c->lx;
    if (c->n_particles) dc.n_particles = c->n_particles;
    if (c->ppc > 0.0) dc.ppc = c->ppc;
    if (c->dt_frac > 0.0) dc.dt_frac = c->dt_frac;
    if (c->cell_frac > 0.0) dc.cell_frac = c->cell_frac;
    dc.subcells = c->subcells;
    dc.dt_follow = c->dt_follow;
    dc.enskog_nu = c->enskog_nu;
    dc.seed = c->seed;
    dc.init = c->init_refstate ? VG_DSMC_INIT_REFSTATE : VG_DSMC_INIT_UNIFORM;
    if (from) {
        dc.init = VG_DSMC_INIT_PARTICLES;
        dc.init_np = v.n;
        dc.init_x = v.x;
        dc.init_y = v.y;
        dc.init_vx = v.vx;
        dc.init_vy = v.vy;
        dc.init_lx = fu.lx;
        dc.init_ly = fu.ly;
    }
    return vg_engine_new(&vg_engine_dsmc, &dc, out);
}

vg_status sweep_engine_load(vg_engine **e, vg_ckpt_reader *r)
{
    vg_engine *ne = NULL;
    vg_status st = vg_engine_load(vg_engine_type_of(*e), r, 0, &ne);
    if (st != VG_OK) return st;
    if (vg_engine_n_particles(ne) != vg_engine_n_particles(*e)) {
        vg_engine_free(ne);
        return VG_FAIL(VG_EFORMAT, "sweep checkpoint: particle count differs from the case");
    }
    vg_engine_free(*e);
    *e = ne;
    return VG_OK;
}
