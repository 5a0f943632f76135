# E5, thesis §3.4 (Table 3.1, Fig 3.24, 3.28, 3.29): the robot crosses the path of a walking
# person at 90° in an empty lab. Compared: Static (with the stop-in-front velocity mode) and
# ContextCost (with keep-distance), ≥ 80 trials each. The thesis used a PR2; a B21 is used here
# (docs/models.md#b21), at the PR2's 0.45–0.55 m/s. The person is the walking-human model.
name: e5-lab-crossing
world: ../models/worlds/lab.xml
seed: 5
trials: 30
# implicitfast: implicit in the wheel servos, without the Coriolis derivatives that are a third
# of a wheeled-B21 step in MuJoCo 2.2.2 (docs/architecture.md#integrators).
timing: {physics_dt_s: 0.002, control_rate_hz: 20, timeout_s: 60, deadlock_window_s: 30, integrator: implicitfast}
agents:
  - name: robot
    kind: robot
    model: b21
    start: robot_north                    # (6, -0.5): always from the north (this file has no
    goal: robot_south                     # sweep); robot_south (6, -6.5) is the goal
    limits: {max_speed_mps: 0.5, max_accel_mps2: 0.5, max_turn_rate_radps: 1.0}
    controller:
      type: hanp
      cost_model: static
      cell_size_m: 0.15
      replan_rate_hz: 10                  # 10 Hz in E5 (§3.4)
      latency_s: 0.05                     # not measured in E5; a faster planner than E1's
      latency_jitter_s: 0.02
      speed_jitter: 0.1                   # 0.45–0.55 m/s
      velocity_mode: {type: stop_in_front, stop_distance_m: 1.0}
  - name: human
    kind: human
    start: human_start                    # (0.5, -3.5)
    behaviour:                            # the model: docs/human-model.md
      type: walking
      goal: human_goal                    # (11.5, -3.5)
      preferred_speed_mps: 1.6            # §3.4.3: average walking speeds 1.5–1.7 m/s
      speed_jitter: 0.0625                #   i.e. 1.6 ± 0.1
      # §3.4: participant and robot "start moving ... at roughly the same time" when the robot
      # says "go": ≈ 0.5 s assumed for reacting and starting the first step, up to 1 s more for the
      # "roughly" (not measured in the thesis).
      start_delay_s: 0.5
      start_jitter_s: 1.0
variants:
  static:
    agents.robot.controller.cost_model: static
    agents.robot.controller.velocity_mode: {type: stop_in_front, stop_distance_m: 1.0}
  context:
    agents.robot.controller.cost_model: context
    agents.robot.controller.velocity_mode: {type: keep_distance, min_distance_m: 1.3}
