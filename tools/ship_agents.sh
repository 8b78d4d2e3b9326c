#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
# Regenerates the trained agents that ship in tables/agents/ (docs/agents.md, "Shipped
# agents"), bit for bit: each is `pinball train` with a fixed seed and fixed settings, written
# small (--small: without the replay and optimiser), and checked by `sha256sum -c` against
# tables/agents/SHA256SUMS unless --update is given. Its cost on the 2-core machine is in
# docs/performance.md ("Shipped agents"); the runs go two at a time.
#   tools/ship_agents.sh [--update] [BUILD_DIR]     (default build/default)
# SHIP_ONLY="arcade-dqn ..." makes only those (TABLE-KIND), checked the same way; SHIP_OUT=DIR
# writes (--update) or checks against DIR instead of tables/agents.
set -euo pipefail
cd "$(dirname "$0")/.."
update=0
if [ "${1:-}" = "--update" ]; then
  update=1
  shift
fi
build="${1:-build/default}"
pinball="$build/pinball"
[ -x "$pinball" ] || { echo "ship_agents.sh: no $pinball (build first: ./build.sh test)" >&2; exit 2; }
export PINBALL_TABLES_DIR="$PWD/tables"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
out="${SHIP_OUT:-tables/agents}"  # SHIP_OUT: make them elsewhere (with --update)
mkdir -p "$out"

# table agent balls settings...: the recipe of each shipped file (the settings are also in the
# file's parameters: `pinball agents` explains them). "best" among the settings ships the agent
# of the run's best greedy point on the 1,000 held-out balls (a point every 2,500 balls; `train
# --best`) instead of the last.
recipes=(
  "arcade dqn 40000 best replay=500000 lr_final=0.000025 lr_balls=40000"
  "comet dqn 40000 best replay=500000 lr_final=0.000025 lr_balls=40000"
  "single dqn 20000 reward_scale=5"
  "composite dqn 20000 reward_scale=20"
  "single tile-q 100000"
  "composite tile-q 100000"
)

run() {
  local table=$1 agent=$2 balls=$3
  shift 3
  local sets=() keep=(--small "$work/$table-$agent.agent")
  for s in "$@"; do
    if [ "$s" = best ]; then
      keep=(--greedy-every 2500 --greedy-balls 1000 --greedy-curve "$work/$table-$agent.greedy.csv"
        --best "$work/$table-$agent.agent")
    else
      sets+=(--set "$s")
    fi
  done
  local t0=$SECONDS
  "$pinball" train --agent "$agent" --table "$table" --balls "$balls" --seed 1 \
    --checkpoint-every 1000000000 --save "$work/$table-$agent.full" \
    "${keep[@]}" "${sets[@]}" >"$work/$table-$agent.log" 2>&1
  echo "ship_agents.sh: $table $agent: $balls balls in $((SECONDS - t0)) s"
}

if [ -n "${SHIP_ONLY:-}" ]; then
  kept=()
  for r in "${recipes[@]}"; do
    set -- $r
    case " $SHIP_ONLY " in *" $1-$2 "*) kept+=("$r") ;; esac
  done
  recipes=("${kept[@]}")
fi

pids=()
for r in "${recipes[@]}"; do
  # shellcheck disable=SC2086
  run $r &
  pids+=($!)
  if [ ${#pids[@]} -ge 2 ]; then
    wait "${pids[0]}"
    pids=("${pids[@]:1}")
  fi
done
for p in "${pids[@]}"; do wait "$p"; done

if [ "$update" = 1 ]; then
  for r in "${recipes[@]}"; do
    set -- $r
    cp "$work/$1-$2.agent" "$out/$1-$2.agent"
  done
  (cd "$out" && sha256sum ./*.agent >SHA256SUMS)
  echo "ship_agents.sh: wrote $out/ and its SHA256SUMS"
else
  # Check the new files where they were made, before anything shipped is touched.
  status=0
  for r in "${recipes[@]}"; do
    set -- $r
    want=$(grep " ./$1-$2.agent\$" "$out/SHA256SUMS" | cut -d' ' -f1)
    got=$(sha256sum "$work/$1-$2.agent" | cut -d' ' -f1)
    if [ "$want" = "$got" ]; then
      echo "ship_agents.sh: $1-$2.agent: the same bits as shipped"
    else
      echo "ship_agents.sh: $1-$2.agent: DIFFERS from the shipped file ($got, shipped $want)"
      status=1
    fi
  done
  exit $status
fi
