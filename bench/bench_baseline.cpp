// The operations of the pipeline, the four methods, the naive contact-space
// baseline and the grasp library, timed in one run so that their ratios are
// comparable (bench/bench_report.sh turns the JSON into bench/RESULTS.md).
//
// Problems: a fixed irregular convex polygon of n = max(12, N) vertices
// (points on an ellipse at jittered angles, as in bench_subspaces.cpp, which
// it equals for N <= 12) with finger i on edge 5i mod n, so each finger on an
// edge of its own, friction 0.3, N = 4 ... 64. Each operation runs up to the
// N where one call stays around a second: the paper's methods enumerate
// O(N^4) subspaces, and at N = 32 a heuristic solve takes 20 s and an lp
// solve 50 s here.
//
// Baseline: the approach the paper improves on samples the contact space,
// here on a grid of 16 positions per finger (cell centres), tests every
// grid grasp (with the fast exact test, the cheapest one this library has),
// and returns the box of grid cells with the largest minimum length whose
// grasps are all FC. It costs 16^N tests, so it runs for N = 4 only.
//
// Benchmark names are OPERATION/N=<fingers>; bench_report.sh relies on it.
//
//   bench_baseline [--benchmark_... options]

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "fcregions/closure.hpp"
#include "fcregions/fast_closure.hpp"
#include "fcregions/library.hpp"
#include "fcregions/solve.hpp"
#include "fcregions/subspaces.hpp"

#include "bench_problems.hpp"

using namespace fcregions;

namespace {

constexpr double kFriction = 0.3;
constexpr int kGrid = 16;  // positions per finger of the baseline

// The regions the global method finds: an independent box to certify.
std::vector<Interval> bench_box(const Problem& problem) {
  const Result r = solve(problem, Method::global);
  return r.status == Status::found ? box_of(r.regions) : std::vector<Interval>{};
}

// Seeded random grasps, every finger uniform on its edge: FC or not, as they
// come (the fast test stops early on FC grasps, so one grasp would not do).
std::vector<std::vector<double>> bench_grasps(const Problem& problem) {
  std::mt19937_64 rng(7);
  std::vector<std::vector<double>> grasps(64);
  for (std::vector<double>& t : grasps)
    for (const Finger& f : problem.fingers)
      t.push_back(std::uniform_real_distribution<double>(0, problem.polygon.edge(f.edge).length)(rng));
  return grasps;
}

// The baseline. Returns the minimum region length of the best all-FC box of
// grid cells (0 when there is none).
double grid_baseline(const Problem& problem) {
  const FastClosure closure(build_grasp_model(problem));
  const std::size_t n = problem.fingers.size();
  std::vector<double> h(n);
  for (std::size_t i = 0; i < n; ++i) h[i] = problem.polygon.edge(problem.fingers[i].edge).length / kGrid;
  // bad[c] = 1 when grid grasp c (mixed radix kGrid, finger 0 fastest) is not FC.
  std::size_t cells = 1;
  for (std::size_t i = 0; i < n; ++i) cells *= kGrid;
  std::vector<int> bad(cells);
  std::vector<double> t(n);
  for (std::size_t c = 0; c < cells; ++c) {
    for (std::size_t i = 0, r = c; i < n; ++i, r /= kGrid) t[i] = (r % kGrid + 0.5) * h[i];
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
  // finger that reach it, then every placement of such a box.
  std::vector<double> lengths;
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 1; k <= kGrid; ++k) lengths.push_back(k * h[i]);
  std::sort(lengths.rbegin(), lengths.rend());
  for (double z : lengths) {
    std::vector<int> count(n), lo(n, 0);
    for (std::size_t i = 0; i < n; ++i) count[i] = static_cast<int>(std::ceil(z / h[i] - 1e-9));
    if (std::any_of(count.begin(), count.end(), [](int c) { return c > kGrid; })) continue;
    while (true) {
      if (bad_in(lo, count) == 0) return z;
      std::size_t i = 0;
      while (i < n && ++lo[i] > kGrid - count[i]) lo[i++] = 0;
      if (i == n) break;
    }
  }
  return 0.0;
}

// The sizes, and the largest N the slow operations run at (see the top).
constexpr std::size_t kSizes[] = {4, 8, 16, 32, 64};
constexpr std::size_t kPaperMethods = 16, kBaseline = 4;

void register_benchmarks() {
  const auto name = [](const std::string& op, std::size_t n) { return op + "/N=" + std::to_string(n); };
  for (std::size_t n : kSizes) {
    const Problem problem = bench::irregular_problem(n, kFriction, std::max<std::size_t>(12, n));
    const GraspModel model = build_grasp_model(problem);
    const std::vector<std::vector<double>> grasps = bench_grasps(problem);
    // One grasp per iteration, cycling through them: the mean over the grasps.
    benchmark::RegisterBenchmark(name("fc_test_lp", n).c_str(), [model, grasps](benchmark::State& s) {
      std::size_t k = 0;
      for (auto _ : s) benchmark::DoNotOptimize(test_grasp(model, grasps[k++ % grasps.size()]).closure);
    });
    benchmark::RegisterBenchmark(name("fc_test_fast", n).c_str(), [model, grasps](benchmark::State& s) {
      const FastClosure closure(model);
      std::size_t k = 0, fc = 0;
      for (auto _ : s) fc += closure.test(grasps[k++ % grasps.size()]) == Closure::fc;
      s.counters["fc_share"] = double(fc) / double(std::max<std::size_t>(k, 1));
    });
    const std::vector<Interval> box = bench_box(problem);
    if (!box.empty()) {
      benchmark::RegisterBenchmark(name("certificate_lp", n).c_str(), [model, box](benchmark::State& s) {
        for (auto _ : s) benchmark::DoNotOptimize(certify_box(model, box).closure);
      });
      benchmark::RegisterBenchmark(name("certificate_fast", n).c_str(), [model, box](benchmark::State& s) {
        const FastClosure closure(model);
        for (auto _ : s) benchmark::DoNotOptimize(closure.certify(box).closure);
      });
    }
    benchmark::RegisterBenchmark(name("dependent_sets", n).c_str(), [model](benchmark::State& s) {
      for (auto _ : s) benchmark::DoNotOptimize(FastClosure(model).sets().size());
    });
    benchmark::RegisterBenchmark(name("algorithm1", n).c_str(), [model](benchmark::State& s) {
      std::size_t count = 0;
      for (auto _ : s) {
        count = 0;
        for_each_fc_subspace(model, [&](const Subspace&) { ++count; });
        benchmark::DoNotOptimize(count);
      }
      s.counters["subspaces"] = static_cast<double>(count);
    });
    for (Method m : kAllMethods) {
      if (m != Method::global && n > kPaperMethods) continue;
      // Timed by the result's own `seconds` (SPEC.md: the computation, not
      // the certificates that solve() adds for every method alike).
      benchmark::RegisterBenchmark(name(to_string(m), n).c_str(), [problem, m](benchmark::State& s) {
        Result r;
        for (auto _ : s) {
          r = solve(problem, m);
          s.SetIterationTime(r.seconds);
        }
        s.counters["min_length"] = r.min_length();
        s.counters["certified"] = r.certified;
      })->UseManualTime();
    }
    if (n <= kBaseline)
      benchmark::RegisterBenchmark(name("grid_baseline", n).c_str(), [problem](benchmark::State& s) {
        double z = 0;
        for (auto _ : s) z = grid_baseline(problem);
        s.counters["min_length"] = z;
      });
  }
  // The 12-gon library of SPEC.md's example: every assignment of 4 friction
  // fingers, default method, one thread per core.
  benchmark::RegisterBenchmark("library_12gon/N=4", [](benchmark::State& s) {
    const Problem object = load_object(std::string(FCREGIONS_SOURCE_DIR) + "/problems/regular-12gon.json");
    const std::vector<Assignment> all = edge_assignments(object.polygon.size(), 4);
    std::size_t found = 0;
    for (auto _ : s) {
      found = 0;
      for (const LibraryEntry& e : solve_library(object, all, LibraryOptions{}))
        found += e.result.status == Status::found;
    }
    s.counters["assignments"] = static_cast<double>(all.size());
    s.counters["with_regions"] = static_cast<double>(found);
  })->UseRealTime();  // several threads: their CPU time is not the caller's
}

}  // namespace

int main(int argc, char** argv) {
  register_benchmarks();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
}
