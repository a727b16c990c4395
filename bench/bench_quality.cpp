// The Ferrari-Canny quality (quality.hpp) against qhull (the hull the grasp
// planners build, tests/support/wrench_hull.hpp), on the binding instances
// with N = 4, 8, 16:
//   quality_grasp/fcregions/<instance>   epsilon of one FC grasp (the centre
//                                        of global's regions)
//   quality_grasp/qhull/<instance>       the same by qhull
//   quality_box/fcregions/<instance>     the worst epsilon over a box (the
//                                        middle halves of global's regions):
//                                        two hemisphere minima
//   quality_box/qhull/<instance>         the same as the minimum of qhull's
//                                        epsilon over the box's 2^N corners
//   threshold/q=0/<instance>             solve(problem, global), N = 4, 8, 12
//   threshold/q=half/<instance>          the same with min_quality q half the
//                                        epsilon of the centre grasp above
//   threshold/q=0.02/<instance>,         the same at the fixed thresholds of
//   threshold/q=0.05/<instance>          kFixedThresholds (issue 31: q > 0
//                                        against q = 0, same run)
// Counters: epsilon (both must agree), primitives P; for threshold:
// found (0: none at that q), min_length, upper (global's proven bound;
// q = 0: the optimum itself), optimal (1: the bracket closed,
// threshold.regions "optimal"), q.

#include <benchmark/benchmark.h>

#include <memory>
#include <sstream>

#include "bench_instances.hpp"
#include "bench_run.hpp"
#include "closure/closure_model.hpp"
#include "quality/quality.hpp"
#include "fcregions/solve.hpp"
#include "support/wrench_hull.hpp"

using namespace fcregions;
using bench::Instance;

namespace {

double qhull_epsilon(const GraspModel& model, double rho, const std::vector<double>& t) {
  return std::max(0.0, test::hull_quality(quality_wrenches(model, rho, t)));
}

double qhull_box_epsilon(const GraspModel& model, double rho, const std::vector<Interval>& box) {
  double e = INFINITY;
  std::vector<double> t(box.size());
  for (std::size_t mask = 0; mask < (std::size_t{1} << box.size()); ++mask) {
    for (std::size_t i = 0; i < box.size(); ++i) t[i] = mask >> i & 1 ? box[i].hi : box[i].lo;
    e = std::min(e, qhull_epsilon(model, rho, t));
  }
  return e;
}

// The thresholds every instance is also solved at besides q = 0 and half
// its centre grasp's epsilon (issue 31 asks for 0.02 and 0.05).
constexpr double kFixedThresholds[] = {0.02, 0.05};

// global with and without a threshold, timed by the result's own `seconds`
// like bench_global. `label` names q in the benchmark (0, half, 0.02, ...).
// With `must_find`, an instance where global finds no certified regions is
// an error; otherwise (a fixed q the instance may not reach) it is measured
// as it is, with found = 0.
void register_threshold(const Instance& in, double q, const std::string& label, bool must_find) {
  Problem p = in.problem;
  p.min_quality = q;
  const Result first = solve(p, Method::global);
  const bool found = first.status == Status::found && first.certified;
  if (must_find && !found)
    throw std::runtime_error(in.tag() + ": global found no certified regions at q = " + std::to_string(q));
  const bool optimal = q == 0 ? found : first.threshold && first.threshold->made == ThresholdRegions::Made::optimal;
  const std::string name = "threshold/q=" + label + "/" + in.tag();
  bench::repeat(benchmark::RegisterBenchmark(name.c_str(),
                                             [p, q, first, found, optimal](benchmark::State& s) {
                                               for (auto _ : s) s.SetIterationTime(solve(p, Method::global).seconds);
                                               s.counters["found"] = found;
                                               s.counters["min_length"] = found ? first.min_length() : 0;
                                               s.counters["upper"] = first.bounds ? first.bounds->upper
                                                                     : found       ? first.min_length()
                                                                                   : 0;
                                               s.counters["optimal"] = optimal;
                                               s.counters["q"] = q;
                                             })
                    ->UseManualTime(),
                first.seconds);
}

void register_benchmarks() {
  for (const Instance& in : bench::binding_instances({4, 8, 12})) {
    const Result global = solve(in.problem, Method::global);
    std::vector<double> centre;
    for (const Region& r : global.regions) centre.push_back((r.s.lo + r.s.hi) / 2);
    const double eps = grasp_quality(build_grasp_model(in.problem), torque_scale(in.problem), centre).epsilon;
    register_threshold(in, 0.0, "0", true);
    register_threshold(in, eps / 2, "half", true);
    for (const double q : kFixedThresholds) {
      std::ostringstream label;
      label << q;
      register_threshold(in, q, label.str(), false);
    }
  }
  for (const Instance& in : bench::binding_instances({4, 8, 16})) {
    const Result global = solve(in.problem, Method::global);
    bench::require_binding(in, global);
    const auto closure = std::make_shared<const ClosureModel>(build_grasp_model(in.problem));
    const GraspModel& model = closure->model();
    const double rho = torque_scale(in.problem), primitives = static_cast<double>(model.primitives.size());
    std::vector<Interval> box;
    std::vector<double> centre;
    for (const Region& r : global.regions) {
      const double mid = (r.s.lo + r.s.hi) / 2, quarter = r.s.length() / 4;
      box.push_back({mid - quarter, mid + quarter});
      centre.push_back(mid);
    }
    const double grasp_eps = grasp_quality(model, rho, centre).epsilon, box_eps = box_quality(*closure, rho, box).epsilon;
    auto add = [&](const std::string& name, double seconds, double epsilon, auto call) {
      bench::repeat(benchmark::RegisterBenchmark((name + "/" + in.tag()).c_str(),
                                                 [=](benchmark::State& s) {
                                                   for (auto _ : s) benchmark::DoNotOptimize(call());
                                                   s.counters["epsilon"] = epsilon;
                                                   s.counters["P"] = primitives;
                                                 }),
                    seconds);
    };
    add("quality_grasp/fcregions", 0, grasp_eps, [closure, rho, centre] {
      return grasp_quality(closure->model(), rho, centre).epsilon;
    });
    add("quality_grasp/qhull", 0, qhull_epsilon(model, rho, centre),
        [closure, rho, centre] { return qhull_epsilon(closure->model(), rho, centre); });
    add("quality_box/fcregions", 0, box_eps, [closure, rho, box] { return box_quality(*closure, rho, box).epsilon; });
    // 2^N hulls: about a second per call at N = 16.
    add("quality_box/qhull", in.fingers >= 16 ? 1.0 : 0, qhull_box_epsilon(model, rho, box),
        [closure, rho, box] { return qhull_box_epsilon(closure->model(), rho, box); });
  }
}

}  // namespace

int main(int argc, char** argv) { return bench::run_benchmarks(argc, argv, register_benchmarks); }
