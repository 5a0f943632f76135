# Crowd corridor (docs/crowds.md#scenarios): a two-way flow through an open-ended corridor
# 4 m × 20 m (models/worlds/crowd_corridor.xml). A fixed pool of 30 social-force pedestrians
# (mocap bodies) waits outside the two ends, walks through to the other end, waits there U[0, 10] s
# and walks back, forever; between 10 and 30 of them are inside at a time. Each leg's target is
# drawn in the waiting area (goal_jitter_m), so the flows spread over the width. The robot drives
# the corridor's length among them. Written by scripts/make-crowd-scenarios.py.
name: crowd-corridor
world: ../models/worlds/crowd_corridor.xml
seed: 14
trials: 10
timing: {physics_dt_s: 0.002, control_rate_hz: 20, timeout_s: 150, deadlock_window_s: 30}
agents:
  - name: robot
    kind: robot
    model: b21
    start: robot_west
    goal: robot_east
    limits: {max_speed_mps: 0.5, max_accel_mps2: 0.5, max_turn_rate_radps: 1.0}
    controller:
      type: hanp
      cost_model: context
      cell_size_m: 0.15
      replan_rate_hz: 10                  # as in E5 (§3.4)
      latency_s: 0.05
      latency_jitter_s: 0.02
      speed_jitter: 0.1
      velocity_mode: {type: keep_distance, min_distance_m: 1.3}
  - name: e00
    kind: human
    start: [-3.6, -1.6]
    behaviour: &eastbound {type: social_force, goals: [east_area, west_area], cycle: true, goal_jitter_m: [1.2, 1.5], wait_s: [0, 10], start_jitter_s: 15}
  - name: e01
    kind: human
    start: [-3.6, -0.8]
    behaviour: *eastbound
  - name: e02
    kind: human
    start: [-3.6, 0.0]
    behaviour: *eastbound
  - name: e03
    kind: human
    start: [-3.6, 0.8]
    behaviour: *eastbound
  - name: e04
    kind: human
    start: [-3.6, 1.6]
    behaviour: *eastbound
  - name: e05
    kind: human
    start: [-2.8, -1.6]
    behaviour: *eastbound
  - name: e06
    kind: human
    start: [-2.8, -0.8]
    behaviour: *eastbound
  - name: e07
    kind: human
    start: [-2.8, 0.0]
    behaviour: *eastbound
  - name: e08
    kind: human
    start: [-2.8, 0.8]
    behaviour: *eastbound
  - name: e09
    kind: human
    start: [-2.8, 1.6]
    behaviour: *eastbound
  - name: e10
    kind: human
    start: [-2.0, -1.6]
    behaviour: *eastbound
  - name: e11
    kind: human
    start: [-2.0, -0.8]
    behaviour: *eastbound
  - name: e12
    kind: human
    start: [-2.0, 0.0]
    behaviour: *eastbound
  - name: e13
    kind: human
    start: [-2.0, 0.8]
    behaviour: *eastbound
  - name: e14
    kind: human
    start: [-2.0, 1.6]
    behaviour: *eastbound
  - name: w00
    kind: human
    start: [20.4, -1.6]
    behaviour: &westbound {type: social_force, goals: [west_area, east_area], cycle: true, goal_jitter_m: [1.2, 1.5], wait_s: [0, 10], start_jitter_s: 15}
  - name: w01
    kind: human
    start: [20.4, -0.8]
    behaviour: *westbound
  - name: w02
    kind: human
    start: [20.4, 0.0]
    behaviour: *westbound
  - name: w03
    kind: human
    start: [20.4, 0.8]
    behaviour: *westbound
  - name: w04
    kind: human
    start: [20.4, 1.6]
    behaviour: *westbound
  - name: w05
    kind: human
    start: [21.2, -1.6]
    behaviour: *westbound
  - name: w06
    kind: human
    start: [21.2, -0.8]
    behaviour: *westbound
  - name: w07
    kind: human
    start: [21.2, 0.0]
    behaviour: *westbound
  - name: w08
    kind: human
    start: [21.2, 0.8]
    behaviour: *westbound
  - name: w09
    kind: human
    start: [21.2, 1.6]
    behaviour: *westbound
  - name: w10
    kind: human
    start: [22.0, -1.6]
    behaviour: *westbound
  - name: w11
    kind: human
    start: [22.0, -0.8]
    behaviour: *westbound
  - name: w12
    kind: human
    start: [22.0, 0.0]
    behaviour: *westbound
  - name: w13
    kind: human
    start: [22.0, 0.8]
    behaviour: *westbound
  - name: w14
    kind: human
    start: [22.0, 1.6]
    behaviour: *westbound
variants:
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
