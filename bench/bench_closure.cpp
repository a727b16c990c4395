// The exact force-closure tests and the box certificates on the binding
// instances (bench_instances.hpp), with the test grasp planners use instead.
//
//   fast_test/<class>/<family>/N=<n>   ClosureModel::test (dependent sets built
//       once), the mean over grasps of one class: `fc` grasps (it stops at
//       the first two sets that show it) or `not_fc` grasps (a full pass over
//       the sets: its worst case);
//   lp_test/<class>/...                grasp_verdict, the LP test (GLPK);
//   qhull_test/<class>/...             the hull test of GraspIt! and Dex-Net
//       (tests/support/wrench_hull.hpp: qhull, origin strictly inside); counter
//       agrees_with_lp, the share of the instance's grasps of both classes
//       on which it gives the LP's answer;
//   certificate_fast/<family>/N=<n>    ClosureModel::certify (two corners) and
//   certificate_lp/<family>/N=<n>      certify_box (GLPK over the box), on
//       global's regions, a box where force closure binds.
//
// Grasps: seeded, every finger uniform on its allowed interval, classified
// by the LP test (critical ones left out), up to kKeep of each class; when
// too few are not FC, more are drawn near the corner of the allowed box that
// ClosureModel::certify names as its counter-example (the allowed box is not
// independent on a binding instance).
//
//   bench_closure [--benchmark_... options]

#include <algorithm>
#include <exception>
#include <random>

#include "fcregions/closure.hpp"
#include "model/dependent_sets.hpp"
#include "closure/closure_model.hpp"
#include "fcregions/solve.hpp"

#include "bench_instances.hpp"
#include "bench_run.hpp"
#include "support/wrench_hull.hpp"

using namespace fcregions;
using bench::Instance;

namespace {

constexpr std::size_t kKeep = 64;    // grasps per class
constexpr std::size_t kDraws = 512;  // random grasps drawn per attempt
constexpr double kNearCorner = 0.1;  // of each allowed interval, next to the corner

using Grasp = std::vector<double>;

struct Grasps {
  std::vector<Grasp> fc, not_fc;
};

Grasps classified_grasps(const Instance& in, const GraspModel& model, const ClosureModel& closure) {
  std::vector<Interval> allowed;
  for (std::size_t i = 0; i < in.problem.fingers.size(); ++i) allowed.push_back(*in.problem.allowed(i));
  std::mt19937_64 rng(7);
  Grasps out;
  auto draw_from = [&](const std::vector<Interval>& box) {
    for (std::size_t k = 0; k < kDraws; ++k) {
      Grasp t;
      for (const Interval& iv : box) t.push_back(std::uniform_real_distribution<double>(iv.lo, iv.hi)(rng));
      const Closure c = grasp_verdict(model, t).closure;
      std::vector<Grasp>& into = c == Closure::fc ? out.fc : out.not_fc;
      if (c != Closure::critical && into.size() < kKeep) into.push_back(std::move(t));
    }
  };
  draw_from(allowed);
  if (out.not_fc.size() < kKeep) {
    const Grasp corner = closure.certify(allowed).counter_example;
    std::vector<Interval> near = allowed;
    for (std::size_t i = 0; i < near.size(); ++i) {
      const double w = kNearCorner * allowed[i].length();
      near[i] = {std::max(allowed[i].lo, corner[i] - w), std::min(allowed[i].hi, corner[i] + w)};
    }
    draw_from(near);
  }
  if (out.fc.empty() || out.not_fc.empty())
    throw std::runtime_error(in.tag() + ": found " + std::to_string(out.fc.size()) + " FC and " +
                             std::to_string(out.not_fc.size()) + " non-FC grasps");
  return out;
}

void register_benchmarks() {
  for (const Instance& in : bench::binding_instances()) {
    const Result global = solve(in.problem, Method::global);
    bench::require_binding(in, global);
    const auto model = std::make_shared<const GraspModel>(build_grasp_model(in.problem));
    const auto closure = std::make_shared<const ClosureModel>(*model);
    const Grasps grasps = classified_grasps(in, *model, *closure);
    double agree = 0;
    for (const auto* set : {&grasps.fc, &grasps.not_fc})
      for (const Grasp& t : *set) agree += test::hull_force_closure(*model, t) == (set == &grasps.fc);
    agree /= static_cast<double>(grasps.fc.size() + grasps.not_fc.size());
    const double sets = static_cast<double>(closure->set_count());
    for (const auto& [cls, grasp_list] : {std::pair{"fc", grasps.fc}, std::pair{"not_fc", grasps.not_fc}}) {
      const auto& list = grasp_list;  // a lambda cannot capture a structured binding before C++20 (clang refuses)
      const std::string tail = std::string(cls) + "/" + in.tag();
      const double count = static_cast<double>(list.size());
      bench::repeat(benchmark::RegisterBenchmark(("fast_test/" + tail).c_str(),
                                                 [closure, list, sets, count](benchmark::State& s) {
                                                   std::size_t k = 0;
                                                   for (auto _ : s)
                                                     benchmark::DoNotOptimize(closure->test(list[k++ % list.size()]));
                                                   s.counters["sets"] = sets;
                                                   s.counters["grasps"] = count;
                                                 }),
                    0);
      bench::repeat(benchmark::RegisterBenchmark(("lp_test/" + tail).c_str(),
                                                 [model, list](benchmark::State& s) {
                                                   std::size_t k = 0;
                                                   for (auto _ : s)
                                                     benchmark::DoNotOptimize(
                                                         grasp_verdict(*model, list[k++ % list.size()]).closure);
                                                 }),
                    0);
      bench::repeat(benchmark::RegisterBenchmark(("qhull_test/" + tail).c_str(),
                                                 [model, list, agree](benchmark::State& s) {
                                                   std::size_t k = 0;
                                                   for (auto _ : s)
                                                     benchmark::DoNotOptimize(
                                                         test::hull_force_closure(*model, list[k++ % list.size()]));
                                                   s.counters["agrees_with_lp"] = agree;
                                                 }),
                    0);
    }
    const std::vector<Interval> box = box_of(global.regions);
    bench::repeat(benchmark::RegisterBenchmark(("certificate_fast/" + in.tag()).c_str(),
                                               [closure, box](benchmark::State& s) {
                                                 for (auto _ : s) benchmark::DoNotOptimize(closure->certify(box).closure);
                                               }),
                  0);
    bench::repeat(benchmark::RegisterBenchmark(("certificate_lp/" + in.tag()).c_str(),
                                               [model, box](benchmark::State& s) {
                                                 for (auto _ : s) benchmark::DoNotOptimize(certify_box(*model, box).closure);
                                               }),
                  0);
  }
}

}  // namespace

int main(int argc, char** argv) { return bench::run_benchmarks(argc, argv, register_benchmarks); }
