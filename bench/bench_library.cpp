// The grasp library of problems/bench/object-24gon.json (a regular 24-gon,
// mu = 0.3): every assignment of 4 interchangeable fingers to its edges,
// solved by the default method (global, with both certificates), on one
// and on two threads. Wall time (the threads' CPU time is not the caller's).
//
//   library/object-24gon/jobs=<J>  counters assignments, with_regions
//
//   bench_library [--benchmark_... options]

#include <exception>

#include "fcregions/library.hpp"

#include "bench_instances.hpp"
#include "bench_run.hpp"

using namespace fcregions;

namespace {

constexpr std::size_t kFingers = 4;

void register_benchmarks() {
  const Problem object = load_object(bench::bench_problem_path("object-24gon"));
  const std::vector<Assignment> all = edge_assignments(object.polygon.size(), kFingers);
  for (unsigned jobs : {1u, 2u})
    benchmark::RegisterBenchmark(("library/object-24gon/jobs=" + std::to_string(jobs)).c_str(),
                                 [object, all, jobs](benchmark::State& s) {
                                   std::size_t found = 0;
                                   LibraryOptions options;
                                   options.jobs = jobs;
                                   for (auto _ : s) {
                                     found = 0;
                                     for (const LibraryEntry& e : solve_library(object, all, options))
                                       found += e.result.status == Status::found;
                                   }
                                   s.counters["assignments"] = static_cast<double>(all.size());
                                   s.counters["with_regions"] = static_cast<double>(found);
                                 })
        ->UseRealTime()
        ->Iterations(1)
        ->Repetitions(3)
        ->ReportAggregatesOnly(true);
}

}  // namespace

int main(int argc, char** argv) { return bench::run_benchmarks(argc, argv, register_benchmarks); }
