#!/usr/bin/env python3
"""Writes docs/python.md from the soc module's docstrings (their only copy is in the bindings).

    PYTHONPATH=build/python /usr/bin/python3 scripts/python_docs.py > docs/python.md
"""
import inspect

import soc

INTRO = """# soc from Python

The C++ core of soc as the Python module `soc` (pybind11): one source of truth, the C++ code, at
C++ speed, with NumPy arrays. `soc.run` runs the command's experiments, through the same lockstep
engine, and gives its tables as pandas DataFrames for the same seed. A Python loop over `MazeEnv` with the stream
`soc.Rng.stream(seed, "maze", agent, run)` is the one-step API: it reproduces, step for step,
`soc maze --set 'run.engine="reference"'` (tested for the frustration and annealed agents), whose
runs are other runs than the engine's of the same distribution (docs/model.md, 6.1).
`ReachingEnv` draws its trial orders from a stream of its own (`reset(seed=...)`), not from the
reaching experiment's. `soc.run` returns a `soc.Result`: every table the command writes, by its file's
name (for `compare`: `curves`, `metrics`, `runs`, `ranking`, `claims`), and the manifest.

## Install

    python3 -m venv --system-site-packages v && v/bin/pip install --no-build-isolation .

works offline on Debian 12: pip builds the module with CMake (`setup.py`; `SOC_BUILD_DIR=build`
reuses the folder `./test.sh` built) and installs the package, its configurations and mazes. It needs
Debian's `python3-numpy` and `python3-pandas` (`import soc` says so when one is missing), and
`python3-tqdm` for the progress bar. Without installing, `./test.sh` (or `scripts/setup.sh`) builds
the module into `build/python/soc`, for Debian's Python (`/usr/bin/python3`):

    PYTHONPATH=build/python /usr/bin/python3 -c "import soc; print(soc.__version__)"

## A first session

```python
import soc

f = soc.Frustration(leak=1.0)            # df/dt = -leak*f + A_o, exact scheme
f.update(-0.5); f.value, f.e_f(), f.regime, f.temperature

env = soc.MazeEnv([soc.data_file("data/mazes/m1.txt"), soc.data_file("data/mazes/m2.txt")], schedule=[80], cap=5000)
agent = soc.make_agent("frustration", env.observation_space.n)
rng = soc.Rng.stream(0, "maze", "frustration", 0)    # run 0 of `soc maze` with run.engine = "reference"
s, info = env.reset()
a = agent.act(s, rng)
s2, r, terminated, truncated, info = env.step(a)
agent.observe(s, a, r, s2, terminated, info["event"])

r = soc.run("maze", runs=100, set={"agents.frustration.leak": 0.5})   # every table soc maze writes
r.summary, r.runs, r.steps, r.claims        # pandas DataFrames by file name; r.manifest: manifest.json
open("mine.toml", "w").write("[agents.frustration]\nleak = 0.5\n")     # changes that key alone
trace = soc.run("maze", runs=20, config="mine.toml", trace=1).trace    # every step of run 0
low, high = soc.bootstrap_mean_ci(r.runs["post_mean_steps"], rng=soc.Rng(0))  # soc's 95% interval
```

`soc.run` shows a tqdm bar in a terminal or a notebook (progress=False: none; a callable gets the
state), and Ctrl-C stops the run within a fraction of a second (KeyboardInterrupt).
`examples/python/tour.ipynb` is a tour in a notebook (run by the tests with nbclient).

`MazeEnv` and `ReachingEnv` keep Gymnasium's contract (checked by `python/tests/test_gym_conformance.py`,
env_checker's list one by one): `reset(seed=None, options=None)`; `render_mode` "ansi" or
"rgb_array" with `render()`; spaces with `sample()`, `contains()` and `seed()`; a step after the end
of an episode raises. A seed seeds the environment's generator and spaces and does not restart the
maze's schedule, so the usual loop that seeds every episode (`env.reset(seed=episode)`) meets the
paper's change at epoch 81; `options={"epoch": k}` (1: from the start) or `{"layout": j}` restarts
it where you choose.

With `gymnasium` installed, `import soc.gym` registers `soc/Maze-v0` and `soc/Reaching-v0` (entry
points by name, so `gymnasium.make_vec(..., vectorization_mode="async")` makes them in its
subprocesses too), and `soc.gym.make(id, max_episode_steps=None, **kwargs)` gives `gymnasium.Env`
subclasses with `gymnasium.spaces.Discrete`: `gymnasium.make("soc/Maze-v0", max_episode_steps=100)`,
`TimeLimit`, `RecordEpisodeStatistics`, `FlattenObservation`, `make_vec` and `check_env` work on
them (`python/tests/test_envs.py` runs each with Gymnasium itself: the ctest test puts the
unmodified Gymnasium 1.4.0 release from `../shared/vendor` on its path when it is there, and says
so when it skips). Without gymnasium, `soc.gym.make` gives the standalone classes.

Examples: `examples/python/bandit.py` (the frustration module in a hand-written bandit) and
`examples/python/maze_steps.py` (the maze step by step, plotted with matplotlib). Errors of
configuration or parameters raise `soc.ConfigError` (a `ValueError`) with the core's message, which
names the parameter.

## API
"""


def doc_of(obj):
    return inspect.cleandoc(obj.__doc__ or "").strip()


def main():
    out = [INTRO]
    for name in sorted(soc.__all__, key=str.lower):
        obj = getattr(soc, name)
        if name == "__version__" or inspect.ismodule(obj):
            continue
        heading = name
        if inspect.isfunction(obj):  # a Python function: its signature is not in its docstring
            heading += str(inspect.signature(obj))
        out.append(f"### `soc.{heading}`\n")
        out.append(doc_of(obj) + "\n")
        if inspect.isclass(obj):
            for member in sorted(vars(obj)):
                if member.startswith("_") and member != "__init__":
                    continue
                # getattr, not vars(): a static method's own docstring, not staticmethod's.
                value = getattr(obj, member) if not isinstance(vars(obj)[member], property) else vars(obj)[member]
                text = doc_of(value)
                if not text or text.startswith("Initialize self"):
                    continue
                out.append(f"- `{member}`: " + text.replace("\n", "\n  ") + "\n")
        out.append("")
    out.append("### `soc.gym.register()`\n")
    out.append(doc_of(soc.gym.register) + "\n")
    out.append("### `soc.gym.make(env_id, **kwargs)`\n")
    out.append(doc_of(soc.gym.make) + " The ids: " + ", ".join(f"`{k}`" for k in soc.gym.ENVIRONMENTS) + ".\n")
    print("\n".join(out))


if __name__ == "__main__":
    main()
