#!/usr/bin/env python3
"""The paper's claims checked on a sweep's held-out environments: medians,
inter-quartile ranges and paired tests (scipy), Holm-corrected per family.

Every comparison is paired by environment (seed). A run that hit the step
limit has no true value: its steps and re-visits at the limit are lower
bounds (right-censored). So a family's pairs are tested with the Wilcoxon
signed-rank test only when every run in it finished; otherwise with a
censoring-aware sign test (a pair counts only when its order is certain: both
finished, or the finished run is below the other's bound), and the unfinished
runs of each arm are reported as an outcome of their own. Each numbered claim
is one family: its p values are Holm-adjusted together, and verdicts use the
adjusted p.

usage: sweep_stats.py SWEEP_DIR   (writes SWEEP_DIR/claims.md and claims.json)
"""
import json
import os
import sys

import warnings

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sweep_data as sd  # noqa: E402

try:
    from scipy import stats
except ImportError:  # the report still has medians and IQRs
    stats = None

ALPHA = 0.05
warnings.filterwarnings("ignore", module="scipy")


def summary(values):
    v = np.asarray(values, dtype=float)
    if v.size == 0:
        return {"n": 0}
    q1, med, q3 = np.percentile(v, [25, 50, 75])
    return {"n": int(v.size), "median": float(med), "q1": float(q1), "q3": float(q3),
            "iqr": float(q3 - q1), "std": float(v.std(ddof=1)) if v.size > 1 else 0.0}


def holm(pvalues):
    """Holm-Bonferroni adjusted p values, in the order given (None stays None)."""
    order = sorted((p, i) for i, p in enumerate(pvalues) if p is not None)
    out = [None] * len(pvalues)
    m, running = len(order), 0.0
    for rank, (p, i) in enumerate(order):
        running = max(running, min(1.0, (m - rank) * p))
        out[i] = running
    return out


def certain_order(x, fx, y, fy):
    """-1 when a is certainly lower, 1 when b is, 0 when tied or unknown. An
    unfinished run's value is a lower bound of what it would have reached."""
    if fx and fy:
        return -1 if x < y else (1 if y < x else 0)
    if fx and x < y:
        return -1
    if fy and y < x:
        return 1
    return 0


def sign_test(a_lower, b_lower):
    n = a_lower + b_lower
    if n == 0 or stats is None:
        return None if n else 1.0
    return float(stats.binomtest(a_lower, n, 0.5).pvalue)


def paired(a_rows, b_rows, metric):
    """a vs b, paired by environment (seed). The primary test's raw p is
    'p'; the verdict is set per family by decide() from the Holm-adjusted p."""
    a = {r["seed"]: r for r in a_rows}
    b = {r["seed"]: r for r in b_rows}
    seeds = sorted(set(a) & set(b))
    x = np.array([a[s][metric] for s in seeds], dtype=float)
    y = np.array([b[s][metric] for s in seeds], dtype=float)
    fx = np.array([a[s]["finished"] for s in seeds], dtype=bool)
    fy = np.array([b[s]["finished"] for s in seeds], dtype=bool)
    orders = [certain_order(x[i], fx[i], y[i], fy[i]) for i in range(len(seeds))]
    both = fx & fy
    out = {"a": summary(x), "b": summary(y), "pairs": len(seeds),
           "a_lower_in": int((x < y).sum()),
           "a_unfinished": int((~fx).sum()), "b_unfinished": int((~fy).sum()),
           "both_finished": int(both.sum()),
           "a_certainly_lower": orders.count(-1), "b_certainly_lower": orders.count(1),
           "p_wilcoxon": None, "p_sign": None}
    xb, yb = x[both], y[both]
    if xb.size and stats is not None and np.any(xb != yb):
        out["p_wilcoxon"] = float(stats.wilcoxon(xb, yb).pvalue)
    elif xb.size:
        out["p_wilcoxon"] = 1.0 if np.all(xb == yb) else None
    out["p_sign"] = sign_test(out["a_certainly_lower"], out["b_certainly_lower"])
    censored = out["a_unfinished"] + out["b_unfinished"] > 0
    out["test"] = "sign (censored)" if censored else "Wilcoxon"
    out["p"] = out["p_sign"] if censored else out["p_wilcoxon"]
    out["median_diff"] = float(np.median(x - y)) if len(seeds) else 0.0
    return out


def decide(records):
    """Holm-adjusts a family's primary p values and sets each verdict."""
    for r, adjusted in zip(records, holm([r["p"] for r in records])):
        r["p_holm"] = adjusted
        if adjusted is None or adjusted >= ALPHA:
            r["verdict"] = "n.s."
        elif r["test"] == "Wilcoxon":
            d = r["median_diff"]
            a_lower = d < 0 or (d == 0 and r["a_lower_in"] > r["pairs"] / 2)
            r["verdict"] = "a lower" if a_lower else "b lower"
        else:
            r["verdict"] = ("a lower" if r["a_certainly_lower"] > r["b_certainly_lower"]
                            else "b lower")
    return records


def fmt(s):
    if not s.get("n"):
        return "-"
    return f"{s['median']:.3f} [{s['q1']:.3f}, {s['q3']:.3f}]"


def fmt_p(p):
    return "-" if p is None else (f"{p:.2g}" if p >= 1e-4 else "<1e-4")


def table(title, claim_a, claim_b, rows_of, groups, metric, expect="a lower", header="group"):
    """rows_of(alg, group) -> held-out rows. One family: Holm over its rows.
    Returns (markdown, records, tally)."""
    lines = [f"#### {title}", "",
             f"| {header} | {claim_a} median [IQR] | {claim_b} median [IQR] | {claim_a} lower in | "
             f"unfinished ({claim_a} / {claim_b}) | test | p | Holm p | agrees |",
             "|---|---|---|---|---|---|---|---|---|"]
    recs = []
    for g in groups:
        r = paired(rows_of(claim_a, g), rows_of(claim_b, g), metric)
        if r["pairs"]:
            recs.append({"group": str(g), "a": claim_a, "b": claim_b, **r})
    tally = {"agree": 0, "disagree": 0, "n.s.": 0}
    for r in decide(recs):
        verdict = ("yes" if r["verdict"] == expect else "n.s." if r["verdict"] == "n.s." else "**no**")
        tally["agree" if verdict == "yes" else "n.s." if verdict == "n.s." else "disagree"] += 1
        lower = (f"{r['a_lower_in']}/{r['pairs']}" if r["test"] == "Wilcoxon" else
                 f"{r['a_certainly_lower']}-{r['b_certainly_lower']} certain")
        lines.append(f"| {r['group']} | {fmt(r['a'])} | {fmt(r['b'])} | {lower} | "
                     f"{r['a_unfinished']} / {r['b_unfinished']} | {r['test']} | "
                     f"{fmt_p(r['p'])} | {fmt_p(r['p_holm'])} | {verdict} |")
    lines += ["", f"Tally: {tally['agree']} agree, {tally['disagree']} disagree, "
              f"{tally['n.s.']} not significant (Holm-adjusted p >= {ALPHA}).", ""]
    return "\n".join(lines), recs, tally


def variance_table(rows_of, groups, header):
    lines = ["#### Variance: whrnn-src vs pso (IQR and standard deviation; Brown-Forsythe test)", "",
             f"| {header} | whrnn-src IQR | pso IQR | whrnn-src std | pso std | Brown-Forsythe p | lower variance |",
             "|---|---|---|---|---|---|---|"]
    recs = []
    for g in groups:
        a = [r[sd.REEXPLORED] for r in rows_of("whrnn-src", g)]
        b = [r[sd.REEXPLORED] for r in rows_of("pso", g)]
        if not a or not b:
            continue
        p = float(stats.levene(a, b, center="median").pvalue) if stats is not None else None
        recs.append({"group": str(g), "whrnn": summary(a), "pso": summary(b), "p": p})
    for r, adjusted in zip(recs, holm([r["p"] for r in recs])):
        r["p_holm"] = adjusted
        sa, sb = r["whrnn"], r["pso"]
        who = "whrnn-src" if sa["std"] < sb["std"] else "pso"
        significant = adjusted is not None and adjusted < ALPHA
        lines.append(f"| {r['group']} | {sa['iqr']:.3f} | {sb['iqr']:.3f} | {sa['std']:.3f} | "
                     f"{sb['std']:.3f} | {fmt_p(r['p'])} (Holm {fmt_p(adjusted)}) | "
                     f"{who}{'' if significant else ' (n.s.)'} |")
    return "\n".join(lines + [""]), recs


def ordering(rows, phase, grid, drones):
    lines = [f"#### Ordering of medians ({phase})", "", "| drones | lowest → highest median re-explored |",
             "|---|---|"]
    for d in drones:
        meds = []
        for a in sd.ALGORITHMS:
            v = [r[sd.REEXPLORED] for r in sd.select(rows, phase=phase, algorithm=a, drones=d,
                                                    width=grid[0], height=grid[1])]
            if v:
                meds.append((float(np.median(v)), a))
        lines.append(f"| {d} | " + " < ".join(f"{a} ({m:.2f})" for m, a in sorted(meds)) + " |")
    return "\n".join(lines + [""])


def main(argv):
    if len(argv) != 2:
        sys.exit(__doc__)
    sweep_dir = argv[1]
    rows = sd.load(sweep_dir)
    grid, drones = sd.drone_study(rows)
    d50, grids = sd.grid_study(rows)
    out = [f"# Claims checked on `{sweep_dir}`", "",
           "Average re-explored cells = redundant_visits / free_cells (re-visits per free cell). "
           "Held-out environments only; every comparison is paired by environment (seed). "
           "When every run of a comparison finished: Wilcoxon signed-rank test (two-sided). "
           "When some hit the step limit: their values are lower bounds, so a censoring-aware "
           "sign test over the pairs whose order is certain (the 'certain' counts), and the "
           "unfinished runs per arm are given. Each numbered claim is one family; its p values "
           "are Holm-adjusted together and the verdict uses the adjusted p. Cells: median "
           "[Q1, Q3].", ""]
    record = {}

    def on_grid(phase):
        return lambda alg, d: sd.select(rows, phase=phase, algorithm=alg, drones=d,
                                        width=grid[0], height=grid[1])

    sections = [
        ("1. whrnn-src re-explores fewer cells than pso at every drone count "
         f"({grid[0]}x{grid[1]})", "whrnn-src", "pso", on_grid("heldout"), drones, sd.REEXPLORED),
        ("1b. ... and steps to full coverage", "whrnn-src", "pso", on_grid("heldout"), drones, sd.STEPS),
        ("2a. hex beats square at the paper's sizes: hrnn-src (hex) vs qrnn-src (square), each "
         "with its chosen parameters", "hrnn-src", "qrnn-src", on_grid("heldout"), drones, sd.REEXPLORED),
        ("3. short-range communication helps: qrnn-src vs qrnn", "qrnn-src", "qrnn",
         on_grid("heldout"), drones, sd.REEXPLORED),
        ("4. the weighting helps: whrnn-src vs hrnn-src", "whrnn-src", "hrnn-src",
         on_grid("heldout"), drones, sd.REEXPLORED),
        ("6. the ordering survives MTBF = 3: whrnn-src vs pso with failures", "whrnn-src", "pso",
         on_grid("heldout_mtbf"), drones, sd.REEXPLORED),
    ]
    for title, a, b, rows_of, groups, metric in sections:
        md, recs, tally = table(title, a, b, rows_of, groups, metric, header="drones")
        out.append(md)
        record[title] = {"rows": recs, "tally": tally}

    sub = sd.select(rows, phase="heldout_subarea")
    if sub:
        groups = [(d, k) for d in sorted({r["drones"] for r in sub})
                  for k in sorted({r["subarea"] for r in sub})]
        md, recs, tally = table(
            "2b. hex vs square at equal subarea cell counts (k×k cells on both grids; best "
            "parameters for that k)", "hrnn-src", "qrnn-src",
            lambda alg, g: sd.select(sub, algorithm=alg, drones=g[0], subarea=g[1]),
            groups, sd.REEXPLORED, header="(drones, k)")
        out.append(md)
        record["2b"] = {"rows": recs, "tally": tally}

    md, recs = variance_table(on_grid("heldout"), drones, "drones")
    out.append("### 5. Lower variance than pso\n\n" + md)
    record["5"] = recs
    if grids:
        def on_size(alg, g):
            return sd.select(rows, phase="heldout", algorithm=alg, drones=d50, width=g[0], height=g[1])
        grids = [f"{w}x{h}" for w, h in grids]

        def on_size(alg, g):
            w, h = map(int, g.split("x"))
            return sd.select(rows, phase="heldout", algorithm=alg, drones=d50, width=w, height=h)
        md, recs = variance_table(on_size, grids, "grid")
        out.append(md)
        record["5 grid"] = recs
        md, recs, tally = table(f"7. the trend with grid size at {d50} drones: whrnn-src vs pso",
                                "whrnn-src", "pso", on_size, grids, sd.REEXPLORED, header="grid")
        out.append(md)
        record["7"] = {"rows": recs, "tally": tally}
        if stats is not None:
            lines = ["Spearman correlation of grid cells with re-explored cells (held out):", ""]
            for a in ("whrnn-src", "pso"):
                pts = [(r["width"] * r["height"], r[sd.REEXPLORED]) for g in grids
                       for r in on_size(a, g)]
                if len(pts) > 2:
                    rho, p = stats.spearmanr([x for x, _ in pts], [y for _, y in pts])
                    lines.append(f"- {a}: rho = {rho:.2f}, p = {fmt_p(float(p))}")
            out.append("\n".join(lines + [""]))
    lines = ["#### Held-out runs that hit the step limit (not finished)", "",
             "| phase | algorithm | " + " | ".join(f"{d} drones" for d in drones) + " |",
             "|---|---|" + "---|" * len(drones)]
    for phase in ("heldout", "heldout_mtbf"):
        for a in sd.ALGORITHMS:
            cells = []
            for d in drones:
                rs = sd.select(rows, phase=phase, algorithm=a, drones=d, width=grid[0], height=grid[1])
                cells.append(f"{sum(1 for r in rs if not r['finished'])}/{len(rs)}" if rs else "-")
            if any(c != "-" for c in cells):
                lines.append(f"| {phase} | {a} | " + " | ".join(cells) + " |")
    out.append("\n".join(lines + [""]))
    out.append(ordering(rows, "heldout", grid, drones))
    if sd.select(rows, phase="heldout_mtbf"):
        out.append(ordering(rows, "heldout_mtbf", grid, drones))
    with open(os.path.join(sweep_dir, "claims.md"), "w") as f:
        f.write("\n".join(out))
    with open(os.path.join(sweep_dir, "claims.json"), "w") as f:
        json.dump(record, f, indent=1)
    print(f"claims in {os.path.join(sweep_dir, 'claims.md')}")


if __name__ == "__main__":
    main(sys.argv)
