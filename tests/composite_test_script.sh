#!/bin/sh
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
# tools/composite_test.sh as it is run, on a tiny budget and one table: every folder of the
# protocol is made, a second run only re-aggregates, and the verdicts come out of the data.
#   composite_test_script.sh PINBALL SOURCE_DIR
set -eu
pinball=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "composite_test_script: $*" >&2; exit 1; }
export PINBALL="$pinball" OUT="$tmp/out" JOBS=2 TABLES=tables/composite-test/harder.toml
export LEARN="--seeds 1-2 --balls 20 --eval-balls 10 --greedy-every 10 --greedy-balls 5 --set all:nvx=5 --set all:nvy=5"
export CHEAT="--seeds 1-2 --eval-balls 10"
"$src/tools/composite_test.sh" >"$tmp/first.txt" 2>&1 || fail "first run: $(cat "$tmp/first.txt")"
for f in learners with-composite-state cheat-aware cheat-blind; do
  [ -s "$tmp/out/harder/$f/aggregate.csv" ] || fail "no $f/aggregate.csv"
done
for a in q switched-q cq-l tile-q; do
  [ -s "$tmp/out/harder/learners/$a/seed-2/greedy.csv" ] || fail "no greedy curve for $a"
done
grep -q "composite_state=1" "$tmp/out/harder/with-composite-state/q/seed-1/run.txt" || fail "q + state"
grep -q "alpha_final=0.01" "$tmp/out/harder/learners/q/seed-1/run.txt" || fail "q's configuration 0"
grep -q "gate_lr=0.05" "$tmp/out/harder/learners/cq-l/seed-1/run.txt" || fail "cq-l's configuration 0"
grep -q '^| harder | [-+][0-9]' "$tmp/first.txt" || fail "no verdict row for harder: $(cat "$tmp/first.txt")"
grep -q '^| composite | not run yet' "$tmp/first.txt" || fail "composite should be 'not run yet'"
grep -q 'not yet (1 of 7 tables)' "$tmp/first.txt" || fail "overall: $(cat "$tmp/first.txt")"
cp "$tmp/out/harder/learners/comparisons.csv" "$tmp/kept.csv"
"$src/tools/composite_test.sh" >"$tmp/second.txt" 2>&1 || fail "second run: $(cat "$tmp/second.txt")"
grep -q '(0 to do)' "$tmp/out/harder/learners.log" || fail "the second run did not resume a finished folder"
cmp -s "$tmp/kept.csv" "$tmp/out/harder/learners/comparisons.csv" || fail "the second run changed the results"
echo "composite_test_script: ok"
