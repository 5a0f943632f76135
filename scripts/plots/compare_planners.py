#!/usr/bin/python3
"""The "Compare your planner" section (README, docs/external-planners.md): for a run of
scenarios/compare-your-planner.yaml — or any sweep whose variants drive one robot with different
controllers — the outcomes per variant, the robot's metrics per variant (median [q1, q3]
(min–max) n) and the tests between variants, with report.py's tables and statistics.

Usage: /usr/bin/python3 compare_planners.py RUN_DIR [ROBOT]
Writes RUN_DIR/COMPARE.md and prints it.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import report  # noqa: E402
from hrisim_results import Trials  # noqa: E402

METRICS = [
    ("time to goal [s]", report.column_metric("time_to_goal_s")),
    ("path length [m]", report.column_metric("path_length_m")),
    ("stopped time [s]", report.column_metric("stopped_time_s")),
    ("min distance to {human} [m]", report.column_metric("min_distance_{human}_m")),
    ("time in personal space [s]", report.column_metric("time_personal_s")),
    ("α mean [deg]", report.column_metric("alpha_mean_deg")),
    ("max lateral deviation [m]", report.column_metric("max_lateral_deviation_m")),
    ("total rotation [rad]", report.column_metric("total_rotation_rad")),
    ("collisions", report.column_metric("collisions")),
]


class Data(report.Data):
    """report.Data with the robot named (an external planner reports no `.plans`)."""

    def __init__(self, trials, robot):
        self.t = trials
        self.groups = [(trials.cell_label(k), rows) for k, rows in trials.cells()]
        self.robot = robot
        others = [a for a in trials.agents() if a != robot]
        self.human = others[0] if others else None


def section(run_dir, robot="robot"):
    t = Trials(os.path.join(run_dir, "trials.csv"))
    d = Data(t, robot)
    out = [f"## Compare your planner: {t.rows[0][t.index['scenario']]} ({len(t.rows)} trials)", ""]
    outcomes = ["success", "timeout", "deadlock", "no_path", "error"]
    rows = []
    for g in d.names():
        texts = [r[t.index["outcome"]] for r in d.rows(g)]
        rows.append([g] + [str(texts.count(o)) for o in outcomes])
    out += ["### Outcomes", "", report.table(["variant"] + outcomes, rows), ""]
    spec = {"metrics": [(label.format(human=d.human), get) for label, get in METRICS]}
    notes = []
    dist_rows, test_rows = report.metric_tables(d, spec, notes)
    out += [f"### {robot} per variant: median [q1, q3] (min–max) n", "", report.table(["metric"] + d.names(), dist_rows), ""]
    if test_rows:
        out += ["### Tests between variants", "",
                "One-way ANOVA over all variants, two-sided Mann–Whitney U and Cliff's delta (δ > 0: the first "
                "of the pair larger) per pair.", "",
                report.table(["metric", "ANOVA", "pair", "Mann–Whitney U", "Cliff's δ"], test_rows), ""]
    if notes:
        out += ["Notes:", ""] + [f"- {n}" for n in notes] + [""]
    return "\n".join(out)


def main(argv):
    if len(argv) not in (2, 3):
        print(__doc__)
        return 2
    text = section(argv[1], *(argv[2:]))
    path = os.path.join(argv[1], "COMPARE.md")
    with open(path + ".tmp", "w") as f:
        f.write(text)
    os.replace(path + ".tmp", path)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
