#!/usr/bin/env bash
# Runs busboy's fuzz targets (tests/fuzz/README.md), one after the other or N at a time, each
# over its seed corpus (tests/fuzz/corpus/<target>/, never written to), new inputs going to a
# scratch folder.
#
#   bash tests/fuzz/run.sh [--seconds N | --runs N] [--preset P] [--parallel N] [--work DIR]
#                          [TARGET...]
#
#   --seconds N  run each target for N seconds (default 20: the CI's smoke)
#   --runs N     run each target for N inputs instead (the long runs: --runs 1000000)
#   --preset P   the build to take the targets from: fuzz (default: libFuzzer's full coverage
#                instrumentation, for the long runs) or debug (the ASan + UBSan test build, edge
#                coverage only: CI's smoke, which so needs no build of its own)
#   --parallel N run N targets at once (default 1; each is one process)
#   --work DIR   scratch folder for new corpus entries, crash inputs and logs
#                (default: ${TMPDIR:-/tmp}/busboy-fuzz-work); kept between runs so that a
#                later run goes on from the corpus an earlier one grew
#   TARGET       fuzz_scene_file, ...; default: every target
#
# Configures (the preset, into build-<preset>/) and builds the targets if needed, under the build
# lock the project's builds share. Exits 1 when any target reported a crash, a sanitizer error, a
# leak, a timeout (a hang) or running out of memory; its input is kept in WORK/TARGET/artifacts/.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
preset=fuzz
work="${TMPDIR:-/tmp}/busboy-fuzz-work"
# The targets whose input is files write them into a scratch folder per process under $TMPDIR:
# /dev/shm when there is one (about 4 times the executions per second of a disk).
scratch="${TMPDIR:-/tmp}"
if [ -d /dev/shm ] && [ -w /dev/shm ]; then scratch=/dev/shm; fi
scratch="$scratch/busboy-fuzz-run-$$"  # removed at the end, with what a crashed target left there
limit=(-max_total_time=20)
targets=()
parallel=1

# Per target: the longest input, in bytes, and a dictionary (or -).
declare -A max_len=(
  [fuzz_scene_file]=8192 [fuzz_cell_file]=4096 [fuzz_urdf]=12288 [fuzz_frame_folder]=4096
  [fuzz_recording_index]=2048 [fuzz_rtde]=2048 [fuzz_primary]=2048 [fuzz_dashboard]=256
  [fuzz_robotiq_socket]=128 [fuzz_robotiq_modbus]=64 [fuzz_run_database]=16384)
declare -A dict=(
  [fuzz_scene_file]=scene.dict [fuzz_cell_file]=cell.dict [fuzz_urdf]=urdf.dict [fuzz_frame_folder]=camera.dict
  [fuzz_recording_index]=recording.dict [fuzz_rtde]=- [fuzz_primary]=- [fuzz_dashboard]=dashboard.dict
  [fuzz_robotiq_socket]=robotiq_socket.dict [fuzz_robotiq_modbus]=- [fuzz_run_database]=run_database.dict)
all=(fuzz_scene_file fuzz_cell_file fuzz_urdf fuzz_frame_folder fuzz_recording_index fuzz_rtde fuzz_primary
     fuzz_dashboard fuzz_robotiq_socket fuzz_robotiq_modbus fuzz_run_database)

usage() { sed -n '2,22p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) limit=(-max_total_time="$2"); shift 2 ;;
    --runs) limit=(-runs="$2"); shift 2 ;;
    --work) work="$2"; shift 2 ;;
    --parallel) parallel="$2"; shift 2
                [[ "$parallel" =~ ^[1-9][0-9]*$ ]] || { echo "run.sh: --parallel takes a count of 1 or more, not $parallel" >&2; exit 2; } ;;
    --preset) preset="$2"; shift 2
              case "$preset" in fuzz|debug) ;; *) echo "run.sh: --preset is fuzz or debug, not $preset" >&2; exit 2 ;; esac ;;
    -h|--help) usage; exit 0 ;;
    -*) echo "run.sh: unknown option $1" >&2; usage >&2; exit 2 ;;
    *) [ -n "${max_len[$1]:-}" ] || { echo "run.sh: no fuzz target $1 (targets: ${all[*]})" >&2; exit 2; }
       targets+=("$1"); shift ;;
  esac
done
[ ${#targets[@]} -gt 0 ] || targets=("${all[@]}")

command -v clang++ >/dev/null || { echo "run.sh: the fuzz targets need clang++ (clang-14, libclang-rt-14-dev)" >&2; exit 2; }
cd "$root"
build="$root/build-$preset"
if [ ! -f "$build/CMakeCache.txt" ]; then
  echo "run.sh: configuring (preset $preset, into build-$preset/)"
  cmake --preset "$preset" >/dev/null
fi
echo "run.sh: building the fuzz targets"
flock /tmp/busboy-build.lock cmake --build "$build" --target fuzzers

mkdir -p "$work" "$scratch"
trap 'rm -rf "$scratch"' EXIT
failed=()
printf '%-22s %-8s %10s %8s %7s %7s %7s %6s\n' target result runs exec/s seconds cov ft corpus > "$work/summary.txt"
# fuzz_one TARGET: runs one target, leaving its summary line in WORK/TARGET/result.txt.
fuzz_one() {
  local t="$1"
  mkdir -p "$work/$t/corpus" "$work/$t/artifacts"
  local options=(-max_len="${max_len[$t]}" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
                 -artifact_prefix="$work/$t/artifacts/" "${limit[@]}")
  [ "${dict[$t]}" = - ] || options+=(-dict="$here/dict/${dict[$t]}")
  local log="$work/$t/fuzz.log"
  echo "run.sh: $t ${options[*]}"
  local start status=0
  start=$(date +%s)
  # One process per target (no -jobs/-workers); --parallel sets how many targets run at once.
  TMPDIR="$scratch" LSAN_OPTIONS="suppressions=$root/tests/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}" \
    "$build/tests/fuzz/$t" "${options[@]}" "$work/$t/corpus" "$here/corpus/$t" >"$log" 2>&1 || status=$?
  local seconds last runs speed cov ft corpus result=ok
  seconds=$(( $(date +%s) - start ))
  last=$(grep -E '^#[0-9]+' "$log" | tail -n 1 || true)
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  speed=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log")
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$last")
  ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$last")
  corpus=$(sed -n 's/.* corp: \([0-9]*\)\/.*/\1/p' <<<"$last")
  if [ $status -ne 0 ]; then
    result=FAILED
    grep -E '^(==[0-9]+==ERROR|SUMMARY|.*runtime error|artifact_prefix|Test unit written)' "$log" | head -n 8 >&2 || true
    echo "run.sh: $t failed (exit $status); the log: $log" >&2
  fi
  printf '%-22s %-8s %10s %8s %7s %7s %7s %6s\n' "$t" "$result" "${runs:-?}" "${speed:-?}" "$seconds" \
    "${cov:-?}" "${ft:-?}" "${corpus:-?}" | tee "$work/$t/result.txt"
}

for t in "${targets[@]}"; do
  rm -f "$work/$t/result.txt"
  while [ "$(jobs -rp | wc -l)" -ge "$parallel" ]; do wait -n || true; done
  fuzz_one "$t" &
done
wait
for t in "${targets[@]}"; do
  line="$(cat "$work/$t/result.txt" 2>/dev/null || printf '%-22s %-8s' "$t" FAILED)"
  echo "$line" >>"$work/summary.txt"
  [ "$(awk '{print $2}' <<<"$line")" = ok ] || failed+=("$t")
done
echo "run.sh: summary in $work/summary.txt"
cat "$work/summary.txt"
if [ ${#failed[@]} -gt 0 ]; then
  echo "run.sh: ${#failed[@]} target(s) failed: ${failed[*]}; inputs in $work/<target>/artifacts/" >&2
  exit 1
fi
