#!/usr/bin/env bash
# Builds the .deb and runs `hrisim reproduce --ci` with `check` from the package installed in a
# clean root (docs/install.md#debian-package):
#   scripts/package-check.sh                the package unpacked with dpkg -x into a fresh
#                                           directory, run from there (what .ci/run does)
#   scripts/package-check.sh --chroot DIR   installed with apt-get into DIR, a Debian 12 root
#                                           (e.g. debootstrap --variant=minbase bookworm DIR),
#                                           with its dependencies, and run inside it (as root)
set -euo pipefail
cd "$(dirname "$0")/.."
chroot_dir=""
if [ "${1:-}" = "--chroot" ]; then
  chroot_dir=${2:?"--chroot needs a directory"}
fi
bash scripts/build.sh
deb=$(bash scripts/package.sh)
echo "package-check: $(basename "$deb"), $(du -k "$deb" | cut -f1) kB"
dpkg-deb -f "$deb" Depends

if [ -z "$chroot_dir" ]; then
  root=$(mktemp -d)
  trap 'rm -rf "$root"' EXIT
  dpkg-deb -x "$deb" "$root"
  cd "$root"   # nothing of the source tree is reachable from here: the package's data only
  ./usr/bin/hrisim --version
  ./usr/bin/hrisim reproduce --ci --out "$root/ci-results" -q
  ./usr/bin/hrisim check "$root/ci-results" --baseline ./usr/share/hrisim/baselines/ci.yaml
  exit 0
fi

[ "$(id -u)" -eq 0 ] || { echo "package-check: --chroot needs root" >&2; exit 2; }
[ -x "$chroot_dir/usr/bin/apt-get" ] || { echo "package-check: $chroot_dir is not a Debian root" >&2; exit 2; }
cp "$deb" "$chroot_dir/tmp/"
mounted=()
cleanup() { for m in "${mounted[@]}"; do umount "$m" || true; done; }
trap cleanup EXIT
for fs in proc sys dev; do
  mountpoint -q "$chroot_dir/$fs" || { mount --bind "/$fs" "$chroot_dir/$fs"; mounted+=("$chroot_dir/$fs"); }
done
cp /etc/resolv.conf "$chroot_dir/etc/resolv.conf" 2>/dev/null || true
chroot "$chroot_dir" env DEBIAN_FRONTEND=noninteractive apt-get update -qq
chroot "$chroot_dir" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "/tmp/$(basename "$deb")" >/dev/null
chroot "$chroot_dir" bash -c 'cd /tmp && hrisim --version && rm -rf /tmp/ci-results &&
  hrisim reproduce --ci --out /tmp/ci-results -q && hrisim check /tmp/ci-results --baseline /usr/share/hrisim/baselines/ci.yaml'
