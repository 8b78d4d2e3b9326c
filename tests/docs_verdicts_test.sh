#!/bin/sh
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
# docs/results.md's table of the composite test's verdicts is what tools/composite_verdicts.py
# gives from the committed figure data (docs/figures/data/ct-*-learners/comparisons.csv):
# the block between the markers must equal the tool's output, line for line.
#   docs_verdicts_test.sh REPO
set -eu
repo=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
/usr/bin/python3 "$repo/tools/composite_verdicts.py" --data "$repo/docs/figures/data" >"$tmp/want.md"
sed -n '/^<!-- composite_verdicts.py --data -->$/,/^<!-- \/composite_verdicts.py -->$/p' \
  "$repo/docs/results.md" | sed '1d;$d' >"$tmp/have.md"
[ -s "$tmp/have.md" ] || { echo "docs_verdicts_test: no verdicts block in docs/results.md" >&2; exit 1; }
if ! diff -u "$tmp/have.md" "$tmp/want.md" >&2; then
  echo "docs_verdicts_test: docs/results.md's verdicts differ from the committed data's (- docs, + data)" >&2
  exit 1
fi
echo "docs_verdicts_test: ok"
