/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Exact MD restarts: the engine's complete state (particles, calendar, clocks, counters, RNG) as
 * checkpoint records. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "edmd_impl.h"

#define T_CFGD VG_CKPT_TAG('M', 'C', 'F', 'D') /* config doubles */
#define T_CFGU VG_CKPT_TAG('M', 'C', 'F', 'U') /* config integers */
#define T_GEOM VG_CKPT_TAG('M', 'G', 'E', 'O') /* n, cells, buckets, record sizes */
#define T_CLK  VG_CKPT_TAG('M', 'C', 'L', 'K') /* now, t_base, calendar w, t0, view */
#define T_CNT  VG_CKPT_TAG('M', 'C', 'N', 'T') /* next_sync, calendar cur, n_heap, n_in_slots */
#define T_STAT VG_CKPT_TAG('M', 'S', 'T', 'A') /* vg_edmd_stats, as u64 + doubles */
#define T_STAD VG_CKPT_TAG('M', 'S', 'T', 'D')
#define T_PART VG_CKPT_TAG('M', 'P', 'R', 'T') /* hot particle records */
#define T_COLD VG_CKPT_TAG('M', 'P', 'E', 'V') /* event records */
#define T_HEAD VG_CKPT_TAG('M', 'H', 'E', 'D') /* cell list heads */
#define T_CENT VG_CKPT_TAG('M', 'C', 'E', 'N') /* calendar per-id records */
#define T_CHEP VG_CKPT_TAG('M', 'C', 'H', 'P') /* calendar heap */
#define T_CHED VG_CKPT_TAG('M', 'C', 'H', 'D') /* calendar bucket heads */
#define T_RNG  VG_CKPT_TAG('M', 'R', 'N', 'G') /* thermal-wall stream */

enum { N_CFGD = 8, N_CFGU = 7, N_GEOM = 7, N_CLK = 5, N_CNT = 4, N_STAT = 7, N_STAD = 5 };

vg_status vg_edmd_save_to(const vg_edmd *s, vg_ckpt_writer *w)
{
    if (s->failed)
        return VG_FAIL(VG_ESTATE, "MD checkpoint: the simulation stopped after an error");
    const vg_edmd_config *c = &s->cfg;
    const double cfgd[N_CFGD] = {c->nu,       c->lx,          c->ly,     c->alpha,
                                 c->wall.v_b, c->wall.t_wall, c->t_init, c->tc};
    const double cfgd2[3] = {c->cell_size, c->collapse_dt, 0};
    const uint64_t cfgu[N_CFGU] = {(uint64_t)c->n_particles,
                                   (uint64_t)c->wall.kind,
                                   c->collapse_count,
                                   c->sync_events,
                                   (uint64_t)(c->reorder + 1),
                                   (uint64_t)c->debug,
                                   c->seed};
    const uint64_t geom[N_GEOM] = {s->n,
                                   s->ncx,
                                   s->ncy,
                                   s->cal.nb,
                                   sizeof(edmd_particle),
                                   sizeof(edmd_cold),
                                   sizeof(cal_entry)};
    const double clk[N_CLK] = {s->now, s->t_base, s->cal.w, s->cal.t0, s->view};
    const uint64_t cnt[N_CNT] = {s->next_sync, s->cal.cur, s->cal.n_heap, s->cal.n_in_slots};
    const vg_edmd_stats *t = &s->st;
    const uint64_t stat[N_STAT] = {t->events,    t->collisions, t->tc_collisions, t->wall_hits,
                                   t->crossings, t->stale,      t->drive.hits};
    const double stad[N_STAD] = {t->dissipated, t->virial, t->drive.energy, t->drive.momentum,
                                 t->impulse_xl};
    vg_status rc;
    if ((rc = vg_ckpt_add_doubles(w, T_CFGD, cfgd, N_CFGD)) != VG_OK ||
        (rc = vg_ckpt_add_doubles(w, VG_CKPT_TAG('M', 'C', 'F', '2'), cfgd2, 3)) != VG_OK ||
        (rc = vg_ckpt_add_u64s(w, T_CFGU, cfgu, N_CFGU)) != VG_OK ||
        (rc = vg_ckpt_add_u64s(w, T_GEOM, geom, N_GEOM)) != VG_OK ||
        (rc = vg_ckpt_add_doubles(w, T_CLK, clk, N_CLK)) != VG_OK ||
        (rc = vg_ckpt_add_u64s(w, T_CNT, cnt, N_CNT)) != VG_OK ||
        (rc = vg_ckpt_add_u64s(w, T_STAT, stat, N_STAT)) != VG_OK ||
        (rc = vg_ckpt_add_doubles(w, T_STAD, stad, N_STAD)) != VG_OK ||
        (rc = vg_ckpt_add(w, T_PART, s->p, (size_t)s->n * sizeof *s->p)) != VG_OK ||
        (rc = vg_ckpt_add(w, T_COLD, s->c, (size_t)s->n * sizeof *s->c)) != VG_OK ||
        (rc = vg_ckpt_add(w, T_HEAD, s->head, (size_t)s->ncx * s->ncy * sizeof *s->head)) !=
            VG_OK ||
        (rc = vg_ckpt_add(w, T_CENT, s->cal.e, (size_t)s->n * sizeof *s->cal.e)) != VG_OK ||
        (rc = vg_ckpt_add(w, T_CHEP, s->cal.heap,
                          ((size_t)s->cal.n_heap + 1) * sizeof *s->cal.heap)) != VG_OK ||
        (rc = vg_ckpt_add(w, T_CHED, s->cal.head, ((size_t)s->cal.nb + 1) * sizeof *s->cal.head)) !=
            VG_OK)
        return rc;
    return vg_rng_save_to(&s->rng_wall, 1, w, T_RNG);
}

static vg_status get_exact(vg_ckpt_reader *r, uint32_t tag, void *dst, size_t size)
{
    const void *data;
    size_t got;
    vg_status rc = vg_ckpt_find(r, tag, &data, &got);
    if (rc) return rc;
    char name[5];
    vg_ckpt_tag_name(tag, name);
    if (got != size)
        return VG_FAIL(VG_EFORMAT, "MD checkpoint: record %s has %zu bytes, expected %zu", name,
                       got, size);
    memcpy(dst, data, size);
    return VG_OK;
}

vg_status vg_edmd_load_from(vg_ckpt_reader *r, vg_edmd **out)
{
    *out = NULL;
    double cfgd[N_CFGD], cfgd2[3], clk[N_CLK], stad[N_STAD];
    uint64_t cfgu[N_CFGU], geom[N_GEOM], cnt[N_CNT], stat[N_STAT];
    vg_status rc;
    if ((rc = vg_ckpt_get_doubles(r, T_CFGD, cfgd, N_CFGD)) != VG_OK ||
        (rc = vg_ckpt_get_doubles(r, VG_CKPT_TAG('M', 'C', 'F', '2'), cfgd2, 3)) != VG_OK ||
        (rc = vg_ckpt_get_u64s(r, T_CFGU, cfgu, N_CFGU)) != VG_OK ||
        (rc = vg_ckpt_get_u64s(r, T_GEOM, geom, N_GEOM)) != VG_OK ||
        (rc = vg_ckpt_get_doubles(r, T_CLK, clk, N_CLK)) != VG_OK ||
        (rc = vg_ckpt_get_u64s(r, T_CNT, cnt, N_CNT)) != VG_OK ||
        (rc = vg_ckpt_get_u64s(r, T_STAT, stat, N_STAT)) != VG_OK ||
        (rc = vg_ckpt_get_doubles(r, T_STAD, stad, N_STAD)) != VG_OK)
        return rc;
    if (cfgu[1] > (uint64_t)VG_WALL_PERIODIC || cfgu[0] == 0 || cfgu[0] >= UINT32_MAX - 2 ||
        cfgu[4] > 2 || cfgu[6] == 0 || cfgu[5] > 1)
        return VG_FAIL(VG_EFORMAT, "MD checkpoint: invalid configuration record");
    if (geom[4] != sizeof(edmd_particle) || geom[5] != sizeof(edmd_cold) ||
        geom[6] != sizeof(cal_entry))
        return VG_FAIL(VG_EFORMAT, "MD checkpoint: record layout of another build");
    vg_edmd_config c = vg_edmd_config_default();
    c.nu = cfgd[0];
    c.lx = cfgd[1];
    c.ly = cfgd[2];
    c.alpha = cfgd[3];
    c.wall.v_b = cfgd[4];
    c.wall.t_wall = cfgd[5];
    c.t_init = cfgd[6];
    c.tc = cfgd[7];
    c.cell_size = cfgd2[0];
    c.collapse_dt = cfgd2[1];
    c.n_particles = (size_t)cfgu[0];
    c.wall.kind = (vg_wall_kind)cfgu[1];
    c.collapse_count = (unsigned)cfgu[2];
    c.sync_events = cfgu[3];
    c.reorder = (int)cfgu[4] - 1;
    c.debug = (int)cfgu[5];
    c.seed = cfgu[6];
    /* The same config rebuilds the same geometry; the state is then overwritten. The disk
     * count is checked against the particle records first, so a crafted file cannot make the
     * loader build (allocate, place) more disks than the file holds. */
    const void *rec = NULL;
    size_t rec_size = 0;
    if ((rc = vg_ckpt_find(r, T_PART, &rec, &rec_size)) != VG_OK) return rc;
    if (cfgu[0] != geom[0] || rec_size != geom[0] * sizeof(edmd_particle))
        return VG_FAIL(VG_EFORMAT,
                       "MD checkpoint: %llu disks configured, %llu saved, %zu bytes of "
                       "particle records",
                       (unsigned long long)cfgu[0], (unsigned long long)geom[0], rec_size);
    vg_edmd *s = NULL;
    if ((rc = vg_edmd_new(&c, &s)) != VG_OK)
        return VG_FAIL(VG_EFORMAT, "MD checkpoint: configuration rejected: %s", vg_errmsg());
    if (geom[0] != s->n || geom[1] != s->ncx || geom[2] != s->ncy || geom[3] != s->cal.nb ||
        cnt[2] > s->n || cnt[3] > s->n) {
        vg_edmd_free(s);
        return VG_FAIL(VG_EFORMAT, "MD checkpoint: sizes do not match the configuration");
    }
    s->now = clk[0];
    s->t_base = clk[1];
    s->cal.w = clk[2];
    s->cal.t0 = clk[3];
    s->view = clk[4];
    s->next_sync = cnt[0];
    s->cal.cur = cnt[1];
    s->cal.cur_slot = (uint32_t)(s->cal.cur % s->cal.nb);
    s->cal.n_heap = (uint32_t)cnt[2];
    s->cal.n_in_slots = (uint32_t)cnt[3];
    vg_edmd_stats *t = &s->st;
    t->events = stat[0];
    t->collisions = stat[1];
    t->tc_collisions = stat[2];
    t->wall_hits = stat[3];
    t->crossings = stat[4];
    t->stale = stat[5];
    t->drive.hits = stat[6];
    t->dissipated = stad[0];
    t->virial = stad[1];
    t->drive.energy = stad[2];
    t->drive.momentum = stad[3];
    t->impulse_xl = stad[4];
    if ((rc = get_exact(r, T_PART, s->p, (size_t)s->n * sizeof *s->p)) != VG_OK ||
        (rc = get_exact(r, T_COLD, s->c, (size_t)s->n * sizeof *s->c)) != VG_OK ||
        (rc = get_exact(r, T_HEAD, s->head, (size_t)s->ncx * s->ncy * sizeof *s->head)) != VG_OK ||
        (rc = get_exact(r, T_CENT, s->cal.e, (size_t)s->n * sizeof *s->cal.e)) != VG_OK ||
        (rc = get_exact(r, T_CHEP, s->cal.heap,
                        ((size_t)s->cal.n_heap + 1) * sizeof *s->cal.heap)) != VG_OK ||
        (rc = get_exact(r, T_CHED, s->cal.head, ((size_t)s->cal.nb + 1) * sizeof *s->cal.head)) !=
            VG_OK ||
        (rc = vg_rng_load_from(&s->rng_wall, 1, r, T_RNG)) != VG_OK) {
        vg_edmd_free(s);
        return rc == VG_EFORMAT ? rc : VG_FAIL(VG_EFORMAT, "MD checkpoint: %s", vg_errmsg());
    }
    if ((rc = vg_edmd_check(s)) != VG_OK) {
        vg_edmd_free(s);
        return VG_FAIL(VG_EFORMAT, "MD checkpoint: restored state fails its checks: %s",
                       vg_errmsg());
    }
    *out = s;
    return VG_OK;
}

vg_status vg_edmd_save(const vg_edmd *s, const char *path)
{
    vg_ckpt_writer *w = NULL;
    vg_status rc = vg_ckpt_writer_open(path, VG_CKPT_KIND_EDMD, &w);
    if (rc) return rc;
    if ((rc = vg_edmd_save_to(s, w)) != VG_OK) {
        vg_ckpt_writer_abort(w);
        return rc;
    }
    return vg_ckpt_writer_commit(w);
}

vg_status vg_edmd_load(const char *path, vg_edmd **out)
{
    *out = NULL;
    vg_ckpt_reader *r = NULL;
    vg_status rc = vg_ckpt_reader_open(path, VG_CKPT_KIND_EDMD, &r);
    if (rc) return rc;
    rc = vg_edmd_load_from(r, out);
    vg_ckpt_reader_free(r);
    return rc;
}
