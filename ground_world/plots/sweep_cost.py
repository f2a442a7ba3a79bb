#!/usr/bin/env python3
"""Measured cost of a sweep, and the estimated cost of another preset from it.

usage: sweep_cost.py SWEEP_DIR [PLAN.csv ...]
  SWEEP_DIR: a sweep's output (timings.csv: wall seconds of each run, per worker)
  PLAN.csv:  `ground_world sweep --preset P --plan > P.csv`
Prints seconds per run and runs per second (per worker) by grid size and
algorithm, and for each plan the core-seconds it would need at those rates
(cells never measured fall back to the same algorithm and grid at any drone
count, then to the same grid).
"""
import csv
import os
import sys
from collections import defaultdict


def measured(sweep_dir):
    secs = defaultdict(list)
    with open(os.path.join(sweep_dir, "timings.csv")) as f:
        for r in csv.DictReader(f):
            alg, drones, grid = r["key"].split("/")[:3]
            secs[(alg, int(drones[1:]), grid)].append(float(r["seconds"]))
    return secs


def mean(v):
    return sum(v) / len(v)


def main(argv):
    if len(argv) < 2:
        sys.exit(__doc__)
    secs = measured(argv[1])
    by_grid, by_alg_grid = defaultdict(list), defaultdict(list)
    for (alg, d, g), v in secs.items():
        by_grid[g] += v
        by_alg_grid[(alg, g)] += v
    print("| grid | runs | mean s/run (one worker) | runs/s per worker |")
    print("|---|---|---|---|")
    for g in sorted(by_grid, key=lambda s: int(s.split("x")[0])):
        v = by_grid[g]
        print(f"| {g} | {len(v)} | {mean(v):.3f} | {1 / mean(v):.2f} |")
    print()
    print("| algorithm | grid | runs | mean s/run |")
    print("|---|---|---|---|")
    for (alg, g), v in sorted(by_alg_grid.items(), key=lambda kv: (int(kv[0][1].split("x")[0]), kv[0][0])):
        print(f"| {alg} | {g} | {len(v)} | {mean(v):.3f} |")
    total = sum(sum(v) for v in secs.values())
    print(f"\nmeasured: {sum(len(v) for v in secs.values())} runs, {total:.0f} worker-seconds")
    for plan in argv[2:]:
        est, missing = 0.0, 0
        with open(plan) as f:
            for r in csv.DictReader(f):
                g = f"{r['width']}x{r['height']}"
                key = (r["algorithm"], int(r["drones"]), g)
                if key in secs:
                    s = mean(secs[key])
                elif (r["algorithm"], g) in by_alg_grid:
                    s = mean(by_alg_grid[(r["algorithm"], g)])
                elif g in by_grid:
                    s = mean(by_grid[g])
                else:
                    missing += int(r["runs"])
                    continue
                est += s * int(r["runs"])
        note = f" ({missing} runs on grids never measured left out)" if missing else ""
        print(f"{os.path.basename(plan)}: {est:.0f} worker-seconds = {est / 3600:.2f} h on one "
              f"worker, {est / 7200:.2f} h on two{note}")


if __name__ == "__main__":
    main(sys.argv)
