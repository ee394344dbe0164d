"""The maze and reaching environments with Gymnasium's contract (gymnasium.Env's API, without needing
gymnasium): reset(seed=None, options=None), step() returning (observation, reward, terminated, truncated,
info), observation and action spaces with sample(), contains() and seed(), render modes "ansi" and
"rgb_array", and an error for a step after the end of an episode. The C++ environments underneath
(soc._soc.MazeEnv, soc._soc.ReachingEnv) do the work; soc.gym registers these classes with gymnasium.
"""
import numpy as np

from . import _soc


class Discrete:
    """The space {start, ..., start + n - 1} (as gymnasium.spaces.Discrete): sample() draws from the
    space's own generator, seeded with seed()."""

    def __init__(self, n, start=0, seed=None):
        if int(n) < 1:
            raise ValueError(f"Discrete: n must be >= 1, got {n}")
        self.n = int(n)
        self.start = int(start)
        self.shape = ()
        self.dtype = np.dtype(np.int64)
        self._np_random = None
        if seed is not None:
            self.seed(seed)

    @property
    def np_random(self):
        """The space's generator (numpy.random.Generator), made unseeded on first use."""
        if self._np_random is None:
            self.seed()
        return self._np_random

    def seed(self, seed=None):
        """Seeds sample(); returns [seed]."""
        self._np_random = np.random.default_rng(seed)
        return [seed]

    def sample(self, mask=None):
        """A uniform element, or one of those where `mask` (an int8 array of n entries) is 1."""
        if mask is not None:
            mask = np.asarray(mask)
            if mask.shape != (self.n,) or mask.dtype != np.int8:
                raise ValueError(f"Discrete.sample: mask must be an int8 array of shape ({self.n},)")
            allowed = np.flatnonzero(mask == 1)
            if allowed.size == 0:
                return self.start
            return int(self.start + self.np_random.choice(allowed))
        return int(self.start + self.np_random.integers(self.n))

    def contains(self, x):
        """Whether x is an integer (Python or NumPy, or a 0-d integer array) in the space."""
        if isinstance(x, (int, np.integer)) and not isinstance(x, bool):
            v = int(x)
        elif isinstance(x, np.ndarray) and x.shape == () and np.issubdtype(x.dtype, np.integer):
            v = int(x)
        else:
            return False
        return self.start <= v < self.start + self.n

    __contains__ = contains

    def __eq__(self, other):
        return isinstance(other, Discrete) and other.n == self.n and other.start == self.start

    def __hash__(self):
        return hash((self.n, self.start))

    def __repr__(self):
        return f"Discrete({self.n})" if self.start == 0 else f"Discrete({self.n}, start={self.start})"


class _Env:
    metadata = {"render_modes": ["ansi", "rgb_array"], "render_fps": 4}
    spec = None

    def _init_common(self, render_mode):
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode {render_mode!r}: expected one of {self.metadata['render_modes']} or None")
        self.render_mode = render_mode
        self._np_random = None
        self._ended = None  # None: before the first reset; True after the end of an episode

    @property
    def np_random(self):
        """The environment's generator (numpy.random.Generator), seeded by reset(seed=...)."""
        if self._np_random is None:
            self._np_random = np.random.default_rng()
        return self._np_random

    def _seed_all(self, seed):
        self._np_random = np.random.default_rng(seed)
        for space in (self.action_space, self.observation_space):
            if hasattr(space, "seed"):
                space.seed(seed)

    @property
    def unwrapped(self):
        return self

    @property
    def outcomes(self):
        """{event: A_o}: the outcome an agent with frustration is fed for each event of this task, as
        soc's configuration sets it by default (the maze's move, bump, goal; the reaching task's failure,
        success, no_reach)."""
        return dict(self._env.outcomes)

    def _check_step(self, action):
        if self._ended is None:
            raise RuntimeError(f"{type(self).__name__}.step before reset(): call reset() first")
        if self._ended:
            raise RuntimeError(f"{type(self).__name__}.step after the episode ended: call reset() first")
        if not self.action_space.contains(action):
            raise _soc.ConfigError(f"{type(self).__name__}.step: action {action!r} is not in {self.action_space}")
        return int(action)

    def close(self):
        """Nothing to release; there for Gymnasium's contract."""

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False


class MazeEnv(_Env):
    """A grid maze that changes between epochs (an episode is an epoch). `layouts`: maze files (or maze
    text: '#' wall, '.' free, 'S' start, 'G' goal); `schedule`: the epochs after which the next layout
    takes over; `cap`: steps after which an epoch is truncated; `rewards`: a dict of move, bump, goal.

    reset() starts the next epoch, with or without a seed: reset(seed=s) seeds np_random and the spaces
    (the maze itself is deterministic) and the schedule goes on, so the usual loop that seeds every
    episode still meets the paper's change at epoch 81. options={"epoch": k} restarts the schedule at
    epoch k (options={"epoch": 1}: from the start), options={"layout": j} at the first epoch of layout j.
    render_mode "ansi" gives the maze as text with the agent as 'A'; "rgb_array" a (rows*16, cols*16, 3)
    uint8 image (walls dark, start blue, goal green, agent red). It pickles and deep-copies mid-episode (the
    layouts kept as text, so a copy does not depend on the folder it is loaded in) and the copy continues
    exactly as the original.
    """

    def __init__(self, layouts, schedule=(), cap=5000, rewards=None, render_mode=None):
        self._init_common(render_mode)
        self._args = (list(layouts), list(schedule), cap, dict(rewards or {}))
        self._env = _soc.MazeEnv(*self._args)
        # The layouts as text from here on (what the pickle keeps): a restart of the schedule after the
        # environment was copied elsewhere does not need the files.
        self._args = (list(self._env.__getstate__()[0]),) + self._args[1:]
        self.observation_space = Discrete(self._env.observation_space.n)
        self.action_space = Discrete(self._env.action_space.n)
        self.reward_range = (min(-0.5, 0.0), 10.0)

    def reset(self, *, seed=None, options=None):
        """Starts an epoch: (observation, info with epoch and layout)."""
        options = dict(options or {})
        unknown = set(options) - {"epoch", "layout"}
        if unknown:
            raise ValueError(f"MazeEnv.reset: unknown options {sorted(unknown)}; valid: epoch, layout")
        if seed is not None:
            self._seed_all(seed)
        target = None
        if "epoch" in options:
            target = int(options["epoch"])
            if target < 1:
                raise ValueError(f"MazeEnv.reset: options['epoch'] must be >= 1, got {target}")
        if "layout" in options:
            layout = int(options["layout"])
            if not 0 <= layout < self._env.layouts:
                raise ValueError(f"MazeEnv.reset: options['layout'] must be in [0, {self._env.layouts - 1}]")
            first = 1
            while self._env.layout_at(first) != layout:
                first += 1
            if target is not None and self._env.layout_at(target) != layout:
                raise ValueError(f"MazeEnv.reset: epoch {target} is not in layout {layout}")
            target = target or first
        if target is not None:
            self._env = _soc.MazeEnv(*self._args)  # from the start of the schedule
            for _ in range((target or 1) - 1):
                self._env.reset()
        obs, info = self._env.reset()
        self._ended = False
        return int(obs), info

    def step(self, action):
        """(observation, reward, terminated, truncated, info): terminated at the goal, truncated at the cap;
        info['event'] is 'move', 'bump' or 'goal'. RuntimeError after the end of the epoch (reset first)."""
        obs, reward, terminated, truncated, info = self._env.step(self._check_step(action))
        self._ended = bool(terminated or truncated)
        return int(obs), float(reward), bool(terminated), bool(truncated), info

    def render(self):
        """The frame of render_mode ("ansi": str, "rgb_array": an image), or None without a render mode."""
        if self.render_mode is None:
            return None
        grid = [list(row) for row in self._env.layout_text.splitlines() if row]
        cols = len(grid[0])
        if self._ended is not None:
            r, c = divmod(self._env.position, cols)
            grid[r][c] = "A"
        if self.render_mode == "ansi":
            return "\n".join("".join(row) for row in grid) + f"\nepoch {self._env.epoch}, step {self._env.steps}\n"
        colours = {"#": (40, 40, 40), ".": (245, 245, 245), "S": (52, 152, 219), "G": (39, 174, 96), "A": (192, 57, 43)}
        cell = 16
        image = np.zeros((len(grid) * cell, cols * cell, 3), dtype=np.uint8)
        for r, row in enumerate(grid):
            for c, ch in enumerate(row):
                image[r * cell:(r + 1) * cell, c * cell:(c + 1) * cell] = colours.get(ch, (245, 245, 245))
                image[r * cell, c * cell:(c + 1) * cell] = (200, 200, 200)  # grid lines
                image[r * cell:(r + 1) * cell, c * cell] = (200, 200, 200)
        return image

    @property
    def shortest_path(self):
        """Moves on a shortest path of the current layout."""
        return self._env.shortest_path

    @property
    def epoch(self):
        """The current epoch (1 for the first; 0 before the first reset)."""
        return self._env.epoch

    def __repr__(self):
        return f"MazeEnv(epoch {self._env.epoch}, {self.observation_space.n} cells)"


class ReachingEnv(_Env):
    """The reaching task: an episode is a session of trials with objects at `distances` (cm), each
    `repeats` times (in a random order when `shuffled`); action 0 = do not reach, 1 = reach; reward 1
    when the know-how module says the reach succeeds. `body`: a dict of body dimensions (cm, degrees).

    reset(seed=s) restarts the trial order's stream from s; reset() continues it. render_mode "ansi"
    gives the trial as text; "rgb_array" a (48, 400, 3) uint8 strip: the reachable range green, the
    object red (reachable) or grey, at its distance. It pickles and deep-copies mid-episode, its stream
    included, and the copy continues exactly as the original.
    """

    def __init__(self, distances=(30, 37, 47, 60, 70), repeats=6, shuffled=True, body=None, render_mode=None):
        self._init_common(render_mode)
        self._env = _soc.ReachingEnv(list(distances), repeats, shuffled, dict(body or {}))
        self.observation_space = Discrete(self._env.observation_space.n)
        self.action_space = Discrete(2)
        self.reward_range = (0.0, 1.0)
        self._obs = None
        self._seeded = False

    def reset(self, *, seed=None, options=None):
        """Starts a session: (observation, info with trial and distance)."""
        if options:
            raise ValueError(f"ReachingEnv.reset: unknown options {sorted(options)}; it takes none")
        if seed is not None:
            self._seed_all(seed)
        elif not self._seeded:
            seed = int(self.np_random.integers(2**63 - 1))  # an unseeded first reset: a fresh stream
        obs, info = self._env.reset(seed)
        self._seeded = True
        self._obs = int(obs)
        self._ended = False
        return int(obs), info

    def step(self, action):
        """(observation, reward, terminated, truncated, info): terminated after the session's last trial.
        RuntimeError after the end of the session (reset first)."""
        obs, reward, terminated, truncated, info = self._env.step(self._check_step(action))
        self._ended = bool(terminated or truncated)
        self._obs = int(obs)
        return int(obs), float(reward), bool(terminated), bool(truncated), info

    def reachable(self, observation):
        """Whether the body reaches the distance of an observation."""
        return self._env.reachable(observation)

    def render(self):
        """The frame of render_mode ("ansi": str, "rgb_array": an image), or None without a render mode."""
        if self.render_mode is None:
            return None
        distances = self._env.distances
        if self.render_mode == "ansi":
            if self._obs is None:
                return "no session yet: call reset()\n"
            d = distances[self._obs]
            return (f"trial {self._env.trial + (0 if self._ended else 1)} of {self._env.trials}: object at {d:g} cm "
                    f"({'reachable' if self.reachable(self._obs) else 'out of reach'})\n")
        width, height = 400, 48
        image = np.full((height, width, 3), 245, dtype=np.uint8)
        far = max(distances) * 1.1

        def x_of(d):
            return min(width - 1, int(d / far * width))

        for i, d in enumerate(distances):
            if self.reachable(i):
                image[20:28, :x_of(d)] = (130, 224, 170)
        if self._obs is not None:
            x = x_of(distances[self._obs])
            image[8:40, max(0, x - 3):x + 3] = (192, 57, 43) if self.reachable(self._obs) else (127, 140, 141)
        return image

    def __repr__(self):
        return f"ReachingEnv({self._env.trials} trials a session)"
