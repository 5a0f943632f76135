#!/usr/bin/python3
"""The encounter suite's baseline block (scripts/update-suite-baselines.sh).

Usage: suite_baselines.py RESULTS_DIR BASELINE_YAML MODE "ID ID ..."

Reads RESULTS_DIR/<id>/trials.csv of each suite experiment, prints the measured table (per
encounter and planner: trials, success, deadlock, timeout, trials with a collision, freezing time,
who stood at the end) and rewrites the block between the suite's marker comments in BASELINE_YAML
(appended at the end the first time). Per variant the checks are the measured values with bands:
  - rates (success, deadlock, timeout, a robot collision): the measured share ± 0.1 (the baselines'
    rule "rates have at least 0.1 slack"), clipped to [0, 1];
  - the median freezing time: ± max(3 IQR, 10 % of the median, 0.5 s: the freezing check's
    period), rounded outwards to 0.1 s, not below 0;
and per person over every variant, the share of trials in which it collided ± 0.1.
Trials are deterministic: the same code reproduces the values exactly; a band catches drift.
"""
import csv
import datetime
import math
import os
import subprocess
import sys

BEGIN = "  # encounter suite (issue 26): begin; written by scripts/update-suite-baselines.sh, do not edit by hand"
END = "  # encounter suite: end"


def read_trials(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return rows


def agents(rows, kind_column):
    """Agent names that have a `<name>.<kind_column>` column."""
    if not rows:
        return []
    return [c[: -len(kind_column) - 1] for c in rows[0] if c.endswith("." + kind_column)]


def quartiles(values):
    v = sorted(values)
    def q(p):  # R type 7, as summary.csv
        h = (len(v) - 1) * p
        lo = math.floor(h)
        return v[lo] + (h - lo) * (v[min(lo + 1, len(v) - 1)] - v[lo])
    return q(0.25), q(0.5), q(0.75)


def rate_band(share):
    lo, hi = max(0.0, share - 0.1), min(1.0, share + 0.1)
    return f"within: [{math.floor(lo * 100) / 100:g}, {math.ceil(hi * 100) / 100:g}]"


def median_band(values):
    q1, m, q3 = quartiles(values)
    half = max(3 * (q3 - q1), 0.1 * abs(m), 0.5)
    lo, hi = max(0.0, math.floor((m - half) * 10) / 10), math.ceil((m + half) * 10) / 10
    return m, f"within: [{lo:g}, {hi:g}]"


def numbers(rows, column):
    return [float(r[column]) for r in rows if r.get(column, "") not in ("", "nan")]


def measure(experiment, rows):
    """Checks (text lines) and table rows of one experiment."""
    robots = [a for a in agents(rows, "freezing_s")]
    people = [a for a in agents(rows, "collision") if a not in robots]
    variants = list(dict.fromkeys(r["variant"] for r in rows))
    checks, table = [], []
    for v in variants:
        vr = [r for r in rows if r["variant"] == v]
        n = len(vr)
        count = {o: sum(r["outcome"] == o for r in vr) for o in ("success", "deadlock", "timeout")}
        for o in ("success", "deadlock", "timeout"):
            checks.append(f"    - {{rate: {v}.outcome = {o}, {rate_band(count[o] / n)}}}   # {count[o]}/{n}")
        collided = sum(any(r.get(f"{a}.collision") == "1" for a in robots + people) for r in vr)
        freezing = "–"
        for robot in robots:
            hits = sum(r.get(f"{robot}.collision") == "1" for r in vr)
            checks.append(f"    - {{rate: {v}.{robot}.collision = 1, {rate_band(hits / n)}}}   # {hits}/{n}")
            f = numbers(vr, f"{robot}.freezing_s")
            if f:
                m, band = median_band(f)
                checks.append(f"    - {{median: {v}.{robot}.freezing_s, {band}}}   # {m:.2f}")
                freezing = f"{m:.2f} [{min(f):.2f}–{max(f):.2f}]"
        stood = {}
        for r in vr:
            if r.get("standing_at_end"):
                frozen = any(r.get(f"{a}.frozen_at_end") == "1" for a in robots)
                key = r["standing_at_end"] + (" (frozen)" if frozen else "")
                stood[key] = stood.get(key, 0) + 1
        table.append([experiment, v, n, count["success"], count["deadlock"], count["timeout"], collided, freezing,
                      ", ".join(f"{k} ×{c}" for k, c in stood.items()) or "–"])
    n = len(rows)
    for person in people:
        hits = sum(r.get(f"{person}.collision") == "1" for r in rows)
        checks.append(f"    - {{rate: \"*.{person}.collision = 1\", {rate_band(hits / n)}}}   # {hits}/{n}")
    return checks, table


def git_revision():
    try:
        return subprocess.run(["git", "describe", "--always", "--dirty"], capture_output=True, text=True,
                              check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def main(argv):
    if len(argv) != 5:
        print(__doc__)
        return 2
    results, baseline, mode, ids = argv[1], argv[2], argv[3], argv[4].split()
    block = [BEGIN,
             f"  # Measured {datetime.date.today().isoformat()} at git {git_revision()} (`hrisim reproduce --{mode}`);",
             "  # bands: scripts/suite_baselines.py. The values are this code's, not targets: issue 26 asks for",
             "  # 0 collisions and no deadlock or timeout the person causes."]
    table = []
    for experiment in ids:
        rows = read_trials(os.path.join(results, experiment, "trials.csv"))
        checks, t = measure(experiment, rows)
        block += [f"  {experiment}:"] + checks
        table += t
    block.append(END)
    with open(baseline) as f:
        text = f.read().rstrip("\n").split("\n")
    if BEGIN in text:
        start, stop = text.index(BEGIN), text.index(END)
        text = text[:start] + block + text[stop + 1:]
    else:
        text += block
    with open(baseline + ".tmp", "w") as f:
        f.write("\n".join(text) + "\n")
    os.replace(baseline + ".tmp", baseline)
    print(f"{baseline} ({mode}):")
    print("| experiment | variant | trials | success | deadlock | timeout | collision trials | "
          "robot freezing_s median [min–max] | standing_at_end |")
    print("|---|---|---|---|---|---|---|---|---|")
    for row in table:
        print("| " + " | ".join(str(c) for c in row) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
