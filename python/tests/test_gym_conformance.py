"""Gymnasium's contract, checked on every registered soc environment without gymnasium (not in Debian 12).

The checks follow, one by one, what gymnasium.utils.env_checker.check_env and its passive checker verify
(Gymnasium 0.29/1.0 documentation): the spaces, reset's signature and return, seeding and its determinism,
options, step's return and its determinism, the render modes and their frames, no deprecated seed(),
close(). Beyond the checker: a step after the end of an episode raises, and a seed does not restart the maze's
schedule.
"""
import inspect

import numpy as np
import pytest

import soc
from soc import gym as soc_gym

ENV_IDS = sorted(soc_gym.ENVIRONMENTS)


def make(env_id, **kwargs):
    """soc's standalone class (what soc.gym.make gives without gymnasium), whether gymnasium is there or not;
    python/tests/test_envs.py runs Gymnasium's own checker on the gymnasium classes."""
    return soc_gym.ENVIRONMENTS[env_id](**kwargs)


def same(a, b):
    """gymnasium.utils.env_checker.data_equivalence for what soc returns (ints, floats, bools, dicts, arrays)."""
    if type(a) is not type(b):
        return False
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(same(a[k], b[k]) for k in a)
    if isinstance(a, np.ndarray):
        return a.dtype == b.dtype and a.shape == b.shape and np.array_equal(a, b)
    return a == b


@pytest.mark.parametrize("env_id", ENV_IDS)
def test_spaces_are_spaces(env_id):
    env = make(env_id)
    for space in (env.observation_space, env.action_space):
        assert hasattr(space, "n") and space.n >= 1
        assert space.shape == () and np.issubdtype(space.dtype, np.integer)
        space.seed(7)
        samples = [space.sample() for _ in range(50)]
        assert all(space.contains(x) for x in samples)
        space.seed(7)
        assert samples == [space.sample() for _ in range(50)], "a seeded space samples the same"
        assert not space.contains(space.n) and not space.contains(-1) and not space.contains(0.5)
        assert not space.contains(True) and space.contains(np.int64(0)) and space.contains(np.array(0))
        mask = np.zeros(space.n, dtype=np.int8)
        mask[-1] = 1
        assert space.sample(mask=mask) == space.n - 1


@pytest.mark.parametrize("env_id", ENV_IDS)
def test_reset_signature_and_return(env_id):
    env = make(env_id)
    params = inspect.signature(env.reset).parameters
    assert "seed" in params and params["seed"].default is None
    assert "options" in params and params["options"].default is None
    assert "return_info" not in params  # deprecated in Gymnasium
    result = env.reset()
    assert isinstance(result, tuple) and len(result) == 2
    obs, info = result
    assert isinstance(info, dict) and env.observation_space.contains(obs)
    obs, info = env.reset(options={})  # check_reset_options
    assert env.observation_space.contains(obs)


@pytest.mark.parametrize("env_id", ENV_IDS)
def test_reset_seed_is_deterministic_and_seeds_np_random(env_id):
    env = make(env_id)
    obs1, info1 = env.reset(seed=123)
    state1 = env.np_random.bit_generator.state
    assert env.observation_space.contains(obs1)
    obs2, info2 = env.reset(seed=123)
    # As Gymnasium's check_reset_seed_determinism: the same observation. The info is the same but for the
    # maze's epoch, which a seed does not restart (the schedule goes on; options={"epoch": 1} restarts it).
    without_epoch = lambda info: {k: v for k, v in info.items() if k != "epoch"}  # noqa: E731
    assert same(obs1, obs2) and same(without_epoch(info1), without_epoch(info2))
    assert env.np_random.bit_generator.state == state1, "reset(seed) must seed np_random"
    generator = env.np_random
    env.reset(seed=None)
    assert env.np_random is generator, "reset(seed=None) must not replace np_random"
    env.reset(seed=456)
    assert env.np_random.bit_generator.state != state1
    # unwrapped is the environment itself (no wrappers here).
    assert env.unwrapped is env


@pytest.mark.parametrize("env_id", ENV_IDS)
def test_step_return_and_determinism(env_id):
    def rollout():
        env = make(env_id)
        env.reset(seed=123)
        env.action_space.seed(123)
        out = []
        for _ in range(20):
            result = env.step(env.action_space.sample())
            out.append(result)
            if result[2] or result[3]:
                env.reset()
        return out

    first, second = rollout(), rollout()
    env = make(env_id)
    for (obs, reward, terminated, truncated, info), again in zip(first, second):
        assert env.observation_space.contains(obs)
        assert isinstance(reward, (float, int, np.floating)) and np.isfinite(reward)
        assert isinstance(terminated, (bool, np.bool_)) and isinstance(truncated, (bool, np.bool_))
        assert isinstance(info, dict)
        assert same((obs, reward, terminated, truncated, info), again)


@pytest.mark.parametrize("env_id", ENV_IDS)
def test_render_modes(env_id):
    env = make(env_id)
    modes = env.metadata["render_modes"]
    assert isinstance(modes, (list, tuple)) and set(modes) == {"ansi", "rgb_array"}
    assert isinstance(env.metadata["render_fps"], (int, float))
    assert env.render_mode is None and env.render() is None
    for mode in modes:
        env = make(env_id, render_mode=mode)
        assert env.render_mode == mode
        env.reset(seed=0)
        env.step(env.action_space.sample())
        frame = env.render()
        if mode == "ansi":
            assert isinstance(frame, str) and frame
        else:
            assert isinstance(frame, np.ndarray) and frame.dtype == np.uint8
            assert frame.ndim == 3 and frame.shape[2] == 3 and frame.shape[0] > 0 and frame.shape[1] > 0
    with pytest.raises(ValueError, match="render_mode"):
        make(env_id, render_mode="human")


@pytest.mark.parametrize("env_id", ENV_IDS)
def test_no_deprecated_seed_and_close(env_id):
    env = make(env_id)
    assert not callable(getattr(env, "seed", None)), "Gymnasium seeds through reset(seed=...)"
    env.close()
    with make(env_id) as e:
        e.reset(seed=0)


@pytest.mark.parametrize("env_id", ENV_IDS)
def test_step_after_the_end_of_an_episode_raises(env_id):
    env = make(env_id)
    with pytest.raises(RuntimeError, match="before reset"):
        env.step(0)
    env.reset(seed=0)
    ended = False
    for _ in range(10_000):
        _, _, terminated, truncated, _ = env.step(env.action_space.sample())
        if terminated or truncated:
            ended = True
            break
    assert ended
    with pytest.raises(RuntimeError, match="after the episode ended"):
        env.step(0)
    env.reset()
    env.step(0)  # a new episode steps again
    with pytest.raises(ValueError, match="action"):
        env.step(env.action_space.n)


def test_the_maze_schedule_survives_seeds_and_options_choose_the_epoch():
    env = soc.MazeEnv(["S.G\n", "SG.\n"], [2], cap=50)
    epochs = [env.reset(seed=0)[1]["epoch"]] + [env.reset()[1]["epoch"] for _ in range(4)]
    assert epochs == [1, 2, 3, 4, 5]
    # The usual loop seeds every episode: the schedule goes on, so the maze changes as in the paper.
    assert [env.reset(seed=e)[1]["epoch"] for e in range(3)] == [6, 7, 8], "a seed does not restart the schedule"
    paper = make("soc/Maze-v0")
    layouts = [paper.reset(seed=episode)[1]["layout"] for episode in range(82)]
    assert layouts == [0] * 80 + [1, 1], "per-episode seeds: M2 from epoch 81"
    assert paper.reset(seed=1, options={"epoch": 1})[1] == {"epoch": 1, "layout": 0}, "restarting is an option"
    assert paper.reset(options={"epoch": 81})[1] == {"epoch": 81, "layout": 1}
    assert paper.reset(options={"layout": 1})[1] == {"epoch": 81, "layout": 1}
    assert paper.reset()[1] == {"epoch": 82, "layout": 1}
    with pytest.raises(ValueError, match="unknown options"):
        paper.reset(options={"epochs": 3})
    with pytest.raises(ValueError, match="layout"):
        paper.reset(options={"layout": 2})


def test_maze_frames_show_the_agent():
    env = soc.MazeEnv(["S.G\n"], [], cap=5, render_mode="ansi")
    env.reset(seed=0)
    assert env.render().splitlines()[0] == "A.G"
    env.step(1)
    assert env.render().splitlines()[0] == "SAG"
    image = soc.MazeEnv(["S.G\n"], [], cap=5, render_mode="rgb_array")
    image.reset()
    frame = image.render()
    assert frame.shape == (16, 48, 3)
    assert tuple(frame[8, 8]) == (192, 57, 43)  # the agent, red, on the start cell
