#pragma once
// How every benchmark program runs its benchmarks: repetitions, so that
// bench_report.py takes medians on a machine others share, and the main().

#include <benchmark/benchmark.h>

#include <cstdio>
#include <exception>

namespace fcregions::bench {

// Repetitions of a benchmark whose single call takes about `seconds`:
// 5 of at least 0.1 s each for quick calls, 3 single calls for slow ones
// (seconds and up), only the aggregates reported.
inline benchmark::internal::Benchmark* repeat(benchmark::internal::Benchmark* b, double seconds) {
  constexpr double kSlow = 0.3;  // a call this long runs once per repetition
  if (seconds > kSlow) b->Iterations(1)->Repetitions(3);
  else b->MinTime(0.1)->Repetitions(5);
  return b->ReportAggregatesOnly(true);
}

// main() of every bench program: registers its benchmarks (which may throw,
// e.g. when an instance does not bind) and runs them; an exception is one
// line on stderr and exit status 1.
inline int run_benchmarks(int argc, char** argv, void (*register_benchmarks)()) {
  try {
    register_benchmarks();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", argv[0], e.what());
    return 1;
  }
}

}  // namespace fcregions::bench
