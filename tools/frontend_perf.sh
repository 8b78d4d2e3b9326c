#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
# Measures the front end for docs/performance.md in a 540x1080 window: the process's CPU use
# (utime+stime from /proc/PID/stat over SECONDS s) while an agent plays at 1x and at 64x,
# while paused, and while a person's ball waits for Space; then the draw+blit frame times
# that `pinball --stats` prints on exit. Needs an X display (DISPLAY) and xdotool. If
# XSERVER_PID is set, the X server's CPU over the same intervals is shown too.
# Usage: tools/frontend_perf.sh [build/default/pinball] [SECONDS]
set -euo pipefail
bin="${1:-build/default/pinball}"
secs="${2:-10}"
: "${DISPLAY:?set DISPLAY (for example Xvfb :77 and DISPLAY=:77)}"
tck=$(getconf CLK_TCK)
cpu_ticks() { awk '{print $14 + $15}' "/proc/$1/stat"; }
measure() {  # pid label
  local a b xa=0 xb=0
  a=$(cpu_ticks "$1")
  [ -n "${XSERVER_PID:-}" ] && xa=$(cpu_ticks "$XSERVER_PID")
  sleep "$secs"
  b=$(cpu_ticks "$1")
  [ -n "${XSERVER_PID:-}" ] && xb=$(cpu_ticks "$XSERVER_PID")
  awk -v d=$((b - a)) -v x=$((xb - xa)) -v t="$tck" -v s="$secs" -v l="$2" -v xs="${XSERVER_PID:-}" \
    'BEGIN { printf "%-34s %5.2f%% of one core (%d ticks in %d s)", l, 100 * d / t / s, d, s;
             if (xs != "") printf ", X server %5.2f%%", 100 * x / t / s; printf "\n" }'
}
run() {  # label-prefix, then pinball arguments
  local label="$1"
  shift
  err=$(mktemp)
  "$bin" "$@" --size 540x1080 --stats >/dev/null 2>"$err" &
  pid=$!
  trap 'kill $pid 2>/dev/null || true; rm -f "$err"' EXIT
  win=$(timeout 10 xdotool search --sync --onlyvisible --pid "$pid" | head -1)
  sleep 1
  measure "$pid" "$label"
}
finish() {
  xdotool windowfocus --sync "$win" key Escape
  wait "$pid"
  trap - EXIT
  sed 's/^/  /' "$err"
  rm -f "$err"
}
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
run "watch flail, 1x:" watch --agent flail --table single --seed 1
xdotool windowfocus --sync "$win" key p
sleep 0.5
measure "$pid" "watch flail, paused:"
xdotool windowfocus --sync "$win" key p
finish
run "watch flail, 64x:" watch --agent flail --table single --seed 1 --speed 64
finish
scores=$(mktemp -d)
run "play, ball waiting for Space:" play --table single --seed 1 --scores "$scores/scores.csv"
finish
rm -rf "$scores"
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
