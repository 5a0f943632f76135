# E1 with one more variant (docs/scenario-format.md#extends): everything else is e1-crossing.yaml's.
extends: ../e1-crossing.yaml
name: e1-my-variant
variants:
  fast_context: {agents.robot.controller.cost_model: context, agents.robot.limits.max_speed_mps: 0.3}
