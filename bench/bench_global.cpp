// The fast FC test against the LP test, and the global method against lp,
// on fingers on distinct edges of a regular N-gon (N = 3, 4, 5, 6, 8, 12),
// frictionless and with friction 0.5. Runs Google Benchmark (5 repetitions
// of each, medians), then prints one table of the medians side by side.
//
//   fast / lp test: one grasp of a fixed set of 1024 random grasps, the
//     dependent sets precomputed (FastClosure built once);
//   global / lp:    solve() as a user calls it, timed by the result's own
//     `seconds` (model, dependent sets, method, growing; the two
//     certificates solve() runs afterwards are not part of it).
//
//   bench_global [--benchmark_... options]

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>

#include "fcregions/closure.hpp"
#include "fcregions/fast_closure.hpp"
#include "fcregions/solve.hpp"

#include "bench_problems.hpp"

using namespace fcregions;

namespace {

const std::size_t kFingers[] = {3, 4, 5, 6, 8, 12};
const double kFrictions[] = {0.0, 0.5};
const char* const kWhat[] = {"fast_test", "lp_test", "global", "lp"};

std::vector<std::vector<double>> random_grasps(const Problem& p) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<std::vector<double>> grasps(1024);
  for (auto& s : grasps)
    for (const Finger& f : p.fingers) s.push_back(unit(rng) * p.polygon.edge(f.edge).length);
  return grasps;
}

struct Key {
  std::string what;
  double friction;
  std::size_t fingers;
  bool operator<(const Key& o) const {
    return std::tie(what, friction, fingers) < std::tie(o.what, o.friction, o.fingers);
  }
};
std::map<std::string, Key> keys;  // benchmark name -> what it measures
std::map<Key, double> medians;    // seconds

class Collector : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs)
      if (r.aggregate_name == "median")
        medians[keys.at(r.run_name.function_name)] = r.GetAdjustedRealTime() / benchmark::GetTimeUnitMultiplier(r.time_unit);
    ConsoleReporter::ReportRuns(runs);
  }
};

void register_benchmark(const std::string& what, double mu, std::size_t n) {
  const std::string name = what + (mu == 0 ? "/frictionless" : "/friction") + "/N=" + std::to_string(n);
  keys[name] = {what, mu, n};
  const Problem p = bench::regular_problem(n, mu);
  benchmark::internal::Benchmark* b = nullptr;
  if (what == "fast_test" || what == "lp_test") {
    const bool fast = what == "fast_test";
    b = benchmark::RegisterBenchmark(name.c_str(), [p, fast](benchmark::State& state) {
      const GraspModel model = build_grasp_model(p);
      const FastClosure closure(model);
      const std::vector<std::vector<double>> grasps = random_grasps(p);
      std::size_t k = 0;
      for (auto _ : state) {
        const std::vector<double>& s = grasps[k++ % grasps.size()];
        benchmark::DoNotOptimize(fast ? closure.test(s) : test_grasp(model, s).closure);
      }
    });
  } else {
    const Method method = what == "global" ? Method::global : Method::lp;
    b = benchmark::RegisterBenchmark(name.c_str(), [p, method](benchmark::State& state) {
      for (auto _ : state) state.SetIterationTime(solve(p, method).seconds);
    });
    b->UseManualTime();
  }
  b->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true)->MinTime(0.2);
}

void print_table() {
  std::printf("\nmedians, fingers on distinct edges of a regular N-gon\n%-13s %4s %14s %12s %9s %12s %12s %9s\n", "",
              "N", "fast test [ns]", "LP test [us]", "speedup", "global [us]", "lp [us]", "speedup");
  for (double mu : kFrictions)
    for (std::size_t n : kFingers) {
      const double fast = medians[{"fast_test", mu, n}], test = medians[{"lp_test", mu, n}];
      const double global = medians[{"global", mu, n}], lp = medians[{"lp", mu, n}];
      std::printf("%-13s %4zu %14.1f %12.1f %9.0f %12.1f %12.1f %9.0f\n", mu == 0 ? "frictionless" : "friction 0.5", n,
                  fast * 1e9, test * 1e6, test / fast, global * 1e6, lp * 1e6, lp / global);
    }
}

}  // namespace

int main(int argc, char** argv) {
  for (const char* what : kWhat)
    for (double mu : kFrictions)
      for (std::size_t n : kFingers) register_benchmark(what, mu, n);
  benchmark::Initialize(&argc, argv);
  Collector collector;
  benchmark::RunSpecifiedBenchmarks(&collector);
  if (medians.size() == keys.size()) print_table();
  benchmark::Shutdown();
}
