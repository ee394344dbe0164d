import importlib
import os
import pickle
import random
import subprocess
import sys
import types

import pytest

import soc

ROOT = os.environ.get("SOC_SOURCE", os.path.join(os.path.dirname(__file__), "..", ".."))
M1 = os.path.join(ROOT, "data", "mazes", "m1.txt")
M2 = os.path.join(ROOT, "data", "mazes", "m2.txt")


def test_maze_follows_the_gymnasium_contract():
    env = soc.MazeEnv(["S.G\n"], [], cap=3)
    assert env.observation_space.n == 3 and env.action_space.n == 4
    first = env.reset(seed=0)
    assert isinstance(first, tuple) and len(first) == 2
    obs, info = first
    assert obs == 0 and info["epoch"] == 1
    result = env.step(0)  # up: off the grid, a bump
    assert isinstance(result, tuple) and len(result) == 5
    obs, reward, terminated, truncated, info = result
    assert (obs, reward, terminated, truncated, info["event"]) == (0, -0.5, False, False, "bump")
    env.step(1)
    obs, reward, terminated, truncated, info = env.step(1)
    assert terminated and not truncated and reward == 10.0 and info["event"] == "goal"
    env.reset()
    for _ in range(2):
        obs, reward, terminated, truncated, info = env.step(3)
    assert not truncated
    obs, reward, terminated, truncated, info = env.step(3)
    assert truncated and not terminated  # the cap


def test_maze_schedule_and_errors():
    env = soc.MazeEnv([M1, M2], [80], 5000)
    assert env.shortest_path == 12
    with pytest.raises(soc.ConfigError, match="ragged row"):
        soc.MazeEnv(["S..\n..\n..G\n"], [])
    with pytest.raises(soc.ConfigError, match="action"):
        env.reset()
        env.step(7)


def test_reaching_env_contract_and_know_how():
    env = soc.ReachingEnv(distances=[30, 60], repeats=3)
    assert env.observation_space.n == 2 and env.action_space.n == 2
    assert env.reachable(0) and not env.reachable(1)
    obs, info = env.reset(seed=3)
    steps = 0
    terminated = False
    while not terminated:
        obs, reward, terminated, truncated, info = env.step(1)
        assert not truncated
        assert reward == (1.0 if info["distance"] == 30 else 0.0)  # the know-how module decides
        steps += 1
    assert steps == 6
    with pytest.raises(RuntimeError, match="after the episode ended"):
        env.step(1)
    with pytest.raises(soc.ConfigError, match="torso"):
        soc.ReachingEnv(body={"torso": -1.0})


GYMNASIUM_MISSING = (
    "Gymnasium is not installed (Debian 12 does not package it): put ../shared/vendor/gymnasium-1.4.0 on "
    "PYTHONPATH, as the ctest test does when ../shared is beside the source tree"
)


def _real_gymnasium():
    try:
        import gymnasium
        from gymnasium.utils.env_checker import check_env
    except ImportError:
        pytest.skip(GYMNASIUM_MISSING)
    return gymnasium, check_env


@pytest.mark.parametrize("env_id", sorted(soc.gym.ENVIRONMENTS))
def test_real_gymnasium_checks_and_runs_every_environment(env_id):
    """With Gymnasium itself: importing soc.gym registers the ids; check_env passes on what soc.gym.make and
    gymnasium.make give, both gymnasium.Env; gymnasium.make's wrappers (order enforcing, the passive checker,
    TimeLimit) run the environment step for step as soc.gym.make's for the same seed and actions."""
    gymnasium, check_env = _real_gymnasium()
    assert env_id in gymnasium.registry
    assert isinstance(soc.gym.make(env_id), gymnasium.Env)
    check_env(soc.gym.make(env_id), skip_render_check=False)
    check_env(gymnasium.make(env_id).unwrapped, skip_render_check=False)
    wrapped = gymnasium.make(env_id, max_episode_steps=7)
    plain = soc.gym.make(env_id)
    assert wrapped.observation_space == plain.observation_space
    assert wrapped.action_space == plain.action_space
    rng = random.Random(3)
    for episode in range(3):
        a, b = wrapped.reset(seed=episode), plain.reset(seed=episode)
        assert a == b
        for t in range(1, 8):
            action = rng.randrange(plain.action_space.n)
            obs, reward, terminated, truncated, info = wrapped.step(action)
            expected = plain.step(action)
            assert (obs, reward, terminated, info) == (expected[0], expected[1], expected[2], expected[4])
            assert obs in wrapped.observation_space
            if terminated or expected[3]:
                break
            # TimeLimit ends the episode at its 7th step, and only there.
            assert truncated == (t == 7)
            if truncated:
                break


def test_real_gymnasium_wrappers_and_vector_envs():
    """soc.gym.make's max_episode_steps, RecordEpisodeStatistics, FlattenObservation, and make_vec, in this
    process and in subprocesses (the entry points are found by name there); the paper's change comes at
    epoch 81 under the usual loop that seeds every episode."""
    gymnasium, _ = _real_gymnasium()
    from gymnasium.wrappers import FlattenObservation, RecordEpisodeStatistics

    env = RecordEpisodeStatistics(soc.gym.make("soc/Maze-v0", max_episode_steps=5))
    env.reset(seed=0)
    for _ in range(5):
        *_, terminated, truncated, info = env.step(env.action_space.sample())
    assert truncated and not terminated and info["episode"]["l"] == 5
    flat = FlattenObservation(soc.gym.make("soc/Maze-v0"))
    obs, _ = flat.reset(seed=0)
    assert obs.shape == (49,) and obs.sum() == 1.0
    for mode in ("sync", "async"):
        envs = gymnasium.make_vec("soc/Reaching-v0", num_envs=2, vectorization_mode=mode)
        obs, info = envs.reset(seed=[0, 1])
        assert obs.shape == (2,)
        obs, reward, terminated, truncated, info = envs.step([1, 0])
        assert reward.shape == (2,)
        envs.close()
    maze = gymnasium.make("soc/Maze-v0", cap=30)
    layouts = [maze.reset(seed=episode)[1]["layout"] for episode in range(82)]
    assert layouts == [0] * 80 + [1, 1]


def test_importing_soc_gym_registers_with_gymnasium():
    """In a fresh interpreter: gymnasium.make("soc/Maze-v0") after `import soc.gym`, with no other call."""
    _real_gymnasium()
    code = "import gymnasium, soc.gym; e = gymnasium.make('soc/Maze-v0'); print(e.reset(seed=0)[1]['epoch'])"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=os.environ.copy())
    assert out.returncode == 0 and out.stdout.strip() == "1", out.stderr


def _fake_gymnasium():
    """The few parts of gymnasium that soc.gym uses, so that registration is tested without it."""
    gym = types.ModuleType("gymnasium")
    spaces = types.ModuleType("gymnasium.spaces")

    class Discrete:
        def __init__(self, n):
            self.n = n

        def contains(self, x):
            return isinstance(x, int) and 0 <= x < self.n

        def seed(self, seed=None):
            return [seed]

    class Env:
        def reset(self, *, seed=None, options=None):
            self.seeded = seed

    registry = {}

    def register(id, entry_point):
        registry[id] = entry_point

    def make(id, **kwargs):
        module, name = registry[id].split(":")  # entry points by name, as gymnasium's
        return getattr(importlib.import_module(module), name)(**kwargs)

    spaces.Discrete = Discrete
    gym.Env, gym.spaces, gym.registry, gym.register, gym.make = Env, spaces, registry, register, make
    return gym, spaces


@pytest.fixture
def stand_in_gymnasium(monkeypatch):
    """soc.gym imported again with the stand-in as gymnasium, then again with what was there before."""
    gym, spaces = _fake_gymnasium()
    monkeypatch.setitem(sys.modules, "gymnasium", gym)
    monkeypatch.setitem(sys.modules, "gymnasium.spaces", spaces)
    importlib.reload(soc.gym)
    yield gym
    monkeypatch.undo()
    importlib.reload(soc.gym)


def test_gym_registration_with_a_stand_in_gymnasium(stand_in_gymnasium):
    gym = stand_in_gymnasium
    assert os.path.samefile(soc.data_file("data/mazes/m1.txt"), M1)
    with pytest.raises(soc.ConfigError, match="cannot find"):
        soc.data_file("data/mazes/none.txt")
    assert set(gym.registry) == {"soc/Maze-v0", "soc/Reaching-v0"}
    maze = gym.make("soc/Maze-v0")  # the paper's M1/M2 found from the installed or built package
    assert maze.observation_space.n == 49 and maze.action_space.n == 4
    obs, info = maze.reset(seed=0)
    assert obs == soc.MazeEnv([M1, M2], [80], 5000).reset(seed=0)[0] and info["epoch"] == 1
    result = maze.step(0)
    assert len(result) == 5
    reaching = gym.make("soc/Reaching-v0", distances=[30, 60], repeats=1)
    obs, info = reaching.reset(seed=1)
    assert reaching.action_space.n == 2
    obs, reward, terminated, truncated, info = reaching.step(1)
    assert reward == (1.0 if info["distance"] == 30 else 0.0)


def test_environments_name_their_outcome_events():
    """The outcomes an agent with frustration is fed per event: the maze's are the paper's, as
    soc.outcomes("maze") reads them from the configuration."""
    maze = soc.MazeEnv([soc.data_file("data/mazes/m1.txt")])
    assert maze.outcomes == {"move": 0.1, "bump": -0.5, "goal": 10.0} == soc.outcomes("maze")
    reaching = soc.ReachingEnv()
    assert list(reaching.outcomes) == ["failure", "success", "no_reach"]
    assert reaching.outcomes == soc.outcomes("reaching")


@pytest.mark.parametrize("clone", ["pickle", "deepcopy"])
def test_environments_pickle_and_copy_mid_episode(clone, tmp_path, monkeypatch):
    """A checkpoint of an environment continues exactly: the maze's epoch, layout, steps and position (its
    layouts kept as text, so the copy does not depend on the folder), the reaching task's trial orders and
    stream."""
    import copy

    make = {"pickle": lambda o: pickle.loads(pickle.dumps(o)), "deepcopy": copy.deepcopy}[clone]
    maze = soc.MazeEnv([M1, M2], schedule=[2], cap=100)
    for _ in range(3):
        maze.reset()
        for a in (0, 1, 2, 3, 1):
            maze.step(a)
    monkeypatch.chdir(tmp_path)  # the maze files are not where the copy is made
    twin = make(maze)
    assert twin.epoch == maze.epoch == 3
    moves = [0, 1, 1, 2, 3, 3, 0, 2] * 4
    assert [twin.step(a)[:4] for a in moves] == [maze.step(a)[:4] for a in moves]
    assert [twin.reset()[1] for _ in range(3)] == [maze.reset()[1] for _ in range(3)]
    assert twin.reset(options={"epoch": 1})[1] == {"epoch": 1, "layout": 0}  # the schedule restarts from text

    reaching = soc.ReachingEnv(repeats=3)
    reaching.reset(seed=9)
    for _ in range(7):
        reaching.step(1)
    twin = make(reaching)
    assert [twin.step(k % 2)[:4] for k in range(8)] == [reaching.step(k % 2)[:4] for k in range(8)]
    assert twin.reset()[0] == reaching.reset()[0]  # the stream continues too


def test_a_bad_pickled_environment_is_refused():
    maze = soc._soc.MazeEnv([M1], [], 30, {})
    layouts, schedule, cap, rewards, (epoch, steps, position) = maze.__getstate__()
    for bad, match in (((epoch, -1, position), "steps = -1 is out of range"), ((1, 0, 10**6), "position must be in"),
                       ((-1, 0, position), "epoch = -1 is out of range")):
        fresh = soc._soc.MazeEnv.__new__(soc._soc.MazeEnv)
        with pytest.raises(ValueError, match=match):
            fresh.__setstate__((layouts, schedule, cap, rewards, bad))
    past_cap = soc._soc.MazeEnv([M1], [], 2, {})
    past_cap.reset()
    for _ in range(5):
        past_cap.step(0)  # the C++ step counts on past the cap (the Python class refuses it)
    assert pickle.loads(pickle.dumps(past_cap)).__getstate__() == past_cap.__getstate__()
    reaching = soc._soc.ReachingEnv()
    reaching.reset(1)
    distances, repeats, shuffled, body, stream, (order, nxt, started) = reaching.__getstate__()
    for bad, match in (((order[:-1], nxt, started), "whole blocks"), (([0] * len(order), nxt, started), "permutation"),
                       ((order, len(order) + 1, started), "outside"), ((order * 2, 0, started), "outside")):
        fresh = soc._soc.ReachingEnv.__new__(soc._soc.ReachingEnv)
        with pytest.raises(ValueError, match=match):
            fresh.__setstate__((distances, repeats, shuffled, body, stream, bad))
