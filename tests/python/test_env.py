"""hrisim.Env against the C++ trial (docs/python.md): parity, determinism, errors, spaces."""
import math
import os

import numpy as np
import pytest

import hrisim

CONTROLLER_OWN = ("robot.planner_steps", "robot.velocity_replies", "robot.path_changes")


def wrap(a):
    """hrisim's WrapAngle (common/types.h), to the bit."""
    a = math.fmod(a + math.pi, 2.0 * math.pi)
    if a < 0.0:
        a += 2.0 * math.pi
    return a - math.pi


def go_to_goal(obs):
    """go_to_goal's law with its defaults (agents/robot_controllers/go_to_goal.cpp)."""
    x, y, yaw = obs["pose"]
    gx, gy, _ = obs["goal"]
    dx, dy = gx - x, gy - y
    error = wrap(math.atan2(dy, dx) - yaw)
    v = 1.0 * math.sqrt(dx * dx + dy * dy) if abs(error) < 0.2 else 0.0
    return [v, 2.0 * error]


def csv_text(v):
    """A metric as trials.csv writes it (results/trials_csv.cpp FormatMetricValue)."""
    if isinstance(v, str):
        return v
    if math.isnan(v):
        return ""
    if math.isinf(v):
        return "inf" if v > 0 else "-inf"
    return "%.9g" % v


def run_episode(env, policy, seed=None):
    obs, info = env.reset(seed=seed)
    steps = 0
    while True:
        obs, reward, terminated, truncated, info = env.step(policy(obs))
        steps += 1
        if terminated or truncated:
            return info, steps


# E1's crossing with go_to_goal, both control loops on their own clocks and the person's start
# jittered, so the robot's control ticks fall off the common phase.
JITTER = {"timing.control_phase_jitter": True, "agents.interferer.behaviour.start_jitter_s": 1.0}


def test_go_to_goal_commands_reproduce_the_cpp_trials(scenario, tmp_path):
    path = scenario("go-to-goal/crossing.yaml")
    rows = hrisim.run(path, trials=2, jobs=1, sets=JITTER, out=str(tmp_path / "cpp"))
    assert len(rows) == 2
    raw = {}
    import csv
    with open(tmp_path / "cpp" / "trials.csv", newline="") as f:
        for r in csv.DictReader(f):
            raw[r["trial_id"]] = r
    env = hrisim.Env(path, sets=JITTER)
    for row in rows:
        info, steps = run_episode(env, go_to_goal)  # unseeded: the run's repetitions, in order
        text = raw[row["trial_id"]]
        assert info["seed"] == int(text["seed"])
        assert info["outcome"] == text["outcome"] == "success"
        compared = 0
        for name, value in info["metrics"].items():
            if name in CONTROLLER_OWN:
                continue
            assert csv_text(value) == text[name], name
            compared += 1
        assert compared > 40
        assert info["metrics"]["robot.planner_steps"] == steps


def test_same_seed_same_observations(scenario):
    path = scenario("crowd-crossing.yaml")
    def trace(seed):
        env = hrisim.Env(path, max_others=8)
        rng = np.random.default_rng(5)
        obs, _ = env.reset(seed=seed)
        out = [obs]
        for _ in range(30):
            obs, reward, terminated, truncated, _ = env.step(env.action_space.sample() * 0 + rng.uniform([0, -1], [0.5, 1]))
            out.append(obs)
            if terminated or truncated:
                break
        return out
    a, b, c = trace(7), trace(7), trace(8)
    assert len(a) == len(b)
    for x, y in zip(a, b):
        for k in x:
            np.testing.assert_array_equal(x[k], y[k], err_msg=k)
    assert any(not np.array_equal(x["others_pose"], y["others_pose"]) for x, y in zip(a, c))


def test_observation_matches_its_space(scenario):
    env = hrisim.Env(scenario("go-to-goal/crossing.yaml"))
    obs, info = env.reset(seed=3)
    assert set(obs) == set(env.observation_space.spaces)
    for k, space in env.observation_space.spaces.items():
        assert obs[k].shape == space.shape, k
        assert obs[k].dtype == space.dtype, k
    np.testing.assert_allclose(obs["pose"][:2], [0.0, 2.4], atol=1e-6)
    np.testing.assert_allclose(obs["goal"][:2], [3.5, 2.4], atol=1e-9)
    assert obs["others_mask"].tolist() == [1] and obs["others_is_human"].tolist() == [1]
    assert obs["map_occupied"].any() and not obs["map_occupied"].flags.writeable
    assert env.action_space.high[0] == pytest.approx(0.2)
    obs2, reward, terminated, truncated, info = env.step([0.2, 0.0])
    assert obs2["t_s"][0] == pytest.approx(0.05)
    assert not terminated and not truncated
    assert set(info["reward_terms"]) >= {"progress_m", "collision_onsets", "min_gap_to_humans_m"}


def test_errors_carry_hrisim_messages(scenario, tmp_path):
    with pytest.raises(hrisim.ConfigError, match="no agent 'nobody'"):
        hrisim.Env(scenario("go-to-goal/crossing.yaml"), agent="nobody")
    with pytest.raises(hrisim.ConfigError, match="is a person"):
        hrisim.Env(scenario("go-to-goal/crossing.yaml"), agent="interferer")
    bad = tmp_path / "bad.yaml"
    text = open(scenario("go-to-goal/crossing.yaml")).read().replace("../../models", os.path.join(
        os.path.dirname(scenario("x")), "..", "models")).replace("timeout_s: 60", "timeout_s: 60, colour: red")
    bad.write_text(text)
    with pytest.raises(hrisim.ConfigError, match=r"bad\.yaml:\d+:\d+"):
        hrisim.Env(str(bad))
    env = hrisim.Env(scenario("go-to-goal/crossing.yaml"))
    with pytest.raises(RuntimeError, match="reset"):
        env.step([0.1, 0.0])
    env.reset(seed=1)
    with pytest.raises(ValueError, match="finite"):
        env.step([float("nan"), 0.0])
    with pytest.raises(ValueError, match=r"\[v_mps, omega_radps\]"):
        env.step([0.1])


def test_path_actions_follow_hanps_local_planner(scenario):
    env = hrisim.Env(scenario("go-to-goal/crossing.yaml"), action="path")
    obs, _ = env.reset(seed=2)
    # The same path at every step keeps the progress along it: one path change.
    info, steps = run_episode(env, lambda o: [[0.0, 2.4], o["goal"][:2]], seed=2)
    assert info["outcome"] == "success"
    assert info["metrics"]["robot.path_changes"] == 1
    # One point means "go there from here": a new path every step.
    info, steps = run_episode(env, lambda o: o["goal"][:2], seed=2)
    assert info["outcome"] == "success"
    assert info["metrics"]["robot.path_changes"] == steps


def test_reward_terms_and_callable(scenario):
    weights = dict(hrisim.DEFAULT_REWARD, progress_reward_per_m=1.0)
    env = hrisim.Env(scenario("go-to-goal/crossing.yaml"), reward=weights)
    obs, _ = env.reset(seed=4)
    progress = 0.0
    while True:
        obs, r, term, trunc, info = env.step(go_to_goal(obs))
        t = info["reward_terms"]
        progress += t["progress_m"]
        # CrowdNav's chain (docs/python.md#reward): timeout, else collision, else success, else discomfort.
        expected = t["progress_m"]
        if t["timeout"]:
            expected += weights["timeout_penalty"]
        elif t["collision_onsets"] > 0:
            expected += weights["collision_penalty"]
        elif t["reached_goal"]:
            expected += weights["success_reward"]
        elif t["min_gap_to_humans_m"] < 0.2:
            expected += (t["min_gap_to_humans_m"] - 0.2) * 0.5 * t["dt_s"]
        assert r == pytest.approx(expected, abs=1e-12)
        if term or trunc:
            break
    assert t["reached_goal"] and r > 0.9
    # Progress sums to the start's distance to the goal minus what the goal tolerance leaves.
    final = math.dist(obs["pose"][:2], obs["goal"][:2])
    assert progress == pytest.approx(3.5 - final, abs=1e-9) and final < 0.06
    calls = []
    env = hrisim.Env(scenario("go-to-goal/crossing.yaml"), reward=lambda o, i: calls.append(1) or 2.0)
    env.reset(seed=1)
    assert env.step([0.1, 0.0])[1] == 2.0 and calls


def test_render_returns_rgb(scenario):
    env = hrisim.Env(scenario("go-to-goal/crossing.yaml"), render_mode="rgb_array", render_size=(160, 120))
    env.reset(seed=1)
    image = env.render()
    assert image.shape == (120, 160, 3) and image.dtype == np.uint8
    assert image.std() > 1.0
