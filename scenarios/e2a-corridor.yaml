# E2a, thesis §3.2.5 (Fig 3.10a, 3.11, 3.12): two B21 swap the ends of a straight corridor
# that one robot standing in its middle blocks, but where two can squeeze past. Compared:
# strategies A (optimistic), B (optimistic; robot_west also waits while the other is in a
# potential conflict: asymmetric waiting) and C (optimistic and predictive).
name: e2a-corridor
world: ../models/worlds/corridor.xml
seed: 2
trials: 30
# implicitfast: implicit in the wheel servos, without the Coriolis derivatives that are a third
# of a wheeled-B21 step in MuJoCo 2.2.2 (docs/architecture.md#integrators).
timing: {physics_dt_s: 0.002, control_rate_hz: 20, timeout_s: 150, deadlock_window_s: 30, integrator: implicitfast}
agents:
  - name: robot_west
    kind: robot
    start: west_end                     # (0.3, 0), facing east
    goal: east_end
    limits: {max_speed_mps: 0.2, max_accel_mps2: 0.5}
    controller: &robot_controller
      type: hanp
      cost_model: optimistic
      cell_size_m: 0.15
      replan_rate_hz: 1
      latency_s: 0.3                    # ≈ 300 ms per plan; its variance breaks symmetric swaying (§3.2.5.1)
      latency_jitter_s: 0.1
      occupancy_length_m: 1.2           # immediate occupancy path ≥ 1.2 m (§3.2.4.3)
      wait_timeout_s: 10
      velocity_mode: {type: projection, horizon_s: 3}
  - name: robot_east
    kind: robot
    start: east_end                     # (7.7, 0), facing west
    goal: west_end
    limits: {max_speed_mps: 0.2, max_accel_mps2: 0.5}
    controller: *robot_controller
variants:
  A:
    agents.robot_west.controller.cost_model: optimistic
    agents.robot_east.controller.cost_model: optimistic
  B:
    agents.robot_west.controller.cost_model: optimistic
    agents.robot_east.controller.cost_model: optimistic
    agents.robot_west.controller.wait_on_potential_conflict: true
  C:
    # The predicted region ahead of a moving robot spans its next 4 s (the nav default is 2 s,
    # made for people walking at 1–1.5 m/s); at 0.2 m/s, 2 s leave too little time to step aside.
    # Its peak is the safety peak (weight 1; the default 3/355 serves the kitchen, E3/E4): the
    # corridor's whole width lies inside the other robot's collision disc, whose optimistic cost
    # (human_cell_cost, the safety peak) says only where the other is; only the region ahead says
    # where it goes — "making the predictive search of the other robot prefer the other side"
    # (§3.2.5.1). At 3/355 it cannot outweigh one disc cell, and C sways as A does
    # (docs/models.md#predictive).
    agents.robot_west.controller.cost_model: &strategy_c {type: optimistic_predictive, predictive_lookahead_s: 4, predictive_weight: 1}
    agents.robot_east.controller.cost_model: *strategy_c
