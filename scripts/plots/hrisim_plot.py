#!/usr/bin/python3
"""Shared plotting helpers: a non-interactive backend, thesis-style boxplots, PNG + SVG output."""
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from hrisim_stats import clean  # noqa: E402

plt.rcParams.update({"figure.dpi": 100, "savefig.dpi": 110, "font.size": 9, "axes.titlesize": 9})

# One colour per agent, the same in renders (src/render/palette.h) and the results browser
# (src/view/viewer.js): agents in scenario order, the k-th robot ROBOT_COLORS[k % 4], the k-th
# human HUMAN_COLORS[k % 10] (docs/renders.md#colours). Keep the three lists equal.
ROBOT_COLORS = ["#d62728", "#ff7f0e", "#8c564b", "#e377c2"]
HUMAN_COLORS = ["#1f77b4", "#2ca02c", "#17becf", "#9467bd", "#bcbd22", "#7f7f7f", "#aec7e8", "#98df8a",
                "#9edae5", "#c5b0d5"]
ROBOT_COLOR = ROBOT_COLORS[0]  # the first robot's
HUMAN_COLOR = HUMAN_COLORS[0]  # the first human's


def agent_colors(kinds):
    """Colours of agents given their kinds ("robot" or "human") in scenario order."""
    robots = humans = 0
    colors = []
    for kind in kinds:
        if kind == "robot":
            colors.append(ROBOT_COLORS[robots % len(ROBOT_COLORS)])
            robots += 1
        else:
            colors.append(HUMAN_COLORS[humans % len(HUMAN_COLORS)])
            humans += 1
    return colors
VARIANT_COLORS = ["#4c72b0", "#dd8452", "#55a868", "#c44e52", "#8172b3", "#937860", "#da8bc3", "#8c8c8c"]


class Skip(Exception):
    """A plot that cannot be drawn from these results (a missing column, no time series)."""


def save(fig, plots_dir, name):
    """Writes plots_dir/name.png and .svg; returns the PNG's file name."""
    os.makedirs(plots_dir, exist_ok=True)
    fig.tight_layout()
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(plots_dir, f"{name}.{ext}"))
    plt.close(fig)
    return f"{name}.png"


def boxplot(ax, groups, labels, title, ylabel, whiskers="minmax"):
    """Thesis-style boxplot: box = quartiles, line = median; whiskers = min/max ("minmax", Fig
    3.12, 3.13) or 1.5 IQR with outliers drawn (Fig 3.23 "except for outliers")."""
    data = [clean(g) for g in groups]
    keep = [i for i, d in enumerate(data) if d.size > 0]
    if not keep:
        ax.text(0.5, 0.5, "no values", ha="center", va="center", transform=ax.transAxes)
    else:
        ax.boxplot(
            [data[i] for i in keep],
            positions=[i + 1 for i in keep],
            whis=(0, 100) if whiskers == "minmax" else 1.5,
            widths=0.5,
            medianprops={"color": "black"},
            flierprops={"marker": "+", "markersize": 4},
        )
    ax.set_xticks(range(1, len(labels) + 1))
    ax.set_xticklabels([f"{s}\nn={d.size}" for s, d in zip(labels, data)],
                       rotation=0 if max(len(s) for s in labels) < 8 else 30)
    ax.set_xlim(0.4, len(labels) + 0.6)
    ax.set_title(title)
    ax.set_ylabel(ylabel)
    ax.grid(axis="y", alpha=0.3)


def bars(ax, counts, labels, title, ylabel, totals=None):
    xs = np.arange(1, len(labels) + 1)
    ax.bar(xs, counts, width=0.5, color="0.6", edgecolor="black")
    for x, c, i in zip(xs, counts, range(len(labels))):
        text = f"{c}" if totals is None else f"{c}/{totals[i]}"
        ax.annotate(text, (x, c), xytext=(0, 2), textcoords="offset points", ha="center", fontsize=7)
    ax.set_xticks(xs)
    ax.set_xticklabels(labels)
    ax.set_xlim(0.4, len(labels) + 0.6)
    ax.set_title(title)
    ax.set_ylabel(ylabel)
    ax.grid(axis="y", alpha=0.3)


def figure(ncols, nrows=1, width=3.2, height=3.0):
    fig, axes = plt.subplots(nrows, ncols, figsize=(width * ncols, height * nrows), squeeze=False)
    return fig, axes


def run_figures(figures, argv, doc):
    """The command line of a plot script: `script.py RESULTS_DIR` draws every figure of
    `figures` ({experiment: [function(results_dir) -> file name]}), skipping those whose data
    is missing."""
    if len(argv) != 2:
        print(doc)
        return 2
    for experiment, fs in figures.items():
        for f in fs:
            try:
                print(f"{experiment}: wrote plots/{f(argv[1])}")
            except Skip as e:
                print(f"{experiment}: skipped {f.__name__}: {e}")
    return 0
