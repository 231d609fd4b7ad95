/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The particle engines behind one operations table (include/vibrogas/engine.h). */
#include "vibrogas/engine.h"

#include <math.h>
#include <stdlib.h>

#include "vibrogas/dsmc.h"
#include "vibrogas/edmd.h"

struct vg_engine {
    const vg_engine_type *type;
    void *sim;
    double *buf; /* 4 n doubles for engines that copy their state into a view */
};

/* --- DSMC ------------------------------------------------------------------------------ */

static vg_status dsmc_create(const void *config, void **sim)
{
    return vg_dsmc_new(config, (vg_dsmc **)sim);
}
static void dsmc_destroy(void *sim)
{
    vg_dsmc_free(sim);
}
static vg_status dsmc_run_until(void *sim, double t)
{
    return vg_dsmc_run_until(sim, t);
}
static double dsmc_time(const void *sim)
{
    return vg_dsmc_time(sim);
}
static size_t dsmc_n(const void *sim)
{
    return vg_dsmc_n_particles(sim);
}
static void dsmc_view(const void *sim, double *buf, vg_engine_view *v)
{
    (void)buf;
    v->n = vg_dsmc_n_particles(sim);
    vg_dsmc_particles(sim, &v->x, &v->y, &v->vx, &v->vy);
}
static vg_engine_stats dsmc_stats(const void *sim)
{
    const vg_dsmc_stats st = vg_dsmc_stats_get(sim);
    vg_engine_stats s = {vg_dsmc_kinetic_energy(sim), st.dissipated, st.collisions, st.drive};
    return s;
}
static vg_status dsmc_check(const void *sim)
{
    return vg_dsmc_check(sim);
}
static vg_status dsmc_fault(void *sim, size_t i)
{
    return vg_dsmc_inject_fault(sim, i);
}
static vg_status dsmc_save(const void *sim, vg_ckpt_writer *w)
{
    return vg_dsmc_save_to(sim, w);
}
static vg_status dsmc_load(vg_ckpt_reader *r, int n_threads, void **sim)
{
    return vg_dsmc_load_from(r, n_threads, (vg_dsmc **)sim);
}
static vg_engine_units dsmc_units(const void *sim)
{
    const vg_dsmc_config *c = vg_dsmc_config_get(sim);
    vg_engine_units u = {c->lx, c->ly,        1.0,         1.0, vg_dsmc_info_get(sim).dt,
                         0.0,   c->wall.kind, "lambda_bar"};
    return u;
}

const vg_engine_type vg_engine_dsmc = {
    "dsmc",    VG_CKPT_KIND_DSMC, dsmc_create, dsmc_destroy, dsmc_run_until, dsmc_time,
    dsmc_n,    dsmc_view,         0,           dsmc_stats,   dsmc_check,     dsmc_fault,
    dsmc_save, dsmc_load,         dsmc_units};

/* --- event-driven MD ---------------------------------------------------------------------- */

static vg_status md_create(const void *config, void **sim)
{
    return vg_edmd_new(config, (vg_edmd **)sim);
}
static void md_destroy(void *sim)
{
    vg_edmd_free(sim);
}
static vg_status md_run_until(void *sim, double t)
{
    return vg_edmd_run_until(sim, t);
}
static double md_time(const void *sim)
{
    return vg_edmd_time(sim);
}
static size_t md_n(const void *sim)
{
    return vg_edmd_n_particles(sim);
}
static void md_view(const void *sim, double *buf, vg_engine_view *v)
{
    size_t n = vg_edmd_n_particles(sim);
    vg_edmd_state(sim, buf, buf + n, buf + 2 * n, buf + 3 * n);
    v->n = n;
    v->x = buf;
    v->y = buf + n;
    v->vx = buf + 2 * n;
    v->vy = buf + 3 * n;
}
static vg_engine_stats md_stats(const void *sim)
{
    vg_edmd_stats st = vg_edmd_stats_get(sim);
    vg_engine_stats s = {vg_edmd_kinetic_energy(sim), st.dissipated, st.collisions, st.drive};
    return s;
}
static vg_status md_check(const void *sim)
{
    return vg_edmd_check(sim);
}
static vg_status md_fault(void *sim, size_t i)
{
    return vg_edmd_inject_fault(sim, i);
}
static vg_status md_save(const void *sim, vg_ckpt_writer *w)
{
    return vg_edmd_save_to(sim, w);
}
static vg_status md_load(vg_ckpt_reader *r, int n_threads, void **sim)
{
    (void)n_threads; /* one thread per simulation */
    return vg_edmd_load_from(r, (vg_edmd **)sim);
}
static vg_engine_units md_units(const void *sim)
{
    const vg_edmd_config *c = vg_edmd_config_get(sim);
    /* lambda_bar = 1/(2 sqrt 2 n_bar sigma), n_bar = N/(L_x L_y), sigma = 1 (Eq. 3.4). */
    double lambda = c->lx * c->ly / (2.0 * sqrt(2.0) * (double)vg_edmd_n_particles(sim));
    vg_engine_units u = {c->lx,        c->ly,  lambda,
                         lambda,       0.0,    c->wall.kind == VG_WALL_PERIODIC ? 0.0 : 0.5,
                         c->wall.kind, "sigma"};
    return u;
}

const vg_engine_type vg_engine_md = {
    "md", VG_CKPT_KIND_EDMD, md_create, md_destroy, md_run_until, md_time, md_n,    md_view,
    1,    md_stats,          md_check,  md_fault,   md_save,      md_load, md_units};

/* --- the common face ---------------------------------------------------------------------- */

vg_status vg_engine_adopt(const vg_engine_type *type, void *sim, vg_engine **out)
{
    *out = NULL;
    if (!type || !sim) return VG_FAIL(VG_EINVAL, "engine: NULL type or simulation");
    vg_engine *e = calloc(1, sizeof *e);
    if (e && type->copies_view) {
        e->buf = malloc(4 * type->n_particles(sim) * sizeof *e->buf);
        if (!e->buf) {
            free(e);
            e = NULL;
        }
    }
    if (!e) {
        type->destroy(sim);
        return VG_FAIL(VG_ENOMEM, "engine: allocation");
    }
    e->type = type;
    e->sim = sim;
    *out = e;
    return VG_OK;
}

vg_status vg_engine_new(const vg_engine_type *type, const void *config, vg_engine **out)
{
    *out = NULL;
    if (!type || !config) return VG_FAIL(VG_EINVAL, "engine: NULL type or configuration");
    void *sim = NULL;
    vg_status st = type->create(config, &sim);
    if (st != VG_OK) return st;
    return vg_engine_adopt(type, sim, out);
}

vg_status vg_engine_load(const vg_engine_type *type, vg_ckpt_reader *r, int n_threads,
                         vg_engine **out)
{
    *out = NULL;
    if (!type || !r) return VG_FAIL(VG_EINVAL, "engine: NULL type or reader");
    void *sim = NULL;
    vg_status st = type->load_from(r, n_threads, &sim);
    if (st != VG_OK) return st;
    return vg_engine_adopt(type, sim, out);
}

vg_status vg_engine_load_file(const char *path, vg_engine **out)
{
    static const vg_engine_type *const types[] = {&vg_engine_dsmc, &vg_engine_md};
    *out = NULL;
    for (size_t k = 0; k < sizeof types / sizeof types[0]; ++k) {
        vg_ckpt_reader *r = NULL;
        if (vg_ckpt_reader_open(path, types[k]->ckpt_kind, &r) != VG_OK) continue;
        vg_status st = vg_engine_load(types[k], r, 1, out);
        vg_ckpt_reader_free(r);
        if (st == VG_OK) return VG_OK;
    }
    return VG_FAIL(VG_EFORMAT, "'%s' is not a readable DSMC or MD state", path);
}

void vg_engine_free(vg_engine *e)
{
    if (!e) return;
    e->type->destroy(e->sim);
    free(e->buf);
    free(e);
}

const vg_engine_type *vg_engine_type_of(const vg_engine *e)
{
    return e->type;
}
void *vg_engine_sim(const vg_engine *e)
{
    return e->sim;
}
vg_status vg_engine_run_until(vg_engine *e, double t)
{
    return e->type->run_until(e->sim, t);
}
double vg_engine_time(const vg_engine *e)
{
    return e->type->time(e->sim);
}
size_t vg_engine_n_particles(const vg_engine *e)
{
    return e->type->n_particles(e->sim);
}
vg_engine_view vg_engine_view_get(vg_engine *e)
{
    vg_engine_view v;
    e->type->view(e->sim, e->buf, &v);
    return v;
}
vg_engine_stats vg_engine_stats_get(const vg_engine *e)
{
    return e->type->stats(e->sim);
}
vg_engine_units vg_engine_units_get(const vg_engine *e)
{
    return e->type->units(e->sim);
}
vg_status vg_engine_check(const vg_engine *e)
{
    return e->type->check(e->sim);
}
vg_status vg_engine_inject_fault(vg_engine *e, size_t i)
{
    return e->type->inject_fault(e->sim, i);
}
vg_status vg_engine_save_to(const vg_engine *e, vg_ckpt_writer *w)
{
    return e->type->save_to(e->sim, w);
}
