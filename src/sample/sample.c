/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Grid field accumulators and energy time series shared by both engines. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "vibrogas/io.h"
#include "vibrogas/sample.h"

/* Sums per bin, stored as 5 consecutive arrays of nb doubles in one block. */
enum { S_COUNT = 0, S_VX, S_VY, S_VXX, S_VYY, S_NSUM };

struct vg_sample {
    vg_sample_config cfg;
    size_t nb;
    double *sum; /* S_NSUM * nb */
    uint64_t snapshots;
    double inv_dx, inv_dy;
};

vg_status vg_sample_new(const vg_sample_config *cfg, vg_sample **out)
{
    *out = NULL;
    if (cfg->mx < 1 || cfg->my < 1)
        return VG_FAIL(VG_EINVAL, "sampling grid %zux%zu, need at least 1x1", cfg->mx, cfg->my);
    if (cfg->mx > 100000 || cfg->my > 100000 || cfg->mx * cfg->my > 100000000)
        return VG_FAIL(VG_EINVAL, "sampling grid %zux%zu is too large", cfg->mx, cfg->my);
    if (!(cfg->lx > 0 && cfg->ly > 0 && isfinite(cfg->lx) && isfinite(cfg->ly)))
        return VG_FAIL(VG_EINVAL, "sampling box %g x %g, need positive sizes", cfg->lx, cfg->ly);
    if (!(cfg->mass > 0 && isfinite(cfg->mass)))
        return VG_FAIL(VG_EINVAL, "particle mass %g, need > 0", cfg->mass);
    if (!(cfg->margin >= 0 && 2 * cfg->margin < fmin(cfg->lx, cfg->ly)))
        return VG_FAIL(VG_EINVAL, "wall margin %g, need 0 <= margin < min(lx, ly)/2", cfg->margin);
    vg_sample *s = calloc(1, sizeof *s);
    if (!s) return VG_FAIL(VG_ENOMEM, "allocating a sampler");
    s->cfg = *cfg;
    s->nb = cfg->mx * cfg->my;
    s->sum = calloc(S_NSUM * s->nb, sizeof *s->sum);
    if (!s->sum) {
        size_t nb = s->nb;
        free(s);
        return VG_FAIL(VG_ENOMEM, "allocating %zu sampling bins", nb);
    }
    s->inv_dx = (double)cfg->mx / cfg->lx;
    s->inv_dy = (double)cfg->my / cfg->ly;
    *out = s;
    return VG_OK;
}

void vg_sample_free(vg_sample *s)
{
    if (!s) return;
    free(s->sum);
    free(s);
}

void vg_sample_reset(vg_sample *s)
{
    memset(s->sum, 0, S_NSUM * s->nb * sizeof *s->sum);
    s->snapshots = 0;
}

const vg_sample_config *vg_sample_config_get(const vg_sample *s)
{
    return &s->cfg;
}

static size_t bin_index(double v, double inv, size_t m)
{
    double f = v * inv;
    if (!(f > 0.0)) return 0; /* also NaN */
    size_t i = (size_t)f;
    return i < m ? i : m - 1;
}

void vg_sample_add(vg_sample *s, size_t n, const double *x, const double *y, const double *vx,
                   const double *vy)
{
    const size_t nb = s->nb, mx = s->cfg.mx, my = s->cfg.my;
    double *c = s->sum + S_COUNT * nb, *sx = s->sum + S_VX * nb, *sy = s->sum + S_VY * nb;
    double *sxx = s->sum + S_VXX * nb, *syy = s->sum + S_VYY * nb;
    for (size_t i = 0; i < n; ++i) {
        size_t b = bin_index(y[i], s->inv_dy, my) * mx + bin_index(x[i], s->inv_dx, mx);
        c[b] += 1.0;
        sx[b] += vx[i];
        sy[b] += vy[i];
        sxx[b] += vx[i] * vx[i];
        syy[b] += vy[i] * vy[i];
    }
    s->snapshots++;
}

uint64_t vg_sample_snapshots(const vg_sample *s)
{
    return s->snapshots;
}

/* Length of [i h, (i+1) h] inside [margin, L - margin]. */
static double reachable(size_t i, double h, double margin, double L)
{
    double lo = fmax((double)i * h, margin), hi = fmin((double)(i + 1) * h, L - margin);
    return hi > lo ? hi - lo : 0.0;
}

vg_status vg_sample_fields(const vg_sample *s, const vg_fields *f)
{
    if (s->snapshots == 0) return VG_FAIL(VG_ESTATE, "no snapshot sampled yet");
    const size_t nb = s->nb;
    const double *c = s->sum + S_COUNT * nb, *sx = s->sum + S_VX * nb, *sy = s->sum + S_VY * nb;
    const double *sxx = s->sum + S_VXX * nb, *syy = s->sum + S_VYY * nb;
    double total = 0.0;
    for (size_t b = 0; b < nb; ++b)
        total += c[b];
    const double m = s->cfg.mass, mg = s->cfg.margin;
    const size_t mx = s->cfg.mx, my = s->cfg.my;
    const double dx = s->cfg.lx / (double)mx, dy = s->cfg.ly / (double)my;
    /* n_b / n_bar = (c_b / A_b) / (total / (lx ly)), A_b the reachable area of bin b;
     * with margin = 0 this is c_b / mean count. */
    const double nbar_area = total / (s->cfg.lx * s->cfg.ly);
    for (size_t b = 0; b < nb; ++b) {
        double area = reachable(b % mx, dx, mg, s->cfg.lx) * reachable(b / mx, dy, mg, s->cfg.ly);
        double ux = NAN, uy = NAN, tx = NAN, ty = NAN;
        if (c[b] > 0) {
            ux = sx[b] / c[b];
            uy = sy[b] / c[b];
            tx = m * (sxx[b] / c[b] - ux * ux);
            ty = m * (syy[b] / c[b] - uy * uy);
        }
        if (f->n) {
            if (mg > 0)
                f->n[b] = (nbar_area > 0 && area > 0) ? c[b] / (area * nbar_area) : 0.0;
            else
                f->n[b] = total > 0 ? c[b] * (double)nb / total : 0.0;
        }
        if (f->ux) f->ux[b] = ux;
        if (f->uy) f->uy[b] = uy;
        if (f->Tx) f->Tx[b] = tx;
        if (f->Ty) f->Ty[b] = ty;
        if (f->T) f->T[b] = 0.5 * (tx + ty);
    }
    return VG_OK;
}

void vg_sample_counts(const vg_sample *s, double *counts)
{
    memcpy(counts, s->sum + S_COUNT * s->nb, s->nb * sizeof *counts);
}

vg_status vg_sample_write_csv(const vg_sample *s, const char *path, double length_scale,
                              double temp_scale)
{
    const size_t nb = s->nb, mx = s->cfg.mx;
    double *buf = malloc(6 * nb * sizeof *buf);
    if (!buf) return VG_FAIL(VG_ENOMEM, "allocating field buffers");
    vg_fields f = {buf, buf + nb, buf + 2 * nb, buf + 3 * nb, buf + 4 * nb, buf + 5 * nb};
    vg_status rc = vg_sample_fields(s, &f);
    if (rc != VG_OK) {
        free(buf);
        return rc;
    }
    vg_afile *af = NULL;
    if ((rc = vg_afile_open(path, &af)) != VG_OK) {
        free(buf);
        return rc;
    }
    FILE *fp = vg_afile_stream(af);
    const double dx = s->cfg.lx / (double)mx, dy = s->cfg.ly / (double)s->cfg.my;
    const double vs = sqrt(temp_scale);
    fputs("x,y,n,T,Tx,Ty,ux,uy\n", fp);
    for (size_t b = 0; b < nb; ++b) {
        size_t ix = b % mx, iy = b / mx;
        fprintf(fp, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n",
                (ix + 0.5) * dx * length_scale, (iy + 0.5) * dy * length_scale, f.n[b],
                f.T[b] * temp_scale, f.Tx[b] * temp_scale, f.Ty[b] * temp_scale, f.ux[b] * vs,
                f.uy[b] * vs);
    }
    free(buf);
    return vg_afile_commit(af);
}

const double *vg_sample_raw(const vg_sample *s, size_t *len)
{
    *len = S_NSUM * s->nb;
    return s->sum;
}

vg_status vg_sample_restore(vg_sample *s, const double *raw, size_t len, uint64_t snapshots)
{
    if (len != S_NSUM * s->nb)
        return VG_FAIL(VG_EFORMAT, "sampler state has %zu values, expected %zu", len,
                       (size_t)(S_NSUM * s->nb));
    memcpy(s->sum, raw, len * sizeof *raw);
    s->snapshots = snapshots;
    return VG_OK;
}

/* ---- time series ---- */

struct vg_series {
    vg_series_row *rows;
    size_t n_rows, cap_rows;
};

vg_status vg_series_new(vg_series **out)
{
    *out = calloc(1, sizeof **out);
    return *out ? VG_OK : VG_FAIL(VG_ENOMEM, "allocating a time series");
}

void vg_series_free(vg_series *s)
{
    if (!s) return;
    free(s->rows);
    free(s);
}

vg_status vg_series_append(vg_series *s, const vg_series_row *row)
{
    if (s->n_rows == s->cap_rows) {
        size_t cap = s->cap_rows ? 2 * s->cap_rows : 256;
        vg_series_row *r = realloc(s->rows, cap * sizeof *r);
        if (!r) return VG_FAIL(VG_ENOMEM, "growing a time series to %zu rows", cap);
        s->rows = r;
        s->cap_rows = cap;
    }
    s->rows[s->n_rows++] = *row;
    return VG_OK;
}

size_t vg_series_length(const vg_series *s)
{
    return s->n_rows;
}

const vg_series_row *vg_series_at(const vg_series *s, size_t i)
{
    return i < s->n_rows ? &s->rows[i] : NULL;
}

void vg_series_clear(vg_series *s)
{
    s->n_rows = 0;
}

vg_status vg_series_write_csv(const vg_series *s, const char *path)
{
    vg_afile *af = NULL;
    vg_status rc = vg_afile_open(path, &af);
    if (rc != VG_OK) return rc;
    FILE *fp = vg_afile_stream(af);
    fputs("t,kinetic_energy,wall_power,dissipation,collisions\n", fp);
    for (size_t i = 0; i < s->n_rows; ++i) {
        const vg_series_row *r = &s->rows[i];
        fprintf(fp, "%.17g,%.17g,%.17g,%.17g,%llu\n", r->t, r->kinetic_energy, r->wall_power,
                r->dissipation, (unsigned long long)r->collisions);
    }
    return vg_afile_commit(af);
}

/* --- checkpoint records (checkpoint.h container) ------------------------------------------ */

#define SAMPLE_HEAD 56u /* u64 mx, my; double lx, ly, mass; u64 snapshots, len */

vg_status vg_sample_save_to(const vg_sample *s, vg_ckpt_writer *w, uint32_t tag)
{
    const vg_sample_config *c = vg_sample_config_get(s);
    size_t len = 0;
    const double *raw = vg_sample_raw(s, &len);
    const uint64_t mx = c->mx, my = c->my, snaps = vg_sample_snapshots(s), n = len;
    unsigned char h[SAMPLE_HEAD];
    memcpy(h, &mx, 8);
    memcpy(h + 8, &my, 8);
    memcpy(h + 16, &c->lx, 8);
    memcpy(h + 24, &c->ly, 8);
    memcpy(h + 32, &c->mass, 8);
    memcpy(h + 40, &snaps, 8);
    memcpy(h + 48, &n, 8);
    const void *parts[2] = {h, raw};
    const size_t sizes[2] = {sizeof h, len * sizeof *raw};
    return vg_ckpt_add_parts(w, tag, 2, parts, sizes);
}

vg_status vg_sample_load_from(vg_sample *s, vg_ckpt_reader *r, uint32_t tag)
{
    const void *data;
    size_t have;
    vg_status rc = vg_ckpt_find(r, tag, &data, &have);
    if (rc != VG_OK) return rc;
    char tn[5];
    vg_ckpt_tag_name(tag, tn);
    const char *name = vg_ckpt_reader_name(r);
    const unsigned char *b = data;
    if (have < SAMPLE_HEAD)
        return VG_FAIL(VG_EFORMAT, "checkpoint '%s': record '%s' has %zu bytes, expected %u", name,
                       tn, have, SAMPLE_HEAD);
    uint64_t mx, my, snaps, len;
    double lx, ly, mass;
    memcpy(&mx, b, 8);
    memcpy(&my, b + 8, 8);
    memcpy(&lx, b + 16, 8);
    memcpy(&ly, b + 24, 8);
    memcpy(&mass, b + 32, 8);
    memcpy(&snaps, b + 40, 8);
    memcpy(&len, b + 48, 8);
    const vg_sample_config *c = vg_sample_config_get(s);
    if (mx != c->mx || my != c->my || lx != c->lx || ly != c->ly || mass != c->mass)
        return VG_FAIL(VG_EFORMAT,
                       "checkpoint '%s': record '%s': sampler grid %llux%llu box %g x %g does "
                       "not match this run's %zux%zu box %g x %g",
                       name, tn, (unsigned long long)mx, (unsigned long long)my, lx, ly, c->mx,
                       c->my, c->lx, c->ly);
    if (len > (have - SAMPLE_HEAD) / 8 || have - SAMPLE_HEAD != len * 8)
        return VG_FAIL(VG_EFORMAT,
                       "checkpoint '%s': record '%s': %zu bytes do not hold %llu sampler sums",
                       name, tn, have, (unsigned long long)len);
    /* Records are 8-byte aligned in a malloc'd buffer, so the sums can be read in place. */
    return vg_sample_restore(s, (const double *)(const void *)(b + SAMPLE_HEAD), (size_t)len,
                             snaps);
}

#define SERIES_ROW 40u /* t, kinetic_energy, wall_power, dissipation (4 x 8), collisions */

vg_status vg_series_save_to(const vg_series *s, vg_ckpt_writer *w, uint32_t tag)
{
    const size_t n = vg_series_length(s);
    unsigned char *b = malloc(n ? n * SERIES_ROW : 1);
    if (!b) return VG_FAIL(VG_ENOMEM, "series checkpoint of %zu rows", n);
    for (size_t i = 0; i < n; ++i) {
        const vg_series_row *row = vg_series_at(s, i);
        unsigned char *p = b + i * SERIES_ROW;
        memcpy(p, &row->t, 8);
        memcpy(p + 8, &row->kinetic_energy, 8);
        memcpy(p + 16, &row->wall_power, 8);
        memcpy(p + 24, &row->dissipation, 8);
        memcpy(p + 32, &row->collisions, 8);
    }
    vg_status st = vg_ckpt_add(w, tag, b, n * SERIES_ROW);
    free(b);
    return st;
}

vg_status vg_series_load_from(vg_series *s, vg_ckpt_reader *r, uint32_t tag)
{
    const void *data;
    size_t have;
    vg_status rc = vg_ckpt_find(r, tag, &data, &have);
    if (rc != VG_OK) return rc;
    if (have % SERIES_ROW != 0) {
        char tn[5];
        vg_ckpt_tag_name(tag, tn);
        return VG_FAIL(VG_EFORMAT, "checkpoint '%s': record '%s' has %zu bytes, not rows of %u",
                       vg_ckpt_reader_name(r), tn, have, SERIES_ROW);
    }
    vg_series_clear(s);
    const unsigned char *b = data;
    for (size_t i = 0; i < have / SERIES_ROW; ++i, b += SERIES_ROW) {
        vg_series_row row;
        memcpy(&row.t, b, 8);
        memcpy(&row.kinetic_energy, b + 8, 8);
        memcpy(&row.wall_power, b + 16, 8);
        memcpy(&row.dissipation, b + 24, 8);
        memcpy(&row.collisions, b + 32, 8);
        if ((rc = vg_series_append(s, &row)) != VG_OK) return rc;
    }
    return VG_OK;
}
