# A small kitchen sweep for the sleeping-items determinism test (tests/test_sleep.cpp): E4's
# task with short manipulations; the items sleep on the counter, wake for the gripper and fall
# asleep again on the table. 2 variants × 2 repetitions; the human's start jitter makes the
# seed matter.
name: sweep-kitchen
world: ../../models/worlds/kitchen.xml
seed: 5
timing: {timeout_s: 60, deadlock_window_s: 40}
trials: 2
variants:
  early: {agents.H.behaviour.steps.0.wait_s: 2}
  late: {agents.H.behaviour.steps.0.wait_s: 20}
agents:
  - name: R
    kind: robot
    model: b21_planar
    start: robot_start
    limits: {max_speed_mps: 0.5}
    controller:
      type: task
      action_selector: opportunistic
      pick_duration_s: 1
      place_duration_s: 1
      duration_jitter_s: 0.5
      goals:
        - {item: knife_B, from: B, to: G, place_offset_m: [-0.06, 0]}
        - {item: knife_A, from: A, to: G, place_offset_m: [0.06, 0]}
      navigation: {cost_model: static}
  - name: H
    kind: human
    start: human_start
    behaviour:
      type: script
      start_jitter_s: 1
      steps: [{wait_s: 2}, {move_to: P, speed_mps: 1.0}]
items:
  - {name: knife_B, kind: knife, at: item_B}
  - {name: knife_A, kind: knife, at: item_A}
