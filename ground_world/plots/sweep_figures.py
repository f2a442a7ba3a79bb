#!/usr/bin/env python3
"""The paper's Figs. 7, 8 and 9 from a sweep, as box plots over the held-out
environments, with average re-explored cells and with steps to full coverage.

usage: sweep_figures.py SWEEP_DIR   (writes SWEEP_DIR/figures/*.png and *.svg)
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402
from matplotlib.ticker import NullFormatter, ScalarFormatter  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sweep_data as sd  # noqa: E402


def grouped_boxes(groups, algorithms, series, metric, xlabel, title, out_base):
    """groups: x labels; series(alg, group) -> list of values."""
    fig, ax = plt.subplots(figsize=(min(13.0, max(7.0, 0.45 * len(groups) * len(algorithms) + 2)), 5.0))
    n = len(algorithms)
    width = 0.8 / n
    unfinished = 0
    whisker_top, everything = 0.0, []
    for i, alg in enumerate(algorithms):
        data, pos = [], []
        for g_index, g in enumerate(groups):
            vals, unf = series(alg, g)
            unfinished += unf
            if vals:
                data.append(vals)
                pos.append(g_index + (i - (n - 1) / 2) * width)
        if not data:
            continue
        bp = ax.boxplot(data, positions=pos, widths=width * 0.85, patch_artist=True,
                        manage_ticks=False, flierprops={"markersize": 3})
        for box in bp["boxes"]:
            box.set_facecolor(sd.COLOURS[alg])
            box.set_alpha(0.85)
        for med in bp["medians"]:
            med.set_color("black")
        for wk in bp["whiskers"]:
            whisker_top = max(whisker_top, max(wk.get_ydata()))
        everything += [v for vals in data for v in vals]
    ax.set_xticks(range(len(groups)))
    ax.set_xticklabels([str(g) for g in groups])
    ax.set_xlabel(xlabel)
    ax.set_ylabel(sd.LABELS[metric])
    # Runs stuck at the step limit (re-visits ~50 per cell) would squash the
    # boxes of the others: a wide range gets a log axis, with plain numbers.
    ax.grid(axis="y", alpha=0.3, which="both")
    positive = [v for v in everything if v > 0]
    if positive and max(positive) / max(1e-9, float(np.median(positive))) > 8:
        ax.set_yscale("log")
        ax.yaxis.set_major_formatter(ScalarFormatter())
        ax.yaxis.set_minor_formatter(NullFormatter())
        ticks = [t for t in (0.25, 0.5, 1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000, 5000, 10000)
                 if min(positive) / 1.5 <= t <= max(positive) * 1.5]
        ax.set_yticks(ticks)
        ax.set_ylabel(ax.get_ylabel() + ", log scale")
    elif metric == sd.REEXPLORED:
        ax.set_ylim(bottom=0)
    note = f"\n({unfinished} runs hit the step limit)" if unfinished else ""
    ax.set_title(title + note, fontsize=10)
    ax.legend(handles=[Patch(facecolor=sd.COLOURS[a], label=a) for a in algorithms],
              fontsize=8, ncol=len(algorithms), loc="upper center",
              bbox_to_anchor=(0.5, -0.14), frameon=False)
    fig.tight_layout()
    for ext in ("png", "svg"):
        fig.savefig(f"{out_base}.{ext}", dpi=130)
    plt.close(fig)


def values(rows, metric):
    return [r[metric] for r in rows], sum(1 for r in rows if not r["finished"])


def main(argv):
    if len(argv) != 2:
        sys.exit(__doc__)
    sweep_dir = argv[1]
    rows = sd.load(sweep_dir)
    fig_dir = os.path.join(sweep_dir, "figures")
    os.makedirs(fig_dir, exist_ok=True)
    n_heldout = len({r["seed"] for r in rows if r["phase"] == "heldout"})
    for metric, tag in ((sd.REEXPLORED, "reexplored"), (sd.STEPS, "steps")):
        grid, drones = sd.drone_study(rows)
        algs = [a for a in sd.ALGORITHMS if sd.select(rows, algorithm=a, phase="heldout")]
        for phase, fig_no, extra in (("heldout", 7, ""), ("heldout_mtbf", 9, ", MTBF = 3")):
            if not sd.select(rows, phase=phase):
                continue
            g = grid

            def series(alg, d, phase=phase, g=g):
                return values(sd.select(rows, phase=phase, algorithm=alg, drones=d,
                                        width=g[0], height=g[1]), metric)
            grouped_boxes(drones, algs, series, metric, "number of drones",
                          f"Fig. {fig_no}: drones vs {sd.LABELS[metric].splitlines()[0]}, "
                          f"{g[0]}x{g[1]}{extra}, {n_heldout} held-out environments",
                          os.path.join(fig_dir, f"fig{fig_no}_{tag}_vs_drones"))
        d, grids = sd.grid_study(rows)
        algs8 = [a for a in ("whrnn-src", "pso") if sd.select(rows, algorithm=a, phase="heldout")]

        def series8(alg, g):
            w, h = map(int, g.split("x"))
            return values(sd.select(rows, phase="heldout", algorithm=alg, drones=d,
                                    width=w, height=h), metric)
        grouped_boxes([f"{w}x{h}" for w, h in grids], algs8, series8, metric, "grid size",
                      f"Fig. 8: grid size vs {sd.LABELS[metric].splitlines()[0]}, {d} drones, "
                      f"{n_heldout} held-out environments",
                      os.path.join(fig_dir, f"fig8_{tag}_vs_grid"))
    sub = sd.select(rows, phase="heldout_subarea")
    if sub:
        ks = sorted({r["subarea"] for r in sub})
        drones = sorted({r["drones"] for r in sub})
        groups = [f"{d} drones, k={k}" for d in drones for k in ks]

        def series_sub(alg, g):
            dd, kk = g.split(" drones, k=")
            return values(sd.select(sub, algorithm=alg, drones=int(dd), subarea=int(kk)),
                          sd.REEXPLORED)
        grouped_boxes(groups, ["qrnn-src", "hrnn-src"], series_sub, sd.REEXPLORED,
                      "drones and subarea side k (k*k cells on both grids)",
                      "Square (qrnn-src) vs hex (hrnn-src) at equal subarea cell counts",
                      os.path.join(fig_dir, "hex_vs_square_equal_subareas"))
    print(f"figures in {fig_dir}")


if __name__ == "__main__":
    main(sys.argv)
