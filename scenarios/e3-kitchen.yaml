# E3, thesis §3.2.6 (Fig 3.15): two independent autonomous robots, R and a "human" H, each
# carry items from the sink to the table with their own plans, chosen so that R three times
# has to go to a spot H occupies for a while (sink_1, then table_1, then sink_2). H always
# plans optimistically and predictively (strategy C); R is non-optimistic (safe HANP, Static)
# in one set and optimistic + predictive in the other. 30 trials per set in the thesis.
# Observed: task time, where R waits (R.wait_mean_distance_m: time-weighted distance from its
# next action's pose while waiting), its waits and conflicts.
#
# A spot a human stands on cannot be reached by safe planning, so non-optimistic R waits
# where it is when the spot becomes blocked; optimistic R plans "through" H, drives on and is
# stopped by plan execution at the conflict (Fig 3.9), near its destination.
name: e3-kitchen
world: ../models/worlds/kitchen.xml
seed: 1
trials: 30
# Cheaper physics (docs/performance.md#cheaper-physics): the planar B21, a 5 ms step and
# implicitfast. The task metrics do not depend on the wheels' dynamics; both stay in their
# baseline bands.
timing: {physics_dt_s: 0.005, timeout_s: 300, deadlock_window_s: 60, integrator: implicitfast}
# --counterfactual: the cost R imposes on H, who stands in for the human (docs/metrics.md#counterfactual).
counterfactual: {remove: [R], enabled: false}
agents:
  - name: R
    kind: robot
    model: b21_planar
    start: robot_start                  # (2, 1)
    limits: {max_speed_mps: 0.5, max_accel_mps2: 0.5}
    controller:
      type: task
      action_selector: fixed_order      # R's plan, in this order
      pick_duration_s: 6
      place_duration_s: 6
      duration_jitter_s: 2
      goals:
        - {item: r1, from: sink_1, to: table_1, place_offset_m: [0.1, 0]}    # H picks at sink_1 first
        - {item: r2, from: sink_2, to: table_3}                               # H picks at sink_2 meanwhile
      navigation:
        cost_model: static              # the variant sets the model (it also rates R's actions)
        cell_size_m: 0.15
        replan_rate_hz: 1
        latency_s: 0.3
        latency_jitter_s: 0.05
  - name: H
    kind: robot                         # a robot standing in for a human, as in the thesis
    model: b21_planar
    start: [1.6, 2.6, 135]
    limits: {max_speed_mps: 0.5, max_accel_mps2: 0.5}
    controller:
      type: task
      action_selector: fixed_order
      pick_duration_s: 12               # the "human" is busy longer at each spot than R
      place_duration_s: 12
      duration_jitter_s: 2
      goals:
        - {item: h1, from: sink_1, to: table_1, place_offset_m: [-0.1, 0]}
        - {item: h2, from: sink_2, to: table_2}
      navigation:
        cost_model: optimistic_predictive   # H: always strategy C (§3.2.6)
        cell_size_m: 0.15
        replan_rate_hz: 1
        latency_s: 0.3
        latency_jitter_s: 0.05
items:                                  # knives across the counter so neighbours do not touch
  - {name: h1, kind: knife, position: [0.4, 4.55, 0.9], yaw_deg: 90}
  - {name: r1, kind: knife, position: [0.6, 4.55, 0.9], yaw_deg: 90}
  - {name: h2, kind: fork, position: [1.0, 4.55, 0.9], yaw_deg: 90}
  - {name: r2, kind: fork, position: [1.2, 4.55, 0.9], yaw_deg: 90}
variants:
  R-static: {agents.R.controller.navigation.cost_model: static}
  R-optimistic-predictive: {agents.R.controller.navigation.cost_model: optimistic_predictive}
