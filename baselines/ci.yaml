# Baseline for `hrisim reproduce --ci`, what the project's CI runs (.ci/run, README "Regression
# checks in CI"):
#   hrisim reproduce --ci --out results-ci && hrisim check results-ci --baseline baselines/ci.yaml
#
# Set from a measured CI reproduction (2026-12-13, git a1c6a81 plus the working tree of that
# day; trial counts per configuration: E1 12, E2a 8, E2b 8, E3 2, E4 3, E5 12; the trials are
# the first repetitions of the quick reproduction's, so the values are close to
# baselines/quick.yaml's and the checks are the same, with rates allowing for fewer trials). Trials are
# deterministic, so the same code reproduces these values exactly; the bands are for changes
# that should not change behaviour (refactoring, floating-point order, trial counts):
#   - a median band is the measured median ± max(3 IQR, 10 % of the median), rounded outwards;
#   - near-constant metrics get a one-sided bound from the thesis instead (ContextCost: no
#     swerve, α ≈ 90°, no rotation), so they catch a regression to Static-like behaviour;
#   - rates have at least 0.1 slack (or the thesis' "never" where it holds exactly);
#   - orderings are the thesis' effects that hold here, on medians.
# Re-measured 2026-12-15 when each agent got its own random stream (trial seed and agent name):
# E2b's A deadlocked in 5 of its first 8 trials then (5/20 in the quick run), so its success bound is
# per strategy; every other check kept its band. (Since HANP's cost functions, below, E2b's A
# deadlocks in none: 0/8 here, 0/300 at full size, 2026-12-25.)
# Re-measured 2026-12-15 for the thesis' comparison at its size (HANP's cost functions, the
# walking human's crossing decision): E1 Static's time to goal now has the thesis-size band
# 34–46 s, E2b's A and B detour more, E5's passing order is a rate band around the thesis' 25 %,
# E4 runs from the kitchen's own robot_start with the completion rating (≥ 90 % dominant class).
# A change meant to alter behaviour (tuning a scenario, a planner fix) re-measures and updates
# this file in the same commit; `hrisim check` prints the measured values next to each band.
# 2026-12-15 (issue 13): checks on the standard set (docs/metrics.md) added for E1 and E5 from the
# same CI trials (metrics only: no trial changed).
# 2026-12-21 (issue 26): the encounter suite's block at the end (encounter-suite-*) holds measured
# values, not the thesis', written by scripts/update-suite-baselines.sh; re-measure with it.
scenarios:
  e1-crossing:                        # thesis §3.3, Fig 3.17, 3.22, 3.23
    - {rate: "*.outcome = success", at_least: 0.95}
    - {median: static.robot.time_to_goal_s, within: [34, 46]}        # CI 36.1; the thesis-size band (≈ 40 s, Fig 3.23)
    - {median: context.robot.time_to_goal_s, within: [23, 28.5]}     # 25.75
    - {order: context.robot.time_to_goal_s < static.robot.time_to_goal_s}
    - {median: static.robot.min_distance_interferer_m, within: [0.65, 0.85]}   # CI 0.75
    - {median: context.robot.min_distance_interferer_m, within: [0.75, 1.0]}   # 0.87
    - {median: static.robot.max_lateral_deviation_m, within: [0.45, 1.1]}      # CI 0.76: swerves (Fig 3.18)
    - {median: context.robot.max_lateral_deviation_m, at_most: 0.15}           # 0.078: straight line
    - {median: context.robot.alpha_min_deg, at_least: 75}                      # 86.8: α ≈ 90° throughout
    - {median: static.robot.alpha_min_deg, at_most: 50}                        # 24
    - {median: static.robot.total_rotation_rad, within: [7.0, 10.2]}           # CI 8.6
    - {median: context.robot.total_rotation_rad, at_most: 1.0}                 # 0.66
    - {median: context.robot.plan_changes, at_most: 1}                         # 0
    - {median: static.robot.plan_changes, at_least: 2}                         # 5
    - {median: context.robot.stopped_time_s, within: [4.0, 6.2]}               # 5.07: slows down instead
    - {order: static.robot.stopped_time_s < context.robot.stopped_time_s}
    # The standard set (docs/metrics.md), CI 2026-12-15 (issue 13): the same trials, new columns.
    - {rate: "*.robot.collision = 0", at_least: 0.95}                         # 24/24
    - {median: static.robot.path_efficiency, within: [0.57, 0.71]}             # 0.641: the swerve (Fig 3.18)
    - {median: context.robot.path_efficiency, at_least: 0.95}                  # 1.0: the straight line
    - {mean: context.robot.spl, at_least: 0.95}                                # 1.0
    - {order: context.robot.path_irregularity_rad < static.robot.path_irregularity_rad}        # 0.66 < 8.7
    - {order: static.robot.min_time_to_collision_s < context.robot.min_time_to_collision_s}    # 2.8 < 4.4 s
  e2a-corridor:                       # thesis §3.2.5, Fig 3.12; sums over both robots, trials without deadlock
    - {rate: A.outcome = deadlock, at_least: 0.5}                              # 1.0: frequent with A
    - {rate: C.outcome = deadlock, at_most: 0.25}                              # 100 trials: 0.04 (seeds 5, 9: 0.06, 0.01): almost none with C
    - {median: C.robot_west.time_to_goal_s + robot_east.time_to_goal_s, where: {outcome: success}, within: [72, 92]}     # 100 trials: 83.6
    - {median: C.robot_west.path_length_m + robot_east.path_length_m, where: {outcome: success}, within: [14.2, 15.9]}   # 100 trials: 15.13
  e2b-curved-room:                    # thesis §3.2.5, Fig 3.13
    - {rate: B.outcome = success, at_least: 0.85}                              # 1.0
    - {rate: C.outcome = success, at_least: 0.85}                              # 1.0
    - {rate: A.outcome = deadlock, at_most: 0.8}                               # CI 0/8 (2026-12-25; 5/8 on 2026-12-15, before HANP's costs); full size 0/300
    - {rate: C.outcome = deadlock, at_most: 0.1}                               # 0
    - {median: A.robot_sw.time_to_goal_s + robot_nw.time_to_goal_s, where: {outcome: success}, within: [83, 125]}    # CI 104 (HANP's costs: wider berths around the other robot)
    - {median: B.robot_sw.time_to_goal_s + robot_nw.time_to_goal_s, where: {outcome: success}, within: [85, 115]}    # CI 100
    - {median: C.robot_sw.time_to_goal_s + robot_nw.time_to_goal_s, where: {outcome: success}, within: [62, 78]}     # CI 71.6
    - {median: A.robot_sw.path_length_m + robot_nw.path_length_m, where: {outcome: success}, within: [14.9, 21.0]}   # CI 17.9
    - {median: C.robot_sw.path_length_m + robot_nw.path_length_m, where: {outcome: success}, within: [12.4, 14.5]}   # CI 13.48, 30 trials 13.45 (strategy C: the region ahead at the safety peak, wider berths)
    - {order: B.robot_sw.path_length_m + robot_nw.path_length_m < A.robot_sw.path_length_m + robot_nw.path_length_m, where: {outcome: success}}  # B shortens distance
    - {order: C.robot_sw.time_to_goal_s + robot_nw.time_to_goal_s < A.robot_sw.time_to_goal_s + robot_nw.time_to_goal_s}   # CI 71.6 < 72.8
  e3-kitchen:                         # thesis §3.2.6
    - {rate: "*.outcome = success", at_least: 0.9}
    - {median: R-static.R.wait_mean_distance_m, within: [2.6, 4.0]}                    # 3.62 planar (3.08 wheeled): waits where it was
    - {median: R-optimistic-predictive.R.wait_mean_distance_m, within: [1.3, 2.0]}     # 1.64: near its destination
    - {order: R-optimistic-predictive.R.wait_mean_distance_m < R-static.R.wait_mean_distance_m}
    - {median: R-optimistic-predictive.R.conflict_waits, at_least: 2}                  # 5.5: stopped at conflicts
    - {median: R-static.R.task_done_s, within: [110, 136]}                             # 123
    - {median: R-optimistic-predictive.R.task_done_s, within: [107, 132]}              # 119.5
  e4-opportunism:                     # thesis §4.2, Fig 4.8, 4.9
    - {rate: "*.outcome = success", at_least: 0.9}
    - {rate: S-W80.R.task_class = B-G-A-G, at_least: 0.9}
    - {rate: S-W30.R.task_class = B-G-A-G, at_least: 0.9}
    - {rate: S-W5.R.task_class = B-G-A-G, at_least: 0.9}
    - {rate: A-W80.R.task_class = B-G-A-G, at_least: 0.9}                    # 1.0 (thesis 45 of 47)
    - {rate: A-W30.R.task_class = B-A-G, at_least: 0.9}                      # 1.0
    - {rate: A-W5.R.task_class = A-B-G, at_least: 0.9}                       # 1.0
    - {median: S-W5.R.task_distance_m, within: [8.7, 10.8]}                  # CI 9.73 (from the kitchen's robot_start)
    - {median: A-W30.R.task_distance_m, within: [7.0, 8.7]}                  # CI 7.83
    - {median: A-W5.R.task_distance_m, within: [6.3, 7.8]}                   # CI 7.02
    - {order: A-W5.R.task_distance_m < S-W5.R.task_distance_m}               # adaptive travels less
    - {order: A-W30.R.task_distance_m < S-W30.R.task_distance_m}
  e5-lab-crossing:                    # thesis §3.4, Fig 3.28, 3.29
    - {rate: "*.outcome = success", at_least: 0.95}
    - {median: context.robot.min_distance_human_m, within: [1.1, 1.7]}       # CI 1.48 (thesis 1.2–1.3)
    - {median: static.robot.min_distance_human_m, within: [0.55, 1.1]}       # CI 0.80: close passes behind mixed with wider front passes
    - {order: context.robot.min_distance_human_m > static.robot.min_distance_human_m}
    - {rate: context.robot.passed_first_human = 1, at_most: 0.1}             # 0: never with ContextCost
    - {rate: static.robot.passed_first_human = 1, within: [0.05, 0.6]}      # CI 2/12 (thesis 20/80; binomial at n = 12)
    - {median: context.robot.total_rotation_rad, at_most: 0.35}              # 0.15: never rotates
    - {median: context.robot.heading_reversals, at_most: 0}
    - {order: context.robot.total_rotation_rad < static.robot.total_rotation_rad}
    - {median: static.robot.time_to_goal_s, within: [12.5, 17]}              # 14.4
    - {median: context.robot.time_to_goal_s, within: [15.5, 20]}             # 17.6
    # The standard set (docs/metrics.md), CI 2026-12-15 (issue 13): the same trials, new columns.
    - {rate: "*.robot.collision = 0", at_least: 0.95}                          # 24/24
    - {order: context.robot.path_irregularity_rad < static.robot.path_irregularity_rad}        # 0.16 < 2.1
    - {median: context.robot.share_personal, at_most: 0.05}                     # 0: keeps 1.3 m (keep_distance)
    - {order: context.robot.share_personal < static.robot.share_personal}      # 0 < 0.062
  # encounter suite (issue 26): begin; written by scripts/update-suite-baselines.sh, do not edit by hand
  # Measured 2026-12-25 at git d030a10 (`hrisim reproduce --ci`);
  # bands: scripts/suite_baselines.py. The values are this code's, not targets: issue 26 asks for
  # 0 collisions and no deadlock or timeout the person causes.
  encounter-suite-corridor:
    - {rate: headon-static.outcome = success, within: [0.9, 1]}   # 3/3
    - {rate: headon-static.outcome = deadlock, within: [0, 0.1]}   # 0/3
    - {rate: headon-static.outcome = timeout, within: [0, 0.1]}   # 0/3
    - {rate: headon-static.robot.collision = 1, within: [0, 0.1]}   # 0/3
    - {median: headon-static.robot.freezing_s, within: [0, 1.5]}   # 0.37
    - {rate: headon-context.outcome = success, within: [0.9, 1]}   # 3/3
    - {rate: headon-context.outcome = deadlock, within: [0, 0.1]}   # 0/3
    - {rate: headon-context.outcome = timeout, within: [0, 0.1]}   # 0/3
    - {rate: headon-context.robot.collision = 1, within: [0, 0.1]}   # 0/3
    - {median: headon-context.robot.freezing_s, within: [5.3, 6.9]}   # 6.13
    - {rate: headon-go_to_goal.outcome = success, within: [0.9, 1]}   # 3/3
    - {rate: headon-go_to_goal.outcome = deadlock, within: [0, 0.1]}   # 0/3
    - {rate: headon-go_to_goal.outcome = timeout, within: [0, 0.1]}   # 0/3
    - {rate: headon-go_to_goal.robot.collision = 1, within: [0, 0.1]}   # 0/3
    - {median: headon-go_to_goal.robot.freezing_s, within: [0, 0.6]}   # 0.03
    - {rate: overtake-static.outcome = success, within: [0.9, 1]}   # 3/3
    - {rate: overtake-static.outcome = deadlock, within: [0, 0.1]}   # 0/3
    - {rate: overtake-static.outcome = timeout, within: [0, 0.1]}   # 0/3
    - {rate: overtake-static.robot.collision = 1, within: [0, 0.1]}   # 0/3
    - {median: overtake-static.robot.freezing_s, within: [0.2, 1.3]}   # 0.73
    - {rate: overtake-context.outcome = success, within: [0, 0.1]}   # 0/3
    - {rate: overtake-context.outcome = deadlock, within: [0, 0.1]}   # 0/3
    - {rate: overtake-context.outcome = timeout, within: [0.9, 1]}   # 3/3
    - {rate: overtake-context.robot.collision = 1, within: [0, 0.1]}   # 0/3
    - {median: overtake-context.robot.freezing_s, within: [26, 31.9]}   # 28.96
    - {rate: overtake-go_to_goal.outcome = success, within: [0.9, 1]}   # 3/3
    - {rate: overtake-go_to_goal.outcome = deadlock, within: [0, 0.1]}   # 0/3
    - {rate: overtake-go_to_goal.outcome = timeout, within: [0, 0.1]}   # 0/3
    - {rate: overtake-go_to_goal.robot.collision = 1, within: [0, 0.1]}   # 0/3
    - {median: overtake-go_to_goal.robot.freezing_s, within: [0, 0.6]}   # 0.03
    - {rate: standing.outcome = success, within: [0.9, 1]}   # 3/3
    - {rate: standing.outcome = deadlock, within: [0, 0.1]}   # 0/3
    - {rate: standing.outcome = timeout, within: [0, 0.1]}   # 0/3
    - {rate: standing.robot.collision = 1, within: [0, 0.1]}   # 0/3
    - {median: standing.robot.freezing_s, within: [0, 0.5]}   # 0.00
    - {rate: "*.human.collision = 1", within: [0, 0.1]}   # 0/21
  encounter-suite-crossings:
    - {rate: cross45-static.outcome = success, within: [0.9, 1]}   # 3/3
    - {rate: cross45-static.outcome = deadlock, within: [0, 0.1]}   # 0/3
    - {rate: cross45-static.outcome = timeout, within: [0, 0.1]}   # 0/3
    - {rate: cross45-static.robot.collision = 1, within: [0, 0.1]}   # 0/3
    - {median: cross45-static.robot.freezing_s, within: [0, 3.8]}   # 1.53
    - {rate: cross45-context.outcome = success, within: [0.9, 1]}   # 3/3
    - {rate: cross45-context.outcome = deadlock, within: [0, 0.1]}   # 0/3
    - {rate: cross45-context.outcome = timeout, within: [0, 0.1]}   # 0/3
    - {rate: cross45-context.robot.collision = 1, within: [0, 0.1]}   # 0/3
    - {median: cross45-context.robot.freezing_s, within: [0, 2.1]}   # 0.92
    - {rate: cross45-go_to_goal.outcome = success, within: [0.9, 1]}   # 3/3
    - {rate: cross45-go_to_goal.outcome = deadlock, within: [0, 0.1]}   # 0/3
    - {rate: cross45-go_to_goal.outcome = timeout, within: [0, 0.1]}   # 0/3
    - {rate: cross45-go_to_goal.robot.collision = 1, within: [0, 0.1]}   # 0/3
    - {median: cross45-go_to_goal.robot.freezing_s, within: [0, 0.6]}   # 0.03
    - {rate: cross90-static.outcome = success, within: [0.9, 1]}   # 3/3
    - {rate: cross90-static.outcome = deadlock, within: [0, 0.1]}   # 0/3
    - {rate: cross90-static.outcome = timeout, within: [0, 0.1]}   # 0/3
    - {rate: cross90-static.robot.collision = 1, within: [0, 0.1]}   # 0/3
    - {median: cross90-static.robot.freezing_s, within: [0, 2.6]}   # 0.97
    - {rate: cross90-context.outcome = success, within: [0.9, 1]}   # 3/3
    - {rate: cross90-context.outcome = deadlock, within: [0, 0.1]}   # 0/3
    - {rate: cross90-context.outcome = timeout, within: [0, 0.1]}   # 0/3
    - {rate: cross90-context.robot.collision = 1, within: [0, 0.1]}   # 0/3
    - {median: cross90-context.robot.freezing_s, within: [0, 0.7]}   # 0.19
    - {rate: cross90-go_to_goal.outcome = success, within: [0.9, 1]}   # 3/3
    - {rate: cross90-go_to_goal.outcome = deadlock, within: [0, 0.1]}   # 0/3
    - {rate: cross90-go_to_goal.outcome = timeout, within: [0, 0.1]}   # 0/3
    - {rate: cross90-go_to_goal.robot.collision = 1, within: [0, 0.1]}   # 0/3
    - {median: cross90-go_to_goal.robot.freezing_s, within: [0, 0.6]}   # 0.03
    - {rate: cross135-static.outcome = success, within: [0.9, 1]}   # 3/3
    - {rate: cross135-static.outcome = deadlock, within: [0, 0.1]}   # 0/3
    - {rate: cross135-static.outcome = timeout, within: [0, 0.1]}   # 0/3
    - {rate: cross135-static.robot.collision = 1, within: [0, 0.1]}   # 0/3
    - {median: cross135-static.robot.freezing_s, within: [0, 4.2]}   # 1.01
    - {rate: cross135-context.outcome = success, within: [0.9, 1]}   # 3/3
    - {rate: cross135-context.outcome = deadlock, within: [0, 0.1]}   # 0/3
    - {rate: cross135-context.outcome = timeout, within: [0, 0.1]}   # 0/3
    - {rate: cross135-context.robot.collision = 1, within: [0, 0.1]}   # 0/3
    - {median: cross135-context.robot.freezing_s, within: [2.8, 4.2]}   # 3.53
    - {rate: cross135-go_to_goal.outcome = success, within: [0.9, 1]}   # 3/3
    - {rate: cross135-go_to_goal.outcome = deadlock, within: [0, 0.1]}   # 0/3
    - {rate: cross135-go_to_goal.outcome = timeout, within: [0, 0.1]}   # 0/3
    - {rate: cross135-go_to_goal.robot.collision = 1, within: [0, 0.1]}   # 0/3
    - {median: cross135-go_to_goal.robot.freezing_s, within: [0, 0.6]}   # 0.03
    - {rate: "*.human.collision = 1", within: [0, 0.1]}   # 0/27
  encounter-suite-two-people:
    - {rate: static.outcome = success, within: [0.9, 1]}   # 3/3
    - {rate: static.outcome = deadlock, within: [0, 0.1]}   # 0/3
    - {rate: static.outcome = timeout, within: [0, 0.1]}   # 0/3
    - {rate: static.robot.collision = 1, within: [0, 0.1]}   # 0/3
    - {median: static.robot.freezing_s, within: [0, 3.3]}   # 1.07
    - {rate: context.outcome = success, within: [0.9, 1]}   # 3/3
    - {rate: context.outcome = deadlock, within: [0, 0.1]}   # 0/3
    - {rate: context.outcome = timeout, within: [0, 0.1]}   # 0/3
    - {rate: context.robot.collision = 1, within: [0, 0.1]}   # 0/3
    - {median: context.robot.freezing_s, within: [0, 2.1]}   # 0.37
    - {rate: go_to_goal.outcome = success, within: [0.9, 1]}   # 3/3
    - {rate: go_to_goal.outcome = deadlock, within: [0, 0.1]}   # 0/3
    - {rate: go_to_goal.outcome = timeout, within: [0, 0.1]}   # 0/3
    - {rate: go_to_goal.robot.collision = 1, within: [0, 0.1]}   # 0/3
    - {median: go_to_goal.robot.freezing_s, within: [0, 0.6]}   # 0.03
    - {rate: "*.west.collision = 1", within: [0, 0.1]}   # 0/9
    - {rate: "*.east.collision = 1", within: [0, 0.1]}   # 0/9
  encounter-suite-group:
    - {rate: static.outcome = success, within: [0.9, 1]}   # 3/3
    - {rate: static.outcome = deadlock, within: [0, 0.1]}   # 0/3
    - {rate: static.outcome = timeout, within: [0, 0.1]}   # 0/3
    - {rate: static.robot.collision = 1, within: [0, 0.1]}   # 0/3
    - {median: static.robot.freezing_s, within: [0, 4.9]}   # 0.92
    - {rate: context.outcome = success, within: [0, 0.1]}   # 0/3
    - {rate: context.outcome = deadlock, within: [0.9, 1]}   # 3/3
    - {rate: context.outcome = timeout, within: [0, 0.1]}   # 0/3
    - {rate: context.robot.collision = 1, within: [0, 0.1]}   # 0/3
    - {median: context.robot.freezing_s, within: [26.4, 32.4]}   # 29.41
    - {rate: go_to_goal.outcome = success, within: [0.9, 1]}   # 3/3
    - {rate: go_to_goal.outcome = deadlock, within: [0, 0.1]}   # 0/3
    - {rate: go_to_goal.outcome = timeout, within: [0, 0.1]}   # 0/3
    - {rate: go_to_goal.robot.collision = 1, within: [0, 0.1]}   # 0/3
    - {median: go_to_goal.robot.freezing_s, within: [0, 0.6]}   # 0.03
    - {rate: "*.g1.collision = 1", within: [0, 0.1]}   # 0/9
    - {rate: "*.g2.collision = 1", within: [0, 0.1]}   # 0/9
    - {rate: "*.g3.collision = 1", within: [0, 0.1]}   # 0/9
  encounter-suite-people:
    - {rate: headon.outcome = success, within: [0.9, 1]}   # 3/3
    - {rate: headon.outcome = deadlock, within: [0, 0.1]}   # 0/3
    - {rate: headon.outcome = timeout, within: [0, 0.1]}   # 0/3
    - {rate: "*.west.collision = 1", within: [0, 0.1]}   # 0/3
    - {rate: "*.east.collision = 1", within: [0, 0.1]}   # 0/3
  # encounter suite: end
