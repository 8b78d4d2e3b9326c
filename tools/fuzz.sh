#!/usr/bin/env bash
# Builds the libFuzzer harnesses (tests/fuzz) with clang++ and -fsanitize=fuzzer,address,
# undefined into build/fuzz, then runs each for SECONDS seconds (default 60), one at a time,
# under `nice`. Exits non-zero if any harness finds a crash, a leak, a timeout or a property
# failure; the input that did it is left in build/fuzz/findings/<target>/ (crash-*, leak-*,
# timeout-*, oom-*). Keep it: copy it to tests/fuzz/regress/<target>/ once the bug is fixed.
#
#   tools/fuzz.sh [SECONDS] [TARGET...]      TARGET: table, agent, scores (default: all)
#   FUZZ_JOBS=2 tools/fuzz.sh 600            two harnesses at a time (the machine has 2 cores)
#
# Each run starts from the seed corpus in tests/fuzz/corpus/<target>/ (and tables/*.toml for
# the table harness) plus what earlier runs
# found (build/fuzz/corpus/<target>/, kept between runs); the last lines of each log
# (build/fuzz/<target>.log) give the executions done and the coverage reached.
set -euo pipefail
cd "$(dirname "$0")/.."

seconds="${1:-60}"
[ $# -gt 0 ] && shift
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(table agent scores)
jobs="${FUZZ_JOBS:-1}"
build=build/fuzz

cxx="${FUZZ_CXX:-}"
if [ -z "$cxx" ]; then
  for c in clang++ clang++-14; do command -v "$c" >/dev/null && { cxx="$c"; break; }; done
fi
[ -n "$cxx" ] || { echo "fuzz.sh: clang++ not found (apt-get install clang libclang-rt-14-dev)" >&2; exit 2; }

cmake -S . -B "$build" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DPINBALL_FUZZ=ON -DPINBALL_BUILD_TESTS=OFF -DPINBALL_BUILD_BENCH=OFF >/dev/null
nice cmake --build "$build" -j "$(nproc 2>/dev/null || echo 2)" --target fuzz_table fuzz_agent fuzz_scores

run_one() {
  local t="$1"
  local corpus="$build/corpus/$t" findings="$build/findings/$t"
  mkdir -p "$corpus" "$findings"
  # -rss_limit_mb: a run must stay well inside a shared 2-core machine's memory; -timeout: an
  # input that takes more than 10 s is a hang. Leaks are findings too (ASan's LeakSanitizer).
  local seeds=("tests/fuzz/corpus/$t")
  [ "$t" = table ] && seeds+=(tables)  # the shipped tables seed the table fuzzer
  if nice "$build/tests/fuzz/fuzz_$t" "$corpus" "${seeds[@]}" \
      -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 -max_len=65536 \
      -print_final_stats=1 -artifact_prefix="$findings/" >"$build/$t.log" 2>&1; then
    echo "fuzz $t: ok: $(grep -E '^stat::number_of_executed_units' "$build/$t.log" | awk '{print $2}') executions in ${seconds}s, $(grep -oE 'cov: [0-9]+' "$build/$t.log" | tail -1)"
  else
    echo "fuzz $t: FAILED (see $build/$t.log; input in $findings/)" >&2
    grep -E 'ERROR|SUMMARY|FuzzFailure|what\(\)|terminate' "$build/$t.log" | head -5 >&2
    return 1
  fi
}

status=0
# In batches of $jobs harnesses at a time.
for ((i = 0; i < ${#targets[@]}; i += jobs)); do
  pids=()
  for t in "${targets[@]:i:jobs}"; do
    run_one "$t" &
    pids+=($!)
  done
  for p in "${pids[@]}"; do wait "$p" || status=1; done
done
exit "$status"
