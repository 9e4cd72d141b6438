#!/usr/bin/env bash
# Runs clang-tidy (the project's .clang-tidy) on busboy's C++ sources; any finding fails.
#
#   bash tests/lint/tidy.sh [--build DIR] [--since REV | --all | FILE...]
#
#   --build DIR  a configured and built tree whose compile_commands.json gives each file's flags
#                (default build/, the README's build)
#   --since REV  the .cpp files changed since REV, and the .cpp beside each changed header
#                (default HEAD~1: what the last commit changed; CI's check)
#   --all        every .cpp of the tree (about 25 minutes on 2 cores)
#   FILE...      these files
#
# The builds compile in unity batches, so compile_commands.json names the batches, not the files:
# a file's flags are those of the batch that includes it (generated headers such as moc output
# are then there too, the tree being built). Files no batch includes (a target not built in
# that tree) are named and skipped.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="$root/build"
since=HEAD~1
all=0
files=()

usage() { sed -n '2,16p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build="$(cd "$2" && pwd)"; shift 2 ;;
    --since) since="$2"; shift 2 ;;
    --all) all=1; shift ;;
    -h|--help) usage; exit 0 ;;
    -*) echo "tidy.sh: unknown option $1" >&2; usage >&2; exit 2 ;;
    *) [ -f "$1" ] || { echo "tidy.sh: no file $1" >&2; exit 2; }
       files+=("$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"); shift ;;
  esac
done
tidy=$(command -v clang-tidy-14 || command -v clang-tidy || true)
[ -n "$tidy" ] || { echo "tidy.sh: clang-tidy is not installed (Debian: clang-tidy)" >&2; exit 2; }
db="$build/compile_commands.json"
[ -f "$db" ] || { echo "tidy.sh: no $db: configure and build that tree first" >&2; exit 2; }

cd "$root"
if [ ${#files[@]} -eq 0 ]; then
  if [ $all -eq 1 ]; then
    mapfile -t listed < <(git ls-files '*.cpp')
  else
    git rev-parse --verify -q "$since^{commit}" >/dev/null ||
      { echo "tidy.sh: $since is no commit of this repository" >&2; exit 2; }
    mapfile -t changed < <(git diff --name-only --diff-filter=d "$since" -- '*.cpp' '*.h')
    listed=()
    for f in "${changed[@]}"; do
      case "$f" in
        *.cpp) listed+=("$f") ;;
        *.h) [ -f "${f%.h}.cpp" ] && listed+=("${f%.h}.cpp") ;;
      esac
    done
  fi
  for f in "${listed[@]}"; do files+=("$root/$f"); done
fi
# Each file once.
mapfile -t files < <(printf '%s\n' "${files[@]}" | sort -u | sed '/^$/d')
if [ ${#files[@]} -eq 0 ]; then
  echo "tidy.sh: no C++ source to check"
  exit 0
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# Read once: which batch includes each file (lines "source<TAB>batch"), and each compilation's
# command (lines "file<TAB>command"), so that checking many files does not walk the tree per file.
find "$build" -name 'unity_*_cxx.cxx' -exec awk -F'"' '/^#include "/ { print $2 "\t" FILENAME }' {} + \
  >"$work/batches" 2>/dev/null || true
awk '/"command":/ { cmd = $0; sub(/^ *"command": "/, "", cmd); sub(/",$/, "", cmd) }
     /"file":/ { file = $0; sub(/^ *"file": "/, "", file); sub(/"$/, "", file); print file "\t" cmd }' \
  "$db" >"$work/commands"
batch_of() { awk -F'\t' -v want="$1" '$1 == want { print $2; exit }' "$work/batches"; }
command_of() { awk -F'\t' -v want="$1" '$1 == want { print $2; exit }' "$work/commands"; }
checked=0
skipped=()
for f in "${files[@]}"; do
  unit=$(batch_of "$f")
  [ -n "$unit" ] || unit="$f"  # a tree built without unity batches names the file itself
  cmd=$(command_of "$unit")
  if [ -z "$cmd" ]; then skipped+=("${f#"$root"/}"); continue; fi
  # The flags without the compiler, its output and the batch: clang-tidy parses the file itself.
  # The command's quoted defines (\"...\") are unquoted by eval, as the shell of the build would.
  eval "args=($cmd)"
  flags=()
  skip_next=0
  for a in "${args[@]:1}"; do
    if [ $skip_next -eq 1 ]; then skip_next=0; continue; fi
    case "$a" in
      -o|-c|-MF|-MT|-MQ) skip_next=1 ;;
      -MD|-MMD|"$unit") ;;
      *) flags+=("$a") ;;
    esac
  done
  printf '%s\0' "$f" >>"$work/files"
  printf '%s\n' "${flags[@]}" >"$work/$(printf '%s' "$f" | md5sum | cut -c1-16).flags"
  checked=$((checked + 1))
done
for s in "${skipped[@]}"; do echo "tidy.sh: skipped $s: no target of $build compiles it" >&2; done
[ $checked -gt 0 ] || { echo "tidy.sh: nothing to check in $build"; exit 0; }

echo "tidy.sh: clang-tidy on $checked file(s) with $(nproc) jobs"
export tidy work root
# One clang-tidy per file, as many at once as there are cores; each prints its findings.
status=0
xargs -0 -P "$(nproc)" -I{} bash -c '
  f="$1"
  mapfile -t flags <"$work/$(printf "%s" "$f" | md5sum | cut -c1-16).flags"
  out=$("$tidy" --quiet --warnings-as-errors="*" "$f" -- "${flags[@]}" 2>&1) || {
    printf "%s\n" "$out" | grep -v "warnings generated" >&2
    echo "tidy.sh: findings in ${f#"$root"/}" >&2
    exit 1
  }' _ {} <"$work/files" || status=1
if [ $status -ne 0 ]; then
  echo "tidy.sh: clang-tidy found problems (above)" >&2
  exit 1
fi
echo "tidy.sh: $checked file(s) clean"
