#!/usr/bin/env python3
"""Writes scenarios/crowd-corridor.yaml and scenarios/crowd-crossing.yaml (docs/crowds.md):
the pedestrians' start spots laid out on a grid in their waiting areas. Run it after editing
the layout below; the YAML files are committed."""
import pathlib

ROOT = pathlib.Path(__file__).resolve().parent.parent

ROBOT = """  - name: robot
    kind: robot
    model: b21
    start: {start}
    goal: {goal}
    limits: {{max_speed_mps: 0.5, max_accel_mps2: 0.5, max_turn_rate_radps: 1.0}}
    controller:
      type: hanp
      cost_model: context
      cell_size_m: 0.15
      replan_rate_hz: 10                  # as in E5 (§3.4)
      latency_s: 0.05
      latency_jitter_s: 0.02
      speed_jitter: 0.1
      velocity_mode: {{type: keep_distance, min_distance_m: 1.3}}
"""

VARIANTS = """variants:
  # ContextCost with keep-distance and Static with stop-in-front as in E5 (§3.4); `none`: the
  # planner without social costs (people are not in its cost layer) and no velocity mode.
  context:
    agents.robot.controller.cost_model: context
    agents.robot.controller.velocity_mode: {type: keep_distance, min_distance_m: 1.3}
  static:
    agents.robot.controller.cost_model: static
    agents.robot.controller.velocity_mode: {type: stop_in_front, stop_distance_m: 1.0}
  none:
    agents.robot.controller.cost_model: none
    agents.robot.controller.velocity_mode: none
"""


def spots(x0, x1, y0, y1, n, spacing):
    out = []
    x = x0
    while x <= x1 + 1e-9 and len(out) < n:
        y = y0
        while y <= y1 + 1e-9 and len(out) < n:
            out.append((round(x, 2), round(y, 2)))
            y += spacing
        x += spacing
    assert len(out) == n, (x0, x1, y0, y1, n)
    return out


def people(prefix, anchor, behaviour, starts):
    lines = []
    for k, (x, y) in enumerate(starts):
        lines.append(f"  - name: {prefix}{k:02d}\n    kind: human\n    start: [{x}, {y}]\n")
        if k == 0:
            lines.append(f"    behaviour: &{anchor} {behaviour}\n")
        else:
            lines.append(f"    behaviour: *{anchor}\n")
    return "".join(lines)


def corridor():
    n = 15  # per direction: a pool of 30, of whom 10–30 are in the corridor at a time
    common = "cycle: true, goal_jitter_m: [1.2, 1.5], wait_s: [0, 10], start_jitter_s: 15"
    east = f"{{type: social_force, goals: [east_area, west_area], {common}}}"
    west = f"{{type: social_force, goals: [west_area, east_area], {common}}}"
    text = f"""# Crowd corridor (docs/crowds.md#scenarios): a two-way flow through an open-ended corridor
# 4 m × 20 m (models/worlds/crowd_corridor.xml). A fixed pool of 30 social-force pedestrians
# (mocap bodies) waits outside the two ends, walks through to the other end, waits there U[0, 10] s
# and walks back, forever; between 10 and 30 of them are inside at a time. Each leg's target is
# drawn in the waiting area (goal_jitter_m), so the flows spread over the width. The robot drives
# the corridor's length among them. Written by scripts/make-crowd-scenarios.py.
name: crowd-corridor
world: ../models/worlds/crowd_corridor.xml
seed: 14
trials: 10
timing: {{physics_dt_s: 0.002, control_rate_hz: 20, timeout_s: 150, deadlock_window_s: 30}}
agents:
{ROBOT.format(start="robot_west", goal="robot_east")}{people("e", "eastbound", east, spots(-3.6, -0.4, -1.6, 1.6, n, 0.8))}{people("w", "westbound", west, spots(20.4, 23.6, -1.6, 1.6, n, 0.8))}{VARIANTS}"""
    (ROOT / "scenarios/crowd-corridor.yaml").write_text(text)


def crossing():
    n = 6  # per end: two flows of 12
    common = "cycle: true, wait_s: [0, 8], start_jitter_s: 12"
    ew = "goal_jitter_m: [0.4, 1.2]"
    ns = "goal_jitter_m: [1.2, 0.3]"
    text = f"""# Crowd crossing (docs/crowds.md#scenarios): two flows of 12 social-force pedestrians crossing
# at 90° in the lab (models/worlds/lab.xml), west ↔ east along y = −3.5 and north ↔ south along
# x = 6, each person walking back and forth between waiting areas by the walls; the robot crosses
# the lab diagonally through both flows. Written by scripts/make-crowd-scenarios.py.
name: crowd-crossing
world: ../models/worlds/lab.xml
seed: 15
trials: 10
timing: {{physics_dt_s: 0.002, control_rate_hz: 20, timeout_s: 120, deadlock_window_s: 30}}
agents:
{ROBOT.format(start="[1.5, 0.5, -45]", goal="[10.5, -7.5]")}{people("we", "eastward", f"{{type: social_force, goals: [[12.2, -3.5], [-0.7, -3.5]], {ew}, {common}}}", spots(-1.1, -0.3, -5.0, -2.0, n, 0.75))}{people("ew", "westward", f"{{type: social_force, goals: [[-0.7, -3.5], [12.2, -3.5]], {ew}, {common}}}", spots(11.9, 12.65, -5.0, -2.0, n, 0.75))}{people("ns", "southward", f"{{type: social_force, goals: [[6, -7.9], [6, 0.9]], {ns}, {common}}}", spots(4.0, 7.75, 0.8, 0.8, n, 0.75))}{people("sn", "northward", f"{{type: social_force, goals: [[6, 0.9], [6, -7.9]], {ns}, {common}}}", spots(4.0, 7.75, -8.0, -8.0, n, 0.75))}{VARIANTS}"""
    (ROOT / "scenarios/crowd-crossing.yaml").write_text(text)


corridor()
crossing()
