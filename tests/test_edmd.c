/* SPDX-License-Identifier: GPL-3.0-or-later */
/* MD engine: config checks, conservation laws, hard-disk equation of state, walls, collapse,
 * determinism, independence of the cell side. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "vg_test.h"
#include "vibrogas/edmd.h"
#include "vibrogas/refstate.h"

static vg_edmd *make(const vg_edmd_config *c)
{
    vg_edmd *s = NULL;
    vg_status rc = vg_edmd_new(c, &s);
    vg_test_int(rc, VG_OK, "vg_edmd_new (%s)", rc ? vg_errmsg() : "ok");
    return s;
}

static int run_collisions(vg_edmd *s, uint64_t n)
{
    uint64_t target = vg_edmd_stats_get(s).collisions + n;
    while (vg_edmd_stats_get(s).collisions < target)
        if (vg_edmd_step(s) != VG_OK) {
            vg_test(0, "step failed: %s", vg_errmsg());
            return 0;
        }
    return 1;
}

static void test_config(void)
{
    vg_edmd_config c = vg_edmd_config_default();
    vg_edmd *s = (vg_edmd *)&c; /* must be reset to NULL on failure */
    c.alpha = 1.5;
    vg_test_int(vg_edmd_new(&c, &s), VG_EINVAL, "alpha > 1 rejected");
    vg_test(s == NULL, "*out = NULL on failure");
    c = vg_edmd_config_default();
    c.alpha = NAN;
    vg_test_int(vg_edmd_new(&c, &s), VG_EINVAL, "alpha NaN rejected");
    c = vg_edmd_config_default();
    c.lx = 0.5;
    vg_test_int(vg_edmd_new(&c, &s), VG_EINVAL, "box narrower than a disk rejected");
    c = vg_edmd_config_default();
    c.nu = 0.8;
    vg_test_int(vg_edmd_new(&c, &s), VG_EINVAL, "nu = 0.8 rejected");
    c = vg_edmd_config_default();
    c.cell_size = 0.5;
    vg_test_int(vg_edmd_new(&c, &s), VG_EINVAL, "cells smaller than sigma rejected");
    c = vg_edmd_config_default();
    c.wall.v_b = -1;
    vg_test_int(vg_edmd_new(&c, &s), VG_EINVAL, "negative v_b rejected");
    /* N from nu: N = round(4 nu Lx Ly / pi) = 815 for the paper's Delta = 6.4 box (docs/theory.md).
     */
    c = vg_edmd_config_default();
    c.seed = 3;
    s = make(&c);
    vg_test_int((long long)vg_edmd_n_particles(s), 815,
                "N = 4 nu Lx Ly / pi at nu = 0.01, 100 x 640");
    vg_test(vg_edmd_check_overlaps(s, 0, NULL) == VG_OK, "initial placement has no overlap");
    vg_test(vg_edmd_memory(s) < 200 * vg_edmd_n_particles(s) + 100000,
            "memory %zu B < 200 B/disk + cells", vg_edmd_memory(s));
    vg_edmd_free(s);
    vg_edmd_free(NULL);
}

/*
 * Elastic hard disks in a periodic box. Checks: energy and momentum conserved (1e-10
 * relative over 1e6 collisions, the bound), no overlap at the end and (debug mode)
 * contact distance 1 at every collision; collision frequency per disk against Enskog,
 * omega = 2 sigma n chi sqrt(pi T/m), and the compressibility factor from the collisional
 * virial, Z = p/(n T) with p A = E_kin + (1/2t) sum r_ij . dp_ij, against Henderson's
 * equation of state Z = (1 + nu^2/8)/(1 - nu)^2 (chi = (1 - 7 nu/16)/(1 - nu)^2 is the
 * contact value consistent with it, Z = 1 + 2 nu chi). Henderson's EOS is within 0.2 % of
 * simulation data up to nu ~ 0.5, well inside the 1 % tolerance.
 * Statistics: the run is cut into 10 blocks; the standard error of the mean over blocks is
 * printed and required to be below 0.3 % so that a 1 % pass is meaningful.
 * T = E/(N - 1): zero total momentum leaves 2(N - 1) degrees of freedom.
 */
static void test_eos(double nu, size_t n, uint64_t n_coll, int check_energy)
{
    vg_edmd_config c = vg_edmd_config_default();
    c.wall.kind = VG_WALL_PERIODIC;
    c.alpha = 1.0;
    c.n_particles = n;
    c.lx = c.ly = sqrt(n * VG_PI / (4.0 * nu));
    c.seed = 11;
    c.debug = check_energy;
    vg_edmd *s = make(&c);
    if (!s) return;
    double e0 = vg_edmd_kinetic_energy(s);
    double *vx = malloc(n * sizeof *vx), *vy = malloc(n * sizeof *vy);
    /* equilibrate from the lattice: 20 collisions per disk */
    if (!run_collisions(s, 10 * n)) return;
    enum { NB = 10 };
    double rate[NB], z[NB];
    double T = e0 / (double)(n - 1), nbar = n / (c.lx * c.ly);
    for (int b = 0; b < NB; ++b) {
        vg_edmd_stats s0 = vg_edmd_stats_get(s);
        double t0 = vg_edmd_time(s);
        if (!run_collisions(s, n_coll / NB)) return;
        vg_edmd_stats s1 = vg_edmd_stats_get(s);
        double dt = vg_edmd_time(s) - t0;
        rate[b] = 2.0 * (double)(s1.collisions - s0.collisions) / (double)n / dt;
        z[b] = (e0 + (s1.virial - s0.virial) / (2.0 * dt)) / ((double)n * T);
    }
    double mr = 0, mz = 0, vr = 0, vz = 0;
    for (int b = 0; b < NB; ++b) {
        mr += rate[b] / NB;
        mz += z[b] / NB;
    }
    for (int b = 0; b < NB; ++b) {
        vr += (rate[b] - mr) * (rate[b] - mr) / (NB * (NB - 1.0));
        vz += (z[b] - mz) * (z[b] - mz) / (NB * (NB - 1.0));
    }
    double chi = (1.0 - 7.0 * nu / 16.0) / ((1.0 - nu) * (1.0 - nu));
    double omega = 2.0 * nbar * chi * sqrt(VG_PI * T);
    double zh = (1.0 + nu * nu / 8.0) / ((1.0 - nu) * (1.0 - nu));
    vg_test(sqrt(vr) / mr < 3e-3, "nu = %g: collision-rate standard error %.2g%% < 0.3%%", nu,
            100 * sqrt(vr) / mr);
    vg_test(sqrt(vz) / mz < 3e-3, "nu = %g: Z standard error %.2g%% < 0.3%%", nu,
            100 * sqrt(vz) / mz);
    vg_test_rel(mr, omega, 0.01, "nu = %g: collision frequency vs Enskog 2 n chi sqrt(pi T)", nu);
    vg_test_rel(mz, zh, 0.01, "nu = %g: virial Z vs Henderson (1 + nu^2/8)/(1 - nu)^2", nu);
    if (check_energy) {
        vg_edmd_stats st = vg_edmd_stats_get(s);
        vg_test(st.collisions >= 1000000, "energy test covers %llu >= 1e6 collisions",
                (unsigned long long)st.collisions);
        vg_test_rel(vg_edmd_kinetic_energy(s), e0, 1e-10, "nu = %g: elastic energy conserved", nu);
        vg_edmd_state(s, NULL, NULL, vx, vy);
        double px = 0, py = 0;
        for (size_t i = 0; i < n; ++i) {
            px += vx[i];
            py += vy[i];
        }
        vg_test_abs(px / n, 0, 1e-12, "total momentum x stays zero");
        vg_test_abs(py / n, 0, 1e-12, "total momentum y stays zero");
        double dmin;
        vg_test_int(vg_edmd_check_overlaps(s, 1e-10, &dmin), VG_OK,
                    "no overlaps after 1e6 collisions");
        vg_test(dmin > 1 - 1e-10, "closest pair %.15g sigma", dmin);
    }
    free(vx);
    free(vy);
    vg_edmd_free(s);
}

/*
 * Driven box (sawtooth or thermal wall, inelastic): the energy ledger closes,
 * E(t) - E(0) = (energy from the driving wall) - (dissipated), to round-off; the number of
 * disks stays N and every centre stays in [1/2, L - 1/2]; no overlaps.
 */
static void test_driven(vg_wall_kind kind)
{
    vg_edmd_config c = vg_edmd_config_default();
    c.wall.kind = kind;
    c.ly = 200;
    c.seed = 21;
    c.debug = 1;
    vg_edmd *s = make(&c);
    if (!s) return;
    size_t n = vg_edmd_n_particles(s);
    double e0 = vg_edmd_kinetic_energy(s);
    vg_test(vg_edmd_run_until(s, 3000.0) == VG_OK, "%s: run to t = 3000", vg_wall_kind_name(kind));
    vg_edmd_stats st = vg_edmd_stats_get(s);
    double e1 = vg_edmd_kinetic_energy(s);
    vg_test(st.collisions > 10000 && st.drive.hits > 1000, "%s: %llu collisions, %llu drive hits",
            vg_wall_kind_name(kind), (unsigned long long)st.collisions,
            (unsigned long long)st.drive.hits);
    vg_test_rel(e1 - e0, st.drive.energy - st.dissipated, 1e-9 * (st.drive.energy / fabs(e1 - e0)),
                "%s: E(t) - E(0) = wall input - dissipation", vg_wall_kind_name(kind));
    double *x = malloc(n * sizeof *x), *y = malloc(n * sizeof *y);
    vg_edmd_state(s, x, y, NULL, NULL);
    int inside = 1;
    for (size_t i = 0; i < n; ++i)
        inside &= x[i] >= 0.5 - 1e-9 && x[i] <= c.lx - 0.5 + 1e-9 && y[i] >= 0.5 - 1e-9 &&
                  y[i] <= c.ly - 0.5 + 1e-9;
    vg_test(inside, "%s: all %zu centres inside [1/2, L - 1/2]", vg_wall_kind_name(kind), n);
    vg_test_int((long long)vg_edmd_n_particles(s), (long long)n, "particle number conserved");
    vg_test_int(vg_edmd_check_overlaps(s, 1e-10, NULL), VG_OK, "%s: no overlaps",
                vg_wall_kind_name(kind));
    free(x);
    free(y);
    vg_edmd_free(s);
}

/*
 * Elastic gas in contact with a thermal wall at T_w = 1 relaxes to equilibrium at T_w
 * (detailed balance of the flux-weighted half-Maxwellian). Time-averaged kinetic energy per
 * disk -> T_w (2D: E/N = T) within 2 % (N = 255, fluctuation of the mean ~0.5 %).
 */
static void test_thermal_equilibrium(void)
{
    vg_edmd_config c = vg_edmd_config_default();
    c.wall.kind = VG_WALL_THERMAL;
    c.wall.t_wall = 1.0;
    c.alpha = 1.0;
    c.t_init = 0.3;
    c.ly = 200;
    c.seed = 5;
    vg_edmd *s = make(&c);
    if (!s) return;
    size_t n = vg_edmd_n_particles(s);
    vg_edmd_run_until(s, 3000.0);
    double sum = 0;
    int k = 0;
    for (double t = 3000; t < 30000; t += 20, ++k) {
        vg_edmd_run_until(s, t);
        sum += vg_edmd_kinetic_energy(s) / n;
    }
    vg_test_rel(sum / k, 1.0, 0.02, "elastic gas with a thermal wall: <E>/N -> T_w");
    vg_edmd_free(s);
}

/*
 * Inelastic collapse (docs/md.md): a dense, strongly inelastic homogeneous cooling state
 * (nu = 0.3, alpha = 0.3, N = 500) forms clusters in which collisions pile up in vanishing
 * time within a few collisions per disk. The engine must stop with VG_EPHYS and suggest the
 * TC model. With TC (t_c = 1e-4) the same run goes on and the TC collisions are counted.
 * (Three disks in a line with alpha < 7 - 4 sqrt 3 do not do: in floating point the
 * relative velocities die out after a few dozen collisions.)
 */
static void test_collapse(void)
{
    for (int tc = 0; tc < 2; ++tc) {
        vg_edmd_config c = vg_edmd_config_default();
        c.wall.kind = VG_WALL_PERIODIC;
        c.n_particles = 500;
        c.lx = c.ly = sqrt(500 * VG_PI / (4 * 0.3));
        c.alpha = 0.3;
        c.tc = tc ? 1e-4 : 0;
        c.seed = 1;
        vg_edmd *s = make(&c);
        if (!s) return;
        vg_status rc = VG_OK;
        for (int k = 0; k < 100000 && rc == VG_OK; ++k)
            rc = vg_edmd_step(s);
        if (!tc) {
            vg_test_int(rc, VG_EPHYS, "collapse detected (%s)", rc ? vg_errmsg() : "no error");
            vg_test(strstr(vg_errmsg(), "--tc") != NULL, "message suggests the TC model");
            vg_test_int(vg_edmd_step(s), VG_EPHYS, "simulation stays stopped");
        } else {
            vg_test_int(rc, VG_OK, "TC model: no collapse in 1e5 events");
            vg_test(vg_edmd_stats_get(s).tc_collisions > 0, "TC collisions counted (%llu)",
                    (unsigned long long)vg_edmd_stats_get(s).tc_collisions);
        }
        vg_edmd_free(s);
    }
    /* set_state: an overlapping pair is refused. */
    vg_edmd_config c = vg_edmd_config_default();
    c.wall.kind = VG_WALL_PERIODIC;
    c.n_particles = 2;
    c.lx = c.ly = 20;
    c.seed = 1;
    vg_edmd *s = make(&c);
    double x[2] = {5, 5.5}, y[2] = {5, 5}, v[2] = {0, 0};
    vg_test_int(vg_edmd_set_state(s, x, y, v, v), VG_EPHYS, "overlapping state refused");
    x[1] = 25;
    vg_edmd_free(s);
    s = make(&c);
    vg_test_int(vg_edmd_set_state(s, x, y, v, v), VG_EINVAL, "state outside the box refused");
    vg_edmd_free(s);
}

/*
 * The collision sequence does not depend on the cell side (docs/md.md "Cells": pairs are
 * predicted within 3 x 3 cells, crossings scan the new row, and the argument that this is
 * exact holds for any side >= sigma). The same state run with the automatic side, the
 * smallest (sigma), two in between and a third of the shorter side must make the same
 * collisions, wall contacts and dissipation, and end in the same state up to round-off.
 * The cell side only changes where a disk's lazy position is brought forward (at its
 * crossings), so the states differ by rounding, amplified by the collisions (under one per
 * disk here: differences of about 1e-11 sigma). A crossing scan that missed a partner in one
 * geometry would show as a different collision count and states apart by a sigma. Boxes: a
 * periodic elastic gas at nu = 0.1 (N = 2500) and a sawtooth-driven inelastic one at
 * nu = 0.05.
 */
static void test_cell_independence(vg_wall_kind kind)
{
    vg_edmd_config c = vg_edmd_config_default();
    c.wall.kind = kind;
    c.reorder = 0; /* the state arrays keep one numbering */
    if (kind == VG_WALL_PERIODIC) {
        c.alpha = 1.0;
        c.n_particles = 2500;
        c.lx = c.ly = sqrt(2500 * 3.14159265358979 / (4 * 0.1)); /* nu = 0.1 */
    } else {
        c.alpha = 0.9;
        c.lx = 30.0;
        c.ly = 600.0;
        c.nu = 0.05;
    }
    c.seed = 7;
    /* Short runs: the rounding differences grow about tenfold per unit of time (2e-11 sigma
     * after 4.3, 2e-7 after 9.6 in the sawtooth box), and the runs must end before they
     * reach the tolerance. */
    const double t_end = kind == VG_WALL_PERIODIC ? 3.0 : 4.5;
    const double sides[] = {0.0, 1.0, 1.7, 4.3, fmin(c.lx, c.ly) / 3.0};
    const int ns = (int)(sizeof sides / sizeof sides[0]);
    vg_edmd *ref = make(&c);
    if (!ref) return;
    const size_t n = vg_edmd_n_particles(ref);
    double *s0 = malloc(8 * n * sizeof *s0);
    if (!s0) {
        vg_edmd_free(ref);
        return;
    }
    double *s1 = s0 + 4 * n;
    vg_edmd_state(ref, s0, s0 + n, s0 + 2 * n, s0 + 3 * n);
    vg_test_int(vg_edmd_set_state(ref, s0, s0 + n, s0 + 2 * n, s0 + 3 * n), VG_OK,
                "initial state set");
    vg_test_int(vg_edmd_run_until(ref, t_end), VG_OK, "%s: reference run", vg_wall_kind_name(kind));
    const vg_edmd_stats sr = vg_edmd_stats_get(ref);
    double *sref = malloc(4 * n * sizeof *sref);
    if (!sref) {
        free(s0);
        vg_edmd_free(ref);
        return;
    }
    vg_edmd_state(ref, sref, sref + n, sref + 2 * n, sref + 3 * n);
    vg_test(sr.collisions > n / 3 && sr.crossings > n, "%s: %llu collisions, %llu crossings",
            vg_wall_kind_name(kind), (unsigned long long)sr.collisions,
            (unsigned long long)sr.crossings);
    for (int k = 1; k < ns; ++k) {
        vg_edmd_config ck = c;
        ck.cell_size = sides[k];
        vg_edmd *s = make(&ck);
        if (!s) continue;
        vg_test_int(vg_edmd_set_state(s, s0, s0 + n, s0 + 2 * n, s0 + 3 * n), VG_OK,
                    "same initial state");
        vg_test_int(vg_edmd_run_until(s, t_end), VG_OK, "%s, cells of %.2f sigma: run",
                    vg_wall_kind_name(kind), sides[k]);
        const vg_edmd_stats st = vg_edmd_stats_get(s);
        vg_edmd_state(s, s1, s1 + n, s1 + 2 * n, s1 + 3 * n);
        double dmax = 0.0;
        for (size_t i = 0; i < 4 * n; ++i) {
            double d = fabs(s1[i] - sref[i]);
            if (i < 2 * n) { /* positions: periodic images are the same point */
                const double l = i < n ? c.lx : c.ly;
                d = fmin(d, fabs(d - l));
            }
            dmax = fmax(dmax, d);
        }
        vg_test_int((long long)st.collisions, (long long)sr.collisions,
                    "%s, cells of %.2f sigma (%llu crossings against %llu): same collisions",
                    vg_wall_kind_name(kind), sides[k], (unsigned long long)st.crossings,
                    (unsigned long long)sr.crossings);
        vg_test_int((long long)st.drive.hits, (long long)sr.drive.hits,
                    "%s, cells of %.2f sigma: same wall contacts", vg_wall_kind_name(kind),
                    sides[k]);
        vg_test(dmax < 1e-8, "%s, cells of %.2f sigma: same state within 1e-8 (largest %.2g)",
                vg_wall_kind_name(kind), sides[k], dmax);
        vg_test(fabs(st.dissipated - sr.dissipated) <= 1e-10 * (1.0 + sr.dissipated),
                "%s, cells of %.2f sigma: same dissipation (%.12g)", vg_wall_kind_name(kind),
                sides[k], st.dissipated);
        vg_edmd_free(s);
    }
    free(sref);
    free(s0);
    vg_edmd_free(ref);
}

/* Same seed, same trajectory; run_until in many pieces gives the same state as one call. */
static void test_determinism(void)
{
    vg_edmd_config c = vg_edmd_config_default();
    c.ly = 150;
    c.wall.kind = VG_WALL_THERMAL;
    c.seed = 99;
    c.sync_events = 5000; /* several syncs and rebases within the run */
    vg_edmd *a = make(&c), *b = make(&c);
    if (!a || !b) return;
    vg_edmd_run_until(a, 2000.0);
    for (double t = 7.3; t < 2000.0; t += 7.3)
        vg_edmd_run_until(b, t);
    vg_edmd_run_until(b, 2000.0);
    size_t n = vg_edmd_n_particles(a);
    double *sa = malloc(4 * n * sizeof *sa), *sb = malloc(4 * n * sizeof *sb);
    vg_edmd_state(a, sa, sa + n, sa + 2 * n, sa + 3 * n);
    vg_edmd_state(b, sb, sb + n, sb + 2 * n, sb + 3 * n);
    vg_test(memcmp(sa, sb, 4 * n * sizeof *sa) == 0,
            "bitwise identical after different run_until splits");
    vg_test_int((long long)vg_edmd_stats_get(a).events, (long long)vg_edmd_stats_get(b).events,
                "same number of events");
    free(sa);
    free(sb);
    vg_edmd_free(a);
    vg_edmd_free(b);
}

/* The reference-state start: no overlaps, density and temperature profiles as n_R(x) and
 * T_R(x) within their counting errors. */
static void test_init_refstate(void)
{
    vg_edmd_config c = vg_edmd_config_default();
    c.alpha = 0.9;
    c.lx = 120.0;
    c.ly = 2000.0;
    c.nu = 0.02;
    c.seed = 21;
    c.init = VG_EDMD_INIT_REFSTATE;
    vg_edmd *s = NULL;
    vg_test_int(vg_edmd_new(&c, &s), VG_OK, "reference-state start accepted");
    if (!s) return;
    const size_t n = vg_edmd_n_particles(s);
    double *x = malloc(4 * n * sizeof *x);
    if (!x) return;
    double *y = x + n, *vx = x + 2 * n, *vy = x + 3 * n, md = 0;
    vg_edmd_state(s, x, y, vx, vy);
    vg_test(vg_edmd_check_overlaps(s, 1e-12, &md) == VG_OK && md >= 1.0,
            "no overlaps (closest pair %.4f sigma)", md);
    vg_test_int(vg_edmd_check(s), VG_OK, "invariants hold");
    vg_phys_params pp;
    memset(&pp, 0, sizeof pp);
    pp.alpha = 0.9;
    pp.n_part = (double)n;
    pp.sigma = pp.m = pp.v_b = pp.t_wall = 1.0;
    pp.lx = c.lx;
    pp.ly = c.ly;
    pp.wall = VG_WALL_SAWTOOTH;
    pp.sonine = VG_SONINE_FULL;
    vg_refstate ref;
    vg_refstate_new(&pp, &ref);
    /* 6 bins in x over [1/2, L_x - 1/2]: counts against the fraction of xi in each. */
    double cnt[6] = {0}, e[6] = {0}, worst = 0, worst_t = 0;
    for (size_t i = 0; i < n; ++i) {
        int b = (int)(6.0 * (x[i] - 0.5) / (c.lx - 1.0));
        b = b < 0 ? 0 : b > 5 ? 5 : b;
        cnt[b] += 1;
        e[b] += 0.5 * (vx[i] * vx[i] + vy[i] * vy[i]);
    }
    for (int b = 0; b < 6; ++b) {
        const double x0 = b / 6.0, x1 = (b + 1) / 6.0;
        const double p =
            (vg_ref_xi_of_x(ref.xi_star, x1) - vg_ref_xi_of_x(ref.xi_star, x0)) / ref.xi_star;
        worst = fmax(worst, fabs(cnt[b] - p * n) / sqrt(p * n * (1 - p)));
        /* mean T of the disks in the bin: n T = p_R, so sum T = p_R L_y dx over N p of them */
        const double tr = ref.p * c.ly * (x1 - x0) * c.lx / (p * (double)n);
        /* 2D Maxwellian: a disk's kinetic energy has mean and deviation T */
        worst_t = fmax(worst_t, fabs(e[b] / cnt[b] / tr - 1.0) * sqrt(cnt[b]));
    }
    vg_test(worst < 4.0, "disks per x bin as n_R(x) within 4 sigma (worst %.2f, N = %zu)", worst,
            n);
    vg_test(worst_t < 4.0, "bin temperatures as p_R / n_R within 4 sigma (worst %.2f)", worst_t);
    free(x);
    vg_edmd_free(s);
    c.wall.kind = VG_WALL_PERIODIC;
    vg_test_int(vg_edmd_new(&c, &s), VG_EINVAL, "the reference-state start needs a wall");
    c.wall.kind = VG_WALL_SAWTOOTH;
    c.nu = 0.5;
    c.lx = c.ly = 40.0;
    vg_test_int(vg_edmd_new(&c, &s), VG_EINVAL, "too dense to place at random: refused (%s)",
                vg_errmsg());
}

int main(void)
{
    gsl_set_error_handler_off();
    test_init_refstate();
    test_config();
    test_eos(0.3, 2000, 1000000, 1);
    test_eos(0.1, 2000, 600000, 0);
    test_eos(0.01, 2000, 400000, 0);
    test_driven(VG_WALL_SAWTOOTH);
    test_driven(VG_WALL_THERMAL);
    test_thermal_equilibrium();
    test_collapse();
    test_determinism();
    test_cell_independence(VG_WALL_PERIODIC);
    test_cell_independence(VG_WALL_SAWTOOTH);
    return vg_test_summary("test_edmd");
}
