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


# Room below the axes for the figure legend (one row of 8 pt entries).
LEGEND_INCHES = 0.35


def draw_boxes(ax, groups, algorithms, series):
    """Side-by-side boxes of each algorithm per group on `ax`; returns
    (runs that hit the step limit, every value drawn)."""
    n = len(algorithms)
    width = 0.8 / n
    unfinished, everything = 0, []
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
        everything += [v for vals in data for v in vals]
    ax.set_xticks(range(len(groups)))
    ax.set_xticklabels([str(g) for g in groups])
    ax.grid(axis="y", alpha=0.3, which="both")
    return unfinished, everything


def scale_y(ax, metric, everything):
    """Runs stuck at the step limit (re-visits ~50 per cell) would squash the
    boxes of the others: a wide range gets a log axis, with plain numbers.
    Returns whether the axis is logarithmic."""
    positive = [v for v in everything if v > 0]
    if positive and max(positive) / max(1e-9, float(np.median(positive))) > 8:
        ax.set_yscale("log")
        ax.yaxis.set_major_formatter(ScalarFormatter())
        ax.yaxis.set_minor_formatter(NullFormatter())
        ticks = [t for t in (0.25, 0.5, 1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000, 5000, 10000)
                 if min(positive) / 1.5 <= t <= max(positive) * 1.5]
        ax.set_yticks(ticks)
        return True
    if metric == sd.REEXPLORED:
        ax.set_ylim(bottom=0)
    return False


def save(fig, out_base):
    for ext in ("png", "svg"):
        fig.savefig(f"{out_base}.{ext}", dpi=130)
    plt.close(fig)


def legend(fig, algorithms):
    fig.legend(handles=[Patch(facecolor=sd.COLOURS[a], label=a) for a in algorithms],
               fontsize=8, ncol=len(algorithms), loc="lower center", frameon=False)


def grouped_boxes(groups, algorithms, series, metric, xlabel, title, out_base):
    """groups: x labels; series(alg, group) -> (list of values, runs unfinished)."""
    fig, ax = plt.subplots(figsize=(min(13.0, max(7.0, 0.45 * len(groups) * len(algorithms) + 2)), 5.0))
    unfinished, everything = draw_boxes(ax, groups, algorithms, series)
    ax.set_xlabel(xlabel)
    log = scale_y(ax, metric, everything)
    ax.set_ylabel(sd.LABELS[metric] + (", log scale" if log else ""))
    note = f"\n({unfinished} runs hit the step limit)" if unfinished else ""
    ax.set_title(title + note, fontsize=10)
    legend(fig, algorithms)
    fig.tight_layout(rect=(0, LEGEND_INCHES / fig.get_figheight(), 1, 1))
    save(fig, out_base)


def panel_boxes(panels, groups, algorithms, series, metric, xlabel, title, out_base):
    """One small box plot per panel (shared y axis), x = groups:
    series(alg, panel, group) -> (list of values, runs unfinished)."""
    if not panels:
        return
    cols = min(4, len(panels))
    rows = (len(panels) + cols - 1) // cols
    height = 3.0 * rows + 1.2
    # At least 7 in wide so that the title fits with one or two panels.
    fig, axes = plt.subplots(rows, cols, figsize=(max(7.0, 3.2 * cols + 1), height),
                             sharey=True, squeeze=False)
    unfinished, everything = 0, []
    for ax, panel in zip(axes.flat, panels):
        unf, vals = draw_boxes(ax, groups, algorithms,
                               lambda alg, g, panel=panel: series(alg, panel, g))
        unfinished += unf
        everything += vals
        ax.set_title(str(panel), fontsize=9)
        ax.set_xlabel(xlabel, fontsize=8)
    for ax in list(axes.flat)[len(panels):]:
        ax.set_visible(False)
    log = scale_y(axes.flat[0], metric, everything)
    for r in range(rows):
        axes[r][0].set_ylabel(sd.LABELS[metric].splitlines()[0] + (" (log)" if log else ""),
                              fontsize=8)
    note = f" ({unfinished} runs hit the step limit)" if unfinished else ""
    fig.suptitle(title + note, fontsize=10)
    legend(fig, algorithms)
    fig.tight_layout(rect=(0, LEGEND_INCHES / height, 1, 1))
    save(fig, out_base)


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

        def series_sub(alg, panel, k):
            return values(sd.select(sub, algorithm=alg, drones=int(panel.split()[0]),
                                    subarea=int(k)), sd.REEXPLORED)
        panel_boxes([f"{d} drones" for d in drones], ks, ["qrnn-src", "hrnn-src"], series_sub,
                    sd.REEXPLORED, "subarea side k (k*k cells on both grids)",
                    "Square (qrnn-src) vs hex (hrnn-src) at equal subarea cell counts",
                    os.path.join(fig_dir, "hex_vs_square_equal_subareas"))
    print(f"figures in {fig_dir}")


if __name__ == "__main__":
    main(sys.argv)
