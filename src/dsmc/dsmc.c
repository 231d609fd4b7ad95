/* SPDX-License-Identifier: GPL-3.0-or-later */
/* DSMC engine set-up: config validation, resolved parameters, initial state, queries, checks. */
#include <ctype.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "../rng/rng_inline.h"
#include "dsmc_impl.h"
#include "vibrogas/refstate.h"
#include "vibrogas/transport.h"

vg_dsmc_config vg_dsmc_config_default(void)
{
    vg_dsmc_config c;
    memset(&c, 0, sizeof c);
    c.alpha = 0.95;
    c.lx = 10.0;
    c.ly = 5.0;
    c.wall = vg_wall_config_default();
    c.n_particles = 0;
    c.ppc = 20.0;
    c.cell_frac = 1.0 / 3.0;
    c.dt_frac = 0.2;
    c.dt_follow = 1;
    c.t_init = 0.0;
    c.init = VG_DSMC_INIT_UNIFORM;
    c.seed = 0;
    c.n_threads = 0;
    return c;
}

double vg_dsmc_partner_side(const vg_dsmc *s, double n_rel)
{
    const double side = fmax(s->info.cell_dx, s->info.cell_dy);
    if (!(n_rel > 0.0)) return side;
    return side / (double)vg_dsmc_subcells_(s, n_rel * (double)s->n / (double)s->nc);
}

double vg_dsmc_chi(double nu)
{
    return vg_transport_chi(nu, NULL);
}

double vg_dsmc_tau(double t, double n_rel)
{
    /* nu_coll = 2 sigma n sqrt(pi T/m) with n sigma = n_rel / (2 sqrt 2) when lambda_bar = 1. */
    return 1.0 / (n_rel * sqrt(VG_PI * t / 2.0));
}

static int finite_pos(double v)
{
    return v > 0.0 && isfinite(v);
}

/* Expected smallest mean free path, the temperature there and the wall-side temperature,
 * from the NS reference state (docs/theory.md, docs/dsmc.md), with X = xi_x*:
 * lambda(L_x)/lambda_bar = 4 X / (2 X + sinh 2X), T(L_x) = T_0R / cosh^2 X, p_R / n_bar = T_0R (2X
 * + sinh 2X) / (4 X cosh^2 X), T_0R = (e / tanh X)^2 (sawtooth, Eq. 2.20) or T_w (thermal). */
static vg_status resolve_reference(const vg_dsmc_config *c, vg_dsmc_info *info, double *p_over_n)
{
    if (c->wall.kind == VG_WALL_PERIODIC) {
        double t0 = c->t_init > 0 ? c->t_init : 1.0;
        info->xi_star = 0.0;
        info->lambda_min = 1.0;
        info->t_min = t0;
        *p_over_n = t0;
        return VG_OK;
    }
    double sqrt_a = 0.0, t0;
    if (c->alpha < 1.0) {
        vg_transport tr;
        vg_status rc = vg_transport_eval(c->alpha, VG_SONINE_FULL, &tr);
        if (rc != VG_OK) return rc;
        sqrt_a = sqrt(tr.a);
        double xi = sqrt_a * c->lx;
        if (c->wall.kind == VG_WALL_SAWTOOTH) {
            double e = tr.e * c->wall.v_b; /* Eq. (2.20): e scales with v_b (m = 1) */
            t0 = xi > 0 ? pow(e / tanh(xi), 2) : c->wall.v_b * c->wall.v_b;
        } else {
            t0 = c->wall.t_wall;
        }
    } else {
        /* Elastic gas: no cooling, uniform state (a sawtooth wall then heats without bound). */
        t0 = c->wall.kind == VG_WALL_SAWTOOTH ? c->wall.v_b * c->wall.v_b : c->wall.t_wall;
    }
    double xi = sqrt_a * c->lx;
    double ch2 = cosh(xi) * cosh(xi);
    double shape = xi > 1e-8 ? (2.0 * xi + sinh(2.0 * xi)) / (4.0 * xi) : 1.0;
    info->xi_star = xi;
    info->lambda_min = 1.0 / shape;
    info->t_min = t0 / ch2;
    *p_over_n = t0 * shape / ch2;
    return VG_OK;
}

static vg_status validate(const vg_dsmc_config *c)
{
    if (!(c->alpha > 0.0 && c->alpha <= 1.0))
        return VG_FAIL(VG_EINVAL, "alpha = %g, need 0 < alpha <= 1", c->alpha);
    if (!finite_pos(c->lx) || !finite_pos(c->ly))
        return VG_FAIL(VG_EINVAL, "box %g x %g lambda_bar, need positive finite sizes", c->lx,
                       c->ly);
    vg_status rc = vg_wall_config_check(&c->wall);
    if (rc != VG_OK) return rc;
    if (c->n_particles == 1 || c->n_particles > VG_DSMC_MAX_PARTICLES)
        return VG_FAIL(VG_EINVAL, "n_particles = %zu, need 2 <= n <= %zu (or 0 = automatic)",
                       c->n_particles, VG_DSMC_MAX_PARTICLES);
    if (c->n_particles == 0 && !(c->ppc >= 1.0 && c->ppc <= 1e6))
        return VG_FAIL(VG_EINVAL, "ppc = %g particles per cell, need 1 <= ppc <= 1e6", c->ppc);
    if (!(finite_pos(c->cell_frac) && c->cell_frac <= 100.0))
        return VG_FAIL(VG_EINVAL, "cell_frac = %g, need 0 < cell_frac <= 100", c->cell_frac);
    if (!(finite_pos(c->dt_frac) && c->dt_frac <= 100.0))
        return VG_FAIL(VG_EINVAL, "dt_frac = %g, need 0 < dt_frac <= 100", c->dt_frac);
    if (!(c->t_init >= 0.0 && isfinite(c->t_init)))
        return VG_FAIL(VG_EINVAL, "t_init = %g, need t_init >= 0 (0 = automatic)", c->t_init);
    if (c->init != VG_DSMC_INIT_UNIFORM && c->init != VG_DSMC_INIT_REFSTATE &&
        c->init != VG_DSMC_INIT_FIELDS && c->init != VG_DSMC_INIT_PARTICLES)
        return VG_FAIL(VG_EINVAL,
                       "init = %d, need uniform (0), refstate (1), fields (2) or particles (3)",
                       (int)c->init);
    if (c->init == VG_DSMC_INIT_PARTICLES) {
        if (!c->init_x || !c->init_y || !c->init_vx || !c->init_vy || c->init_np < 1 ||
            !finite_pos(c->init_lx) || !finite_pos(c->init_ly))
            return VG_FAIL(VG_EINVAL, "the particle start needs init_np >= 1 particles, their "
                                      "four arrays and their box (init_lx, init_ly > 0)");
        for (size_t i = 0; i < c->init_np; ++i) {
            if (!(c->init_x[i] >= 0.0 && c->init_x[i] <= c->init_lx && c->init_y[i] >= 0.0 &&
                  c->init_y[i] <= c->init_ly))
                return VG_FAIL(VG_EINVAL, "initial particle %zu at (%g, %g) is outside its box", i,
                               c->init_x[i], c->init_y[i]);
            if (!isfinite(c->init_vx[i]) || !isfinite(c->init_vy[i]))
                return VG_FAIL(VG_EINVAL, "initial particle %zu has a non-finite velocity", i);
        }
        if (c->t_init > 0.0)
            return VG_FAIL(VG_EINVAL, "the particle start sets the velocities itself: no t_init");
    }
    if (c->init == VG_DSMC_INIT_FIELDS) {
        if (!c->init_n || !c->init_T || c->init_mx < 1 || c->init_my < 1 ||
            c->init_mx > 1000000 / c->init_my)
            return VG_FAIL(VG_EINVAL, "the field start needs init_n, init_T and a grid of 1 to "
                                      "1e6 bins");
        double sum = 0.0;
        for (size_t b = 0; b < c->init_mx * c->init_my; ++b) {
            double nb = c->init_n[b], tb = c->init_T[b];
            if (!(nb >= 0.0 && isfinite(nb)))
                return VG_FAIL(VG_EINVAL, "initial field: n = %g in bin %zu", nb, b);
            if (nb > 0.0 && !finite_pos(tb))
                return VG_FAIL(VG_EINVAL, "initial field: T = %g in bin %zu (n > 0)", tb, b);
            sum += nb;
        }
        if (!(sum > 0.0)) return VG_FAIL(VG_EINVAL, "initial field: every bin is empty");
        if (c->t_init > 0.0)
            return VG_FAIL(VG_EINVAL, "the field start sets the temperatures itself: no t_init");
    }
    if (c->init == VG_DSMC_INIT_REFSTATE &&
        (c->wall.kind == VG_WALL_PERIODIC || !(c->alpha < 1.0) || c->t_init > 0.0))
        return VG_FAIL(VG_EINVAL, "the reference-state start needs a sawtooth or thermal wall, "
                                  "alpha < 1 and no t_init (it sets T_R(x) itself)");
    if (c->n_threads < 0 || c->n_threads > 1024)
        return VG_FAIL(VG_EINVAL, "n_threads = %d, need 0 <= n_threads <= 1024", c->n_threads);
    if (c->subcells != 0 && c->subcells != 1)
        return VG_FAIL(VG_EINVAL, "subcells = %d, need 0 or 1", c->subcells);
    if (c->dt_follow != 0 && c->dt_follow != 1)
        return VG_FAIL(VG_EINVAL, "dt_follow = %d, need 0 or 1", c->dt_follow);
    if (!(c->enskog_nu >= 0.0 && c->enskog_nu <= 0.6))
        return VG_FAIL(VG_EINVAL, "enskog_nu = %g, need 0 <= nu <= 0.6 (0: Boltzmann)",
                       c->enskog_nu);
    if (c->enskog_nu > 0.0 && !(fmin(c->lx, c->ly) > 2.0 * 8.0 * sqrt(2.0) / VG_PI * c->enskog_nu))
        return VG_FAIL(VG_EINVAL,
                       "enskog_nu = %g: disks of diameter %g lambda_bar need a box wider than "
                       "two diameters (%g x %g)",
                       c->enskog_nu, 8.0 * sqrt(2.0) / VG_PI * c->enskog_nu, c->lx, c->ly);
    if (c->enskog_nu > 0.0 && c->subcells)
        return VG_FAIL(VG_EINVAL, "the Enskog collisions choose partners at contact distance: "
                                  "no subcells with enskog_nu > 0");
    return VG_OK;
}

#ifdef _OPENMP
/* Whether OMP_WAIT_POLICY says "passive" (any case, surrounding blanks allowed). */
static int wait_policy_passive(void)
{
    const char *e = getenv("OMP_WAIT_POLICY"), *want = "passive";
    if (!e) return 0;
    while (isspace((unsigned char)*e))
        ++e;
    for (; *want; ++e, ++want)
        if (tolower((unsigned char)*e) != *want) return 0;
    while (isspace((unsigned char)*e))
        ++e;
    return *e == '\0';
}
#endif

/*
 * A zeroed (@p zero) or uninitialised block of at least @p bytes, page-aligned and rounded up to
 * whole pages. The ranges of cells and particles of different threads then share no cache line
 * across arrays (malloc packs small arrays back to back, so the last cells of one array and the
 * first of the next, used by the last and the first range, shared lines), and the hardware
 * prefetcher of a core reaching the end of one array does not fetch the first lines of the
 * next, which another core is writing (prefetchers stay within a page). Worth 4-5 % at N = 1e4
 * on two threads (docs/validation-dsmc.md). NULL if out of memory or @p bytes overflows.
 */
static void *alloc_pages(size_t bytes, int zero)
{
    const size_t page = 4096;
    if (bytes == 0) bytes = 1;
    if (bytes > SIZE_MAX - page) return NULL;
    const size_t sz = (bytes + page - 1) / page * page;
    void *p = aligned_alloc(page, sz);
    if (p && zero) memset(p, 0, sz);
    return p;
}

void vg_dsmc_free(vg_dsmc *s)
{
    if (!s) return;
    free(s->x);
    free(s->y);
    free(s->vx);
    free(s->vy);
    free(s->x2);
    free(s->y2);
    free(s->vx2);
    free(s->vy2);
    for (int k = 0; k < 2; ++k) {
        free(s->cell[k]);
        free(s->rank[k]);
        free(s->emig[k]);
    }
    free(s->start);
    free(s->start2);
    free(s->hist);
    free(s->off);
    free(s->thr_block);
    free(s->ranges);
    free(s->gmax);
    free(s->rem);
    free(s->sub_idx);
    free(s->lev_map);
    free(s->sub_cnt);
    free(s->fol_coll);
    free(s->fol_occ);
    free(s->cell_lv);
    free(s->lv_want);
    free(s->fine_of);
    free(s->fine_cells);
    double *fd[8] = {s->fx, s->fy, s->fvx, s->fvy, s->fx2, s->fy2, s->fvx2, s->fvy2};
    for (int k = 0; k < 8; ++k)
        free(fd[k]);
    uint32_t *fu[7] = {s->fslot, s->fid, s->fslot2, s->fid2, s->fbk, s->fcnt, s->fcnt2};
    for (int k = 0; k < 7; ++k)
        free(fu[k]);
    free(s->ens_w);
    free(s->ens_vb);
    free(s->ens_rho);
    free(s->ens_tmp);
    free(s->ens_diss);
    free(s->ens_coll);
    free(s->ens_cand);
    free(s->blk_diss);
    free(s->blk_wall);
    free(s->blk_coll);
    free(s->blk_cand);
    free(s);
}

void vg_dsmc_sort_serial_(vg_dsmc *s)
{
    const size_t n = s->n, nc = s->nc;
    uint32_t *cnt = s->start2;
    memset(cnt, 0, (nc + 1) * sizeof *cnt);
    for (size_t i = 0; i < n; ++i)
        cnt[s->cell[0][i] + 1]++;
    for (size_t c = 0; c < nc; ++c)
        cnt[c + 1] += cnt[c];
    memcpy(s->start, cnt, (nc + 1) * sizeof *cnt);
    for (size_t i = 0; i < n; ++i) {
        uint32_t d = cnt[s->cell[0][i]]++;
        s->x2[d] = s->x[i];
        s->y2[d] = s->y[i];
        s->vx2[d] = s->vx[i];
        s->vy2[d] = s->vy[i];
    }
    double *t;
    t = s->x, s->x = s->x2, s->x2 = t;
    t = s->y, s->y = s->y2, s->y2 = t;
    t = s->vx, s->vx = s->vx2, s->vx2 = t;
    t = s->vy, s->vy = s->vy2, s->vy2 = t;
}

vg_status vg_dsmc_resolve_(const vg_dsmc_config *cfg, vg_dsmc_info *out)
{
    vg_status rc = validate(cfg);
    if (rc != VG_OK) return rc;

    vg_dsmc_info info;
    memset(&info, 0, sizeof info);
    double p_over_n = 1.0;
    if ((rc = resolve_reference(cfg, &info, &p_over_n)) != VG_OK) return rc;
    info.t_init = cfg->t_init > 0 ? cfg->t_init : p_over_n;
    info.chi_max = 1.0;
    if (cfg->enskog_nu > 0.0) {
        /* Enskog: lambda / chi at the densest expected point (n / n_bar = 1 / lambda_min) */
        info.sigma = 8.0 * sqrt(2.0) / VG_PI * cfg->enskog_nu;
        info.chi_max = vg_dsmc_chi(cfg->enskog_nu / info.lambda_min);
        info.lambda_min /= info.chi_max;
    }
    info.tau_min = vg_dsmc_tau(info.t_min, 1.0 / info.lambda_min);
    const double h = cfg->cell_frac * info.lambda_min;
    const double ncx_d = ceil(cfg->lx / h), ncy_d = ceil(cfg->ly / h);
    if (!(ncx_d * ncy_d <= 1e9))
        return VG_FAIL(VG_EINVAL,
                       "%g x %g cells of side %g lambda_bar is too many (max 1e9): cells are "
                       "cell_frac = %g of the smallest expected mean free path %g lambda_bar "
                       "(reference state at x = L_x, xi_x* = %g); use a larger cell_frac or a "
                       "smaller box",
                       ncx_d, ncy_d, h, cfg->cell_frac, info.lambda_min, info.xi_star);
    info.n_cx = (size_t)ncx_d;
    info.n_cy = (size_t)ncy_d;
    const size_t nc = info.n_cx * info.n_cy;
    if (cfg->n_particles) {
        info.n_particles = cfg->n_particles;
    } else {
        double nd = floor(cfg->ppc * (double)nc + 0.5);
        if (!(nd <= (double)VG_DSMC_MAX_PARTICLES))
            return VG_FAIL(VG_EINVAL, "%g particles per cell x %zu cells is too many (max %zu)",
                           cfg->ppc, nc, VG_DSMC_MAX_PARTICLES);
        info.n_particles = nd < 2 ? 2 : (size_t)nd;
    }
    info.cell_dx = cfg->lx / (double)info.n_cx;
    info.cell_dy = cfg->ly / (double)info.n_cy;
    info.dt = cfg->dt_frac * info.tau_min;
    info.fn_sigma = cfg->lx * cfg->ly / ((double)info.n_particles * 2.0 * sqrt(2.0));
    info.seed = cfg->seed ? cfg->seed : vg_rng_entropy_seed();
#ifdef _OPENMP
    /* Automatic: OpenMP's default, but no more than one thread per 5000 particles (two
     * threads gave 1.54x at N = 5000 and only 1.18x at N = 2000, docs/validation-dsmc.md),
     * and one thread where a parallel region here would get one thread anyway (inside an
     * enclosing region with nesting off, as in the sweep, which runs its cases in
     * parallel, or under OMP_THREAD_LIMIT): two ranges run in turn by one thread cost 4.4 %
     * against one range. */
    if (cfg->n_threads > 0) {
        info.n_threads = cfg->n_threads;
    } else {
        size_t cap = 1 + info.n_particles / 5000;
        int m = omp_get_active_level() >= omp_get_max_active_levels() ? 1 : omp_get_max_threads();
        if (m > omp_get_thread_limit()) m = omp_get_thread_limit();
        info.n_threads = (size_t)m < cap ? m : (int)cap;
        if (info.n_threads > 1024) info.n_threads = 1024;
    }
#else
    info.n_threads = 1;
#endif
    if (info.n_threads < 1) info.n_threads = 1;
    if (cfg->enskog_nu > 0.0) info.n_threads = 1; /* the Enskog pass is serial (step.c) */
    /* a block of cells at least per range (step.c, partition) */
    const size_t n_blocks = (info.n_cx * info.n_cy + VG_DSMC_BLOCK - 1) / VG_DSMC_BLOCK;
    if ((size_t)info.n_threads > n_blocks) info.n_threads = (int)n_blocks;
    *out = info;
    return VG_OK;
}

vg_status vg_dsmc_new(const vg_dsmc_config *cfg, vg_dsmc **out)
{
    *out = NULL;
    vg_dsmc_info info;
    vg_status rc = vg_dsmc_resolve_(cfg, &info);
    if (rc != VG_OK) return rc;
    const size_t nc = info.n_cx * info.n_cy;

    vg_dsmc *s = alloc_pages(sizeof *s, 1);
    if (!s) return VG_FAIL(VG_ENOMEM, "allocating a DSMC simulation");
    atomic_init(&s->bar_count, 0u);
    atomic_init(&s->bar_gen, 0u);
    s->cfg = *cfg;
    s->info = info;
    s->wall = cfg->wall;
    s->periodic = cfg->wall.kind == VG_WALL_PERIODIC;
    s->n = info.n_particles;
    s->ncx = info.n_cx;
    s->ncy = info.n_cy;
    s->nc = nc;
    s->n_blocks = (nc + VG_DSMC_BLOCK - 1) / VG_DSMC_BLOCK;
    s->n_threads = info.n_threads;
#ifdef _OPENMP
    /* The step barrier spins with at most one thread per processor, unless waiting threads
     * were asked to sleep (OMP_WAIT_POLICY=passive, as OpenMP's own barriers then do). */
    s->spin_barrier = info.n_threads <= omp_get_num_procs() && !wait_policy_passive();
#endif
    s->lx = cfg->lx;
    s->ly = cfg->ly;
    s->inv_dx = 1.0 / info.cell_dx;
    s->inv_dy = 1.0 / info.cell_dy;
    s->dt = info.dt;
    s->coef = info.fn_sigma * info.dt / (info.cell_dx * info.cell_dy);
    s->dt0 = s->dt;
    s->coef0 = s->coef;
    s->half1pa = 0.5 * (1.0 + cfg->alpha);
    s->diss_k = 0.25 * (1.0 - cfg->alpha * cfg->alpha);
    s->seed = info.seed;

    const size_t n = s->n, nt = (size_t)s->n_threads;
    /* Whole cache lines per range in hist and off (a range starts at a block of 16 cells), and
     * one entry past the last cell: the emigrants' sink (step.c, sort_range). */
    s->nc_pad = (nc + 16) / 16 * 16;
    /* Gaps between the ranges inside vg_dsmc_advance where they cost at most one slot per
     * particle (and the slot numbers stay 32-bit). */
    s->gap =
        nt > 1 && (nt - 1) * VG_DSMC_GAP <= n && n + (nt - 1) * VG_DSMC_GAP <= VG_DSMC_MAX_PARTICLES
            ? VG_DSMC_GAP
            : 0;
    const size_t slots = n + (nt - 1) * s->gap;
    /* After the particle slots, a page-aligned page per range for its sink slot. */
    s->sink = (slots + VG_DSMC_GAP - 1) / VG_DSMC_GAP * VG_DSMC_GAP;
    const size_t dslots = s->sink + nt * VG_DSMC_GAP;
    s->x = alloc_pages(dslots * sizeof(double), 0);
    s->y = alloc_pages(dslots * sizeof(double), 0);
    s->vx = alloc_pages(dslots * sizeof(double), 0);
    s->vy = alloc_pages(dslots * sizeof(double), 0);
    s->x2 = alloc_pages(dslots * sizeof(double), 0);
    s->y2 = alloc_pages(dslots * sizeof(double), 0);
    s->vx2 = alloc_pages(dslots * sizeof(double), 0);
    s->vy2 = alloc_pages(dslots * sizeof(double), 0);
    int scratch_ok = 1;
    for (int k = 0; k < 2; ++k) {
        s->cell[k] = alloc_pages(slots * sizeof(uint32_t), 0);
        s->rank[k] = alloc_pages(slots * sizeof(uint32_t), 0);
        /* Virtual memory for all slots; only the pages of the few emigrants are touched. */
        s->emig[k] = alloc_pages(slots * sizeof(vg_dsmc_emig), 0);
        scratch_ok = scratch_ok && s->cell[k] && s->rank[k] && s->emig[k];
    }
    s->start = alloc_pages((nc + 1) * sizeof(uint32_t), 1);
    s->start2 = alloc_pages((nc + 1) * sizeof(uint32_t), 1);
    s->hist = alloc_pages(nt * s->nc_pad * sizeof(uint32_t), 1);
    s->off = alloc_pages(nt * s->nc_pad * sizeof(uint32_t), 1);
    s->thr_block = alloc_pages((nt + 1) * sizeof(size_t), 1);
    s->ranges = alloc_pages(nt * sizeof(vg_dsmc_range), 1);
    s->gmax = alloc_pages(nc * sizeof(double), 0);
    s->rem = alloc_pages(nc * sizeof(double), 1);
    s->blk_diss = alloc_pages(2 * s->n_blocks * sizeof(double), 1);
    s->blk_wall = alloc_pages(2 * s->n_blocks * sizeof(vg_wall_ledger), 1);
    s->blk_coll = alloc_pages(2 * s->n_blocks * sizeof(uint64_t), 1);
    s->blk_cand = alloc_pages(2 * s->n_blocks * sizeof(uint64_t), 1);
    s->sub_k = 2.0 * fmax(info.cell_dx, info.cell_dy) * (double)nc / (double)n;
    s->lev_map = alloc_pages(nt * 2 * n * sizeof(uint32_t), 0);
    int sub_ok = s->lev_map != NULL;
    if (cfg->subcells) {
        s->sub_idx = alloc_pages(nt * n * sizeof(uint32_t), 0);
        s->sub_cnt = alloc_pages(nt * (VG_DSMC_SUBMAX * VG_DSMC_SUBMAX + 1) * sizeof(uint32_t), 0);
        sub_ok = sub_ok && s->sub_idx && s->sub_cnt;
    }
    if (cfg->enskog_nu > 0.0) {
        s->ens_sigma = info.sigma;
        s->ens_nu1 = cfg->enskog_nu * (double)nc / (double)n;
        s->ens_w = alloc_pages(nc * sizeof(uint32_t), 0);
        s->ens_vb = alloc_pages(5 * nc * sizeof(double), 0);
        s->ens_rho = alloc_pages(nc * sizeof(double), 0);
        s->ens_tmp = alloc_pages(12 * nc * sizeof(double), 0);
        s->ens_diss = alloc_pages(s->n_blocks * sizeof(double), 1);
        s->ens_coll = alloc_pages(s->n_blocks * sizeof(uint64_t), 1);
        s->ens_cand = alloc_pages(s->n_blocks * sizeof(uint64_t), 1);
        sub_ok = sub_ok && s->ens_w && s->ens_vb && s->ens_rho && s->ens_tmp && s->ens_diss &&
                 s->ens_coll && s->ens_cand;
    }
    if (cfg->dt_follow) {
        s->fol_coll = alloc_pages(nc * sizeof(uint64_t), 1);
        s->fol_occ = alloc_pages(nc * sizeof(uint64_t), 1);
        sub_ok = sub_ok && s->fol_coll && s->fol_occ;
        if (!(cfg->enskog_nu > 0.0)) {
            s->cell_lv = alloc_pages(nc, 1);
            s->lv_want = alloc_pages(nc, 1);
            s->fine_of = alloc_pages(nc * sizeof(int32_t), 0);
            s->fine_cells = alloc_pages(nc * sizeof(uint32_t), 0);
            double **fd[8] = {&s->fx,  &s->fy,  &s->fvx,  &s->fvy,
                              &s->fx2, &s->fy2, &s->fvx2, &s->fvy2};
            for (int k = 0; k < 8; ++k)
                sub_ok = sub_ok && (*fd[k] = alloc_pages(n * sizeof(double), 0)) != NULL;
            uint32_t **fu[5] = {&s->fslot, &s->fid, &s->fslot2, &s->fid2, &s->fbk};
            for (int k = 0; k < 5; ++k)
                sub_ok = sub_ok && (*fu[k] = alloc_pages(n * sizeof(uint32_t), 0)) != NULL;
            s->fcnt = alloc_pages((nc + 2) * sizeof(uint32_t), 0);
            s->fcnt2 = alloc_pages((nc + 2) * sizeof(uint32_t), 0);
            sub_ok = sub_ok && s->cell_lv && s->lv_want && s->fine_of && s->fine_cells && s->fcnt &&
                     s->fcnt2;
            if (s->fine_of)
                for (size_t c = 0; c < nc; ++c)
                    s->fine_of[c] = -1;
        }
    }
    if (!sub_ok || !s->x || !s->y || !s->vx || !s->vy || !s->x2 || !s->y2 || !s->vx2 || !s->vy2 ||
        !scratch_ok || !s->start || !s->start2 || !s->hist || !s->off || !s->thr_block ||
        !s->ranges || !s->gmax || !s->rem || !s->blk_diss || !s->blk_wall || !s->blk_coll ||
        !s->blk_cand) {
        vg_dsmc_free(s);
        return VG_FAIL(VG_ENOMEM, "allocating %zu particles and %zu cells", n, nc);
    }

    /* Initial state: particle i draws from its own stream, so the state does not depend on
     * the thread count; touching the arrays in parallel places pages near their users. */
    const double sd = sqrt(info.t_init), lx = s->lx, ly = s->ly;
    const uint64_t seed = s->seed;
    /* reference state: xi = u xi*, x = L_x x(xi)/L_x, T_R = T_min cosh^2(xi* - xi) */
    const int ref = cfg->init == VG_DSMC_INIT_REFSTATE;
    const double xs = info.xi_star, tmin = info.t_min;
    double *X = s->x, *Y = s->y, *VX = s->vx, *VY = s->vy, *X2 = s->x2, *Y2 = s->y2;
    double *VX2 = s->vx2, *VY2 = s->vy2;
    uint32_t *CELL = s->cell[0];
    /* field start: the cumulative bin weights (searched per particle) */
    const size_t fmx = cfg->init_mx, fmy = cfg->init_my;
    double *cdf = NULL;
    if (cfg->init == VG_DSMC_INIT_FIELDS) {
        cdf = malloc(fmx * fmy * sizeof *cdf);
        if (!cdf) {
            vg_dsmc_free(s);
            return VG_FAIL(VG_ENOMEM, "initial field of %zu bins", fmx * fmy);
        }
        double acc = 0.0;
        for (size_t b = 0; b < fmx * fmy; ++b)
            cdf[b] = acc += cfg->init_n[b];
        for (size_t b = 0; b < fmx * fmy; ++b)
            cdf[b] /= acc;
        cdf[fmx * fmy - 1] = 1.0;
    }
    const double *fT = cfg->init_T;
    /* particle start: the given states, scaled to this box */
    const int part = cfg->init == VG_DSMC_INIT_PARTICLES;
    const size_t np0 = cfg->init_np;
    const double sx = part ? lx / cfg->init_lx : 1.0, sy = part ? ly / cfg->init_ly : 1.0;
    const double *PX = cfg->init_x, *PY = cfg->init_y, *PVX = cfg->init_vx, *PVY = cfg->init_vy;
#ifdef _OPENMP
#pragma omp parallel for schedule(static) num_threads(s->n_threads)
#endif
    for (size_t i = 0; i < n; ++i) {
        vg_rng r = {seed, VG_DSMC_TAG_INIT | (uint64_t)i, 0, {0, 0, 0, 0}, 4};
        double px = lx * vg_rng_uniform_i(&r), py = ly * vg_rng_uniform_i(&r), sdi = sd;
        if (ref) {
            double xi = xs * px / lx, ch = cosh(xs - xi);
            px = lx * vg_ref_x_over_lx(xs, xi);
            sdi = sqrt(tmin) * ch;
        } else if (cdf) {
            /* bin by the first uniform, position inside it by the second and a third */
            double w = px / lx;
            size_t lo = 0, hi = fmx * fmy - 1;
            while (lo < hi) {
                size_t mid = (lo + hi) / 2;
                if (cdf[mid] > w)
                    hi = mid;
                else
                    lo = mid + 1;
            }
            size_t bx = lo % fmx, by = lo / fmx;
            px = lx * ((double)bx + py / ly) / (double)fmx;
            py = ly * ((double)by + vg_rng_uniform_i(&r)) / (double)fmy;
            sdi = sqrt(fT[lo]);
        }
        size_t j = i;
        if (part && np0 != n) {
            j = (size_t)((double)np0 * vg_rng_uniform_i(&r));
            if (j >= np0) j = np0 - 1;
        }
        if (part) {
            px = PX[j] * sx;
            py = PY[j] * sy;
        }
        X[i] = px < lx ? px : 0.0;
        Y[i] = py < ly ? py : 0.0;
        VX[i] = part ? PVX[j] : sdi * vg_rng_normal_i(&r);
        VY[i] = part ? PVY[j] : sdi * vg_rng_normal_i(&r);
        X2[i] = Y2[i] = VX2[i] = VY2[i] = 0.0;
        CELL[i] = 0;
    }
    double mx = 0.0, my = 0.0;
    for (size_t i = 0; i < n; ++i) {
        mx += VX[i];
        my += VY[i];
    }
    mx /= (double)n;
    my /= (double)n;
    if (part) mx = my = 0.0; /* the given state as it is */
    for (size_t i = 0; i < n; ++i) {
        VX[i] -= mx;
        VY[i] -= my;
        CELL[i] = vg_dsmc_cell_of_(s, X[i], Y[i]);
    }
    vg_dsmc_sort_serial_(s);
    double g0 = 5.0 * (ref ? sqrt(tmin) * cosh(xs) : sqrt(info.t_init)); /* hottest */
    if (cdf) {
        double tmax = 0.0;
        for (size_t b = 0; b < fmx * fmy; ++b)
            if (cfg->init_n[b] > 0.0 && fT[b] > tmax) tmax = fT[b];
        g0 = 5.0 * sqrt(tmax);
        free(cdf);
    }
    if (part) {
        double v2 = 0.0;
        for (size_t i = 0; i < n; ++i)
            v2 = fmax(v2, VX[i] * VX[i] + VY[i] * VY[i]);
        g0 = fmax(2.0 * sqrt(v2), 1e-300);
    }
    /* the simulation keeps no pointer to the caller's field or particles */
    s->cfg.init_n = s->cfg.init_T = NULL;
    s->cfg.init_x = s->cfg.init_y = s->cfg.init_vx = s->cfg.init_vy = NULL;
    for (size_t c = 0; c < nc; ++c)
        s->gmax[c] = g0;

    /* Accuracy range (docs/dsmc.md): Bird's cell <= lambda/3 and dt <= tau/5 by default. */
    /* (with sub-cells, the side of those of a cell at the density where lambda = lambda_min) */
    double cell_rel = vg_dsmc_partner_side(s, 1.0 / info.lambda_min) / info.lambda_min;
    double ppc = (double)n / (double)nc;
    if (cell_rel > 0.5)
        vg_log(VG_LOG_WARN,
               "dsmc: %s of %.3g lambda_min are outside the accurate range (<= 0.5; "
               "default 1/3)",
               cfg->subcells ? "sub-cells" : "cells", cell_rel);
    if (info.dt > 0.5 * info.tau_min)
        vg_log(VG_LOG_WARN,
               "dsmc: dt = %.3g tau_min is outside the accurate range (<= 0.5; default 0.2)",
               info.dt / info.tau_min);
    if (ppc < 5.0)
        vg_log(VG_LOG_WARN,
               "dsmc: %.3g particles per cell is outside the accurate range (>= 5; default 20)",
               ppc);
    if (cfg->alpha == 1.0 && cfg->wall.kind == VG_WALL_SAWTOOTH)
        vg_log(VG_LOG_WARN, "dsmc: elastic gas with a sawtooth wall has no steady state");
    *out = s;
    return VG_OK;
}

const vg_dsmc_config *vg_dsmc_config_get(const vg_dsmc *s)
{
    return &s->cfg;
}

vg_dsmc_info vg_dsmc_info_get(const vg_dsmc *s)
{
    return s->info;
}

vg_dsmc_stats vg_dsmc_stats_get(const vg_dsmc *s)
{
    vg_dsmc_stats st = {vg_dsmc_steps(s),
                        s->step,
                        vg_dsmc_collisions(s),
                        vg_dsmc_candidates(s),
                        vg_dsmc_dissipated(s),
                        vg_dsmc_wall_ledger(s),
                        s->virial};
    return st;
}

double vg_dsmc_time(const vg_dsmc *s)
{
    return (double)s->nominal * s->dt0;
}

uint64_t vg_dsmc_steps(const vg_dsmc *s)
{
    return s->nominal;
}

uint64_t vg_dsmc_substeps_now(const vg_dsmc *s)
{
    return (uint64_t)1 << (s->cell_lv ? s->lv_now : s->level);
}

uint64_t vg_dsmc_substeps_in(const vg_dsmc *s, double x0, double y0, double x1, double y1)
{
    if (!s->cell_lv) return (uint64_t)1 << s->level;
    const uint32_t a = vg_dsmc_cell_of_(s, fmax(x0, 0.0), fmax(y0, 0.0));
    const uint32_t b = vg_dsmc_cell_of_(s, fmin(x1, s->lx), fmin(y1, s->ly));
    uint32_t lo = VG_DSMC_LV_MAX;
    for (size_t iy = a / s->ncx; iy <= b / s->ncx; ++iy)
        for (size_t ix = a % s->ncx; ix <= b % s->ncx; ++ix) {
            const uint32_t l = s->cell_lv[iy * s->ncx + ix];
            lo = l < lo ? l : lo;
        }
    return (uint64_t)1 << lo;
}

uint64_t vg_dsmc_substeps_max(const vg_dsmc *s)
{
    return (uint64_t)1 << s->level_max;
}

size_t vg_dsmc_n_particles(const vg_dsmc *s)
{
    return s->n;
}

double vg_dsmc_kinetic_energy(const vg_dsmc *s)
{
    double e = 0.0;
    for (size_t i = 0; i < s->n; ++i)
        e += s->vx[i] * s->vx[i] + s->vy[i] * s->vy[i];
    return 0.5 * e;
}

uint64_t vg_dsmc_collisions(const vg_dsmc *s)
{
    return s->collisions;
}

uint64_t vg_dsmc_candidates(const vg_dsmc *s)
{
    return s->candidates;
}

vg_wall_ledger vg_dsmc_wall_ledger(const vg_dsmc *s)
{
    return s->ledger;
}

double vg_dsmc_dissipated(const vg_dsmc *s)
{
    return s->dissipated;
}

void vg_dsmc_particles(const vg_dsmc *s, const double **x, const double **y, const double **vx,
                       const double **vy)
{
    if (x) *x = s->x;
    if (y) *y = s->y;
    if (vx) *vx = s->vx;
    if (vy) *vy = s->vy;
}

size_t vg_dsmc_positions(const vg_dsmc *s, double *xy, size_t cap)
{
    size_t m = cap < s->n ? cap : s->n;
    for (size_t i = 0; i < m; ++i) {
        xy[2 * i] = s->x[i];
        xy[2 * i + 1] = s->y[i];
    }
    return m;
}

size_t vg_dsmc_velocities(const vg_dsmc *s, double *v, size_t cap)
{
    size_t m = cap < s->n ? cap : s->n;
    for (size_t i = 0; i < m; ++i) {
        v[2 * i] = s->vx[i];
        v[2 * i + 1] = s->vy[i];
    }
    return m;
}

vg_status vg_dsmc_set_velocities(vg_dsmc *s, const double *vx, const double *vy)
{
    for (size_t i = 0; i < s->n; ++i)
        if (!isfinite(vx[i]) || !isfinite(vy[i]))
            return VG_FAIL(VG_EINVAL, "velocity of particle %zu is not finite", i);
    memcpy(s->vx, vx, s->n * sizeof *vx);
    memcpy(s->vy, vy, s->n * sizeof *vy);
    return VG_OK;
}

vg_status vg_dsmc_inject_fault(vg_dsmc *s, size_t i)
{
    if (i >= s->n) return VG_FAIL(VG_EINVAL, "fault injection: particle %zu of %zu", i, s->n);
    s->vx[i] = NAN;
    return VG_OK;
}

/* dsmc.h documents the record as 64 bytes: one cache line, so that records of two ranges
 * in a 64-byte aligned buffer never share one. */
_Static_assert(sizeof(vg_dsmc_phase_times) == 64, "vg_dsmc_phase_times is one cache line");

vg_status vg_dsmc_profile(vg_dsmc *s, vg_dsmc_phase_times *buf, size_t cap)
{
    if (!buf && cap > 0)
        return VG_FAIL(VG_EINVAL, "phase-time recording: no buffer for %zu records", cap);
    s->prof = cap > 0 ? buf : NULL;
    s->prof_cap = s->prof ? cap : 0;
    s->prof_step0 = s->step;
    return VG_OK;
}

size_t vg_dsmc_profile_count(const vg_dsmc *s)
{
    if (!s->prof) return 0;
    /* steps < 2^32 and n_threads <= 1024: no overflow */
    const uint64_t r = (s->step - s->prof_step0) * (uint64_t)s->n_threads;
    return r < s->prof_cap ? (size_t)r : s->prof_cap;
}

vg_status vg_dsmc_check(const vg_dsmc *s)
{
    if (s->start[0] != 0 || s->start[s->nc] != s->n)
        return VG_FAIL(VG_ESTATE, "cells hold %u particles, expected %zu",
                       s->start[s->nc] - s->start[0], s->n);
    /* The whole offset table first: the particle loop below trusts it (a checkpoint with
     * valid checksums could still hold a non-monotone table). */
    for (size_t c = 0; c < s->nc; ++c)
        if (s->start[c + 1] < s->start[c] || s->start[c + 1] > s->n)
            return VG_FAIL(VG_ESTATE, "cell %zu has an invalid particle range", c);
    for (size_t c = 0; c < s->nc; ++c) {
        if (!(s->gmax[c] > 0.0 && isfinite(s->gmax[c])))
            return VG_FAIL(VG_ESTATE, "cell %zu has g_max = %g", c, s->gmax[c]);
        if (!(s->rem[c] >= 0.0 && s->rem[c] < 1.0))
            return VG_FAIL(VG_ESTATE, "cell %zu has candidate remainder %g", c, s->rem[c]);
        for (size_t i = s->start[c]; i < s->start[c + 1]; ++i) {
            double x = s->x[i], y = s->y[i];
            if (!(x >= 0.0 && x <= s->lx && y >= 0.0 && y <= s->ly) ||
                (s->periodic && (x >= s->lx || y >= s->ly)))
                return VG_FAIL(VG_EPHYS, "particle %zu at (%g, %g) is outside the box", i, x, y);
            if (vg_dsmc_cell_of_(s, x, y) != c)
                return VG_FAIL(VG_ESTATE, "particle %zu at (%g, %g) is filed in cell %zu", i, x, y,
                               c);
            if (!isfinite(s->vx[i]) || !isfinite(s->vy[i]))
                return VG_FAIL(VG_EPHYS, "particle %zu has velocity (%g, %g)", i, s->vx[i],
                               s->vy[i]);
        }
    }
    return VG_OK;
}

vg_status vg_dsmc_run_until(vg_dsmc *s, double t)
{
    /* The first step count k >= step with k dt + dt/2 > t (monotone in k): from an estimate,
     * corrected both ways with the exact test. */
    const double dt = s->dt0, est = t / dt - 0.5;
    const uint64_t k0 = s->nominal;
    if (!((double)k0 * dt + 0.5 * dt <= t)) return VG_OK; /* also t NaN */
    if (!(est < 4294967296.0)) return VG_FAIL(VG_ESTATE, "DSMC step limit 2^32 - 1 reached");
    uint64_t k = est > (double)k0 ? (uint64_t)est : k0;
    while (k > k0 && (double)(k - 1) * dt + 0.5 * dt > t)
        --k;
    while ((double)k * dt + 0.5 * dt <= t)
        ++k;
    return vg_dsmc_advance(s, k - k0);
}
