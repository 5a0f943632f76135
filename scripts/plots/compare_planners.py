#!/usr/bin/python3
"""The "Compare your planner" section (README, docs/external-planners.md): for a run of
scenarios/compare-your-planner.yaml — or any sweep whose variants drive one robot with different
controllers, a crowd's included, or several such runs at once — the outcomes per variant, the
standard metric set (docs/metrics.md), the thesis' metrics and the crowd's per variant as the
mean with its bootstrap 95 % interval and as median [q1, q3] (min–max) n, a box plot per
metric, and the tests between variants, with report.py's tables and statistics.

Usage: /usr/bin/python3 compare_planners.py DIR [DIR ...] [--robot NAME] [--out OUT]
       /usr/bin/python3 compare_planners.py RUN_DIR ROBOT          (the older form)
Each DIR holds a trials.csv. With several, the variants are named "<DIR's name>/<variant>".
Writes OUT/COMPARE.md (OUT: --out, else the first DIR), its figures OUT/compare/<metric>.svg and
OUT/view/compare.js (the results browser's Compare tab, docs/results-browser.md), and prints
COMPARE.md.
"""
import argparse
import json
import math
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import report  # noqa: E402
from hrisim_results import Trials  # noqa: E402
from hrisim_stats import BOOTSTRAP_RESAMPLES, BOOTSTRAP_SEED, bootstrap_ci, clean  # noqa: E402

# (label, column, kind): a column "robot.<suffix>" is the compared robot's, "{human}.<suffix>"
# the single human's (runs without a crowd), "crowd.<metric>" the crowd's aggregate
# (docs/crowds.md). kind "rate": a per-trial 0/1 whose mean is a rate (plotted as the rate and
# its interval); "value": anything else (box plot). Metrics whose column a run lacks are listed
# as left out.
STANDARD = [  # docs/metrics.md: Francis et al. 2023 (Table 1), SocNavBench, SEAN 2.0
    ("success rate", "robot.success", "rate"),
    ("collision rate", "robot.collision", "rate"),
    ("SPL", "robot.spl", "value"),
    ("time to goal [s]", "robot.time_to_goal_s", "value"),
    ("path length [m]", "robot.path_length_m", "value"),
    ("path efficiency", "robot.path_efficiency", "value"),
    ("path irregularity [rad]", "robot.path_irregularity_rad", "value"),
    ("mean speed [m/s]", "robot.speed_mean_mps", "value"),
    ("mean acceleration [m/s²]", "robot.accel_mean_mps2", "value"),
    ("mean jerk [m/s³]", "robot.jerk_mean_mps3", "value"),
    ("min distance to people [m]", "robot.min_distance_to_humans_m", "value"),
    ("mean distance to closest person [m]", "robot.mean_distance_to_closest_human_m", "value"),
    ("share of time in personal space", "robot.share_personal", "value"),
    ("space compliance (share < 0.5 m)", "robot.space_compliance", "value"),
    ("personal-space violations robot→person", "robot.robot_on_person_personal_violations", "value"),
    ("personal-space violations person→robot", "robot.person_on_robot_personal_violations", "value"),
    ("min time to collision [s]", "robot.min_time_to_collision_s", "value"),
    ("stalled time [s]", "robot.stopped_time_s", "value"),
    ("failure to progress [episodes]", "robot.failure_to_progress", "value"),
    ("freezing time [s]", "robot.freezing_s", "value"),
]
THESIS = [  # §3.4.3's measures
    ("time in personal space [s]", "robot.time_personal_s", "value"),
    ("α mean [deg]", "robot.alpha_mean_deg", "value"),
    ("max lateral deviation [m]", "robot.max_lateral_deviation_m", "value"),
    ("total rotation [rad]", "robot.total_rotation_rad", "value"),
    ("collisions", "robot.collisions", "value"),
]
HUMAN = [  # with --counterfactual (docs/metrics.md#counterfactual)
    ("human: extra time to goal caused [s]", "{human}.cf_extra_time_to_goal_s", "value"),
    ("human: extra path length caused [m]", "{human}.cf_extra_path_length_m", "value"),
    ("human: drop in min walking speed [m/s]", "{human}.cf_min_speed_drop_mps", "value"),
]
CROWD = [  # docs/crowds.md
    ("crowd: people's mean walking speed [m/s]", "crowd.mean_speed_mps", "value"),
    ("crowd: extra time per leg [s]", "crowd.mean_extra_time_s", "value"),
    ("crowd: legs walked", "crowd.legs", "value"),
    ("crowd: person–person collisions", "crowd.collisions", "value"),
    ("crowd: people handed to their reactive model", "crowd.reacted", "value"),
]
METRICS = STANDARD + THESIS + HUMAN + CROWD
OUTCOMES = ["success", "timeout", "deadlock", "no_path", "error"]


class Data:
    """The compared groups (variants, of one or several runs) for report.metric_tables: each
    group's rows with the Trials they come from."""

    def __init__(self, runs, robot):
        self.robot = robot
        self.groups = []  # (name, trials, rows)
        for label, t in runs:
            for key, rows in t.cells():
                name = t.cell_label(key)
                self.groups.append((f"{label}/{name}" if label else name, t, rows))
        humans = [a for label, t in runs for a in t.agents() if a != robot]
        self.human = humans[0] if humans and all(not t.has("crowd.people") for _, t in runs) else None

    def names(self):
        return [g for g, _, _ in self.groups]

    def group(self, name):
        for g in self.groups:
            if g[0] == name:
                return g
        raise report.Skip(f"no variant '{name}'")

    def rows(self, name):
        return self.group(name)[2]

    def outcomes(self, name):
        _, t, rows = self.group(name)
        return t.text("outcome", rows)

    def column(self, template):
        if template.startswith("robot."):
            return f"{self.robot}." + template[len("robot."):]
        if template.startswith("{human}"):
            if self.human is None:
                raise report.Skip("no single human (a crowd, or none)")
            return template.format(human=self.human)
        return template

    def col(self, column, name, success_only=False):
        _, t, rows = self.group(name)
        if not t.has(column):
            if not any(other.has(column) for _, other, _ in self.groups):
                raise report.Skip(f"no column {column}")
            return np.full(len(rows), math.nan)  # another run's metric (a crowd's, say): blank here
        if success_only:
            rows = [r for r in rows if r[t.index["outcome"]] == "success"]
        return t.values(column, rows)


def metric_getter(template):
    def get(d, name):
        return d.col(d.column(template), name)
    return get


def slug(label):
    return re.sub(r"[^a-z0-9]+", "-", label.lower().replace("α", "alpha")).strip("-")


def interval(values, rate):
    a = clean(values)
    if a.size == 0:
        return "–"
    lo, hi = bootstrap_ci(a)
    digits = 2 if rate else 3
    return f"{report.num(float(a.mean()), digits)} [{report.num(lo, digits)}, {report.num(hi, digits)}] n={a.size}"


def box_plot(path, label, names, values, rate):
    """One metric per figure: a box per variant (or the rate and its interval), the bootstrap
    interval of the mean beside it."""
    import matplotlib

    matplotlib.use("Agg")
    matplotlib.rcParams["svg.hashsalt"] = "hrisim"  # the same file for the same data
    matplotlib.rcParams["svg.fonttype"] = "none"  # text as text: smaller, searchable
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(1.6 + 1.1 * len(names), 3.0))
    pos = np.arange(1, len(names) + 1)
    data = [clean(v) for v in values]
    if not rate:
        ax.boxplot([d if d.size else [math.nan] for d in data], positions=pos, widths=0.5, showfliers=True,
                   medianprops={"color": "#263238"}, flierprops={"markersize": 3})
    for x, d in zip(pos, data):
        if not d.size:
            continue
        lo, hi = bootstrap_ci(d)
        m = float(d.mean())
        off = 0.0 if rate else 0.33
        ax.errorbar([x + off], [m], yerr=[[m - lo], [hi - m]], fmt="o", color="#d62728", markersize=4, capsize=3)
    ax.set_xticks(pos)
    turn = max(len(n) for n in names) * len(names) > 40  # long names: slanted so they do not overlap
    ax.set_xticklabels(names, rotation=25 if turn else 0, ha="right" if turn else "center", fontsize=8)
    ax.set_xlim(0.4, len(names) + 0.7)
    ax.set_title(label, fontsize=9)
    ax.tick_params(axis="y", labelsize=8)
    ax.grid(axis="y", color="#eeeeee")
    if rate:
        ax.set_ylim(-0.05, 1.05)
    fig.text(0.99, 0.01, "red: mean and its bootstrap 95 % interval" + ("" if rate else "; box: quartiles"),
             ha="right", va="bottom", fontsize=6, color="#666666")
    fig.tight_layout(rect=(0, 0.04, 1, 1))  # room for the note below
    fig.savefig(path, format="svg", metadata={"Date": None})
    plt.close(fig)


def section(run_dirs, robot="robot", out_dir=None, figures=True):
    """COMPARE.md's text; with figures, its box plots written into out_dir/compare/."""
    runs = []
    for d in run_dirs:
        t = Trials(os.path.join(d, "trials.csv"))
        label = os.path.basename(os.path.normpath(os.path.abspath(d))) if len(run_dirs) > 1 else ""
        runs.append((label, t))
    agents = {a for _, t in runs for a in t.agents()}
    if robot not in agents:
        raise SystemExit(f"compare_planners: no agent '{robot}' in {', '.join(run_dirs)} "
                         f"(agents with columns: {', '.join(sorted(agents)) or 'none'}); name it with --robot")
    d = Data(runs, robot)
    names = d.names()
    scenarios = sorted({r[t.index["scenario"]] for _, t in runs for r in t.rows})
    total = sum(len(t.rows) for _, t in runs)
    out = [f"## Compare your planner: {', '.join(scenarios)} ({total} trials)", ""]
    if len(runs) > 1:
        out += ["Results: " + ", ".join(f"`{label}` ({os.path.normpath(p)})" for (label, _), p in zip(runs, run_dirs)),
                ""]
    rows = []
    for g in names:
        texts = d.outcomes(g)
        rows.append([g] + [str(texts.count(o)) for o in OUTCOMES])
    out += ["### Outcomes", "", report.table(["variant"] + OUTCOMES, rows), ""]

    notes, present = [], []
    for label, template, kind in METRICS:
        try:
            values = [metric_getter(template)(d, g) for g in names]
        except report.Skip as e:
            notes.append(f"metric '{label}' left out: {e}")
            continue
        if all(clean(v).size == 0 for v in values):
            notes.append(f"metric '{label}' left out: no values")
            continue
        present.append((label, template, kind, values))
    crowd = any(t.has("crowd.people") for _, t in runs)
    who = f"{robot} and the crowd" if crowd else robot
    out += [f"### {who} per variant: mean [bootstrap 95 % interval] n", "",
            f"Percentile bootstrap of the mean, {BOOTSTRAP_RESAMPLES:,} resamples from seed {BOOTSTRAP_SEED} "
            "(scripts/plots/hrisim_stats.py); blank values (a metric undefined in a trial) left out. "
            "Rates are the means of per-trial 0/1 values.", "",
            report.table(["metric"] + names, [[label] + [interval(v, kind == "rate") for v in values]
                                              for label, _, kind, values in present]), ""]
    spec = {"metrics": [(label, metric_getter(template)) for label, template, _, _ in present]}
    dist_rows, test_rows = report.metric_tables(d, spec, [])
    out += [f"### {who} per variant: median [q1, q3] (min–max) n", "", report.table(["metric"] + names, dist_rows), ""]
    if test_rows:
        out += ["### Tests between variants", "",
                "One-way ANOVA over all variants, two-sided Mann–Whitney U and Cliff's delta (δ > 0: the first "
                "of the pair larger) per pair.", "",
                report.table(["metric", "ANOVA", "pair", "Mann–Whitney U", "Cliff's δ"], test_rows), ""]
    if figures and present:
        fig_dir = os.path.join(out_dir, "compare")
        os.makedirs(fig_dir, exist_ok=True)
        out += ["### Box plots", "",
                "Per metric and variant: box from q1 to q3 with the median, whiskers to the last value within "
                "1.5 IQR, points beyond; red: the mean and its bootstrap 95 % interval (for rates only these).", ""]
        for label, _, kind, values in present:
            name = slug(label) + ".svg"
            box_plot(os.path.join(fig_dir, name), label, names, values, kind == "rate")
            alt = label.replace("[", "(").replace("]", ")")  # Markdown's alt text holds no brackets
            out.append(f"![{alt}](compare/{name})")
        out.append("")
    if notes:
        out += ["Notes:", ""] + [f"- {n}" for n in notes] + [""]
    return "\n".join(out)


def write_atomic(path, text):
    with open(path + ".tmp", "w") as f:
        f.write(text)
    os.replace(path + ".tmp", path)


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("dirs", nargs="+", metavar="DIR", help="a results directory with trials.csv")
    p.add_argument("--robot", default=None, help="the compared robot's name (default: robot)")
    p.add_argument("--out", default=None, help="where COMPARE.md and compare/ go (default: the first DIR)")
    p.add_argument("--no-figures", action="store_true", help="COMPARE.md without box plots")
    a = p.parse_args(argv)
    # The older form: RUN_DIR ROBOT.
    if a.robot is None and len(a.dirs) == 2 and not os.path.isfile(os.path.join(a.dirs[1], "trials.csv")):
        a.robot = a.dirs.pop()
    for d in a.dirs:
        if not os.path.isfile(os.path.join(d, "trials.csv")):
            p.error(f"{d}: no trials.csv there (expected {os.path.join(d, 'trials.csv')})")
    a.robot = a.robot or "robot"
    a.out = a.out or a.dirs[0]
    return a


def main(argv):
    a = parse_args(argv[1:])
    os.makedirs(a.out, exist_ok=True)
    text = section(a.dirs, a.robot, a.out, not a.no_figures)
    write_atomic(os.path.join(a.out, "COMPARE.md"), text)
    # For the results browser (docs/results-browser.md): a script file, as the page reads its
    # data from file:// ("<" escaped, so no text can end the script element).
    os.makedirs(os.path.join(a.out, "view"), exist_ok=True)
    write_atomic(os.path.join(a.out, "view", "compare.js"),
                 "HRISIM_COMPARE(" + json.dumps(text).replace("<", "\\u003c") + ");\n")
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
