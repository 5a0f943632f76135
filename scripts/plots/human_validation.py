#!/usr/bin/python3
"""Plots for `hrisim score-humans` (docs/human-validation.md): per scene, the ADE distribution
of every model and baseline (box plots), and each model's minimum-distance CDF over the
recorded people's one. Reads OUT/people.csv, writes OUT/plots/<scene>_ade.png and
OUT/plots/<scene>_min_distance_cdf.png.

Usage: /usr/bin/python3 human_validation.py OUT
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def load(path):
    rows = {}
    with open(path, encoding="utf-8") as f:
        for r in csv.DictReader(f):
            rows.setdefault(r["scene"], {}).setdefault(r["model"], []).append(r)
    return rows


def finite(values):
    out = []
    for v in values:
        x = float(v)
        if math.isfinite(x):
            out.append(x)
    return out


def by_group_table(scenes):
    """ADE of people walking alone and of members of a recorded group, apart: a subject's group
    mates replay beside it, and no model has group forces towards people it does not walk with
    as a crowd member, so the two differ (docs/human-validation.md#results)."""
    lines = ["| scene | model | alone: people, ADE mean / median (m) | in a group: people, ADE mean / median (m) |",
             "|---|---|---|---|"]
    for scene, models in scenes.items():
        for m, rows in models.items():
            if m == "recorded":
                continue
            cells = []
            for grouped in (False, True):
                ade = finite(r["ade_m"] for r in rows if (int(r["group"]) >= 0) == grouped)
                cells.append(f"{len(ade)}, {np.mean(ade):.2f} / {np.median(ade):.2f}" if ade else "0, –")
            lines.append(f"| {scene} | {m} | {cells[0]} | {cells[1]} |")
    return "\n".join(lines) + "\n"


def main(out):
    scenes = load(os.path.join(out, "people.csv"))
    plots = os.path.join(out, "plots")
    os.makedirs(plots, exist_ok=True)
    with open(os.path.join(out, "scores_by_group.md"), "w", encoding="utf-8") as f:
        f.write(by_group_table(scenes))
    for scene, models in scenes.items():
        names = [m for m in models if m != "recorded"]
        fig, ax = plt.subplots(figsize=(1.4 * len(names) + 2, 4))
        ax.boxplot([finite(r["ade_m"] for r in models[m]) for m in names], showfliers=False)
        ax.set_xticks(range(1, len(names) + 1), names, rotation=30, ha="right")
        ax.set_ylabel("ADE (m)")
        ax.set_title(f"{scene}: ADE per person ({len(models[names[0]])} people)")
        fig.tight_layout()
        fig.savefig(os.path.join(plots, f"{scene}_ade.png"), dpi=120)
        plt.close(fig)

        fig, ax = plt.subplots(figsize=(6, 4))
        for m in ["recorded"] + names:
            d = np.sort(finite(r["min_any_m"] for r in models.get(m, [])))
            if len(d) == 0:
                continue
            y = np.arange(1, len(d) + 1) / len(d)
            ax.step(d, y, where="post", label=m, linewidth=2.5 if m == "recorded" else 1.2,
                    color="black" if m == "recorded" else None)
        ax.axvline(0.5, color="grey", linestyle=":", label="2 radii (0.5 m)")
        ax.set_xlim(0, 3)
        ax.set_xlabel("closest approach to anyone, centre to centre (m)")
        ax.set_ylabel("share of people")
        ax.set_title(f"{scene}: minimum-distance CDF")
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(plots, f"{scene}_min_distance_cdf.png"), dpi=120)
        plt.close(fig)
    print(f"wrote {plots}/")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
