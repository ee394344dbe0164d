"""Writes examples/python/tour.ipynb from the cells below (the notebook is kept in the repository
unexecuted; ./test.sh executes it with nbclient). Run it after editing a cell:
    /usr/bin/python3 scripts/make_tour.py
"""
import os

import nbformat
from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook

HERE = os.path.dirname(os.path.abspath(__file__))

cells = [
    new_markdown_cell("""# A tour of soc

Frustration-regulated exploration (Grzyb et al. 2011) from Python, in three steps:

1. the frustration module in an agent of your own, on a bandit whose arms swap;
2. the paper's changing maze, with a trace of one run's frustration and regimes (the paper's Fig. 3);
3. a small sweep of the integrator's leak, with 95% intervals.

Everything runs in the C++ core; `soc.run` returns pandas DataFrames. Install with
`python3 -m venv --system-site-packages v && v/bin/pip install --no-build-isolation .` (README)."""),
    new_code_cell("""import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

import soc

print("soc", soc.__version__, "- experiments:", ", ".join(soc.experiments()))"""),
    new_markdown_cell("""## 1. Frustration in your own agent: a bandit whose arms swap

The agent keeps its own action values; `soc.Frustration` integrates outcomes (a failure +1, a success -1)
with a leak, and its level sets the softmax temperature. When the good arm goes bad, frustration climbs,
the temperature rises and the agent tries the other arm."""),
    new_code_cell("""frustration = soc.Frustration(leak=0.3, floor=0.02, scale=0.2)
rng = soc.Rng(2011)
value, alpha, trials = [0.0, 0.0], 0.1, 2000
log = []
for t in range(trials):
    p_reward = (0.2, 0.8) if t >= trials // 2 else (0.8, 0.2)
    arm = soc.softmax_sample(value, frustration.temperature, rng)
    reward = 1.0 if rng.uniform() < p_reward[arm] else 0.0
    value[arm] += alpha * (reward - value[arm])
    frustration.update(-1.0 if reward > 0 else 1.0)
    log.append((t, arm, frustration.value, frustration.temperature))
bandit = pd.DataFrame(log, columns=["trial", "arm", "frustration", "temperature"])
better = np.where(bandit["trial"] < trials // 2, bandit["arm"] == 0, bandit["arm"] == 1)
print(f"better arm: {better[: trials // 2].mean():.2f} of the trials before the swap, "
      f"{better[trials // 2 :].mean():.2f} after it")
assert better[: trials // 2].mean() > 0.6 and better[trials // 2 :].mean() > 0.6

fig, ax = plt.subplots(figsize=(8, 3))
ax.plot(bandit["trial"], bandit["frustration"].rolling(25).mean(), label="frustration (mean of 25)")
ax.axvline(trials // 2, ls="--", c="k", lw=1)
ax.text(trials // 2, ax.get_ylim()[1] * 0.9, " arms swap")
ax.set_xlabel("trial"); ax.set_ylabel("frustration"); ax.legend(); plt.show()"""),
    new_markdown_cell("""## 2. The changing maze, and one run's frustration (the paper's Fig. 3)

`trace=1` records every step of run 0 of each agent (`output.trace_runs`): the state, the action, its
outcome, the temperature it was drawn at, the frustration and the regime after it. The runs are those of
the per-run table. `soc.run` returns every table `soc maze` writes, by its file's name (`r.steps`,
`r.runs`, `r.trace`, `r.claims`, ...)."""),
    new_code_cell("""r = soc.run("maze", runs=20, seed=0, trace=1, progress=False)
runs, trace = r.steps, r.trace
switch = 80
post = runs[runs["epoch"] > switch].groupby("agent", observed=True)["steps"].mean().rename("mean steps after the switch")
print(post.round(1).to_string())

f = trace[(trace["agent"] == "frustration") & (trace["run"] == 0)].reset_index(drop=True)
regime_colour = {"frustrated": "#f5b041", "helpless": "#c0392b", "elation": "#58d68d"}
fig, ax = plt.subplots(figsize=(10, 3.5))
bins = max(1, len(f) // 2000)  # draw at most 2000 bins
binned = f.groupby(f.index // bins).agg(frustration=("frustration", "mean"), start=("step", "size"))
x = np.arange(len(binned)) * bins
ax.plot(x, binned["frustration"], c="#1b2631", lw=1)
for regime, colour in regime_colour.items():
    where = (f["regime"] == regime).to_numpy()
    starts = np.flatnonzero(where & ~np.r_[False, where[:-1]])
    ends = np.flatnonzero(where & ~np.r_[where[1:], False])
    for a, b in zip(starts, ends):
        ax.axvspan(a, b + 1, color=colour, alpha=0.35, lw=0)
    ax.plot([], [], c=colour, lw=6, alpha=0.5, label=regime)
first_after = int(np.flatnonzero(f["epoch"] > switch)[0])
ax.axvline(first_after, ls="--", c="#444444")
ax.text(first_after, ax.get_ylim()[1] * 0.92, " maze changes")
ax.set_xlabel("step of run 0 (every epoch, end to end)"); ax.set_ylabel("frustration f")
ax.legend(loc="upper right"); plt.show()
print("steps per regime:", f.groupby("regime").size().to_dict())"""),
    new_markdown_cell("""## 3. A small sweep of the leak

The frustration agent alone (`agents=`), four leaks, the same seeds for every value (common random numbers):
the mean steps per epoch after the switch (runs.csv's `post_mean_steps`, one value per run), with the 95%
percentile bootstrap interval over runs that soc's own tables give (`soc.bootstrap_mean_ci`)."""),
    new_code_cell("""rows = []
for leak in (0.25, 0.5, 1.0, 2.0):
    per_run = soc.run("maze", runs=30, seed=1, agents=["frustration"], progress=False,
                      set={"agents.frustration.leak": leak}).runs["post_mean_steps"]
    low, high = soc.bootstrap_mean_ci(per_run, rng=soc.Rng(7))
    rows.append({"leak": leak, "mean": per_run.mean(), "low": low, "high": high})
sweep = pd.DataFrame(rows)
print(sweep.round({"mean": 1, "low": 1, "high": 1}).to_string(index=False))
assert len(sweep) == 4 and np.isfinite(sweep["mean"]).all() and (sweep["high"] <= 5001).all()

fig, ax = plt.subplots(figsize=(6, 3.5))
ax.errorbar(sweep["leak"], sweep["mean"], yerr=[sweep["mean"] - sweep["low"], sweep["high"] - sweep["mean"]],
            marker="o", capsize=3)
ax.set_xscale("log"); ax.set_xlabel("leak L"); ax.set_ylabel("mean steps per epoch after the switch")
plt.show()"""),
    new_markdown_cell("""For a real grid over many seeds, use `soc sweep` (docs/sweep.md: a resumable store,
`soc.open_sweep` to read it here); the tables here are the same numbers the command line writes to CSV."""),
]

nb = new_notebook(cells=cells, metadata={
    "kernelspec": {"display_name": "Python 3", "language": "python", "name": "python3"},
    "language_info": {"name": "python"},
})
path = os.path.join(HERE, "..", "examples", "python", "tour.ipynb")
nbformat.write(nb, path)
print("wrote", os.path.relpath(path))
