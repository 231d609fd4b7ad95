/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Exact DSMC restarts: the engine's complete state as checkpoint records, and back. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dsmc_impl.h"

#define T_CFGD VG_CKPT_TAG('D', 'C', 'F', 'D') /* config doubles */
#define T_CFGU VG_CKPT_TAG('D', 'C', 'F', 'U') /* config integers */
#define T_GEOM VG_CKPT_TAG('D', 'G', 'E', 'O') /* resolved sizes, to detect a different build */
#define T_CNTS VG_CKPT_TAG('D', 'C', 'N', 'T') /* step, collisions, candidates, wall hits */
#define T_SUMS VG_CKPT_TAG('D', 'S', 'U', 'M') /* dissipated, wall energy, wall momentum, dt */
#define T_X    VG_CKPT_TAG('D', 'P', 'X', ' ')
#define T_Y    VG_CKPT_TAG('D', 'P', 'Y', ' ')
#define T_VX   VG_CKPT_TAG('D', 'V', 'X', ' ')
#define T_VY   VG_CKPT_TAG('D', 'V', 'Y', ' ')
#define T_GMAX VG_CKPT_TAG('D', 'G', 'M', 'X')
#define T_REM  VG_CKPT_TAG('D', 'R', 'E', 'M')
#define T_STRT VG_CKPT_TAG('D', 'S', 'T', 'A')
/* Optional: present only when the run uses the options it holds (subcells), so that every
 * other run's file is what it was before they existed. */
#define T_RESO VG_CKPT_TAG('D', 'R', 'E', 'S') /* subcells, dt_follow, steps, level, max level */
#define T_FCOL VG_CKPT_TAG('D', 'F', 'C', 'O') /* dt_follow: collisions per cell in the window */
#define T_FOCC VG_CKPT_TAG('D', 'F', 'O', 'C') /* dt_follow: particle counts per cell summed */
#define T_FLEV VG_CKPT_TAG('D', 'F', 'L', 'V') /* dt_follow, local sub-steps: level per cell */
#define T_ENSK VG_CKPT_TAG('D', 'E', 'N', 'S') /* enskog_nu, virial */

enum { N_CFGD = 9, N_CFGU = 4, N_GEOM = 4, N_CNTS = 4, N_SUMS = 4 };

vg_status vg_dsmc_save_to(const vg_dsmc *s, vg_ckpt_writer *w)
{
    const vg_dsmc_config *c = &s->cfg;
    const double cfgd[N_CFGD] = {c->alpha, c->lx,        c->ly,      c->wall.v_b, c->wall.t_wall,
                                 c->ppc,   c->cell_frac, c->dt_frac, c->t_init};
    /* The seed actually used, so that a run seeded from the OS continues its own streams. */
    const uint64_t cfgu[N_CFGU] = {(uint64_t)c->wall.kind, (uint64_t)c->n_particles, s->seed,
                                   (uint64_t)c->n_threads};
    const uint64_t geom[N_GEOM] = {(uint64_t)s->n, (uint64_t)s->ncx, (uint64_t)s->ncy,
                                   (uint64_t)s->n_blocks};
    const uint64_t cnts[N_CNTS] = {s->step, s->collisions, s->candidates, s->ledger.hits};
    const double sums[N_SUMS] = {s->dissipated, s->ledger.energy, s->ledger.momentum, s->dt0};
    vg_ckpt_add_doubles(w, T_CFGD, cfgd, N_CFGD);
    vg_ckpt_add_u64s(w, T_CFGU, cfgu, N_CFGU);
    vg_ckpt_add_u64s(w, T_GEOM, geom, N_GEOM);
    vg_ckpt_add_u64s(w, T_CNTS, cnts, N_CNTS);
    vg_ckpt_add_doubles(w, T_SUMS, sums, N_SUMS);
    vg_ckpt_add_doubles(w, T_X, s->x, s->n);
    vg_ckpt_add_doubles(w, T_Y, s->y, s->n);
    vg_ckpt_add_doubles(w, T_VX, s->vx, s->n);
    vg_ckpt_add_doubles(w, T_VY, s->vy, s->n);
    vg_ckpt_add_doubles(w, T_GMAX, s->gmax, s->nc);
    vg_ckpt_add_doubles(w, T_REM, s->rem, s->nc);
    if (c->subcells || c->dt_follow) {
        const uint64_t reso[5] = {(uint64_t)c->subcells, (uint64_t)c->dt_follow, s->nominal,
                                  s->cell_lv ? s->lv_now : s->level, s->level_max};
        vg_ckpt_add_u64s(w, T_RESO, reso, 5);
    }
    if (c->enskog_nu > 0.0) {
        const double ens[2] = {c->enskog_nu, s->virial};
        vg_ckpt_add_doubles(w, T_ENSK, ens, 2);
    }
    if (c->dt_follow) {
        vg_ckpt_add_u64s(w, T_FCOL, s->fol_coll, s->nc);
        vg_ckpt_add_u64s(w, T_FOCC, s->fol_occ, s->nc);
    }
    if (s->cell_lv) vg_ckpt_add(w, T_FLEV, s->cell_lv, s->nc);
    return vg_ckpt_add(w, T_STRT, s->start, (s->nc + 1) * sizeof *s->start);
}

vg_status vg_dsmc_load_from(vg_ckpt_reader *r, int n_threads, vg_dsmc **out)
{
    *out = NULL;
    double cfgd[N_CFGD], sums[N_SUMS];
    uint64_t cfgu[N_CFGU], geom[N_GEOM], cnts[N_CNTS];
    vg_status rc;
    if ((rc = vg_ckpt_get_doubles(r, T_CFGD, cfgd, N_CFGD)) != VG_OK ||
        (rc = vg_ckpt_get_u64s(r, T_CFGU, cfgu, N_CFGU)) != VG_OK ||
        (rc = vg_ckpt_get_u64s(r, T_GEOM, geom, N_GEOM)) != VG_OK ||
        (rc = vg_ckpt_get_u64s(r, T_CNTS, cnts, N_CNTS)) != VG_OK ||
        (rc = vg_ckpt_get_doubles(r, T_SUMS, sums, N_SUMS)) != VG_OK)
        return rc;
    vg_dsmc_config c = vg_dsmc_config_default();
    c.dt_follow = 0; /* without a resolution record both options are off */
    c.alpha = cfgd[0];
    c.lx = cfgd[1];
    c.ly = cfgd[2];
    c.wall.v_b = cfgd[3];
    c.wall.t_wall = cfgd[4];
    c.ppc = cfgd[5];
    c.cell_frac = cfgd[6];
    c.dt_frac = cfgd[7];
    c.t_init = cfgd[8];
    if (cfgu[0] > (uint64_t)VG_WALL_PERIODIC || cfgu[1] > VG_DSMC_MAX_PARTICLES || cfgu[2] == 0 ||
        cfgu[3] > 1024)
        return VG_FAIL(VG_EFORMAT, "DSMC checkpoint: invalid configuration record");
    c.wall.kind = (vg_wall_kind)cfgu[0];
    c.n_particles = (size_t)cfgu[1];
    c.seed = cfgu[2];
    c.n_threads = n_threads > 0 ? n_threads : (int)cfgu[3];
    uint64_t reso[5] = {0, 0, cnts[0], 0, 0};
    if (vg_ckpt_has(r, T_RESO)) {
        if ((rc = vg_ckpt_get_u64s(r, T_RESO, reso, 5)) != VG_OK) return rc;
        if (reso[0] > 1 || reso[1] > 1 || reso[3] > 20 || reso[4] > 20 || reso[3] > reso[4] ||
            reso[2] > cnts[0] || (!reso[1] && reso[2] != cnts[0]))
            return VG_FAIL(VG_EFORMAT, "DSMC checkpoint: invalid resolution record");
        c.subcells = (int)reso[0];
        c.dt_follow = (int)reso[1];
    }
    double ens[2] = {0.0, 0.0};
    if (vg_ckpt_has(r, T_ENSK)) {
        if ((rc = vg_ckpt_get_doubles(r, T_ENSK, ens, 2)) != VG_OK) return rc;
        if (!(ens[0] > 0.0 && ens[0] <= 0.6) || !isfinite(ens[1]) || ens[1] < 0.0)
            return VG_FAIL(VG_EFORMAT, "DSMC checkpoint: invalid Enskog record");
        c.enskog_nu = ens[0];
    }
    /* The simulation is rebuilt from its configuration (sizes, dt, cells), then its state is
     * replaced by the saved one. A different resolved geometry means a different build. The
     * sizes are checked against the records before anything is allocated, so a crafted file
     * cannot make the loader allocate more than the file holds. */
    vg_dsmc_info info;
    if ((rc = vg_dsmc_resolve_(&c, &info)) != VG_OK)
        return VG_FAIL(VG_EFORMAT, "DSMC checkpoint: saved configuration rejected: %s",
                       vg_errmsg());
    size_t n_rec = 0, nc_rec = 0;
    if ((rc = vg_ckpt_count(r, T_X, sizeof(double), &n_rec)) != VG_OK ||
        (rc = vg_ckpt_count(r, T_GMAX, sizeof(double), &nc_rec)) != VG_OK)
        return rc;
    if (geom[0] != info.n_particles || geom[1] != info.n_cx || geom[2] != info.n_cy ||
        n_rec != info.n_particles || nc_rec != info.n_cx * info.n_cy)
        return VG_FAIL(VG_EFORMAT,
                       "DSMC checkpoint: saved run had %llu particles, %llux%llu cells; this "
                       "build resolves the same configuration differently",
                       (unsigned long long)geom[0], (unsigned long long)geom[1],
                       (unsigned long long)geom[2]);
    vg_dsmc *s = NULL;
    if ((rc = vg_dsmc_new(&c, &s)) != VG_OK)
        return VG_FAIL(VG_EFORMAT, "DSMC checkpoint: saved configuration rejected: %s",
                       vg_errmsg());
    if (geom[0] != s->n || geom[1] != s->ncx || geom[2] != s->ncy || geom[3] != s->n_blocks ||
        memcmp(&sums[3], &s->dt0, sizeof s->dt0) != 0) {
        vg_dsmc_free(s);
        return VG_FAIL(VG_EFORMAT,
                       "DSMC checkpoint: saved run had %llu particles, %llux%llu cells; this "
                       "build resolves the same configuration differently",
                       (unsigned long long)geom[0], (unsigned long long)geom[1],
                       (unsigned long long)geom[2]);
    }
    if ((rc = vg_ckpt_get_doubles(r, T_X, s->x, s->n)) != VG_OK ||
        (rc = vg_ckpt_get_doubles(r, T_Y, s->y, s->n)) != VG_OK ||
        (rc = vg_ckpt_get_doubles(r, T_VX, s->vx, s->n)) != VG_OK ||
        (rc = vg_ckpt_get_doubles(r, T_VY, s->vy, s->n)) != VG_OK ||
        (rc = vg_ckpt_get_doubles(r, T_GMAX, s->gmax, s->nc)) != VG_OK ||
        (rc = vg_ckpt_get_doubles(r, T_REM, s->rem, s->nc)) != VG_OK ||
        (rc = vg_ckpt_get(r, T_STRT, s->start, (s->nc + 1) * sizeof *s->start)) != VG_OK ||
        (c.dt_follow && ((rc = vg_ckpt_get_u64s(r, T_FCOL, s->fol_coll, s->nc)) != VG_OK ||
                         (rc = vg_ckpt_get_u64s(r, T_FOCC, s->fol_occ, s->nc)) != VG_OK))) {
        vg_dsmc_free(s);
        return rc;
    }
    if (s->cell_lv) {
        /* local sub-steps: the box's step stays dt0, the cells keep their levels */
        if (!vg_ckpt_has(r, T_FLEV)) {
            vg_dsmc_free(s);
            return VG_FAIL(VG_EFORMAT, "DSMC checkpoint: dt_follow run without per-cell levels "
                                       "(written by a version that sub-stepped the whole box)");
        }
        if ((rc = vg_ckpt_get(r, T_FLEV, s->cell_lv, s->nc)) != VG_OK) {
            vg_dsmc_free(s);
            return rc;
        }
        uint32_t top = 0;
        for (size_t k = 0; k < s->nc; ++k)
            top = s->cell_lv[k] > top ? s->cell_lv[k] : top;
        if (top != reso[3] || top > VG_DSMC_LV_MAX || reso[4] < top || reso[2] != cnts[0]) {
            vg_dsmc_free(s);
            return VG_FAIL(VG_EFORMAT, "DSMC checkpoint: invalid per-cell sub-step levels");
        }
        vg_dsmc_fine_cells_(s);
        reso[3] = 0;
    }
    s->step = cnts[0];
    s->nominal = reso[2];
    s->level = (uint32_t)reso[3];
    s->level_max = (uint32_t)reso[4];
    s->dt = ldexp(s->dt0, -(int)s->level);
    s->coef = ldexp(s->coef0, -(int)s->level);
    s->collisions = cnts[1];
    s->candidates = cnts[2];
    s->ledger.hits = cnts[3];
    s->dissipated = sums[0];
    s->virial = ens[1];
    s->ledger.energy = sums[1];
    s->ledger.momentum = sums[2];
    /* Saved state passed its checksum; its invariants are checked all the same. */
    if ((rc = vg_dsmc_check(s)) != VG_OK) {
        char msg[256];
        snprintf(msg, sizeof msg, "%s", vg_errmsg());
        vg_dsmc_free(s);
        return VG_FAIL(VG_EFORMAT, "DSMC checkpoint: inconsistent state: %s", msg);
    }
    *out = s;
    return VG_OK;
}

vg_status vg_dsmc_save(const vg_dsmc *s, const char *path)
{
    vg_ckpt_writer *w = NULL;
    vg_status rc = vg_ckpt_writer_open(path, VG_CKPT_KIND_DSMC, &w);
    if (rc != VG_OK) return rc;
    vg_dsmc_save_to(s, w);
    return vg_ckpt_writer_commit(w);
}

vg_status vg_dsmc_load(const char *path, vg_dsmc **out)
{
    *out = NULL;
    vg_ckpt_reader *r = NULL;
    vg_status rc = vg_ckpt_reader_open(path, VG_CKPT_KIND_DSMC, &r);
    if (rc != VG_OK) return rc;
    rc = vg_dsmc_load_from(r, 0, out);
    vg_ckpt_reader_free(r);
    return rc;
}
