#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
# The layers' include rules (docs/architecture.md), checked on the sources: a layer includes
# only the layers below it (core < physics < game < rl, view; app and python over all), X11
# only in src/view/x11_window.cpp and src/view/frame_buffer.*, ALSA only in src/view/audio_alsa.cpp, cairo only in the
# view (and the Python module's frame, which draws through it). Prints each breach as
# file:line and exits 1 if there is any. Usage: tools/check_layers.sh [ROOT] (default: the
# repository this script is in). Run by the test suite (ctest: layer_check).
set -euo pipefail
root="${1:-$(cd "$(dirname "$0")/.." && pwd)}"
cd "$root"
declare -A allowed=(
  [core]="core"
  [physics]="core physics"
  [game]="core physics game"
  [rl]="core physics game rl"
  [view]="core physics game view"
  [app]="core physics game rl view"
  [python]="core physics game rl view"
)
bad=0
report() {
  echo "$1: $2"
  bad=1
}
for layer in "${!allowed[@]}"; do
  dirs=()
  if [ "$layer" = python ]; then
    [ -d python/src ] && dirs+=(python/src)
  else
    [ -d "src/$layer" ] && dirs+=("src/$layer")
    [ -d "include/pinball/$layer" ] && dirs+=("include/pinball/$layer")
  fi
  [ ${#dirs[@]} -eq 0 ] && continue
  while IFS= read -r hit; do
    file="${hit%%:*}"
    rest="${hit#*:}"
    line="${rest%%:*}"
    used=$(sed -E 's|.*#include "pinball/([a-z_]+)/.*|\1|' <<<"$rest")
    case " ${allowed[$layer]} " in
      *" $used "*) ;;
      *) report "$file:$line" "layer '$layer' includes layer '$used' (allowed: ${allowed[$layer]})" ;;
    esac
  done < <(grep -rnE '^[[:space:]]*#[[:space:]]*include[[:space:]]+"pinball/[a-z_]+/' "${dirs[@]}" \
             --include='*.cpp' --include='*.hpp' --include='*.h' || true)
done
# System libraries that belong to one file or one layer: only_in PATTERN WHAT ALLOWED-GLOB...
only_in() {
  local pattern="$1" what="$2"
  shift 2
  while IFS= read -r hit; do
    local file="${hit%%:*}" ok=0 glob
    for glob in "$@"; do
      # shellcheck disable=SC2053  # the glob is meant to match
      [[ "$file" == $glob ]] && ok=1
    done
    [ "$ok" -eq 1 ] || report "${hit%%:#*}" "$what"
  done < <(grep -rnE "^[[:space:]]*#[[:space:]]*include[[:space:]]*<$pattern" src include python \
             --include='*.cpp' --include='*.hpp' 2>/dev/null || true)
}
only_in 'X11/' "X11 outside src/view/x11_window.cpp and its frame buffer" src/view/x11_window.cpp \
  'src/view/frame_buffer.*'
only_in 'alsa/' "ALSA outside src/view/audio_alsa.cpp" src/view/audio_alsa.cpp
only_in 'cairo' "cairo outside the view" 'src/view/*' 'include/pinball/view/*' python/src/frame.hpp
if [ "$bad" -ne 0 ]; then
  echo "check_layers: the include rules above are broken (docs/architecture.md)" >&2
  exit 1
fi
echo "check_layers: every include keeps to its layer"
