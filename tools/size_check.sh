#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
# The size limits of docs/architecture.md: no file in src/ over 900 lines, no function in src/
# over 90 lines (clang-tidy's readability-function-size, on a configure-only build folder with
# one compile command per file). Prints each breach; exits 1 if there is any.
#   tools/size_check.sh
set -euo pipefail
cd "$(dirname "$0")/.."
status=0
while read -r n f; do
  [ "$f" = total ] && continue
  if [ "$n" -gt 900 ]; then echo "$f: $n lines (the limit is 900)"; status=1; fi
done < <(find src -name '*.cpp' -o -name '*.hpp' | sort | xargs wc -l)
dir=build/size-check
cmake -S . -B "$dir" -DPINBALL_UNITY=OFF -DCMAKE_DISABLE_PRECOMPILE_HEADERS=ON \
  -DCMAKE_EXPORT_COMPILE_COMMANDS=ON >/dev/null
long=$(find src -name '*.cpp' | sort | xargs -P "$(nproc)" -n 4 clang-tidy -p "$dir" --quiet \
  --checks='-*,readability-function-size' \
  --config='{CheckOptions: [{key: readability-function-size.LineThreshold, value: 90}]}' \
  2>/dev/null | grep 'exceeds recommended size' | sed "s|$PWD/||" || true)
if [ -n "$long" ]; then echo "$long"; status=1; fi
[ "$status" -eq 0 ] && echo "size check: ok (files <= 900 lines, functions <= 90 lines in src/)"
exit "$status"
