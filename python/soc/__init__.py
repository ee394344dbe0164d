"""soc: sense of control. Frustration-regulated exploration and learning (Grzyb et al. 2011).

The C++ core, from Python: the frustration module, softmax sampling, the agents by name, the maze
and reaching environments in the Gymnasium convention, and every experiment of the soc command.
The API reference is docs/python.md (generated from these docstrings).
"""
import os as _os

_here = _os.path.dirname(__file__)
if "SOC_DATA_DIR" not in _os.environ and _os.path.isdir(_os.path.join(_here, "share", "configs")):
    _os.environ["SOC_DATA_DIR"] = _os.path.join(_here, "share")

from ._soc import (  # noqa: E402
    Agent,
    ConfigError,
    Discrete,
    Frustration,
    MazeEnv,
    ReachingEnv,
    Rng,
    Temperature,
    __version__,
    data_file,
    error_factor,
    experiments,
    make_agent,
    softmax_entropy,
    softmax_probabilities,
    softmax_sample,
)
from . import gym  # noqa: E402,F401


def _toml(value):
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float)):
        return repr(value)
    if isinstance(value, str):
        return '"' + value.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_toml(v) for v in value) + "]"
    raise ConfigError(f"override value {value!r}: expected a number, a bool, a string or a list")


def run(name, runs=None, seed=0, threads=0, overrides=None, with_claims=False, sweep=False, **keys):
    """Runs the experiment `name` ('maze', 'reaching', 'infants', 'helplessness', 'compare') as the soc
    command does, with its default configuration, and returns its summary table.

    `runs` (default: the configuration's), `seed` and `threads` (0: every core) are the command's
    --runs, --seed and --threads; `sweep=True` runs compare's parameter sweep (compare only).
    `overrides` is a dict of configuration keys (dotted, as for --set) to values; keyword arguments
    are more overrides with '__' for the dots: agents__frustration__leak=0.5. The C++ run releases
    the GIL. Returns the experiment's summary.csv (compare: curves.csv; the sweep: sweep.csv) as a
    pandas DataFrame when pandas is installed, else a dict of NumPy arrays; with `with_claims=True`,
    a pair (summary, claims), claims a list of dicts with the keys id, description, value,
    comparison, threshold and verdict ('PASS', 'FAIL' or 'SKIP').
    """
    sets = []
    for key, value in dict(overrides or {}, **{k.replace("__", "."): v for k, v in keys.items()}).items():
        sets.append(f"{key}={_toml(value)}")
    summary, claims = _soc._run(name, runs, seed, threads, sets, sweep)
    try:
        import pandas  # noqa: F401

        summary = pandas.DataFrame(summary)
    except ImportError:
        pass
    return (summary, claims) if with_claims else summary


from . import _soc  # noqa: E402

__all__ = [
    "Agent", "ConfigError", "Discrete", "Frustration", "MazeEnv", "ReachingEnv", "Rng", "Temperature",
    "__version__", "data_file", "error_factor", "experiments", "gym", "make_agent", "run", "softmax_entropy",
    "softmax_probabilities", "softmax_sample",
]
