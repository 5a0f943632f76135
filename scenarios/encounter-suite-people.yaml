# Encounter suite (issue 26), person versus person head-on in the 3 m corridor
# (models/worlds/corridor_3m.xml), 0.2 m apart laterally, and no robot: the walking person of
# docs/human-model.md meeting itself. No planner; a trial that does not end is a timeout (the
# deadlock rule watches robots only), and standing_at_end says who stood.
# Part of `hrisim reproduce` (scenarios/experiments.yaml); baselines/ci.yaml and quick.yaml hold
# its measured values (re-measure: scripts/update-suite-baselines.sh).
name: encounter-suite-people
world: ../models/worlds/corridor_3m.xml
seed: 265
trials: 10
timing: {physics_dt_s: 0.002, control_rate_hz: 20, timeout_s: 60, deadlock_window_s: 30, integrator: implicitfast}
agents:
  - name: west
    kind: human
    start: [1, 0.1]
    behaviour: {type: walking, goal: [13, 0.1], preferred_speed_mps: 1.6, speed_jitter: 0.0625, start_delay_s: 0.5, start_jitter_s: 1.0}
  - name: east
    kind: human
    start: [13, -0.1]
    behaviour: {type: walking, goal: [1, -0.1], preferred_speed_mps: 1.6, speed_jitter: 0.0625, start_delay_s: 0.5, start_jitter_s: 1.0}
variants:
  headon: {}
