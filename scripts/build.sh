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
