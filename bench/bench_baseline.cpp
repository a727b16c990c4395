// What a user would pick instead of the global method, on the binding
// instances (bench_instances.hpp), timed and scored by the regions' minimum
// length and by certify_box (GLPK over the whole box). bench_global times
// global on the same instances in the same report run.
//
//   search_zones/centre/<family>/N=<n>  the search-zone method of Roa and
//       Suárez as icrcpp implements it (search_zones.hpp), from the
//       prototype grasp at the centre of global's regions (a prototype no
//       user has without global: the method's best case);
//   search_zones/random/<family>/N=<n>  the same from each of kPrototypes
//       random FC grasps (every finger uniform on its allowed interval,
//       fingers sharing an edge at least min_gap apart, FC by the hull
//       test), keeping the regions with the longest minimum: what a user
//       without a good prototype does. The time includes the drawing;
//       counters: prototypes (FC grasps found), draws (grasps drawn),
//       per_prototype (CPU seconds per search-zone run), certified_share
//       (of all the prototypes' regions, the share certify_box accepts);
//   grid/<family>/N=<n>  the naive contact-space baseline the paper improves
//       on: 16 positions per finger (cell centres), every grid grasp tested
//       with the fast exact test, the box of grid cells with the largest
//       minimum length whose grasps are all FC. 16^N tests: N = 4 only.
//   Counters of all: min_length, certified (1 when certify_box finds no
//   grasp in the regions that is not FC and they are within the
//   constraints), global_min_length (global's optimum on the instance).
//
//   bench_baseline [--benchmark_... options]

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <random>
#include <time.h>

#include "fcregions/closure.hpp"
#include "closure/closure_model.hpp"
#include "fcregions/solve.hpp"

#include "bench_instances.hpp"
#include "bench_run.hpp"
#include "search_zones.hpp"
#include "support/wrench_hull.hpp"
#include "constraints/constraints.hpp"

using namespace fcregions;
using bench::Instance;

namespace {

constexpr int kGrid = 16;                  // positions per finger of the grid baseline
constexpr std::size_t kGridFingers = 4;    // the only N it runs at
constexpr std::size_t kPrototypes = 200;   // random FC prototypes per search-zone run
constexpr std::size_t kMaxDraws = 20000;   // random grasps drawn to find them, at most
const bench::SearchZoneOptions kZones{};
// z / h_i is a whole number of cells when z = k h_i, up to rounding, which
// must not add a cell.
constexpr double kCellRounding = 1e-9;

double min_length(const std::vector<Interval>& box) {
  double z = std::numeric_limits<double>::infinity();
  for (const Interval& iv : box) z = std::min(z, iv.length());
  return z;
}

bool certified(const Problem& p, const GraspModel& model, const std::vector<Interval>& box) {
  return !constraint_violation(p, box) && certify_box(model, box).closure != Closure::not_fc;
}

// The grid baseline's box (empty when no grid cell box is all FC).
std::vector<Interval> grid_baseline(const Problem& problem, const ClosureModel& closure) {
  const std::size_t n = problem.fingers.size();
  std::vector<Interval> allowed(n);
  std::vector<double> h(n);
  for (std::size_t i = 0; i < n; ++i) {
    allowed[i] = *problem.allowed(i);
    h[i] = allowed[i].length() / kGrid;
  }
  // bad[c] = 1 when grid grasp c (mixed radix kGrid, finger 0 fastest) is not FC.
  std::size_t cells = 1;
  for (std::size_t i = 0; i < n; ++i) cells *= kGrid;
  std::vector<int> bad(cells);
  std::vector<double> t(n);
  for (std::size_t c = 0; c < cells; ++c) {
    for (std::size_t i = 0, r = c; i < n; ++i, r /= kGrid) t[i] = allowed[i].lo + (r % kGrid + 0.5) * h[i];
    bad[c] = closure.test(t) != Closure::fc;
  }
  // Prefix sums over the N-dimensional grid, one axis at a time, so that the
  // number of bad grasps in any box takes 2^N lookups.
  std::vector<int> sum(bad);
  for (std::size_t i = 0, stride = 1; i < n; ++i, stride *= kGrid)
    for (std::size_t c = 0; c < cells; ++c)
      if ((c / stride) % kGrid > 0) sum[c] += sum[c - stride];
  auto prefix = [&](const std::vector<int>& upto) {  // grasps with index < upto on every axis
    std::size_t c = 0;
    for (std::size_t i = n; i-- > 0;) {
      if (upto[i] == 0) return 0;
      c = c * kGrid + (upto[i] - 1);
    }
    return sum[c];
  };
  auto bad_in = [&](const std::vector<int>& lo, const std::vector<int>& count) {
    int total = 0;
    for (std::size_t corner = 0; corner < (std::size_t{1} << n); ++corner) {
      std::vector<int> upto(n);
      int sign = 1;
      for (std::size_t i = 0; i < n; ++i) {
        const bool low = corner >> i & 1;
        upto[i] = low ? lo[i] : lo[i] + count[i];
        if (low) sign = -sign;
      }
      total += sign * prefix(upto);
    }
    return total;
  };
  // Candidate minimum lengths, longest first: for each, the fewest cells per
  // finger that reach it, then every placement of such a box (min_gap and
  // the order of fingers on shared edges are checked on the box found).
  std::vector<double> lengths;
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 1; k <= kGrid; ++k) lengths.push_back(k * h[i]);
  std::sort(lengths.rbegin(), lengths.rend());
  for (double z : lengths) {
    std::vector<int> count(n), lo(n, 0);
    for (std::size_t i = 0; i < n; ++i) count[i] = static_cast<int>(std::ceil(z / h[i] - kCellRounding));
    if (std::any_of(count.begin(), count.end(), [](int c) { return c > kGrid; })) continue;
    while (true) {
      if (bad_in(lo, count) == 0) {
        std::vector<Interval> box(n);
        for (std::size_t i = 0; i < n; ++i)
          box[i] = {allowed[i].lo + lo[i] * h[i], allowed[i].lo + (lo[i] + count[i]) * h[i]};
        if (!constraint_violation(problem, box)) return box;
      }
      std::size_t i = 0;
      while (i < n && ++lo[i] > kGrid - count[i]) lo[i++] = 0;
      if (i == n) break;
    }
  }
  return {};
}

// CPU time of this thread, in seconds (what the benchmarks report too).
double cpu_seconds() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The search-zone method from random FC prototypes, best minimum length.
struct RandomRun {
  std::vector<Interval> best;
  std::size_t prototypes = 0, draws = 0, certified = 0;
  double seconds_per_prototype = 0;  // CPU time of the search-zone runs alone
  double seconds = 0;                // of everything
};

RandomRun search_zones_random(const Problem& p, const GraspModel& model, bool certify) {
  const double begin = cpu_seconds();
  std::mt19937_64 rng(11);
  RandomRun run;
  double seconds = 0;
  while (run.prototypes < kPrototypes && run.draws < kMaxDraws) {
    ++run.draws;
    std::vector<double> t;
    for (std::size_t i = 0; i < p.fingers.size(); ++i)
      t.push_back(std::uniform_real_distribution<double>(p.allowed(i)->lo, p.allowed(i)->hi)(rng));
    if (!bench::respects_min_gap(p, t) || !test::hull_force_closure(model, t)) continue;
    const double start = cpu_seconds();
    // FC by the same hull and within min_gap: the method has regions for it.
    const std::vector<Interval> box = bench::search_zone_regions(p, model, t, kZones).value();
    seconds += cpu_seconds() - start;
    ++run.prototypes;
    if (certify) run.certified += certified(p, model, box);
    if (run.best.empty() || min_length(box) > min_length(run.best)) run.best = box;
  }
  run.seconds_per_prototype = seconds / static_cast<double>(std::max<std::size_t>(run.prototypes, 1));
  run.seconds = cpu_seconds() - begin;
  return run;
}

void register_benchmarks() {
  for (const Instance& in : bench::binding_instances()) {
    const Problem& p = in.problem;
    const Result global = solve(p, Method::global);
    bench::require_binding(in, global);
    const auto model = std::make_shared<const GraspModel>(build_grasp_model(p));
    const double optimum = global.min_length();
    auto scored = [p, model, optimum](benchmark::State& s, const std::vector<Interval>& box) {
      s.counters["min_length"] = box.empty() ? 0.0 : min_length(box);
      s.counters["certified"] = !box.empty() && certified(p, *model, box);
      s.counters["global_min_length"] = optimum;
    };
    std::vector<double> centre;
    for (const Region& r : global.regions) centre.push_back((r.s.lo + r.s.hi) / 2);
    bench::repeat(benchmark::RegisterBenchmark(("search_zones/centre/" + in.tag()).c_str(),
                                               [p, model, centre, scored](benchmark::State& s) {
                                                 std::optional<std::vector<Interval>> box;
                                                 for (auto _ : s) box = bench::search_zone_regions(p, *model, centre, kZones);
                                                 scored(s, box.value_or(std::vector<Interval>{}));
                                               }),
                  0);
    const RandomRun first = search_zones_random(p, *model, true);
    bench::repeat(benchmark::RegisterBenchmark(("search_zones/random/" + in.tag()).c_str(),
                                               [p, model, first, scored](benchmark::State& s) {
                                                 for (auto _ : s) benchmark::DoNotOptimize(search_zones_random(p, *model, false));
                                                 scored(s, first.best);
                                                 s.counters["prototypes"] = static_cast<double>(first.prototypes);
                                                 s.counters["draws"] = static_cast<double>(first.draws);
                                                 s.counters["per_prototype"] = first.seconds_per_prototype;
                                                 s.counters["certified_share"] =
                                                     static_cast<double>(first.certified) /
                                                     static_cast<double>(std::max<std::size_t>(first.prototypes, 1));
                                               }),
                  first.seconds);
    if (in.fingers == kGridFingers)
      bench::repeat(benchmark::RegisterBenchmark(("grid/" + in.tag()).c_str(),
                                                 [p, model, scored](benchmark::State& s) {
                                                   const ClosureModel closure(*model);
                                                   std::vector<Interval> box;
                                                   for (auto _ : s) box = grid_baseline(p, closure);
                                                   scored(s, box);
                                                 }),
                    0);
  }
}

}  // namespace

int main(int argc, char** argv) { return bench::run_benchmarks(argc, argv, register_benchmarks); }
