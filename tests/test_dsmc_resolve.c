/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Resolution that follows the state (docs/dsmc.md): transient sub-cells
 * (vg_dsmc_config.subcells) and sub-steps (dt_follow).
 *  - Sub-cells see the density inside a cell: in a periodic elastic gas whose density
 *    alternates 1.5 / 0.5 n_bar in strips of 2 lambda_bar, cells 4 lambda_bar wide average it
 *    away, so the first step's collisions are those of the mean density (N dt / (2 tau)), and
 *    sub-cells give those of the strips, 1.25 times more (mean of (n / n_bar)^2), both against
 *    the closed form tau = 1 / (n_rel sqrt(pi T / 2)) within 4 per cent.
 *  - Sub-steps: an elastic periodic gas at T = 49 in a box whose dt was sized at T = 1 makes
 *    1.4 collisions per particle and step (dt nu = 0.2 sqrt(49)); the first choice gives
 *    2^j = 4 (ceil(log2(1.4 / 0.5)) = 2), and the collision rate per unit time with sub-steps
 *    is the closed form's within 2 per cent. Where no cell needs them (a driven gas near its
 *    reference state) the run is bit-identical to one without dt_follow. Sub-steps are local:
 *    each cell has its level (the box steps once per step; every cell here is at 4).
 *  - Both on, in a state that uses them (a cold dense blob): 1, 2 and 5 threads and any split
 *    of the calls give the same bytes, and a checkpoint in the middle of a choice window
 *    continues bit for bit.
 *  - The elastic blob with sub-steps in part of the box conserves energy and momentum.
 *  - Crowded cells with a hot minority use the crowded-cell majorant, thread-count independent.
 *  - Sub-steps in the cells at the driving wall (thermal and sawtooth): energy balance, threads.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vg_test.h"
#include "vibrogas/dsmc.h"
#include "vibrogas/io.h"
#include "vibrogas/rng.h"

/* First-step pair collisions of the strip gas, summed over seeds. */
static double strip_collisions(int subcells, double *expect_mean, double *expect_strips)
{
    enum { MX = 16 };
    double n[MX], t[MX];
    for (int b = 0; b < MX; ++b) {
        n[b] = b % 2 ? 0.5 : 1.5;
        t[b] = 1.0;
    }
    double sum = 0.0, em = 0.0, es = 0.0;
    for (uint64_t seed = 1; seed <= 4; ++seed) {
        vg_dsmc_config c = vg_dsmc_config_default();
        c.wall.kind = VG_WALL_PERIODIC;
        c.alpha = 1.0;
        c.lx = 32.0;
        c.ly = 8.0;
        c.cell_frac = 4.0; /* 8 x 2 cells of 4 lambda_bar: two strips each */
        c.n_particles = 64000;
        c.init = VG_DSMC_INIT_FIELDS;
        c.init_n = n;
        c.init_T = t;
        c.init_mx = MX;
        c.init_my = 1;
        c.subcells = subcells;
        c.seed = seed;
        c.n_threads = 1;
        vg_dsmc *s = NULL;
        vg_test_int(vg_dsmc_new(&c, &s), VG_OK, "strip gas (sub-cells %d): %s", subcells,
                    vg_errmsg());
        if (!s) return NAN;
        const vg_dsmc_info in = vg_dsmc_info_get(s);
        if (seed == 1 && subcells)
            vg_test_abs(vg_dsmc_partner_side(s, 1.0), 0.5, 1e-12,
                        "sub-cells of 0.5 lambda_bar at the mean density (k = 8)");
        vg_dsmc_step(s);
        sum += (double)vg_dsmc_collisions(s);
        /* N dt / (2 tau(T = 1, n)) pairs, for the mean density and for the strips */
        em += (double)in.n_particles * in.dt / (2.0 * vg_dsmc_tau(1.0, 1.0));
        /* (the dense strips hold 3/4 of the particles) */
        es += 0.75 * (double)in.n_particles * in.dt / (2.0 * vg_dsmc_tau(1.0, 1.5)) +
              0.25 * (double)in.n_particles * in.dt / (2.0 * vg_dsmc_tau(1.0, 0.5));
        vg_dsmc_free(s);
    }
    *expect_mean = em;
    *expect_strips = es;
    return sum;
}

static void test_subcell_rate(void)
{
    double em, es;
    double whole = strip_collisions(0, &em, &es);
    vg_test_abs(whole / em, 1.0, 0.04, "whole cells: the collisions of the mean density (%.0f)",
                whole);
    double sub = strip_collisions(1, &em, &es);
    vg_test_abs(es / em, 1.25, 1e-12, "strips: closed form 1.25 x the mean density's");
    vg_test_abs(sub / es, 1.0, 0.04, "sub-cells: the collisions of the strips (%.0f)", sub);
}

static void test_substeps(void)
{
    vg_dsmc_config c = vg_dsmc_config_default();
    c.wall.kind = VG_WALL_PERIODIC;
    c.alpha = 1.0;
    c.lx = c.ly = 12.0;
    c.ppc = 20.0;
    c.dt_follow = 1;
    c.seed = 77;
    c.n_threads = 2;
    enum { MX = 1 };
    double n[MX] = {1.0}, t[MX] = {49.0};
    c.init = VG_DSMC_INIT_FIELDS;
    c.init_n = n;
    c.init_T = t;
    c.init_mx = c.init_my = 1;
    vg_dsmc *s = NULL;
    vg_test_int(vg_dsmc_new(&c, &s), VG_OK, "hot gas: %s", vg_errmsg());
    if (!s) return;
    const vg_dsmc_info in = vg_dsmc_info_get(s);
    vg_test_abs(in.dt / vg_dsmc_tau(49.0, 1.0), 1.4, 1e-9, "1.4 collisions per step at T = 49");
    vg_dsmc_advance(s, 16);
    vg_test_int((long long)vg_dsmc_substeps_now(s), 1, "plain steps before the first choice");
    vg_dsmc_advance(s, 1);
    vg_test_int((long long)vg_dsmc_substeps_now(s), 4, "then 4 sub-steps per step");
    uint64_t c0 = vg_dsmc_collisions(s);
    double t0 = vg_dsmc_time(s);
    vg_dsmc_advance(s, 31);
    vg_test_int((long long)vg_dsmc_steps(s), 48, "48 steps");
    /* the cells sub-step, the box steps once per step (local sub-steps) */
    vg_test_int((long long)vg_dsmc_stats_get(s).substeps, 48, "48 box steps");
    vg_test_int((long long)vg_dsmc_substeps_in(s, 0.0, 0.0, 12.0, 12.0), 4,
                "every cell at 4 sub-steps");
    vg_test_abs(vg_dsmc_time(s), 48.0 * in.dt, 1e-12, "time = steps x dt");
    double rate = (double)(vg_dsmc_collisions(s) - c0) / (vg_dsmc_time(s) - t0);
    double expect = (double)in.n_particles / (2.0 * vg_dsmc_tau(49.0, 1.0));
    vg_test_abs(rate / expect, 1.0, 0.02, "collision rate with sub-steps (%.4g per unit time)",
                rate);
    vg_test_int((long long)vg_dsmc_substeps_max(s), 4, "no further level");
    vg_dsmc_free(s);

    /* A driven gas near its reference state needs no sub-steps: the same bytes as without. */
    vg_dsmc *a = NULL, *b = NULL;
    vg_dsmc_config d = vg_dsmc_config_default();
    d.alpha = 0.9;
    d.lx = 6.0;
    d.ly = 6.0;
    d.ppc = 10.0;
    d.init = VG_DSMC_INIT_REFSTATE;
    d.seed = 5;
    vg_dsmc_new(&d, &a);
    d.dt_follow = 1;
    vg_dsmc_new(&d, &b);
    if (a && b) {
        vg_dsmc_advance(a, 200);
        vg_dsmc_advance(b, 200);
        vg_test_int((long long)vg_dsmc_substeps_max(b), 1, "driven near the reference: plain");
        const double *pa[4], *pb[4];
        vg_dsmc_particles(a, &pa[0], &pa[1], &pa[2], &pa[3]);
        vg_dsmc_particles(b, &pb[0], &pb[1], &pb[2], &pb[3]);
        int same = vg_dsmc_collisions(a) == vg_dsmc_collisions(b);
        for (int q = 0; q < 4; ++q)
            same &= memcmp(pa[q], pb[q], vg_dsmc_n_particles(a) * sizeof(double)) == 0;
        vg_test(same, "dt_follow without a dense cell: bit-identical to plain steps");
    }
    vg_dsmc_free(a);
    vg_dsmc_free(b);
}

/* A cool blob (2 x 2 of 8 x 8 bins, weight 30 against 1: 2/3 of the particles at 10.7 n_bar,
 * T = 1/4) in a periodic inelastic gas whose dt was sized at n_bar, T = 1: 10.7 x 0.5 x 0.2 =
 * 1.07 collisions per particle and step there at the start, so sub-cells and sub-steps. */
static vg_dsmc_config blob(double *n, double *t, int threads)
{
    for (int b = 0; b < 64; ++b) {
        int ix = b % 8, iy = b / 8;
        int in = ix >= 5 && ix < 7 && iy >= 3 && iy < 5;
        n[b] = in ? 30.0 : 1.0;
        t[b] = in ? 0.25 : 1.0;
    }
    vg_dsmc_config c = vg_dsmc_config_default();
    c.wall.kind = VG_WALL_PERIODIC;
    c.alpha = 0.8;
    c.lx = 6.0;
    c.ly = 6.0;
    c.ppc = 6.0;
    c.subcells = 1;
    c.dt_follow = 1;
    c.init = VG_DSMC_INIT_FIELDS;
    c.init_n = n;
    c.init_T = t;
    c.init_mx = c.init_my = 8;
    c.seed = 99;
    c.n_threads = threads;
    return c;
}

static int same_state(const vg_dsmc *a, const vg_dsmc *b)
{
    size_t n = vg_dsmc_n_particles(a);
    if (vg_dsmc_collisions(a) != vg_dsmc_collisions(b) ||
        vg_dsmc_candidates(a) != vg_dsmc_candidates(b) || vg_dsmc_steps(a) != vg_dsmc_steps(b) ||
        vg_dsmc_stats_get(a).substeps != vg_dsmc_stats_get(b).substeps)
        return 0;
    double da = vg_dsmc_dissipated(a), db = vg_dsmc_dissipated(b);
    if (memcmp(&da, &db, sizeof da)) return 0;
    const double *pa[4], *pb[4];
    vg_dsmc_particles(a, &pa[0], &pa[1], &pa[2], &pa[3]);
    vg_dsmc_particles(b, &pb[0], &pb[1], &pb[2], &pb[3]);
    for (int q = 0; q < 4; ++q)
        if (memcmp(pa[q], pb[q], n * sizeof(double))) return 0;
    return 1;
}

static void test_exact(const char *dir)
{
    double n[64], t[64];
    enum { K = 4 };
    const int thr[K] = {1, 2, 5, 2};
    vg_dsmc *s[K] = {NULL, NULL, NULL, NULL};
    for (int k = 0; k < K; ++k) {
        vg_dsmc_config c = blob(n, t, thr[k]);
        vg_test_int(vg_dsmc_new(&c, &s[k]), VG_OK, "blob, %d threads: %s", thr[k], vg_errmsg());
        if (!s[k]) goto done;
    }
    vg_test(vg_dsmc_partner_side(s[0], 30.0) < vg_dsmc_partner_side(s[0], 1.0),
            "the blob's cells collide in sub-cells");
    static const uint64_t calls[] = {1, 23, 2, 16, 17, 21};
    for (int k = 0; k < 3; ++k)
        vg_dsmc_advance(s[k], 80);
    for (size_t q = 0; q < sizeof calls / sizeof calls[0]; ++q)
        vg_dsmc_advance(s[3], calls[q]);
    vg_test(vg_dsmc_substeps_max(s[0]) >= 2, "the blob needs sub-steps (up to %llu)",
            (unsigned long long)vg_dsmc_substeps_max(s[0]));
    for (int k = 1; k < K; ++k)
        vg_test(same_state(s[0], s[k]), "blob: run %d (%d threads) == run 0, bit for bit", k,
                thr[k]);
    vg_test_int(vg_dsmc_check(s[0]), VG_OK, "invariants");

    /* a checkpoint at step 88, in the middle of a choice window */
    char path[4096];
    vg_io_join(path, sizeof path, dir, "resolve.vgck");
    vg_dsmc_advance(s[1], 8);
    vg_test_int(vg_dsmc_save(s[1], path), VG_OK, "saved at step 88");
    vg_dsmc *r = NULL;
    vg_test_int(vg_dsmc_load(path, &r), VG_OK, "loaded: %s", vg_errmsg());
    if (r) {
        vg_dsmc_advance(s[1], 40);
        vg_dsmc_advance(r, 40);
        vg_test(same_state(s[1], r), "88 + save/load + 40 == 128 steps, bit for bit");
        vg_test_int((long long)vg_dsmc_substeps_now(r), (long long)vg_dsmc_substeps_now(s[1]),
                    "same sub-step level after the restart");
        vg_test(vg_dsmc_config_get(r)->subcells && vg_dsmc_config_get(r)->dt_follow,
                "the options travel with the checkpoint");
    }
    vg_dsmc_free(r);
done:
    for (int k = 0; k < K; ++k)
        vg_dsmc_free(s[k]);
}

/* Kinetic energy and momentum of all particles. */
static void totals(const vg_dsmc *s, double *e, double *px, double *py)
{
    const double *x, *y, *vx, *vy;
    vg_dsmc_particles(s, &x, &y, &vx, &vy);
    *e = *px = *py = 0.0;
    for (size_t i = 0; i < vg_dsmc_n_particles(s); ++i) {
        *e += 0.5 * (vx[i] * vx[i] + vy[i] * vy[i]);
        *px += vx[i];
        *py += vy[i];
    }
}

/* The blob with elastic collisions and no sub-cells: the cells that sub-step, and the particles
 * that cross between them and the others, conserve energy and momentum to rounding. */
static void test_conservation(void)
{
    double n[64], t[64];
    vg_dsmc_config c = blob(n, t, 2);
    c.alpha = 1.0;
    c.subcells = 0;
    vg_dsmc *s = NULL;
    vg_test_int(vg_dsmc_new(&c, &s), VG_OK, "elastic blob: %s", vg_errmsg());
    if (!s) return;
    double e0, px0, py0, e1, px1, py1;
    totals(s, &e0, &px0, &py0);
    vg_dsmc_advance(s, 96);
    totals(s, &e1, &px1, &py1);
    vg_test(vg_dsmc_substeps_max(s) >= 2, "the elastic blob sub-steps (up to %llu)",
            (unsigned long long)vg_dsmc_substeps_max(s));
    vg_test_rel(e1, e0, 1e-12, "energy conserved with local sub-steps");
    const double p = sqrt(2.0 * e0 * (double)vg_dsmc_n_particles(s));
    vg_test_abs(px1 - px0, 0.0, 1e-12 * p, "x momentum conserved");
    vg_test_abs(py1 - py0, 0.0, 1e-12 * p, "y momentum conserved");
    vg_test_int(vg_dsmc_check(s), VG_OK, "invariants after 96 steps");
    vg_dsmc_free(s);
}

/* Crowded cells with a hot minority (64 cells of 600, every 50th particle at T = 1, the rest at
 * T = 0.01; elastic): the crowded-cell majorant is in use (fewer than 3
 * candidates per collision, where NTC's range bound would draw about 25), 1 and 2 threads give
 * the same bytes, and energy is conserved. Its rate against the kernel: test_dsmc_physics. */
static void test_crowded(void)
{
    vg_dsmc *s[2] = {NULL, NULL};
    for (int k = 0; k < 2; ++k) {
        vg_dsmc_config c = vg_dsmc_config_default();
        c.wall.kind = VG_WALL_PERIODIC;
        c.alpha = 1.0;
        c.lx = c.ly = 8.0;
        c.cell_frac = 1.0;
        c.n_particles = 38400;
        c.seed = 4242;
        c.n_threads = k + 1;
        vg_test_int(vg_dsmc_new(&c, &s[k]), VG_OK, "crowded box: %s", vg_errmsg());
        if (!s[k]) goto done;
        static double vx[38400], vy[38400];
        vg_rng r;
        vg_rng_init(&r, 99, 0);
        for (size_t i = 0; i < 38400; ++i) {
            const double sd = i % 50 == 0 ? 1.0 : 0.1;
            vx[i] = sd * vg_rng_normal(&r);
            vy[i] = sd * vg_rng_normal(&r);
        }
        vg_dsmc_set_velocities(s[k], vx, vy);
    }
    const double e0 = vg_dsmc_kinetic_energy(s[0]);
    vg_dsmc_advance(s[0], 40);
    vg_dsmc_advance(s[1], 40);
    const double cpc = (double)vg_dsmc_candidates(s[0]) / (double)vg_dsmc_collisions(s[0]);
    vg_test(cpc < 3.0, "crowded cells: %.2f candidates per collision (two classes gave 4.2)", cpc);
#ifdef _OPENMP
    vg_test_int(vg_dsmc_info_get(s[1]).n_threads, 2, "crowded cells: two threads (4 blocks)");
#endif
    vg_test(same_state(s[0], s[1]), "crowded cells: 1 and 2 threads, bit for bit");
    vg_test_rel(vg_dsmc_kinetic_energy(s[0]), e0, 1e-12, "crowded cells: energy conserved");
    vg_test_int(vg_dsmc_check(s[0]), VG_OK, "crowded cells: invariants");
done:
    vg_dsmc_free(s[0]);
    vg_dsmc_free(s[1]);
}

/* A walled box (6 x 6 lambda_bar, alpha = 0.8) with a dense cool layer against the driving wall
 * (60 n_bar at T = 1/2 in the first quarter): the cells at the wall sub-step, and their
 * particles meet the wall inside the fine pass. For the thermal and the sawtooth wall, over 200
 * steps: E(t) - E(0) = wall input - dissipation to rounding, 1 and 2 threads give the same
 * bytes, and the invariants hold. */
static void test_wall_substeps(void)
{
    double n[64], t[64];
    for (int b = 0; b < 64; ++b) {
        n[b] = b % 8 < 2 ? 60.0 : 1.0;
        t[b] = b % 8 < 2 ? 0.5 : 1.0;
    }
    const vg_wall_kind kinds[2] = {VG_WALL_THERMAL, VG_WALL_SAWTOOTH};
    for (int q = 0; q < 2; ++q) {
        vg_dsmc *s[2] = {NULL, NULL};
        for (int k = 0; k < 2; ++k) {
            vg_dsmc_config c = vg_dsmc_config_default();
            c.alpha = 0.8;
            c.lx = c.ly = 6.0;
            c.ppc = 10.0;
            c.dt_follow = 1;
            c.wall.kind = kinds[q];
            c.init = VG_DSMC_INIT_FIELDS;
            c.init_n = n;
            c.init_T = t;
            c.init_mx = c.init_my = 8;
            c.seed = 7;
            c.n_threads = k + 1;
            vg_test_int(vg_dsmc_new(&c, &s[k]), VG_OK, "wall layer: %s", vg_errmsg());
        }
        if (s[0] && s[1]) {
            const double e0 = vg_dsmc_kinetic_energy(s[0]);
            vg_dsmc_advance(s[0], 200);
            vg_dsmc_advance(s[1], 200);
            const vg_wall_ledger w = vg_dsmc_wall_ledger(s[0]);
            const double res =
                vg_dsmc_kinetic_energy(s[0]) - e0 - w.energy + vg_dsmc_dissipated(s[0]);
            vg_test(vg_dsmc_substeps_max(s[0]) >= 2, "%s wall: the layer sub-steps (up to %llu)",
                    q ? "sawtooth" : "thermal", (unsigned long long)vg_dsmc_substeps_max(s[0]));
            vg_test_abs(res, 0.0, 1e-10 * e0, "%s wall: energy balance with sub-steps at the wall",
                        q ? "sawtooth" : "thermal");
            vg_test(same_state(s[0], s[1]), "%s wall: 1 and 2 threads, bit for bit",
                    q ? "sawtooth" : "thermal");
            vg_test_int(vg_dsmc_check(s[0]), VG_OK, "%s wall: invariants",
                        q ? "sawtooth" : "thermal");
        }
        vg_dsmc_free(s[0]);
        vg_dsmc_free(s[1]);
    }
}

int main(int argc, char **argv)
{
    const char *dir = argc > 1 ? argv[1] : ".";
    test_subcell_rate();
    test_substeps();
    test_exact(dir);
    test_conservation();
    test_crowded();
    test_wall_substeps();
    return vg_test_summary("test_dsmc_resolve");
}
