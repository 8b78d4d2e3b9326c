#!/usr/bin/env bash
# Measures the front end for docs/performance.md: draw+blit frame times (pinball --stats) and
# the process's CPU use (utime+stime from /proc/PID/stat) over 10 s while an agent plays, then
# 10 s paused, in a 540x1080 window. Needs an X display (DISPLAY) and xdotool.
# Usage: tools/frontend_perf.sh [build/default/pinball] [seconds]
set -euo pipefail
bin="${1:-build/default/pinball}"
secs="${2:-10}"
: "${DISPLAY:?set DISPLAY (for example Xvfb :77 and DISPLAY=:77)}"
tck=$(getconf CLK_TCK)
cpu_ticks() { awk '{print $14 + $15}' "/proc/$1/stat"; }
measure() {  # pid label
  local a b
  a=$(cpu_ticks "$1")
  sleep "$secs"
  b=$(cpu_ticks "$1")
  awk -v d=$((b - a)) -v t="$tck" -v s="$secs" -v l="$2" \
    'BEGIN { printf "%-28s %5.2f%% of one core (%d ticks in %d s)\n", l, 100 * d / t / s, d, s }'
}
err=$(mktemp)
"$bin" watch --agent flail --table single --seed 1 --size 540x1080 --stats >/dev/null 2>"$err" &
pid=$!
trap 'kill $pid 2>/dev/null || true; rm -f "$err"' EXIT
win=$(timeout 10 xdotool search --sync --onlyvisible --pid "$pid" | head -1)
sleep 1
measure "$pid" "watching flail, 1x:"
xdotool windowfocus --sync "$win" key p
sleep 0.5
measure "$pid" "paused:"
xdotool windowfocus --sync "$win" key Escape
wait "$pid"
trap - EXIT
cat "$err"
rm -f "$err"
