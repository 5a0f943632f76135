# E1's crossing (§3.3.1) with this lab's components next to the thesis' ContextCost: the robot
# crosses the path of a person who walks a straight line and ignores it. `world:` names hrisim's
# installed crossing room (a relative path not found beside this file is looked up in hrisim's
# data, docs/scenario-format.md#world).
name: extension-crossing
world: models/worlds/crossing_room.xml
seed: 1
trials: 4
timing: {physics_dt_s: 0.002, control_rate_hz: 20, timeout_s: 120, deadlock_window_s: 60}
agents:
  - name: robot
    kind: robot
    model: b21
    start: robot_start
    goal: robot_goal
    limits: {max_speed_mps: 0.2, max_accel_mps2: 0.5}
    controller: {type: hanp, cost_model: context, cell_size_m: 0.15, replan_rate_hz: 1,
                 velocity_mode: {type: projection, horizon_s: 5}}
  - name: interferer
    kind: human
    start: human_start
    behaviour:
      type: script
      start_jitter_s: 1.0
      steps:
        - {move_to: human_goal, speed_mps: 0.2}
variants:
  context: {}
  keep_right: {agents.robot.controller.cost_model: keep_right}
  cautious: {agents.robot.controller: {type: cautious, stop_distance_m: 1.2}}
