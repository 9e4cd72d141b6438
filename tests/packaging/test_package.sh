#!/usr/bin/env bash
# The Debian package end to end: CPack makes it from the build tree, dpkg -x unpacks it into a
# scratch root, and the tools run from there, finding their resources under the root's
# /usr/share/busboy and nothing of the source or build tree.
#   test_package.sh BUILD_DIR VERSION
set -euo pipefail
build="$1"
version="$2"
scratch="$(mktemp -d "${TMPDIR:-/tmp}/busboy-package.XXXXXX")"
trap 'rm -rf "$scratch"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

echo "== packing into $scratch/pkg"
cpack -G DEB --config "$build/CPackConfig.cmake" -B "$scratch/pkg" >"$scratch/cpack.log" 2>&1 ||
  { cat "$scratch/cpack.log"; fail "cpack failed"; }
deb="$scratch/pkg/busboy_${version}_$(dpkg --print-architecture).deb"
[ -f "$deb" ] || { ls "$scratch/pkg"; fail "no $(basename "$deb")"; }

echo "== its control fields"
depends="$(dpkg-deb -f "$deb" Depends)"
echo "Depends: $depends"
# shlibdeps found the libraries the tools link, and the ones loaded at run time are declared.
for lib in libqt5widgets5 libqt5sql5 libopenscenegraph libopencv-core libassimp liburdfdom-model libmodbus5 \
           libqt5sql5-sqlite libgl1-mesa-dri; do
  grep -q "$lib" <<<"$depends" || fail "Depends lacks $lib"
done
[ "$(dpkg-deb -f "$deb" Package)" = busboy ] || fail "the package is not named busboy"
[ "$(dpkg-deb -f "$deb" Version)" = "$version" ] || fail "the package's version is not $version"

echo "== its files"
dpkg-deb -c "$deb" | awk '{print $NF}' >"$scratch/files"
tools=(busboy busboy-eval busboy-detect busboy-frames busboy-perception-bench busboy-render busboy-ursim)
expect=(./usr/share/busboy/urdf/ur5_cell.urdf ./usr/share/busboy/urdf/ur5e_cell.urdf
        ./usr/share/busboy/meshes/tableware/fork.obj ./usr/share/busboy/cells/two-cups-and-a-plate.json
        ./usr/share/applications/org.busboy.Busboy.desktop ./usr/share/metainfo/org.busboy.Busboy.metainfo.xml
        ./usr/share/icons/hicolor/scalable/apps/busboy.svg ./usr/share/icons/hicolor/48x48/apps/busboy.png
        ./usr/share/icons/hicolor/256x256/apps/busboy.png ./usr/share/doc/busboy/README.md)
for tool in "${tools[@]}"; do expect+=("./usr/bin/$tool" "./usr/share/man/man1/$tool.1.gz"); done
for f in "${expect[@]}"; do grep -qxF "$f" "$scratch/files" || fail "the package lacks $f"; done
if grep -E '^\./(work|home|tmp|root)/|/build/' "$scratch/files"; then fail "the package holds files of the build"; fi

echo "== unpacked into a scratch root"
root="$scratch/root"
dpkg -x "$deb" "$root"
desktop-file-validate "$root/usr/share/applications/org.busboy.Busboy.desktop"
appstreamcli validate --no-net --pedantic "$root/usr/share/metainfo/org.busboy.Busboy.metainfo.xml" ||
  fail "the AppStream metainfo does not validate"
for tool in "${tools[@]}"; do
  zcat "$root/usr/share/man/man1/$tool.1.gz" | grep -q "^\.TH ${tool^^} \"1\"" || fail "$tool.1.gz is no man page of $tool"
  zcat "$root/usr/share/man/man1/$tool.1.gz" | grep -qF -- '\-\-version' || fail "$tool.1.gz does not list --version"
done
file "$root/usr/bin/busboy" | grep -q "stripped" && ! file "$root/usr/bin/busboy" | grep -q "not stripped" ||
  fail "the installed busboy is not stripped"

# The tools run from the scratch root in a scratch home, with no hint of where resources are.
mkdir -p "$scratch/home" "$scratch/run"
cd "$scratch/run"
# in_home HOME COMMAND...: COMMAND with HOME as its home and data folder, and no display.
in_home() {
  local home="$1"
  shift
  env -u BUSBOY_RESOURCES -u DISPLAY -u WAYLAND_DISPLAY HOME="$home" XDG_DATA_HOME="$home/data" "$@"
}
run() { in_home "$scratch/home" "$@"; }
built_revision="$("$build/bin/busboy" --version | head -1 | sed -n 's/.*(git \(.*\))$/\1/p')"
for tool in "${tools[@]}"; do
  out="$(run "$root/usr/bin/$tool" --version)"
  echo "$out"
  head -1 <<<"$out" | grep -qxF "$tool $version (git $built_revision)" || fail "$tool --version: $(head -1 <<<"$out")"
  grep -qxF "resources: $root/usr/share/busboy" <<<"$out" || fail "$tool takes its resources elsewhere: $out"
done
[ "$built_revision" != unknown ] || [ ! -d "$(dirname "$build")/.git" ] || fail "built in a git checkout, yet the revision is unknown"

echo "== busboy --offscreen from the scratch root"
run "$root/usr/bin/busboy" --offscreen --policy consolidate --tier 1 --seed 1 --noise off --mode auto --run --quit-when-done \
  --pace 0 --screenshot "$scratch/run/shot.png" >"$scratch/console.log" 2>&1 ||
  { cat "$scratch/console.log"; fail "the installed console did not clear Tier 1"; }
cat "$scratch/console.log"
grep -q "cleared" "$scratch/console.log" || fail "the console printed no cleared run"
[ -s "$scratch/run/shot.png" ] || fail "no screenshot"
[ -s "$scratch/home/data/busboy/busboy/runs.sqlite" ] || fail "the run was not logged in the user's data folder"

echo "== busboy-eval --scenes 2 from the scratch root"
run "$root/usr/bin/busboy-eval" --scenes 2 --no-progress >"$scratch/eval.log" 2>&1 ||
  { cat "$scratch/eval.log"; fail "the installed busboy-eval failed"; }
cat "$scratch/eval.log"
grep -q '^| Tier' "$scratch/eval.log" || fail "busboy-eval printed no table"

# The console needs no root, and what it writes takes the user's umask. Run as root (CI), the
# tools run as nobody; else as the user running the test.
echo "== as an unprivileged user, with umask 027"
user_home="$scratch/user"
mkdir -p "$user_home"
chmod 755 "$scratch"
as_user=()
if [ "$(id -u)" -eq 0 ]; then
  chown nobody:nogroup "$user_home"
  as_user=(setpriv --reuid=nobody --regid=nogroup --clear-groups)
fi
user_run() { in_home "$user_home" XDG_RUNTIME_DIR="$user_home" "${as_user[@]}" bash -c 'umask 027 && exec "$@"' user_run "$@"; }
user_run "$root/usr/bin/busboy" --offscreen --policy consolidate --tier 0-cups --seed 1 --noise off --mode auto --run \
  --quit-when-done --pace 0 --screenshot "$user_home/shot.png" >"$scratch/user.log" 2>&1 ||
  { cat "$scratch/user.log"; fail "the console did not run unprivileged"; }
user_run "$root/usr/bin/busboy-eval" --tiers 1 --scenes 1 --no-progress --json "$user_home/eval.json" \
  --db "$user_home/eval.sqlite" >>"$scratch/user.log" 2>&1 || { cat "$scratch/user.log"; fail "busboy-eval did not run unprivileged"; }
for f in data/busboy/busboy/runs.sqlite shot.png eval.json eval.sqlite; do
  mode="$(stat -c %a "$user_home/$f")"
  echo "$f: mode $mode, owner $(stat -c %U "$user_home/$f")"
  [ "$mode" = 640 ] || fail "$f was written with mode $mode, not the umask's 640"
done
[ "$(stat -c %a "$user_home/data/busboy")" = 750 ] || fail "the data folder was made with mode $(stat -c %a "$user_home/data/busboy")"
echo "PASS"
