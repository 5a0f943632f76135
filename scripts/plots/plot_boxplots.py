#!/usr/bin/python3
"""Boxplots in the thesis' style from trials.csv:

  Fig 3.12 (corridor, E2a) and 3.13 (curved room, E2b): deadlocks per strategy, and over the
      trials without deadlock the sums over both robots of time to goal, stopped time, distance;
  Fig 3.23 (crossing, E1): S vs CC, time to goal, path length, stopped time, minimum distance;
  Fig 4.9 (E4): distance travelled until the tasks were achieved, per cell;
  E5: minimum robot–human distance per cost model, rotation, who passed first;
  E3: where R waited (distance from its destination) and task time per variant.

Usage: /usr/bin/python3 plot_boxplots.py RESULTS_DIR   (plots go to RESULTS_DIR/plots/)
"""
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import hrisim_plot as hp  # noqa: E402
from hrisim_plot import Skip  # noqa: E402
from hrisim_results import load_trials  # noqa: E402


def crossing_label(variant):
    return {"static": "S", "context": "CC"}.get(variant, variant)


def cell_label(variant):
    """E4's S-W80 → S-80 (Fig 4.8's row labels)."""
    m = re.fullmatch(r"([A-Za-z]+)-W?(\d+)", variant)
    return f"{m.group(1)}-{m.group(2)}" if m else variant


def need(trials, columns):
    missing = [c for c in columns if not trials.has(c)]
    if missing:
        raise Skip(f"{os.path.relpath(trials.path)} has no column {', '.join(missing)}")


def main_robot(trials):
    robots = trials.robots()
    if not robots:
        raise Skip(f"{trials.path}: no robot agent (no <agent>.plans column)")
    return "R" if "R" in robots else "robot" if "robot" in robots else robots[0]


def two_robot_figure(results, experiment, name, title):
    """Fig 3.12 / 3.13."""
    t = load_trials(results, experiment)
    if t is None:
        raise Skip(f"no {experiment}/trials.csv")
    robots = t.robots()
    if len(robots) < 2:
        raise Skip(f"{experiment}: expected two planner-driven robots, found {robots}")
    need(t, [f"{r}.{m}" for r in robots for m in ("time_to_goal_s", "stopped_time_s", "path_length_m")])
    variants = t.variants()
    fig, axes = hp.figure(4, width=2.6, height=3.0)
    deadlocks = [sum(1 for r in t.rows_of(v) if r[t.index["outcome"]] == "deadlock") for v in variants]
    totals = [len(t.rows_of(v)) for v in variants]
    hp.bars(axes[0][0], deadlocks, variants, "(a) deadlocks", "trials", totals)
    panels = [("time_to_goal_s", "(b) sum time to goal", "s"), ("stopped_time_s", "(c) sum stopped time", "s"),
              ("path_length_m", "(d) sum distance", "m")]
    for k, (metric, label, unit) in enumerate(panels, start=1):
        groups = []
        for v in variants:
            rows = [r for r in t.rows_of(v) if r[t.index["outcome"]] == "success"]
            groups.append(t.sum_over(robots, metric, rows) if rows else np.array([]))
        hp.boxplot(axes[0][k], groups, variants, label, unit)
    fig.suptitle(title + " (times and distances over trials without deadlock)")
    return hp.save(fig, os.path.join(results, "plots"), name)


def fig_3_12(results):
    return two_robot_figure(results, "e2a-corridor", "fig3_12_corridor", "E2a corridor, strategies A, B, C (cf. Fig 3.12)")


def fig_3_13(results):
    return two_robot_figure(results, "e2b-curved-room", "fig3_13_curved_room",
                            "E2b room with table, strategies A, B, C (cf. Fig 3.13)")


def fig_3_23(results):
    t = load_trials(results, "e1-crossing")
    if t is None:
        raise Skip("no e1-crossing/trials.csv")
    robot = main_robot(t)
    others = [a for a in t.agents() if a != robot]
    panels = [(f"{robot}.time_to_goal_s", "time to goal", "s"), (f"{robot}.path_length_m", "path length", "m"),
              (f"{robot}.stopped_time_s", "stopped time", "s")]
    if others:
        panels.append((f"{robot}.min_distance_{others[0]}_m", f"min distance to {others[0]}", "m"))
    need(t, [c for c, _, _ in panels])
    variants = t.variants()
    labels = [crossing_label(v) for v in variants]
    fig, axes = hp.figure(len(panels), width=2.6, height=3.0)
    for k, (col, title, unit) in enumerate(panels):
        hp.boxplot(axes[0][k], [t.values(col, t.rows_of(v)) for v in variants], labels, title, unit, whiskers="iqr")
    axes[0][0].axhline(17.5, color="0.5", ls=":", lw=1)
    axes[0][0].annotate("no interferer (17.5 s)", (0.02, 17.5), xycoords=("axes fraction", "data"), fontsize=7,
                        color="0.4", va="bottom")
    fig.suptitle("E1 crossing: S = Static, CC = ContextCost (cf. Fig 3.23)")
    return hp.save(fig, os.path.join(results, "plots"), "fig3_23_crossing")


def fig_4_9(results):
    t = load_trials(results, "e4-opportunism")
    if t is None:
        raise Skip("no e4-opportunism/trials.csv")
    robot = main_robot(t)
    panels = [(f"{robot}.task_distance_m", "distance travelled until tasks achieved", "m"),
              (f"{robot}.task_done_s", "task time", "s")]
    need(t, [panels[0][0]])
    panels = [p for p in panels if t.has(p[0])]
    cells = t.cells()
    labels = [cell_label(t.cell_label(k)) for k, _ in cells]
    fig, axes = hp.figure(len(panels), width=4.2, height=3.2)
    for k, (col, title, unit) in enumerate(panels):
        hp.boxplot(axes[0][k], [t.values(col, rows) for _, rows in cells], labels, title, unit)
    fig.suptitle("E4: S = fixed order, A = adaptive; H busy at A for 5/30/80 s (cf. Fig 4.9)")
    return hp.save(fig, os.path.join(results, "plots"), "fig4_9_distance")


def e5_min_distance(results):
    t = load_trials(results, "e5-lab-crossing")
    if t is None:
        raise Skip("no e5-lab-crossing/trials.csv")
    robot = main_robot(t)
    humans = t.humans()
    if not humans:
        raise Skip("e5-lab-crossing: no human agent")
    human = humans[0]
    col = f"{robot}.min_distance_{human}_m"
    need(t, [col])
    variants = t.variants()
    labels = [crossing_label(v) for v in variants]
    fig, axes = hp.figure(3, width=3.0, height=3.0)
    groups = [t.values(col, t.rows_of(v)) for v in variants]
    hp.boxplot(axes[0][0], groups, labels, "minimum distance (centres)", "m", whiskers="iqr")
    axes[0][0].axhspan(1.2, 1.3, color="0.85", zorder=0)
    ax = axes[0][1]
    lo = min([np.nanmin(g) for g in groups if np.isfinite(g).any()] + [0.0])
    hi = max([np.nanmax(g) for g in groups if np.isfinite(g).any()] + [2.0])
    bins = np.linspace(lo, hi, 25)
    for i, (g, label) in enumerate(zip(groups, labels)):
        ax.hist(g[np.isfinite(g)], bins=bins, alpha=0.6, label=label, color=hp.VARIANT_COLORS[i % 8])
    ax.axvspan(1.2, 1.3, color="0.85", zorder=-1, label="thesis CC 1.2–1.3 m")
    ax.set_xlabel("minimum distance [m]")
    ax.set_ylabel("trials")
    ax.set_title("distribution per cost model")
    ax.legend(fontsize=7)
    rot = f"{robot}.total_rotation_rad"
    if t.has(rot):
        hp.boxplot(axes[0][2], [t.values(rot, t.rows_of(v)) for v in variants], labels, "total rotation", "rad",
                   whiskers="iqr")
    else:
        axes[0][2].set_axis_off()
    fig.suptitle("E5 lab crossing: S = Static (stop in front), CC = ContextCost (keep distance)")
    return hp.save(fig, os.path.join(results, "plots"), "e5_min_distance")


def e3_waiting(results):
    t = load_trials(results, "e3-kitchen")
    if t is None:
        raise Skip("no e3-kitchen/trials.csv")
    robot = main_robot(t)
    panels = [(f"{robot}.wait_mean_distance_m", "R's distance from its destination while waiting", "m"),
              (f"{robot}.wait_s", "time R waited", "s"), (f"{robot}.task_done_s", "task time", "s")]
    need(t, [panels[0][0]])
    panels = [p for p in panels if t.has(p[0])]
    cells = t.cells()
    labels = [t.cell_label(k) for k, _ in cells]
    fig, axes = hp.figure(len(panels), width=3.2, height=3.2)
    for k, (col, title, unit) in enumerate(panels):
        hp.boxplot(axes[0][k], [t.values(col, rows) for _, rows in cells], labels, title, unit)
    fig.suptitle("E3 kitchen validation (§3.2.6)")
    return hp.save(fig, os.path.join(results, "plots"), "e3_waiting")


FIGURES = {
    "e1-crossing": [fig_3_23],
    "e2a-corridor": [fig_3_12],
    "e2b-curved-room": [fig_3_13],
    "e3-kitchen": [e3_waiting],
    "e4-opportunism": [fig_4_9],
    "e5-lab-crossing": [e5_min_distance],
}


def main(argv):
    return hp.run_figures(FIGURES, argv, __doc__)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
