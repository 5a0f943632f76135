"""scripts/plots/compare_planners.py and hrisim_stats.bootstrap_ci (ctest -R plots_python):
intervals reproducible from the fixed seed and right on data with a known answer; COMPARE.md of
several result folders, a crowd's among them, with its box plots."""
import csv
import re
import os
import subprocess
import sys

import numpy as np
import pytest

PLOTS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts", "plots")
sys.path.insert(0, PLOTS)
import hrisim_stats  # noqa: E402


def test_bootstrap_is_reproducible_from_its_seed():
    x = np.random.Generator(np.random.PCG64(7)).normal(size=50)
    a = hrisim_stats.bootstrap_ci(x)
    assert a == hrisim_stats.bootstrap_ci(x)
    assert a != hrisim_stats.bootstrap_ci(x, seed=hrisim_stats.BOOTSTRAP_SEED + 1)
    assert a[0] < x.mean() < a[1]


def test_bootstrap_interval_of_a_rate_matches_the_normal_approximation():
    # 100 of 400: the mean's sd is sqrt(p(1 - p)/n) = 0.02165, so the 95 % interval is
    # 0.25 -/+ 1.96 * 0.02165 = [0.2076, 0.2924]; the percentile bootstrap agrees to its
    # Monte-Carlo error.
    x = np.array([1.0] * 100 + [0.0] * 300)
    lo, hi = hrisim_stats.bootstrap_ci(x)
    assert lo == pytest.approx(0.2076, abs=0.004)
    assert hi == pytest.approx(0.2924, abs=0.004)


def test_bootstrap_of_constant_data_and_of_nothing():
    assert hrisim_stats.bootstrap_ci([3.5] * 12) == (3.5, 3.5)
    lo, hi = hrisim_stats.bootstrap_ci([np.nan, np.nan])
    assert np.isnan(lo) and np.isnan(hi)
    lo, hi = hrisim_stats.bootstrap_ci([1.0, 2.0, 3.0, np.nan], statistic=np.median)
    assert 1.0 <= lo <= 2.0 <= hi <= 3.0


def write_trials(path, crowd, variants, n):
    rng = np.random.Generator(np.random.PCG64(1))
    header = ["trial_id", "scenario", "variant", "seed", "outcome", "sim_time_s", "robot.outcome",
              "robot.time_to_goal_s", "robot.success", "robot.collision", "robot.spl", "robot.path_efficiency",
              "robot.min_distance_to_humans_m", "robot.robot_on_person_personal_violations",
              "robot.min_time_to_collision_s"]
    if crowd:
        header += ["crowd.people", "crowd.mean_speed_mps", "crowd.collisions"]
    else:
        header += ["robot.min_distance_interferer_m", "interferer.outcome"]
    os.makedirs(path, exist_ok=True)
    with open(os.path.join(path, "trials.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        for v, (scale, rate) in variants.items():
            for i in range(n):
                ok = rng.random() < rate
                row = [f"{v}/0/{i}", "crowd-x" if crowd else "e1-x", v, i, "success" if ok else "timeout", 20,
                       "success" if ok else "timeout", scale * (10 + rng.random()) if ok else "", int(ok), 0,
                       0.8 * ok, 0.9, 0.5 + rng.random(), int(rng.integers(0, 3)), "" if i % 3 else 2.5]
                row += [24, 1.1 + 0.1 * rng.random(), int(rng.integers(0, 2))] if crowd else [0.6, "success"]
                w.writerow(row)


def run_compare(args):
    return subprocess.run([sys.executable, os.path.join(PLOTS, "compare_planners.py")] + args,
                          check=True, capture_output=True, text=True).stdout


def test_compare_planners_several_folders_with_a_crowd(tmp_path):
    pytest.importorskip("matplotlib")
    write_trials(tmp_path / "e1", False, {"static": (1.0, 1.0), "mine": (1.5, 0.7)}, 12)
    write_trials(tmp_path / "crowd", True, {"context": (1.0, 0.9)}, 10)
    out = tmp_path / "cmp"
    text = run_compare([str(tmp_path / "e1"), str(tmp_path / "crowd"), "--out", str(out)])
    md = (out / "COMPARE.md").read_text()
    assert md == text.rstrip("\n") or md in text
    assert "None" not in md
    for name in ("e1/static", "e1/mine", "crowd/context"):
        assert name in md
    for metric in ("success rate", "SPL", "path efficiency", "personal-space violations robot→person",
                   "min time to collision [s]", "crowd: people's mean walking speed [m/s]"):
        assert f"| {metric} |" in md, metric
    assert "bootstrap 95 % interval" in md and f"seed {hrisim_stats.BOOTSTRAP_SEED}" in md
    figures = sorted(os.listdir(out / "compare"))
    assert "spl.svg" in figures and "success-rate.svg" in figures
    images = re.findall(r"!\[([^\]]*)\]\(compare/([^)]+)\)", md)  # as the results browser reads them
    assert sorted(f for _, f in images) == figures
    js = (out / "view" / "compare.js").read_text()
    assert js.startswith("HRISIM_COMPARE(") and "<" not in js
    # Reproducible: the same files again.
    first = {f: (out / "compare" / f).read_bytes() for f in figures}
    run_compare([str(tmp_path / "e1"), str(tmp_path / "crowd"), "--out", str(out)])
    assert (out / "COMPARE.md").read_text() == md
    assert {f: (out / "compare" / f).read_bytes() for f in figures} == first


def test_compare_planners_older_form_and_bad_input(tmp_path):
    write_trials(tmp_path / "run", False, {"static": (1.0, 1.0)}, 5)
    run_compare([str(tmp_path / "run"), "robot", "--no-figures"])
    md = (tmp_path / "run" / "COMPARE.md").read_text()
    assert "### Outcomes" in md and "| static | 5 |" in md
    r = subprocess.run([sys.executable, os.path.join(PLOTS, "compare_planners.py"), str(tmp_path / "none")],
                       capture_output=True, text=True)
    assert r.returncode == 2 and "no trials.csv there" in r.stderr
    r = subprocess.run([sys.executable, os.path.join(PLOTS, "compare_planners.py"), str(tmp_path / "run"),
                        "--robot", "nobody"], capture_output=True, text=True)
    assert r.returncode != 0 and "no agent 'nobody'" in r.stderr
