import csv
import os
import subprocess
import sys
import tempfile
import threading
import time

import numpy as np
import pandas as pd
import pytest

import soc

ROOT = os.environ.get("SOC_SOURCE", os.path.join(os.path.dirname(__file__), "..", ".."))
SOC_BIN = os.environ.get("SOC_BIN", os.path.join(ROOT, "build", "soc"))


def cli_steps(runs, seed=0, engine="float"):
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


def test_run_returns_every_table_by_name_and_the_manifest():
    r = soc.run("maze", runs=4, seed=0, progress=False)
    assert isinstance(r, soc.Result) and r.experiment == "maze"
    summary, claims = r.summary, r.claims
    assert isinstance(summary, pd.DataFrame) and isinstance(claims, pd.DataFrame)
    assert summary is r.tables["summary"]
    assert list(summary.columns) == ["agent", "epoch", "mean", "ci_low", "ci_high", "median", "capped_fraction"]
    assert len(summary) == 4 * 140
    assert summary["epoch"].dtype == np.int64 and summary["mean"].dtype == np.float64
    # Every table soc maze writes, the per-run metrics (runs.csv) among them, and the manifest.
    assert set(r.tables) == {"claims", "layouts", "runs", "steps", "summary"}
    assert list(r.runs.columns[:4]) == ["agent", "run", "pre_mean_steps", "post_mean_steps"] and len(r.runs) == 4 * 4
    assert r.manifest["experiment"] == "maze" and r.manifest["runs"] == 4
    # The claims as claims.csv spells them: pass is true, false or skipped (as in a sweep's store);
    # each has its interval and one of three verdicts.
    assert list(claims.columns) == ["id", "description", "value", "comparison", "threshold", "pass", "kind",
                                    "threshold_high", "paper", "why", "value_low", "value_high", "verdict",
                                    "difference_low", "difference_high"]
    assert set(claims["id"]) >= {"M2", "M3", "M4"}
    assert set(claims["pass"]) <= {"true", "false", "skipped"}
    assert set(claims["verdict"]) <= {"reproduced", "not reproduced", "undecided", "skipped"}
    assert claims["verdict"].dtype == "category"
    checked = claims[claims["pass"] != "skipped"]
    assert (checked["value_low"] <= checked["value"]).all() and (checked["value"] <= checked["value_high"]).all()
    assert "summary (560 rows)" in repr(r)
    with pytest.raises(AttributeError, match="wrote no table 'trace'; its tables: claims, layouts"):
        r.trace
    again = soc.run("maze", runs=4, seed=0, progress=False)
    assert summary.equals(again.summary)
    leak = soc.run("maze", runs=2, agents__frustration__leak=0.5, progress=False)
    assert len(leak.summary) == 4 * 140
    with pytest.raises(soc.ConfigError, match="laek"):
        soc.run("maze", runs=2, set={"agents.frustration.laek": 0.5})
    with pytest.raises(soc.ConfigError, match="unknown experiment"):
        soc.run("mazes")
    # The flags of the positional tuple are gone, with a message saying where the tables are.
    with pytest.raises(TypeError, match=r"per_run= is gone.*result.steps"):
        soc.run("maze", runs=1, per_run=True)
    with pytest.raises(TypeError, match=r"with_claims= is gone.*result.claims"):
        soc.run("maze", runs=1, with_claims=True)


def test_tables_have_tidy_dtypes():
    """Names are categorical, 0/1 outcomes bool, an empty cell NaN: in soc.run's tables and a store's alike."""
    steps = soc.run("maze", runs=2, set={"maze.epochs": 90}, progress=False).steps
    assert steps["agent"].dtype == "category" and steps["regime"].dtype == "category"
    assert steps["reached"].dtype == bool and steps["steps"].dtype == np.int64
    # No regime where there is no frustration: missing, not "".
    no_frustration = steps["frustration_mean"].isna()
    assert no_frustration.any() and steps.loc[no_frustration, "regime"].isna().all()
    assert steps.loc[~no_frustration, "regime"].notna().all()
    trials = soc.run("infants", runs=1, progress=False).trials
    assert trials["reached"].dtype == bool and trials["group"].dtype == "category"
    sessions = soc.run("reaching", runs=1, progress=False).sessions
    assert sessions["censored"].dtype == bool and sessions["stage"].dtype == "category"


def test_run_takes_a_config_file_layered_over_the_defaults_and_sets(tmp_path):
    mine = tmp_path / "mine.toml"
    mine.write_text("[maze]\ncap = 3000\nepochs = 100\n[run]\nruns = 3\n")
    r = soc.run("maze", config=mine, set={"maze.switch_after": [50]}, progress=False)
    summary, runs = r.summary, r.steps
    assert sorted(summary["agent"].unique()) == ["annealed-0.001", "annealed-0.05", "constant-0.1", "frustration"]
    assert summary["epoch"].max() == 100
    assert list(runs.columns) == ["agent", "run", "epoch", "steps", "reached", "frustration_mean", "regime"]
    assert len(runs) == 4 * 3 * 100 and runs["steps"].dtype == np.int64 and runs["steps"].max() <= 3001
    # The per-run table is the summary's data: its mean per agent and epoch.
    means = runs.groupby(["agent", "epoch"])["steps"].mean().reset_index()
    assert np.allclose(means["steps"], summary.sort_values(["agent", "epoch"])["mean"])
    with pytest.raises(soc.ConfigError, match="no such file"):
        soc.run("maze", config=tmp_path / "none.toml")


def test_run_traces_the_first_runs():
    r = soc.run("maze", runs=2, trace=1, set={"maze.epochs": 90}, progress=False)
    runs, trace = r.steps, r.trace
    assert list(trace.columns) == ["agent", "run", "epoch", "step", "state", "action", "outcome", "frustration",
                                   "temperature", "regime"]
    f = trace[trace["agent"] == "frustration"]
    steps = runs[(runs["agent"] == "frustration") & (runs["run"] == 0)]
    assert len(f) == int(np.minimum(steps["steps"], 5000).sum())
    assert set(f["regime"]) <= {"control", "frustrated", "helpless", "elation"}
    assert trace[trace["agent"] == "constant-0.1"]["frustration"].isna().all()
    with pytest.raises(soc.ConfigError, match="maze"):
        soc.run("reaching", trace=1)


def test_run_reports_progress_on_the_calling_thread():
    seen = []
    caller = threading.get_ident()

    def progress(state):
        assert threading.get_ident() == caller
        seen.append(dict(state))

    soc.run("maze", runs=40, threads=1, progress=progress)
    assert seen and seen[-1]["finished"] and seen[-1]["fraction"] == 1.0
    assert seen[-1]["runs_done"] == seen[-1]["runs_total"] == 160
    assert seen[-1]["steps_done"] > 160  # agent steps, not runs
    assert all(0.0 <= s["fraction"] <= 1.0 for s in seen)

    def failing(state):
        raise ValueError("stop here")

    with pytest.raises(ValueError, match="stop here"):
        soc.run("maze", runs=40, threads=1, progress=failing)


def test_ctrl_c_stops_a_run_within_half_a_second():
    """SIGINT while soc.run computes: KeyboardInterrupt, well before the run would have ended."""
    import signal

    timer = threading.Timer(0.5, lambda: signal.pthread_kill(threading.main_thread().ident, signal.SIGINT))
    start = time.perf_counter()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        soc.run("maze", runs=2000, threads=1, progress=False)  # about a minute on one core
    stopped = time.perf_counter() - start - 0.5
    timer.cancel()
    assert stopped < 0.5, f"stopped {stopped:.2f} s after Ctrl-C"


def test_import_names_a_missing_dependency():
    code = "import sys; sys.modules['pandas'] = None; import soc"
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                       env=dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path)))
    assert r.returncode != 0
    assert "soc needs pandas" in r.stderr and "python3-pandas" in r.stderr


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
            results.append(np.asarray(soc.run("maze", runs=3, seed=1, threads=1, progress=False).summary["mean"]))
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


def test_open_sweep_gives_the_store_as_data_frames(tmp_path):
    sweep = tmp_path / "s.toml"
    sweep.write_text('experiment = "maze"\nruns = 4\nagents = ["frustration"]\n[set]\n"maze.epochs" = 30\n'
                     '"maze.switch_after" = [15]\n[[axis]]\nkey = "agents.frustration.leak"\nvalues = [0.5, 1.0]\n')
    store = tmp_path / "s.sqlite"
    subprocess.run([SOC_BIN, "sweep", str(sweep), "--store", str(store), "--quiet"], check=True, stdout=subprocess.DEVNULL)
    with soc.open_sweep(store) as s:
        assert s.experiment == "maze" and s.axes == ["agents.frustration.leak"]
        assert list(s.cells["agents.frustration.leak"]) == [0.5, 1.0] and s.cells["done"].tolist() == [1, 1]
        runs = s.runs_with_axes()
        assert len(runs) == 2 * 4 and set(runs["agents.frustration.leak"]) == {0.5, 1.0}
        assert runs["run"].dtype == np.int64 and runs["post_mean_steps"].dtype == np.float64
        assert len(s.summary) == 2 * 30 and len(s.claims) > 0 and set(s.claims["cell"]) == {0, 1}
        assert "2 of 2 cells done" in repr(s)
        with pytest.raises(KeyError, match="epochs"):
            s.epochs
    with pytest.raises(FileNotFoundError):
        soc.open_sweep(tmp_path / "none.sqlite")


def _same_table(frame, path):
    """frame (from soc.run) holds the CSV file's table: the same columns in the same order, the same rows,
    numbers equal to the last bit (the CSV's shortest round-trip decimals), text equal, NaN where the file
    has an empty field."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    assert list(frame.columns) == header, path
    assert len(frame) == len(body), path
    for j, column in enumerate(header):
        got = frame[column].tolist()
        for i, text in enumerate(r[j] for r in body):
            value = got[i]
            if isinstance(value, (float, np.floating)) and np.isnan(value) or (value == "" and text == ""):
                assert text == "", (path, column, i, text)
            elif isinstance(value, (bool, np.bool_)):
                assert text == ("true" if value else "false") or text == str(int(value)), (path, column, i, text)
            elif isinstance(value, (int, np.integer)):
                assert int(text) == value, (path, column, i, text, value)
            elif isinstance(value, (float, np.floating)):
                assert float(text) == value, (path, column, i, text, value)
            else:
                assert text == str(value), (path, column, i, text, value)


@pytest.mark.parametrize("name", soc.experiments())
def test_run_gives_the_numbers_soc_writes(name, tmp_path):
    """README: soc.run gives the same numbers as the command. Every table of soc.run, value for value, is
    the file `soc NAME` writes for the same runs and seed, claims.csv included; and it has every table."""
    runs, seed = 3, 11
    r = soc.run(name, runs=runs, seed=seed, threads=2, progress=False)
    out = tmp_path / name
    subprocess.run([SOC_BIN, name, "--runs", str(runs), "--seed", str(seed), "--threads", "1", "--quiet", "--out",
                    str(out)], check=True, stdout=subprocess.DEVNULL)
    written = sorted(p.stem for p in out.glob("*.csv"))
    assert sorted(r.tables) == written
    for table in written:
        _same_table(r.tables[table], out / f"{table}.csv")
    summary_table, _, _ = soc._soc._python_tables()[name]  # the file behind the summary
    assert r.summary is r.tables[summary_table]


def test_config_is_what_print_config_prints():
    """soc.config is the resolved configuration `soc NAME --print-config` prints, layering and all."""
    import tomllib

    for name in ("maze", "reaching"):
        printed = subprocess.run([SOC_BIN, name, "--print-config", "--set", "run.runs=7"], check=True,
                                 capture_output=True, text=True).stdout
        assert soc.config(name, set={"run.runs": 7}) == tomllib.loads(printed)
    c = soc.config("maze", agents__frustration__leak=0.5, agents=["frustration"])
    assert c["agents"]["frustration"]["leak"] == 0.5 and list(c["agents"]) == ["frustration"]
    with pytest.raises(soc.ConfigError, match="laek"):
        soc.config("maze", set={"agents.frustration.laek": 1})


def test_outcomes_are_the_papers_by_name(tmp_path):
    """The outcome values A_o by name, from the configuration (configs/maze.toml's, not copied by hand)."""
    assert soc.outcomes("maze") == {"move": 0.1, "bump": -0.5, "goal": 10.0}
    assert soc.outcomes("reaching") == {"failure": 0.3, "success": 0.0, "no_reach": 0.0}
    assert soc.outcomes("helplessness")["success"] == -0.5
    mine = tmp_path / "mine.toml"
    mine.write_text('[agents.frustration]\noutcomes = { move = 0.2, bump = -1.0, goal = 5.0 }\n')
    assert soc.outcomes("maze", config=mine) == {"move": 0.2, "bump": -1.0, "goal": 5.0}
    variants = soc.data_file("configs/variants.toml")
    assert soc.outcomes("maze", agent="frustration-nonreward", config=variants)["goal"] == -1e6
    with pytest.raises(soc.ConfigError, match="no agent 'constant-0.1' with outcomes"):
        soc.outcomes("maze", agent="constant-0.1")
    # The frustration module fed the paper's outcomes, in one's own loop.
    f = soc.Frustration(leak=1.0)
    a = soc.outcomes("maze")
    f.update(a["bump"])
    assert f.value < 0


def test_trace_is_refused_by_an_experiment_without_one():
    traced = [n for n, t in soc._soc._python_tables().items() if t[2]]
    assert traced == ["maze"]
    with pytest.raises(soc.ConfigError, match=r"trace= is for 'maze' only, not 'reaching'"):
        soc.run("reaching", runs=1, trace=1, progress=False)
