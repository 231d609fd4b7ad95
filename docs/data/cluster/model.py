#!/usr/bin/env python3
"""Scaling model of distributed sweeps (docs/cluster.md).

Case costs are the measured CPU seconds of the DSMC `paper --full` series (docs/data/full/
dsmc_*_cases.csv: 7 series, the grid and the bisection cases of each). An atlas of
NPOINT points is modelled as NPOINT copies of these series' cost sets, each point a coarse
batch (its grid cases) followed by ROUNDS bisection batches (its last cases, POINTS_R Delta
values x SEEDS seeds each). Rank 0 hands cases out longest first to the P - 1 other ranks
(list scheduling: the next case to the first free rank). Efficiency = total CPU / (P x wall).

  model.py [NPOINT [SEED_FACTOR [P ...]]]
SEED_FACTOR (default 1) multiplies the seeds of every batch (the --full series have 2).
Three schedules: 'points in turn' (the batches of one point, then the next point's),
'points together' (every point's batch r at once) and 'pipelined' (a point's next round as
soon as its own previous round is done, all points' cases in one queue)."""
import csv, glob, heapq, os, sys

here = os.path.dirname(os.path.abspath(__file__))
series = []
for f in sorted(glob.glob(os.path.join(here, "..", "full", "dsmc_*_cases.csv"))):
    c = [float(r["cpu_seconds"]) for r in csv.DictReader(open(f))]
    if c:
        series.append(c)

SEEDS, POINTS_R, ROUNDS = 2, 2, 1  # the --full series: 2 seeds, one round of 2 points


def split(costs):
    """A series' cases as batches: the grid, then the bisection rounds (POINTS_R x SEEDS each)."""
    tail = POINTS_R * SEEDS * ROUNDS
    grid = costs[:-tail] if len(costs) > tail else costs
    rounds = [costs[len(grid) + r * POINTS_R * SEEDS:len(grid) + (r + 1) * POINTS_R * SEEDS]
              for r in range(ROUNDS)]
    return [grid] + [b for b in rounds if b]


def makespan(costs, workers):
    """Longest first onto the first free of `workers` ranks."""
    free = [0.0] * workers
    for c in sorted(costs, reverse=True):
        t = heapq.heappop(free)
        heapq.heappush(free, t + c)
    return max(free)


def pipelined(points, workers):
    """Each point's round r is ready as soon as its round r - 1 is done; ready cases longest
    first onto the first free rank (event simulation)."""
    import itertools
    ready = []  # (-cost, seq, point, round)
    seq = itertools.count()
    left = {}  # (point, round) -> cases not finished
    for j, pt in enumerate(points):
        for c in pt[0]:
            heapq.heappush(ready, (-c, next(seq), j, 0))
        for r, b in enumerate(pt):
            left[(j, r)] = len(b)
    running = []  # (end time, point, round)
    free, t, end = workers, 0.0, 0.0
    while ready or running:
        while free and ready:
            c, _, j, r = heapq.heappop(ready)
            heapq.heappush(running, (t - c, j, r))
            free -= 1
        t, j, r = heapq.heappop(running)
        end = max(end, t)
        free += 1
        left[(j, r)] -= 1
        if left[(j, r)] == 0 and r + 1 < len(points[j]):
            for c in points[j][r + 1]:
                heapq.heappush(ready, (-c, next(seq), j, r + 1))
    return end


def model(npoint, p, factor=1):
    points = [[b * factor for b in split(series[i % len(series)])] for i in range(npoint)]
    total = sum(sum(sum(b) for b in pt) for pt in points)
    w = max(p - 1, 1)
    turn = sum(makespan(b, w) for pt in points for b in pt)
    together = sum(makespan([c for pt in points for c in (pt[r] if r < len(pt) else [])], w)
                   for r in range(max(len(pt) for pt in points)))
    pipe = pipelined(points, w)
    return total, total / (p * turn), total / (p * together), total / (p * pipe)


if __name__ == "__main__":
    npoint = int(sys.argv[1]) if len(sys.argv) > 1 else 100
    factor = int(sys.argv[2]) if len(sys.argv) > 2 else 1
    ps = [int(x) for x in sys.argv[3:]] or [2, 3, 16, 64, 256, 1024]
    n_cases = factor * sum(len(series[i % len(series)]) for i in range(npoint))
    print(f"{npoint} points, {n_cases} cases; case CPU s: min {min(min(s) for s in series):.1f}, "
          f"max {max(max(s) for s in series):.1f}")
    print("ranks,efficiency_points_in_turn,efficiency_points_together,efficiency_pipelined")
    for p in ps:
        total, e1, e2, e3 = model(npoint, p, factor)
        print(f"{p},{e1:.3f},{e2:.3f},{e3:.3f}")
