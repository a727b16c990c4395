// The global method against lp on the binding instances (bench_instances.hpp),
// and where global's time goes.
//
//   global/<family>/N=<n>  solve(problem, global) as a user calls it, timed
//       by the result's own `seconds` (model, dependent sets, method,
//       growing; not the two certificates solve() runs afterwards). Asserts
//       that the instance binds; counters: min_length, shortest_allowed
//       (the shortest allowed interval), the search summary
//       of details.search (sets, pairs_solved, simplex_solves, edge_orders).
//   global_certified/<family>/N=<n>  the same call without the quality
//       (SolveOptions::quality false): the regions and their two
//       certificates, what a caller that does not ask for epsilon pays
//       (bench_global_peers.py's main column).
//   lp/<family>/N=<n>      the same for lp, at N = 4, 8, 12, 16, 32 where
//       lp does not refuse the problem (pipeline/size_limits.hpp); counter min_length.
//   phase_<step>/<family>/N=<n>  the steps of a global solve one by one,
//       through the public functions, at N = 16 and 32 and on the easy
//       instance (whole edges independent): model (build_grasp_model),
//       sets (the ClosureModel constructor: every minimal dependent set),
//       bounds (one PairLp: frame rows and per-set bounds), optimum
//       (global_optimum: bounds, their sorting and the pairs), grow
//       (grow_regions on the optimum's box).
//
//   bench_global [--benchmark_... options]

#include <algorithm>
#include <exception>
#include <limits>
#include <memory>

#include "model/dependent_sets.hpp"
#include "global/global.hpp"
#include "subspaces/grow.hpp"
#include "pipeline/size_limits.hpp"
#include "fcregions/solve.hpp"

#include "bench_instances.hpp"
#include "bench_run.hpp"

using namespace fcregions;
using bench::Instance;

namespace {

const std::vector<std::size_t> kLpSizes = {4, 8, 12, 16, 32};
const std::vector<std::size_t> kPhaseSizes = {16, 32};

double shortest_allowed(const Problem& p) {
  double shortest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.fingers.size(); ++i) shortest = std::min(shortest, p.allowed(i)->length());
  return shortest;
}

void register_solve(const Instance& in, Method method, const Result& first, SolveOptions options = {},
                    const std::string& what = "") {
  const std::string name = (what.empty() ? to_string(method) : what) + "/" + in.tag();
  bench::repeat(benchmark::RegisterBenchmark(name.c_str(),
                                             [p = in.problem, method, first, options](benchmark::State& s) {
                                               for (auto _ : s) s.SetIterationTime(solve(p, method, options).seconds);
                                               s.counters["min_length"] = first.min_length();
                                               s.counters["shortest_allowed"] = shortest_allowed(p);
                                               const auto* global = std::get_if<GlobalDetails>(&first.details);
                                               if (global && global->search) {
                                                 const GlobalSearch& search = *global->search;
                                                 s.counters["sets"] = search.sets;
                                                 s.counters["pairs_solved"] = search.pairs_solved;
                                                 s.counters["simplex_solves"] = search.simplex_solves;
                                                 s.counters["edge_orders"] = search.edge_orders;
                                               }
                                             })
                    ->UseManualTime(),
                first.seconds);
}

std::vector<Interval> allowed_intervals(const Problem& p) {
  std::vector<Interval> out;
  for (std::size_t i = 0; i < p.fingers.size(); ++i) out.push_back(*p.allowed(i));
  return out;
}

// The order global solves first (interchangeable fingers on one edge need
// no other): the first of same_edge_orders, none without shared edges.
EdgeOrder first_order(const Problem& p) {
  std::vector<std::size_t> edges;
  for (const Finger& f : p.fingers) edges.push_back(f.edge);
  return same_edge_orders(edges).front();
}

void register_phases(const Instance& in, const Result& global) {
  const Problem& p = in.problem;
  const GraspModel model = build_grasp_model(p);
  const std::vector<Interval> allowed = allowed_intervals(p);
  const std::vector<Interval> box = box_of(global.regions);
  auto add = [&](const std::string& step, auto body) {
    const std::string name = "phase_" + step + "/" + in.tag();
    bench::repeat(benchmark::RegisterBenchmark(name.c_str(), body), global.seconds);
  };
  add("model", [p](benchmark::State& s) {
    for (auto _ : s) benchmark::DoNotOptimize(build_grasp_model(p).primitives.data());
  });
  add("sets", [model](benchmark::State& s) {
    for (auto _ : s) benchmark::DoNotOptimize(ClosureModel(model).set_count());
  });
  const auto closure = std::make_shared<const ClosureModel>(model);
  add("bounds", [closure, allowed, order = first_order(p), gap = p.min_gap](benchmark::State& s) {
    for (auto _ : s) benchmark::DoNotOptimize(PairLp(*closure, allowed, order, gap).length_cap());
  });
  add("optimum", [closure, allowed, p](benchmark::State& s) {
    for (auto _ : s) benchmark::DoNotOptimize(global_optimum(p, *closure, allowed)->best.length);
  });
  add("grow", [closure, box, p](benchmark::State& s) {
    for (auto _ : s) benchmark::DoNotOptimize(grow_regions(p, *closure, box).data());
  });
}

void register_benchmarks() {
  for (const Instance& in : bench::binding_instances()) {
    const Result global = solve(in.problem, Method::global);
    bench::require_binding(in, global);
    register_solve(in, Method::global, global);
    register_solve(in, Method::global, global, SolveOptions{false}, "global_certified");
    if (std::find(kLpSizes.begin(), kLpSizes.end(), in.fingers) != kLpSizes.end() &&
        !size_limits::refusal(in.problem, Method::lp))
      register_solve(in, Method::lp, solve(in.problem, Method::lp));
    if (std::find(kPhaseSizes.begin(), kPhaseSizes.end(), in.fingers) != kPhaseSizes.end())
      register_phases(in, global);
  }
  const Instance easy{"easy-alternate-mu0.1", 64, load_problem(bench::bench_problem_path("easy-alternate-mu0.1-N64"))};
  const Result global = solve(easy.problem, Method::global);
  register_solve(easy, Method::global, global);
  register_phases(easy, global);
}

}  // namespace

int main(int argc, char** argv) { return bench::run_benchmarks(argc, argv, register_benchmarks); }
