"""Gymnasium registration: soc.gym.register() makes soc/Maze-v0 and soc/Reaching-v0 available to
gymnasium.make() when the gymnasium package is installed (it is not needed otherwise)."""


def _data(path):
    from ._soc import data_file

    return data_file(path)


def register():
    """Registers soc/Maze-v0 (the paper's M1/M2, switch after epoch 80, cap 5000) and soc/Reaching-v0.
    Raises ImportError when gymnasium is not installed."""
    import gymnasium
    from gymnasium import spaces

    from ._soc import MazeEnv, ReachingEnv

    class SocMaze(gymnasium.Env):
        metadata = {"render_modes": []}

        def __init__(self, layouts=None, schedule=(80,), cap=5000):
            layouts = layouts or [_data("data/mazes/m1.txt"), _data("data/mazes/m2.txt")]
            self._env = MazeEnv(list(layouts), list(schedule), cap)
            self.observation_space = spaces.Discrete(self._env.observation_space.n)
            self.action_space = spaces.Discrete(self._env.action_space.n)

        def reset(self, *, seed=None, options=None):
            super().reset(seed=seed)
            return self._env.reset(seed)

        def step(self, action):
            return self._env.step(int(action))

    class SocReaching(gymnasium.Env):
        metadata = {"render_modes": []}

        def __init__(self, **kwargs):
            self._env = ReachingEnv(**kwargs)
            self.observation_space = spaces.Discrete(self._env.observation_space.n)
            self.action_space = spaces.Discrete(2)

        def reset(self, *, seed=None, options=None):
            super().reset(seed=seed)
            return self._env.reset(seed)

        def step(self, action):
            return self._env.step(int(action))

    for env_id, cls in (("soc/Maze-v0", SocMaze), ("soc/Reaching-v0", SocReaching)):
        if env_id not in gymnasium.registry:
            gymnasium.register(id=env_id, entry_point=cls)
