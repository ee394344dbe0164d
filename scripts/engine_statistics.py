#!/usr/bin/python3
"""Two sets of runs of the same agents against each other: the same science, other runs.

By default, the lockstep engine (its float lanes, the experiments' default) against the reference
engine of one build. The engine and the reference engine ([run] engine = "reference":
soc::MazeEnv and the agents, PCG64, glibc's exp; bit for bit the builds before the engine,
tests/golden) draw different runs of the same agents. With --engines NEW OLD, this build's engine
NEW against its engine OLD (float against double: the change to float lanes). With --against
OLD_SOC, the engine of this build against the engine of another (a change that alters every run:
a new stream, an exponential), both at the same seed; the builds before the float lanes call their
engine "lanes" (--engines float lanes, the default with --against). With --seeds A B, this build's
engine at two seeds (the null case: nothing changed but the draws, so nothing should be found; run
it to see the rule's false alarms).

It runs `soc maze` and `soc compare` at 1000 runs with each and tests, for every agent (and every
maze of compare), what was stated before the first measurement:

  1. per epoch, the two 95% intervals of the mean steps (the bootstrap intervals the programs
     write in summary.csv and curves.csv) overlap. For two samples from one distribution the
     intervals of a single epoch are disjoint with probability about 0.6% (|z| > 1.96 sqrt(2));
     the table gives the count of disjoint epochs against that expectation;
  2. a two-sided Mann-Whitney U test (scipy.stats.mannwhitneyu) on the per-run mean steps in each
     window, before the switch and after it (runs.csv's pre_mean_steps and post_mean_steps), does
     not reject at the family-wise level 0.05, Bonferroni over every (maze, agent, window) tested
     (Dyna-Q+ is stepped by the reference engine in every mode and is left out: its runs are the
     same).

Usage: scripts/engine_statistics.py [SOC_BIN] [--against OLD_SOC_BIN | --seeds A B] [--engines NEW OLD]
                                    [--runs N] [--out DIR]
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


def run(soc, experiment, runs, engine, out, seed=0):
    subprocess.run([soc, experiment, "--runs", str(runs), "--quiet", "--force", "--out", out,
                    "--set", f'run.engine="{engine}"', "--set", f"run.seed={seed}"], check=False,
                   stdout=subprocess.DEVNULL)
    if not os.path.exists(os.path.join(out, "manifest.json")):
        sys.exit(f"engine_statistics: {soc} {experiment} with engine {engine}, seed {seed} wrote nothing")


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def maze_samples(out):
    """Per agent: per-epoch (mean, low, high), and per window the runs' mean steps."""
    curves, windows = {}, {}
    for r in read(os.path.join(out, "summary.csv")):
        curves.setdefault(("maze", r["agent"]), []).append((float(r["mean"]), float(r["ci_low"]), float(r["ci_high"])))
    for r in read(os.path.join(out, "runs.csv")):
        for window in ("pre", "post"):
            windows.setdefault((("maze", r["agent"]), window), []).append(float(r[f"{window}_mean_steps"]))
    return curves, windows


def compare_samples(out):
    curves, windows = {}, {}
    for r in read(os.path.join(out, "curves.csv")):
        curves.setdefault((r["maze"], r["agent"]), []).append(
            (float(r["mean"]), float(r["ci_low"]), float(r["ci_high"])))
    for r in read(os.path.join(out, "runs.csv")):
        for window in ("pre", "post"):
            windows.setdefault(((r["maze"], r["agent"]), window), []).append(float(r[f"{window}_mean_steps"]))
    return curves, windows


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    p.add_argument("soc", nargs="?", default="build/soc")
    which = p.add_mutually_exclusive_group()
    which.add_argument("--against", metavar="OLD_SOC", help="this build's engine against OLD_SOC's engine")
    which.add_argument("--seeds", nargs=2, type=int, metavar=("A", "B"), help="this build's engine at two seeds")
    p.add_argument("--engines", nargs=2, metavar=("NEW", "OLD"), help="[run] engine of each side")
    p.add_argument("--runs", type=int, default=1000)
    p.add_argument("--out", help="keep the outputs here (default: a temporary folder)")
    a = p.parse_args()
    if a.against:
        new, old = a.engines or ("float", "lanes")
        sides = (("new", a.soc, new, 0), ("old", a.against, old, 0))
        names = ("this build", "the other build")
    elif a.seeds:
        new, old = a.engines or ("float", "float")
        sides = (("new", a.soc, new, a.seeds[0]), ("old", a.soc, old, a.seeds[1]))
        names = (f"seed {a.seeds[0]}", f"seed {a.seeds[1]}")
    else:
        new, old = a.engines or ("float", "reference")
        sides = (("new", a.soc, new, 0), ("old", a.soc, old, 0))
        names = (f"engine {new}", f"engine {old}")
    base = a.out or tempfile.mkdtemp(prefix="soc-engine-statistics-")
    rows = []
    for experiment, samples in (("maze", maze_samples), ("compare", compare_samples)):
        got = {}
        for side, soc, engine, seed in sides:
            out = os.path.join(base, f"{experiment}-{side}")
            print(f"engine_statistics: {soc} {experiment} --runs {a.runs}, engine {engine}, seed {seed}",
                  file=sys.stderr)
            run(soc, experiment, a.runs, engine, out, seed)
            got[side] = samples(out)
        for key in got["new"][0]:
            if key[1] == "dyna-q+":
                continue
            new, old = got["new"][0][key], got["old"][0][key]
            disjoint = sum(1 for (_, lo1, hi1), (_, lo2, hi2) in zip(new, old) if hi1 < lo2 or hi2 < lo1)
            for window in ("pre", "post"):
                x, y = np.array(got["new"][1][(key, window)]), np.array(got["old"][1][(key, window)])
                if np.all(x == x[0]) and np.all(y == x[0]):
                    pvalue = 1.0  # every run the same value (every epoch capped) in both
                else:
                    pvalue = stats.mannwhitneyu(x, y, alternative="two-sided").pvalue
                rows.append((key, window, len(new), disjoint, x.mean(), y.mean(), pvalue))
    level = 0.05 / len(rows)
    print(f"| maze | agent | epochs with disjoint 95% intervals | window | mean steps, {names[0]} | {names[1]} "
          f"| Mann-Whitney p | rejects at {level:.2g}? |")
    print("|---|---|---|---|---|---|---|---|")
    for (maze, agent), window, epochs, disjoint, mx, my, pvalue in rows:
        print(f"| {maze} | {agent} | {disjoint} of {epochs} | {window}-switch | {mx:.1f} | {my:.1f} | {pvalue:.3g} "
              f"| {'yes' if pvalue < level else 'no'} |")
    total = sum(r[2] for r in rows if r[1] == "pre")
    disjoint = sum(r[3] for r in rows if r[1] == "pre")
    print(f"\nDisjoint intervals: {disjoint} of {total} epochs ({100.0 * disjoint / total:.2f}%; about 0.6% "
          f"expected for one distribution). Mann-Whitney rejections at the family-wise 0.05 "
          f"(Bonferroni, {len(rows)} tests, each at {level:.2g}): {sum(1 for r in rows if r[6] < level)}.")
    print(f"Outputs: {base}", file=sys.stderr)


if __name__ == "__main__":
    main()
