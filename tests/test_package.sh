#!/usr/bin/env bash
# The Debian package: built with CPack, its metadata and dependencies, and the hrisim it holds
# run from a directory unpacked with dpkg -x (the whole reproduction from the package runs in
# .ci/run, scripts/package-check.sh).
# Usage: test_package.sh BUILD_DIR
set -euo pipefail
build=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cpack --config "$build/CPackConfig.cmake" -B "$work/out" >/dev/null
deb=$(ls "$work"/out/hrisim_*_amd64.deb)
dpkg-deb -f "$deb" Package | grep -qx hrisim
depends=$(dpkg-deb -f "$deb" Depends)
for p in libmujoco2.2.2 libyaml-cpp0.7 libfmt9 libosmesa6 python3-matplotlib; do
  grep -q "$p" <<<"$depends" || { echo "test_package: Depends lacks $p: $depends" >&2; exit 1; }
done
if grep -q -- "-dev" <<<"$depends"; then
  echo "test_package: Depends names a -dev package: $depends" >&2
  exit 1
fi
dpkg-deb -x "$deb" "$work/root"
cd "$work"
"$work/root/usr/bin/hrisim" --version
"$work/root/usr/bin/hrisim" list cost_models | grep -q context
"$work/root/usr/bin/hrisim" run "$work/root/usr/share/hrisim/scenarios/go-to-goal/crossing.yaml" --trials 1 --out "$work/run" -q
grep -q success "$work/run/trials.csv"
# The recorded scenes ship with the package (docs/recordings.md) and import from there.
"$work/root/usr/bin/hrisim" import-recording "$work/root/usr/share/hrisim/models/recordings/zara01" --out "$work/zara01" \
  --window 0 20 | grep -q "scenario.yaml: ok"
# The Python module ships with it (docs/python.md) and runs a trial from the unpacked tree.
if [ -e "$build/python/hrisim/__init__.py" ]; then
  PYTHONPATH="$work/root/usr/lib/python3/dist-packages" /usr/bin/python3 -c "
import hrisim
env = hrisim.Env('$work/root/usr/share/hrisim/scenarios/go-to-goal/crossing.yaml')
obs, info = env.reset(seed=1)
assert obs['pose'].shape == (3,), obs
print('test_package: python module', hrisim.__file__)"
  grep -q "python3-numpy" <<<"$depends" || { echo "test_package: Depends lacks python3-numpy: $depends" >&2; exit 1; }
fi
echo "test_package: $(basename "$deb") ($(du -k "$deb" | cut -f1) kB) ok; Depends: $depends"
