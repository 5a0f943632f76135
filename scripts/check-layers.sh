#!/usr/bin/env bash
# Fails when a file of src/<layer>/ (or of a family folder inside it) includes a header of a layer it may not use
# (docs/architecture.md). Run by the build (target check_layers) and usable on its own.
set -euo pipefail
src="${1:-$(dirname "$0")/../src}"
declare -A allowed=(
  [common]=""
  [world]="common"
  [render]="common world"
  [recordings]="common"  # recorded pedestrians (docs/recordings.md); planning and every layer above may include it
  [planning]="common world recordings"
  [execution]="common world planning recordings"
  [crowd]="common world planning recordings"
  [tasks]="common world planning recordings"
  [agents]="common world planning execution crowd tasks recordings"
  [sim]="common world planning execution crowd tasks agents recordings"
  [results]="common world planning execution crowd tasks agents sim recordings"
  [batch]="common world planning execution crowd tasks agents sim results render recordings"
  [analysis]="common world planning execution crowd tasks agents sim results batch render recordings"
  [cli]="common world render planning execution crowd tasks agents sim results batch analysis recordings"
  [view]=""  # the results browser's HTML, JavaScript and CSS (no C++; embedded into analysis)
  [python]="common world render planning execution crowd tasks agents sim results batch recordings"  # the Python module (docs/python.md)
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
  done < <(find "$dir" \( -name '*.h' -o -name '*.cpp' \) -exec grep -Hn '^#include "' {} + 2>/dev/null || true)
done
exit $status
