#!/usr/bin/python3
"""Trajectory plots from timeseries/<trial>.csv (recorded with --timeseries):

  Fig 3.17-style (E1): robot and interferer positions at regular intervals for one
      representative trial (the recorded trial whose time to goal is nearest the variant's
      median), and the average over the recorded trials (mean position at each time, ±1 sd);
  Fig 3.22-style (E1) and E5: α(t), the angle between the robot's motion and the human's
      heading, and the robot's speed(t), median and quartiles over the recorded trials;
  Fig 3.28/3.29-style (E5): per cost model, the paths of a representative trial, the
      robot–human distance, both speeds and the positions at the minimum distance.

Usage: /usr/bin/python3 plot_trajectories.py RESULTS_DIR   (plots go to RESULTS_DIR/plots/)
"""
import math
import os
import sys
import warnings

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import hrisim_plot as hp  # noqa: E402
from hrisim_plot import Skip, plt  # noqa: E402
from hrisim_results import alpha_deg, distance_m, load_timeseries, load_trials, recorded_trials  # noqa: E402
from plot_boxplots import crossing_label, main_robot  # noqa: E402

ROBOT_RADIUS_M = 0.26  # B21 (README "Models"); the humans' radius is not in the time series
HUMAN_RADIUS_M = 0.25


def recorded(results, experiment):
    t = load_trials(results, experiment)
    if t is None:
        raise Skip(f"no {experiment}/trials.csv")
    robot = main_robot(t)
    humans = t.humans()
    if not humans:
        raise Skip(f"{experiment}: no human agent")
    out = []
    for v in t.variants():
        rows = recorded_trials(results, experiment, t, t.rows_of(v))
        series = [(r, load_timeseries(results, experiment, r[0])) for r in rows]
        series = [(r, s) for r, s in series if s is not None and f"{robot}.x_m" in s]
        if series:
            out.append((v, t, series))
    if not out:
        raise Skip(f"{experiment}: no time series (run with --timeseries)")
    return out, robot, humans[0]


def representative(t, robot, series, all_rows):
    """The recorded trial whose robot time to goal is nearest the median of all the variant's trials."""
    col = f"{robot}.time_to_goal_s"
    if not t.has(col):
        return series[0]
    med = np.nanmedian(t.values(col, all_rows)) if np.isfinite(t.values(col, all_rows)).any() else math.nan
    best, best_d = series[0], math.inf
    for r, s in series:
        v = t.values(col, [r])[0]
        d = abs(v - med) if np.isfinite(v) and np.isfinite(med) else math.inf
        if d < best_d:
            best, best_d = (r, s), d
    return best


def interval_s(ts, markers=12):
    duration = ts["t_s"][-1] - ts["t_s"][0]
    return max(0.5, round(duration / markers * 2) / 2)


def draw_positions(ax, ts, robot, human, every_s):
    t = ts["t_s"]
    picks = [int(np.argmin(np.abs(t - x))) for x in np.arange(t[0], t[-1] + 1e-9, every_s)]
    cmap = plt.get_cmap("viridis")
    for agent, radius, color, marker in ((robot, ROBOT_RADIUS_M, hp.ROBOT_COLOR, "-"),
                                         (human, HUMAN_RADIUS_M, hp.HUMAN_COLOR, "--")):
        ax.plot(ts[agent + ".x_m"], ts[agent + ".y_m"], marker, color=color, lw=0.8, alpha=0.6, label=agent)
        for k, i in enumerate(picks):
            c = plt.Circle((ts[agent + ".x_m"][i], ts[agent + ".y_m"][i]), radius, fill=False,
                           ec=cmap(k / max(1, len(picks) - 1)), lw=0.8, ls=marker)
            ax.add_patch(c)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.legend(fontsize=7, loc="best")
    ax.grid(alpha=0.3)


def resample(ts, column, grid):
    """Column on a common time grid, holding the last value after the trial ended (agents rest at
    their goals)."""
    return np.interp(grid, ts["t_s"], ts[column])


def draw_average(ax, series, robot, human, every_s):
    end = max(s["t_s"][-1] for _, s in series)
    grid = np.arange(0.0, end + 1e-9, every_s)
    for agent, color, marker in ((robot, hp.ROBOT_COLOR, "o"), (human, hp.HUMAN_COLOR, "s")):
        xs = np.array([resample(s, agent + ".x_m", grid) for _, s in series])
        ys = np.array([resample(s, agent + ".y_m", grid) for _, s in series])
        ax.errorbar(xs.mean(0), ys.mean(0), xerr=xs.std(0), yerr=ys.std(0), fmt=marker + "-", ms=3, lw=0.8,
                    color=color, ecolor=color, elinewidth=0.6, alpha=0.8, label=f"{agent} (mean ± sd)")
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(f"average of {len(series)} recorded trials, every {every_s:g} s")
    ax.legend(fontsize=7, loc="best")
    ax.grid(alpha=0.3)


def fig_3_17(results):
    per_variant, robot, human = recorded(results, "e1-crossing")
    fig, axes = hp.figure(2, nrows=len(per_variant), width=4.2, height=3.6)
    for row, (v, t, series) in enumerate(per_variant):
        r, ts = representative(t, robot, series, t.rows_of(v))
        every = interval_s(ts)
        draw_positions(axes[row][0], ts, robot, human, every)
        axes[row][0].set_title(f"{crossing_label(v)}: trial {r[0]}, positions every {every:g} s (dark → light)")
        draw_average(axes[row][1], series, robot, human, every)
    fig.suptitle("E1 crossing: interferer top to bottom, robot left to right (cf. Fig 3.17 Static, Fig 3.22 ContextCost)")
    return hp.save(fig, os.path.join(results, "plots"), "fig3_17_e1_paths")


def profiles(series, robot, human, align_at_min_distance):
    """Per trial (time, α, robot speed), time shifted to the closest approach if asked."""
    out = []
    for _, s in series:
        ta, a = alpha_deg(s, robot, human)
        shift = 0.0
        if align_at_min_distance:
            shift = s["t_s"][int(np.argmin(distance_m(s, robot, human)))]
        out.append((s["t_s"] - shift, ta - shift, a, s[robot + ".speed_mps"]))
    return out


def on_grid(t, y, grid):
    """y at the sample nearest each grid time (series are sampled every record_period_s), NaN
    outside the trial; NaN samples (α while the human stands) stay gaps."""
    i = np.clip(np.searchsorted(t, grid), 0, len(t) - 1)
    prev = np.clip(i - 1, 0, len(t) - 1)
    i = np.where(np.abs(t[prev] - grid) < np.abs(t[i] - grid), prev, i)
    out = y[i].astype(float)
    out[(grid < t[0] - 1e-9) | (grid > t[-1] + 1e-9)] = np.nan
    return out


def band(ax, curves, color, label):
    """Median and quartiles of curves [(t, y)] on a common 0.1 s grid."""
    lo = min(c[0][0] for c in curves)
    hi = max(c[0][-1] for c in curves)
    grid = np.arange(lo, hi + 1e-9, 0.1)
    ys = np.array([on_grid(t, y, grid) for t, y in curves])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # all-NaN columns
        q1, med, q3 = np.nanpercentile(ys, [25, 50, 75], axis=0)
    ax.plot(grid, med, color=color, lw=1.2, label=f"{label} median (n={len(curves)})")
    ax.fill_between(grid, q1, q3, color=color, alpha=0.25, lw=0)


def alpha_speed_figure(results, experiment, name, title, align):
    per_variant, robot, human = recorded(results, experiment)
    fig, axes = hp.figure(2, width=4.6, height=3.2)
    for k, (v, t, series) in enumerate(per_variant):
        color = hp.VARIANT_COLORS[k % len(hp.VARIANT_COLORS)]
        p = profiles(series, robot, human, align)
        band(axes[0][0], [(ta, a) for _, ta, a, _ in p], color, crossing_label(v))
        band(axes[0][1], [(ts, sp) for ts, _, _, sp in p], color, crossing_label(v))
    xlabel = "time from the closest approach [s]" if align else "time [s]"
    axes[0][0].axhline(90, color="0.5", ls=":", lw=1)
    axes[0][0].set_ylim(0, 180)
    axes[0][0].set_yticks([0, 45, 90, 135, 180])
    axes[0][0].set_title(f"α(t): robot motion vs {human}'s heading (NaN while it stands)")
    axes[0][0].set_ylabel("α [deg]")
    axes[0][1].set_title(f"{robot} speed")
    axes[0][1].set_ylabel("speed [m/s]")
    for ax in axes[0]:
        ax.set_xlabel(xlabel)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle(title)
    return hp.save(fig, os.path.join(results, "plots"), name)


def fig_3_22(results):
    return alpha_speed_figure(results, "e1-crossing", "fig3_22_e1_alpha_speed",
                              "E1 crossing: α(t) and speed(t), quartile bands over the recorded trials (cf. Fig 3.22)",
                              align=False)


def e5_alpha_speed(results):
    return alpha_speed_figure(results, "e5-lab-crossing", "e5_alpha_speed",
                              "E5 lab crossing: α(t) and speed(t) around the closest approach", align=True)


def fig_3_28_29(results):
    per_variant, robot, human = recorded(results, "e5-lab-crossing")
    fig, axes = hp.figure(4, nrows=len(per_variant), width=3.4, height=3.0)
    for row, (v, t, series) in enumerate(per_variant):
        r, ts = representative(t, robot, series, t.rows_of(v))
        lab = crossing_label(v)
        ax = axes[row][0]
        draw_positions(ax, ts, robot, human, 0.5)
        ax.set_title(f"{lab} (a) paths, trial {r[0]}, every 0.5 s")
        d = distance_m(ts, robot, human)
        i = int(np.argmin(d))
        ax = axes[row][1]
        ax.plot(ts["t_s"], d, color="black", lw=1)
        ax.axhspan(1.2, 1.3, color="0.85", zorder=0)
        ax.set_title(f"{lab} (c) distance {human}–{robot}: min {d[i]:.2f} m")
        ax.set_xlabel("time [s]")
        ax.set_ylabel("m")
        ax.grid(alpha=0.3)
        ax = axes[row][2]
        ax.plot(ts["t_s"], ts[robot + ".speed_mps"], color=hp.ROBOT_COLOR, lw=1, label=f"(d) {robot}")
        ax.plot(ts["t_s"], ts[human + ".speed_mps"], color=hp.HUMAN_COLOR, lw=1, label=f"(e) {human}")
        ax.axvline(ts["t_s"][i], color="0.5", ls=":", lw=1)
        ax.set_title(f"{lab} (d, e) speeds")
        ax.set_xlabel("time [s]")
        ax.set_ylabel("m/s")
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
        ax = axes[row][3]
        for agent, radius, color in ((robot, ROBOT_RADIUS_M, hp.ROBOT_COLOR), (human, HUMAN_RADIUS_M, hp.HUMAN_COLOR)):
            ax.plot(ts[agent + ".x_m"], ts[agent + ".y_m"], color=color, lw=0.8, alpha=0.5)
            x, y, yaw = ts[agent + ".x_m"][i], ts[agent + ".y_m"][i], ts[agent + ".yaw_rad"][i]
            ax.add_patch(plt.Circle((x, y), radius, fill=False, ec=color))
            ax.arrow(x, y, 0.4 * math.cos(yaw), 0.4 * math.sin(yaw), color=color, head_width=0.08)
        cx = (ts[robot + ".x_m"][i] + ts[human + ".x_m"][i]) / 2
        cy = (ts[robot + ".y_m"][i] + ts[human + ".y_m"][i]) / 2
        ax.set_xlim(cx - 2.5, cx + 2.5)
        ax.set_ylim(cy - 2.5, cy + 2.5)
        ax.set_aspect("equal")
        ax.set_title(f"{lab} (f) at the minimum distance, t = {ts['t_s'][i]:.1f} s")
        ax.grid(alpha=0.3)
    fig.suptitle("E5 lab crossing, representative trials (cf. Fig 3.28 Static, 3.29 ContextCost)")
    return hp.save(fig, os.path.join(results, "plots"), "fig3_28_29_e5_samples")


FIGURES = {
    "e1-crossing": [fig_3_17, fig_3_22],
    "e5-lab-crossing": [fig_3_28_29, e5_alpha_speed],
}


def main(argv):
    return hp.run_figures(FIGURES, argv, __doc__)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
