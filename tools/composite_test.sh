#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
# The fair test of the composite claim: the protocol's commands (docs/results.md, "A fair test
# of the composite claim", "The commands"), table after table, resumable: run it again after an
# interrupt (Ctrl-C or SIGTERM checkpoints the runs) and it goes on where it stopped; a
# finished folder is only re-aggregated. At the end, the verdicts by the protocol's rule.
#   tools/composite_test.sh            (PINBALL=... another build, OUT=... another folder,
#                                       JOBS=N runs at a time, default all cores)
# LEARN, CHEAT and TABLES replace the protocol's budget and tables, for a smoke test only
# (tests/composite_test_script.sh); a run that changes them is not the protocol's.
# Run it with one build from start to end: an experiment folder records its --set options,
# not the defaults of the build (docs/agents.md).
set -euo pipefail
cd "$(dirname "$0")/.."
P=${PINBALL:-build/default/pinball}
OUT=${OUT:-results/composite-test}
JOBS=${JOBS:-$(nproc 2>/dev/null || echo 2)}
LEARN=${LEARN:-"--seeds 1-10 --balls 100000 --eval-balls 5000 --greedy-every 10000 --greedy-balls 1000"}
CHEAT=${CHEAT:-"--seeds 1-10 --eval-balls 5000"}
TABLES=${TABLES:-"tables/composite.toml tables/composite-test/harder.toml tables/composite-test/sequential.toml
  tables/composite-test/gen-1.toml tables/composite-test/gen-2.toml tables/composite-test/gen-3.toml
  tables/composite-test/gen-4.toml"}
OLD_Q="--set q:alpha_final=0.01 --set q:epsilon_final=0.05 --set q:gamma=0.99995"
OLD_CQL="--set cq-l:alpha_final=0.01 --set cq-l:epsilon_final=0.05 --set cq-l:gamma=0.99995
  --set cq-l:gate_lr=0.05 --set cq-l:sigma=10 --set cq-l:bias_lr=0.01"
for t in $TABLES; do
  o=$OUT/$(basename "$t" .toml)
  mkdir -p "$o"
  echo "composite_test.sh: $t -> $o ($(date -u +%FT%TZ))"
  # shellcheck disable=SC2086
  $P experiment --table "$t" --agents q,switched-q,cq-l,tile-q $LEARN $OLD_Q $OLD_CQL \
    --jobs "$JOBS" --out "$o/learners" >>"$o/learners.log" 2>&1
  # shellcheck disable=SC2086
  $P experiment --table "$t" --agents q,tile-q --set q:composite_state=1 \
    --set tile-q:composite_state=1 $LEARN $OLD_Q --jobs "$JOBS" \
    --out "$o/with-composite-state" >>"$o/with-composite-state.log" 2>&1
  # shellcheck disable=SC2086
  $P experiment --table "$t" --agents cheat $CHEAT \
    --set cheat:composite_state=1 --jobs "$JOBS" --out "$o/cheat-aware" >>"$o/cheat-aware.log" 2>&1
  # shellcheck disable=SC2086
  $P experiment --table "$t" --agents cheat $CHEAT \
    --set cheat:composite_state=0 --jobs "$JOBS" --out "$o/cheat-blind" >>"$o/cheat-blind.log" 2>&1
done
/usr/bin/python3 tools/composite_verdicts.py "$OUT"
