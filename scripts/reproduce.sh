#!/usr/bin/env bash
# The README's main command: install, build, and reproduce the thesis' experiments E1-E5 at the
# quick trial counts (a few minutes on 2 cores): results/<experiment>/, results/plots/ and
# results/REPORT.md. Extra arguments go to `hrisim reproduce` (e.g. --full, --jobs 8).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
./build/hrisim reproduce --quick --out results "$@"
echo "report: results/REPORT.md"
