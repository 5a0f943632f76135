# E1, thesis §3.3.1 and §3.3.3 (Fig 3.16, 3.17, 3.22, 3.23): a robot "subject" crosses the path
# of an interferer that walks a straight line and ignores it. Compared: cost models Static and
# ContextCost (100 trials each in the thesis). The interferer was a robot in the thesis; here it
# is a kinematic human agent following the same script.
name: e1-crossing
world: ../models/worlds/crossing_room.xml
seed: 1
trials: 30
# control_phase_jitter: the subject's and the interferer's control loops tick on their own
# clocks, "natural dithering in ... the local planner" (§3.3.1).
# implicitfast: implicit in the wheel servos, without the Coriolis derivatives that are a third
# of a wheeled-B21 step in MuJoCo 2.2.2 (docs/architecture.md#integrators).
timing: {physics_dt_s: 0.002, control_rate_hz: 20, timeout_s: 120, deadlock_window_s: 60, control_phase_jitter: true, integrator: implicitfast}
agents:
  - name: robot
    kind: robot
    model: b21
    start: robot_start                # (0, 2.4)
    goal: robot_goal                  # (3.5, 2.4)
    limits: {max_speed_mps: 0.2, max_accel_mps2: 0.5}
    controller:
      type: hanp
      cost_model: static
      cell_size_m: 0.15               # ε = 15 cm (§3.3.1)
      replan_rate_hz: 1               # 1 Hz while the interferer moves (§3.3.1)
      latency_s: 0.3                  # ≈ 300 ms per plan (§3.3.1)
      latency_jitter_s: 0.05
      velocity_mode: {type: projection, horizon_s: 5}   # 5 s projection (§3.3.1)
      # "natural dithering in the process starting times" (§3.3.1) of the subject robot too; the
      # thesis gives no magnitude: the same 1 s as the interferer's start_jitter_s below.
      start_jitter_s: 1.0
  - name: interferer
    kind: human
    start: human_start                # (1.5, 4.0)
    behaviour:
      type: script
      start_jitter_s: 1.0             # "natural dithering in the process starting times" (§3.3.1)
      steps:
        - {move_to: human_goal, speed_mps: 0.2}   # (1.5, 0.3), straight, 0.2 m/s
variants:
  static: {agents.robot.controller.cost_model: static}
  context: {agents.robot.controller.cost_model: context}
