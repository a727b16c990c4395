#include "support/face_checks.hpp"

#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include "closure/closure_model.hpp"
#include "fcregions/closure.hpp"
#include "quality/quality.hpp"
#include "support/reference_closure.hpp"

namespace fcregions::test {
namespace {

// The wrenches (force, torque / L) of a contact at s on the edge, from its
// geometry: the friction cone's two edges n +- mu d, normalised.
void edge_wrenches(const Problem& p, std::size_t edge, double s, double mu, std::vector<Eigen::Vector3d>& out) {
  const Edge& e = p.polygon.edge(edge);
  const Vec2 at = e.point_at(std::clamp(s, 0.0, e.length)), arm = at - p.center_of_mass;
  for (double sign : {-1.0, 1.0}) {
    const Vec2 f = (e.inward + sign * mu * e.direction) / std::hypot(1.0, mu);
    out.emplace_back(f.x(), f.y(), cross(arm, f) / p.length_scale());
  }
}

// The wrenches of finger i at arc length s of its face (at a vertex inside
// it, the edge before when u < 0.5, else the one after).
void add_wrenches(const Problem& p, const Walk& w, double s, double u, std::vector<Eigen::Vector3d>& out) {
  std::size_t k = 0;
  while (k + 1 < w.edges.size() && (s > w.starts[k + 1] || (s == w.starts[k + 1] && u < 0.5))) ++k;
  edge_wrenches(p, w.edges[k], s - w.starts[k], p.friction, out);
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

Finger on_face(std::size_t first, std::size_t last) {
  Finger f;
  f.edge = first;
  f.face_last = last;
  return f;
}

Problem disk_problem(const std::vector<Finger>& fingers) {
  return Problem{"disk-256", Polygon(regular_polygon(256)), Vec2(0.0, 0.0), 0.3, fingers, 0.0, std::nullopt};
}

std::size_t for_each_piece_combination(
    const Problem& p, const std::vector<Interval>& box,
    const std::function<bool(const std::vector<std::size_t>& edges, const std::vector<Interval>& local)>& visit) {
  std::vector<std::vector<std::pair<std::size_t, Interval>>> pieces;
  for (std::size_t i = 0; i < box.size(); ++i) {
    pieces.push_back(pieces_of(p, walk(p, i), box[i]));
    if (pieces.back().empty()) return 0;
  }
  std::vector<std::size_t> at(pieces.size(), 0);
  std::size_t count = 0;
  while (true) {
    std::vector<std::size_t> edges;
    std::vector<Interval> local;
    for (std::size_t i = 0; i < at.size(); ++i) {
      edges.push_back(pieces[i][at[i]].first);
      local.push_back(pieces[i][at[i]].second);
    }
    ++count;
    if (!visit(edges, local)) return count;
    std::size_t i = at.size();
    while (i > 0 && ++at[i - 1] == pieces[i - 1].size()) at[--i] = 0;
    if (i == 0) return count;
  }
}

std::size_t require_every_combination_certified(const Problem& p, const std::vector<Region>& regions) {
  std::vector<Interval> box;
  for (const Region& r : regions) box.push_back(r.s);
  std::size_t count = 0;
  return for_each_piece_combination(p, box, [&](const std::vector<std::size_t>& edges, const std::vector<Interval>& local) {
    const ClosureVerdict v = certify_box(build_grasp_model(on_edges(p, edges)), local);
    INFO("combination " << count++ << ", finger 0 on edge " << edges[0]);
    REQUIRE(v.closure != Closure::not_fc);
    return true;
  });
}

PiecesVerdict lp_on_every_combination(const Problem& p, const std::vector<Interval>& box) {
  PiecesVerdict out;
  out.combinations = for_each_piece_combination(p, box, [&](const std::vector<std::size_t>& edges, const std::vector<Interval>& local) {
    if (certify_box(build_grasp_model(on_edges(p, edges)), local).closure != Closure::not_fc) return true;
    out.independent = false;
    out.failing_edges = edges;
    return false;
  });
  return out;
}

double worst_combination_quality(const Problem& p, const std::vector<Interval>& box) {
  double worst = INFINITY;
  for_each_piece_combination(p, box, [&](const std::vector<std::size_t>& edges, const std::vector<Interval>& local) {
    const Problem q = on_edges(p, edges);
    worst = std::min(worst, box_quality(ClosureModel(build_grasp_model(q)), torque_scale(q), local).epsilon);
    return true;
  });
  return worst;
}

double reference_margin_on_edges(const Problem& p, const std::vector<std::size_t>& edges, const std::vector<double>& s) {
  std::vector<Eigen::Vector3d> w;
  for (std::size_t i = 0; i < edges.size(); ++i) edge_wrenches(p, edges[i], s[i], p.friction_of(i), w);
  return reference_margin(w);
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
