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
mkdir -p build-fuzz/findings
bash scripts/fuzz-seeds.sh . "$corpus"
export ASAN_OPTIONS="detect_leaks=1:allocator_may_return_null=1"
export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizer-suppressions.txt"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
./build-fuzz/fuzz_parsers "$corpus" -max_total_time="${FUZZ_SECONDS:-600}" -rss_limit_mb=2048 -timeout=30 \
  -max_len=65536 -artifact_prefix=build-fuzz/findings/ -print_final_stats=1 "$@"
