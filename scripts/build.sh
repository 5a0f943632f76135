#!/usr/bin/env bash
# Installs missing packages, then configures and builds hrisim (Release) into build/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
# CI builds with warnings as errors; a local build keeps going past a warning.
werror=OFF
[ -n "${CI:-}" ] && werror=ON
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DHRISIM_WERROR=$werror >/dev/null
cmake --build build -j"$(nproc)"
# The test suite's one download, done here and not in the test run: the results browser test's
# npm packages (scripts/fetch-browser-deps.sh). In CI a failure stops the set-up; elsewhere the
# test is then skipped and says why.
if ! bash scripts/fetch-browser-deps.sh build; then
  [ -n "${CI:-}" ] && exit 1
  echo "build: the results_browser test will be skipped until scripts/fetch-browser-deps.sh succeeds" >&2
fi
