#!/usr/bin/env python3
"""Map picture of one run, as the paper's Figs. 5 and 6: obstacles, visited and
unvisited cells, each cell's visit count, subarea borders. Square cells are
squares; hex cells are real flat-topped hexagons (odd-q offset layout).

usage: render_map.py MAP.json OUT.png [OUT.svg ...]
The JSON is written by `ground_world run --render` (ground_world/src/sweep/map_render.cc).
"""
import json
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import LineCollection, PatchCollection  # noqa: E402
from matplotlib.patches import Patch, Rectangle, RegularPolygon  # noqa: E402

HEX_R = 1.0 / math.sqrt(3.0)  # circumradius: adjacent centres are 1 apart
MAX_LABELLED_CELLS = 3600


def cell_patch(kind, x, y):
    if kind == "hex":
        return RegularPolygon((x, y), numVertices=6, radius=HEX_R, orientation=math.pi / 6)
    return Rectangle((x - 0.5, y - 0.5), 1.0, 1.0)


def subarea_borders(m):
    """Segments between neighbouring cells of different subareas."""
    w, h = m["width"], m["height"]
    cx, cy, sub = m["centre_x"], m["centre_y"], m["subarea_of"]
    side = HEX_R if m["grid"] == "hex" else 1.0
    segs = []
    for y in range(h):
        for x in range(w):
            a = y * w + x
            for dy in (0, 1):
                for dx in (-1, 0, 1):
                    nx, ny = x + dx, y + dy
                    if (dy == 0 and dx <= 0) or not (0 <= nx < w and 0 <= ny < h):
                        continue
                    b = ny * w + nx
                    ex, ey = cx[b] - cx[a], cy[b] - cy[a]
                    d = math.hypot(ex, ey)
                    if d > 1.01 or sub[a] == sub[b]:
                        continue
                    mx, my = (cx[a] + cx[b]) / 2, (cy[a] + cy[b]) / 2
                    px, py = -ey / d * side / 2, ex / d * side / 2
                    segs.append([(mx - px, my - py), (mx + px, my + py)])
    return segs


def draw(m, outputs):
    kind, w, h = m["grid"], m["width"], m["height"]
    cx, cy = m["centre_x"], m["centre_y"]
    visits, obstacle = m["visits"], m["obstacle"]
    n = w * h
    span_x = max(cx) - min(cx) + 1.2
    span_y = max(cy) - min(cy) + 1.2
    scale = min(0.42, 30.0 / max(span_x, span_y))
    fig, ax = plt.subplots(figsize=(max(6.0, span_x * scale + 1.0), max(5.0, span_y * scale + 1.6)))
    vmax = max([v for v, o in zip(visits, obstacle) if not o] + [2])
    cmap = plt.get_cmap("YlOrRd")
    patches, faces, edges, widths = [], [], [], []
    for c in range(n):
        patches.append(cell_patch(kind, cx[c], cy[c]))
        if obstacle[c]:
            faces.append("black"), edges.append("black"), widths.append(0.4)
        elif visits[c] == 0:
            faces.append("white"), edges.append("green"), widths.append(1.2)
        else:
            faces.append(cmap(0.15 + 0.75 * (visits[c] - 1) / max(1, vmax - 1)))
            edges.append("red"), widths.append(0.6)
    ax.add_collection(PatchCollection(patches, facecolors=faces, edgecolors=edges, linewidths=widths))
    ax.add_collection(LineCollection(subarea_borders(m), colors="#0047ff", linewidths=2.6, zorder=3))
    if n <= MAX_LABELLED_CELLS:
        size = max(3.0, min(9.0, scale * 22))
        for c in range(n):
            if not obstacle[c]:
                dark = visits[c] > 1 and (visits[c] - 1) / max(1, vmax - 1) > 0.55
                ax.text(cx[c], cy[c], str(visits[c]), ha="center", va="center", fontsize=size,
                        color="white" if dark else ("#999999" if visits[c] == 0 else "black"), zorder=4)
    ax.set_xlim(min(cx) - 0.7, max(cx) + 0.7)
    ax.set_ylim(max(cy) + 0.7, min(cy) - 0.7)  # row 0 (North) at the top
    ax.set_aspect("equal")
    ax.set_xticks([]), ax.set_yticks([])
    status = (f"full coverage in {m['steps']} steps" if m["finished"]
              else f"stopped at step {m['steps']}, {m['unvisited_cells']} cells unvisited")
    ax.set_title(f"{m['algorithm']} on a {w}x{h} {kind} grid (subareas {m['subarea']}x{m['subarea']}), "
                 f"{m['drones']} drones, seed {m['seed']}\n{status}; "
                 f"{m['redundant_visits']} re-visits over {m['free_cells']} free cells", fontsize=10)
    ax.legend(handles=[Patch(facecolor="black", label="obstacle"),
                       Patch(facecolor=cmap(0.4), edgecolor="red", label="visited (number: visits)"),
                       Patch(facecolor="white", edgecolor="green", label="unvisited"),
                       Patch(facecolor="white", edgecolor="#0047ff", linewidth=2, label="subarea border")],
              loc="upper center", bbox_to_anchor=(0.5, -0.01), ncol=4, fontsize=8, frameon=False)
    fig.tight_layout()
    for out in outputs:
        fig.savefig(out, dpi=150)
    plt.close(fig)


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    with open(argv[1]) as f:
        m = json.load(f)
    draw(m, argv[2:])


if __name__ == "__main__":
    main(sys.argv)
