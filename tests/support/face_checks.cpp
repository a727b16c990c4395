#include "support/face_checks.hpp"

#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include "fcregions/closure.hpp"
#include "support/reference_closure.hpp"

namespace fcregions::test {
namespace {

// The wrenches (force, torque / L) of finger i at arc length s of its face,
// from the edge's geometry: the friction cone's two edges n +- mu d, normalised.
void add_wrenches(const Problem& p, const Walk& w, double s, double u, std::vector<Eigen::Vector3d>& out) {
  std::size_t k = 0;
  while (k + 1 < w.edges.size() && (s > w.starts[k + 1] || (s == w.starts[k + 1] && u < 0.5))) ++k;
  const Edge& e = p.polygon.edge(w.edges[k]);
  const Vec2 at = e.point_at(std::clamp(s - w.starts[k], 0.0, e.length)), arm = at - p.center_of_mass;
  for (double sign : {-1.0, 1.0}) {
    const Vec2 f = (e.inward + sign * p.friction * e.direction) / std::hypot(1.0, p.friction);
    out.emplace_back(f.x(), f.y(), cross(arm, f) / p.length_scale());
  }
}

}  // namespace

Walk walk(const Problem& p, std::size_t i) {
  const Finger& f = p.fingers[i];
  const std::size_t n = p.polygon.size();
  Walk w;
  for (std::size_t e = f.edge;; e = (e + 1) % n) {
    w.edges.push_back(e);
    w.starts.push_back(w.length);
    w.length += p.polygon.edge(e).length;
    if (e == f.face_last.value_or(f.edge)) break;
  }
  return w;
}

std::vector<std::pair<std::size_t, Interval>> pieces_of(const Problem& p, const Walk& w, Interval s) {
  std::vector<std::pair<std::size_t, Interval>> out;
  for (std::size_t k = 0; k < w.edges.size(); ++k) {
    const double a = w.starts[k], length = p.polygon.edge(w.edges[k]).length, b = a + length;
    if (s.hi <= a || s.lo >= b) continue;
    out.push_back({w.edges[k], {std::max(s.lo - a, 0.0), std::min(s.hi - a, length)}});
  }
  return out;
}

Problem on_edges(const Problem& p, const std::vector<std::size_t>& edges) {
  Problem q = p;
  for (std::size_t i = 0; i < edges.size(); ++i) q.fingers[i] = Finger{edges[i], std::nullopt, std::nullopt, std::nullopt, std::nullopt};
  return q;
}

std::size_t require_every_combination_certified(const Problem& p, const std::vector<Region>& regions) {
  std::vector<std::vector<std::pair<std::size_t, Interval>>> pieces;
  for (std::size_t i = 0; i < regions.size(); ++i) pieces.push_back(pieces_of(p, walk(p, i), regions[i].s));
  std::vector<std::size_t> at(pieces.size(), 0);
  std::size_t count = 0;
  while (true) {
    std::vector<std::size_t> edges;
    std::vector<Interval> box;
    for (std::size_t i = 0; i < at.size(); ++i) {
      edges.push_back(pieces[i][at[i]].first);
      box.push_back(pieces[i][at[i]].second);
    }
    const ClosureVerdict v = certify_box(build_grasp_model(on_edges(p, edges)), box);
    INFO("combination " << count << ", finger 0 on edge " << edges[0]);
    REQUIRE(v.closure != Closure::not_fc);
    ++count;
    std::size_t i = at.size();
    while (i > 0 && ++at[i - 1] == pieces[i - 1].size()) at[--i] = 0;
    if (i == 0) return count;
  }
}

void require_sampled_grasps_fc(Rng& rng, const Problem& p, const std::vector<Region>& regions, int count) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int g = 0; g < count; ++g) {
    std::vector<Eigen::Vector3d> w;
    std::vector<double> grasp;
    for (std::size_t i = 0; i < regions.size(); ++i) {
      grasp.push_back(regions[i].s.lo + unit(rng) * regions[i].s.length());
      add_wrenches(p, walk(p, i), grasp.back(), unit(rng), w);
    }
    std::ostringstream at;
    at.precision(17);
    for (double s : grasp) at << " " << s;
    INFO("grasp (arc length of each finger on its face):" << at.str());
    REQUIRE(reference_margin(w) > 0);
  }
}

}  // namespace fcregions::test
