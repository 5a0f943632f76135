#!/usr/bin/env bash
# Installs the build tree into a staging prefix, runs the installed hrisim from another
# directory, then builds examples/extension against the staged install (find_package(hrisim))
# and runs a sweep with the extension's own cost model and controller.
# Usage: test_install.sh SOURCE_DIR BUILD_DIR [WERROR]   (WERROR: ON builds the extension with -Werror)
set -euo pipefail
src=$1
build=$2
werror=${3:-OFF}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
stage=$work/prefix

cmake --install "$build" --prefix "$stage" >/dev/null
for f in bin/hrisim lib/cmake/hrisim/hrisimConfig.cmake lib/cmake/hrisim/hrisimTargets.cmake \
         lib/libhrisim_common.a lib/libhrisim_cli.a include/hrisim/cli/app.h include/hrisim/planning/cost_models/cost_model.h include/hrisim/planning/global_planners/global_planner.h \
         share/hrisim/models/worlds/crossing_room.xml share/hrisim/scenarios/experiments.yaml \
         share/hrisim/models/recordings/eth/obsmat.txt share/hrisim/models/recordings/README.md \
         share/hrisim/scripts/plots/report.py share/hrisim/baselines/ci.yaml \
         share/hrisim/examples/planners/straight_to_goal.py lib/hrisim/planners/libstraight_to_goal.so; do
  [ -e "$stage/$f" ] || { echo "test_install: $f missing from the install tree" >&2; exit 1; }
done
if grep -rq "$src" "$stage/lib/cmake/hrisim"; then
  echo "test_install: the installed CMake package names the source tree $src" >&2
  exit 1
fi

# The installed binary finds its data beside its prefix, from any directory, and names its
# revision.
cd "$work"
"$stage/bin/hrisim" --version | grep -Eq "^hrisim [0-9.]+ \(git ([0-9a-f]{40}(-dirty)?|unknown), MuJoCo"
"$stage/bin/hrisim" run "$stage/share/hrisim/scenarios/go-to-goal/crossing.yaml" --trials 1 --out "$work/run" -q
grep -q "success" "$work/run/trials.csv"

# The installed package runs its own examples: compare-your-planner.yaml names the installed
# Python planner and plugin (scripts/cmake/install.cmake), and a scenario that extends E1
# resolves E1's world against E1's file (docs/scenario-format.md#extends).
compare=$stage/share/hrisim/scenarios/compare-your-planner.yaml
"$stage/bin/hrisim" validate "$compare" >"$work/validate.log" || { cat "$work/validate.log" >&2; exit 1; }
"$stage/bin/hrisim" run "$compare" --trials 1 -j2 --out "$work/compare" -q
rows=$(tail -n +2 "$work/compare/trials.csv" | wc -l)
[ "$rows" -eq 4 ] || { echo "test_install: compare-your-planner: expected 4 trials (4 variants x 1), got $rows" >&2; exit 1; }
for v in static context python c_plugin; do
  grep -q ",$v,[0-9]*,success," "$work/compare/trials.csv" ||
    { echo "test_install: compare-your-planner: variant $v did not succeed:" >&2; cat "$work/compare/trials.csv" >&2; exit 1; }
done
"$stage/bin/hrisim" validate "$stage/share/hrisim/scenarios/examples/e1-my-variant.yaml" >/dev/null

# The Python module (docs/python.md), when built: importable from the staged prefix, it finds
# the data beside it and runs an episode. Not under the sanitizers (scripts/sanitize.sh): ASan
# refuses an instrumented module in Debian's uninstrumented python3.
if [ -e "$build/python/hrisim/__init__.py" ] && [ -z "${HRISIM_SANITIZED:-}" ]; then
  PYTHONPATH="$stage/lib/python3/dist-packages" /usr/bin/python3 -c "
import hrisim
env = hrisim.Env('$stage/share/hrisim/scenarios/go-to-goal/crossing.yaml', sets={'timing.timeout_s': 1})
obs, info = env.reset()
while True:
    obs, r, terminated, truncated, info = env.step([0.2, 0.0])
    if terminated or truncated:
        break
assert info['outcome'] == 'timeout', info
assert hrisim.__file__.startswith('$stage'), hrisim.__file__"
fi

# The extension: a separate CMake project against the staged install only.
cmake -S "$src/examples/extension" -B "$work/ext-build" -DCMAKE_PREFIX_PATH="$stage" -DHRISIM_WERROR="$werror" >/dev/null
cmake --build "$work/ext-build" -j2 >"$work/ext-build.log" 2>&1 || { cat "$work/ext-build.log" >&2; exit 1; }
ext=$work/ext-build/my-hrisim
"$ext" list cost_models | grep -q keep_right
"$ext" list robot_controllers | grep -q cautious
"$ext" run "$src/examples/extension/scenario.yaml" --trials 2 --out "$work/ext" -q
rows=$(tail -n +2 "$work/ext/trials.csv" | wc -l)
[ "$rows" -eq 6 ] || { echo "test_install: expected 6 trials (3 variants x 2), got $rows" >&2; exit 1; }
for v in context keep_right cautious; do
  grep -q ",$v," "$work/ext/trials.csv" || { echo "test_install: no trial of variant $v" >&2; exit 1; }
done
if grep -q ",error," "$work/ext/trials.csv"; then
  echo "test_install: a trial of the extension errored:" >&2
  cat "$work/ext/trials.csv" >&2
  exit 1
fi
echo "test_install: install tree, installed hrisim and the extension's sweep ok"
