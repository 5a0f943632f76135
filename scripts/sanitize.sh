#!/usr/bin/env bash
# Opt-in: the whole test suite built with AddressSanitizer + UndefinedBehaviorSanitizer
# (-DHRISIM_SANITIZE=ON) into build-asan/. MuJoCo, Mesa (OSMesa, llvmpipe) and LLVM are not
# instrumented; what they are allowed to do is listed, with reasons, in
# tests/sanitizer-suppressions.txt. Usage: bash scripts/sanitize.sh [ctest args]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHRISIM_SANITIZE=ON >/dev/null
cmake --build build-asan -j"$(nproc)"  # every target: the install test installs the Python module too
supp="$PWD/tests/sanitizer-suppressions.txt"
export ASAN_OPTIONS="detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1"
export LSAN_OPTIONS="suppressions=$supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export HRISIM_SANITIZED=1  # the fuzz test skips its address-space cap (ASan reserves terabytes), the
                           # hostile suite allows each command 900 s instead of 120 s
cd build-asan
# Not run here: `python` and `debian_package` load the instrumented Python module into Debian's
# uninstrumented python3, which ASan refuses ("ASan runtime does not come first") unless libasan
# is preloaded into the interpreter, and then reports the interpreter's own allocations;
# slurm_job_array needs a Slurm controller.
ctest --output-on-failure -j"$(nproc)" -E 'slurm_job_array|^python$|^debian_package$' "$@"
