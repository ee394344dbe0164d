#!/usr/bin/env python3
"""The paper's maze statements on generated mazes: from the store of configs/sweeps/maze_families.toml,
the fraction of mazes on which each claim holds, per family and annealing clock, with a 95% Wilson
interval, and the fraction on which the whole Fig. 5 story (M1 for every agent, M2, M3, M4, M5) holds.
Writes a Markdown table to stdout and a figure (bars with intervals) to the given path.

    PYTHONPATH=build/python /usr/bin/python3 scripts/maze_families.py results/sweeps/maze_families.sqlite \
        docs/figures/maze_families.svg
"""
import math
import sys

import soc

CLAIMS = ["M1", "M2", "M3", "M4", "M5"]


def wilson(k, n, z=1.96):
    if n == 0:
        return float("nan"), float("nan")
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return c - h, c + h


def main(store, figure=None):
    s = soc.open_sweep(store)
    cells = s.cells[s.cells["done"] == 1][["cell", "maze.family", "agents.\"annealed-0.05\".clock"]]
    cells = cells.rename(columns={"maze.family": "family", "agents.\"annealed-0.05\".clock": "clock"})
    claims = s.claims.merge(cells, on="cell")
    claims["base"] = claims["id"].str.replace(r"\[.*\]$", "", regex=True)
    claims["holds"] = claims["pass"] == "true"
    # M1 holds for a maze when it holds for every agent.
    per_maze = claims.groupby(["cell", "family", "clock", "base"])["holds"].all().unstack("base")
    per_maze["story"] = per_maze[CLAIMS].all(axis=1)
    rows = []
    for (family, clock), g in per_maze.groupby(["family", "clock"]):
        row = {"family": family, "clock": clock, "mazes": len(g)}
        for c in CLAIMS + ["story"]:
            k = int(g[c].sum())
            lo, hi = wilson(k, len(g))
            row[c] = (k / len(g), lo, hi)
        rows.append(row)
    print("| family | clock | mazes | " + " | ".join(CLAIMS) + " | the whole story |")
    print("|---|---|---|" + "---|" * (len(CLAIMS) + 1))
    for r in rows:
        cells_text = [f"{100 * r[c][0]:.0f}% ({100 * r[c][1]:.0f}-{100 * r[c][2]:.0f})" for c in CLAIMS + ["story"]]
        print(f"| {r['family']} | {r['clock']} | {r['mazes']} | " + " | ".join(cells_text) + " |")
    if figure:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, axes = plt.subplots(1, len(rows), figsize=(3.2 * len(rows), 3.6), sharey=True)
        for ax, r in zip(axes, rows):
            names = CLAIMS + ["story"]
            vals = [100 * r[c][0] for c in names]
            err = [[100 * (r[c][0] - r[c][1]) for c in names], [100 * (r[c][2] - r[c][0]) for c in names]]
            ax.bar(names, vals, yerr=err, capsize=3, color=["#2471a3"] * len(CLAIMS) + ["#c0392b"])
            ax.set_title(f"{r['family']}, clock {r['clock']}\n{r['mazes']} mazes", fontsize=9)
            ax.set_ylim(0, 100)
            ax.tick_params(axis="x", labelsize=8)
        axes[0].set_ylabel("mazes on which the claim holds (%)")
        fig.tight_layout()
        fig.savefig(figure)
        fig.savefig(figure.rsplit(".", 1)[0] + ".png", dpi=110)


if __name__ == "__main__":
    main(*sys.argv[1:])
