// Algorithm 1 (docs/subspaces.md) against the enumeration of every 4-subset
// of primitive forces, on the binding instances (bench_instances.hpp).
//
//   algorithm1/<family>/N=<n>   for_each_fc_subspace, SubspaceSearch::algorithm1
//   enumeration/<family>/N=<n>  the same by SubspaceSearch::enumeration, up to
//       N = 32 (at 64 friction fingers one enumeration takes 5 s and more)
//   (CPU time; counter subspaces, the number visited).
//
//   bench_subspaces [--benchmark_... options]

#include <chrono>
#include <exception>
#include <memory>

#include "subspaces/subspaces.hpp"

#include "bench_instances.hpp"
#include "bench_run.hpp"

using namespace fcregions;

namespace {

constexpr std::size_t kMaxEnumerated = 32;  // fingers

std::size_t count_subspaces(const GraspModel& model, SubspaceSearch search) {
  std::size_t count = 0;
  for_each_fc_subspace(model, [&](const Subspace&) { ++count; }, search);
  return count;
}

void register_benchmarks() {
  for (const bench::Instance& in : bench::binding_instances())
    for (const auto& [name, search] :
         {std::pair{"algorithm1", SubspaceSearch::algorithm1}, std::pair{"enumeration", SubspaceSearch::enumeration}}) {
      if (search == SubspaceSearch::enumeration && in.fingers > kMaxEnumerated) continue;
      const auto model = std::make_shared<const GraspModel>(build_grasp_model(in.problem));
      const auto start = std::chrono::steady_clock::now();
      const double count = static_cast<double>(count_subspaces(*model, search));
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      bench::repeat(benchmark::RegisterBenchmark((std::string(name) + "/" + in.tag()).c_str(),
                                                 [model, search = search, count](benchmark::State& s) {
                                                   for (auto _ : s) benchmark::DoNotOptimize(count_subspaces(*model, search));
                                                   s.counters["subspaces"] = count;
                                                 }),
                    seconds);
    }
}

}  // namespace

int main(int argc, char** argv) { return bench::run_benchmarks(argc, argv, register_benchmarks); }
