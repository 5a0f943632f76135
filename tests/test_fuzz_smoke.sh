#!/usr/bin/env bash
# CI's check that the libFuzzer target still builds and runs (issue 30: an opt-in script that
# nothing runs broke unnoticed), within about a minute: tests/fuzz/fuzz_parsers.cpp compiled with
# Debian's clang (libFuzzer, ASan) and linked against this build's libraries as the hrisim binary
# links them (BUILD_DIR/CMakeFiles/hrisim.dir/link.txt), then FUZZ_SMOKE_SECONDS (5) of fuzzing
# from the project's own inputs. The libraries are this build's (GCC, not instrumented):
# scripts/fuzz.sh is the real run, everything built with clang, ASan and UBSan, for minutes;
# FUZZ_SMOKE_FULL=1 runs that build here instead. A finding fails the test and is kept in
# BUILD_DIR/fuzz-smoke/findings/. Skipped (exit 77) when clang++ is not installed
# (scripts/install-deps.sh installs it).
# Usage: test_fuzz_smoke.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
src=$1
build=$2
out=$build/fuzz-smoke
command -v clang++ >/dev/null || { echo "test_fuzz_smoke: no clang++; skipped" >&2; exit 77; }
mkdir -p "$out"
if [ "${FUZZ_SMOKE_FULL:-0}" = 1 ]; then
  launcher=()
  command -v ccache >/dev/null && launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  cmake -S "$src" -B "$out/build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang \
    -DCMAKE_CXX_COMPILER=clang++ -DHRISIM_FUZZ=ON -DHRISIM_SANITIZE=ON "${launcher[@]}" >"$out/build.log" 2>&1 ||
    { cat "$out/build.log" >&2; exit 1; }
  cmake --build "$out/build" -j"$(nproc)" --target fuzz_parsers >>"$out/build.log" 2>&1 ||
    { tail -50 "$out/build.log" >&2; exit 1; }
  fuzzer=$out/build/fuzz_parsers
else
  # The libraries and system libraries of the hrisim binary's link line, in its order.
  read -ra libs < <(sed 's/.* -o hrisim //' "$build/CMakeFiles/hrisim.dir/link.txt")
  # fmt from its headers: Debian's libfmt is built by GCC, whose mangling of an instantiation
  # the headers declare differs from clang's (CMakeLists.txt).
  (cd "$build" && clang++ -std=gnu++20 -O1 -g -fsanitize=fuzzer,address -DFMT_HEADER_ONLY \
    -DHRISIM_SOURCE_DIR="\"$src\"" -I"$src/src" -I"$src/tests" -isystem /usr/include/eigen3 \
    "$src/tests/fuzz/fuzz_parsers.cpp" -o "$out/fuzz_parsers" "${libs[@]}") >"$out/build.log" 2>&1 ||
    { tail -50 "$out/build.log" >&2; exit 1; }
  fuzzer=$out/fuzz_parsers
fi
corpus=$out/corpus
mkdir -p "$out/findings"
bash "$src/scripts/fuzz-seeds.sh" "$src" "$corpus"
export ASAN_OPTIONS="detect_leaks=1:allocator_may_return_null=1"
export LSAN_OPTIONS="suppressions=$src/tests/sanitizer-suppressions.txt"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
"$fuzzer" "$corpus" -max_total_time="${FUZZ_SMOKE_SECONDS:-5}" -rss_limit_mb=2048 -timeout=30 \
  -max_len=65536 -artifact_prefix="$out/findings/" -print_final_stats=1 2>"$out/run.log" ||
  { tail -40 "$out/run.log" >&2; exit 1; }
grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$out/run.log" >&2
echo "test_fuzz_smoke: $fuzzer built and ran $(grep -oE 'stat::number_of_executed_units: *[0-9]+' "$out/run.log" | grep -oE '[0-9]+$') inputs without a finding"
