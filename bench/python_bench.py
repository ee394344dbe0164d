#!/usr/bin/env python3
"""The cost of soc from Python (time.perf_counter, best of 5 for the per-call costs, of 3 for whole runs):

- one MazeEnv.step call from Python;
- one full agent step driven from Python (act + step + observe), against the C++ engine;
- soc.run("maze") against `soc maze` for the same runs (the C++ engine under both).

    PYTHONPATH=build/python /usr/bin/python3 bench/python_bench.py
"""
import os
import subprocess
import tempfile
import time

import soc

ROOT = os.path.join(os.path.dirname(__file__), "..")
LAYOUTS = [os.path.join(ROOT, "data", "mazes", f) for f in ("m1.txt", "m2.txt")]


def best(f, repeat=5):
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return min(times)


def env_steps(n=200000):
    env = soc.MazeEnv(["S" + "." * 40 + "G\n"], [], cap=10**9)
    env.reset()
    step = env.step
    for _ in range(n):
        step(3)  # left: a bump, the episode never ends


def agent_loop(epochs=20):
    env = soc.MazeEnv(LAYOUTS, [80], 5000)
    agent = soc.make_agent("frustration", 49)
    rng = soc.Rng(1)
    n = 0
    for _ in range(epochs):
        s, _ = env.reset()
        while True:
            a = agent.act(s, rng)
            s2, r, term, trunc, info = env.step(a)
            agent.observe(s, a, r, s2, term, info["event"])
            s = s2
            n += 1
            if term or trunc:
                break
    return n


n_env = 200000
t_env = best(env_steps)
print(f"MazeEnv.step from Python: {t_env / n_env * 1e9:.0f} ns per call ({n_env / t_env / 1e6:.2f} M calls/s)")
steps = agent_loop()
t_loop = best(agent_loop)
print(f"agent step driven from Python (act + step + observe): {t_loop / steps * 1e9:.0f} ns ({steps / t_loop / 1e6:.2f} M steps/s)")
t_run = best(lambda: soc.run("maze", runs=200, threads=1), repeat=3)
with tempfile.TemporaryDirectory() as tmp:
    t_cli = best(lambda: subprocess.run([os.path.join(ROOT, "build", "soc"), "maze", "--runs", "200", "--threads", "1",
                                         "--quiet", "--out", os.path.join(tmp, "m")], check=True,
                                        stdout=subprocess.DEVNULL), repeat=3)
print(f"soc.run('maze', runs=200, threads=1): {t_run:.2f} s; soc maze --runs 200 --threads 1 (with figures): {t_cli:.2f} s")
