#!/usr/bin/python3
"""The lockstep engine against the reference engine: the same science, other runs.

The engine (Philox streams, the engine's own exp) and the reference engine ([run] engine =
"reference": soc::MazeEnv and the agents, PCG64, glibc's exp; bit for bit the builds before the
engine, tests/golden) draw different runs of the same agents. This script runs `soc maze` and
`soc compare` at 1000 runs with each and tests, for every agent (and every maze of compare),
what was stated before the first measurement:

  1. per epoch, the two 95% intervals of the mean steps (the bootstrap intervals the programs
     write in summary.csv and curves.csv) overlap. For two samples from one distribution the
     intervals of a single epoch are disjoint with probability about 0.6% (|z| > 1.96 sqrt(2));
     the table gives the count of disjoint epochs against that expectation;
  2. a two-sided Mann-Whitney U test (scipy.stats.mannwhitneyu) on the per-run mean steps after
     the switch does not reject at the family-wise level 0.05, Bonferroni over every
     (maze, agent) row tested (Dyna-Q+ is stepped by the reference engine in both and is left
     out: its runs are the same).

Usage: scripts/engine_statistics.py [SOC_BIN] [--runs N] [--out DIR]
Needs python3-numpy and python3-scipy (Debian). Prints a Markdown table (docs/results.md).
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np
from scipy import stats


def run(soc, experiment, runs, engine, out):
    subprocess.run([soc, experiment, "--runs", str(runs), "--quiet", "--force", "--out", out,
                    "--set", f'run.engine="{engine}"'], check=False, stdout=subprocess.DEVNULL)
    if not os.path.exists(os.path.join(out, "manifest.json")):
        sys.exit(f"engine_statistics: soc {experiment} with engine {engine} wrote nothing")


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def maze_samples(out):
    """Per agent: per-epoch (mean, low, high) and per-run post-switch means."""
    manifest = json.load(open(os.path.join(out, "manifest.json")))
    switch = manifest["config"]["maze"]["switch_after"]
    switch = switch[0] if isinstance(switch, list) else switch
    curves, post = {}, {}
    for r in read(os.path.join(out, "summary.csv")):
        curves.setdefault(("maze", r["agent"]), []).append((float(r["mean"]), float(r["ci_low"]), float(r["ci_high"])))
    sums = {}
    for r in read(os.path.join(out, "steps.csv")):
        if int(r["epoch"]) > switch:
            key = (("maze", r["agent"]), int(r["run"]))
            sums[key] = sums.get(key, 0.0) + float(r["steps"])
    epochs = manifest["config"]["maze"]["epochs"]
    for (key, _run), total in sorted(sums.items()):
        post.setdefault(key, []).append(total / (epochs - switch))
    return curves, post


def compare_samples(out):
    curves, post = {}, {}
    for r in read(os.path.join(out, "curves.csv")):
        curves.setdefault((r["maze"], r["agent"]), []).append(
            (float(r["mean"]), float(r["ci_low"]), float(r["ci_high"])))
    for r in read(os.path.join(out, "runs.csv")):
        post.setdefault((r["maze"], r["agent"]), []).append(float(r["post_mean_steps"]))
    return curves, post


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("soc", nargs="?", default="build/soc")
    p.add_argument("--runs", type=int, default=1000)
    p.add_argument("--out", help="keep the outputs here (default: a temporary folder)")
    a = p.parse_args()
    base = a.out or tempfile.mkdtemp(prefix="soc-engine-statistics-")
    rows = []
    for experiment, samples in (("maze", maze_samples), ("compare", compare_samples)):
        got = {}
        for engine in ("lanes", "reference"):
            out = os.path.join(base, f"{experiment}-{engine}")
            print(f"engine_statistics: soc {experiment} --runs {a.runs}, engine {engine}", file=sys.stderr)
            run(a.soc, experiment, a.runs, engine, out)
            got[engine] = samples(out)
        for key in got["lanes"][0]:
            if key[1] == "dyna-q+":
                continue
            new, old = got["lanes"][0][key], got["reference"][0][key]
            disjoint = sum(1 for (_, lo1, hi1), (_, lo2, hi2) in zip(new, old) if hi1 < lo2 or hi2 < lo1)
            x, y = np.array(got["lanes"][1][key]), np.array(got["reference"][1][key])
            if np.all(x == x[0]) and np.all(y == x[0]):
                pvalue = 1.0  # every run the same value (every epoch capped) in both
            else:
                pvalue = stats.mannwhitneyu(x, y, alternative="two-sided").pvalue
            rows.append((key, len(new), disjoint, x.mean(), y.mean(), pvalue))
    level = 0.05 / len(rows)
    print(f"| maze | agent | epochs with disjoint 95% intervals | post-switch mean, engine | reference "
          f"| Mann-Whitney p | rejects at {level:.2g}? |")
    print("|---|---|---|---|---|---|---|")
    for (maze, agent), epochs, disjoint, mx, my, pvalue in rows:
        print(f"| {maze} | {agent} | {disjoint} of {epochs} | {mx:.1f} | {my:.1f} | {pvalue:.3g} "
              f"| {'yes' if pvalue < level else 'no'} |")
    total = sum(r[1] for r in rows)
    disjoint = sum(r[2] for r in rows)
    print(f"\nDisjoint intervals: {disjoint} of {total} epochs ({100.0 * disjoint / total:.2f}%; about 0.6% "
          f"expected for one distribution). Mann-Whitney rejections at the family-wise 0.05 "
          f"(Bonferroni, {len(rows)} tests, each at {level:.2g}): {sum(1 for r in rows if r[5] < level)}.")
    print(f"Outputs: {base}", file=sys.stderr)


if __name__ == "__main__":
    main()
