#!/usr/bin/env bash
# The set-up step of the results browser's test (tests/browser/): fetches its npm packages
# (puppeteer-core, pinned in tests/browser/package-lock.json) into BUILD_DIR/browser-test/ with
# `npm ci`, so that running the tests never needs the network. scripts/build.sh runs it after
# the build; `cmake --build build --target browser_test_deps` runs it too. Does nothing when
# the packages there already match the lock file.
# Usage: fetch-browser-deps.sh [BUILD_DIR]   (default build/)
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$repo/build}"
here="$repo/tests/browser"
mkdir -p "$build/browser-test"
deps="$(cd "$build/browser-test" && pwd)"
if cmp -s "$here/package-lock.json" "$deps/package-lock.json" && [[ -d "$deps/node_modules/puppeteer-core" ]]; then
  exit 0
fi
if ! command -v npm >/dev/null; then
  echo "fetch-browser-deps: npm is not installed (scripts/install-deps.sh installs it)" >&2
  exit 1
fi
cp "$here/package.json" "$here/package-lock.json" "$deps/"
if ! (cd "$deps" && npm ci --no-audit --no-fund --loglevel=error); then
  rm -f "$deps/package-lock.json"  # so the test sees a set-up that did not finish
  echo "fetch-browser-deps: npm ci in $deps failed (see above); the results_browser test needs puppeteer-core" >&2
  exit 1
fi
version=$(node -p "require('$deps/node_modules/puppeteer-core/package.json').version" 2>/dev/null || echo "?")
echo "fetch-browser-deps: puppeteer-core $version in $deps" >&2
