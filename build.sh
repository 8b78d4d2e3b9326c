#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
# One entry point for newcomers and CI. Installs what is missing (Debian 12, as root or with
# sudo; clang and its runtime are for the fuzzers, tools/fuzz.sh; GNU parallel for the test of
# `experiment --dry-run`; help2man for the man page, docs/install.md), builds the optimised
# preset, then:
#   ./build.sh run [ARGS]   runs pinball with ARGS (default: the main job)
#   ./build.sh test         runs the whole test suite (starts Xvfb if there is no display)
#   ./build.sh bench        runs the Google Benchmark suite
set -euo pipefail
cd "$(dirname "$0")"

packages=(cmake make g++ libx11-dev libxext-dev libxtst-dev libeigen3-dev libgtest-dev libgmock-dev
          libbenchmark-dev libtomlplusplus-dev libcli11-dev libcairo2-dev pkg-config
          fonts-dejavu-core xvfb xauth clang libclang-rt-14-dev libasound2-dev
          python3-dev pybind11-dev python3-numpy python3-pytest parallel
          python3-venv python3-pip python3-setuptools python3-wheel help2man)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "build.sh: installing missing packages: ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

jobs=$(nproc 2>/dev/null || echo 2)
# PINBALL_WERROR=1 (CI) builds with warnings as errors; the setting stays in the build's cache.
cmake --preset default ${PINBALL_WERROR:+-DPINBALL_WERROR=ON} >/dev/null
cmake --build --preset default -j "$jobs"

mode="${1:-run}"
[ $# -gt 0 ] && shift
case "$mode" in
  run)
    exec build/default/pinball "$@"
    ;;
  test)
    xvfb_pid=""
    if [ -z "${DISPLAY:-}" ] && command -v Xvfb >/dev/null; then
      # The X11 tests need a display: give them a private virtual one.
      for n in $(seq 90 120); do
        [ -e "/tmp/.X11-unix/X$n" ] || [ -e "/tmp/.X$n-lock" ] || break
      done
      Xvfb ":$n" -screen 0 1280x1024x24 -nolisten tcp -noreset >/dev/null 2>&1 &
      xvfb_pid=$!
      export DISPLAY=":$n"
      trap '[ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2>/dev/null || true' EXIT
      sleep 0.5
    fi
    ctest --preset default -j "$jobs"
    ;;
  bench)
    build/default/bench/pinball_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only "$@"
    ;;
  *)
    echo "usage: ./build.sh [run [ARGS] | test | bench]" >&2
    exit 2
    ;;
esac
