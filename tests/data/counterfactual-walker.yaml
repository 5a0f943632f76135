# The counterfactual's test scenario (docs/metrics.md#counterfactual): a B21 driving straight
# south across the lab and a walking human crossing its line from the west, who reaches the
# crossing just after the robot and gives way (docs/human-model.md). `apart`: the robot drives
# a short way in the north-east corner and never meets the person, so the person's cost must be
# exactly 0 although its speed and start are drawn per trial.
name: counterfactual-walker
world: ../../models/worlds/lab.xml
seed: 3
trials: 2
timing: {physics_dt_s: 0.002, control_rate_hz: 20, timeout_s: 40, deadlock_window_s: 30}
counterfactual: true
agents:
  - name: robot
    kind: robot
    model: b21
    start: robot_north                    # (6, -0.5), heading south
    goal: robot_south                     # (6, -6.5)
    limits: {max_speed_mps: 0.5, max_accel_mps2: 0.5, max_turn_rate_radps: 1.0}
    controller: {type: go_to_goal}
  - name: human
    kind: human
    start: [1.0, -3.5]
    behaviour:
      type: walking
      goal: [11.0, -3.5]
      preferred_speed_mps: 1.5
      speed_jitter: 0.05
      start_delay_s: 2.5
      start_jitter_s: 0.5
      margin_sd_m: 0.0
variants:
  yield: {}
  apart:
    agents.robot.start: [10.0, -0.5, 0]
    agents.robot.goal: [11.0, -0.5]
