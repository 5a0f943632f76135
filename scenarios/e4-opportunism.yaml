# E4, thesis §4.2 (Fig 4.7, 4.8, 4.9): R has the goals AT(knife-B, G) and AT(knife-A, G); H is
# busy at A for 5 / 30 / 80 s (Listing 4.2's W5, W30, W80), then walks to P. Compared: the fixed
# order of the plan (S: B first, revised only on failure) vs the opportunistic sequencer (A:
# Listing 4.1's cost-based selection, re-run every second while moving). 50 trials per cell in
# the thesis. Observed: where R picked and placed (B-G-A-G, B-A-G, A-B-G) and how far it drove.
name: e4-opportunism
world: ../models/worlds/kitchen.xml
seed: 1
trials: 20
# R waits near A while H blocks it (W80), then picks for pick_duration_s without moving.
# Cheaper physics (docs/performance.md#cheaper-physics): the planar B21, a 5 ms step and
# implicitfast. The task metrics do not depend on the wheels' dynamics; both stay in their
# baseline bands.
timing: {physics_dt_s: 0.005, timeout_s: 300, deadlock_window_s: 150, integrator: implicitfast}
agents:
  - name: R
    kind: robot
    model: b21_planar
    start: robot_start                  # (2, 1), facing north: nearer A (3.3 m) than B (4.2 m)
    limits: {max_speed_mps: 0.5, max_accel_mps2: 0.5}   # 0.5 m/s in E3/E4 (§4.3; docs/models.md#b21)
    controller:
      type: task
      sequence_classes: [B-G-A-G, B-A-G, A-B-G]   # Fig 4.8's columns
      goals:                            # the plan's order (§4.2): B first, "more available"
        - {item: knife_B, from: B, to: G, place_offset_m: [-0.07, 0]}
        - {item: knife_A, from: A, to: G, place_offset_m: [0.07, 0]}
      # Listing 4.1's selector; the S-* variants replace it with the fixed order (§4.2).
      # Each candidate is rated by its path cost now (Listing 4.1, humans as perceived) plus the
      # cheapest way to finish the other goals after it on the map without humans (§4.2's
      # "optimal" sequences; docs/action-selection.md). `rating: next_action` = Listing 4.1 alone.
      # Listing 4.1's threshold, from the planner's resolution rather than tuned to a boundary: a
      # switch must gain more than one 15-cm cell of path (1.5 γ, ω_δ = 10 per metre) plus 3 % of
      # the running action's path cost (the 16-neighbour grid's worst direction error, 2.75 %),
      # the round-to-round noise of the path costs; anything larger hides the gains Fig 4.8 asks
      # for (A-5: A-B-G saves |AG| - |BG| ≈ 0.64 m minus how much nearer B R already is).
      action_selector:
        type: opportunistic
        rating: completion
        hysteresis: 1.5
        hysteresis_fraction: 0.03
      selection_rate_hz: 1              # Listing 5.2 "wait-time 1"
      # Gazebo's arms were slow: "grasping and dropping items in the simulator took about 15 s"
      # (§4.3), and W30 was chosen so that at 30 s R was "in the process of picking up the item
      # at location B" (§4.2.1): R reaches B after ≈ 10 s, so a pick of 20–24 s spans 30 s.
      pick_duration_s: 20
      place_duration_s: 20
      duration_jitter_s: 4
      navigation:
        # "The prototype uses the modified HANP planner presented in the previous chapter to
        # estimate action costs" (§4.1.6), with "prediction of human motion ... by linear
        # interpolations" (§4.2): optimistic predictive HANP (§3.2.4). It also rates the actions,
        # so a human walking away from A no longer costs on the path to A where it stood.
        cost_model: optimistic_predictive
        cell_size_m: 0.15
        replan_rate_hz: 1
        latency_s: 0.3                  # ≈ 300 ms per plan (§3.3.1)
        latency_jitter_s: 0.05
  - name: H
    kind: human
    start: human_start                  # on A's approach pose: picking at A is unavailable while H is busy
    radius_m: 0.3
    behaviour:
      type: script
      start_jitter_s: 1                 # natural dithering of when H leaves (§3.3.1; docs/models.md#dithering)
      steps:
        - {wait_s: 5}
        - {move_to: P, speed_mps: 1.0}   # walking pace
items:
  - {name: knife_B, kind: knife, at: item_B}
  - {name: knife_A, kind: knife, at: item_A}
variants:
  S-W80: {agents.R.controller.action_selector: fixed_order, agents.H.behaviour.steps.0.wait_s: 80}
  S-W30: {agents.R.controller.action_selector: fixed_order, agents.H.behaviour.steps.0.wait_s: 30}
  S-W5: {agents.R.controller.action_selector: fixed_order, agents.H.behaviour.steps.0.wait_s: 5}
  A-W80: {agents.H.behaviour.steps.0.wait_s: 80}
  A-W30: {agents.H.behaviour.steps.0.wait_s: 30}
  A-W5: {agents.H.behaviour.steps.0.wait_s: 5}
