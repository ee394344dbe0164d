"""The frustration module in a hand-written agent: a two-armed bandit whose arms swap halfway.

The agent keeps its own value estimates; soc.Frustration only tells it the softmax temperature.
A failure raises frustration, a success lowers it. After the swap the once-good arm keeps failing,
frustration climbs, the temperature rises, and the agent tries the other arm.

    PYTHONPATH=build/python python3 examples/python/bandit.py
"""
import soc

frustration = soc.Frustration(leak=0.3, floor=0.02, scale=0.2)
rng = soc.Rng(2011)
value = [0.0, 0.0]
alpha = 0.1
trials = 2000
better = [0, 0]
peak = 0.0
for t in range(trials):
    swapped = t >= trials // 2
    p_reward = (0.2, 0.8) if swapped else (0.8, 0.2)
    arm = soc.softmax_sample(value, frustration.temperature, rng)
    reward = 1.0 if rng.uniform() < p_reward[arm] else 0.0
    value[arm] += alpha * (reward - value[arm])
    frustration.update(-1.0 if reward > 0 else 1.0)
    if swapped:
        peak = max(peak, frustration.value)
    better[swapped] += arm == (1 if swapped else 0)
before, after = 2 * better[0] / trials, 2 * better[1] / trials
print(f"better arm chosen: {before:.2f} before the swap, {after:.2f} after it; peak frustration after it {peak:.2f}")
raise SystemExit(0 if before > 0.6 and after > 0.6 else 1)
