#!/usr/bin/env bash
# Sets busboy up on Debian 12: installs the packages in debian-packages.txt with apt-get, then
# configures (preset "default", into build/) and builds. Safe to run again: apt-get skips what
# is installed and CMake rebuilds only what changed.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(dirname "$here")"

say() { printf 'setup: %s\n' "$*"; }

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
say "configuring (preset default, warnings as errors: $werror)"
cmake --preset default -DBUSBOY_WERROR="$werror" >/dev/null
say "building with $(nproc) jobs"
cmake --build --preset default -j "$(nproc)"
say "done: executables are in build/bin"
