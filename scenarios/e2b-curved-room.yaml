# E2b, thesis §3.2.5 (Fig 3.10b, 3.13, 3.14): in a room with a table in the middle, two B21
# go to opposite corners; their direct paths cross next to the table. Compared:
# strategies A (optimistic), B (optimistic; robot_sw also waits while the other is in a
# potential conflict: asymmetric waiting) and C (optimistic and predictive).
name: e2b-curved-room
world: ../models/worlds/curved_room.xml
seed: 3
trials: 30
# implicitfast: implicit in the wheel servos, without the Coriolis derivatives that are a third
# of a wheeled-B21 step in MuJoCo 2.2.2 (docs/architecture.md#integrators).
timing: {physics_dt_s: 0.002, control_rate_hz: 20, timeout_s: 150, deadlock_window_s: 30, integrator: implicitfast}
agents:
  - name: robot_sw
    kind: robot
    start: corner_sw                    # (0.6, 0.6)
    goal: corner_ne                     # (4.4, 4.4)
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
  - name: robot_nw
    kind: robot
    start: corner_nw                    # (0.6, 4.4)
    goal: corner_se                     # (4.4, 0.6)
    limits: {max_speed_mps: 0.2, max_accel_mps2: 0.5}
    controller: *robot_controller
variants:
  A:
    agents.robot_sw.controller.cost_model: optimistic
    agents.robot_nw.controller.cost_model: optimistic
  B:
    agents.robot_sw.controller.cost_model: optimistic
    agents.robot_nw.controller.cost_model: optimistic
    agents.robot_sw.controller.wait_on_potential_conflict: true
  C:
    # The predicted region ahead of a moving robot spans its next 4 s (the nav default is 2 s,
    # made for people walking at 1–1.5 m/s); at 0.2 m/s, 2 s leave too little time to step aside.
    # Strategy C as in the corridor (e2a-corridor.yaml): the region ahead at the safety peak.
    agents.robot_sw.controller.cost_model: &strategy_c {type: optimistic_predictive, predictive_lookahead_s: 4, predictive_weight: 1}
    agents.robot_nw.controller.cost_model: *strategy_c
