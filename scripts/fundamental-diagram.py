#!/usr/bin/env python3
"""The crowd models' fundamental diagram and lane formation (docs/human-validation.md,
"Fundamental diagram and lanes"), measured from hrisim trials (MuJoCo, the trial loop, the
crowd as in any scenario).

Periodic protocol (the default, --protocol periodic): the band x in [15, 45] m of
models/worlds/fd_corridor.xml's corridor (4 m wide; its walls run along x in [0, 60] m, so the
band has the long walls only) is closed on itself with the scenario key `periodic:`
(docs/crowds.md#periodic-corridor): a person leaving it at x = 45 re-enters at x = 15 with its
lateral position and velocity, and every crowd model sees its neighbours across the seam. The
band is filled with people on a jittered lattice (whole columns, so the spacing is the same
across the seam) at density rho, all walking east (goals far beyond the band at their own y).
The density is the band's exact N / A; after a warm-up (10 s) the speed is measured every 0.1 s
until 30 s over the whole band: the mean longitudinal speed (each person's displacement along the
corridor between rows, by its nearest image across the seam) and the mean walking speed (path
over time); Zhang et al. (2011)'s method B with the band as the measurement area. Weidmann
(1993): v(rho) = 1.34 (1 - exp(-1.913 (1/rho - 1/5.4))) m/s at that density.

Open protocol (--protocol open, the earlier rounds'): the corridor is filled over x in [2, 34] m
and open at both ends; the measurement area is x in [22, 26] m between t = 4 s and 12 s.

Two-way flow: the same filling with each person walking east or west (half each, shuffled),
and Rex & Loewen (2007)'s lane order parameter: phi_j = ((n_same - n_opp) / (n_same + n_opp))^2
over the people whose lateral distance to j is below one body diameter (0.5 m) and whose
longitudinal distance is at most 2 m, Phi the mean of phi_j over the people with at least one such
neighbour; 1 for pure lanes. In the periodic band it is measured over the whole band for a longer
window (to 60 s), also with the longitudinal window the whole band (Rex & Loewen's own count
along the periodic box). Phi at t = 0 (the shuffled start) is the mixed reference.

Usage: scripts/fundamental-diagram.py [--hrisim BIN] [--out DIR] [--densities 0.5,1,...]
       [--models power_law,...] [--protocol periodic|open] [--jobs J] [--self-test]
Writes DIR/fundamental_diagram.csv, DIR/lanes.csv, DIR/fundamental_diagram.svg and prints
Markdown tables. --self-test: one power-law free flow at 0.25 /m^2 (speed_sd 0), writing
DIR/self_test.txt with the measured density and speed (tests/test_power_law.cpp).
"""
import argparse
import csv
import math
import os
import pathlib
import random
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
WORLD = ROOT / "models" / "worlds" / "fd_corridor.xml"

WIDTH_M = 4.0
RADIUS_M = 0.25
SEED = 2014


class Open:
    """The open corridor: a column filled over FILL_X_M, measured in AREA_X_M during WINDOW_S."""
    name = "open"
    FILL_X_M = (2.0, 34.0)
    AREA_X_M = (22.0, 26.0)
    WINDOW_S = (4.0, 12.0)
    LANE_WINDOW_S = WINDOW_S
    GOAL_X_M = (66.0, -6.0)  # east, west: beyond the open ends
    periodic = None


class Periodic:
    """The periodic band: filled over the whole band, measured over the whole band after a warm-up."""
    name = "periodic"
    FILL_X_M = (15.0, 45.0)
    AREA_X_M = FILL_X_M
    WINDOW_S = (10.0, 20.0)
    LANE_WINDOW_S = (10.0, 60.0)
    # Far beyond the band, so the pull towards a person's own y is at most 1/955 rad per metre
    # of lateral offset (the models walk to a goal; the band has no "direction" of its own). The
    # goal is a cycle's (`goals: [G], cycle: true`), never reached: a person without a final
    # destination gets no reference path, which for a goal 1 km away would be searched on a
    # 1 km grid per person at load.
    GOAL_X_M = (1000.0, -1000.0)
    periodic = (15.0, 45.0)


PROTOCOLS = {"open": Open, "periodic": Periodic}
P = Periodic  # the protocol in use (main sets it)

# Each model as a behaviour (the social force in both of its repulsion variants, docs/crowds.md).
MODELS = {
    "social_force": "type: social_force",
    "social_force_centre": "type: social_force, from_body_surface: false",
    "orca": "type: orca",
    "power_law": "type: power_law",
}


def weidmann(rho):
    return 1.34 * (1.0 - math.exp(-1.913 * (1.0 / rho - 1.0 / 5.4))) if rho > 0 else 1.34


def lattice(rho, rng):
    """Start points filling FILL_X_M x the width at density rho: rows across the width, columns
    spaced to give rho, each point jittered by up to 2 cm (no two bodies overlap by more). In the
    periodic band, a whole number of columns fills it, so the spacing across the seam is the same
    (the density is then rows x columns / area, within a column of rho)."""
    rows = max(1, min(int(WIDTH_M / (2 * RADIUS_M)), round(WIDTH_M * math.sqrt(rho))))
    dy = WIDTH_M / rows
    dx = 1.0 / (rho * dy)
    length = P.FILL_X_M[1] - P.FILL_X_M[0]
    if P.periodic:
        dx = length / max(1, round(length / dx))
    # The jitter never takes two bodies closer than touching nor a body into a wall. At 4 /m^2 the
    # square lattice (8 rows 0.5 m apart, the outer rows 0.25 m from the walls) has no room at
    # all: its outer starts are refused at load (0.2499... m from a wall); that density needs a
    # hexagonal filling (9 rows 0.433 m apart), not written yet.
    jitter = max(0.0, min(0.02, 0.5 * (min(dx, dy) - 2 * RADIUS_M) - 1e-6))
    pts = []
    x = P.FILL_X_M[0] + 0.5 * dx
    while x < P.FILL_X_M[1] - 1e-9:
        for k in range(rows):
            y = -0.5 * WIDTH_M + dy * (k + 0.5)
            pts.append((x + rng.uniform(-jitter, jitter), y + rng.uniform(-jitter, jitter)))
        x += dx
    return pts


def scenario(model, rho, two_way, rng, extra="", seed=SEED):
    pts = lattice(rho, rng)
    east = [True] * len(pts)
    if two_way:
        east = [k % 2 == 0 for k in range(len(pts))]
        rng.shuffle(east)
    timeout = (P.LANE_WINDOW_S if two_way else P.WINDOW_S)[1] + 0.05
    lines = [
        f"name: fd-{model}-{str(rho).replace('.', 'p')}{'-two-way' if two_way else ''}",
        f"world: {WORLD}",
        f"seed: {seed}",
        "trials: 1",
        f"timing: {{timeout_s: {timeout}, record_period_s: 0.1}}",
    ]
    if P.periodic:
        lines.append(f"periodic: {{axis: x, from_m: {P.periodic[0]}, to_m: {P.periodic[1]}}}")
    lines.append("agents:")
    for k, ((x, y), e) in enumerate(zip(pts, east)):
        gx = P.GOAL_X_M[0] if e else P.GOAL_X_M[1]
        goal = f"goals: [[{gx}, {y:.3f}]], cycle: true" if P.periodic else f"goal: [{gx}, {y:.3f}]"
        lines.append(
            f"  - {{name: p{k:04d}, kind: human, start: [{x:.3f}, {y:.3f}, {0 if e else 180}], "
            f"behaviour: {{{MODELS[model]}, {goal}{extra}}}}}"
        )
    return "\n".join(lines) + "\n", east


def run(hrisim, yaml_text, out_dir, jobs):
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / "scenario.yaml"
    path.write_text(yaml_text)
    subprocess.run(
        [hrisim, "run", str(path), "--timeseries", "--jobs", str(jobs), "-q", "--overwrite", "--out", str(out_dir / "run")],
        check=True,
    )
    series = list((out_dir / "run" / "timeseries").glob("*.csv"))
    if len(series) != 1:
        raise SystemExit(f"expected one time series in {out_dir}/run/timeseries, found {len(series)}")
    with open(series[0], newline="") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    names = [h[: -len(".x_m")] for h in header if h.endswith(".x_m")]
    col = {h: i for i, h in enumerate(header)}
    samples = []  # (t, [(x, y, speed) per person])
    for r in rows[1:]:
        t = float(r[0])
        people = []
        for n in names:
            people.append((float(r[col[n + ".x_m"]]), float(r[col[n + ".y_m"]]), float(r[col[n + ".speed_mps"]])))
        samples.append((t, people))
    return samples


def in_area(x):
    return P.AREA_X_M[0] <= x <= P.AREA_X_M[1]


def dx_image(dx):
    """A longitudinal difference at its nearest image across the periodic band's seam."""
    if P.periodic:
        length = P.periodic[1] - P.periodic[0]
        dx -= length * round(dx / length)
    return dx


def measure_speed(samples, longitudinal=False):
    """Density N/A and space-mean speed over the area and window (Zhang et al. 2011, method B):
    the walking speed (path over time since the last row), or with longitudinal=True the speed
    along the corridor (the displacement in x since the last row, by its nearest image)."""
    area_m2 = (P.AREA_X_M[1] - P.AREA_X_M[0]) * WIDTH_M
    dens, speeds = [], []
    previous = None
    for t, people in samples:
        along = None
        if longitudinal and previous is not None:
            t0, people0 = previous
            along = [dx_image(x - x0) / (t - t0) for (x, _, _), (x0, _, _) in zip(people, people0)]
        previous = (t, people)
        if not (P.WINDOW_S[0] <= t <= P.WINDOW_S[1] + 1e-9):
            continue
        if longitudinal:
            if along is None:
                continue
            inside = [a for (x, _, _), a in zip(people, along) if in_area(x)]
        else:
            inside = [s for x, _, s in people if in_area(x)]
        dens.append(len(inside) / area_m2)
        if inside:
            speeds.append(sum(inside) / len(inside))
    return sum(dens) / len(dens), (sum(speeds) / len(speeds) if speeds else float("nan"))


def lane_order(people, east, lateral_m=2 * RADIUS_M, longitudinal_m=2.0):
    phis = []
    for j, (xj, yj, _) in enumerate(people):
        if not in_area(xj):
            continue
        same = opp = 0
        for k, (xk, yk, _) in enumerate(people):
            if k == j or abs(yk - yj) >= lateral_m or abs(dx_image(xk - xj)) > longitudinal_m:
                continue
            if east[k] == east[j]:
                same += 1
            else:
                opp += 1
        if same + opp:
            phis.append(((same - opp) / (same + opp)) ** 2)
    return sum(phis) / len(phis) if phis else float("nan")


def mixed(people, east, min_share=0.3):
    """Both directions present in the area, the smaller at least min_share of the people there:
    the two halves of an open column also separate along the corridor (east-walkers ahead,
    west-walkers behind), which would make Phi = 1 without any lane."""
    dirs = [e for (x, _, _), e in zip(people, east) if in_area(x)]
    return bool(dirs) and min(sum(dirs), len(dirs) - sum(dirs)) >= min_share * len(dirs)


def measure_lanes(samples, east, longitudinal_m=2.0):
    """Phi at the start, its mean over the window's mixed samples, the last mixed sample's Phi and
    the time of that sample (every sample of the periodic band is mixed: nobody leaves it)."""
    start = lane_order(samples[0][1], east, longitudinal_m=longitudinal_m)
    window = [(t, lane_order(p, east, longitudinal_m=longitudinal_m)) for t, p in samples
              if P.LANE_WINDOW_S[0] <= t <= P.LANE_WINDOW_S[1] + 1e-9 and mixed(p, east)]
    window = [(t, w) for t, w in window if not math.isnan(w)]
    if not window:
        return start, float("nan"), float("nan"), float("nan")
    return start, sum(w for _, w in window) / len(window), window[-1][1], window[-1][0]


def svg_plot(path, results, densities):
    """Speed against density per model, with Weidmann's curve: a plain SVG (no plotting library)."""
    w, h, m = 560, 380, 50
    xmax, ymax = 4.5, 1.6
    X = lambda r: m + (w - 2 * m) * r / xmax  # noqa: E731
    Y = lambda v: h - m - (h - 2 * m) * v / ymax  # noqa: E731
    colours = {"social_force": "#4c72b0", "social_force_centre": "#8172b3", "orca": "#55a868", "power_law": "#c44e52"}
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" font-family="sans-serif" font-size="11">',
           f'<rect width="{w}" height="{h}" fill="white"/>',
           f'<line x1="{m}" y1="{h - m}" x2="{w - m}" y2="{h - m}" stroke="black"/>',
           f'<line x1="{m}" y1="{m}" x2="{m}" y2="{h - m}" stroke="black"/>']
    for r in range(0, 5):
        out.append(f'<text x="{X(r)}" y="{h - m + 15}" text-anchor="middle">{r}</text>')
    for v10 in range(0, 17, 4):
        out.append(f'<text x="{m - 6}" y="{Y(v10 / 10) + 4}" text-anchor="end">{v10 / 10:.1f}</text>')
    out.append(f'<text x="{w / 2}" y="{h - 12}" text-anchor="middle">density (persons/m²)</text>')
    out.append(f'<text x="14" y="{h / 2}" transform="rotate(-90 14 {h / 2})" text-anchor="middle">speed (m/s)</text>')
    curve = " ".join(f"{X(r / 100):.1f},{Y(weidmann(r / 100)):.1f}" for r in range(20, 451, 5))
    out.append(f'<polyline points="{curve}" fill="none" stroke="black" stroke-dasharray="4 3"/>')
    legend = [("Weidmann 1993", "black")] + [(k, c) for k, c in colours.items() if k in results]
    for i, (name, c) in enumerate(legend):
        out.append(f'<rect x="{w - m - 150}" y="{m + 14 * i - 8}" width="10" height="10" fill="{c}"/>')
        out.append(f'<text x="{w - m - 135}" y="{m + 14 * i + 1}">{name}</text>')
    for model, pts in results.items():
        c = colours.get(model, "grey")
        ok = [(r, v) for r, v in pts if not math.isnan(v)]
        out.append('<polyline points="' + " ".join(f"{X(r):.1f},{Y(v):.1f}" for r, v in ok) + f'" fill="none" stroke="{c}"/>')
        for r, v in ok:
            out.append(f'<circle cx="{X(r):.1f}" cy="{Y(v):.1f}" r="3" fill="{c}"/>')
    out.append("</svg>")
    pathlib.Path(path).write_text("\n".join(out) + "\n")


def merge(dirs, out):
    """One csv and one plot from the runs of several folders (e.g. models run side by side)."""
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    for d in dirs:
        with open(pathlib.Path(d) / "fundamental_diagram.csv", newline="") as f:
            rd = csv.reader(f)
            header = next(rd)
            rows += list(rd)
    with open(out / "fundamental_diagram.csv", "w", newline="") as f:
        wr = csv.writer(f)
        wr.writerow(header)
        wr.writerows(rows)
    col = {h: i for i, h in enumerate(header)}
    cells = {}
    for r in rows:
        cells.setdefault(r[col["model"]], {}).setdefault(float(r[col["nominal_density_pm2"]]), []).append(
            (float(r[col["density_pm2"]]), float(r[col["speed_mps"]])))
    results = {m: [(sum(d for d, _ in v) / len(v), sum(s for _, s in v) / len(v)) for _, v in sorted(c.items())]
               for m, c in cells.items()}
    svg_plot(out / "fundamental_diagram.svg", results, None)
    return 0


def main():
    global P
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--hrisim", default=str(ROOT / "build" / "hrisim"))
    ap.add_argument("--out", default=str(ROOT / "results" / "fundamental-diagram"))
    ap.add_argument("--protocol", choices=sorted(PROTOCOLS), default="periodic",
                    help="periodic: the closed band (default); open: the open corridor of the earlier rounds")
    ap.add_argument("--densities", default="0.5,1,1.5,2,3,4")
    ap.add_argument("--lane-densities", default="1")
    ap.add_argument("--models", default=",".join(MODELS))
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--seeds", default=str(SEED),
                    help="comma-separated; each seed draws its own lattice jitter, shuffle and preferred speeds")
    ap.add_argument("--self-test", action="store_true")
    ap.add_argument("--merge", default="",
                    help="comma-separated output folders of earlier runs: their fundamental_diagram.csv files "
                         "joined into --out's csv and plot, nothing run")
    a = ap.parse_args()
    P = PROTOCOLS[a.protocol]
    if a.merge:
        return merge(a.merge.split(","), pathlib.Path(a.out))
    # The speed of the table: along the corridor in the periodic band (its whole band, by the
    # nearest image across the seam); the walking speed in the open corridor (the earlier rounds').
    along = P.periodic is not None
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    if a.self_test:
        text, _ = scenario("power_law", 0.25, False, random.Random(SEED), extra=", speed_sd_mps: 0")
        rho, v = measure_speed(run(a.hrisim, text, out / "self_test", a.jobs), longitudinal=along)
        (out / "self_test.txt").write_text(f"{rho:.4f} {v:.4f}\n")
        print(f"free flow: density {rho:.3f} /m^2, speed {v:.3f} m/s")
        return 0
    models = a.models.split(",")
    densities = [float(d) for d in a.densities.split(",") if d]
    seeds = [int(x) for x in a.seeds.split(",") if x]
    results = {m: [] for m in models}
    with open(out / "fundamental_diagram.csv", "w", newline="") as f:
        wr = csv.writer(f)
        wr.writerow(["protocol", "model", "nominal_density_pm2", "seed", "density_pm2", "speed_mps",
                     "walking_speed_mps", "weidmann_mps", "difference_mps"])
        for model in models:
            for rho in densities:
                per_seed = []
                for seed in seeds:
                    text, _ = scenario(model, rho, False, random.Random(seed), seed=seed)
                    tag = f"{model}_{rho}" + (f"_s{seed}" if seed != SEED else "")
                    samples = run(a.hrisim, text, out / tag, a.jobs)
                    d, walking = measure_speed(samples)
                    v = measure_speed(samples, longitudinal=True)[1] if along else walking
                    per_seed.append((d, v))
                    wr.writerow([P.name, model, rho, seed, f"{d:.3f}", f"{v:.3f}", f"{walking:.3f}",
                                 f"{weidmann(d):.3f}", f"{v - weidmann(d):+.3f}"])
                    f.flush()
                    print(f"{model} rho {rho} seed {seed}: measured {d:.2f} /m^2, {v:.3f} m/s (walking {walking:.3f}; "
                          f"Weidmann {weidmann(d):.3f})", flush=True)
                # The cell: the means over the seeds (each seed's own Weidmann difference kept in the csv).
                results[model].append((sum(d for d, _ in per_seed) / len(per_seed),
                                       sum(v for _, v in per_seed) / len(per_seed),
                                       max(v for _, v in per_seed) - min(v for _, v in per_seed)))
    svg_plot(out / "fundamental_diagram.svg", {m: [(d, v) for d, v, _ in r] for m, r in results.items()}, densities)
    lane_rows = []
    # Rex & Loewen count along the whole periodic box; the 2 m window is the open corridor's.
    windows = [2.0] + ([0.5 * (P.periodic[1] - P.periodic[0])] if P.periodic else [])
    with open(out / "lanes.csv", "w", newline="") as f:
        wr = csv.writer(f)
        wr.writerow(["protocol", "model", "nominal_density_pm2", "longitudinal_m", "phi_start", "phi_window_mean",
                     "phi_last", "last_mixed_s"])
        for model in models:
            for rho in [float(d) for d in a.lane_densities.split(",") if d]:
                text, east = scenario(model, rho, True, random.Random(SEED))
                samples = run(a.hrisim, text, out / f"{model}_{rho}_two_way", a.jobs)
                for window in windows:
                    s, mean, end, t_end = measure_lanes(samples, east, longitudinal_m=window)
                    wr.writerow([P.name, model, rho, window, f"{s:.3f}", f"{mean:.3f}", f"{end:.3f}", f"{t_end:.1f}"])
                    f.flush()
                    lane_rows.append((model, rho, window, s, mean, end, t_end))
                    print(f"{model} two-way rho {rho} (|dx| <= {window} m): Phi start {s:.3f}, window mean {mean:.3f}, "
                          f"last {end:.3f} at {t_end:.1f} s", flush=True)
    print(f"\n{P.name} protocol, {len(seeds)} seed(s) per cell: means, and the range of the speeds over the seeds")
    print("| model | nominal ρ (/m²) | measured ρ (/m²) | speed (m/s) | speed range | Weidmann (m/s) | difference |")
    print("|---|---|---|---|---|---|---|")
    for model in models:
        for rho, (d, v, spread) in zip(densities, results[model]):
            print(f"| {model} | {rho} | {d:.2f} | {v:.3f} | {spread:.3f} | {weidmann(d):.3f} | {v - weidmann(d):+.3f} |")
    print("\n| model | ρ (/m²) | longitudinal window (m) | Φ at start | Φ mean (window) | Φ last | at (s) |")
    print("|---|---|---|---|---|---|---|")
    for model, rho, window, s, mean, end, t_end in lane_rows:
        print(f"| {model} | {rho} | {window:g} | {s:.3f} | {mean:.3f} | {end:.3f} | {t_end:.1f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
