#!/usr/bin/env bash
# Checks that every C++ file of the tree is as clang-format (the project's .clang-format) writes
# it; with --fix, rewrites those that are not.
#
#   bash tests/lint/format.sh [--fix]
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
fix=0
case "${1:-}" in
  --fix) fix=1 ;;
  -h|--help) sed -n '2,5p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
  "") ;;
  *) echo "format.sh: unknown option $1 (only --fix)" >&2; exit 2 ;;
esac
format=$(command -v clang-format-14 || command -v clang-format || true)
[ -n "$format" ] || { echo "format.sh: clang-format is not installed (Debian: clang-format)" >&2; exit 2; }

cd "$root"
mapfile -t files < <(git ls-files '*.cpp' '*.h')
if [ $fix -eq 1 ]; then
  printf '%s\0' "${files[@]}" | xargs -0 -P "$(nproc)" -n 20 "$format" -i
  echo "format.sh: formatted ${#files[@]} files"
  exit 0
fi
# clang-format names each file that differs in its "code should be clang-formatted" errors; a
# batch of files per process, as many processes as cores.
mapfile -t bad < <(printf '%s\0' "${files[@]}" |
  { xargs -0 -P "$(nproc)" -n 40 "$format" --dry-run --Werror 2>&1 >/dev/null || true; } |
  sed -n 's/^\([^:]*\):[0-9]*:[0-9]*: error: code should be clang-formatted.*/\1/p' | sort -u)
if [ ${#bad[@]} -gt 0 ]; then
  printf 'format.sh: not as clang-format writes it: %s\n' "${bad[@]}" >&2
  echo "format.sh: ${#bad[@]} of ${#files[@]} files differ; 'bash tests/lint/format.sh --fix' rewrites them" >&2
  exit 1
fi
echo "format.sh: all ${#files[@]} files formatted"
