import math
import sys

import numpy as np
import pytest

import soc


def test_frustration_matches_the_cpp_exact_values():
    # The same hand-computed values as tests/core/frustration_test.cpp.
    f = soc.Frustration(leak=1.0, dt=1.0, scheme="exact")
    assert f.update(0.1) == pytest.approx(0.06321205588285576, abs=1e-16)
    assert f.update(-0.5) == pytest.approx(-0.29280586362079586, abs=1e-16)
    assert f.update(10.0) == pytest.approx(6.213488330805037, abs=1e-15)
    assert f.value == pytest.approx(6.213488330805037, abs=1e-15)
    assert f.e_f() == pytest.approx(1 - math.exp(-6.213488330805037 / 2), abs=1e-15)
    g = soc.Frustration(leak=2.0, dt=0.5)  # keep e^-1, gain (1 - e^-1) / 2, as in the C++ test
    assert g.update(1.0) == pytest.approx(0.31606027941427883, abs=1e-16)
    assert g.update(1.0) == pytest.approx(0.43233235838169365, abs=1e-16)
    e = soc.Frustration(leak=1.0, scheme="euler")
    assert e.update(0.1) == 0.1 and e.update(-0.5) == -0.5
    # E_f as the model uses it, a factor in [0, 1]: 0 for the negative f after a bump.
    assert e.value == -0.5 and e.e_f() == 0.0


def test_frustration_drives_temperature_and_regime():
    f = soc.Frustration(leak=0.0, floor=0.01, regimes={"frustrated_above": 1.0, "helpless_above": 3.0,
                                                       "helpless_after": 2})
    assert f.temperature == 0.01 and f.regime == "control"
    f.update(2.0)
    assert f.temperature == 2.0 and f.regime == "frustrated"
    f.update(2.0)
    f.update(0.0)
    assert f.regime == "helpless"
    f.reset()
    assert f.value == 0.0


def test_frustration_signal_variants():
    # The hand-computed values of tests/core/signal_test.cpp.
    pe = soc.Frustration(leak=0.0, prediction_error=2.0)
    assert pe.update(0.1, td_error=-0.5) == pytest.approx(1.1, abs=1e-15)
    nr = soc.Frustration(leak=0.0, minimum=0.0)
    nr.update(0.25)
    assert nr.update(-1e6) == 0.0 and nr.fast == 0.0
    two = soc.Frustration(leak=1.0, slow_leak=0.5)
    assert two.update(1.0) == pytest.approx(math.exp(-0.5) - math.exp(-1.0), abs=1e-15)
    assert two.slow == pytest.approx(2 * (1 - math.exp(-0.5)), abs=1e-15)
    with pytest.raises(soc.ConfigError, match="slow_leak"):
        soc.Frustration(leak=1.0, slow_leak=2.0)
    with pytest.raises(soc.ConfigError, match="minimum"):
        soc.Frustration(initial=0.0, minimum=1.0)
    with pytest.raises(soc.ConfigError, match="td_error"):
        pe.update(0.0, td_error=float("nan"))


def test_softmax_sampling_and_probabilities():
    p = soc.softmax_probabilities([0.0, 1.0], 1.0)
    assert isinstance(p, np.ndarray)
    assert p[1] == pytest.approx(math.e / (1 + math.e), abs=1e-15)
    rng = soc.Rng(42)
    counts = np.bincount([soc.softmax_sample(np.array([0.0, 1.0]), 1.0, rng) for _ in range(20000)], minlength=2)
    assert counts[1] / 20000 == pytest.approx(p[1], abs=0.015)
    assert soc.softmax_entropy([1.0, 1.0, 1.0, 1.0], 1.0) == pytest.approx(math.log(4))
    t = soc.Temperature("annealed", tau0=9.0, decay=0.9, floor=0.05)
    t.advance()
    assert t.current() == pytest.approx(8.1)


def test_bad_arguments_raise_config_error_naming_the_parameter():
    with pytest.raises(soc.ConfigError, match="leak"):
        soc.Frustration(leak=-1.0)
    with pytest.raises(soc.ConfigError, match="floor"):
        soc.Frustration(floor=0.0)
    with pytest.raises(soc.ConfigError, match="scheme"):
        soc.Frustration(scheme="rk4")
    with pytest.raises(soc.ConfigError, match="temperature"):
        soc.softmax_sample([0.0, 1.0], 0.0, soc.Rng(1))
    with pytest.raises(soc.ConfigError, match="laek"):
        soc.make_agent("frustration", 49, laek=0.5)
    with pytest.raises(soc.ConfigError, match="epsilon"):
        soc.make_agent("epsilon-greedy", 49, epsilon=2.0)
    with pytest.raises(soc.ConfigError, match="unknown agent.*known: frustration, annealed, constant, q-softmax"):
        soc.make_agent("sarsa", 49)
    assert issubclass(soc.ConfigError, ValueError)


@pytest.mark.parametrize("name", ["frustration", "annealed", "constant", "q-softmax", "epsilon-greedy", "meta",
                                  "meta-simple", "vdbe", "dyna-q+", "dyna-q", "ucb"])
def test_every_catalogue_name_makes_an_agent_that_learns_a_one_state_task(name):
    """Each name the catalogue gives Python builds its agent; on one state with a rewarded action 1,
    the learned values rank that action first."""
    a = soc.make_agent(name, 1, 2)
    rng = soc.Rng(2)
    for _ in range(300):
        action = a.act(0, rng)
        a.observe(0, action, 1.0 if action == 1 else 0.0, 0, True, "goal" if action == 1 else "move")
    q = a.q[0]
    assert q[1] > q[0], (name, q)


def test_make_agent_presets_of_aliases():
    """An alias presets one key unless given: dyna-q is Dyna-Q+ with kappa = 0."""
    with pytest.raises(soc.ConfigError, match="kappa"):
        soc.make_agent("dyna-q", 4, kappa=-1.0)
    with pytest.raises(soc.ConfigError, match="beta_scale"):
        soc.make_agent("meta-simple", 4, beta_scale=0.0)


def test_agent_calls_are_range_checked():
    a = soc.make_agent("epsilon-greedy", 4)
    rng = soc.Rng(1)
    with pytest.raises(soc.ConfigError, match="state"):
        a.act(10**6, rng)
    with pytest.raises(soc.ConfigError, match="next_state"):
        a.observe(0, 1, 0.0, 10**7, False)
    with pytest.raises(soc.ConfigError, match="action"):
        a.observe(0, 9, 0.0, 1, False)
    with pytest.raises(soc.ConfigError, match="event"):
        a.observe(0, 1, 0.0, 1, False, 3)
    with pytest.raises(soc.ConfigError, match="states"):
        soc.make_agent("frustration", 0)


def test_an_agent_holds_one_reference_to_its_stream():
    a = soc.make_agent("epsilon-greedy", 2, 2)
    rng = soc.Rng(1)
    a.act(0, rng)
    held = sys.getrefcount(rng)
    for _ in range(1000):
        a.act(0, rng)
    assert sys.getrefcount(rng) == held  # not one more per call
    a.act(0, soc.Rng(2))
    assert sys.getrefcount(rng) == held - 1  # the agent now holds the other stream


def test_dyna_plans_with_a_stream_it_keeps_alive():
    a = soc.make_agent("dyna-q+", 2, 2)
    a.act(0, soc.Rng(7))  # a temporary stream: the agent keeps it alive for its planning
    a.observe(0, 1, 1.0, 1, True)
    q = a.q
    assert q.shape == (2, 2)
    # alpha 0.5: the real backup alone gives 0.5; the planning backups replay it (1 - 2^-k) and
    # give the untried action of state 0 its bonus, which it bootstraps from Q(0, 1).
    assert q[0, 1] > 0.5 and math.log2(1 - q[0, 1]).is_integer()
    assert 0 < q[0, 0] < q[0, 1]
    assert (q[1] == 0).all()
    a.reset()
    assert (a.q == 0).all()
    a.observe(0, 1, 1.0, 1, True)  # no act() since reset(): no planning, and no stale stream
    assert a.q.tolist() == [[0.0, 0.5], [0.0, 0.0]]


@pytest.mark.parametrize("clone", ["pickle", "deepcopy", "copy"])
def test_rng_and_frustration_pickle_and_copy_mid_stream(clone):
    """A checkpoint: a pickled (or copied) stream or integrator continues exactly as the original."""
    import copy
    import pickle

    make = {"pickle": lambda o: pickle.loads(pickle.dumps(o)), "deepcopy": copy.deepcopy, "copy": copy.copy}[clone]
    rng = soc.Rng(11)
    for _ in range(5):
        rng.uniform()
    f = soc.Frustration(leak=0.5, floor=0.01, slow_leak=0.1, minimum=-3.0, regimes={"elation_drop": 0.5})
    for x in (1.0, 2.0, -0.5, 3.0, 4.0, -6.0):
        f.update(x)
    r2, f2 = make(rng), make(f)
    assert r2 is not rng and f2 is not f
    assert [r2.uniform() for _ in range(1000)] == [rng.uniform() for _ in range(1000)]
    assert (f2.value, f2.fast, f2.slow, f2.regime) == (f.value, f.fast, f.slow, f.regime)
    for x in (0.2, -4.0, 5.0, 0.0, -9.0, 2.0):
        assert f2.update(x) == f.update(x)
        assert f2.regime == f.regime and f2.temperature == f.temperature


def test_a_bad_pickled_state_is_refused():
    import pickle

    with pytest.raises(soc.ConfigError, match="Rng state"):
        pickle.loads(pickle.dumps(soc.Rng(1)).replace(b"1 0 0", b"1 x 0"))


CATALOGUE_NAMES = ["frustration", "annealed", "constant", "q-softmax", "epsilon-greedy", "meta", "meta-simple", "vdbe",
                   "dyna-q+", "dyna-q", "ucb"]


@pytest.mark.parametrize("clone", ["pickle", "deepcopy"])
@pytest.mark.parametrize("name", CATALOGUE_NAMES)
def test_agents_pickle_and_copy_mid_run(name, clone):
    """A checkpoint of an agent (what it has learned: values, counts, model, controller) continues exactly as
    the original, with the parameters it was made with; for multiprocessing and for saving a run."""
    import copy
    import pickle

    make = {"pickle": lambda o: pickle.loads(pickle.dumps(o)), "deepcopy": copy.deepcopy}[clone]
    env = soc.MazeEnv([soc.data_file("data/mazes/m1.txt")], cap=200)
    params = {"leak": 0.5, "outcomes": {"move": 0.2, "bump": -1.0, "goal": 5.0}} if name == "frustration" else {}
    agent = soc.make_agent(name, env.observation_space.n, **params)
    rng = soc.Rng(4)

    def play(a, e, r, steps):
        actions = []
        s, _ = e.reset() if e.epoch == 0 else (e._last, None)
        for _ in range(steps):
            act = a.act(s, r)
            s2, reward, terminated, truncated, info = e.step(act)
            a.observe(s, act, reward, s2, terminated, info["event"])
            actions.append(act)
            s = e.reset()[0] if terminated or truncated else s2
        e._last = s
        return actions

    play(agent, env, rng, 500)
    twin, twin_env, twin_rng = make(agent), make(env), make(rng)
    assert (twin.q == agent.q).all()
    same = lambda x, y: x == y or (np.isnan(x) and np.isnan(y))  # noqa: E731
    assert same(twin.temperature, agent.temperature) and same(twin.frustration, agent.frustration)
    assert play(twin, twin_env, twin_rng, 500) == play(agent, env, rng, 500)
    assert (twin.q == agent.q).all()


def test_a_bad_pickled_agent_is_refused():
    import pickle

    agent = soc.make_agent("vdbe", 4)
    name, states, actions, params, state = agent.__getstate__()
    for bad, match in ((state[:-1], "ends before"), (np.append(state, 0.0), "more than"),
                       (np.where(np.arange(len(state)) == 0, np.nan, state), "not finite")):
        fresh = soc.Agent.__new__(soc.Agent)
        with pytest.raises(ValueError, match=match):
            fresh.__setstate__((name, states, actions, params, bad))
    with pytest.raises(soc.ConfigError, match="unknown agent"):
        soc.Agent.__new__(soc.Agent).__setstate__(("sarsa", states, actions, params, state))
    assert pickle.loads(pickle.dumps(agent)).q.shape == (4, 4)


def test_a_pickled_agent_keeps_the_parameters_it_was_made_with():
    import pickle

    outcomes = {"move": 0.2, "bump": -1.0, "goal": 5.0}
    agent = soc.make_agent("frustration", 4, outcomes=outcomes)
    outcomes["bump"] = 100.0  # the caller's dict changes afterwards; the agent was made with -1.0
    copy = pickle.loads(pickle.dumps(agent))
    copy.observe(0, 0, 0.0, 1, False, "bump")
    agent.observe(0, 0, 0.0, 1, False, "bump")
    assert copy.frustration == agent.frustration < 0


def test_comparison_statistics_against_hand_computed_values():
    """soc's statistics of "A beats B" (soc/core/comparison.hpp), as Python gets them."""
    assert soc.interquartile_mean([8, 1, 7, 2, 6, 3, 5, 4]) == 4.5  # the mean of 3, 4, 5, 6
    assert soc.interquartile_mean([100, 2, 3, 4, 1]) == 3.0
    assert soc.probability_of_improvement([1, 2], [2, 3]) == 0.875  # fewer is better: 3.5 of 4 pairs
    assert soc.probability_of_improvement([1, 2], [2, 3], better="higher") == 0.125
    value, low, high = soc.mean_difference([2, 2, 2], [1, 1], soc.Rng(0))
    assert (value, low, high) == (1.0, 1.0, 1.0)
    value, low, high = soc.mean_difference([1, 2, 3], [0, 0, 4], soc.Rng(0), paired=True)
    assert value == pytest.approx(2 / 3) and -1.0 <= low <= value <= high <= 2.0
    with pytest.raises(soc.ConfigError, match="'lower' or 'higher'"):
        soc.probability_of_improvement([1], [2], better="less")
    with pytest.raises(soc.ConfigError, match="same size"):
        soc.mean_difference([1, 2], [1], soc.Rng(0), paired=True)
