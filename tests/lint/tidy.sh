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
# Read once: which batch includes each file (lines "source<TAB>batch"). The checked files get a
# compile database of their own (work/compile_commands.json): each one's entry is its batch's,
# with the batch's name replaced by the file's. The command stays as the JSON holds it, so
# quoted defines (-DX=\"...\") reach clang-tidy exactly as they reach the compiler.
find "$build" -name 'unity_*_cxx.cxx' -exec awk -F'"' '/^#include "/ { print $2 "\t" FILENAME }' {} + \
  >"$work/batches" 2>/dev/null || true
printf '%s\n' "${files[@]}" >"$work/wanted"
awk -F'\t' -v out="$work/compile_commands.json" -v found="$work/files" '
  FILENAME == ARGV[1] { wanted[$1] = 1; next }
  FILENAME == ARGV[2] { if ($1 in wanted) units[$2] = units[$2] "\n" $1; next }
  /"directory":/ { dir = $0 }
  /"command":/ { cmd = $0 }
  /"file":/ {
    unit = $0; sub(/^ *"file": "/, "", unit); sub(/",?$/, "", unit)
    list = (unit in units) ? units[unit] : ((unit in wanted) ? "\n" unit : "")
    n = split(substr(list, 2), srcs, "\n")
    for (i = 1; i <= n; i++) {
      if (srcs[i] in done) continue
      done[srcs[i]] = 1
      c = cmd; at = index(c, unit)
      if (at > 0) c = substr(c, 1, at - 1) srcs[i] substr(c, at + length(unit))
      printf "%s{\n%s\n%s\n  \"file\": \"%s\"\n}", (count++ ? ",\n" : "[\n"), dir, c, srcs[i] >out
      print srcs[i] >found
    }
  }
  END { if (count) print "\n]" >out }' "$work/wanted" "$work/batches" "$build/compile_commands.json"
touch "$work/files"
checked=$(grep -c . "$work/files" || true)
for f in "${files[@]}"; do
  grep -qxF -- "$f" "$work/files" || echo "tidy.sh: skipped ${f#"$root"/}: no target of $build compiles it" >&2
done
[ "$checked" -gt 0 ] || { echo "tidy.sh: nothing to check in $build"; exit 0; }

echo "tidy.sh: clang-tidy on $checked file(s) with $(nproc) jobs"
export tidy work root
# One clang-tidy per file, as many at once as there are cores; each prints its findings.
status=0
xargs -0 -P "$(nproc)" -I{} bash -c '
  f="$1"
  out=$("$tidy" --quiet --warnings-as-errors="*" -p "$work" "$f" 2>&1) || {
    printf "%s\n" "$out" | grep -v "warnings generated" >&2
    echo "tidy.sh: findings in ${f#"$root"/}" >&2
    exit 1
  }' _ {} < <(tr '\n' '\0' <"$work/files") || status=1
if [ $status -ne 0 ]; then
  echo "tidy.sh: clang-tidy found problems (above)" >&2
  exit 1
fi
echo "tidy.sh: $checked file(s) clean"
