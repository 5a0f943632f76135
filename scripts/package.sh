#!/usr/bin/env bash
# Builds the Debian package hrisim_<version>_amd64.deb from build/ (scripts/build.sh first) into
# OUT_DIR (default build/package) and prints its path.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-build/package}
mkdir -p "$out"
out=$(cd "$out" && pwd)
cpack --config build/CPackConfig.cmake -B "$out" >/dev/null
deb=$(ls "$out"/hrisim_*_amd64.deb)
echo "$deb"
