#!/usr/bin/env bash
# Issue 31's "q > 0 against q = 0": runs only the threshold benchmarks of
# bench_quality (global at q = 0, half the centre epsilon, 0.02 and 0.05 on
# the binding instances with N = 4, 8, 12; one run, medians) and rewrites
# the section "q > 0 against q = 0 (issue 31)" of bench/RESULTS.md by the
# code bench/bench_report.sh's full report writes it with
# (bench_report.py --threshold), the rest of the file as it is.
#
# Usage: bench/bench_threshold.sh [BUILD]   (BUILD: a build directory
#        configured with -DFCREGIONS_BUILD_BENCH=ON; default build-bench,
#        built here if its bench_quality is missing)
# The JSON of the run stays in BUILD/results-threshold/.
set -euo pipefail
cd "$(dirname "$0")/.."

build=${1:-build-bench}
if [ ! -x "$build/bench/bench_quality" ]; then
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DFCREGIONS_BUILD_BENCH=ON -DFCREGIONS_BUILD_TESTS=OFF \
    -DFCREGIONS_PYTHON=OFF >/dev/null
  cmake --build "$build" -j "$(nproc)" --target bench_quality >/dev/null
fi
runs=$build/results-threshold
rm -rf "$runs" && mkdir -p "$runs"
{
  echo "commit $(git rev-parse HEAD) $(git describe --always --dirty)"
  echo "cores $(nproc)"
  echo "start $(date -u +%Y-%m-%dT%H:%M:%SZ)"
} >"$runs/machine.txt"
. bench/bench_load.sh
start_load_sampler "$runs/load.txt"
echo "bench_quality $(date +%s)" >"$runs/programs.txt"
"$build/bench/bench_quality" --benchmark_filter='^threshold/' --benchmark_out="$runs/bench_quality.json" \
  --benchmark_out_format=json >"$runs/bench_quality.log" 2>&1 || { cat "$runs/bench_quality.log" >&2; exit 1; }
echo "end $(date +%s)" >>"$runs/programs.txt"
echo "end $(date -u +%Y-%m-%dT%H:%M:%SZ)" >>"$runs/machine.txt"
/usr/bin/python3 bench/bench_report.py --threshold "$runs" bench/RESULTS.md
