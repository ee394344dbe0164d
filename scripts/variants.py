#!/usr/bin/env python3
"""What frustration's dynamics add, on generated mazes nobody tuned for (docs/results.md, "What frustration's
dynamics add").

Three steps, each rerunnable:

    # 1. the candidates: every agent and parameter set tuned (written once, committed)
    /usr/bin/python3 scripts/variants.py agents > configs/sweeps/variants_agents.toml
    soc sweep configs/sweeps/variants_tuning.toml           # tuning mazes: seeds 1000-1029 per family
    # 2. on the tuning mazes, per family, the best parameter set of each agent (lowest mean total steps)
    PYTHONPATH=build/python /usr/bin/python3 scripts/variants.py select results/sweeps/variants_tuning.sqlite \\
        > configs/sweeps/variants_test.toml
    soc sweep configs/sweeps/variants_test.toml             # test mazes: seeds 0-99 per family
    # 3. the comparison on the test mazes, with 95% intervals, and the figure
    PYTHONPATH=build/python /usr/bin/python3 scripts/variants.py report results/sweeps/variants_tuning.sqlite \\
        results/sweeps/variants_test.sqlite docs/figures/variants.svg

The metric is the steps of the whole run (all 140 epochs, a capped epoch counting 5001): before and
after the change, so a fixed temperature pays before the switch for what it gains after. The mean over
runs is taken per maze; a maze is the unit of the intervals (a bootstrap over the test mazes of a
family, 2000 resamples, seed 0).
"""
import math
import sys

# Each agent kind and its parameter sets. Names are "<kind>_<parameters>"; the kind is what the
# selection picks one parameter set for, per family.
Q = {"gamma": 0.99, "alpha": 1.0}


def candidates():
    out = []

    def add(kind, params, table):
        out.append((f"{kind}_{params}" if params else kind, kind, table))

    add("paper", "", {"temperature": "frustration"})  # the paper's agent, unchanged (configs/maze.toml)
    for leak in [0.25, 0.5, 1.0, 2.0]:
        for floor in [0.001, 0.1]:
            if (leak, floor) != (1.0, 0.001):
                add("paper-tuned", f"L{leak:g}-floor{floor:g}",
                    {"temperature": "frustration", "leak": leak, "floor": floor})
    add("paper-tuned", "L1-floor0.001", {"temperature": "frustration"})
    for t in [0.03, 0.05, 0.1, 0.18, 0.3, 0.56, 1.0, 1.8, 3.2]:
        add("constant", f"T{t:g}", {"temperature": "constant", "value": t})
    for e in [0.01, 0.03, 0.1, 0.3, 0.5, 0.7]:
        add("epsilon-greedy", f"eps{e:g}", {"type": "epsilon-greedy", "epsilon": e})
    for mu in [0.1, 1.0]:
        for noise in [0.5, 1.0]:
            add("meta", f"mu{mu:g}-noise{noise:g}",
                {"type": "meta", "perturb": True, "beta0": 10.0, "tau_mid": 100.0, "tau_long": 1000.0,
                 "mu": mu, "noise": noise, "hold": 100})
    for b in [1.0, 10.0]:
        add("meta-simple", f"beta{b:g}",
            {"type": "meta", "perturb": False, "beta_scale": b, "tau_mid": 100.0, "tau_long": 1000.0})
    for sigma in [0.1, 1.0, 10.0]:
        add("vdbe", f"sigma{sigma:g}", {"type": "vdbe", "sigma": sigma, "tau": 1.0, "epsilon0": 1.0})
    for kappa in [0.001, 0.01]:
        add("dyna-q+", f"kappa{kappa:g}",
            {"type": "dyna-q+", "epsilon": 0.1, "planning": 10, "kappa": kappa, "alpha": 0.5})
    # Prolonged non-reward: every move and bump adds a, the goal brings f back to its minimum 0.
    for a in [0.001, 0.003, 0.01]:
        for leak in [0.0, 0.001]:
            for bump in [1, 10, 30, 100]:
                for floor in [0.001, 0.1]:
                    add("nonreward", f"a{a:g}-L{leak:g}-bump{bump}x-floor{floor:g}",
                        {"temperature": "frustration", "leak": leak, "minimum": 0.0, "floor": floor,
                         "outcomes": {"move": a, "bump": bump * a, "goal": -1e6}})
    # A prediction error: the integrator is fed -w * delta (no fixed outcomes).
    for w in [0.3, 1.0, 3.0, 10.0, 30.0]:
        for leak in [0.03, 0.3]:
            for lo in [None, 0.0]:
                t = {"temperature": "frustration", "leak": leak, "prediction_error": w,
                     "outcomes": {"move": 0.0, "bump": 0.0, "goal": 0.0}}
                if lo is not None:
                    t["minimum"] = lo
                add("prediction-error", f"w{w:g}-L{leak:g}" + ("-min0" if lo is not None else ""), t)
    # Two integrators fed the negated reward; the signal f - (L'/L) g: recent outcomes against long-run ones.
    for fast in [0.1, 1.0]:
        for slow in [0.001, 0.01]:
            for scale in [0.1, 0.3, 1.0]:
                add("two-integrators", f"L{fast:g}-slow{slow:g}-scale{scale:g}",
                    {"temperature": "frustration", "leak": fast, "slow_leak": slow, "scale": scale,
                     "outcomes": {"move": 0.0, "bump": 0.5, "goal": -10.0}})
    return out


def toml_value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, str):
        return f'"{v}"'
    if isinstance(v, dict):
        return "{ " + ", ".join(f"{k} = {toml_value(x)}" for k, x in v.items()) + " }"
    return repr(float(v)) if isinstance(v, float) else str(v)


def write_agents(stream=sys.stdout):
    print("# The candidates of the variants comparison (docs/results.md, \"What frustration's dynamics add\"), written by",
          file=stream)
    print("# scripts/variants.py agents. Named <kind>_<parameters>; the selection picks one per kind and family.",
          file=stream)
    print("\n[agents]\nreplace = true  # these candidates alone, not beside configs/maze.toml's agents", file=stream)
    for name, _, table in candidates():
        print(f'\n[agents."{name}"]', file=stream)
        t = dict(table)
        if "type" not in t:
            t = {"type": "q-softmax", **t}
        if t["type"] != "dyna-q+":
            t.setdefault("alpha", Q["alpha"])
        t.setdefault("gamma", Q["gamma"])
        for k, v in t.items():
            print(f"{k} = {toml_value(v)}", file=stream)


# --- Selection and report --------------------------------------------------------------------------------------------

FAMILIES = ["blocking", "shortcut", "two-wall"]
MODEL_BASED = {"dyna-q+"}
VARIANTS = ["nonreward", "prediction-error", "two-integrators"]
ORDER = ["paper", "paper-tuned", "constant", "epsilon-greedy", "meta", "meta-simple", "vdbe", "dyna-q+"] + VARIANTS


def kind_of(name):
    return name.split("_", 1)[0]


def per_maze(store):
    """Per (family, maze seed, agent): the mean over runs of total, pre- and post-switch steps."""
    import soc

    s = soc.open_sweep(store)
    cells = s.cells[s.cells["done"] == 1][["cell", "maze.family", "maze.maze_seed"]]
    cells = cells.rename(columns={"maze.family": "family", "maze.maze_seed": "maze"})
    runs = s.runs.merge(cells, on="cell")
    g = runs.groupby(["family", "maze", "agent"], as_index=False)[
        ["total_steps", "pre_mean_steps", "post_mean_steps", "capped_fraction_after"]].mean()
    g["kind"] = g["agent"].map(kind_of)
    return g


def tuned(tuning):
    """Per family and kind, the parameter set with the lowest mean total steps over the tuning mazes, and that mean."""
    m = per_maze(tuning).groupby(["family", "kind", "agent"], as_index=False)["total_steps"].mean()
    best = m.loc[m.groupby(["family", "kind"])["total_steps"].idxmin()]
    return {(r.family, r.kind): (r.agent, r.total_steps) for r in best.itertuples()}


def choices(tuning):
    return {key: agent for key, (agent, _) in tuned(tuning).items()}


def paired(tf, a, b):
    """The per-maze differences a - b over the mazes both ran (every cell runs every agent: all of them)."""
    x = tf[tf["agent"] == a][["maze", "total_steps"]]
    y = tf[tf["agent"] == b][["maze", "total_steps"]]
    both = x.merge(y, on="maze", suffixes=("_a", "_b"))
    assert len(both) == len(x) == len(y), f"{a} and {b} ran on different mazes"
    return bootstrap(both["total_steps_a"] - both["total_steps_b"])


def select(tuning, stream=sys.stdout):
    c = choices(tuning)
    agents = sorted(set(c.values()) | {n for n, k, _ in candidates() if k == "constant"})
    print("# The test half of the variants comparison (docs/results.md, \"What frustration's dynamics add\"), written by",
          file=stream)
    print("#   scripts/variants.py select results/sweeps/variants_tuning.sqlite", file=stream)
    print("# from the tuning store of variants_tuning.toml: per family, each agent's parameter set with the", file=stream)
    print("# lowest mean total steps on the tuning mazes (and every fixed temperature), on 100 test mazes per", file=stream)
    print("# family (seeds 0-99, which tuning did not see), 40 runs each.", file=stream)
    import textwrap

    for f in FAMILIES:
        chosen = ", ".join(c[(f, k)] for k in ORDER if (f, k) in c)
        for line in textwrap.wrap(f"{f}: {chosen}", 100, initial_indent="#   ", subsequent_indent="#     ",
                                   break_on_hyphens=False):
            print(line, file=stream)
    print("# soc sweep configs/sweeps/variants_test.toml", file=stream)
    print('experiment = "maze"\nconfig = "variants_agents.toml"\nruns = 40\nseed = 2', file=stream)
    print("agents = [\n" + "".join(f'  "{a}",\n' for a in agents) + "]", file=stream)
    print('\n[[axis]]\nkey = "maze.maze_seed"\nlinspace = [0, 99, 100]', file=stream)
    print('\n[[axis]]\nkey = "maze.family"\nvalues = ["blocking", "shortcut", "two-wall"]', file=stream)


def bootstrap(values, reps=2000, seed=0):
    import numpy as np

    v = np.asarray(values, dtype=float)
    rng = np.random.default_rng(seed)
    means = v[rng.integers(0, len(v), size=(reps, len(v)))].mean(axis=1)
    return float(v.mean()), float(np.quantile(means, 0.025)), float(np.quantile(means, 0.975))


def report(tuning, test, figure=None):
    import numpy as np

    c = choices(tuning)
    t = per_maze(test)
    # Every agent's mean total steps over the test mazes of each family, with its interval: once.
    totals = {(f, a): bootstrap(g.sort_values("maze")["total_steps"]) for (f, a), g in t.groupby(["family", "agent"])}
    rows = []
    for f in FAMILIES:
        tf = t[t["family"] == f]
        entries = [(k, c[(f, k)]) for k in ORDER if (f, k) in c]
        for k, agent in entries:
            a = tf[tf["agent"] == agent]
            if a.empty:
                continue
            rows.append({"family": f, "kind": k, "agent": agent, "mazes": len(a), "total": totals[(f, agent)],
                         "pre": a["pre_mean_steps"].mean(), "post": a["post_mean_steps"].mean(),
                         "capped": a["capped_fraction_after"].mean()})
    # Every fixed temperature on the test mazes, and the paired differences of each variant from the best of them.
    print("### Mean total steps on the test mazes (95% bootstrap interval over mazes)\n")
    print("| family | agent | parameters (chosen on the tuning mazes) | mazes | total steps | pre-switch | post-switch | "
          "capped after |")
    print("|---|---|---|---|---|---|---|---|")
    for r in rows:
        m, lo, hi = r["total"]
        params = r["agent"].split("_", 1)[1] if "_" in r["agent"] else "the paper's"
        print(f"| {r['family']} | {r['kind']} | {params} | {r['mazes']} | {m:,.0f} ({lo:,.0f}-{hi:,.0f}) | "
              f"{r['pre']:.1f} | {r['post']:.1f} | {100 * r['capped']:.1f}% |")
    print("\n### Every fixed temperature on the test mazes, against the best variant\n")
    print("| family | best variant | its total | best fixed temperature on test | its total | paired difference "
          "(variant - fixed) | intervals overlap | rank among model-free |")
    print("|---|---|---|---|---|---|---|---|")
    verdicts = []
    tuning_means = tuned(tuning)
    for f in FAMILIES:
        tf = t[t["family"] == f]
        fam = [r for r in rows if r["family"] == f]
        var = [r for r in fam if r["kind"] in VARIANTS]
        if not var:
            continue
        # The best variant is the one best on the tuning mazes: the test mazes only measure it.
        bv = min(var, key=lambda r: tuning_means[(f, r["kind"])][1])
        family_totals = {a: v for (g, a), v in totals.items() if g == f}
        consts = sorted((a for a in family_totals if kind_of(a) == "constant"), key=lambda a: family_totals[a][0])
        bc = consts[0]
        fixed = family_totals[bc]
        diff = paired(tf, bv["agent"], bc)
        overlap = not (bv["total"][2] < fixed[1] or fixed[2] < bv["total"][1])
        # Ranked among the model-free agents as tuned, with every fixed temperature on the test mazes.
        model_free = sorted({r["agent"] for r in fam if r["kind"] not in MODEL_BASED} | set(consts),
                            key=lambda a: family_totals[a][0])
        rank = 1 + model_free.index(bv["agent"])
        beats_all = all(bv["total"][2] < family_totals[a][1] for a in consts)
        runner = next(a for a in model_free if a != bv["agent"])
        to_runner = paired(tf, bv["agent"], runner)
        verdicts.append((f, beats_all, rank, runner, to_runner))
        print(f"| {f} | {bv['agent']} | {bv['total'][0]:,.0f} | {bc} | {fixed[0]:,.0f} ({fixed[1]:,.0f}-{fixed[2]:,.0f}) "
              f"| {diff[0]:,.0f} ({diff[1]:,.0f} to {diff[2]:,.0f}) | {'yes' if overlap else 'no'} | {rank} of "
              f"{len(model_free)} |")
    print()
    for f, beats_all, rank, runner, d in verdicts:
        print(f"- {f}: the best variant {'beats' if beats_all else 'does not beat'} every fixed temperature with "
              f"non-overlapping intervals and ranks {rank} among the model-free agents; against the next of them "
              f"({runner}) its paired difference is {d[0]:,.0f} ({d[1]:,.0f} to {d[2]:,.0f}).")
    if figure:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        colours = {"paper": "#444444", "paper-tuned": "#888888", "constant": "#1f77b4", "dyna-q+": "#bcbd22",
                   "nonreward": "#d62728", "prediction-error": "#ff7f0e", "two-integrators": "#9467bd"}
        fig, axes = plt.subplots(1, len(FAMILIES), figsize=(13, 4.6), sharey=True)
        bottom = 0.5 * min(r["total"][1] for r in rows)
        top = 1.8 * max(r["total"][2] for r in rows)
        for ax, f in zip(axes, FAMILIES):
            fam = [r for r in rows if r["family"] == f]
            x = np.arange(len(fam))
            means = np.array([r["total"][0] for r in fam])
            err = np.array([[r["total"][0] - r["total"][1] for r in fam], [r["total"][2] - r["total"][0] for r in fam]])
            ax.bar(x, means - bottom, bottom=bottom, yerr=err, capsize=3,
                   color=[colours.get(r["kind"], "#2ca02c") for r in fam])
            for xi, r in zip(x, fam):
                ax.text(xi, r["total"][2] * 1.08, f"{r['total'][0] / 1000:.0f}k" if r["total"][0] >= 9500
                        else f"{r['total'][0] / 1000:.1f}k", ha="center", fontsize=7)
            # The best fixed temperature on these test mazes (of all nine), for the eye.
            best_fixed = t[(t["family"] == f) & (t["kind"] == "constant")].groupby("agent")["total_steps"].mean().min()
            ax.axhline(best_fixed, color="#1f77b4", linestyle="--", linewidth=0.8)
            ax.set_xticks(x)
            ax.set_xticklabels([r["kind"] for r in fam], rotation=60, ha="right", fontsize=8)
            ax.set_yscale("log")
            ax.set_ylim(bottom=bottom, top=top)
            ax.set_title(f"{f} (test mazes: {fam[0]['mazes'] if fam else 0})")
            ax.grid(axis="y", alpha=0.3)
        axes[0].set_ylabel("total steps over 140 epochs (mean over mazes)")
        fig.suptitle("Each agent with its parameters tuned on other mazes of the family; 95% intervals over test mazes; "
                     "dashed: the best of nine fixed temperatures on the test mazes", fontsize=10)
        fig.tight_layout()
        fig.savefig(figure)


if __name__ == "__main__":
    if len(sys.argv) >= 2 and sys.argv[1] == "agents":
        write_agents()
    elif len(sys.argv) == 3 and sys.argv[1] == "select":
        select(sys.argv[2])
    elif len(sys.argv) in (4, 5) and sys.argv[1] == "report":
        report(sys.argv[2], sys.argv[3], sys.argv[4] if len(sys.argv) == 5 else None)
    else:
        sys.exit(__doc__)
