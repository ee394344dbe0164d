"""The Python bindings against bad input: every value that the C++ step trusts its
caller with is checked at the boundary, with an error that names it."""
import math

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
    with pytest.raises(ValueError, match="n must be >= 1"):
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
