"""hrisim.VectorEnv (docs/python.md#vectorenv): stacked steps in C++ threads, auto-reset."""
import math

import numpy as np

import hrisim
from test_env import go_to_goal


def same_metrics(a, b):
    return a.keys() == b.keys() and all(
        x == y or (isinstance(x, float) and isinstance(y, float) and math.isnan(x) and math.isnan(y))
        for x, y in ((a[k], b[k]) for k in a))


def test_vector_env_matches_single_envs_and_resets(scenario):
    path = scenario("go-to-goal/crossing.yaml")
    venv = hrisim.VectorEnv(2, path, threads=2)
    obs, info = venv.reset(seed=11)
    assert obs["pose"].shape == (2, 3) and obs["others_pose"].shape == (2, 1, 3)
    assert info["seed"].tolist() == [11, 12]
    singles = [hrisim.Env(path) for _ in range(2)]
    single_obs = [e.reset(seed=11 + k)[0] for k, e in enumerate(singles)]
    finished = [None, None]
    for _ in range(600):
        actions = np.array([go_to_goal({"pose": obs["pose"][k], "goal": obs["goal"][k]}) for k in range(2)])
        obs, rewards, terminated, truncated, info = venv.step(actions)
        for k in range(2):
            if finished[k] is not None:
                continue
            o, r, t, tr, i = singles[k].step(actions[k])
            if t or tr:
                assert terminated[k] or truncated[k]
                assert info["_final_observation"][k]
                final = info["final_observation"][k]
                np.testing.assert_array_equal(final["pose"], o["pose"])
                assert same_metrics(info["final_info"][k]["metrics"], i["metrics"])
                finished[k] = obs["t_s"][k][0]
            else:
                np.testing.assert_array_equal(obs["pose"][k], o["pose"])
                assert rewards[k] == r
        if all(f is not None for f in finished):
            break
    # Auto-reset: the next episode starts at t = 0 with the robot back at its start.
    assert finished == [0.0, 0.0]


def test_unseeded_vector_episodes_are_the_runs_repetitions(scenario):
    path = scenario("go-to-goal/crossing.yaml")
    rows = hrisim.run(path, trials=2)
    venv = hrisim.VectorEnv(2, path, threads=1)
    _, info = venv.reset()
    assert info["seed"].tolist() == [int(r["seed"]) for r in rows]


def test_load_results_reads_columns(scenario, tmp_path):
    hrisim.run(scenario("go-to-goal/crossing.yaml"), trials=2, jobs=2, out=str(tmp_path))
    cols = hrisim.load_results(str(tmp_path))
    assert cols["outcome"].tolist() == ["success", "success"]
    assert cols["robot.time_to_goal_s"].dtype == np.float64 and np.all(cols["robot.time_to_goal_s"] > 10)
