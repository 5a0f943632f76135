#!/usr/bin/env bash
# Re-measures the encounter suite (the encounter-suite-* experiments of scenarios/experiments.yaml,
# issue 26) at the CI and the quick trial counts and rewrites its block in baselines/ci.yaml and
# baselines/quick.yaml from the measured values (scripts/suite_baselines.py: the checks and how
# wide each band is), prints the measured table per encounter and planner, and shows the diff.
# Run it after a change meant to move the suite's results (e.g. the walking person), and commit
# the baselines saying what moved and why (CONTRIBUTING.md "Update a baseline").
# Usage: bash scripts/update-suite-baselines.sh [BUILD_DIR [MODE...]]   (default: build/, ci quick)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
shift || true
modes=("$@")
[ ${#modes[@]} -gt 0 ] || modes=(ci quick)
cmake --build "$build" -j2 --target hrisim >/dev/null
ids=$(awk '/^  - id: encounter-suite-/ {print $3}' scenarios/experiments.yaml | paste -sd, -)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for mode in "${modes[@]}"; do
  "$build/hrisim" reproduce --"$mode" --only "$ids" --out "$out/$mode" --no-plots -q -j2
  /usr/bin/python3 scripts/suite_baselines.py "$out/$mode" "baselines/$mode.yaml" "$mode" "${ids//,/ }"
  # The suite's checks alone against the run they were measured on: every one passes.
  { echo "scenarios:"; sed -n '/encounter suite (issue 26): begin/,/encounter suite: end/p' "baselines/$mode.yaml"; } \
    >"$out/$mode-suite.yaml"
  "$build/hrisim" check "$out/$mode" --baseline "$out/$mode-suite.yaml" | tail -n 2
done
git --no-pager diff --stat -- baselines/
