#!/usr/bin/python3
"""Reading hrisim results: trials.csv (one row per trial) and timeseries/<trial>.csv.

Only the file formats of the README ("trials.csv", "Batch runs") are assumed. Metric columns are
looked up by name and may be missing (a scenario's metrics depend on its agents and
controllers): callers ask, and skip a plot with a note when a column is not there.
"""
import csv
import json
import math
import os

import numpy as np

FIXED_COLUMNS = ("trial_id", "scenario", "variant")  # then the sweep parameters, then seed


class Trials:
    """The rows of one trials.csv, with per-column access as text or as floats (NaN = empty)."""

    def __init__(self, path):
        self.path = path
        with open(path, newline="") as f:
            reader = csv.reader(f)
            self.header = next(reader)
            self.rows = [r for r in reader if r]
        self.index = {name: i for i, name in enumerate(self.header)}
        seed = self.index.get("seed", 3)
        self.parameters = self.header[3:seed]  # sweep paths, between variant and seed

    def has(self, column):
        return column in self.index

    def text(self, column, rows=None):
        i = self.index[column]
        return [r[i] for r in (self.rows if rows is None else rows)]

    def values(self, column, rows=None):
        out = []
        for t in self.text(column, rows):
            try:
                out.append(float(t) if t != "" else math.nan)
            except ValueError:
                out.append(math.nan)
        return np.array(out, dtype=float)

    def cell_of(self, row):
        """A configuration: the variant and the sweep point's values."""
        return tuple([row[2]] + [row[self.index[p]] for p in self.parameters])

    def cells(self):
        """Configurations in file order, each with its rows."""
        order, groups = [], {}
        for r in self.rows:
            key = self.cell_of(r)
            if key not in groups:
                order.append(key)
                groups[key] = []
            groups[key].append(r)
        return [(key, groups[key]) for key in order]

    def cell_label(self, key):
        if not self.parameters:
            return key[0]
        point = ", ".join(f"{p.split('.')[-1]}={v}" for p, v in zip(self.parameters, key[1:]))
        return f"{key[0]} ({point})" if key[0] != "default" else point

    def variants(self):
        seen = []
        for r in self.rows:
            if r[2] not in seen:
                seen.append(r[2])
        return seen

    def rows_of(self, variant):
        return [r for r in self.rows if r[2] == variant]

    def agents(self):
        """Agent names in column order (every agent has `<name>.outcome`)."""
        return [c[: -len(".outcome")] for c in self.header if c.endswith(".outcome") and c != "outcome"]

    def robots(self):
        """Agents with a planner (they report `<name>.plans`)."""
        return [a for a in self.agents() if self.has(a + ".plans")]

    def humans(self):
        robots = self.robots()
        return [a for a in self.agents() if a not in robots]

    def sum_over(self, agents, metric, rows=None):
        """Per row, the sum of `<agent>.<metric>` over agents; NaN where any is empty."""
        cols = [f"{a}.{metric}" for a in agents]
        if not cols or any(not self.has(c) for c in cols):
            return None
        total = np.zeros(len(self.rows if rows is None else rows))
        for c in cols:
            total = total + self.values(c, rows)
        return total


def load_trials(results_dir, experiment):
    path = os.path.join(results_dir, experiment, "trials.csv")
    return Trials(path) if os.path.exists(path) else None


def load_reproduction(results_dir):
    path = os.path.join(results_dir, "reproduction.json")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return json.load(f)


def timeseries_path(results_dir, experiment, trial_id):
    return os.path.join(results_dir, experiment, "timeseries", trial_id.replace("/", "_") + ".csv")


def load_timeseries(results_dir, experiment, trial_id):
    """{column: array} of a trial's time series, or None when it was not recorded."""
    path = timeseries_path(results_dir, experiment, trial_id)
    if not os.path.exists(path):
        return None
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        rows = [r for r in reader if r]
    if not rows:
        return None
    out = {}
    for i, name in enumerate(header):
        column = [r[i] for r in rows]
        try:
            out[name] = np.array([float(v) if v != "" else math.nan for v in column], dtype=float)
        except ValueError:  # a text column (an agent's state)
            out[name] = np.array(column, dtype=object)
    return out


def recorded_trials(results_dir, experiment, trials, rows):
    """The rows among `rows` that have a time series."""
    i = trials.index["trial_id"]
    return [r for r in rows if os.path.exists(timeseries_path(results_dir, experiment, r[i]))]


def alpha_deg(ts, robot, human, stop_speed_mps=0.02):
    """α(t): angle between the robot's motion direction and the human's heading (degrees), NaN
    while the human stands. As the trial metric (motion_metrics.cpp): the robot's direction is
    its step when it moves, else its yaw; the human's is its step."""
    t = ts["t_s"]
    dt = np.diff(t)
    dt[dt <= 0] = np.nan
    rx, ry = np.diff(ts[robot + ".x_m"]), np.diff(ts[robot + ".y_m"])
    hx, hy = np.diff(ts[human + ".x_m"]), np.diff(ts[human + ".y_m"])
    rspeed = np.hypot(rx, ry) / dt
    hspeed = np.hypot(hx, hy) / dt
    yaw = ts[robot + ".yaw_rad"][1:]
    with np.errstate(invalid="ignore", divide="ignore"):
        mx = np.where(rspeed > stop_speed_mps, rx / np.hypot(rx, ry), np.cos(yaw))
        my = np.where(rspeed > stop_speed_mps, ry / np.hypot(rx, ry), np.sin(yaw))
        ux, uy = hx / np.hypot(hx, hy), hy / np.hypot(hx, hy)
        a = np.degrees(np.arccos(np.clip(mx * ux + my * uy, -1.0, 1.0)))
    a[~(hspeed > stop_speed_mps)] = np.nan
    return t[1:], a


def distance_m(ts, a, b):
    return np.hypot(ts[a + ".x_m"] - ts[b + ".x_m"], ts[a + ".y_m"] - ts[b + ".y_m"])
