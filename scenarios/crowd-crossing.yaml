# Crowd crossing (docs/crowds.md#scenarios): two flows of 12 social-force pedestrians crossing
# at 90° in the lab (models/worlds/lab.xml), west ↔ east along y = −3.5 and north ↔ south along
# x = 6, each person walking back and forth between waiting areas by the walls; the robot crosses
# the lab diagonally through both flows. Written by scripts/make-crowd-scenarios.py.
name: crowd-crossing
world: ../models/worlds/lab.xml
seed: 15
trials: 10
timing: {physics_dt_s: 0.002, control_rate_hz: 20, timeout_s: 120, deadlock_window_s: 30}
agents:
  - name: robot
    kind: robot
    model: b21
    start: [1.5, 0.5, -45]
    goal: [10.5, -7.5]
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
  - name: we00
    kind: human
    start: [-1.1, -5.0]
    behaviour: &eastward {type: social_force, goals: [[12.2, -3.5], [-0.7, -3.5]], goal_jitter_m: [0.4, 1.2], cycle: true, wait_s: [0, 8], start_jitter_s: 12}
  - name: we01
    kind: human
    start: [-1.1, -4.25]
    behaviour: *eastward
  - name: we02
    kind: human
    start: [-1.1, -3.5]
    behaviour: *eastward
  - name: we03
    kind: human
    start: [-1.1, -2.75]
    behaviour: *eastward
  - name: we04
    kind: human
    start: [-1.1, -2.0]
    behaviour: *eastward
  - name: we05
    kind: human
    start: [-0.35, -5.0]
    behaviour: *eastward
  - name: ew00
    kind: human
    start: [11.9, -5.0]
    behaviour: &westward {type: social_force, goals: [[-0.7, -3.5], [12.2, -3.5]], goal_jitter_m: [0.4, 1.2], cycle: true, wait_s: [0, 8], start_jitter_s: 12}
  - name: ew01
    kind: human
    start: [11.9, -4.25]
    behaviour: *westward
  - name: ew02
    kind: human
    start: [11.9, -3.5]
    behaviour: *westward
  - name: ew03
    kind: human
    start: [11.9, -2.75]
    behaviour: *westward
  - name: ew04
    kind: human
    start: [11.9, -2.0]
    behaviour: *westward
  - name: ew05
    kind: human
    start: [12.65, -5.0]
    behaviour: *westward
  - name: ns00
    kind: human
    start: [4.0, 0.8]
    behaviour: &southward {type: social_force, goals: [[6, -7.9], [6, 0.9]], goal_jitter_m: [1.2, 0.3], cycle: true, wait_s: [0, 8], start_jitter_s: 12}
  - name: ns01
    kind: human
    start: [4.75, 0.8]
    behaviour: *southward
  - name: ns02
    kind: human
    start: [5.5, 0.8]
    behaviour: *southward
  - name: ns03
    kind: human
    start: [6.25, 0.8]
    behaviour: *southward
  - name: ns04
    kind: human
    start: [7.0, 0.8]
    behaviour: *southward
  - name: ns05
    kind: human
    start: [7.75, 0.8]
    behaviour: *southward
  - name: sn00
    kind: human
    start: [4.0, -8.0]
    behaviour: &northward {type: social_force, goals: [[6, 0.9], [6, -7.9]], goal_jitter_m: [1.2, 0.3], cycle: true, wait_s: [0, 8], start_jitter_s: 12}
  - name: sn01
    kind: human
    start: [4.75, -8.0]
    behaviour: *northward
  - name: sn02
    kind: human
    start: [5.5, -8.0]
    behaviour: *northward
  - name: sn03
    kind: human
    start: [6.25, -8.0]
    behaviour: *northward
  - name: sn04
    kind: human
    start: [7.0, -8.0]
    behaviour: *northward
  - name: sn05
    kind: human
    start: [7.75, -8.0]
    behaviour: *northward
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
