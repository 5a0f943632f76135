#!/usr/bin/env python3
"""A random policy in E1's crossing (docs/python.md): the Gymnasium loop, nothing else.

    PYTHONPATH=build/python python3 examples/python/random_policy.py [scenario.yaml]
"""
import os
import sys

import hrisim

HERE = os.path.dirname(os.path.abspath(__file__))
scenario = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "..", "..", "scenarios", "go-to-goal", "crossing.yaml")
env = hrisim.Env(scenario, sets={"timing.timeout_s": 20})
env.action_space.seed(1)
for episode in range(3):
    obs, info = env.reset(seed=episode)
    total, steps = 0.0, 0
    while True:
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        total, steps = total + reward, steps + 1
        if terminated or truncated:
            break
    m = info["metrics"]
    print("episode %d: %s after %d steps (%.1f s), return %.3f, path %.2f m, min distance to person %.2f m"
          % (episode, info["outcome"], steps, m["sim_time_s"], total, m["robot.path_length_m"],
             m["robot.min_distance_to_humans_m"]))
