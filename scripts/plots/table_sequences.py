#!/usr/bin/python3
"""The table of Fig 4.8 (E4): per cell (sequencer × how long H stays at A), how many successful
trials the robot performed its picks and places at B-G-A-G, B-A-G, A-B-G or elsewhere, read
from the `<robot>.task_class` column of trials.csv, next to the thesis' counts out of 50.

Usage: /usr/bin/python3 table_sequences.py RESULTS_DIR   (writes plots/fig4_8_sequences.{png,svg,csv})
"""
import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import hrisim_plot as hp  # noqa: E402
from hrisim_plot import Skip  # noqa: E402
from hrisim_results import load_trials  # noqa: E402
from plot_boxplots import cell_label, main_robot  # noqa: E402

CLASSES = ["B-G-A-G", "B-A-G", "A-B-G"]
# Fig 4.8: successful trials out of 50 per row (failed grasps in Gazebo were not counted).
THESIS = {
    "S-80": [47, 0, 0], "S-30": [46, 0, 0], "S-5": [43, 0, 0],
    "A-80": [45, 2, 0], "A-30": [0, 47, 0], "A-5": [0, 0, 46],
}


def sequence_counts(t):
    """[(label, {class: count}, successful, trials)] per cell, classes plus "other"."""
    robot = main_robot(t)
    col = f"{robot}.task_class"
    if not t.has(col):
        raise Skip(f"{os.path.relpath(t.path)} has no column {col}")
    i, o = t.index[col], t.index["outcome"]
    out = []
    for key, rows in t.cells():
        counts = {c: 0 for c in CLASSES + ["other"]}
        ok = [r for r in rows if r[o] == "success"]
        for r in ok:
            counts[r[i] if r[i] in CLASSES else "other"] += 1
        out.append((cell_label(t.cell_label(key)), counts, len(ok), len(rows)))
    return out


def markdown(t):
    rows = sequence_counts(t)
    lines = ["| cell | " + " | ".join(f"{c} ours (thesis)" for c in CLASSES) + " | other | successful / trials |",
             "|---|" + "---|" * (len(CLASSES) + 2)]
    for label, counts, ok, n in rows:
        thesis = THESIS.get(label)
        cells = [f"{counts[c]} ({thesis[k]})" if thesis else f"{counts[c]}" for k, c in enumerate(CLASSES)]
        lines.append(f"| {label} | " + " | ".join(cells) + f" | {counts['other']} | {ok} / {n} |")
    return "\n".join(lines)


def fig_4_8(results):
    t = load_trials(results, "e4-opportunism")
    if t is None:
        raise Skip("no e4-opportunism/trials.csv")
    rows = sequence_counts(t)
    plots = os.path.join(results, "plots")
    os.makedirs(plots, exist_ok=True)
    with open(os.path.join(plots, "fig4_8_sequences.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["cell"] + CLASSES + ["other", "successful", "trials"] + [f"thesis {c}" for c in CLASSES])
        for label, counts, ok, n in rows:
            w.writerow([label] + [counts[c] for c in CLASSES] + [counts["other"], ok, n] + THESIS.get(label, ["", "", ""]))
    fig, axes = hp.figure(1, width=6.4, height=0.5 + 0.32 * (len(rows) + 1))
    ax = axes[0][0]
    ax.set_axis_off()
    cell_text = []
    for label, counts, ok, n in rows:
        thesis = THESIS.get(label)
        cell_text.append([f"{counts[c]}" + (f" ({thesis[k]})" if thesis else "") for k, c in enumerate(CLASSES)]
                         + [str(counts["other"]), f"{ok}/{n}"])
    table = ax.table(cellText=cell_text, rowLabels=[r[0] for r in rows], colLabels=CLASSES + ["other", "successful"],
                     loc="center", cellLoc="center")
    table.scale(1, 1.3)
    ax.set_title("E4: where the robot picked and placed, ours (thesis, of 50) (cf. Fig 4.8)")
    return hp.save(fig, plots, "fig4_8_sequences")


def main(argv):
    if len(argv) != 2:
        print(__doc__)
        return 2
    try:
        print(f"e4-opportunism: wrote plots/{fig_4_8(argv[1])}")
        print(markdown(load_trials(argv[1], "e4-opportunism")))
    except Skip as e:
        print(f"e4-opportunism: skipped fig_4_8: {e}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
