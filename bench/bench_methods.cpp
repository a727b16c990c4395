// The paper's three methods side by side: heuristic (Algorithm 2 with its
// default choices), optimize (NLopt over those choices) and lp (GLPK on
// every subspace), on every shipped problem and on fingers on distinct edges
// of a regular N-gon (N = 3, 4, 6, 8; friction 0.5, and frictionless for
// N >= 4). Each is solve() as a user calls it, timed by the result's own
// `seconds` (model, subspaces, method, growing; not the certificates).
// Google Benchmark runs 5 repetitions of each; one table of the medians and
// of each method's time over lp's follows.
//
//   bench_methods [--benchmark_... options]

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>

#include "fcregions/solve.hpp"

#include "bench_problems.hpp"

using namespace fcregions;
namespace fs = std::filesystem;

namespace {

const Method kMethods[] = {Method::heuristic, Method::optimize, Method::lp};

struct Case {
  std::string name;
  Problem problem;
};

std::vector<Case> cases() {
  std::vector<Case> out;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(fs::path(FCREGIONS_SOURCE_DIR) / "problems"))
    if (e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const fs::path& f : files) out.push_back({f.stem().string(), load_problem(f.string())});
  for (std::size_t n : {3, 4, 6, 8}) {
    out.push_back({"regular N=" + std::to_string(n) + " mu=0.5", bench::regular_problem(n, 0.5)});
    if (n >= 4) out.push_back({"regular N=" + std::to_string(n) + " frictionless", bench::regular_problem(n, 0.0)});
  }
  return out;
}

std::map<std::string, std::pair<std::string, Method>> keys;  // benchmark name -> (case, method)
std::map<std::pair<std::string, Method>, double> medians;     // seconds
std::map<std::pair<std::string, Method>, double> lengths;     // shortest region before growing

class Collector : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs)
      if (r.aggregate_name == "median")  // in the run's time unit
        medians[keys.at(r.run_name.function_name)] = r.GetAdjustedRealTime() / benchmark::GetTimeUnitMultiplier(r.time_unit);
    ConsoleReporter::ReportRuns(runs);
  }
};

void print_table(const std::vector<Case>& all) {
  std::printf("\nmedians [us] (shortest region before growing); ratio = method / lp\n");
  std::printf("%-36s %22s %22s %22s %9s %9s\n", "problem", "heuristic", "optimize", "lp", "heur/lp", "opt/lp");
  for (const Case& c : all) {
    std::printf("%-36s", c.name.c_str());
    for (Method m : kMethods) {
      const double len = lengths[{c.name, m}];
      std::printf(" %10.1f (%9.4g)", medians[{c.name, m}] * 1e6, len);
    }
    const double lp = medians[{c.name, Method::lp}];
    std::printf(" %9.2f %9.2f\n", medians[{c.name, Method::heuristic}] / lp, medians[{c.name, Method::optimize}] / lp);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<Case> all = cases();
  for (const Case& c : all)
    for (Method m : kMethods) {
      const std::string name = to_string(m) + "/" + c.name;
      keys[name] = {c.name, m};
      const Result r = solve(c.problem, m);
      lengths[{c.name, m}] = r.status == Status::found ? r.details.value("subspace_min_length", 0.0) : 0.0;
      const Problem p = c.problem;
      benchmark::RegisterBenchmark(name.c_str(),
                                   [p, m](benchmark::State& state) {
                                     for (auto _ : state) state.SetIterationTime(solve(p, m).seconds);
                                   })
          ->UseManualTime()
          ->Unit(benchmark::kMicrosecond)
          ->Repetitions(5)
          ->ReportAggregatesOnly(true)
          ->MinTime(0.05);
    }
  benchmark::Initialize(&argc, argv);
  Collector collector;
  benchmark::RunSpecifiedBenchmarks(&collector);
  if (medians.size() == keys.size()) print_table(all);
  benchmark::Shutdown();
}
