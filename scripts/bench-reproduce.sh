#!/usr/bin/env bash
# The reproduction's wall time as a benchmark (docs/performance.md#the-benchmark): runs
# `hrisim reproduce MODE` (default --quick) on 2 workers into a fresh folder and prints, per
# experiment, trials, wall time, trials per second and the real-time factor (simulated seconds
# per wall second, all workers together), then the total. On a quiet machine only: the figures
# are wall-clock. Usage: scripts/bench-reproduce.sh [--quick|--full|--ci] [more reproduce options]
set -euo pipefail
cd "$(dirname "$0")/.."
mode="${1:---quick}"
[ $# -gt 0 ] && shift
out="$(mktemp -d /tmp/hrisim-bench-reproduce.XXXXXX)"
start=$(date +%s.%N)
./build/hrisim reproduce "$mode" -j2 -q --no-plots --out "$out" "$@" >/dev/null
end=$(date +%s.%N)
python3 - "$out/reproduction.json" "$start" "$end" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
print(f"reproduce --{r['mode']} on {r['host']}, {r['jobs']} workers, git {r['git_revision'][:12]}")
print(f"{'experiment':18} {'trials':>6} {'wall [s]':>9} {'trials/s':>9} {'real-time factor':>17}")
for e in r["experiments"]:
    print(f"{e['id']:18} {e['trials']:>6} {e['wall_s']:>9.1f} {e.get('trials_per_s', 0):>9.2f} {e.get('realtime_factor', 0):>17.1f}")
print(f"total wall time {float(sys.argv[3]) - float(sys.argv[2]):.1f} s (the command, including loading)")
PY
rm -rf "$out"
