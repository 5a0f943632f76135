#!/usr/bin/env bash
# Benchmarks (Google Benchmark): physics step rates, trial overhead against pure stepping.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
./build/hrisim_bench "$@"
