#!/usr/bin/python3
"""Draws every figure and writes REPORT.md for a results directory of `hrisim reproduce`
(one folder per experiment with trials.csv and, for E1/E5, timeseries/; reproduction.json).

Per experiment: the thesis' reported results (with the thesis section and figure) next to
ours (median [q1, q3], counts) with the gap and a verdict ("holds" only through `magnitude` or
`rate_magnitude`, within the tolerance they state; else "direction only" or "does not hold");
for E1 Fig 3.18's plans at three moments (plan_sequence_lines); metric
distributions per variant; tests between variants (one-way ANOVA as in the thesis, Mann–Whitney
U, Cliff's delta); the plots. Experiments without results, and plots whose columns are missing,
are listed with the reason instead, so the report always builds.

Usage: /usr/bin/python3 report.py RESULTS_DIR
"""
import itertools
import math
import os
import re
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_boxplots  # noqa: E402
import plot_trajectories  # noqa: E402
import table_sequences  # noqa: E402
from hrisim_plot import Skip  # noqa: E402
from hrisim_results import load_reproduction, load_trials  # noqa: E402
from hrisim_stats import anova, cliffs_delta, delta_magnitude, describe, mann_whitney  # noqa: E402

def load_experiments(results):
    """The thesis' experiments (id, title, thesis sections) from the table hrisim reproduce ran
    with (reproduction.json names it), else the repository's scenarios/experiments.yaml."""
    import yaml
    path = (load_reproduction(results) or {}).get("experiments_file") or ""
    if not os.path.exists(path):
        path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scenarios", "experiments.yaml")
    with open(path, encoding="utf-8") as f:
        table = yaml.safe_load(f)
    return [(e["id"], e["title"], e["thesis"]) for e in table["experiments"]]


FIGURES = {}
for module in (plot_boxplots, plot_trajectories):
    for experiment, figures in module.FIGURES.items():
        FIGURES.setdefault(experiment, []).extend(figures)
FIGURES["e4-opportunism"].insert(0, table_sequences.fig_4_8)


# ---------------------------------------------------------------- formatting

def num(v, digits=3):
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "–"
    if isinstance(v, float) and math.isinf(v):
        return "∞"
    a = abs(v)
    if a != 0 and (a >= 1e5 or a < 1e-3):
        return f"{v:.2e}"
    return f"{v:.{digits}g}" if a < 10 ** digits else f"{v:.0f}"


def pval(p):
    if p is None or math.isnan(p):
        return "–"
    return "< 0.001" if p < 0.001 else f"{p:.3f}"


def dist(values):
    """median [q1, q3] (min–max) n."""
    d = describe(values)
    if d["n"] == 0:
        return "no values"
    return f"{num(d['median'])} [{num(d['q1'])}, {num(d['q3'])}] ({num(d['min'])}–{num(d['max'])}) n={d['n']}"


def short(values):
    d = describe(values)
    return "no values" if d["n"] == 0 else f"{num(d['median'])} [{num(d['q1'])}, {num(d['q3'])}]"


def median(values):
    d = describe(values)
    return d["median"] if d["n"] else math.nan


def table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(str(c).replace("|", "\\|") for c in r) + " |" for r in rows]
    return "\n".join(out)


def direction(ok, *values):
    """For a claim the thesis makes without a value to compare a magnitude with (an ordering, "yes",
    "frequent"): "direction only" when ours goes the thesis' way, else "does not hold"; "n/a" when
    a value it depends on could not be measured. Never "holds": that takes `magnitude` or
    `rate_magnitude` and the tolerance they state."""
    if any(v is None or (isinstance(v, float) and math.isnan(v)) for v in values):
        return "n/a (no values)"
    return "direction only" if ok else "does not hold"


def magnitude(ours, lo, hi, direction_ok, unit, tolerance=0.10):
    """Compares a magnitude with the thesis' value [lo, hi] (lo == hi for a single value): "holds"
    only within the thesis' range widened by `tolerance` (its own spread where it gives one, else
    ±10 %), stated next to the verdict; else "direction only" when the effect's direction is the
    thesis', else "does not hold", with the distance."""
    if ours is None or (isinstance(ours, float) and math.isnan(ours)):
        return "n/a (no values)"
    a, b = min(lo * (1 - tolerance), lo * (1 + tolerance)), max(hi * (1 - tolerance), hi * (1 + tolerance))
    band = f"tolerance [{num(a)}, {num(b)}] {unit}"
    if a <= ours <= b:
        return f"holds ({band})"
    gap = ours - (b if ours > b else a)
    return f"{'direction only' if direction_ok else 'does not hold'}: {signed(gap, unit)} outside ({band})"


def wilson(hits, n):
    """The 95 % Wilson interval of the rate hits / n (n > 0)."""
    z, p = 1.96, hits / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return max(0.0, centre - half), min(1.0, centre + half)


def rate_magnitude(hits, n, thesis_hits, thesis_n, direction_ok):
    """A rate against the thesis': "holds" when the thesis' rate lies in the 95 % Wilson interval
    of ours at our trial count, stated next to the verdict."""
    if not n:
        return "n/a (no values)"
    lo, hi = wilson(hits, n)
    thesis = thesis_hits / thesis_n
    band = f"95 % interval of ours [{lo:.2f}, {hi:.2f}] at n = {n}, thesis {thesis:.2f}"
    if lo <= thesis <= hi:
        return f"holds ({band})"
    return f"{'direction only' if direction_ok else 'does not hold'} ({band})"


def signed(v, unit):
    return "–" if math.isnan(v) else f"{'+' if v > 0 else ''}{num(v)} {unit}"


# ---------------------------------------------------------------- metric access

class Data:
    """One experiment's trials with named groups (variants or cells) and metric lookups that
    raise Skip when a column is missing."""

    def __init__(self, trials, label=lambda s: s):
        self.t = trials
        self.groups = [(label(trials.cell_label(k)), rows) for k, rows in trials.cells()]
        self.robot = plot_boxplots.main_robot(trials)
        humans = trials.humans()
        self.human = humans[0] if humans else None

    def names(self):
        return [g for g, _ in self.groups]

    def rows(self, group):
        for g, rows in self.groups:
            if g == group:
                return rows
        raise Skip(f"no variant '{group}' (have: {', '.join(self.names())})")

    def col(self, column, group, success_only=False):
        if not self.t.has(column):
            raise Skip(f"no column {column}")
        rows = self.rows(group)
        if success_only:
            rows = [r for r in rows if r[self.t.index["outcome"]] == "success"]
        return self.t.values(column, rows)

    def rate(self, column, group, value):
        if not self.t.has(column):
            raise Skip(f"no column {column}")
        rows = self.rows(group)
        hits = sum(1 for v in self.t.text(column, rows) if v == value or _float_eq(v, value))
        return hits, len(rows)


def _float_eq(a, b):
    try:
        return float(a) == float(b)
    except ValueError:
        return False


def sum_metric(metric):
    """Per trial without deadlock, the sum over the planner-driven robots (Fig 3.12, 3.13)."""
    def get(d, group):
        rows = [r for r in d.rows(group) if r[d.t.index["outcome"]] == "success"]
        v = d.t.sum_over(d.t.robots(), metric, rows)
        if v is None:
            raise Skip(f"no column <robot>.{metric}")
        return v
    return get


def column_metric(suffix, success_only=False):
    """`<main robot>.<suffix>`; suffix may name the human with {human}."""
    def get(d, group):
        return d.col(f"{d.robot}." + suffix.format(human=d.human), group, success_only)
    return get


def outcome_metric(outcome):
    def get(d, group):
        return np.array([1.0 if r[d.t.index["outcome"]] == outcome else 0.0 for r in d.rows(group)])
    return get


# ---------------------------------------------------------------- per experiment

def e1_claims(d):
    s, c = "static", "context"
    ttg = column_metric("time_to_goal_s")
    ts, tc = ttg(d, s), ttg(d, c)
    mw = mann_whitney(tc, ts)
    rows = [
        ["time to goal, Static [s]", "≈ 40 (Fig 3.23)", short(ts),
         f"{signed(median(ts) - 40, 's')}; " + magnitude(median(ts), 40, 40, median(ts) > median(tc), "s")],
        ["time to goal, ContextCost [s]", "≈ 25 (Fig 3.23)", short(tc),
         f"{signed(median(tc) - 25, 's')}; " + magnitude(median(tc), 25, 25, median(tc) < median(ts), "s")],
        ["ContextCost faster than Static", "yes, ≈ 40 → 25 s (§3.3.3)",
         f"CC − S = {signed(median(tc) - median(ts), 's')} (MWU p {pval(mw['p']) if mw else '–'})",
         direction(median(tc) < median(ts), median(tc), median(ts))],
        ["without interferer [s]", "17.5 (3.5 m at 0.2 m/s)", "not run; the same bound applies",
         f"CC {signed(median(tc) - 17.5, 's')} over it"],
    ]
    amin, amax = column_metric("alpha_min_deg")(d, c), column_metric("alpha_max_deg")(d, c)
    amin_s, amax_s = column_metric("alpha_min_deg")(d, s), column_metric("alpha_max_deg")(d, s)
    rows.append(["α with ContextCost", "≈ 90° throughout (Fig 3.22a)",
                 f"median of per-trial min {num(median(amin))}°, max {num(median(amax))}°",
                 "min " + magnitude(median(amin), 90, 90, median(amin) > median(amin_s), "°")
                 + "; max " + magnitude(median(amax), 90, 90, median(amax) < median(amax_s), "°")])
    rows.append(["α with Static", "swerves in front, then behind (Fig 3.18)",
                 f"median of per-trial min {num(median(amin_s))}°",
                 direction(median(amin_s) < median(amin), median(amin_s), median(amin))])
    dev_s, dev_c = column_metric("max_lateral_deviation_m")(d, s), column_metric("max_lateral_deviation_m")(d, c)
    rows.append(["leaves the straight line", "Static yes, ContextCost no (Fig 3.17, 3.22)",
                 f"max lateral deviation S {short(dev_s)} m, CC {short(dev_c)} m",
                 direction(median(dev_s) > median(dev_c) and median(dev_c) < 0.15, median(dev_s), median(dev_c))])
    st_c, st_s = column_metric("stopped_time_s")(d, c), column_metric("stopped_time_s")(d, s)
    rows.append(["ContextCost avoids by slowing down", "speed modulation (Fig 3.22b)",
                 f"stopped time CC {short(st_c)} s vs S {short(st_s)} s",
                 direction(median(st_c) > median(st_s), median(st_c), median(st_s))])
    if d.human:
        hits, n = d.rate(f"{d.robot}.passed_first_{d.human}", s, "0")
        rows.append(["Static finally passes behind the interferer", "yes (Fig 3.18)", f"{hits}/{n} trials",
                     direction(hits > n / 2, float(n) if n else None)])
    front, behind = f"{d.robot}.first_plan_front", f"{d.robot}.last_plan_behind"
    if d.t.has(front) and d.t.has(behind):
        rows_s = d.rows(s)
        both = sum(1 for f, b in zip(d.t.values(front, rows_s), d.t.values(behind, rows_s)) if f == 1 and b == 1)
        rows.append(["Static plans: first in front, last behind", "yes in the sample trial (Fig 3.18)",
                     f"{both}/{len(rows_s)} trials", direction(both > len(rows_s) / 2, float(len(rows_s)) or None)])
    return rows


def plan_sequence_lines(results, experiment):
    """Fig 3.18 from <experiment>/fig3_18.csv (src/analysis/plan_sequence.h): the three moments
    with their times and passing sides, and how they were chosen; [] when not drawn."""
    import csv
    path = os.path.join(results, experiment, "fig3_18.csv")
    if not os.path.exists(path):
        return []
    with open(path, newline="") as f:
        moments = list(csv.DictReader(f))
    if len(moments) != 3:
        return [f"Fig 3.18 not shown: {path} has {len(moments)} moments, expected 3.", ""]
    first = moments[0]
    record = float(first["record_first_behind_s"])
    out = ["### Fig 3.18: the Static robot's plans during one trial", "",
           f"The planner's view as `hrisim costmap` draws it (yellow → dark red: social cost; purple: the "
           f"interferer's blocked disc, green with its heading; light blue: cells the search expanded; blue line: "
           f"the plan from the robot, green square, to its goal, red square) of trial `{first['trial_id']}` "
           f"(seed {first['seed']}), as in Fig 3.18a–c (§3.3.1). "
           f"The moments come from the trial itself: the view is taken once per replanning period "
           f"({num(float(first['look_period_s']))} s) from t = 0, and (1) is the first plan passing in front of the "
           f"interferer, (2) the longest plan still in front after it (the detour grown most, the robot alongside "
           f"the interferer), (3) the first plan behind after that. The trial is the first Static one whose own "
           f"adopted plans (trials.csv `first_plan_front`, `last_plan_behind`) went from front to behind; its "
           f"robot adopted its first plan behind at t = {num(record)} s (`first_behind_s`).", ""]
    words = {"front": "in front of", "behind": "behind", "none": "not across the line of"}
    for m in moments:
        side = words.get(m["side"], m["side"])
        out.append(f"![Fig 3.18 ({m['moment']}): t = {float(m['t_s']):.1f} s, the plan passes {side} the interferer]"
                   f"({experiment}/{m['png']})")
        out.append("")
        out.append(f"*Fig 3.18{'abc'[int(m['moment']) - 1]} in ours, moment {m['moment']}: t = {float(m['t_s']):.1f} s, "
                   f"the plan passes **{side}** the interferer, {num(float(m['path_length_m']))} m long "
                   f"(cost γ {num(float(m['plan_cost']))}).*")
        out.append("")
    return out


def e2_claims(d, curved):
    rows = []
    dead = {g: d.rate("outcome", g, "deadlock") for g in ("A", "B", "C")}
    a, c = dead["A"], dead["C"]
    rows.append(["deadlocks with A", "frequent (Fig 3.12a)", f"{a[0]}/{a[1]}",
                 direction(a[1] > 0 and c[1] > 0 and a[0] / a[1] > c[0] / c[1])])
    # "Almost none" has no number: read as at most 5 %, which our rate's 95 % interval must reach.
    c_lo = wilson(*c)[0] if c[1] else float("nan")
    rows.append(["deadlocks with C", "almost none (≤ 5 %)",
                 f"{c[0]}/{c[1]}" + (f" (95 % interval from {c_lo:.2f})" if c[1] else ""),
                 direction(c[1] > 0 and c_lo <= 0.05, c_lo)])
    ttg = {g: sum_metric("time_to_goal_s")(d, g) for g in ("A", "B", "C")}
    meds = {g: median(v) for g, v in ttg.items()}
    others = [meds[g] for g in ("A", "B") if not math.isnan(meds[g])]
    rows.append(["C fastest (sum time to goal)", "C lowest", ", ".join(f"{g} {short(v)}" for g, v in ttg.items()),
                 direction(all(meds["C"] < m for m in others), meds["C"], *(others or [None]))
                 + ("" if len(others) != 1 else " (one of A, B has no trial without deadlock)")])
    dist_ = {g: median(sum_metric("path_length_m")(d, g)) for g in ("A", "B")}
    gap = dist_["B"] - dist_["A"]
    if curved:
        rows.append(["B shortens distance", "yes in the curved room (Fig 3.13)",
                     f"sum distance B − A = {signed(gap, 'm')}", direction(gap < 0, gap)])
    else:
        rows.append(["B shortens distance", "not in the corridor (Fig 3.12)",
                     f"sum distance B − A = {signed(gap, 'm')}", direction(abs(gap) <= 0.05 * dist_["A"], gap)])
    if curved:
        rows.append(["samples", "300 successful per strategy", ", ".join(
            f"{g} {dead[g][1] - dead[g][0]}" for g in ("A", "B", "C")) + " without deadlock", "—"])
    return rows


def e3_groups(d):
    """(non-optimistic, optimistic) variant names, guessed from the names."""
    names = d.names()
    non = [n for n in names if re.search(r"non|safe|static|pessim", n, re.I)]
    opt = [n for n in names if n not in non and re.search(r"optim|predict", n, re.I)]
    if len(non) == 1 and len(opt) == 1:
        return non[0], opt[0]
    if len(names) == 2:
        return names[0], names[1]
    raise Skip(f"cannot tell the non-optimistic from the optimistic variant among {names}")


def e3_claims(d):
    non, opt = e3_groups(d)
    w = column_metric("wait_mean_distance_m")
    wn, wo = w(d, non), w(d, opt)
    rows = [["where R waits (distance from its destination) [m]",
             "optimistic: close to it (legible); non-optimistic: wherever it was (§3.2.6)",
             f"{opt} {short(wo)}, {non} {short(wn)}", direction(median(wo) < median(wn), median(wo), median(wn))]]
    try:
        tt = column_metric("task_done_s")
        rows.append(["task time [s]", "not reported", f"{opt} {short(tt(d, opt))}, {non} {short(tt(d, non))}", "—"])
    except Skip:
        pass
    return rows


def e4_share(d, group, cls):
    col = f"{d.robot}.task_class"
    rows = [r for r in d.rows(group) if r[d.t.index["outcome"]] == "success"]
    hits = sum(1 for v in d.t.text(col, rows) if v == cls)
    return hits, len(rows)


def e4_claims(d):
    if not d.t.has(f"{d.robot}.task_class"):
        raise Skip(f"no column {d.robot}.task_class")
    rows = []
    # Fig 4.8 counts only the successful runs, so a cell's rate is of its successful trials: the
    # thesis' S-80 is 47 of 47, A-80 45 of 47.
    thesis_fixed = {"S-80": 47, "S-30": 46, "S-5": 43}
    s_cells = [g for g in d.names() if g.startswith("S-")]
    parts = []
    for g in s_cells:
        h, n = e4_share(d, g, "B-G-A-G")
        k = thesis_fixed.get(g)
        parts.append(f"{g} " + (rate_magnitude(h, n, k, k, h == n) if k else f"{h}/{n} (no thesis count)"))
    rows.append(["fixed order (S-80, S-30, S-5)", "all B-G-A-G (47, 46, 43 of 50; the rest failed)",
                 ", ".join(f"{g} {h}/{n}" for g, (h, n) in zip(s_cells, (e4_share(d, g, "B-G-A-G") for g in s_cells))),
                 "; ".join(parts) or "n/a (no values)"])
    for cell, cls, thesis, (k, m), need in (("A-5", "A-B-G", "46 A-B-G (all successful)", (46, 46), 0.9),
                                            ("A-30", "B-A-G", "47 B-A-G (all successful)", (47, 47), 0.9),
                                            ("A-80", "B-G-A-G", "45 B-G-A-G, 2 B-A-G", (45, 47), 0.5)):
        try:
            h, n = e4_share(d, cell, cls)
        except Skip as e:
            rows.append([f"adaptive {cell}", thesis, f"n/a: {e}", "—"])
            continue
        rows.append([f"adaptive {cell}", thesis, f"{h}/{n} {cls}", rate_magnitude(h, n, k, m, n > 0 and h / n >= need)])
    dcol = column_metric("task_distance_m")
    parts, ok = [], []
    for w in ("5", "30", "80"):
        try:
            a, s = median(dcol(d, f"A-{w}")), median(dcol(d, f"S-{w}"))
        except Skip:
            continue
        parts.append(f"W{w}: A {num(a)} vs S {num(s)} m")
        ok.append(a <= 1.01 * s)  # "the same": within 1 %
    rows.append(["adaptive travels less or the same (within 1 %)", "yes (Fig 4.9)", "; ".join(parts) or "n/a",
                 direction(all(ok), *([] if ok else [None]))])
    return rows


def e5_claims(d):
    s, c = "static", "context"
    if not d.human:
        raise Skip("no human agent")
    md = column_metric("min_distance_{human}_m")
    ms, mc = md(d, s), md(d, c)
    rows = [["minimum distance, ContextCost [m]", "≈ 1.2–1.3 (§3.4.3)", short(mc),
             f"{signed(median(mc) - 1.25, 'm')} from 1.25; "
             + magnitude(median(mc), 1.2, 1.3, median(mc) > median(ms), "m")],
            ["minimum distance, Static [m]", "swerves; 0.5 when the human passed behind (Fig 3.32a)", short(ms), "—"]]
    rot_s, rot_c = column_metric("total_rotation_rad")(d, s), column_metric("total_rotation_rad")(d, c)
    rev_c = column_metric("heading_reversals")(d, c)
    rows.append(["ContextCost never rotates", "never rotated, straight path only (Fig 3.29)",
                 f"total rotation CC {short(rot_c)} rad, heading reversals {short(rev_c)}",
                 direction(median(rot_c) < 0.35 and median(rev_c) == 0, median(rot_c), median(rev_c))])
    rows.append(["Static rotates near the human", "yes (Fig 3.28a, f)", f"total rotation S {short(rot_s)} rad",
                 direction(median(rot_s) > median(rot_c), median(rot_s), median(rot_c))])
    col = f"{d.robot}.passed_first_{d.human}"
    hs, ns = d.rate(col, s, "1")
    hc, nc = d.rate(col, c, "1")
    rows.append(["robot passed first", "Static 20 of 80 (25 %), ContextCost never (0 of 90, §3.4.3, §3.4.4)",
                 f"S {hs}/{ns}, CC {hc}/{nc}",
                 "Static " + rate_magnitude(hs, ns, 20, 80, hs > hc)
                 + "; ContextCost " + rate_magnitude(hc, nc, 0, 90, hc < hs)])
    try:
        re_c = column_metric("reaccelerations")(d, c)
        rows.append(["ContextCost velocity profile", "brake → wait → restart, no re-acceleration (Fig 3.26)",
                     f"re-accelerations while braking or waiting {short(re_c)}", direction(median(re_c) == 0, median(re_c))])
    except Skip:
        pass
    return rows


THESIS_RESULTS = {
    "e1-crossing": {
        "label": lambda v: {"static": "static", "context": "context"}.get(v, v),
        "claims": e1_claims,
        "metrics": [
            ("time to goal [s]", column_metric("time_to_goal_s")),
            ("path length [m]", column_metric("path_length_m")),
            ("stopped time [s]", column_metric("stopped_time_s")),
            ("min distance to interferer [m]", column_metric("min_distance_{human}_m")),
            ("α mean [deg]", column_metric("alpha_mean_deg")),
            ("α min [deg]", column_metric("alpha_min_deg")),
            ("max lateral deviation [m]", column_metric("max_lateral_deviation_m")),
            ("total rotation [rad]", column_metric("total_rotation_rad")),
            ("plan changes", column_metric("plan_changes")),
        ],
    },
    "e2a-corridor": {
        "claims": lambda d: e2_claims(d, curved=False),
        "metrics": [
            ("deadlock (0/1)", outcome_metric("deadlock")),
            ("sum time to goal [s] (no deadlock)", sum_metric("time_to_goal_s")),
            ("sum stopped time [s] (no deadlock)", sum_metric("stopped_time_s")),
            ("sum distance [m] (no deadlock)", sum_metric("path_length_m")),
        ],
    },
    "e2b-curved-room": {
        "claims": lambda d: e2_claims(d, curved=True),
        "metrics": [
            ("deadlock (0/1)", outcome_metric("deadlock")),
            ("sum time to goal [s] (no deadlock)", sum_metric("time_to_goal_s")),
            ("sum stopped time [s] (no deadlock)", sum_metric("stopped_time_s")),
            ("sum distance [m] (no deadlock)", sum_metric("path_length_m")),
        ],
    },
    "e3-kitchen": {
        "claims": e3_claims,
        "metrics": [
            ("wait distance from destination [m]", column_metric("wait_mean_distance_m")),
            ("wait time [s]", column_metric("wait_s")),
            ("task time [s]", column_metric("task_done_s")),
            ("conflict waits", column_metric("conflict_waits")),
        ],
    },
    "e4-opportunism": {
        "label": plot_boxplots.cell_label,
        "claims": e4_claims,
        "pairs": lambda names: [(a, s) for a in names for s in names
                                if a.startswith("A-") and s.startswith("S-") and a[2:] == s[2:]],
        "metrics": [
            ("distance travelled [m]", column_metric("task_distance_m")),
            ("task time [s]", column_metric("task_done_s")),
            ("intention switches", column_metric("intention_switches")),
        ],
    },
    "e5-lab-crossing": {
        "claims": e5_claims,
        "metrics": [
            ("min distance to human [m]", column_metric("min_distance_{human}_m")),
            ("total rotation [rad]", column_metric("total_rotation_rad")),
            ("heading reversals", column_metric("heading_reversals")),
            ("robot passed first (0/1)", column_metric("passed_first_{human}")),
            ("time to goal [s]", column_metric("time_to_goal_s")),
            ("stopped time [s]", column_metric("stopped_time_s")),
            ("re-accelerations", column_metric("reaccelerations")),
        ],
    },
}


def suite_claims(d):
    raise Skip("not a thesis experiment (the encounter suite, issue 26): its baselines are measured values")


# The encounter suite (scenarios/experiments.yaml): no thesis claims; outcomes, collisions and the
# freezing robot (docs/metrics.md#freezing) per variant.
SUITE_RESULTS = {
    "claims": suite_claims,
    "pairs": lambda names: [],
    "metrics": [
        ("success (0/1)", outcome_metric("success")),
        ("deadlock (0/1)", outcome_metric("deadlock")),
        ("timeout (0/1)", outcome_metric("timeout")),
        ("robot collision (0/1)", column_metric("collision")),
        ("freezing time [s]", column_metric("freezing_s")),
        ("stopped time [s]", column_metric("stopped_time_s")),
        ("time to goal [s]", column_metric("time_to_goal_s")),
    ],
}

# The standard set of docs/metrics.md (Francis et al. 2023, Table 1): label, column suffix of the
# main robot (or of the human, "{human}."), and "mean" for per-trial 0/1 columns whose mean is a
# rate (success rate, collision rate, SPL).
STANDARD_SET = [
    ("success rate", "success", "mean"),
    ("collision rate", "collision", "mean"),
    ("SPL", "spl", "mean"),
    ("time to goal [s]", "time_to_goal_s", None),
    ("path length [m]", "path_length_m", None),
    ("path efficiency", "path_efficiency", None),
    ("path irregularity [rad]", "path_irregularity_rad", None),
    ("speed mean / max [m/s]", ("speed_mean_mps", "speed_max_mps"), None),
    ("acceleration mean / max [m/s²]", ("accel_mean_mps2", "accel_max_mps2"), None),
    ("jerk mean / max [m/s³]", ("jerk_mean_mps3", "jerk_max_mps3"), None),
    ("min distance to human [m]", "min_distance_to_humans_m", None),
    ("mean distance to closest human [m]", "mean_distance_to_closest_human_m", None),
    ("share of time intimate / personal / social", ("share_intimate", "share_personal", "share_social"), "mean"),
    ("space compliance (< 0.5 m)", "space_compliance", "mean"),
    ("personal-space violations robot→person / person→robot",
     ("robot_on_person_personal_violations", "person_on_robot_personal_violations"), "mean"),
    ("min time to collision [s]", "min_time_to_collision_s", None),
    ("stalled time [s]", "stopped_time_s", None),
    ("failure to progress", "failure_to_progress", "mean"),
    ("human: extra time to goal caused [s]", "{human}.cf_extra_time_to_goal_s", None),
    ("human: extra path length caused [m]", "{human}.cf_extra_path_length_m", None),
    ("human: drop in min walking speed [m/s]", "{human}.cf_min_speed_drop_mps", None),
]


def standard_set_lines(d):
    """The standard set per variant: medians [q1, q3], means for rates (docs/metrics.md)."""
    names = d.names()
    rows, missing = [], []
    for label, suffixes, kind in STANDARD_SET:
        suffixes = suffixes if isinstance(suffixes, tuple) else (suffixes,)
        cells = []
        try:
            for g in names:
                parts = []
                for sfx in suffixes:
                    column = sfx.format(human=d.human) if sfx.startswith("{human}") else f"{d.robot}.{sfx}"
                    v = d.col(column, g)
                    v = v[~np.isnan(v)] if len(v) else v
                    parts.append(("–" if len(v) == 0 else num(float(np.mean(v)))) if kind == "mean" else short(v))
                cells.append(" / ".join(parts))
        except Skip:
            missing.append(label)
            continue
        rows.append([label] + cells)
    if not rows:
        return []
    out = ["### The standard metric set (docs/metrics.md)", "",
           "Francis et al. 2023 (Table 1), SocNavBench and SEAN 2.0 names; rates and shares as means, "
           "the rest median [q1, q3] over trials.", "", table(["metric"] + names, rows), ""]
    if missing:
        out += [f"Not in these results: {', '.join(missing)}"
                + (" (run with --counterfactual for the human's cost)." if any(m.startswith("human:") for m in missing) else "."), ""]
    return out


def metric_tables(d, spec, notes):
    names = d.names()
    dist_rows, test_rows = [], []
    pairs = spec.get("pairs", lambda ns: list(itertools.combinations(ns, 2)) if len(ns) <= 4 else [])(names)
    for label, get in spec["metrics"]:
        try:
            values = {g: get(d, g) for g in names}
        except Skip as e:
            notes.append(f"metric '{label}' left out: {e}")
            continue
        dist_rows.append([label] + [dist(values[g]) for g in names])
        a = anova([values[g] for g in names])
        if a and math.isnan(a["F"]):
            a = None  # every value equal: nothing to test
        first = True
        for x, y in pairs:
            mw = mann_whitney(values[x], values[y])
            if mw is None:
                continue
            delta = cliffs_delta(values[x], values[y])
            test_rows.append([
                label if first else "",
                f"F({a['df'][0]}, {a['df'][1]}) = {num(a['F'])}, p {pval(a['p'])}" if a and first else ("–" if first else ""),
                f"{x} vs {y}",
                f"U = {num(mw['U'])}, p {pval(mw['p'])}" if mw else "–",
                f"{num(delta, 2)} ({delta_magnitude(delta)})" if not math.isnan(delta) else "–",
            ])
            first = False
    return dist_rows, test_rows


def experiment_section(results, experiment, title, thesis, run_info):
    out = [f"## {title} ({thesis})", ""]
    t = load_trials(results, experiment)
    if run_info:
        out.append(f"Run: {run_info.get('status')}, {run_info.get('trials_per_configuration')} trials per configuration × "
                   f"{run_info.get('configurations')} configuration(s) in {run_info.get('wall_s')} s; outcomes: "
                   + (", ".join(f"{n} {k}" for k, n in run_info.get("outcomes", {}).items()) or "none")
                   + (f". {run_info['note']}" if run_info.get("note") else "") + ".")
        out.append("")
    if t is None:
        out += [f"No results: {experiment}/trials.csv not found"
                + (f" ({run_info['note']})" if run_info and run_info.get("note") else "") + ".", ""]
        return out
    spec = THESIS_RESULTS.get(experiment, SUITE_RESULTS)
    notes = []
    try:
        d = Data(t, spec.get("label", lambda s: s))
    except Skip as e:
        return out + [f"Cannot analyse: {e}.", ""]

    out += ["### The thesis and hrisim", ""]
    try:
        claims = spec["claims"](d)
        out += [table(["quantity", "thesis", "hrisim: median [q1, q3] or count", "gap / ordering"], claims), ""]
    except (Skip, KeyError, ZeroDivisionError) as e:
        out += [f"Comparison not available: {e}.", ""]

    if experiment in ("e1-crossing", "e5-lab-crossing"):
        out += standard_set_lines(d)
    dist_rows, test_rows = metric_tables(d, spec, notes)
    if dist_rows:
        out += ["### Per variant: median [q1, q3] (min–max) n", "",
                table(["metric"] + d.names(), dist_rows), ""]
    if test_rows:
        out += ["### Tests between variants", "",
                "One-way ANOVA over all variants (the thesis' test), two-sided Mann–Whitney U and Cliff's delta "
                "(δ > 0: the first of the pair larger) per pair.", "",
                table(["metric", "ANOVA", "pair", "Mann–Whitney U", "Cliff's δ"], test_rows), ""]
    if experiment == "e4-opportunism":
        try:
            out += ["### Fig 4.8: observed sequences per cell, ours (thesis, of 50)", "", table_sequences.markdown(t), ""]
        except Skip as e:
            notes.append(f"Fig 4.8 table left out: {e}")

    figures = []
    for f in FIGURES.get(experiment, []):
        try:
            figures.append(f(results))
        except Skip as e:
            notes.append(f"plot {f.__name__} skipped: {e}")
        except Exception as e:  # a plot must not keep the report from being written
            notes.append(f"plot {f.__name__} failed: {type(e).__name__}: {e}")
    out += plan_sequence_lines(results, experiment)
    if figures:
        out += ["### Figures", ""] + [f"![{png}](plots/{png})" for png in figures] + [""]
    if notes:
        out += ["Notes:", ""] + [f"- {n}" for n in notes] + [""]
    for n in notes:
        print(f"{experiment}: {n}")
    return out


def main(argv):
    if len(argv) != 2:
        print(__doc__)
        return 2
    results = argv[1]
    t0 = time.time()
    repro = load_reproduction(results) or {}
    runs = {e["id"]: e for e in repro.get("experiments", [])}
    lines = ["# hrisim: reproduction of Kruse (2014), *Planning for Human Robot Interaction*", ""]
    if repro:
        lines += [f"Mode **{repro.get('mode')}** on {repro.get('host')} with {repro.get('jobs')} worker(s), finished "
                  f"{repro.get('end_utc')} in {repro.get('wall_s')} s; hrisim {repro.get('hrisim_version')} "
                  f"(git {str(repro.get('git_revision'))[:12]}), MuJoCo {repro.get('mujoco_version')}.", ""]
    lines += [
        "Simulated runs are not expected to hit the thesis' numbers to the decimal; they are expected to show "
        "the same orderings and effects. Each experiment lists the thesis' result, ours, the gap and "
        "a verdict: **holds** only when ours lies within the tolerance stated next to it (the thesis' own "
        "range where it gives one, else ±10 % of its value; for a rate, when the thesis' rate lies in the 95 % "
        "Wilson interval of ours at our trial count); **direction only** when ours goes the thesis' way but "
        "misses that tolerance, or the thesis gives no value to compare with; else **does not hold**. "
        "Differences in setup: the interferers are kinematic agents following scripts; E5 uses a B21 at the PR2's speeds and a walking-human model instead of participants. "
        "Quartiles interpolate linearly (R type 7, as summary.csv); tests are computed in NumPy "
        "(Mann–Whitney with the normal approximation, tie and continuity corrected).", "",
        "| experiment | thesis | status | trials per configuration | configurations | wall time [s] | trials/s | "
        "real-time factor |",
        "|---|---|---|---|---|---|---|---|",
    ]
    experiments = load_experiments(results)
    for experiment, title, thesis in experiments:
        r = runs.get(experiment, {})
        exists = load_trials(results, experiment) is not None
        status = r.get("status", "results found" if exists else "no results")
        # The benchmark columns (docs/performance.md#the-benchmark): the sweep's trials run now per wall
        # second, and their simulated seconds per wall second (every worker together).
        speed = (f"{r['trials_per_s']:.2f} | {r['realtime_factor']:.1f}" if r.get("ran") else "– | –")
        lines.append(f"| {title} | {thesis} | {status} | {r.get('trials_per_configuration', '–')} | "
                     f"{r.get('configurations', '–')} | {r.get('wall_s', '–')} | {speed} |")
    lines.append("")
    for experiment, title, thesis in experiments:
        lines += experiment_section(results, experiment, title, thesis, runs.get(experiment))
    path = os.path.join(results, "REPORT.md")
    with open(path + ".tmp", "w") as f:
        f.write("\n".join(lines))
    os.replace(path + ".tmp", path)
    print(f"wrote {path} ({time.time() - t0:.1f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
