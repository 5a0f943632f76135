#!/usr/bin/env bash
# scripts/check-layers.sh passes on the real tree and fails, naming the file and the include,
# when a lower layer includes a higher one (docs/architecture.md).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bash "$root/scripts/check-layers.sh" "$root/src"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cp -r "$root/src" "$tmp/src"
echo '#include "sim/trial.h"' >> "$tmp/src/planning/grid.h"
echo '#include "agents/agent.h"' >> "$tmp/src/planning/global_planners/astar.h"
if out=$(bash "$root/scripts/check-layers.sh" "$tmp/src" 2>&1); then
  echo "check-layers accepted planning including sim" >&2
  exit 1
fi
grep -q "src/planning/grid.h:.*planning may not include sim/trial.h" <<<"$out" || { echo "unexpected message: $out" >&2; exit 1; }
# a family folder belongs to its layer
grep -q "src/planning/global_planners/astar.h:.*planning may not include agents/agent.h" <<<"$out" || { echo "unexpected message: $out" >&2; exit 1; }
echo ok
