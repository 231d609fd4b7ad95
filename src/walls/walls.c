/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The driving-wall rules of both engines (sawtooth and thermal wall at x = 0). */
#include <math.h>

#include "../rng/rng_inline.h"
#include "vibrogas/walls.h"

vg_wall_config vg_wall_config_default(void)
{
    vg_wall_config w = {VG_WALL_SAWTOOTH, 1.0, 1.0};
    return w;
}

vg_status vg_wall_config_check(const vg_wall_config *w)
{
    if (w->kind != VG_WALL_SAWTOOTH && w->kind != VG_WALL_THERMAL && w->kind != VG_WALL_PERIODIC)
        return VG_FAIL(VG_EINVAL, "unknown wall kind %d", (int)w->kind);
    if (w->kind == VG_WALL_SAWTOOTH && !(w->v_b > 0.0 && isfinite(w->v_b)))
        return VG_FAIL(VG_EINVAL, "wall speed v_b = %g, need v_b > 0", w->v_b);
    if (w->kind == VG_WALL_THERMAL && !(w->t_wall > 0.0 && isfinite(w->t_wall)))
        return VG_FAIL(VG_EINVAL, "wall temperature T_w = %g, need T_w > 0", w->t_wall);
    return VG_OK;
}

void vg_wall_drive(const vg_wall_config *w, double m, double *vx, double *vy, vg_rng *rng,
                   vg_wall_ledger *ledger)
{
    double vx0 = *vx, vy0 = *vy;
    if (w->kind == VG_WALL_THERMAL) {
        /* Flux-weighted half-Maxwellian: density ~ v_x exp(-m v_x^2 / 2 T_w), v_x > 0. */
        double s = sqrt(w->t_wall / m);
        *vx = s * sqrt(-2.0 * log(vg_rng_uniform_pos_i(rng)));
        *vy = s * vg_rng_normal_i(rng);
    } else {
        /* Zero-amplitude sawtooth (docs/theory.md): v_x' = 2 v_b - v_x. */
        *vx = 2.0 * w->v_b - vx0;
    }
    if (ledger) {
        ledger->energy += 0.5 * m * ((*vx) * (*vx) + (*vy) * (*vy) - vx0 * vx0 - vy0 * vy0);
        ledger->momentum += m * (*vx - vx0);
        ledger->hits++;
    }
}

void vg_wall_ledger_add(vg_wall_ledger *acc, const vg_wall_ledger *part)
{
    acc->energy += part->energy;
    acc->momentum += part->momentum;
    acc->hits += part->hits;
}

const char *vg_wall_kind_name(vg_wall_kind kind)
{
    switch (kind) {
    case VG_WALL_SAWTOOTH:
        return "sawtooth";
    case VG_WALL_THERMAL:
        return "thermal";
    case VG_WALL_PERIODIC:
        return "periodic";
    }
    return "unknown";
}
