#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
# Digests that pin every result bit for bit (issue 27): for each shipped table, the JSON summary
# of eval for each scripted and shipped agent, the feel measure, and the file of a short training
# run of each learner. Run before and after a refactor; the two outputs must be identical.
#   tools/digests.sh [BINARY]   (default build/default/pinball)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build/default/pinball}
export PINBALL_TABLES_DIR=${PINBALL_TABLES_DIR:-$PWD/tables}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
tables=(single composite arcade tables/composite-test/*.toml)
sum() { sha256sum "$1" | cut -c1-16; }
for t in "${tables[@]}"; do
  name=$(basename "$t" .toml)
  for a in do-nothing flail cheat planner; do
    rm -f "$tmp/s"; "$bin" eval --agent "$a" --table "$t" --balls 60 --seed 7 --summary "$tmp/s" >/dev/null
    echo "eval $name $a $(sum "$tmp/s")"
  done
  "$bin" eval --agent flail --table "$t" --balls 40 --seed 3 --feel --json | tail -1 >"$tmp/s"
  echo "feel $name $(sum "$tmp/s")"
done
for t in single composite arcade; do
  for a in q directed-q switched-q cq-l tile-q dqn; do
    if "$bin" train --agent "$a" --table "$t" --balls 30 --seed 5 --save "$tmp/a" >/dev/null 2>&1; then
      echo "train $t $a $(sum "$tmp/a")"
    else
      echo "train $t $a (not for this table)"
    fi
  done
  for f in tables/agents/"$t"-*.agent; do
    a=$(basename "$f" .agent); a=${a#"$t"-}
    "$bin" eval --agent "$a" --table "$t" --balls 40 --seed 11 --summary "$tmp/s" >/dev/null 2>&1
    echo "shipped $t $a $(sum "$tmp/s")"
  done
done
