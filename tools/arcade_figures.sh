#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
# The arcade table's figures in docs/results.md ("The people's table"): how a do-nothing ball
# feels (ball life, time within a flipper's reach) on every shipped table, and the mean score
# per ball of every built-in agent on arcade over 2,000 balls (95% CIs), the learners after
# TRAIN balls of training (seed 1), all evaluated on seed 2. Prints markdown rows.
# Usage: tools/arcade_figures.sh [TRAIN_BALLS]   (default 20000; about 10 minutes on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
pinball=${PINBALL:-build/default/pinball}  # PINBALL=...: another build
train=${1:-20000}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "| table | median ball life (s) | median time within a flipper's reach (s) | balls never in reach |"
echo "|---|---|---|---|"
for t in single composite arcade; do
  j=$($pinball eval --feel --agent do-nothing --table "$t" --balls 2000 --seed 1 --json)
  python3 - "$t" "$j" <<'PY'
import json, sys
j = json.loads(sys.argv[2])
print(f"| {sys.argv[1]} | {j['median_ball_seconds']:.2f} | {j['median_reach_seconds']:.3f} | {j['balls_never_in_reach']} of {j['balls']} |")
PY
done
echo
echo "| agent | training balls | mean score per ball | 95% CI | drain / timeout / stuck |"
echo "|---|---|---|---|---|"
for a in do-nothing flail cheat q directed-q switched-q cq-l tile-q; do
  load=()
  n=0
  case $a in
    q|directed-q|switched-q|cq-l|tile-q)
      $pinball train --agent "$a" --table arcade --balls "$train" --seed 1 --save "$out/$a.agent" >/dev/null 2>&1
      load=(--load "$out/$a.agent"); n=$train ;;
    *) load=(--agent "$a") ;;
  esac
  j=$($pinball eval "${load[@]}" --table arcade --balls 2000 --seed 2 --json)
  python3 - "$a" "$n" "$j" <<'PY'
import json, sys
j = json.loads(sys.argv[3])
lo, hi = j['ci95']
print(f"| {sys.argv[1]} | {int(sys.argv[2]):,} | {j['mean_score']:,.0f} | {lo:,.0f} .. {hi:,.0f} | {j['drained']} / {j['timeouts']} / {j['stuck']} |")
PY
done
