#!/usr/bin/python3
"""The robot among recorded people (issue 25 part 3; docs/recordings.md#the-robot-among-recorded-people).

Episodes = time windows of a recorded scene x robot start/goal pairs across its main flow (the
pair `hrisim import-recording` chooses, both ways), listed in OUT/episodes.csv with their seed.
Each episode is imported (people `replay`, each handed to a social-force walker once the robot
is within --react-within metres), and run with four variants of the robot: hanp with ContextCost
(keep-distance 1.3 m, E5's), hanp with Static (stop-in-front 1.0 m, E5's), go_to_goal, and the
external planner (controller type external running examples/planners/straight_to_goal.py,
docs/external-planners.md). The
standard metrics land in OUT/<episode>/results/trials.csv; OUT/summary.csv has one row per
episode and variant (outcome, robot success, time to goal, min distance to people, how many
people reacted and for how long).

Usage: /usr/bin/python3 recorded_episodes.py SCENE_DIR OUT [--hrisim PATH] [--window-s 40]
           [--step-s 60] [--react-within 1.5] [--jobs 2]
"""
import argparse
import csv
import os
import re
import subprocess
import sys

VARIANTS = """trials: 1
variants:
  context:
    agents.robot.controller.cost_model: context
    agents.robot.controller.velocity_mode: {type: keep_distance, min_distance_m: 1.3}
  static:
    agents.robot.controller.cost_model: static
    agents.robot.controller.velocity_mode: {type: stop_in_front, stop_distance_m: 1.0}
  go_to_goal:
    agents.robot.controller: {type: go_to_goal}
  external:
    agents.robot.controller: {type: external, command: [python3, %s]}
"""

# The repository's example outside planner (standard library only).
EXTERNAL_PLANNER = os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "examples", "planners",
                                "straight_to_goal.py")


def run(cmd):
    out = subprocess.run(cmd, check=True, capture_output=True, text=True)
    return out.stdout


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scene")
    ap.add_argument("out")
    ap.add_argument("--hrisim", default="build/hrisim")
    ap.add_argument("--window-s", type=float, default=40.0)
    ap.add_argument("--step-s", type=float, default=60.0)
    ap.add_argument("--react-within", type=float, default=1.5)
    ap.add_argument("--jobs", type=int, default=2)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    probe = run([a.hrisim, "import-recording", a.scene, "--out", os.path.join(a.out, "whole"), "--overwrite",
                 "--no-validate"])
    m = re.search(r"window \[([-\d.]+), ([-\d.]+)\] s.*robot \(([-\d.]+), ([-\d.]+)\) -> \(([-\d.]+), ([-\d.]+)\)", probe)
    if not m:
        sys.exit(f"cannot read the import's summary: {probe}")
    t_begin, t_end = float(m.group(1)), float(m.group(2))
    start, goal = (m.group(3), m.group(4)), (m.group(5), m.group(6))
    pairs = {"fwd": (start, goal), "back": (goal, start)}
    episodes = []
    t0 = t_begin
    while t0 + a.window_s <= t_end + 1e-9:
        for pair, (s, g) in pairs.items():
            episodes.append({"episode": f"w{int(round(t0)):04d}-{pair}", "t0_s": t0, "t1_s": t0 + a.window_s,
                             "start_x": s[0], "start_y": s[1], "goal_x": g[0], "goal_y": g[1], "seed": 1})
        t0 += a.step_s
    with open(os.path.join(a.out, "episodes.csv"), "w", newline="", encoding="utf-8") as f:
        w = csv.DictWriter(f, fieldnames=list(episodes[0]))
        w.writeheader()
        w.writerows(episodes)
    rows = []
    for e in episodes:
        d = os.path.join(a.out, e["episode"])
        run([a.hrisim, "import-recording", a.scene, "--out", d, "--overwrite", "--no-validate", "--window",
             str(e["t0_s"]), str(e["t1_s"]), "--robot-start", e["start_x"], e["start_y"], "--robot-goal",
             e["goal_x"], e["goal_y"], "--name", e["episode"]])
        path = os.path.join(d, "scenario.yaml")
        with open(path, encoding="utf-8") as f:
            text = f.read()
        if a.react_within > 0:
            text = re.sub(r"(t0_s: [-\d.e]+)", r"\1, react_within_m: %g, react_as: {type: social_force}" % a.react_within,
                          text)
        with open(path, "w", encoding="utf-8") as f:
            f.write(text + VARIANTS % os.path.normpath(EXTERNAL_PLANNER))
        run([a.hrisim, "run", path, "--out", os.path.join(d, "results"), "--jobs", str(a.jobs), "--overwrite"])
        with open(os.path.join(d, "results", "trials.csv"), encoding="utf-8") as f:
            for r in csv.DictReader(f):
                rows.append({
                    "episode": e["episode"], "variant": r.get("variant", ""), "outcome": r.get("outcome", ""),
                    "robot_success": r.get("robot.success", ""), "robot_time_to_goal_s": r.get("robot.time_to_goal_s", ""),
                    "robot_min_distance_to_humans_m": r.get("robot.min_distance_to_humans_m", ""),
                    "robot_collisions": r.get("robot.collisions", ""),
                    "people": r.get("crowd.people", ""),
                    "reacted": r.get("crowd.reacted", ""),
                    "reacted_s": r.get("crowd.reacted_s", ""),
                })
        print(f"{e['episode']}: done", flush=True)
    with open(os.path.join(a.out, "summary.csv"), "w", newline="", encoding="utf-8") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    print(f"wrote {a.out}/episodes.csv and {a.out}/summary.csv ({len(rows)} trials)")


if __name__ == "__main__":
    main()
