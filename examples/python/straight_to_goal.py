#!/usr/bin/env python3
"""examples/planners/straight_to_goal.py as an in-process policy (docs/python.md): turn to the
goal and drive (go_to_goal's law), slowing down as the gap to the nearest person ahead shrinks."""
import math
import os
import sys

import hrisim


def policy(obs, limits, radius_m=0.26, slow_gap_m=1.0, stop_gap_m=0.3):
    (x, y, yaw), (gx, gy) = obs["pose"], obs["goal"][:2]
    error = math.remainder(math.atan2(gy - y, gx - x) - yaw, 2 * math.pi)
    v = min(math.hypot(gx - x, gy - y), limits["max_speed_mps"]) if abs(error) < 0.2 else 0.0
    for (ox, oy, _), r, human, seen in zip(obs["others_pose"], obs["others_radius_m"], obs["others_is_human"], obs["others_mask"]):
        if seen and human and abs(math.remainder(math.atan2(oy - y, ox - x) - yaw, 2 * math.pi)) <= math.pi / 2:
            gap = math.hypot(ox - x, oy - y) - radius_m - r
            v *= min(1.0, max(0.0, (gap - stop_gap_m) / (slow_gap_m - stop_gap_m)))
    return [v, 2.0 * error]


scenario = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "..", "scenarios", "go-to-goal", "crossing.yaml")
env = hrisim.Env(scenario)
obs, info = env.reset(seed=1)
while True:
    obs, reward, terminated, truncated, info = env.step(policy(obs, env.spec_info["limits"]))
    if terminated or truncated:
        break
print(info["outcome"], {k: info["metrics"][k] for k in ("robot.time_to_goal_s", "robot.min_distance_to_humans_m")})
