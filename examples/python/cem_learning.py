#!/usr/bin/env python3
"""Learning with numpy alone (docs/python.md#learning): the cross-entropy method (Rubinstein 1999)
over a linear policy that crosses E1's room past the interferer (scenarios/go-to-goal/crossing.yaml).

The policy sees the heading error to the goal, the distance to it, and the nearest person's
position and velocity in the robot's frame; v = max_speed * sigmoid(w_v . f), omega = max_turn *
tanh(w_w . f). Each generation samples `population` weight vectors around the mean, scores each
on the same `episodes` seeds (the return: progress towards the goal, CrowdNav's success,
collision and discomfort terms, and a cost of 0.01 per second), and refits the mean and spread to
the best `elite`. It prints one line per generation; the mean return rises within minutes.

    PYTHONPATH=build/python python3 examples/python/cem_learning.py [--generations 12] [--population 12]
"""
import argparse
import math
import os
import time

import numpy as np

import hrisim

HERE = os.path.dirname(os.path.abspath(__file__))
SCENARIO = os.path.join(HERE, "..", "..", "scenarios", "go-to-goal", "crossing.yaml")
REWARD = dict(hrisim.DEFAULT_REWARD, progress_reward_per_m=1.0)
TIME_COST_PER_S = 0.01
FEATURES = 8


def features(obs):
    x, y, yaw = obs["pose"]
    gx, gy = obs["goal"][:2]
    error = math.remainder(math.atan2(gy - y, gx - x) - yaw, 2 * math.pi)
    c, s = math.cos(yaw), math.sin(yaw)
    rel = obs["others_pose"][:, :2] - (x, y)
    nearest = int(np.argmin(np.where(obs["others_mask"] > 0, np.hypot(rel[:, 0], rel[:, 1]), np.inf)))
    (dx, dy), (vx, vy) = rel[nearest], obs["others_velocity_mps"][nearest]
    return np.array([1.0, math.cos(error), math.sin(error), min(math.hypot(gx - x, gy - y), 2.0),
                     c * dx + s * dy, -s * dx + c * dy, c * vx + s * vy, -s * vx + c * vy])


def act(w, f, limits):
    v = limits["max_speed_mps"] / (1.0 + math.exp(-float(w[:FEATURES] @ f)))
    return [v, limits["max_turn_rate_radps"] * math.tanh(float(w[FEATURES:] @ f))]


def score(env, w, seeds):
    limits = env.spec_info["limits"]
    total = 0.0
    successes = 0
    for seed in seeds:
        obs, _ = env.reset(seed=seed)
        while True:
            obs, reward, terminated, truncated, info = env.step(act(w, features(obs), limits))
            total += reward - TIME_COST_PER_S * info["reward_terms"]["dt_s"]
            if terminated or truncated:
                successes += info["outcome"] == "success"
                break
    return total / len(seeds), successes / len(seeds)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--generations", type=int, default=12)
    ap.add_argument("--population", type=int, default=12)
    ap.add_argument("--elite", type=int, default=4)
    ap.add_argument("--episodes", type=int, default=2)
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()
    # The planar B21 (docs/models.md#b21: 2.8x cheaper to step than the wheeled one) and 30 s
    # per episode keep a generation within a minute on one core.
    env = hrisim.Env(SCENARIO, reward=REWARD, sets={"timing.timeout_s": 30, "agents.robot.model": "b21_planar"})
    rng = np.random.default_rng(args.seed)
    mean, std = np.zeros(2 * FEATURES), np.ones(2 * FEATURES)
    seeds = [1000 + k for k in range(args.episodes)]
    start = time.time()
    print("generation  mean_return  best_return  mean_policy_return  mean_policy_success  elapsed_s")
    for g in range(args.generations):
        samples = mean + std * rng.standard_normal((args.population, 2 * FEATURES))
        returns = np.array([score(env, w, seeds)[0] for w in samples])
        elite = samples[np.argsort(returns)[-args.elite:]]
        mean, std = elite.mean(axis=0), elite.std(axis=0) + 0.05
        r, s = score(env, mean, seeds)
        print("%10d  %11.3f  %11.3f  %18.3f  %19.2f  %9.1f" % (g, returns.mean(), returns.max(), r, s, time.time() - start),
              flush=True)


if __name__ == "__main__":
    main()
