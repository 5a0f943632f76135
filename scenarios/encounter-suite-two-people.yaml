# Encounter suite (issue 26), two people crossing the robot's path at 90° from opposite sides,
# half a metre apart along the robot's line, in the lab of §3.4 (as
# scenarios/encounters-two-people.yaml).
# The robot and the person are E5's (§3.4; docs/human-model.md): the B21 at 0.45–0.55 m/s and
# the walking person at 1.6 ± 0.1 m/s, starting 0.5–1.5 s after the robot. Planners: Static with
# stop-in-front and ContextCost with keep-distance (E5's pairs), and go_to_goal (no planner: it
# drives straight). Part of `hrisim reproduce` (scenarios/experiments.yaml); baselines/ci.yaml and
# quick.yaml hold its measured values (re-measure: scripts/update-suite-baselines.sh).
name: encounter-suite-two-people
world: ../models/worlds/lab.xml
seed: 263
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
  - name: west
    kind: human
    start: [0.5, -3.25]
    behaviour: {type: walking, goal: [11.5, -3.25], preferred_speed_mps: 1.6, speed_jitter: 0.0625, start_delay_s: 0.5, start_jitter_s: 1.0}
  - name: east
    kind: human
    start: [11.5, -3.75]
    behaviour: {type: walking, goal: [0.5, -3.75], preferred_speed_mps: 1.6, speed_jitter: 0.0625, start_delay_s: 0.5, start_jitter_s: 1.0}
variants:
  static: {}
  context:
    agents.robot.controller.cost_model: context
    agents.robot.controller.velocity_mode: {type: keep_distance, min_distance_m: 1.3}
  go_to_goal:
    agents.robot.controller: {type: go_to_goal}
