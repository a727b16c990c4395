// Algorithm 1 (docs/subspaces.md) against the enumeration of every 4-subset
// of primitive forces, for N = 4, 8, 16, 32, 64 fingers, frictionless and
// with friction. Runs Google Benchmark (5 repetitions of each, medians),
// then prints one table: median CPU time (steadier than wall time on a
// shared machine), number of subspaces, and the scaling
// exponents fitted by least squares to log(time) and log(count) against
// log(N) over N = 16..64 (smaller N is dominated by fixed costs).
//
//   bench_subspaces [--benchmark_... options]

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>

#include "fcregions/subspaces.hpp"

#include "bench_problems.hpp"

using namespace fcregions;

namespace {

const std::size_t kFingers[] = {4, 8, 16, 32, 64};
constexpr std::size_t kFitFrom = 16;
constexpr double kFriction = 0.3;

struct Key {
  std::string method;
  bool friction;
  std::size_t fingers;
  bool operator<(const Key& o) const {
    return std::tie(method, friction, fingers) < std::tie(o.method, o.friction, o.fingers);
  }
};

struct Median {
  double ms = 0;
  double subspaces = 0;
};

std::map<std::string, Key> keys;  // benchmark name -> what it measures
std::map<Key, Median> medians;

// Captures the median aggregates while printing the usual report.
class Collector : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs)
      if (r.aggregate_name == "median")
        medians[keys.at(r.run_name.function_name)] = {r.GetAdjustedCPUTime(), r.counters.at("subspaces").value};
    ConsoleReporter::ReportRuns(runs);
  }
};

// Least-squares slope of log(y) against log(N) over N >= kFitFrom.
double exponent(const std::string& method, bool friction, double Median::*field) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0, n = 0;
  for (std::size_t N : kFingers) {
    if (N < kFitFrom) continue;
    const double x = std::log(double(N)), y = std::log(medians[{method, friction, N}].*field);
    sx += x, sy += y, sxx += x * x, sxy += x * y, n += 1;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

void print_table() {
  std::printf("\nmedian CPU time\n%-13s %4s %6s %12s %16s %16s %8s\n", "", "N", "forces", "subspaces", "algorithm1 [ms]",
              "enumeration [ms]", "speedup");
  for (bool friction : {false, true}) {
    for (std::size_t N : kFingers) {
      const Median a = medians[{"algorithm1", friction, N}], e = medians[{"enumeration", friction, N}];
      std::printf("%-13s %4zu %6zu %12.0f %16.3f %16.3f %8.1f\n", friction ? "friction 0.3" : "frictionless", N,
                  friction ? 2 * N : N, a.subspaces, a.ms, e.ms, e.ms / a.ms);
    }
    std::printf("%-13s fitted exponent over N = %zu..64: subspaces N^%.2f, algorithm1 N^%.2f, enumeration N^%.2f\n",
                friction ? "friction 0.3" : "frictionless", kFitFrom, exponent("algorithm1", friction, &Median::subspaces),
                exponent("algorithm1", friction, &Median::ms), exponent("enumeration", friction, &Median::ms));
  }
}

}  // namespace

int main(int argc, char** argv) {
  for (const auto& [method, search] :
       {std::pair{"algorithm1", SubspaceSearch::algorithm1}, std::pair{"enumeration", SubspaceSearch::enumeration}})
    for (bool friction : {false, true})
      for (std::size_t N : kFingers) {
        const std::string name =
            std::string(method) + (friction ? "/friction" : "/frictionless") + "/N=" + std::to_string(N);
        keys[name] = {method, friction, N};
        const GraspModel model = build_grasp_model(bench::irregular_problem(N, friction ? kFriction : 0.0, 12));
        benchmark::RegisterBenchmark(name.c_str(), [model, search = search](benchmark::State& state) {
          std::size_t count = 0;
          for (auto _ : state) {
            count = 0;
            for_each_fc_subspace(model, [&](const Subspace&) { ++count; }, search);
            benchmark::DoNotOptimize(count);
          }
          state.counters["subspaces"] = static_cast<double>(count);
        })
            ->Unit(benchmark::kMillisecond)
            ->Repetitions(5)
            ->ReportAggregatesOnly(true);
      }
  benchmark::Initialize(&argc, argv);
  Collector collector;
  benchmark::RunSpecifiedBenchmarks(&collector);
  if (medians.size() == keys.size()) print_table();
  benchmark::Shutdown();
}
