# Compare your planner (README "Compare your planner", docs/external-planners.md): E1's crossing
# (§3.3.1; scenarios/e1-crossing.yaml, the same robot, interferer and dithering) driven by the
# thesis' HANP with the Static and the ContextCost model, by the Python example planner over the
# process protocol and by the C example plugin, in one sweep:
#   hrisim run scenarios/compare-your-planner.yaml --out /tmp/compare --jobs 2
# The plugin variant needs the example plugin built (it is part of hrisim's build:
# build/examples/planners/libstraight_to_goal.so). Installed, this file is
# share/hrisim/scenarios/compare-your-planner.yaml and names the installed plugin
# (lib/hrisim/planners/libstraight_to_goal.so) and Python planner (share/hrisim/examples/planners/).
# Both paths are relative to this file. Replace a variant's command or library with your own
# planner's, or add your planner as a variant from a file of your own that extends this one
# (docs/scenario-format.md#extends) or with --add-variant.
name: compare-your-planner
world: ../models/worlds/crossing_room.xml
seed: 1
trials: 30
timing: {physics_dt_s: 0.002, control_rate_hz: 20, timeout_s: 120, deadlock_window_s: 60, control_phase_jitter: true}
agents:
  - name: robot
    kind: robot
    model: b21
    start: robot_start                # (0, 2.4)
    goal: robot_goal                  # (3.5, 2.4)
    limits: {max_speed_mps: 0.2, max_accel_mps2: 0.5}
    controller:                       # E1's HANP (scenarios/e1-crossing.yaml)
      type: hanp
      cost_model: static
      cell_size_m: 0.15
      replan_rate_hz: 1
      latency_s: 0.3
      latency_jitter_s: 0.05
      velocity_mode: {type: projection, horizon_s: 5}
      start_jitter_s: 1.0
  - name: interferer
    kind: human
    start: human_start                # (1.5, 4.0)
    behaviour:
      type: script
      start_jitter_s: 1.0
      steps:
        - {move_to: human_goal, speed_mps: 0.2}   # (1.5, 0.3), straight, 0.2 m/s
variants:
  static: {agents.robot.controller.cost_model: static}
  context: {agents.robot.controller.cost_model: context}
  python:                             # it also declares its intent (docs/external-planners.md#intent)
    agents.robot.controller: {type: external, command: [python3, ../examples/planners/straight_to_goal.py], config: {intent: true}}
  c_plugin:
    agents.robot.controller: {type: plugin, library: ../build/examples/planners/libstraight_to_goal.so}
