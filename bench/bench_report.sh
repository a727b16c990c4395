#!/usr/bin/env bash
# Builds fcregions (Release) with its benchmarks in build-bench/, runs every
# bench program on the instances of problems/bench/ (medians of repetitions),
# writes bench/RESULTS.md and prints the README's benchmark table on stdout.
# RESULTS.md names the commit, the machine (lscpu), the compiler and the
# load average while the programs ran (sampled every 5 s): the machine may
# be shared, so it reports medians, and ratios measured in this one run.
#
# Usage: bench/bench_report.sh        (refuses to run on a dirty tree: the
#                                      commit it names must be what ran)
#        bench/bench_report.sh DIR    (only the report, from the JSON of a
#                                      run kept in DIR)
# Needs: cmake, g++, libbenchmark-dev, libqhull-dev, python3.
# The JSON of the last run stays in build-bench/results/.
set -euo pipefail
cd "$(dirname "$0")/.."

build=build-bench
runs=${1:-}
if [ -z "$runs" ]; then
  if [ -n "$(git status --porcelain)" ]; then
    echo "bench_report.sh: the working tree has changes; commit them (or run it on a clean checkout):" >&2
    git status --short >&2
    exit 2
  fi
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DFCREGIONS_BUILD_BENCH=ON -DFCREGIONS_BUILD_TESTS=OFF \
    -DFCREGIONS_PYTHON=OFF >/dev/null
  cmake --build "$build" -j "$(nproc)" >/dev/null
  runs=$build/results
  rm -rf "$runs" && mkdir -p "$runs"
  {
    echo "commit $(git rev-parse HEAD) $(git describe --always --dirty)"
    echo "cpu $(lscpu | sed -n 's/^Model name: *//p' | head -n 1)"
    echo "cores $(nproc)"
    echo "compiler $(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$build/CMakeCache.txt") $("$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$build/CMakeCache.txt")" --version | head -n 1)"
    echo "kernel $(uname -sr)"
    echo "start $(date -u +%Y-%m-%dT%H:%M:%SZ)"
  } >"$runs/machine.txt"
  # The 1-minute load average every 5 s while the programs run.
  . bench/bench_load.sh
  start_load_sampler "$runs/load.txt"
  for name in bench_global bench_closure bench_baseline bench_subspaces bench_methods bench_quality bench_library; do
    echo "running $name ..." >&2
    echo "$name $(date +%s)" >>"$runs/programs.txt"
    "$build/bench/$name" --benchmark_out="$runs/$name.json" --benchmark_out_format=json >"$runs/$name.log" 2>&1 ||
      { cat "$runs/$name.log" >&2; exit 1; }
  done
  echo "end $(date +%s)" >>"$runs/programs.txt"
  echo "end $(date -u +%Y-%m-%dT%H:%M:%SZ)" >>"$runs/machine.txt"
fi
/usr/bin/python3 bench/bench_report.py "$runs" bench/RESULTS.md
