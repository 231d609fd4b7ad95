/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Speed and memory of the MD engine: collisions and events per CPU second, peak RSS, as one CSV
 * row. */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>

#include <gsl/gsl_errno.h>

#include "vibrogas/edmd.h"

static double cpu_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void usage(void)
{
    fprintf(stderr,
            "usage: bench_edmd --particles N --nu NU --alpha A --wall periodic|sawtooth "
            "--collisions C [--lx LX] [--cell L] [--warmup W] [--sync EVENTS] [--reorder 0|1] "
            "[--seed S] [--header]\n"
            "Elastic periodic: square box. Sawtooth: L_x = 100 sigma (0.01/nu) by default, so\n"
            "that L_x/lambda_bar = 3.6 as in the paper's MD runs, L_y from N. The first W\n"
            "collisions (default C/5) are not timed.\n");
}

int main(int argc, char **argv)
{
    gsl_set_error_handler_off();
    double n = 1e4, nu = 0.01, alpha = 1.0, coll = 1e6, lx = 0, cell = 0, warm = -1, sync = 0;
    int reorder = -1;
    const char *wall = "periodic";
    unsigned long long seed = 1;
    int header = 0;
    static const struct option lo[] = {{"particles", 1, 0, 'n'},  {"nu", 1, 0, 'u'},
                                       {"alpha", 1, 0, 'a'},      {"wall", 1, 0, 'w'},
                                       {"collisions", 1, 0, 'c'}, {"lx", 1, 0, 'x'},
                                       {"cell", 1, 0, 'l'},       {"warmup", 1, 0, 'W'},
                                       {"seed", 1, 0, 's'},       {"header", 0, 0, 'H'},
                                       {"sync", 1, 0, 'S'},       {"reorder", 1, 0, 'R'},
                                       {"help", 0, 0, 'h'},       {0, 0, 0, 0}};
    int o;
    while ((o = getopt_long(argc, argv, "", lo, NULL)) != -1) {
        switch (o) {
        case 'n':
            n = atof(optarg);
            break;
        case 'u':
            nu = atof(optarg);
            break;
        case 'a':
            alpha = atof(optarg);
            break;
        case 'w':
            wall = optarg;
            break;
        case 'c':
            coll = atof(optarg);
            break;
        case 'x':
            lx = atof(optarg);
            break;
        case 'l':
            cell = atof(optarg);
            break;
        case 'W':
            warm = atof(optarg);
            break;
        case 's':
            seed = strtoull(optarg, NULL, 10);
            break;
        case 'H':
            header = 1;
            break;
        case 'S':
            sync = atof(optarg);
            break;
        case 'R':
            reorder = atoi(optarg);
            break;
        default:
            usage();
            return o == 'h' ? 0 : 2;
        }
    }
    vg_edmd_config c = vg_edmd_config_default();
    c.alpha = alpha;
    c.seed = seed;
    c.cell_size = cell;
    c.sync_events = (uint64_t)sync;
    c.reorder = reorder;
    c.n_particles = (size_t)llround(n);
    double area = c.n_particles * 3.14159265358979323846 / (4.0 * nu);
    if (!strcmp(wall, "periodic")) {
        c.wall.kind = VG_WALL_PERIODIC;
        c.lx = lx > 0 ? lx : sqrt(area);
    } else if (!strcmp(wall, "sawtooth")) {
        c.wall.kind = VG_WALL_SAWTOOTH;
        c.lx = lx > 0 ? lx : 100.0 * 0.01 / nu;
    } else {
        usage();
        return 2;
    }
    c.ly = area / c.lx;
    vg_edmd *sim;
    if (vg_edmd_new(&c, &sim) != VG_OK) {
        fprintf(stderr, "bench_edmd: %s\n", vg_errmsg());
        return 1;
    }
    uint64_t nwarm = (uint64_t)(warm >= 0 ? warm : coll / 5);
    while (vg_edmd_stats_get(sim).collisions < nwarm)
        if (vg_edmd_step(sim) != VG_OK) {
            fprintf(stderr, "bench_edmd: %s\n", vg_errmsg());
            return 1;
        }
    vg_edmd_stats s0 = vg_edmd_stats_get(sim);
    uint64_t target = s0.collisions + (uint64_t)coll;
    double t0 = cpu_seconds();
    /* Step in chunks so the loop condition costs nothing measurable. */
    for (;;) {
        for (int k = 0; k < 4096; ++k)
            if (vg_edmd_step(sim) != VG_OK) {
                fprintf(stderr, "bench_edmd: %s\n", vg_errmsg());
                return 1;
            }
        if (vg_edmd_stats_get(sim).collisions >= target) break;
    }
    double cpu = cpu_seconds() - t0;
    vg_edmd_stats s1 = vg_edmd_stats_get(sim);
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    double dc = (double)(s1.collisions - s0.collisions), de = (double)(s1.events - s0.events);
    if (header)
        printf("particles,nu,alpha,wall,collisions,events,collisions_per_s,events_per_s,peak_rss_"
               "mb,crossings,stale,other_events\n");
    const double dx = (double)(s1.crossings - s0.crossings), ds = (double)(s1.stale - s0.stale);
    printf("%zu,%.17g,%.17g,%s,%.0f,%.0f,%.6g,%.6g,%.6g,%.0f,%.0f,%.0f\n", vg_edmd_n_particles(sim),
           nu, alpha, wall, dc, de, dc / cpu, de / cpu, ru.ru_maxrss / 1024.0, dx, ds,
           de - dc - dx - ds);
    vg_edmd_free(sim);
    return 0;
}
