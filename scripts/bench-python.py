#!/usr/bin/env python3
"""The Python module's speed (docs/python.md#speed): environment steps per second on E1's crossing
with the wheeled and the planar B21 and in a 50-person crowd, the step's overhead against the same
trials run by the C++ runner, and VectorEnv(2) against one environment.

    PYTHONPATH=build/python python3 scripts/bench-python.py [--trials 3]

The Env is driven by go_to_goal's law in Python (tests/python/test_env.py), so its episodes are
the very trials `hrisim run` makes (the parity test); the overhead is the Env's time per trial
over RunTrial's (the runner's trial, `_core.time_trials`), both on this thread, in interleaved
rounds, each side's fastest round. Times are CPU seconds of this thread (time.thread_time) and
wall seconds: the CPU time does not count waiting for a core on a loaded machine.
"""
import argparse
import math
import os
import sys
import tempfile
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "tests", "python"))
import hrisim  # noqa: E402
from test_env import go_to_goal  # noqa: E402


def crowd_corridor(n, path):
    """tests/bench/bench_crowd.cpp's corridor: n social-force people shuttling, a go_to_goal robot."""
    lines = ["world: %s/models/worlds/crowd_corridor.xml" % ROOT, "timing: {timeout_s: 60}", "agents:",
             "  - {name: robot, kind: robot, start: robot_west, goal: robot_east, limits: {max_speed_mps: 0.5, "
             "max_accel_mps2: 0.5, max_turn_rate_radps: 1.0}, controller: {type: go_to_goal}}"]
    for k in range(n):
        east = k % 2 == 0
        i = k // 2
        x = -0.5 - 0.7 * (i // 5) if east else 20.5 + 0.7 * (i // 5)
        y0 = -1.6 + 0.8 * (i % 5)
        lines.append("  - {name: p%d, kind: human, start: [%r, %r], behaviour: {type: social_force, goals: [%s, %s], "
                     "cycle: true, goal_jitter_m: [1.2, 1.5], wait_s: [0, 4], start_jitter_s: 10}}"
                     % (k, x, y0, "east_area" if east else "west_area", "west_area" if east else "east_area"))
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return path


def env_trials(path, sets, trials):
    env = hrisim.Env(path, sets=sets)
    steps = 0
    wall = cpu = policy_cpu = 0.0
    sim = 0.0
    for _ in range(trials):
        w0, c0 = time.perf_counter(), time.thread_time()
        obs, info = env.reset()
        while True:
            p0 = time.thread_time()
            a = go_to_goal(obs)
            policy_cpu += time.thread_time() - p0
            obs, reward, terminated, truncated, info = env.step(a)
            steps += 1
            if terminated or truncated:
                break
        wall += time.perf_counter() - w0
        cpu += time.thread_time() - c0
        sim += info["metrics"]["sim_time_s"]
    return dict(steps=steps, wall_s=wall, cpu_s=cpu, policy_cpu_s=policy_cpu, sim_s=sim)


def vector_steps(path, sets, n, steps, threads):
    venv = hrisim.VectorEnv(n, path, sets=sets, threads=threads)
    obs, _ = venv.reset()
    w0 = time.perf_counter()
    for _ in range(steps):
        actions = np.array([go_to_goal({"pose": obs["pose"][k], "goal": obs["goal"][k]}) for k in range(n)])
        obs, *_ = venv.step(actions)
    return n * steps / (time.perf_counter() - w0)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--trials", type=int, default=3)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--vector-steps", type=int, default=1500)
    args = ap.parse_args()
    tmp = tempfile.mkdtemp(prefix="hrisim-bench-python-")
    crossing = os.path.join(ROOT, "scenarios", "go-to-goal", "crossing.yaml")
    cases = [
        ("E1, wheeled B21", crossing, {}),
        ("E1, planar B21", crossing, {"agents.robot.model": "b21_planar"}),
        ("crowd, 50 people", crowd_corridor(50, os.path.join(tmp, "crowd50.yaml")), {}),
    ]
    print("| case | Env steps/s (wall) | Env steps/s (CPU) | C++ trial wall / CPU | Env trial wall / CPU | Env overhead wall / CPU "
          "| of it the Python policy (CPU) | VectorEnv(1) steps/s | VectorEnv(2) steps/s | speed-up |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for name, path, sets in cases:
        # Interleaved rounds, each side's fastest round: the least disturbed by the machine's load.
        cpp_rounds, env_rounds = [], []
        for _ in range(args.rounds):
            cpp_rounds.append(hrisim._core.time_trials(path, "", hrisim._sets(sets), args.trials))
            env_rounds.append(env_trials(path, sets, args.trials))
        cpp = min(cpp_rounds, key=lambda r: r["cpu_s"])
        e = min(env_rounds, key=lambda r: r["cpu_s"])
        n = args.trials
        cpp_wall, cpp_cpu = min(r["wall_s"] for r in cpp_rounds) / n, cpp["cpu_s"] / n
        env_wall, env_cpu = min(r["wall_s"] for r in env_rounds) / n, e["cpu_s"] / n
        one = vector_steps(path, sets, 1, args.vector_steps, 1)
        two = vector_steps(path, sets, 2, args.vector_steps, 2)
        print("| %s | %.0f | %.0f | %.3f / %.3f s | %.3f / %.3f s | %+.1f / %+.1f %% | %.1f %% | %.0f | %.0f | %.2f× |" % (
            name, e["steps"] / e["wall_s"], e["steps"] / e["cpu_s"], cpp_wall, cpp_cpu, env_wall, env_cpu,
            100 * (env_wall / cpp_wall - 1), 100 * (env_cpu / cpp_cpu - 1), 100 * e["policy_cpu_s"] / (n * cpp_cpu),
            one, two, two / one), flush=True)


if __name__ == "__main__":
    main()
