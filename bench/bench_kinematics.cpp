// global and optimize with and without a hand's kinematic limits (issue 12):
// N = 2, 3, 4, 8 fingers on alternate edges of a regular 2N-gon (friction
// 0.3), alone, then with every finger's workspace an annulus about a base
// outside its edge (the hole cuts the edge in two for fingers 0 and 1, so
// solve() branches over 4 combinations of pieces) and two distance limits
// that bind: at most 1.2 times the distance of the edges' midpoints between
// fingers 0 and 1, at least 0.8 times it between fingers 1 and 2 (N >= 3).
// Timed by the result's own `seconds`; counters min_length and, with
// limits, the gap of global's proven bound.
//
//   kinematics/<method>/<free|limits>/N=<n>
//
//   bench_kinematics [--benchmark_... options]

#include <cmath>
#include <stdexcept>

#include "fcregions/solve.hpp"

#include "bench_run.hpp"

using namespace fcregions;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Regular 2N-gon of circumradius 1, finger i on edge 2i.
Problem free_hand(std::size_t n) {
  std::vector<Vec2> v;
  for (std::size_t k = 0; k < 2 * n; ++k) {
    const double a = 2 * kPi * static_cast<double>(k) / static_cast<double>(2 * n);
    v.emplace_back(std::cos(a), std::sin(a));
  }
  Polygon polygon(v);
  std::vector<Finger> fingers(n);
  for (std::size_t i = 0; i < n; ++i) fingers[i].edge = 2 * i;
  return Problem{"regular-" + std::to_string(2 * n) + "-gon", polygon, Vec2(0, 0), 0.3, fingers, 0.0, std::nullopt};
}

Vec2 midpoint(const Edge& e) { return e.point_at(e.length / 2); }

Problem limited_hand(std::size_t n) {
  Problem p = free_hand(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Edge& e = p.polygon.edge(p.fingers[i].edge);
    const double h = 0.5 * e.length;  // the base's distance from the edge's midpoint
    const Vec2 base = midpoint(e) - h * e.inward;
    // The outer circle reaches 0.9 of the edge's half length along it; the
    // hole of fingers 0 and 1 removes the middle fifth.
    const double outer = std::hypot(h, 0.9 * e.length / 2);
    const double inner = i < 2 ? std::hypot(h, 0.1 * e.length) : 0.0;
    p.fingers[i].workspace = Disk{base, outer, inner};
  }
  auto apart = [&](std::size_t i, std::size_t j) {
    return (midpoint(p.polygon.edge(p.fingers[i].edge)) - midpoint(p.polygon.edge(p.fingers[j].edge))).norm();
  };
  p.distances.push_back({0, 1, std::nullopt, 1.2 * apart(0, 1)});
  if (n >= 3) p.distances.push_back({1, 2, 0.8 * apart(1, 2), std::nullopt});
  p.name += "-limits";
  return p;
}

void register_benchmarks() {
  for (std::size_t n : {2, 3, 4, 8})
    for (const bool limits : {false, true}) {
      const Problem problem = limits ? limited_hand(n) : free_hand(n);
      for (Method m : {Method::optimize, Method::global}) {
        const Result first = solve(problem, m);
        if (first.status != Status::found || !first.certified)
          throw std::runtime_error(problem.name + ": " + to_string(m) + " found no certified regions: " + first.reason);
        const std::string name = "kinematics/" + to_string(m) + "/" + (limits ? "limits" : "free") +
                                 "/N=" + std::to_string(n);
        const double gap = first.bounds ? first.bounds->upper - first.min_length() : 0.0;
        bench::repeat(benchmark::RegisterBenchmark(name.c_str(),
                                                   [problem, m, z = first.min_length(), gap](benchmark::State& s) {
                                                     for (auto _ : s) s.SetIterationTime(solve(problem, m).seconds);
                                                     s.counters["min_length"] = z;
                                                     s.counters["gap"] = gap;
                                                   })
                          ->UseManualTime(),
                      first.seconds);
      }
    }
}

}  // namespace

int main(int argc, char** argv) { return bench::run_benchmarks(argc, argv, register_benchmarks); }
