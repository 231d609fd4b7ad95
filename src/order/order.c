/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Transversal order parameter rho_x(y), rho_bar(y), f_q, noise floor and block statistics. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "vibrogas/order.h"

vg_status vg_order_rho_x(const double *n, size_t mx, size_t my, double *rho)
{
    if (!n || !rho || mx == 0 || my == 0)
        return VG_FAIL(VG_EINVAL, "rho_x: empty grid or NULL array");
    for (size_t ix = 0; ix < mx; ++ix) {
        double sum = 0.0;
        for (size_t iy = 0; iy < my; ++iy)
            sum += n[iy * mx + ix];
        double mean = sum / (double)my;
        for (size_t iy = 0; iy < my; ++iy)
            rho[iy * mx + ix] = mean > 0.0 ? n[iy * mx + ix] / mean - 1.0 : NAN;
    }
    return VG_OK;
}

vg_status vg_order_rho_bar(const double *n, size_t mx, size_t my, double lo, double hi,
                           double *rho_bar, size_t *n_cols)
{
    if (!n || !rho_bar || mx == 0 || my == 0)
        return VG_FAIL(VG_EINVAL, "rho_bar: empty grid or NULL array");
    if (!(lo >= 0.0 && lo < hi && hi <= 1.0))
        return VG_FAIL(VG_EINVAL, "rho_bar: strip [%g, %g] must satisfy 0 <= lo < hi <= 1", lo, hi);
    for (size_t iy = 0; iy < my; ++iy)
        rho_bar[iy] = 0.0;
    size_t used = 0;
    for (size_t ix = 0; ix < mx; ++ix) {
        double c = ((double)ix + 0.5) / (double)mx;
        if (c < lo || c > hi) continue;
        double sum = 0.0;
        for (size_t iy = 0; iy < my; ++iy)
            sum += n[iy * mx + ix];
        if (!(sum > 0.0)) continue;
        double mean = sum / (double)my;
        for (size_t iy = 0; iy < my; ++iy)
            rho_bar[iy] += n[iy * mx + ix] / mean - 1.0;
        ++used;
    }
    if (n_cols) *n_cols = used;
    if (used == 0)
        return VG_FAIL(VG_EINVAL, "rho_bar: no non-empty column centred in [%g, %g] of %zu", lo, hi,
                       mx);
    for (size_t iy = 0; iy < my; ++iy)
        rho_bar[iy] /= (double)used;
    return VG_OK;
}

double vg_order_fq(const double *rho_bar, size_t my, size_t q)
{
    if (!rho_bar || my == 0 || q >= my) return NAN;
    double s = 0.0;
    for (size_t j = 0; j < my; ++j)
        s += rho_bar[j] * cos(VG_PI * (double)q * ((double)j + 0.5) / (double)my);
    return 2.0 * s / (double)my;
}

double vg_order_noise_harmonics(const double *rho_bar, size_t my, size_t q_lo)
{
    if (!rho_bar || q_lo < 1 || q_lo + 3 > my) return NAN;
    double s2 = 0.0;
    for (size_t q = q_lo; q < my; ++q) {
        double f = vg_order_fq(rho_bar, my, q);
        s2 += f * f;
    }
    return sqrt(2.0 / VG_PI) * sqrt(s2 / (double)(my - q_lo));
}

double vg_order_noise_poisson(double n_counts)
{
    if (!(n_counts > 0.0)) return NAN;
    return VG_ORDER_POISSON_COEF / sqrt(n_counts);
}

struct vg_order {
    vg_order_config cfg;
    size_t n_blocks, cap_blocks;
    double *counts; /* n_blocks * mx * my */
    double *t, *f1, *monitor;
    double *work; /* my values */
};

vg_order_config vg_order_config_default(size_t mx, size_t my)
{
    vg_order_config c = {.mx = mx, .my = my, .strip_lo = 0.75, .strip_hi = 1.0, .q_noise_lo = 4};
    return c;
}

vg_status vg_order_new(const vg_order_config *cfg, vg_order **out)
{
    if (!out) return VG_FAIL(VG_EINVAL, "order: NULL output");
    *out = NULL;
    if (!cfg || cfg->mx == 0 || cfg->my < 2)
        return VG_FAIL(VG_EINVAL, "order: grid must have mx >= 1 and my >= 2");
    if (!(cfg->strip_lo >= 0.0 && cfg->strip_lo < cfg->strip_hi && cfg->strip_hi <= 1.0))
        return VG_FAIL(VG_EINVAL, "order: strip [%g, %g] must satisfy 0 <= lo < hi <= 1",
                       cfg->strip_lo, cfg->strip_hi);
    if (cfg->q_noise_lo < 2)
        return VG_FAIL(VG_EINVAL, "order: q_noise_lo = %zu, need >= 2", cfg->q_noise_lo);
    size_t ok = 0;
    for (size_t ix = 0; ix < cfg->mx; ++ix) {
        double c = ((double)ix + 0.5) / (double)cfg->mx;
        ok += (c >= cfg->strip_lo && c <= cfg->strip_hi);
    }
    if (!ok)
        return VG_FAIL(VG_EINVAL,
                       "order: no bin column centred in the strip [%g, %g] with mx = %zu",
                       cfg->strip_lo, cfg->strip_hi, cfg->mx);
    vg_order *o = calloc(1, sizeof *o);
    if (!o) return VG_FAIL(VG_ENOMEM, "order: allocation");
    o->cfg = *cfg;
    o->work = malloc(cfg->my * sizeof *o->work);
    if (!o->work) {
        free(o);
        return VG_FAIL(VG_ENOMEM, "order: allocation");
    }
    *out = o;
    return VG_OK;
}

void vg_order_free(vg_order *o)
{
    if (!o) return;
    free(o->counts);
    free(o->t);
    free(o->f1);
    free(o->monitor);
    free(o->work);
    free(o);
}

static vg_status grow(vg_order *o)
{
    size_t cap = o->cap_blocks ? 2 * o->cap_blocks : 16;
    size_t g = o->cfg.mx * o->cfg.my;
    double *c = realloc(o->counts, cap * g * sizeof *c);
    if (!c) return VG_FAIL(VG_ENOMEM, "order: %zu blocks", cap);
    o->counts = c;
    double *t = realloc(o->t, cap * sizeof *t);
    if (!t) return VG_FAIL(VG_ENOMEM, "order: %zu blocks", cap);
    o->t = t;
    double *f = realloc(o->f1, cap * sizeof *f);
    if (!f) return VG_FAIL(VG_ENOMEM, "order: %zu blocks", cap);
    o->f1 = f;
    double *m = realloc(o->monitor, cap * sizeof *m);
    if (!m) return VG_FAIL(VG_ENOMEM, "order: %zu blocks", cap);
    o->monitor = m;
    o->cap_blocks = cap;
    return VG_OK;
}

vg_status vg_order_add_block(vg_order *o, double t, const double *counts, double monitor)
{
    if (!o || !counts) return VG_FAIL(VG_EINVAL, "order: NULL argument");
    vg_status st = vg_order_rho_bar(counts, o->cfg.mx, o->cfg.my, o->cfg.strip_lo, o->cfg.strip_hi,
                                    o->work, NULL);
    if (st != VG_OK) return st;
    if (o->n_blocks == o->cap_blocks && (st = grow(o)) != VG_OK) return st;
    size_t g = o->cfg.mx * o->cfg.my;
    memcpy(o->counts + o->n_blocks * g, counts, g * sizeof *counts);
    o->t[o->n_blocks] = t;
    o->f1[o->n_blocks] = vg_order_fq(o->work, o->cfg.my, 1);
    o->monitor[o->n_blocks] = monitor;
    o->n_blocks++;
    return VG_OK;
}

size_t vg_order_n_blocks(const vg_order *o)
{
    return o ? o->n_blocks : 0;
}

double vg_order_block_t(const vg_order *o, size_t i)
{
    return (o && i < o->n_blocks) ? o->t[i] : NAN;
}

double vg_order_block_f1(const vg_order *o, size_t i)
{
    return (o && i < o->n_blocks) ? o->f1[i] : NAN;
}

double vg_order_block_noise(vg_order *o, size_t i)
{
    if (!o || i >= o->n_blocks) return NAN;
    const vg_order_config *c = &o->cfg;
    const double *cnt = o->counts + i * c->mx * c->my;
    if (vg_order_rho_bar(cnt, c->mx, c->my, c->strip_lo, c->strip_hi, o->work, NULL) != VG_OK)
        return NAN;
    return vg_order_noise_harmonics(o->work, c->my,
                                    c->q_noise_lo > c->my / 2 ? c->q_noise_lo : c->my / 2);
}

double vg_order_block_monitor(const vg_order *o, size_t i)
{
    return (o && i < o->n_blocks) ? o->monitor[i] : NAN;
}

vg_status vg_order_counts(const vg_order *o, size_t first, double *counts)
{
    if (!o || !counts) return VG_FAIL(VG_EINVAL, "order: NULL argument");
    if (first >= o->n_blocks)
        return VG_FAIL(VG_ESTATE, "order: no block from index %zu (%zu blocks)", first,
                       o->n_blocks);
    size_t g = o->cfg.mx * o->cfg.my;
    for (size_t b = 0; b < g; ++b)
        counts[b] = 0.0;
    for (size_t k = first; k < o->n_blocks; ++k)
        for (size_t b = 0; b < g; ++b)
            counts[b] += o->counts[k * g + b];
    return VG_OK;
}

vg_status vg_order_result_get(const vg_order *o, size_t first, vg_order_result *r)
{
    if (!r) return VG_FAIL(VG_EINVAL, "order: NULL result");
    size_t g = o ? o->cfg.mx * o->cfg.my : 0;
    double *sum = o ? malloc(g * sizeof *sum) : NULL;
    if (o && !sum) return VG_FAIL(VG_ENOMEM, "order: allocation");
    vg_status st = vg_order_counts(o, first, sum);
    if (st != VG_OK) {
        free(sum);
        return st;
    }
    const vg_order_config *c = &o->cfg;
    st = vg_order_rho_bar(sum, c->mx, c->my, c->strip_lo, c->strip_hi, o->work, NULL);
    if (st != VG_OK) {
        free(sum);
        return st;
    }
    double strip = 0.0;
    for (size_t ix = 0; ix < c->mx; ++ix) {
        double xc = ((double)ix + 0.5) / (double)c->mx;
        if (xc < c->strip_lo || xc > c->strip_hi) continue;
        for (size_t iy = 0; iy < c->my; ++iy)
            strip += sum[iy * c->mx + ix];
    }
    free(sum);
    r->f1 = vg_order_fq(o->work, c->my, 1);
    r->f2 = c->my > 2 ? vg_order_fq(o->work, c->my, 2) : NAN;
    r->f3 = c->my > 3 ? vg_order_fq(o->work, c->my, 3) : NAN;
    r->f1_abs = fabs(r->f1);
    r->noise_harm = vg_order_noise_harmonics(o->work, c->my,
                                             c->q_noise_lo > c->my / 2 ? c->q_noise_lo : c->my / 2);
    r->noise_poisson = vg_order_noise_poisson(strip);
    r->strip_counts = strip;
    size_t nb = o->n_blocks - first;
    r->n_blocks = nb;
    double mabs = 0.0;
    for (size_t k = first; k < o->n_blocks; ++k)
        mabs += fabs(o->f1[k]);
    r->f1_block_abs = mabs / (double)nb;
    /* Batch means: at most VG_ORDER_BATCHES batches of consecutive blocks, so that slow
       correlations between neighbouring blocks do not shrink the error bar. */
    size_t nbat = nb < VG_ORDER_BATCHES ? nb : VG_ORDER_BATCHES;
    if (nbat >= 2) {
        double bm[VG_ORDER_BATCHES], mean = 0.0;
        for (size_t k = 0; k < nbat; ++k) {
            size_t a = first + k * nb / nbat, b = first + (k + 1) * nb / nbat;
            double s = 0.0;
            for (size_t i = a; i < b; ++i)
                s += o->f1[i];
            bm[k] = s / (double)(b - a);
            mean += bm[k];
        }
        mean /= (double)nbat;
        double ss = 0.0;
        for (size_t k = 0; k < nbat; ++k)
            ss += (bm[k] - mean) * (bm[k] - mean);
        r->f1_err = sqrt(ss / (double)(nbat - 1) / (double)nbat);
    } else {
        r->f1_err = NAN;
    }
    r->noise_block = sqrt(2.0 / VG_PI) * r->f1_err;
    r->noise_floor = isfinite(r->noise_block) ? fmax(r->noise_harm, r->noise_block) : r->noise_harm;
    r->snr = r->noise_floor > 0.0 ? r->f1_abs / r->noise_floor : NAN;
    return VG_OK;
}
