#!/usr/bin/env python3
"""The default decision rule against the paper's literal one, per algorithm.

For every RNN algorithm, drone count and seed, runs `ground_world run --json`
twice on the same map: with the defaults (the timestamp mechanism) and as the
defaults were before it was every RNN variant's: decision_delay=false and the
old step limit, 50 x free cells / drones (at least 100). Prints a Markdown
table of medians and of the runs that hit the step limit.

  tests/bench/decision_rule_table.py build/ground_world/ground_world \
      [--size 40] [--drones 10,25,50] [--seeds 10] [--jobs 2]
"""
import argparse
import json
import statistics
import subprocess
from concurrent.futures import ThreadPoolExecutor

ALGORITHMS = ["qrnn", "qrnn-src", "hrnn-src", "whrnn-src"]


def run(binary, algorithm, size, drones, seed, extra):
    cmd = [binary, "run", "--algorithm", algorithm, "--width", str(size), "--height",
           str(size), "--drones", str(drones), "--seed", str(seed), "--json"] + extra
    return json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)


def pair(binary, algorithm, size, drones, seed):
    new = run(binary, algorithm, size, drones, seed, [])
    old_limit = max(100, 50 * new["free_cells"] // drones)
    old = run(binary, algorithm, size, drones, seed,
              ["--set", "decision_delay=false", "--max-steps", str(old_limit)])
    return old, new


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("ground_world")
    ap.add_argument("--size", type=int, default=40)
    ap.add_argument("--drones", default="10,25,50")
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--jobs", type=int, default=2)
    a = ap.parse_args()
    counts = [int(d) for d in a.drones.split(",")]
    cells = [(alg, d, s) for alg in ALGORITHMS for d in counts for s in range(1, a.seeds + 1)]
    with ThreadPoolExecutor(a.jobs) as pool:
        results = list(pool.map(lambda c: pair(a.ground_world, c[0], a.size, c[1], c[2]), cells))
    print(f"{a.size}x{a.size}, seeds 1-{a.seeds}, medians; unfinished: runs at the step limit")
    print()
    print("| algorithm | drones | re-explored, literal | re-explored, default | steps, literal "
          "| steps, default | unfinished, literal | unfinished, default |")
    print("|---|---|---|---|---|---|---|---|")
    for alg in ALGORITHMS:
        for d in counts:
            rows = [r for c, r in zip(cells, results) if c[0] == alg and c[1] == d]
            med = lambda k, i: statistics.median(r[i][k] for r in rows)
            unf = lambda i: sum(not r[i]["finished"] for r in rows)
            same = all(r[0]["trajectory_hash"] == r[1]["trajectory_hash"] for r in rows)
            note = " (identical runs)" if same else ""
            print(f"| `{alg}`{note} | {d} | {med('reexplored_per_cell', 0):.3f} | "
                  f"{med('reexplored_per_cell', 1):.3f} | {med('steps', 0):g} | "
                  f"{med('steps', 1):g} | {unf(0)} | {unf(1)} |")


if __name__ == "__main__":
    main()
