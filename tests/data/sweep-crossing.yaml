# A small sweep on E1's crossing for the runner and Slurm tests (about 0.1 s per trial):
# 2 variants × 2 sweep points × 3 repetitions = 12 trials. The human's start jitter makes the
# seed matter; the slow variant times out, the fast one arrives.
name: sweep-crossing
world: ../../models/worlds/crossing_room.xml
seed: 7
timing: {timeout_s: 12}
trials: 3
variants:
  slow: {agents.robot.limits.max_speed_mps: 0.2}
  fast: {agents.robot.limits.max_speed_mps: 0.45, agents.robot.limits.max_accel_mps2: 1.0}
sweep:
  agents.interferer.behaviour.steps.0.speed_mps: [0.3, 0.5]
agents:
  - name: robot
    kind: robot
    start: robot_start
    goal: robot_goal
    limits: {max_speed_mps: 0.2}
    controller: {type: go_to_goal}
  - name: interferer
    kind: human
    start: human_start
    behaviour:
      type: script
      start_jitter_s: 2
      steps:
        - {move_to: human_goal, speed_mps: 0.2}
