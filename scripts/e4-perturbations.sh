#!/usr/bin/env bash
# E4 (thesis §4.2, Fig 4.8) under perturbations that keep the task the same: R's start shifted
# ±0.3 m in x and y, planner cells of 10 and 20 cm, the item locations moved 0.2 m along the
# counter (both together, and A alone towards / away from B), other seeds, no and twice the
# hysteresis, and a smaller busy human. Runs every perturbation's six cells (S/A × W5/W30/W80) and prints,
# per cell, the successful trials and how many of them show each sequence class of Fig 4.8.
#
#   bash scripts/e4-perturbations.sh [TRIALS=20] [JOBS=2] [OUT=results/e4-perturbations] [ONLY=name,...]
#   (ONLY: run and print just these perturbations, in the order of the list below;
#    CELLS=A-W80,A-W30,A-W5 in the environment: run only these cells, into OUT as given.
#    hysteresis_0 and hysteresis_x2 change the opportunistic selector, which the S-* cells
#    replace by fixed_order: they run in the A-* cells only, the third field of their entry)
#
# Target (issue 12): in every cell and perturbation >= 85 % of the trials successful and >= 90 %
# of the successful ones the dominant sequence (B-G-A-G for S-* and A-80, B-A-G for A-30,
# A-B-G for A-5). Cells below either mark are flagged with '!'. Results are reused when a
# perturbation's trials.csv exists with the requested number of trials (delete OUT to rerun).
set -euo pipefail
cd "$(dirname "$0")/.."
TRIALS=${1:-20}
JOBS=${2:-2}
OUT=${3:-results/e4-perturbations}
ONLY=${4:-}
BIN=build/hrisim
SCENARIO=scenarios/e4-opportunism.yaml
[[ -x $BIN ]] || bash scripts/build.sh


# name|--set arguments (';'-separated)[|only these cells]
PERTURBATIONS=(
  "kitchen|"
  "start_x-0.3|agents.R.start=[1.7, 1.0, 90]"
  "start_x+0.3|agents.R.start=[2.3, 1.0, 90]"
  "start_y-0.3|agents.R.start=[2.0, 0.7, 90]"
  "start_y+0.3|agents.R.start=[2.0, 1.3, 90]"
  "cell_0.10|agents.R.controller.navigation.cell_size_m=0.10"
  "cell_0.20|agents.R.controller.navigation.cell_size_m=0.20"
  "items_+0.2|ITEMS 0.2 0.2"
  "seed_2|seed=2"
  "seed_3|seed=3"
  "seed_4|seed=4"
  "items_-0.2|ITEMS -0.2 -0.2"
  "A_to_B_+0.2|ITEMS 0.2 0"
  "A_from_B_-0.2|ITEMS -0.2 0"
  "hysteresis_0|agents.R.controller.action_selector.hysteresis=0;agents.R.controller.action_selector.hysteresis_fraction=0|A-W80,A-W30,A-W5"
  "hysteresis_x2|agents.R.controller.action_selector.hysteresis=3;agents.R.controller.action_selector.hysteresis_fraction=0.06|A-W80,A-W30,A-W5"
  "human_r_0.25|agents.H.radius_m=0.25"
)

declare -A DOMINANT=([S-W80]=B-G-A-G [S-W30]=B-G-A-G [S-W5]=B-G-A-G [A-W80]=B-G-A-G [A-W30]=B-A-G [A-W5]=A-B-G)

mkdir -p "$OUT"
for entry in "${PERTURBATIONS[@]}"; do
  name=${entry%%|*}
  spec=${entry#*|}
  cells=${CELLS:-}
  if [[ $spec == *"|"* ]]; then
    [[ -z $cells ]] && cells=${spec#*|}
    spec=${spec%%|*}
  fi
  if [[ -n $ONLY && ",$ONLY," != *",$name,"* ]]; then continue; fi
  args=()
  if [[ $spec == ITEMS* ]]; then
    read -r _ a b <<<"$spec"
    a_x=$(python3 -c "print(round(3.5 + $a, 3))"); b_x=$(python3 -c "print(round(5.0 + $b, 3))")
    args+=(--set "agents.R.controller.goals.0.from={site: B, offset_m: [$b, 0]}"
           --set "agents.R.controller.goals.1.from={site: A, offset_m: [$a, 0]}"
           --set "items.knife_B={name: knife_B, kind: knife, position: [$b_x, 4.55, 0.9], yaw_deg: 90}"
           --set "items.knife_A={name: knife_A, kind: knife, position: [$a_x, 4.55, 0.9], yaw_deg: 90}"
           --set "agents.H.start=[$a_x, 3.95, 90]")
  elif [[ -n $spec ]]; then
    IFS=';' read -ra sets <<<"$spec"
    for s in "${sets[@]}"; do args+=(--set "$s"); done
  fi
  if [[ -n $cells ]]; then  # only these cells: the scenario's variants, filtered
    variants=$(python3 -c 'import json, sys, yaml
v = yaml.safe_load(open(sys.argv[1]))["variants"]
print(json.dumps({k: v[k] for k in sys.argv[2].split(",")}))' "$SCENARIO" "$cells")
    args+=(--set "variants=$variants")
  fi
  dir=$OUT/$name
  ncells=6
  [[ -n $cells ]] && ncells=$(awk -F, '{print NF}' <<<"$cells")
  if [[ -f $dir/trials.csv ]] && [[ $(($(wc -l <"$dir/trials.csv") - 1)) -eq $((TRIALS * ncells)) ]]; then
    echo "reusing $dir" >&2
  else
    echo "running $name: ${args[*]:-(kitchen as built)}" >&2
    "$BIN" run "$SCENARIO" --trials "$TRIALS" --jobs "$JOBS" --out "$dir" -q "${args[@]}" || true
  fi
done

PERT_ORDER=$(printf '%s,' "${PERTURBATIONS[@]%%|*}") python3 - "$OUT" "$ONLY" <<'PY'
import csv, os, sys
out, only = sys.argv[1], sys.argv[2]
cells = ["S-W80", "S-W30", "S-W5", "A-W80", "A-W30", "A-W5"]
dominant = {"S-W80": "B-G-A-G", "S-W30": "B-G-A-G", "S-W5": "B-G-A-G", "A-W80": "B-G-A-G", "A-W30": "B-A-G", "A-W5": "A-B-G"}
classes = ["B-G-A-G", "B-A-G", "A-B-G"]
names = [n for n in sorted(os.listdir(out)) if os.path.isfile(os.path.join(out, n, "trials.csv"))]
listed = [n for n in os.environ.get("PERT_ORDER", "").split(",") if n]
order = [n for n in listed if n in names] + [n for n in names if n not in listed]
print("Per cell: successful/trials, then B-G-A-G / B-A-G / A-B-G / other among the successful;")
print("'!' marks a cell below 85 % success or 90 % dominant sequence.\n")
print("| perturbation | " + " | ".join(cells) + " | cells ok |")
print("|---|" + "---|" * len(cells) + "---|")
for n in order:
    if n not in names or (only and n not in only.split(",")):
        continue
    rows = list(csv.DictReader(open(os.path.join(out, n, "trials.csv"))))
    line, good = [], 0
    for c in cells:
        r = [x for x in rows if x["variant"] == c]
        if not r:
            line.append("—")
            continue
        ok = [x for x in r if x["outcome"] == "success"]
        counts = [sum(1 for x in ok if x["R.task_class"] == k) for k in classes]
        other = len(ok) - sum(counts)
        dom = counts[classes.index(dominant[c])]
        fine = len(r) > 0 and len(ok) >= 0.85 * len(r) and dom >= 0.9 * max(1, len(ok))
        good += fine
        line.append(f"{len(ok)}/{len(r)}: {'/'.join(map(str, counts))}/{other}{'' if fine else ' !'}")
    ran = sum(1 for x in line if x != "—")
    print(f"| {n} | " + " | ".join(line) + f" | {good}/{ran} |")
PY
