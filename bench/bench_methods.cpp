// The four methods side by side on every shipped problem (problems/*.json)
// and on the binding instances with N <= 8 (bench_instances.hpp): each is
// solve() as a user calls it, timed by the result's own `seconds` (model,
// sets or subspaces, method, growing; not the certificates). Counter
// min_length (after growing, so the methods' shortest regions compare).
//
//   methods/<method>/shipped/<problem file>  and  methods/<method>/<family>/N=<n>
//
//   bench_methods [--benchmark_... options]

#include <algorithm>
#include <exception>
#include <filesystem>

#include "fcregions/solve.hpp"

#include "bench_instances.hpp"
#include "bench_run.hpp"

using namespace fcregions;
namespace fs = std::filesystem;

namespace {

constexpr std::size_t kMaxFingers = 8;  // the paper's methods grow as N^4 and more

void register_benchmarks() {
  std::vector<std::pair<std::string, Problem>> cases;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(fs::path(FCREGIONS_SOURCE_DIR) / "problems"))
    if (e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const fs::path& f : files) cases.emplace_back("shipped/" + f.stem().string(), load_problem(f.string()));
  for (bench::Instance& in : bench::binding_instances())
    if (in.fingers <= kMaxFingers) cases.emplace_back(in.tag(), std::move(in.problem));
  for (const auto& [tag, problem] : cases)
    for (Method m : kAllMethods) {
      const Result first = solve(problem, m);
      bench::repeat(benchmark::RegisterBenchmark(("methods/" + to_string(m) + "/" + tag).c_str(),
                                                 [p = problem, m, z = first.min_length()](benchmark::State& s) {
                                                   for (auto _ : s) s.SetIterationTime(solve(p, m).seconds);
                                                   s.counters["min_length"] = z;
                                                 })
                        ->UseManualTime(),
                    first.seconds);
    }
}

}  // namespace

int main(int argc, char** argv) { return bench::run_benchmarks(argc, argv, register_benchmarks); }
