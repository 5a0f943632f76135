#!/usr/bin/env bash
# Opt-in: the libFuzzer target over the scenario / sweep / override / baseline / trials.csv
# parsers (tests/fuzz/), built with Debian's clang, ASan and UBSan into build-fuzz/, run for
# FUZZ_SECONDS (default 600) from a corpus of the project's own inputs. Findings are written to
# build-fuzz/findings/ (crash-*, oom-*, timeout-*); the exit status is libFuzzer's.
# Usage: bash scripts/fuzz.sh [extra libFuzzer flags]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh  # clang and its libFuzzer runtime among them
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DHRISIM_FUZZ=ON -DHRISIM_SANITIZE=ON "${launcher[@]}" >/dev/null
cmake --build build-fuzz -j"$(nproc)" --target fuzz_parsers
corpus=build-fuzz/corpus
mkdir -p "$corpus" build-fuzz/findings
# Seeds: the first byte picks the parser (tests/fuzz/parse_one.h: 0 sweep file, 1 --set, 2 baseline, 3 trials.csv,
# 4 a planner's reply line, 5 a plugin's reply, 6 a recording's obsmat.txt).
for f in scenarios/*.yaml scenarios/*/*.yaml tests/data/*.yaml; do
  { printf '\000'; sed "s|world: .*/\([a-z_]*\.xml\)|world: \$W/\1|" "$f"; } > "$corpus/scenario-$(basename "$f")"
done
printf '\001timing={timeout_s: 2}' > "$corpus/set-1"
for f in baselines/*.yaml; do { printf '\002'; cat "$f"; } > "$corpus/baseline-$(basename "$f")"; done
printf '\003trial_id,outcome,message\nd/0/0,success,"a ""b"", c"\n' > "$corpus/trials-1"
printf '\004{"type":"command","v_mps":0.2,"omega_radps":-0.1}' > "$corpus/reply-1"
printf '\004{"type":"path","path":[[0,2.4],[1.0,2.0],[3.5,2.4]]}' > "$corpus/reply-2"
printf '\005\001\000\000\000\000\000\000\000\000\000\000\000\000\000\360\077' > "$corpus/plugin-1"
{ printf '\006'; head -c 4000 models/recordings/eth/obsmat.txt; } > "$corpus/recording-eth"
export ASAN_OPTIONS="detect_leaks=1:allocator_may_return_null=1"
export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizer-suppressions.txt"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
./build-fuzz/fuzz_parsers "$corpus" -max_total_time="${FUZZ_SECONDS:-600}" -rss_limit_mb=2048 -timeout=30 \
  -max_len=65536 -artifact_prefix=build-fuzz/findings/ -print_final_stats=1 "$@"
