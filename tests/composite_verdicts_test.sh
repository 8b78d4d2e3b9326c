#!/bin/sh
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
# tools/composite_verdicts.py applies the composite test's verdict rule (docs/results.md) to
# comparisons.csv files: made-up intervals on the 7 tables, and the verdicts they must give.
#   composite_verdicts_test.sh TOOL
set -eu
tool=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "composite_verdicts_test: $*" >&2; exit 1; }
# table SWITCHED_LO SWITCHED_HI CQL_LO CQL_HI: the two primary rows (a - q), as experiment writes them.
table() {
  mkdir -p "$tmp/r/$1/learners"
  {
    echo "a,b,scores,pairs,mean_a,mean_b,diff,diff_ci95_low,diff_ci95_high,p_a_better,p_ci95_low,p_ci95_high"
    echo "switched-q,q,eval,10,1,1,$(awk "BEGIN { print ($2 + $3) / 2 }"),$2,$3,0.5,0,1"
    echo "switched-q,q,held-out,10,1,1,9,8,10,1,1,1"
    echo "cq-l,q,eval,10,1,1,$(awk "BEGIN { print ($4 + $5) / 2 }"),$4,$5,0.5,0,1"
    echo "cq-l,switched-q,eval,10,1,1,9,8,10,1,1,1"
    echo "tile-q,q,eval,10,1,1,9,8,10,1,1,1"
  } >"$tmp/r/$1/learners/comparisons.csv"
}
run() { /usr/bin/python3 "$tool" "$tmp/r" >"$tmp/out.md" 2>"$tmp/err" || fail "exit $?: $(cat "$tmp/err")"; }
# switched-q: above 0 on 4 tables, never below; cq-l: below 0 on 4 (a held-out row of +9 must not count).
table composite 0.1 2 -3 -1
table harder 0.5 3 -2 -0.5
table sequential 1 4 -4 -2
table gen-1 0.2 1 -1 -0.1
table gen-2 -1 2 -1 1
table gen-3 -2 0.5 0.5 2
run
grep -q 'not yet (6 of 7 tables)' "$tmp/out.md" || fail "six tables: $(cat "$tmp/out.md")"
grep -q '^| gen-4 | not run yet' "$tmp/out.md" || fail "no 'not run yet' row"
table gen-4 -0.5 0.5 -0.5 0.5
run
grep -q "switched-q: beats q (established) on 4, q beats it (established) on 0: \*\*the paper's claim holds for switched-q\*\*" "$tmp/out.md" ||
  fail "switched-q: $(cat "$tmp/out.md")"
grep -q 'cq-l: beats q (established) on 1, q beats it (established) on 4: \*\*the claim fails for cq-l\*\*' "$tmp/out.md" ||
  fail "cq-l: $(cat "$tmp/out.md")"
grep -q '^| harder | +1.75 \[0.50, 3.00\], P = 0.50 | switched-q beats q: established | -1.25 \[-2.00, -0.50\], P = 0.50 | q beats cq-l: established |$' "$tmp/out.md" ||
  fail "harder's row: $(cat "$tmp/out.md")"
grep -q '^| gen-2 | +0.50 \[-1.00, 2.00\], P = 0.50 | not established |' "$tmp/out.md" || fail "gen-2's row"
# One loss is enough to deny "holds"; 4 wins and 1 loss is "not established".
table gen-4 -3 -1 -0.5 0.5
run
grep -q 'switched-q: beats q (established) on 4, q beats it (established) on 1: \*\*not established\*\*' "$tmp/out.md" ||
  fail "one loss: $(cat "$tmp/out.md")"
# An interval touching 0 is not established.
table gen-4 0 1 -0.5 0.5
run
grep -q '^| gen-4 | +0.50 \[0.00, 1.00\], P = 0.50 | not established |' "$tmp/out.md" || fail "[0, 1]: $(cat "$tmp/out.md")"
# A comparisons.csv without a primary row is an error, not a silent gap.
sed -i '/^cq-l,q,eval/d' "$tmp/r/gen-4/learners/comparisons.csv"
if /usr/bin/python3 "$tool" "$tmp/r" >/dev/null 2>"$tmp/err"; then fail "accepted a missing cq-l row"; fi
grep -q 'no eval row for cq-l - q' "$tmp/err" || fail "$(cat "$tmp/err")"
echo "composite_verdicts_test: ok"
