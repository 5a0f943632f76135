#!/usr/bin/env bash
# The results browser in a real browser (docs/results-browser.md): a small E1 sweep with
# --timeseries writes index.html; Debian's chromium, driven headless by puppeteer-core (pinned
# in tests/browser/package.json, fetched into BUILD/browser-test/ by the set-up), opens it from
# file:// without --allow-file-access-from-files and checks the trial list, the filters and a
# replay, and a crowd's replay (results_browser.test.js). Skipped (exit 77) when chromium, node or the fetched
# puppeteer-core is missing and CI is not set (with CI set, a failure); scripts/install-deps.sh
# installs chromium and node, scripts/fetch-browser-deps.sh (run by scripts/build.sh) the npm packages.
# Usage: test_results_browser.sh HRISIM BUILD_DIR [SCREENSHOT_DIR]
set -euo pipefail
hrisim="$1"
build="$2"
shots="${3:-}"
here="$(cd "$(dirname "$0")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
chromium="${CHROMIUM:-/usr/bin/chromium}"
if [[ ! -x "$chromium" ]] || ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  echo "chromium, node or npm not installed (scripts/install-deps.sh installs them)" >&2
  [[ -n "${CI:-}" ]] && exit 1
  exit 77
fi

# puppeteer-core at the pinned version, fetched by the set-up (scripts/fetch-browser-deps.sh,
# which scripts/build.sh runs), never by the test: a test run needs no network.
deps="$build/browser-test"
if ! cmp -s "$here/package-lock.json" "$deps/package-lock.json" || [[ ! -d "$deps/node_modules/puppeteer-core" ]]; then
  echo "puppeteer-core (pinned in tests/browser/package-lock.json) is not installed in $deps, or not at the" \
    "pinned version: the set-up fetches it, run 'bash scripts/fetch-browser-deps.sh $build' (or" \
    "'cmake --build $build --target browser_test_deps') where npm reaches its registry" >&2
  [[ -n "${CI:-}" ]] && exit 1
  exit 77
fi

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
# Two trials of each E1 variant (Static, ContextCost) and of one that times out after 4 s (its
# message names who did not finish), every one with a time series.
"$hrisim" run "$repo/scenarios/e1-crossing.yaml" --trials 2 -j2 -q --timeseries --add-variant stuck=timing.timeout_s=4 \
  --out "$work/e1" >"$work/run.log"
grep -q "index.html" "$work/run.log" || { cat "$work/run.log" >&2; echo "run --timeseries did not write index.html" >&2; exit 1; }
test -f "$work/e1/index.html" && test -f "$work/e1/view/index.js"
# `hrisim view` rewrites the same page; a directory without results is bad input (exit 2).
rm "$work/e1/index.html"
"$hrisim" view "$work/e1" | grep -q "6 trial(s) in 1 results dir(s), 6 with a replay"
test -f "$work/e1/index.html"
status=0
"$hrisim" view "$work/e1/timeseries" 2>"$work/err.txt" || status=$?
[[ $status -eq 2 ]] && grep -q "no results here" "$work/err.txt" || { cat "$work/err.txt" >&2; echo "view of a directory without results: exit $status" >&2; exit 1; }
# COMPARE.md of the sweep for the Compare tab, where Debian's Python has numpy and matplotlib.
if /usr/bin/python3 -c "import numpy, matplotlib" 2>/dev/null; then
  /usr/bin/python3 "$repo/scripts/plots/compare_planners.py" "$work/e1" >/dev/null
else
  echo "no numpy or matplotlib for /usr/bin/python3: the Compare tab is not tested" >&2
fi
# A crowd: one trial of crowd-crossing (24 people), its first 25 s.
"$hrisim" run "$repo/scenarios/crowd-crossing.yaml" --trials 1 -j2 -q --timeseries --set timing.timeout_s=25 \
  --out "$work/crowd" >"$work/crowd.log"
NODE_PATH="$deps/node_modules" CHROMIUM="$chromium" node "$here/results_browser.test.js" "$work/e1/index.html" \
  "$work/crowd/index.html" "$shots"
