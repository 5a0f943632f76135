#!/usr/bin/env bash
# Fails when a file of src/<layer>/ includes a header of a layer it may not use
# (docs/architecture.md). Run by the build (target check_layers) and usable on its own.
set -euo pipefail
src="${1:-$(dirname "$0")/../src}"
declare -A allowed=(
  [common]=""
  [world]="common"
  [render]="common world"
  [recordings]="common"  # recorded pedestrians (docs/recordings.md); nav and every layer above it may include it
  [nav]="common world recordings"
  [tasks]="common world nav recordings"
  [agents]="common world nav tasks recordings"
  [sim]="common world nav tasks agents recordings"
  [results]="common world nav tasks agents sim recordings"
  [batch]="common world nav tasks agents sim results render recordings"
  [analysis]="common world nav tasks agents sim results batch render recordings"
  [cli]="common world render nav tasks agents sim results batch analysis recordings"
  [view]=""  # the results browser's HTML, JavaScript and CSS (no C++; embedded into analysis)
)
status=0
for dir in "$src"/*/; do
  layer=$(basename "$dir")
  if [[ -z "${allowed[$layer]+x}" ]]; then
    echo "check-layers: src/$layer is not a known layer (add it to scripts/check-layers.sh and docs/architecture.md)" >&2
    status=1
    continue
  fi
  while IFS=: read -r file line text; do
    inc=${text#*\"}
    target=${inc%%/*}
    [[ "$target" == "$layer" ]] && continue
    [[ -z "${allowed[$target]+x}" ]] && continue  # not one of ours (a system header in quotes)
    if [[ " ${allowed[$layer]} " != *" $target "* ]]; then
      echo "check-layers: $file:$line: $layer may not include $inc (allowed: ${allowed[$layer]:-nothing})" >&2
      status=1
    fi
  done < <(grep -Hn '^#include "' "$dir"*.h "$dir"*.cpp 2>/dev/null || true)
done
exit $status
