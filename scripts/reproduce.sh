#!/usr/bin/env bash
# The README's main command: install, build, and run the default job. Results go to results/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
out=results
mkdir -p "$out"
for f in scenarios/go-to-goal/*.yaml; do
  name=$(basename "$f" .yaml)
  ./build/hrisim run "$f" --out "$out/$name"
  ./build/hrisim render "$f" --out "$out/$name/top.png" --at 10
  ./build/hrisim render "$f" --out "$out/$name/perspective.png" --at 10 --camera perspective
done
echo "results under $out/"
