#!/usr/bin/env bash
# Rewrites tests/data/golden_trials.yaml with this build's trials.csv hashes
# (tests/test_golden.cpp, CONTRIBUTING.md "Golden hashes"), then shows what changed. Only for a
# change meant to change results. Usage: bash scripts/update-golden.sh [BUILD_DIR]   (default build/)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
cmake --build "$build" -j2 --target hrisim_tests >/dev/null
HRISIM_UPDATE_GOLDEN=1 "$build/hrisim_tests" --gtest_filter='Golden/*' --gtest_brief=1 >/dev/null
# Run again, comparing: the new hashes hold on a second run (nothing in them depends on the run).
"$build/hrisim_tests" --gtest_filter='Golden*' --gtest_brief=1
git --no-pager diff --stat -- tests/data/golden_trials.yaml
git --no-pager diff -U0 -- tests/data/golden_trials.yaml | grep '^[-+] ' || echo "update-golden: no hash changed"
