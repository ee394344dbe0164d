import csv
import os
import subprocess
import tempfile
import threading
import time

import numpy as np
import pytest

import soc

ROOT = os.environ.get("SOC_SOURCE", os.path.join(os.path.dirname(__file__), "..", ".."))
SOC_BIN = os.environ.get("SOC_BIN", os.path.join(ROOT, "build", "soc"))


def cli_steps(runs, seed=0, engine="lanes"):
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "m")
        subprocess.run([SOC_BIN, "maze", "--runs", str(runs), "--seed", str(seed), "--quiet", "--out", out,
                        "--set", f'run.engine="{engine}"'],
                       check=True, stdout=subprocess.DEVNULL)
        with open(os.path.join(out, "steps.csv")) as f:
            return {(r["agent"], int(r["run"]), int(r["epoch"])): int(r["steps"]) for r in csv.DictReader(f)}


def test_python_loop_reproduces_soc_maze_step_for_step():
    """The same seed gives the same steps per epoch from Python's one-step API as from `soc maze` with
    the reference engine (which runs MazeEnv and the agents; the lanes are other runs, same distribution)."""
    want = cli_steps(runs=2, seed=5, engine="reference")
    env_layouts = [os.path.join(ROOT, "data", "mazes", f) for f in ("m1.txt", "m2.txt")]
    agents = {"frustration": soc.make_agent("frustration", 49),
              "annealed-0.05": soc.make_agent("annealed", 49, floor=0.05)}
    for name, agent in agents.items():
        for run in range(2):
            agent.reset()
            env = soc.MazeEnv(env_layouts, [80], 5000)
            rng = soc.Rng.stream(5, "maze", name, run)
            for epoch in range(1, 141):
                s, _ = env.reset()
                steps = 0
                while True:
                    a = agent.act(s, rng)
                    s2, r, terminated, truncated, info = env.step(a)
                    agent.observe(s, a, r, s2, terminated, info["event"])
                    steps += 1
                    s = s2
                    if terminated or truncated:
                        break
                recorded = steps if terminated else 5001
                assert recorded == want[(name, run, epoch)], (name, run, epoch)


def test_run_returns_the_summary_as_arrays_and_the_claims():
    summary, claims = soc.run("maze", runs=4, seed=0, with_claims=True)
    assert "mean" in summary and len(summary["mean"]) == 4 * 140
    assert isinstance(np.asarray(summary["mean"]), np.ndarray)
    assert {c["id"] for c in claims} >= {"M2", "M3", "M4"}
    again = soc.run("maze", runs=4, seed=0)
    assert np.array_equal(np.asarray(summary["mean"]), np.asarray(again["mean"]))
    leak = soc.run("maze", runs=2, agents__frustration__leak=0.5)
    assert len(leak["mean"]) == 4 * 140
    with pytest.raises(soc.ConfigError, match="laek"):
        soc.run("maze", runs=2, overrides={"agents.frustration.laek": 0.5})
    with pytest.raises(soc.ConfigError, match="unknown experiment"):
        soc.run("mazes")


def test_the_gil_is_released_during_run():
    ticks = []
    stop = threading.Event()

    def tick():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.005)

    t = threading.Thread(target=tick)
    t.start()
    time.sleep(0.05)
    before = len(ticks)
    start = time.perf_counter()
    soc.run("maze", runs=60, threads=1)
    elapsed = time.perf_counter() - start
    stop.set()
    t.join()
    during = [x for x in ticks if start <= x <= start + elapsed]
    assert elapsed > 0.2, "the run was too short to tell"
    # With the GIL held, the ticking thread could not run at all while soc.run did.
    assert len(during) >= 10, (len(during), elapsed, before)


def test_concurrent_runs_do_not_collide():
    results, errors = [], []

    def one():
        try:
            results.append(np.asarray(soc.run("maze", runs=3, seed=1, threads=1)["mean"]))
        except Exception as e:  # noqa: BLE001 - the test reports any failure
            errors.append(e)

    threads = [threading.Thread(target=one) for _ in range(3)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors, errors
    assert len(results) == 3 and all(np.array_equal(results[0], r) for r in results)


def test_sweep_is_for_compare_only():
    with pytest.raises(soc.ConfigError, match="compare"):
        soc.run("maze", runs=1, sweep=True)
