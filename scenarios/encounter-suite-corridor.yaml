# Encounter suite (issue 26), one person in the 3 m corridor (models/worlds/corridor_3m.xml): the
# robot drives west → east along the corridor's axis; the person meets it head-on (0.2 m to the
# robot's left) or overtakes it from behind (it starts 2.2 m behind), or walks head-on past a
# robot that stands in the middle (its goal is its start; the planner does not matter there).
# The robot and the person are E5's (§3.4; docs/human-model.md): the B21 at 0.45–0.55 m/s and
# the walking person at 1.6 ± 0.1 m/s, starting 0.5–1.5 s after the robot. Planners: Static with
# stop-in-front and ContextCost with keep-distance (E5's pairs), and go_to_goal (no planner: it
# drives straight). Part of `hrisim reproduce` (scenarios/experiments.yaml); baselines/ci.yaml and
# quick.yaml hold its measured values (re-measure: scripts/update-suite-baselines.sh).
name: encounter-suite-corridor
world: ../models/worlds/corridor_3m.xml
seed: 261
trials: 10
timing: {physics_dt_s: 0.002, control_rate_hz: 20, timeout_s: 60, deadlock_window_s: 30, integrator: implicitfast}
agents:
  - name: robot
    kind: robot
    model: b21
    start: [1.5, 0, 0]
    goal: [12, 0]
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
    start: [13, 0.2]
    behaviour: {type: walking, goal: [1, 0.2], preferred_speed_mps: 1.6, speed_jitter: 0.0625, start_delay_s: 0.5, start_jitter_s: 1.0}
variants:
  headon-static: {}
  headon-context:
    agents.robot.controller.cost_model: context
    agents.robot.controller.velocity_mode: {type: keep_distance, min_distance_m: 1.3}
  headon-go_to_goal:
    agents.robot.controller: {type: go_to_goal}
  overtake-static:
    agents.robot.start: [3, 0, 0]
    agents.human.start: [0.8, 0.2]
    agents.human.behaviour.goal: [13.2, 0.2]
  overtake-context:
    agents.robot.start: [3, 0, 0]
    agents.human.start: [0.8, 0.2]
    agents.human.behaviour.goal: [13.2, 0.2]
    agents.robot.controller.cost_model: context
    agents.robot.controller.velocity_mode: {type: keep_distance, min_distance_m: 1.3}
  overtake-go_to_goal:
    agents.robot.start: [3, 0, 0]
    agents.human.start: [0.8, 0.2]
    agents.human.behaviour.goal: [13.2, 0.2]
    agents.robot.controller: {type: go_to_goal}
  standing:
    agents.robot.start: [7, 0, 0]
    agents.robot.goal: [7, 0]
    agents.robot.controller: {type: go_to_goal}
