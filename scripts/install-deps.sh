#!/usr/bin/env bash
# Installs what hrisim needs from Debian 12 with apt-get, non-interactively. Idempotent: when
# everything is present it only checks (a few seconds) and installs nothing.
set -euo pipefail

packages=(
  g++ cmake make pkg-config git
  clang-format                        # scripts/check-format.sh (.clang-format)
  clang libclang-rt-14-dev            # the fuzz target (ctest fuzz_parsers_smoke, scripts/fuzz.sh): libFuzzer, ASan
  dpkg-dev file                       # the .deb: CPack's DEB generator runs dpkg-shlibdeps and file
  libmujoco-dev libqhull-dev          # MuJoCo 2.2.2; its CMake config needs qhull
  libeigen3-dev libyaml-cpp-dev libfmt-dev libosmesa6-dev libcli11-dev liblodepng-dev
  libgtest-dev libbenchmark-dev
  ffmpeg                              # render --frames-fps's video.mp4 and --video FILE.mp4|FILE.gif
  nlohmann-json3-dev                  # the external planner protocol's JSON (docs/external-planners.md)
  slurm-wlm munge                     # the Slurm job-array test starts a private single-node Slurm
  python3 python3-matplotlib python3-numpy python3-yaml  # plot scripts (run with /usr/bin/python3)
  chromium                            # the results browser's test (tests/browser/, headless)
  python3-jsonschema                  # the tests validate the planner protocol against its schema
  python3-dev pybind11-dev python3-pybind11 python3-pytest  # the Python module and its tests (docs/python.md)
)
# Node.js and npm for that test's puppeteer-core (tests/browser/package.json); a Node.js already
# on PATH (e.g. from nodesource, which bundles npm and conflicts with Debian's npm) is kept.
command -v node >/dev/null && command -v npm >/dev/null || packages+=(nodejs npm)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "install-deps: installing ${missing[*]}" >&2
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
