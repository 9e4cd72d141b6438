#!/usr/bin/env bash
# Starts the console on the simulated cell: in a window where there is a display; where there
# is none, the offscreen demo (Tier 2, seed 3, consolidate, Auto) that clears the table, logs the
# run, prints its metrics and writes a screenshot of the window to busboy-console.png.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
busboy="$root/build/bin/busboy"
if [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; then
  exec "$busboy" --policy consolidate --tier 2 --seed 3 --mode step "$@"
fi
echo "console: no display here; running the offscreen demo (about a minute: the arm moves in real time)"
exec "$busboy" --offscreen --policy consolidate --tier 2 --seed 3 --mode auto --run --quit-when-done \
  --screenshot busboy-console.png "$@"
