# The thesis' experiments as hrisim reproduces them: read by `hrisim reproduce` (which scenario
# files to run, how many trials per configuration in each mode, how many get time series) and
# by scripts/plots/report.py (titles and thesis sections), so these strings live here only.
# trials are repetitions per configuration (variant × sweep point); `full` is the thesis' count.
# timeseries: how many of them are recorded (`all`, or a number; 0 = none).
# plan_sequence: Fig 3.18's three moments of one trial of that variant, drawn as the agent's
# planner view into <id>/fig3_18_{1,2,3}.png in every mode (src/analysis/plan_sequence.h).
experiments:
  - id: e1-crossing
    title: E1 crossing
    thesis: §3.3.1, §3.3.3, Fig 3.17, 3.18, 3.22, 3.23
    trials: {full: 100, quick: 30, ci: 12}
    timeseries: {full: all, quick: 10, ci: 3}
    plan_sequence: {variant: static, agent: robot}
  - id: e2a-corridor
    title: E2a corridor
    thesis: §3.2.5, Fig 3.10a, 3.11, 3.12
    trials: {full: 100, quick: 20, ci: 8}
  - id: e2b-curved-room
    title: E2b room with table (curved room)
    thesis: §3.2.5, Fig 3.10b, 3.13, 3.14
    trials: {full: 300, quick: 20, ci: 8}
  - id: e3-kitchen
    title: E3 kitchen validation
    thesis: §3.2.6, Fig 3.15
    trials: {full: 30, quick: 6, ci: 2}
  - id: e4-opportunism
    title: E4 opportunism
    thesis: §4.2, Fig 4.7, 4.8, 4.9
    trials: {full: 50, quick: 6, ci: 3}
  - id: e5-lab-crossing
    title: E5 lab crossing
    thesis: §3.4, Table 3.1, Fig 3.24, 3.28, 3.29
    trials: {full: 80, quick: 30, ci: 12}
    timeseries: {full: all, quick: 10, ci: 3}
# The encounter suite (issue 26): encounters the thesis' experiments do not contain, with E5's
# robot and walking person (§3.4) and three planners each (Static, ContextCost, go_to_goal); their
# baselines are measured values (scripts/update-suite-baselines.sh), not the thesis'.
  - id: encounter-suite-corridor
    title: Encounter suite, 3 m corridor (head-on, overtaking, a standing robot)
    thesis: not in the thesis; E5's models (§3.4)
    trials: {full: 30, quick: 10, ci: 3}
  - id: encounter-suite-crossings
    title: Encounter suite, crossings at 45°, 90° and 135°
    thesis: not in the thesis; E5's models and lab (§3.4)
    trials: {full: 30, quick: 10, ci: 3}
  - id: encounter-suite-two-people
    title: Encounter suite, two people crossing
    thesis: not in the thesis; E5's models and lab (§3.4)
    trials: {full: 30, quick: 10, ci: 3}
  - id: encounter-suite-group
    title: Encounter suite, a group of three in the 3 m corridor
    thesis: not in the thesis; E5's models (§3.4)
    trials: {full: 30, quick: 10, ci: 3}
  - id: encounter-suite-people
    title: Encounter suite, person versus person head-on
    thesis: not in the thesis; the walking person (docs/human-model.md)
    trials: {full: 30, quick: 10, ci: 3}
