# Encounter suite (issue 26), one person crossing the robot's path in the lab of §3.4
# (models/worlds/lab.xml): the robot drives north → south, (6, -0.5) → (6, -6.5); the person walks
# through E5's crossing point (6, -3.5) from 5.5 m before it to 5.5 m beyond (E5's distances) at
# 45° (walking the robot's way, from behind on its right), 90° (E5) or 135° (oncoming) to the
# robot's heading.
# The robot and the person are E5's (§3.4; docs/human-model.md): the B21 at 0.45–0.55 m/s and
# the walking person at 1.6 ± 0.1 m/s, starting 0.5–1.5 s after the robot. Planners: Static with
# stop-in-front and ContextCost with keep-distance (E5's pairs), and go_to_goal (no planner: it
# drives straight). Part of `hrisim reproduce` (scenarios/experiments.yaml); baselines/ci.yaml and
# quick.yaml hold its measured values (re-measure: scripts/update-suite-baselines.sh).
name: encounter-suite-crossings
world: ../models/worlds/lab.xml
seed: 262
trials: 10
timing: {physics_dt_s: 0.002, control_rate_hz: 20, timeout_s: 60, deadlock_window_s: 30, integrator: implicitfast}
agents:
  - name: robot
    kind: robot
    model: b21
    start: robot_north
    goal: robot_south
    limits: {max_speed_mps: 0.5, max_accel_mps2: 0.5, max_turn_rate_radps: 1.0}
    controller:
      type: hanp
      cost_model: static
      cell_size_m: 0.15
      replan_rate_hz: 10
      latency_s: 0.05
      latency_jitter_s: 0.02
      speed_jitter: 0.1
      velocity_mode: {type: stop_in_front, stop_distance_m: 1.0}
  - name: human
    kind: human
    start: [0.50, -3.50]
    behaviour: {type: walking, goal: [11.50, -3.50], preferred_speed_mps: 1.6, speed_jitter: 0.0625, start_delay_s: 0.5, start_jitter_s: 1.0}
variants:
  cross45-static:
    agents.human.start: [2.11, 0.39]
    agents.human.behaviour.goal: [9.89, -7.39]
  cross45-context:
    agents.human.start: [2.11, 0.39]
    agents.human.behaviour.goal: [9.89, -7.39]
    agents.robot.controller.cost_model: context
    agents.robot.controller.velocity_mode: {type: keep_distance, min_distance_m: 1.3}
  cross45-go_to_goal:
    agents.human.start: [2.11, 0.39]
    agents.human.behaviour.goal: [9.89, -7.39]
    agents.robot.controller: {type: go_to_goal}
  cross90-static: {}
  cross90-context:
    agents.robot.controller.cost_model: context
    agents.robot.controller.velocity_mode: {type: keep_distance, min_distance_m: 1.3}
  cross90-go_to_goal:
    agents.robot.controller: {type: go_to_goal}
  cross135-static:
    agents.human.start: [2.11, -7.39]
    agents.human.behaviour.goal: [9.89, 0.39]
  cross135-context:
    agents.human.start: [2.11, -7.39]
    agents.human.behaviour.goal: [9.89, 0.39]
    agents.robot.controller.cost_model: context
    agents.robot.controller.velocity_mode: {type: keep_distance, min_distance_m: 1.3}
  cross135-go_to_goal:
    agents.human.start: [2.11, -7.39]
    agents.human.behaviour.goal: [9.89, 0.39]
    agents.robot.controller: {type: go_to_goal}
