/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Field sampler: densities, temperatures and velocities of constructed snapshots; CSV; restore. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vg_test.h"
#include "vibrogas/sample.h"

int main(void)
{
    gsl_set_error_handler_off();
    vg_sample *s = NULL;
    vg_sample_config bad = {0, 3, 1.0, 1.0, 1.0, 0.0};
    vg_test_int(vg_sample_new(&bad, &s), VG_EINVAL, "empty grid rejected");
    vg_test(s == NULL, "no sampler on failure");
    bad.mx = 4;
    bad.lx = -1;
    vg_test_int(vg_sample_new(&bad, &s), VG_EINVAL, "negative box rejected");

    /* 4 x 3 bins on a 2.0 x 1.5 box (bins 0.5 x 0.5). Bin b gets (b + 1) particles per
     * snapshot, so n/n_bar = (b + 1) / mean(b + 1) = (b + 1) / 6.5. In every bin, the
     * particles have v = u + (+-a, +-c) with u = (0.2 b, -0.1), so T_x = m a^2,
     * T_y = m c^2 exactly (the +- pattern is balanced with an even count per bin by
     * sampling each particle twice with opposite signs). */
    vg_sample_config cfg = {4, 3, 2.0, 1.5, 1.7, 0.0};
    vg_test_int(vg_sample_new(&cfg, &s), VG_OK, "sampler created");
    const double a = 0.3, c = 0.45;
    double x[200], y[200], vx[200], vy[200];
    for (int snap = 0; snap < 3; ++snap) {
        size_t n = 0;
        for (size_t b = 0; b < 12; ++b) {
            double cx = (b % 4 + 0.5) * 0.5, cy = (b / 4 + 0.5) * 0.5;
            for (size_t k = 0; k < b + 1; ++k)
                for (int sg = -1; sg <= 1; sg += 2) {
                    x[n] = cx + 0.2 * (double)sg * 0.5 * 0.5;
                    y[n] = cy - 0.1 * 0.5;
                    vx[n] = 0.2 * (double)b + sg * a;
                    vy[n] = -0.1 - sg * c;
                    n++;
                }
        }
        vg_sample_add(s, n, x, y, vx, vy);
    }
    vg_test_int((long long)vg_sample_snapshots(s), 3, "three snapshots");
    double nn[12], T[12], Tx[12], Ty[12], ux[12], uy[12];
    vg_fields f = {nn, T, Tx, Ty, ux, uy};
    vg_test_int(vg_sample_fields(s, &f), VG_OK, "fields computed");
    int okn = 1, okt = 1, oku = 1;
    for (size_t b = 0; b < 12; ++b) {
        okn &= fabs(nn[b] - (b + 1) / 6.5) < 1e-14;
        okt &= fabs(Tx[b] - 1.7 * a * a) < 1e-12 && fabs(Ty[b] - 1.7 * c * c) < 1e-12 &&
               fabs(T[b] - 0.5 * 1.7 * (a * a + c * c)) < 1e-12;
        oku &= fabs(ux[b] - 0.2 * (double)b) < 1e-13 && fabs(uy[b] + 0.1) < 1e-13;
    }
    vg_test(okn, "n/n_bar = (b+1)/6.5 in every bin");
    vg_test(okt, "T_x = m a^2, T_y = m c^2, T = (T_x + T_y)/2 in every bin");
    vg_test(oku, "mean velocity in every bin");

    /* Edge positions go to edge bins; NaN goes to bin 0 rather than out of bounds. */
    vg_sample *e = NULL;
    vg_sample_config ec = {2, 2, 1.0, 1.0, 1.0, 0.0};
    vg_sample_new(&ec, &e);
    double ex[3] = {1.0, 0.0, NAN}, ey[3] = {1.0, -1e-300, 0.5}, ev[3] = {0, 0, 0};
    vg_sample_add(e, 3, ex, ey, ev, ev);
    double cnt[4];
    vg_sample_counts(e, cnt);
    vg_test(cnt[3] == 1 && cnt[0] == 1 && cnt[2] == 1, "edge and NaN positions are clamped");
    vg_sample_free(e);

    /* Wall margin (MD disks: centres stay sigma/2 from every wall). Centres uniformly on a fine
     * lattice filling only [m, lx - m] x [m, ly - m] must give the same density in edge and
     * interior bins, n/n_bar = lx ly / ((lx - 2m)(ly - 2m)) with n_bar = N/(lx ly). Box
     * 3 x 2, 6 x 4 bins of 0.5, margin 0.125; lattice pitch 0.0125 divides every edge. */
    {
        vg_sample_config mc = {6, 4, 3.0, 2.0, 1.0, 0.125};
        vg_sample *ms = NULL;
        vg_test_int(vg_sample_new(&mc, &ms), VG_OK, "sampler with a wall margin");
        const double h = 0.0125;
        const size_t nxl = (size_t)((3.0 - 0.25) / h + 0.5), nyl = (size_t)((2.0 - 0.25) / h + 0.5);
        size_t nl = nxl * nyl;
        double *lx_ = malloc(4 * nl * sizeof *lx_);
        double *ly_ = lx_ + nl, *lvx = ly_ + nl, *lvy = lvx + nl;
        for (size_t i = 0; i < nxl; ++i)
            for (size_t k = 0; k < nyl; ++k) {
                lx_[i * nyl + k] = 0.125 + (i + 0.5) * h;
                ly_[i * nyl + k] = 0.125 + (k + 0.5) * h;
                lvx[i * nyl + k] = lvy[i * nyl + k] = 0.0;
            }
        vg_sample_add(ms, nl, lx_, ly_, lvx, lvy);
        double mn[24];
        vg_fields mf = {mn, NULL, NULL, NULL, NULL, NULL};
        vg_sample_fields(ms, &mf);
        const double want = 3.0 * 2.0 / (2.75 * 1.75);
        double worst = 0;
        for (int b = 0; b < 24; ++b)
            worst = fmax(worst, fabs(mn[b] / want - 1));
        vg_test(worst < 1e-12,
                "uniform centres: same n/n_bar in edge and interior bins (worst %.1e)", worst);
        mc.margin = 1.0;
        vg_sample *bad2 = NULL;
        vg_test_int(vg_sample_new(&mc, &bad2), VG_EINVAL,
                    "margin wider than half the box rejected");
        free(lx_);
        vg_sample_free(ms);
    }

    /* CSV: header + 12 rows; raw state restores bit for bit. */
    const char *dir = vg_test_tmpdir("sample");
    char path[4200];
    snprintf(path, sizeof path, "%s/fields.csv", dir);
    vg_test_int(vg_sample_write_csv(s, path, 1.0, 1.0), VG_OK, "fields.csv written");
    FILE *fp = fopen(path, "r");
    char line[512];
    int rows = 0, header_ok = 0;
    if (fp) {
        if (fgets(line, sizeof line, fp)) header_ok = strcmp(line, "x,y,n,T,Tx,Ty,ux,uy\n") == 0;
        while (fgets(line, sizeof line, fp))
            rows++;
        fclose(fp);
    }
    vg_test(header_ok, "fields.csv header");
    vg_test_int(rows, 12, "one row per bin");
    size_t len;
    const double *raw = vg_sample_raw(s, &len);
    double *copy = malloc(len * sizeof *copy);
    memcpy(copy, raw, len * sizeof *copy);
    vg_sample *r = NULL;
    vg_sample_new(&cfg, &r);
    vg_test_int(vg_sample_restore(r, copy, len - 1, 3), VG_EFORMAT, "wrong raw length rejected");
    vg_test_int(vg_sample_restore(r, copy, len, 3), VG_OK, "raw state restored");
    double nn2[12];
    vg_fields f2 = {nn2, NULL, NULL, NULL, NULL, NULL};
    vg_sample_fields(r, &f2);
    vg_test(memcmp(nn, nn2, sizeof nn) == 0, "restored sampler gives identical fields");
    free(copy);
    vg_sample_reset(r);
    vg_test_int(vg_sample_fields(r, &f2), VG_ESTATE, "no fields before any snapshot");
    vg_sample_free(r);
    vg_sample_free(s);

    /* Time series. */
    vg_series *ts = NULL;
    vg_test_int(vg_series_new(&ts), VG_OK, "series created");
    for (int i = 0; i < 1000; ++i) {
        vg_series_row row = {0.5 * i, 100.0 - i, 1.25, 1.0, (uint64_t)i * 7};
        vg_series_append(ts, &row);
    }
    vg_test_int((long long)vg_series_length(ts), 1000, "series keeps every row");
    vg_test_abs(vg_series_at(ts, 999)->t, 499.5, 0, "row content kept across growth");
    snprintf(path, sizeof path, "%s/timeseries.csv", dir);
    vg_test_int(vg_series_write_csv(ts, path), VG_OK, "timeseries.csv written");
    fp = fopen(path, "r");
    header_ok = 0;
    if (fp) {
        if (fgets(line, sizeof line, fp))
            header_ok = strcmp(line, "t,kinetic_energy,wall_power,dissipation,collisions\n") == 0;
        fclose(fp);
    }
    vg_test(header_ok, "timeseries.csv header");
    vg_series_free(ts);
    return vg_test_summary("test_sample");
}
