"""Gymnasium: soc/Maze-v0 (the paper's changing maze) and soc/Reaching-v0 (the reaching task).

With the gymnasium package importable, importing soc.gym registers both ids (their entry points are
functions of this module, so gymnasium.make and make_vec's subprocesses can make them by name), and
the classes it makes subclass gymnasium.Env with gymnasium.spaces.Discrete spaces: gymnasium.make,
max_episode_steps (TimeLimit), RecordEpisodeStatistics, FlattenObservation, make_vec and check_env
all work. Without gymnasium, make() gives soc's standalone classes (soc.MazeEnv, soc.ReachingEnv),
which keep the same contract (reset, step, spaces, render modes).

ENVIRONMENTS maps each id to a function making the environment with its defaults; make(id, **kwargs)
calls it.
"""
from .envs import MazeEnv, ReachingEnv

try:
    import gymnasium as _gymnasium
    from gymnasium import spaces as _spaces
except ImportError:  # soc works without it
    _gymnasium = None


def _data(path):
    from ._soc import data_file

    return data_file(path)


def _maze(layouts=None, schedule=(80,), cap=5000, rewards=None, render_mode=None, base=MazeEnv):
    """soc/Maze-v0: the paper's M1, then M2 after epoch 80, cap 5000."""
    layouts = layouts or [_data("data/mazes/m1.txt"), _data("data/mazes/m2.txt")]
    return base(layouts, schedule, cap, rewards, render_mode=render_mode)


def _reaching(render_mode=None, base=ReachingEnv, **kwargs):
    """soc/Reaching-v0: the paper's five distances, six trials each, shuffled."""
    return base(render_mode=render_mode, **kwargs)


ENVIRONMENTS = {"soc/Maze-v0": _maze, "soc/Reaching-v0": _reaching}

if _gymnasium is not None:

    def _as_gymnasium(base, name):
        """`base` as a gymnasium.Env class `name` whose spaces are gymnasium's Discrete (seeded with the
        environment)."""

        class Env(base, _gymnasium.Env):
            def __init__(self, *args, **kwargs):
                base.__init__(self, *args, **kwargs)
                self.observation_space = _spaces.Discrete(self.observation_space.n)
                self.action_space = _spaces.Discrete(self.action_space.n)

        Env.__name__ = Env.__qualname__ = name
        Env.__module__ = __name__
        return Env

    GymMazeEnv = _as_gymnasium(MazeEnv, "GymMazeEnv")
    GymReachingEnv = _as_gymnasium(ReachingEnv, "GymReachingEnv")

    def make_maze(**kwargs):
        """The entry point of soc/Maze-v0."""
        return _maze(base=GymMazeEnv, **kwargs)

    def make_reaching(**kwargs):
        """The entry point of soc/Reaching-v0."""
        return _reaching(base=GymReachingEnv, **kwargs)

    _ENTRY_POINTS = {"soc/Maze-v0": f"{__name__}:make_maze", "soc/Reaching-v0": f"{__name__}:make_reaching"}
    _MAKERS = {"soc/Maze-v0": make_maze, "soc/Reaching-v0": make_reaching}


def make(env_id, max_episode_steps=None, **kwargs):
    """The environment `env_id` of ENVIRONMENTS, made with `kwargs` (render_mode and the class's arguments):
    a gymnasium.Env when gymnasium is installed, soc's standalone class otherwise. `max_episode_steps`
    wraps it in gymnasium's TimeLimit (it needs gymnasium; the maze's own cap= needs nothing)."""
    if env_id not in ENVIRONMENTS:
        raise KeyError(f"no soc environment {env_id!r}; there are: {', '.join(ENVIRONMENTS)}")
    if _gymnasium is None:
        if max_episode_steps is not None:
            raise TypeError("soc.gym.make: max_episode_steps is gymnasium's TimeLimit, and gymnasium is not "
                            "installed; the maze's cap= truncates an epoch without it")
        return ENVIRONMENTS[env_id](**kwargs)
    env = _MAKERS[env_id](**kwargs)
    if max_episode_steps is not None:
        env = _gymnasium.wrappers.TimeLimit(env, max_episode_steps=max_episode_steps)
    return env


def register():
    """Registers soc/Maze-v0 and soc/Reaching-v0 with gymnasium (importing soc.gym already does; calling it
    again changes nothing). Raises ImportError when gymnasium is not installed."""
    if _gymnasium is None:
        raise ImportError("soc.gym.register: the gymnasium package is not installed")
    for env_id, entry_point in _ENTRY_POINTS.items():
        if env_id not in _gymnasium.registry:
            _gymnasium.register(id=env_id, entry_point=entry_point)


if _gymnasium is not None:
    register()
