"""The Python bindings against bad input: every value that the C++ step trusts its
caller with is checked at the boundary, with an error that names it."""
import math
import os
import subprocess

import numpy as np
import pytest

import soc


def test_frustration_refuses_a_non_finite_outcome():
    f = soc.Frustration(leak=0.5)
    before = f.update(1.0)
    for bad in (math.nan, math.inf, -math.inf):
        with pytest.raises(ValueError, match="finite"):
            f.update(bad)
    assert f.value == before  # the refused outcomes left no trace


def test_frustration_refuses_an_euler_step_that_diverges():
    soc.Frustration(leak=2.0, dt=1.0, scheme="euler")
    with pytest.raises(ValueError, match=r"leak \* dt <= 2"):
        soc.Frustration(leak=3.0, dt=1.0, scheme="euler")


def test_below_zero_is_an_error_not_zero():
    rng = soc.Rng(1)
    assert 0 <= rng.below(3) < 3
    with pytest.raises(ValueError, match=r"n = 0 is out of range: must be in \[1, "):
        rng.below(0)


def test_maze_rewards_must_be_finite():
    m1 = soc.data_file("data/mazes/m1.txt")
    with pytest.raises(ValueError, match="rewards.goal"):
        soc.MazeEnv([m1], [], 5000, {"goal": math.nan})
    with pytest.raises(ValueError, match="rewards.bump"):
        soc.MazeEnv([m1], [], 5000, {"bump": math.inf})


def test_reaching_env_bounds_its_episode():
    with pytest.raises(ValueError, match="at most 10\\^8"):
        soc.ReachingEnv(repeats=2**31 - 1)


def test_make_agent_keyword_names_cannot_add_configuration():
    # A keyword that is not a bare name would otherwise be pasted into the agent's TOML.
    with pytest.raises(soc.ConfigError, match="is not a parameter name"):
        soc.make_agent("frustration", 49, **{"leak = 0.5\n[agents.x]\nfloor": 0.1})
    with pytest.raises(soc.ConfigError, match="is not a parameter name"):
        soc.make_agent("frustration", 49, regimes={"optimal_low = 0\nx": 1})


# What the command line refuses, Python refuses too, with the same limits and an error naming the key.
ROOT = os.environ.get("SOC_SOURCE", os.path.join(os.path.dirname(__file__), "..", ".."))
SOC_BIN = os.environ.get("SOC_BIN", os.path.join(ROOT, "build", "soc"))
TINY = {"maze.epochs": 2, "maze.switch_after": [1], "maze.cap": 20}


@pytest.mark.parametrize("threads", [-1, 1025, 10**6, 10**30])
def test_run_threads_are_those_of_the_command(threads):
    with pytest.raises(soc.ConfigError, match=r"threads = \d+|threads = -1") as e:
        soc.run("maze", runs=1, threads=threads, set=TINY, progress=False)
    assert "must be in [0, 1024]" in str(e.value)
    done = subprocess.run([SOC_BIN, "maze", "--threads", str(threads), "--print-config"], capture_output=True, text=True)
    assert done.returncode != 0 and "0 to 1024" in done.stderr


@pytest.mark.parametrize("value", [2.0, "2", True, None])
def test_run_threads_must_be_an_integer(value):
    with pytest.raises(soc.ConfigError, match="threads: expected an integer"):
        soc.run("maze", runs=1, threads=value, set=TINY, progress=False)


def test_run_runs_and_seed_are_checked_whatever_their_size():
    with pytest.raises(soc.ConfigError, match=r"run\.runs = 0 is out of range: must be in \[1, 10000000\]"):
        soc.run("maze", runs=0, set=TINY, progress=False)
    with pytest.raises(soc.ConfigError, match=r"runs = 10{30} is out of range"):
        soc.run("maze", runs=10**30, set=TINY, progress=False)
    with pytest.raises(soc.ConfigError, match=r"run\.seed = -1 is out of range"):
        soc.run("maze", runs=1, seed=-1, set=TINY, progress=False)
    with pytest.raises(soc.ConfigError, match=r"seed = 1180591620717411303424 is out of range"):
        soc.run("maze", runs=1, seed=2**70, set=TINY, progress=False)
    with pytest.raises(soc.ConfigError, match="runs: expected an integer, got float 1.5"):
        soc.run("maze", runs=1.5, set=TINY, progress=False)


def test_reaching_body_is_read_as_the_configuration_reads_it():
    with pytest.raises(soc.ConfigError, match=r"body\.torso = 1e\+300 is out of range: must be in \(0, 1000\]"):
        soc.ReachingEnv(body={"torso": 1e300})
    # The same limit as the command's [body] table.
    done = subprocess.run([SOC_BIN, "reaching", "--set", "body.torso=1e300", "--print-config"], capture_output=True,
                          text=True)
    assert done.returncode == 2 and "body.torso = 1e+300 is out of range: must be in (0, 1000]" in done.stderr
    with pytest.raises(soc.ConfigError, match=r"body\.forearm = 1e\+30 is out of range"):
        soc.ReachingEnv(body={"forearm": 10**30})  # an integer past 64 bits, as a number
    with pytest.raises(soc.ConfigError, match=r"body\.torso: expected a number, got string"):
        soc.ReachingEnv(body={"torso": "long"})
    with pytest.raises(soc.ConfigError, match=r"body\.upper_arm: expected a number"):
        soc.ReachingEnv(body={"upper_arm": [1, 2]})
    with pytest.raises(soc.ConfigError, match=r"lean_min = 50 is above the upper limit body\.lean_max = 10"):
        soc.ReachingEnv(body={"lean_min": 50, "lean_max": 10})
    with pytest.raises(soc.ConfigError, match=r"unknown key body\.tosro.*torso"):
        soc.ReachingEnv(body={"tosro": 25})
    with pytest.raises(soc.ConfigError, match="is not a parameter name"):
        soc.ReachingEnv(body={1: 25})
    with pytest.raises(soc.ConfigError, match="expected a number, a bool, a string, a list or a dict"):
        soc.ReachingEnv(body={"torso": object()})
    env = soc.ReachingEnv(body={"torso": 30, "forearm": 11.5})  # ints and floats both numbers
    assert env.observation_space.n == 5


def test_maze_rewards_are_read_as_the_configuration_reads_them():
    m1 = soc.data_file("data/mazes/m1.txt")
    with pytest.raises(soc.ConfigError, match=r"rewards\.goal = 1e\+300 is out of range: must be a number of magnitude at most 1e\+06"):
        soc.MazeEnv([m1], rewards={"goal": 1e300})
    with pytest.raises(soc.ConfigError, match=r"rewards\.move: expected a number, got string"):
        soc.MazeEnv([m1], rewards={"move": "x"})
    with pytest.raises(soc.ConfigError, match=r"unknown key rewards\.gaol"):
        soc.MazeEnv([m1], rewards={"gaol": 1.0})
    env = soc.MazeEnv([m1], rewards={"goal": 5, "bump": -1.0})
    env.reset()
    assert env.step(0)[1] in (-1.0, 0.0, 5.0)


def test_frustration_regimes_are_read_as_the_configuration_reads_them():
    with pytest.raises(soc.ConfigError, match=r"regimes\.helpless_after: expected an integer, got string"):
        soc.Frustration(regimes={"helpless_after": "x"})
    with pytest.raises(soc.ConfigError, match=r"regimes\.helpless_after = 0 is out of range: must be in \[1, 1000000000\]"):
        soc.Frustration(regimes={"helpless_after": 0})
    with pytest.raises(soc.ConfigError, match=r"regimes\.elation_drop = -1 is out of range"):
        soc.Frustration(regimes={"elation_drop": -1})
    assert soc.Frustration(regimes={"helpless_after": 3, "optimal_low": 0.1}).regime == "control"


def test_reachable_checks_its_observation():
    env = soc.ReachingEnv()
    assert env.reachable(0) is True and env.reachable(4) is False
    for bad in (5, -1, 10**6, 10**30):
        with pytest.raises(soc.ConfigError, match=r"observation = -?\d+ is out of range: must be in \[0, 4\]"):
            env.reachable(bad)
    for bad in (1.5, "1", None, True):
        with pytest.raises(soc.ConfigError, match="observation: expected an integer"):
            env.reachable(bad)
    assert env.reachable(np.int64(0)) is True  # a NumPy integer is an integer


def _agent():
    return soc.make_agent("frustration", 49)


# Every binding that takes an index, a count or a seed: a value past 64 bits, negative or of another type is
# soc.ConfigError naming the argument, never pybind11's cast errors, an IndexError or an OverflowError.
CALLS = {
    "act state": (lambda v: _agent().act(v, soc.Rng(0)), "state"),
    "observe state": (lambda v: _agent().observe(v, 0, 0.0, 0, False), "state"),
    "observe action": (lambda v: _agent().observe(0, v, 0.0, 0, False), "action"),
    "observe next_state": (lambda v: _agent().observe(0, 0, 0.0, v, False), "next_state"),
    "observe event": (lambda v: _agent().observe(0, 0, 0.0, 0, False, v), "event"),
    "make_agent states": (lambda v: soc.make_agent("frustration", v), "states"),
    "make_agent actions": (lambda v: soc.make_agent("frustration", 49, v), "actions"),
    "Rng key": (lambda v: soc.Rng(v), "key"),
    "Rng.stream seed": (lambda v: soc.Rng.stream(v, "maze", "frustration", 0), "seed"),
    "Rng.stream run": (lambda v: soc.Rng.stream(0, "maze", "frustration", v), "run"),
    "below n": (lambda v: soc.Rng(0).below(v), "n"),
    "MazeEnv cap": (lambda v: soc.MazeEnv([soc.data_file("data/mazes/m1.txt")], cap=v), "cap"),
    "MazeEnv schedule": (lambda v: soc.MazeEnv([soc.data_file("data/mazes/m1.txt")] * 2, schedule=[v]), "schedule"),
    "MazeEnv step": (lambda v: soc._soc.MazeEnv([soc.data_file("data/mazes/m1.txt")]).step(v), "action"),
    "MazeEnv reset seed": (lambda v: soc._soc.MazeEnv([soc.data_file("data/mazes/m1.txt")]).reset(v), "seed"),
    "MazeEnv layout_at": (lambda v: soc._soc.MazeEnv([soc.data_file("data/mazes/m1.txt")]).layout_at(v), "epoch"),
    "ReachingEnv repeats": (lambda v: soc.ReachingEnv(repeats=v), "repeats"),
    "ReachingEnv step": (lambda v: soc._soc.ReachingEnv().step(v), "action"),
    "ReachingEnv reset seed": (lambda v: soc._soc.ReachingEnv().reset(v), "seed"),
    "ReachingEnv reachable": (lambda v: soc.ReachingEnv().reachable(v), "observation"),
}


@pytest.mark.parametrize("call", sorted(CALLS))
@pytest.mark.parametrize("value", [10**30, -(10**30), -1, 2.5, "3"])
def test_integer_arguments_are_checked_at_every_binding(call, value):
    f, name = CALLS[call]
    with pytest.raises(soc.ConfigError) as e:
        f(value)
    message = str(e.value)
    assert name in message, message
    if isinstance(value, int):
        assert "is out of range: must be in [" in message, message
    elif call == "observe event" and isinstance(value, str):
        assert "'move', 'bump', 'goal' or an index" in message  # an event is also a name
    else:
        assert "expected an integer, got " + type(value).__name__ in message, message


# Every binding that takes a number or a yes/no: a value of another type is soc.ConfigError naming the
# argument, never pybind11's "incompatible function arguments" nor a silent conversion (True as 1.0, 0.3 as
# True, which pybind11's own conversion allows).
NUMBERS = {
    "observe reward": (lambda v: _agent().observe(0, 0, v, 0, False), "reward"),
    "Frustration leak": (lambda v: soc.Frustration(leak=v), "leak"),
    "Frustration minimum": (lambda v: soc.Frustration(initial=1.0, minimum=v), "minimum"),  # None: no minimum
    "Frustration update": (lambda v: soc.Frustration().update(v), "outcome"),
    "Frustration td_error": (lambda v: soc.Frustration().update(0.1, v), "td_error"),
    "Frustration set_value": (lambda v: soc.Frustration().set_value(v), "f"),
    "Temperature decay": (lambda v: soc.Temperature(decay=v), "decay"),
    "Temperature current": (lambda v: soc.Temperature().current(v), "frustration"),
    "softmax_sample temperature": (lambda v: soc.softmax_sample([0.0, 1.0], v, soc.Rng(0)), "temperature"),
    "softmax_probabilities temperature": (lambda v: soc.softmax_probabilities([0.0, 1.0], v), "temperature"),
    "softmax_entropy temperature": (lambda v: soc.softmax_entropy([0.0, 1.0], v), "temperature"),
    "error_factor f": (lambda v: soc.error_factor(v), "f"),
    "bootstrap_mean_ci level": (lambda v: soc.bootstrap_mean_ci([1.0, 2.0], level=v, rng=soc.Rng(0)), "level"),
}
FLAGS = {
    "observe terminated": (lambda v: _agent().observe(0, 0, 0.0, 0, v), "terminated"),
    "ReachingEnv shuffled": (lambda v: soc.ReachingEnv(shuffled=v), "shuffled"),
}


@pytest.mark.parametrize("call", sorted(NUMBERS))
@pytest.mark.parametrize("value", ["0.5", True, None, [0.5]])
def test_number_arguments_are_checked_at_every_binding(call, value):
    f, name = NUMBERS[call]
    if value is None and call == "Frustration minimum":
        assert f(value).value == 1.0  # an optional argument: None is its default
        return
    with pytest.raises(soc.ConfigError, match=f"{name}: expected a number, got {type(value).__name__}"):
        f(value)


@pytest.mark.parametrize("call", sorted(NUMBERS))
def test_number_arguments_take_python_and_numpy_numbers(call):
    f, _ = NUMBERS[call]
    for good in (0.5, np.float32(0.5), np.float64(0.5)):
        f(good)


@pytest.mark.parametrize("call", sorted(FLAGS))
@pytest.mark.parametrize("value", [0.3, 1, 0, "True", None])
def test_yes_no_arguments_take_only_a_bool(call, value):
    f, name = FLAGS[call]
    with pytest.raises(soc.ConfigError, match=f"{name}: expected True or False, got {type(value).__name__}"):
        f(value)
    f(True)
    f(np.bool_(False))
