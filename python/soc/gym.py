"""Gymnasium registration: soc.gym.register() makes soc/Maze-v0 and soc/Reaching-v0 available to
gymnasium.make() when the gymnasium package is installed (it is not needed otherwise).

ENVIRONMENTS maps each id to a function making the environment with its defaults, and make(id, **kwargs)
calls it, so that the same environments are there without gymnasium (soc's conformance test runs
Gymnasium's env_checker list on every entry).
"""
from .envs import MazeEnv, ReachingEnv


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


def make(env_id, **kwargs):
    """The environment `env_id` of ENVIRONMENTS, made with `kwargs` (render_mode and the class's arguments)."""
    if env_id not in ENVIRONMENTS:
        raise KeyError(f"no soc environment {env_id!r}; there are: {', '.join(ENVIRONMENTS)}")
    return ENVIRONMENTS[env_id](**kwargs)


def register():
    """Registers soc/Maze-v0 and soc/Reaching-v0 with gymnasium, as subclasses of gymnasium.Env whose spaces
    are gymnasium's Discrete. Raises ImportError when gymnasium is not installed."""
    import gymnasium
    from gymnasium import spaces

    def gym_class(base):
        class Env(base, gymnasium.Env):
            def __init__(self, *args, **kwargs):
                base.__init__(self, *args, **kwargs)
                self.observation_space = spaces.Discrete(self.observation_space.n)
                self.action_space = spaces.Discrete(self.action_space.n)

        Env.__name__ = base.__name__
        return Env

    maze, reaching = gym_class(MazeEnv), gym_class(ReachingEnv)
    entry = {"soc/Maze-v0": lambda **kw: _maze(base=maze, **kw),
             "soc/Reaching-v0": lambda **kw: _reaching(base=reaching, **kw)}
    for env_id, make_env in entry.items():
        if env_id not in gymnasium.registry:
            gymnasium.register(id=env_id, entry_point=make_env)
