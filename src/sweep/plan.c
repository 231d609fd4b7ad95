/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A sweep plan: Delta grid with seeds, bisection-style refinement, seed averaging and outputs. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sweep_impl.h"
#include "vibrogas/io.h"
#include "vibrogas/stability.h"

vg_sweep_plan vg_sweep_plan_default(void)
{
    vg_sweep_plan p = {.base = vg_sweep_case_default(),
                       .delta_min = 2.0,
                       .delta_max = 3.0,
                       .delta_step = 0.1,
                       .deltas = NULL,
                       .n_deltas = 0,
                       .n_seeds = 1,
                       .seed = 1,
                       .bisect_rounds = 0,
                       .bisect_points = 2,
                       .dir = NULL,
                       .case_dirs = 0,
                       .monitor = NULL,
                       .monitor_ctx = NULL};
    return p;
}

static uint64_t splitmix64(uint64_t x)
{
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

/* Seed of (base, Delta rounded to 1e-9, replica): independent of run order and threads. */
static uint64_t case_seed(uint64_t base, double delta, size_t k)
{
    uint64_t d = (uint64_t)llround(delta * 1e9);
    uint64_t s = splitmix64(splitmix64(base) ^ splitmix64(d) ^ splitmix64(0xC0FFEEull + k));
    return s ? s : 1;
}

typedef struct plan_state {
    vg_sweep_case *cases;
    vg_sweep_result *res;
    size_t n, cap;
} plan_state;

/* A batch of a plan being prepared or run: its cases are ps->cases[ps->n .. ps->n + add). */
typedef struct batch_state {
    size_t add;
    char **dirs, **from; /* per case: its directory, the state file it starts from */
} batch_state;

/* Appends the cases at @p deltas (every seed) to @p ps without running them. With @p prev (a
 * hysteresis chain) the case of seed k starts from the final state of the case at *prev. */
static vg_status prepare_batch(const vg_sweep_plan *p, plan_state *ps, const double *deltas,
                               size_t nd, const double *prev, batch_state *b)
{
    memset(b, 0, sizeof *b);
    size_t add = nd * p->n_seeds;
    if (ps->n + add > ps->cap) {
        size_t cap = ps->cap ? ps->cap : 16;
        while (cap < ps->n + add)
            cap *= 2;
        vg_sweep_case *c = realloc(ps->cases, cap * sizeof *c);
        if (!c) return VG_FAIL(VG_ENOMEM, "sweep plan: allocation");
        ps->cases = c;
        vg_sweep_result *r = realloc(ps->res, cap * sizeof *r);
        if (!r) return VG_FAIL(VG_ENOMEM, "sweep plan: allocation");
        ps->res = r;
        ps->cap = cap;
    }
    b->dirs = calloc(add ? add : 1, sizeof *b->dirs);
    b->from = calloc(add ? add : 1, sizeof *b->from);
    b->add = add;
    if (!b->dirs || !b->from) return VG_FAIL(VG_ENOMEM, "sweep plan: allocation");
    vg_status st = VG_OK;
    for (size_t i = 0; i < nd && st == VG_OK; ++i)
        for (size_t k = 0; k < p->n_seeds && st == VG_OK; ++k) {
            const size_t q = i * p->n_seeds + k, j = ps->n + q;
            ps->cases[j] = p->base;
            ps->cases[j].delta = deltas[i];
            ps->cases[j].seed = case_seed(p->seed, deltas[i], k);
            if (p->dir && p->case_dirs) {
                char sub[4096];
                if (!(b->dirs[q] = malloc(4096))) {
                    st = VG_FAIL(VG_ENOMEM, "sweep plan: allocation");
                    break;
                }
                if ((st = vg_sweep_case_dir(sub, sizeof sub, p->dir, deltas[i], k)) == VG_OK &&
                    (st = vg_io_mkdir_p(sub)) == VG_OK)
                    memcpy(b->dirs[q], sub, strlen(sub) + 1);
            }
            if (p->hysteresis && st == VG_OK) {
                ps->cases[j].save_final = 1;
                char *f = prev ? malloc(4200) : NULL;
                if (prev && !f) {
                    st = VG_FAIL(VG_ENOMEM, "sweep plan: allocation");
                    break;
                }
                if (f && (st = vg_sweep_case_dir(f, 4096, p->dir, *prev, k)) == VG_OK)
                    strcat(f, "/final.vgck");
                b->from[q] = f;
                ps->cases[j].init_from = f;
            }
        }
    return st;
}

/* Runs @p n cases with the plan's runner, or on this process's threads. */
static vg_status execute(const vg_sweep_plan *p, const vg_sweep_case *cases, size_t n,
                         const char *const *dirs, vg_sweep_result *res, size_t batch)
{
    if (p->runner) return p->runner(p->runner_ctx, cases, n, dirs, res, batch);
    return vg_sweep_run_monitored(cases, n, dirs, res, batch, p->monitor, p->monitor_ctx);
}

/* Frees a batch's paths; with @p st VG_OK its cases count as the plan's. */
static void finish_batch(plan_state *ps, batch_state *b, vg_status st)
{
    for (size_t i = 0; i < b->add; ++i) {
        if (b->dirs) free(b->dirs[i]);
        if (b->from) free(b->from[i]);
        ps->cases[ps->n + i].init_from = NULL; /* the summary keeps no pointer to the paths */
    }
    free(b->dirs);
    free(b->from);
    if (st == VG_OK) ps->n += b->add;
    memset(b, 0, sizeof *b);
}

/* Runs the cases at @p deltas (every seed): prepare, execute, finish. */
static vg_status run_batch(const vg_sweep_plan *p, plan_state *ps, const double *deltas, size_t nd,
                           size_t batch, const double *prev)
{
    batch_state b;
    vg_status st = prepare_batch(p, ps, deltas, nd, prev, &b);
    if (st == VG_OK)
        st = execute(p, ps->cases + ps->n, b.add, (const char *const *)b.dirs, ps->res + ps->n,
                     batch);
    finish_batch(ps, &b, st);
    return st;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Seed-averages ps into s->points (sorted by Delta). */
static vg_status aggregate(const plan_state *ps, vg_sweep_summary *s)
{
    double *d = malloc((ps->n ? ps->n : 1) * sizeof *d);
    if (!d) return VG_FAIL(VG_ENOMEM, "sweep plan: allocation");
    for (size_t i = 0; i < ps->n; ++i)
        d[i] = ps->cases[i].delta;
    qsort(d, ps->n, sizeof *d, cmp_double);
    size_t m = 0;
    for (size_t i = 0; i < ps->n; ++i)
        if (m == 0 || d[i] != d[m - 1]) d[m++] = d[i];
    free(s->points);
    free(s->steady_time);
    free(s->samples);
    free(s->n_ok);
    free(s->n_steady);
    free(s->rate);
    free(s->n_rate);
    free(s->rate_kind);
    s->rate_kind = calloc(m ? m : 1, sizeof *s->rate_kind);
    s->rate = calloc(2 * (m ? m : 1), sizeof *s->rate);
    s->rate_err = s->rate ? s->rate + (m ? m : 1) : NULL;
    s->n_rate = calloc(m ? m : 1, sizeof *s->n_rate);
    s->points = calloc(m ? m : 1, sizeof *s->points);
    s->steady_time = calloc(m ? m : 1, sizeof *s->steady_time);
    s->samples = calloc(m ? m : 1, sizeof *s->samples);
    s->n_ok = calloc(m ? m : 1, sizeof *s->n_ok);
    s->n_steady = calloc(m ? m : 1, sizeof *s->n_steady);
    if (!s->points || !s->steady_time || !s->samples || !s->n_ok || !s->n_steady || !s->rate ||
        !s->n_rate || !s->rate_kind) {
        free(d);
        return VG_FAIL(VG_ENOMEM, "sweep plan: allocation");
    }
    size_t out = 0;
    for (size_t j = 0; j < m; ++j) {
        double sf = 0.0, sf2 = 0.0, se2 = 0.0, sfl = 0.0, st = 0.0, sr = 0.0, sr2 = 0.0, re2 = 0.0;
        int k = 0, ks = 0, kr = 0;
        /* the seeds' rates are averaged over the kind (growth or damping) most of them gave:
         * a damping rate and the growth of a large fluctuation do not average to anything */
        int kinds[3] = {0, 0, 0};
        for (size_t i = 0; i < ps->n; ++i)
            if (ps->cases[i].delta == d[j] && ps->res[i].status == VG_OK &&
                isfinite(ps->res[i].rate.s))
                kinds[ps->res[i].rate.kind]++;
        const vg_order_rate_kind kind =
            kinds[VG_RATE_GROWTH] > kinds[VG_RATE_DAMPING] ? VG_RATE_GROWTH : VG_RATE_DAMPING;
        uint64_t ns = 0;
        for (size_t i = 0; i < ps->n; ++i) {
            const vg_sweep_result *r = &ps->res[i];
            if (ps->cases[i].delta != d[j] || r->status != VG_OK) continue;
            double f = r->order.f1_abs;
            sf += f;
            sf2 += f * f;
            se2 += isfinite(r->order.f1_err) ? r->order.f1_err * r->order.f1_err : 0.0;
            sfl += r->order.noise_floor;
            st = fmax(st, r->steady_time);
            ns += r->samples;
            ++k;
            ks += r->steady;
            if (r->rate.kind == kind && isfinite(r->rate.s)) {
                sr += r->rate.s;
                sr2 += r->rate.s * r->rate.s;
                re2 += r->rate.s_err * r->rate.s_err; /* NaN if one case has no error */
                ++kr;
            }
        }
        if (k == 0) continue;
        s->n_rate[out] = kr;
        s->rate_kind[out] = kr ? kind : VG_RATE_NONE;
        s->rate[out] = kr ? sr / kr : NAN;
        /* the larger of the seeds' scatter and the cases' own errors (as for f1) */
        s->rate_err[out] = kr ? sqrt(re2) / kr : NAN;
        if (kr >= 2) {
            double var = (sr2 - kr * s->rate[out] * s->rate[out]) / (kr - 1);
            double sc = var > 0.0 ? sqrt(var / kr) : 0.0;
            s->rate_err[out] = isfinite(s->rate_err[out]) ? fmax(s->rate_err[out], sc) : sc;
        }
        vg_sweep_point *p = &s->points[out];
        p->delta = d[j];
        p->f1 = sf / k;
        double err = sqrt(se2) / k;
        if (k >= 2) {
            double var = (sf2 - k * p->f1 * p->f1) / (k - 1);
            double sc = var > 0.0 ? sqrt(var / k) : 0.0;
            err = fmax(err, sc);
        }
        p->f1_err = err;
        p->noise_floor = sfl / k;
        s->steady_time[out] = st;
        s->samples[out] = ns;
        s->n_ok[out] = k;
        s->n_steady[out] = ks;
        ++out;
    }
    s->n_points = out;
    free(d);
    return VG_OK;
}

static const double factors[3] = {5.0, 10.0, 20.0};

static int cmp_dbl(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Reference floor (the paper's "reference-state value"): median floor of the points
   whose |f1| is below 3x their own floor; NaN if there is none. */
static double reference_floor(const vg_sweep_summary *s)
{
    double *v = malloc((s->n_points ? s->n_points : 1) * sizeof *v);
    size_t m = 0;
    if (!v) return NAN;
    for (size_t i = 0; i < s->n_points; ++i)
        if (s->points[i].f1 < 3.0 * s->points[i].noise_floor) v[m++] = s->points[i].noise_floor;
    double r = NAN;
    if (m) {
        qsort(v, m, sizeof *v, cmp_dbl);
        r = m % 2 ? v[m / 2] : 0.5 * (v[m / 2 - 1] + v[m / 2]);
    }
    free(v);
    return r;
}

static vg_status estimate(vg_sweep_summary *s)
{
    vg_status st;
    s->ref_floor = reference_floor(s);
    vg_sweep_point *q = malloc((s->n_points ? s->n_points : 1) * sizeof *q);
    if (!q) return VG_FAIL(VG_ENOMEM, "sweep plan: allocation");
    for (size_t i = 0; i < s->n_points; ++i) {
        q[i] = s->points[i];
        if (isfinite(s->ref_floor)) q[i].noise_floor = s->ref_floor;
    }
    for (int i = 0; i < 3; ++i)
        if ((st = vg_sweep_dc_threshold(q, s->n_points, factors[i], &s->thr[i])) != VG_OK) {
            free(q);
            return st;
        }
    free(q);
    if ((st = vg_sweep_dc_pitchfork(s->points, s->n_points, 3.0, 5, &s->pitchfork)) != VG_OK)
        return st;
    double *d = malloc((s->n_points ? s->n_points : 1) * sizeof *d);
    if (!d) return VG_FAIL(VG_ENOMEM, "sweep plan: allocation");
    for (size_t i = 0; i < s->n_points; ++i)
        d[i] = s->points[i].delta;
    st = vg_sweep_dc_rate_zero(d, s->rate, s->rate_err, s->n_points, &s->lin);
    free(d);
    return st;
}

static void json_dc(vg_json *j, const char *key, const vg_sweep_dc *d, double factor)
{
    vg_json_object(j, key);
    if (factor > 0.0) vg_json_num(j, "factor", factor);
    vg_json_bool(j, "found", d->found);
    vg_json_num(j, "delta_c", d->value);
    vg_json_num(j, "err", d->err);
    vg_json_int(j, "n_points", (long long)d->n_used);
    vg_json_num(j, "lo", d->lo);
    vg_json_num(j, "hi", d->hi);
    if (factor <= 0.0) {
        vg_json_num(j, "slope", d->slope);
        vg_json_num(j, "chi2_dof", d->chi2_dof);
    }
    vg_json_close(j);
}

static const char *rate_kind_name(vg_order_rate_kind k)
{
    return k == VG_RATE_GROWTH ? "growth" : k == VG_RATE_DAMPING ? "damping" : "none";
}

/* rates.csv: the seed-averaged rate per Delta. */
static vg_status write_rates(const vg_sweep_plan *p, const vg_sweep_summary *s)
{
    char path[4096];
    vg_afile *af = NULL;
    vg_status st;
    if ((st = vg_io_join(path, sizeof path, p->dir, "rates.csv")) != VG_OK ||
        (st = vg_afile_open(path, &af)) != VG_OK)
        return st;
    FILE *fp = vg_afile_stream(af);
    fprintf(fp, "delta,rate,rate_err,n_rate,n_seeds,kind\n");
    for (size_t i = 0; i < s->n_points; ++i)
        fprintf(fp, "%.17g,%.17g,%.17g,%d,%zu,%s\n", s->points[i].delta, s->rate[i], s->rate_err[i],
                s->n_rate[i], p->n_seeds, rate_kind_name(s->rate_kind[i]));
    return vg_afile_commit(af);
}

/* series.csv: every block of every case. */
static vg_status write_series(const vg_sweep_plan *p, const vg_sweep_summary *s)
{
    char path[4096];
    vg_afile *af = NULL;
    vg_status st;
    if ((st = vg_io_join(path, sizeof path, p->dir, "series.csv")) != VG_OK ||
        (st = vg_afile_open(path, &af)) != VG_OK)
        return st;
    FILE *fp = vg_afile_stream(af);
    fprintf(fp, "delta,seed,t,f1,noise\n");
    for (size_t i = 0; i < s->n_cases; ++i) {
        const vg_sweep_result *r = &s->results[i];
        size_t nb = r->n_series;
        for (size_t b = 0; b < nb; ++b)
            fprintf(fp, "%.17g,%llu,%.17g,%.17g,%.17g\n", s->cases[i].delta,
                    (unsigned long long)s->cases[i].seed, r->series[b], r->series[nb + b],
                    r->series[2 * nb + b]);
    }
    return vg_afile_commit(af);
}

static vg_status write_plan(const vg_sweep_plan *p, const vg_sweep_summary *s)
{
    char path[4096];
    vg_afile *af = NULL;
    vg_status st;
    if ((st = vg_io_join(path, sizeof path, p->dir, "sweep.csv")) != VG_OK ||
        (st = vg_afile_open(path, &af)) != VG_OK)
        return st;
    FILE *fp = vg_afile_stream(af);
    fprintf(fp, "delta,f1,f1_err,noise_floor,steady_time,samples,n_seeds,n_ok,n_steady\n");
    for (size_t i = 0; i < s->n_points; ++i)
        fprintf(fp, "%.17g,%.17g,%.17g,%.17g,%.17g,%llu,%zu,%d,%d\n", s->points[i].delta,
                s->points[i].f1, s->points[i].f1_err, s->points[i].noise_floor, s->steady_time[i],
                (unsigned long long)s->samples[i], p->n_seeds, s->n_ok[i], s->n_steady[i]);
    if ((st = vg_afile_commit(af)) != VG_OK) return st;
    if ((st = vg_io_join(path, sizeof path, p->dir, "cases.csv")) != VG_OK ||
        (st = vg_afile_open(path, &af)) != VG_OK)
        return st;
    fp = vg_afile_stream(af);
    const int rates = p->base.rates;
    fprintf(fp,
            "delta,seed,status,n_particles,f1,f1_err,f2,f3,noise_floor,noise_block,"
            "noise_poisson,f1_block_abs,steady,steady_time,t_end,samples,ke_mean,cpu_seconds%s\n",
            rates ? ",rate_kind,rate,rate_err,rate_t0,rate_t1,rate_n" : "");
    for (size_t i = 0; i < s->n_cases; ++i) {
        const vg_sweep_result *r = &s->results[i];
        const vg_order_result *o = &r->order;
        fprintf(fp,
                "%.17g,%llu,%d,%zu,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d,%.17g,%.17g,"
                "%llu,%.17g,%.17g",
                s->cases[i].delta, (unsigned long long)s->cases[i].seed, (int)r->status,
                r->n_particles, o->f1, o->f1_err, o->f2, o->f3, o->noise_floor, o->noise_block,
                o->noise_poisson, o->f1_block_abs, r->steady, r->steady_time, r->t_end,
                (unsigned long long)r->samples, r->ke_mean, r->cpu_seconds);
        if (rates) {
            const vg_order_rate *q = &r->rate;
            fprintf(fp, ",%s,%.17g,%.17g,%.17g,%.17g,%zu", rate_kind_name(q->kind), q->s, q->s_err,
                    q->t0, q->t1, q->n_used);
        }
        fputc('\n', fp);
    }
    if ((st = vg_afile_commit(af)) != VG_OK) return st;
    if (rates && (st = write_rates(p, s)) != VG_OK) return st;
    if (p->base.series && (st = write_series(p, s)) != VG_OK) return st;
    if ((st = vg_io_join(path, sizeof path, p->dir, "delta_c.json")) != VG_OK ||
        (st = vg_afile_open(path, &af)) != VG_OK)
        return st;
    vg_json j;
    vg_json_begin(&j, vg_afile_stream(af));
    vg_json_str(&j, "engine", p->base.engine == VG_SWEEP_MD ? "md" : "dsmc");
    vg_json_num(&j, "alpha", p->base.alpha);
    vg_json_num(&j, "lx", p->base.lx);
    vg_json_str(&j, "lx_unit", p->base.engine == VG_SWEEP_MD ? "sigma" : "lambda_bar");
    if (p->base.engine == VG_SWEEP_MD) vg_json_num(&j, "nu", p->base.nu);
    vg_json_num(&j, "xi_star", s->xi_star);
    vg_json_num(&j, "delta_c_wkb", s->wkb);
    vg_json_num(&j, "delta_c_exact", s->exact);
    vg_json_num(&j, "reference_floor", s->ref_floor);
    vg_json_array(&j, "threshold");
    for (int i = 0; i < 3; ++i)
        json_dc(&j, NULL, &s->thr[i], factors[i]);
    vg_json_close(&j);
    json_dc(&j, "pitchfork", &s->pitchfork, 0.0);
    vg_json_str(
        &j, "threshold_method",
        "floor = reference_floor (median floor of the points with |f1| < 3x their own floor; "
        "per-point floors if none); last Delta with |f1| < factor*floor and the next one; "
        "ln(|f1|/floor) linear in "
        "between; err = crossings of |f1|+-f1_err (half range) (+) bracket/sqrt(12)");
    if (rates) {
        json_dc(&j, "rate_zero", &s->lin, 0.0);
        vg_json_str(&j, "rate_zero_method",
                    "measured q = 1 rates (growth of |f1| through [3 x block noise, f_hi], or "
                    "damping of the f1 autocorrelation), seed-averaged; weighted quadratic fit "
                    "in Delta (linear with 3 points), root inside the data; err from the "
                    "covariance");
    }
    vg_json_str(&j, "pitchfork_method",
                "weighted LSQ |f1|^2 - (pi/2) floor^2 = A (Delta - Delta_c) on the first <= 5 "
                "points above 3*floor; err from the covariance, scaled by chi2/dof if > 1");
    vg_json_end(&j);
    return vg_afile_commit(af);
}

/* Checks a plan and makes its Delta grid (malloc'd, *nd values). */
static vg_status plan_grid(const vg_sweep_plan *p, double **grid_out, size_t *nd_out)
{
    *grid_out = NULL;
    if (p->n_seeds < 1) return VG_FAIL(VG_EINVAL, "sweep plan: n_seeds = 0");
    size_t nd = 1;
    if (p->deltas) {
        if (p->n_deltas < 1) return VG_FAIL(VG_EINVAL, "sweep plan: empty Delta list");
        for (size_t i = 0; i < p->n_deltas; ++i)
            if (!(p->deltas[i] > 0.0))
                return VG_FAIL(VG_EINVAL, "sweep plan: Delta = %g, need > 0", p->deltas[i]);
        nd = p->n_deltas;
    } else if (!(p->delta_min > 0.0 && p->delta_max >= p->delta_min)) {
        return VG_FAIL(VG_EINVAL, "sweep plan: need 0 < delta_min <= delta_max, got %g, %g",
                       p->delta_min, p->delta_max);
    } else if (p->delta_max > p->delta_min) {
        if (!(p->delta_step > 0.0))
            return VG_FAIL(VG_EINVAL, "sweep plan: delta_step = %g, need > 0", p->delta_step);
        nd = (size_t)floor((p->delta_max - p->delta_min) / p->delta_step + 1e-9) + 1;
    }
    if (nd > 100000) return VG_FAIL(VG_EINVAL, "sweep plan: %zu Delta values is too many", nd);
    if (p->bisect_rounds && p->bisect_points < 1)
        return VG_FAIL(VG_EINVAL, "sweep plan: bisect_points = 0");
    if (p->hysteresis &&
        (p->hysteresis * p->hysteresis != 1 || !p->dir || !p->case_dirs || p->bisect_rounds))
        return VG_FAIL(VG_EINVAL, "sweep plan: a hysteresis chain (+1 or -1) needs a directory "
                                  "with case directories and no refinement rounds");
    vg_status st;
    if (p->dir && (st = vg_io_mkdir_p(p->dir)) != VG_OK) return st;
    double *grid = malloc(nd * sizeof *grid);
    if (!grid) return VG_FAIL(VG_ENOMEM, "sweep plan: allocation");
    for (size_t i = 0; i < nd; ++i)
        grid[i] = p->deltas ? p->deltas[i] : p->delta_min + (double)i * p->delta_step;
    if (!p->deltas && nd > 1 && grid[nd - 1] > p->delta_max) grid[nd - 1] = p->delta_max;
    if (p->hysteresis) {
        /* One case per seed at a time, in the chain's order of Delta. */
        qsort(grid, nd, sizeof *grid, cmp_double);
        if (p->hysteresis < 0)
            for (size_t i = 0; i < nd / 2; ++i) {
                double t = grid[i];
                grid[i] = grid[nd - 1 - i];
                grid[nd - 1 - i] = t;
            }
    }
    *grid_out = grid;
    *nd_out = nd;
    return VG_OK;
}

/* The Delta values of refinement round r + 1 (p->bisect_points inside the 10x-floor bracket),
 * or 0 when there is none to refine. */
static size_t round_deltas(const vg_sweep_plan *p, vg_sweep_summary *s, size_t r, double **out,
                           vg_status *st)
{
    *out = NULL;
    if ((*st = estimate(s)) != VG_OK || !s->thr[1].found) return 0;
    const vg_sweep_dc b = s->thr[1];
    const size_t np = p->bisect_points;
    double *d = malloc(np * sizeof *d);
    if (!d) {
        *st = VG_FAIL(VG_ENOMEM, "sweep plan: allocation");
        return 0;
    }
    for (size_t i = 0; i < np; ++i)
        d[i] = b.lo + (b.hi - b.lo) * (double)(i + 1) / (double)(np + 1);
    vg_log(VG_LOG_INFO, "sweep: refinement round %zu in [%g, %g]", r + 1, b.lo, b.hi);
    *out = d;
    return np;
}

/* The summary's cases, theory values and estimates, and the plan's files. */
static vg_status finalize(const vg_sweep_plan *p, plan_state *ps, vg_sweep_summary *s, vg_status st,
                          vg_sweep_summary **out)
{
    s->n_cases = ps->n;
    s->cases = ps->cases;
    s->results = ps->res;
    if (st != VG_OK) {
        vg_sweep_summary_free(s);
        return st;
    }
    s->xi_star = vg_sweep_case_xi(&p->base);
    s->wkb = s->exact = NAN;
    vg_stability_point sp;
    if (isfinite(s->xi_star) && s->xi_star > 0.0) {
        if (vg_stability_point_eval(VG_STABILITY_VIBRATING, VG_STABILITY_WKB, s->xi_star, &sp) ==
            VG_OK)
            s->wkb = sp.delta_c;
        if (vg_stability_point_eval(VG_STABILITY_VIBRATING, VG_STABILITY_EXACT, s->xi_star, &sp) ==
            VG_OK)
            s->exact = sp.delta_c;
    }
    if ((st = estimate(s)) == VG_OK && p->dir) st = write_plan(p, s);
    if (st != VG_OK) {
        vg_sweep_summary_free(s);
        return st;
    }
    *out = s;
    return VG_OK;
}

vg_status vg_sweep_plan_run(const vg_sweep_plan *p, vg_sweep_summary **out)
{
    if (!p || !out) return VG_FAIL(VG_EINVAL, "sweep plan: NULL argument");
    *out = NULL;
    double *grid = NULL;
    size_t nd = 0;
    vg_status st = plan_grid(p, &grid, &nd);
    if (st != VG_OK) return st;
    vg_sweep_summary *s = calloc(1, sizeof *s);
    plan_state ps = {0};
    if (!s) {
        free(grid);
        return VG_FAIL(VG_ENOMEM, "sweep plan: allocation");
    }
    if (p->hysteresis) {
        for (size_t i = 0; i < nd && st == VG_OK; ++i)
            st = run_batch(p, &ps, grid + i, 1, 0, i ? grid + i - 1 : NULL);
    } else {
        st = run_batch(p, &ps, grid, nd, 0, NULL);
    }
    free(grid);
    if (st == VG_OK) st = aggregate(&ps, s);
    for (size_t r = 0; st == VG_OK && r < p->bisect_rounds; ++r) {
        double *d = NULL;
        const size_t np = round_deltas(p, s, r, &d, &st);
        if (!np) break;
        st = run_batch(p, &ps, d, np, r + 1, NULL);
        free(d);
        if (st == VG_OK) st = aggregate(&ps, s);
    }
    return finalize(p, &ps, s, st, out);
}

/* One plan of vg_sweep_plans_run. */
typedef struct plan_job {
    const vg_sweep_plan *p;
    plan_state ps;
    vg_sweep_summary *s;
    batch_state b;
    int active;
} plan_job;

/* The prepared batches of every job as one batch: run, results back to each plan. */
static vg_status execute_jobs(const vg_sweep_plan *p0, plan_job *job, size_t n, size_t batch)
{
    size_t total = 0;
    for (size_t j = 0; j < n; ++j)
        total += job[j].b.add;
    vg_sweep_case *cases = malloc((total ? total : 1) * sizeof *cases);
    vg_sweep_result *res = malloc((total ? total : 1) * sizeof *res);
    const char **dirs = malloc((total ? total : 1) * sizeof *dirs);
    if (!cases || !res || !dirs) {
        free(cases);
        free(res);
        free(dirs);
        return VG_FAIL(VG_ENOMEM, "sweep plans: allocation");
    }
    size_t k = 0;
    for (size_t j = 0; j < n; ++j)
        for (size_t i = 0; i < job[j].b.add; ++i, ++k) {
            cases[k] = job[j].ps.cases[job[j].ps.n + i];
            dirs[k] = job[j].b.dirs[i];
        }
    vg_status st = execute(p0, cases, total, dirs, res, batch);
    k = 0;
    for (size_t j = 0; j < n; ++j)
        for (size_t i = 0; i < job[j].b.add; ++i, ++k)
            job[j].ps.res[job[j].ps.n + i] = res[k];
    free(cases);
    free(res);
    free(dirs);
    return st;
}

vg_status vg_sweep_plans_run(const vg_sweep_plan *plans, size_t n, vg_sweep_summary **out)
{
    if (!plans || !out || n == 0) return VG_FAIL(VG_EINVAL, "sweep plans: NULL argument");
    for (size_t j = 0; j < n; ++j)
        out[j] = NULL;
    plan_job *job = calloc(n, sizeof *job);
    if (!job) return VG_FAIL(VG_ENOMEM, "sweep plans: allocation");
    vg_status st = VG_OK;
    size_t rounds = 0;
    for (size_t j = 0; j < n && st == VG_OK; ++j) {
        double *grid = NULL;
        size_t nd = 0;
        job[j].p = &plans[j];
        if (plans[j].hysteresis) st = VG_FAIL(VG_EINVAL, "sweep plans: no hysteresis chains");
        if (st == VG_OK) st = plan_grid(&plans[j], &grid, &nd);
        if (st == VG_OK && !(job[j].s = calloc(1, sizeof *job[j].s)))
            st = VG_FAIL(VG_ENOMEM, "sweep plans: allocation");
        if (st == VG_OK) st = prepare_batch(&plans[j], &job[j].ps, grid, nd, NULL, &job[j].b);
        free(grid);
        job[j].active = 1;
        if (plans[j].bisect_rounds > rounds) rounds = plans[j].bisect_rounds;
    }
    /* Batch r of every plan at once: the grids, then each refinement round. */
    for (size_t r = 0; st == VG_OK; ++r) {
        st = execute_jobs(&plans[0], job, n, r);
        for (size_t j = 0; j < n; ++j) {
            finish_batch(&job[j].ps, &job[j].b, st);
            if (st == VG_OK && job[j].active) st = aggregate(&job[j].ps, job[j].s);
        }
        if (st != VG_OK || r >= rounds) break;
        size_t pending = 0;
        for (size_t j = 0; j < n && st == VG_OK; ++j) {
            double *d = NULL;
            size_t np = 0;
            if (job[j].active && r < job[j].p->bisect_rounds)
                np = round_deltas(job[j].p, job[j].s, r, &d, &st);
            job[j].active = np > 0;
            if (np && st == VG_OK) st = prepare_batch(job[j].p, &job[j].ps, d, np, NULL, &job[j].b);
            free(d);
            pending += np;
        }
        if (!pending) break;
    }
    vg_status first = st;
    for (size_t j = 0; j < n; ++j) {
        if (job[j].b.dirs) finish_batch(&job[j].ps, &job[j].b, VG_EINVAL);
        if (!job[j].s) {
            free(job[j].ps.cases);
            free(job[j].ps.res);
            continue;
        }
        vg_status sj = finalize(job[j].p, &job[j].ps, job[j].s, st, &out[j]);
        if (first == VG_OK) first = sj;
    }
    free(job);
    return first;
}

void vg_sweep_summary_free(vg_sweep_summary *s)
{
    if (!s) return;
    free(s->points);
    free(s->steady_time);
    free(s->samples);
    free(s->n_ok);
    free(s->n_steady);
    free(s->rate);
    free(s->n_rate);
    free(s->rate_kind);
    for (size_t i = 0; s->results && i < s->n_cases; ++i)
        free(s->results[i].series);
    free(s->cases);
    free(s->results);
    free(s);
}

vg_status vg_sweep_case_dir(char *buf, size_t cap, const char *dir, double delta, size_t k)
{
    char name[64];
    snprintf(name, sizeof name, "cases/d%.6f_s%zu", delta, k);
    return vg_io_join(buf, cap, dir, name);
}
