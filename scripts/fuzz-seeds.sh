#!/usr/bin/env bash
# The fuzz target's seed corpus from the project's own inputs, for scripts/fuzz.sh and
# tests/test_fuzz_smoke.sh alike. The first byte of each seed picks the parser
# (tests/fuzz/parse_one.h): 0 sweep file, 1 --set, 2 baseline, 3 trials.csv, 4 a planner's reply
# line, 5 a plugin's reply, 6 a recording's obsmat.txt.
# Usage: fuzz-seeds.sh SOURCE_DIR CORPUS_DIR
set -euo pipefail
src=$1
corpus=$2
mkdir -p "$corpus"
shopt -s nullglob
# World paths become $W/<file> (the fuzz target points $W at models/worlds/).
for f in "$src"/scenarios/*.yaml "$src"/scenarios/*/*.yaml "$src"/tests/data/*.yaml; do
  { printf '\000'; sed "s|world: .*/\([a-z_0-9]*\.xml\)|world: \$W/\1|" "$f"; } >"$corpus/scenario-$(basename "$f")"
done
printf '\001timing={timeout_s: 2}' >"$corpus/set-1"
for f in "$src"/baselines/*.yaml; do { printf '\002'; cat "$f"; } >"$corpus/baseline-$(basename "$f")"; done
printf '\003trial_id,outcome,message\nd/0/0,success,"a ""b"", c"\n' >"$corpus/trials-1"
printf '\004{"type":"command","v_mps":0.2,"omega_radps":-0.1}' >"$corpus/reply-1"
printf '\004{"type":"path","path":[[0,2.4],[1.0,2.0],[3.5,2.4]]}' >"$corpus/reply-2"
# A reply with an intent (docs/external-planners.md#intent).
printf '\004{"type":"command","v_mps":0.1,"omega_radps":0.0,"intent":{"path":[[0,2.4],[3.5,2.4]],"predictions":[[[1.5,4.0],[1.5,3.8]]],"text":"slowing"}}' \
  >"$corpus/reply-intent"
printf '\005\001\000\000\000\000\000\000\000\000\000\000\000\000\000\360\077' >"$corpus/plugin-1"
{ printf '\006'; head -c 4000 "$src"/models/recordings/eth/obsmat.txt; } >"$corpus/recording-eth"
