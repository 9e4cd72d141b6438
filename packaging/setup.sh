#!/usr/bin/env bash
# Sets busboy up on Debian 12: installs the packages in debian-packages.txt with apt-get, then
# configures and builds one CMake preset. Safe to run again: apt-get skips what is installed and
# CMake rebuilds only what changed.
#
#   bash packaging/setup.sh [--preset NAME]
#
#   --preset NAME  the configure and build preset (CMakePresets.json): "default" (the default,
#                  into build/: the console and tools) or "debug" (into build-debug/: every test
#                  under AddressSanitizer and UndefinedBehaviorSanitizer, the README's test
#                  command); "tsan" and "fuzz" build only their tests or fuzz targets
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(dirname "$here")"

say() { printf 'setup: %s\n' "$*"; }
usage() { sed -n '2,11p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }

preset=default
while [ $# -gt 0 ]; do
  case "$1" in
    --preset)
      [ $# -ge 2 ] || { say "--preset needs a name" >&2; usage >&2; exit 2; }
      preset="$2"; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) say "unknown argument $1" >&2; usage >&2; exit 2 ;;
  esac
done
case "$preset" in
  default|debug|tsan|fuzz) ;;
  *) say "no preset \"$preset\": default, debug, tsan or fuzz" >&2; exit 2 ;;
esac

if [ "$(id -u)" -eq 0 ]; then
  as_root=()
elif command -v sudo >/dev/null 2>&1; then
  as_root=(sudo)
else
  say "installing packages needs root: run this as root or install sudo" >&2
  exit 1
fi

mapfile -t packages < <(sed -e 's/#.*//' -e 's/[[:space:]]//g' "$here/debian-packages.txt" | grep -v '^$')
say "updating the package lists"
"${as_root[@]}" apt-get update -qq
# On a CI machine, which is thrown away after the run, dpkg skips its fsync after each file.
dpkg_options=()
if [ "${CI:-}" = "true" ]; then dpkg_options=(-o Dpkg::Options::=--force-unsafe-io); fi
say "installing ${#packages[@]} packages: ${packages[*]}"
DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -qq --no-install-recommends \
  "${dpkg_options[@]}" "${packages[@]}" >/dev/null

cd "$root"
werror=OFF
# CI keeps the tree warning-free: there a warning fails the build.
if [ "${CI:-}" = "true" ]; then werror=ON; fi
say "configuring (preset $preset, warnings as errors: $werror)"
cmake --preset "$preset" -DBUSBOY_WERROR="$werror" >/dev/null
say "building with $(nproc) jobs"
cmake --build --preset "$preset" -j "$(nproc)"
binary_dir=build
[ "$preset" = default ] || binary_dir="build-$preset"
say "done: executables are in $binary_dir/bin"
