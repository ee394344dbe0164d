"""The paper's changing maze, step by step from Python, with the frustration agent; plots the
steps per epoch and the agent's frustration with matplotlib.

    PYTHONPATH=build/python python3 examples/python/maze_steps.py [out.png]
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import soc  # noqa: E402

root = os.environ.get("SOC_DATA_DIR") or os.path.join(os.path.dirname(__file__), "..", "..")
layouts = [os.path.join(root, "data", "mazes", f) for f in ("m1.txt", "m2.txt")]
env = soc.MazeEnv(layouts, schedule=[80], cap=5000)
agent = soc.make_agent("frustration", env.observation_space.n)
rng = soc.Rng.stream(0, "maze", "frustration", 0)  # the stream of `soc maze`'s run 0

steps_per_epoch, frustration = [], []
for epoch in range(140):
    state, info = env.reset()
    steps = 0
    while True:
        action = agent.act(state, rng)
        state2, reward, terminated, truncated, info = env.step(action)
        agent.observe(state, action, reward, state2, terminated, info["event"])
        frustration.append(agent.frustration)
        state, steps = state2, steps + 1
        if terminated or truncated:
            break
    steps_per_epoch.append(steps if terminated else 5001)

fig, (top, bottom) = plt.subplots(2, 1, figsize=(9, 6))
top.semilogy(range(1, 141), steps_per_epoch, color="#229954")
top.axvline(80.5, ls="--", color="#444444")
top.set(xlabel="epoch", ylabel="steps to the goal")
bottom.plot(frustration[-2000:], color="#c0392b", lw=0.8)
bottom.set(xlabel="the run's last 2000 steps", ylabel="frustration f")
fig.tight_layout()
out = sys.argv[1] if len(sys.argv) > 1 else "maze_steps.png"
fig.savefig(out, dpi=100)
print(f"epochs 121-140: {sum(steps_per_epoch[120:]) / 20:.1f} steps on average; figure: {out}")
