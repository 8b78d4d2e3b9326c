#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
# Frame times and CPU use of one front-end run, with no key presses (so no xdotool): runs
# `pinball ARGS --stats` for 30 s, reads the process's CPU time (utime + stime from
# /proc/PID/stat) from second 5 to second 25, and prints it with the frame-time line that
# --stats writes on exit. Sound off (PINBALL_AUDIO=none). Needs DISPLAY.
# Usage: tools/frontend_cpu.sh build/default/pinball watch --agent flail --table arcade
#        tools/frontend_cpu.sh build/default/pinball play --table arcade   # a ball waiting
set -euo pipefail
bin="$1"
shift
: "${DISPLAY:?set DISPLAY (for example Xvfb :61 and DISPLAY=:61)}"
tck=$(getconf CLK_TCK)
err=$(mktemp)
trap 'rm -f "$err"' EXIT
# --foreground: timeout signals only pinball, not its whole process group as well (a second
# SIGTERM, after the first one's handler ran, would kill it before --stats prints).
PINBALL_AUDIO=none timeout --foreground -s TERM 30 "$bin" "$@" --stats >/dev/null 2>"$err" &
runner=$!
sleep 1
pid=$(pgrep -P "$runner" | head -1)
sleep 4
a=$(awk '{print $14 + $15}' "/proc/$pid/stat")
sleep 20
b=$(awk '{print $14 + $15}' "/proc/$pid/stat")
wait "$runner" || true
awk -v d=$((b - a)) -v t="$tck" -v l="$*" \
  'BEGIN { printf "%s: %.2f%% of one core (%d ticks in 20 s)\n", l, 100 * d / t / 20, d }'
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
grep "frames at" "$err" || cat "$err"
