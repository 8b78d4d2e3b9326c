#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
# The layer check can fail: a physics file that includes the rl layer and a game file that
# includes X11 must both be reported, with exit 1.
set -uo pipefail
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/src/physics" "$tmp/src/game"
printf '#include "pinball/rl/agent.hpp"\n' >"$tmp/src/physics/bad.cpp"
printf '#include <X11/Xlib.h>\n' >"$tmp/src/game/x.cpp"
out=$("$1" "$tmp" 2>&1)
rc=$?
echo "$out"
[ "$rc" -eq 1 ] || { echo "exit $rc, wanted 1"; exit 1; }
grep -q "src/physics/bad.cpp:1: layer 'physics' includes layer 'rl'" <<<"$out" || exit 1
grep -q "src/game/x.cpp:1: X11 outside" <<<"$out" || exit 1
echo "the breaches were found"
