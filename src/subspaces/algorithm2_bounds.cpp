// Algorithm2's bounds on what any choice gives (length_bound, reach), from
// the corners of the boxes of its parameters.

#include "subspaces/algorithm2.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "subspaces/algorithm2_roles.hpp"

namespace fcregions {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// c + g . q for q in R^1 or R^2 (g[1] unused in R^1).
struct Affine {
  double c = 0.0;
  std::array<double, 2> g{};
  double at(const std::array<double, 2>& q) const { return c + g[0] * q[0] + g[1] * q[1]; }
};

// max over the box of min_a forms[a](q), exactly: the maximum of a concave
// piecewise-linear function is at a vertex of its cells, and every vertex is
// a box corner, a point of a box edge where two forms are equal, or a point
// where three are.
double max_min(const std::vector<Affine>& forms, std::size_t dims, const std::array<Interval, 2>& box) {
  auto value = [&](const std::array<double, 2>& q) {
    double v = kInf;
    for (const Affine& f : forms) v = std::min(v, f.at(q));
    return v;
  };
  auto inside = [&](const std::array<double, 2>& q) {
    for (std::size_t d = 0; d < dims; ++d)
      if (!(q[d] >= box[d].lo && q[d] <= box[d].hi)) return false;
    return true;
  };
  double best = -kInf;
  auto consider = [&](const std::array<double, 2>& q) {
    if (inside(q)) best = std::max(best, value(q));
  };
  const std::size_t n = forms.size();
  // Corners, and where two forms are equal on an edge (a box side in 2-D,
  // the interval itself in 1-D).
  for (double u : {box[0].lo, box[0].hi}) {
    if (dims == 1) {
      consider({u, 0.0});
      continue;
    }
    for (double v : {box[1].lo, box[1].hi}) consider({u, v});
  }
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b) {
      const Affine d{forms[a].c - forms[b].c, {forms[a].g[0] - forms[b].g[0], forms[a].g[1] - forms[b].g[1]}};
      for (std::size_t free = 0; free < dims; ++free) {
        if (d.g[free] == 0) continue;
        const std::size_t fixed = 1 - free;
        const std::vector<double> sides =
            dims == 1 ? std::vector<double>{0.0} : std::vector<double>{box[fixed].lo, box[fixed].hi};
        for (double w : sides) {
          std::array<double, 2> q{};  // in 1-D, q[1] = 0 and every g[1] = 0
          q[fixed] = w;
          q[free] = -(d.c + d.g[fixed] * q[fixed]) / d.g[free];
          consider(q);
        }
      }
      if (dims < 2) continue;
      for (std::size_t c = b + 1; c < n; ++c) {
        const Affine e{forms[a].c - forms[c].c, {forms[a].g[0] - forms[c].g[0], forms[a].g[1] - forms[c].g[1]}};
        const double det = d.g[0] * e.g[1] - d.g[1] * e.g[0];
        if (det == 0) continue;
        consider({(-d.c * e.g[1] + e.c * d.g[1]) / det, (-e.c * d.g[0] + d.c * e.g[0]) / det});
      }
    }
  return best;
}

}  // namespace

std::vector<std::vector<double>> Algorithm2::corners(const std::vector<std::size_t>& fingers) const {
  std::vector<std::vector<double>> out{{}};
  for (std::size_t f : fingers) {
    std::vector<std::vector<double>> next;
    for (const std::vector<double>& c : out)
      for (double s : {allowed_[f].lo, allowed_[f].hi}) {
        next.push_back(c);
        next.back().push_back(s);
      }
    out = std::move(next);
  }
  return out;
}

std::vector<std::size_t> Algorithm2::epsilon_fingers() const {
  return y_finger_ ? std::vector<std::size_t>{*y_finger_} : std::vector<std::size_t>{finger_[0], finger_[1]};
}

std::vector<Interval> Algorithm2::reach() const {
  std::vector<Interval> out = allowed_;
  if (degenerate_) return out;
  std::vector<Interval> hull(allowed_.size(), Interval{kInf, -kInf});
  auto widen = [&](std::size_t f, double s) {
    hull[f].lo = std::min(hull[f].lo, s);
    hull[f].hi = std::max(hull[f].hi, s);
  };
  for (const std::vector<double>& c : corners(step1_fingers_)) {
    const std::optional<Vec2> x = point_x(c);
    if (!x) return out;
    for (std::size_t r : kSigmaRoles) widen(finger_[r], sigma_cut_[r].at(*x));
  }
  std::vector<Interval> sigma_hull = hull;
  hull.assign(allowed_.size(), Interval{kInf, -kInf});
  for (const std::vector<double>& c : corners(epsilon_fingers())) {
    const std::optional<Vec2> y = y_finger_ ? std::optional<Vec2>(edge_point(*y_finger_, c[0])) : meet_hk(c[0], c[1]);
    if (!y) return out;
    for (std::size_t r : kEpsilonRoles) widen(finger_[r], epsilon_cut_[r].at(*y));
  }
  for (std::size_t f = 0; f < out.size(); ++f) {
    // A hull that stayed empty (the end is free) leaves the allowed limit.
    const Interval& far_sigma = sigma_hull[f];
    const Interval& far_epsilon = hull[f];
    if (side_ > 0) {
      if (far_sigma.hi > -kInf) out[f].hi = std::clamp(far_sigma.hi, allowed_[f].lo, allowed_[f].hi);
      if (far_epsilon.lo < kInf) out[f].lo = std::clamp(far_epsilon.lo, allowed_[f].lo, allowed_[f].hi);
    } else {
      if (far_sigma.lo < kInf) out[f].lo = std::clamp(far_sigma.lo, allowed_[f].lo, allowed_[f].hi);
      if (far_epsilon.hi > -kInf) out[f].hi = std::clamp(far_epsilon.hi, allowed_[f].lo, allowed_[f].hi);
    }
  }
  return out;
}

double Algorithm2::length_bound() const {
  // A side's pinned ends as functions of that side's parameters: the
  // step-1 arc lengths (sigma) or f_h's and f_k's epsilon ends (epsilon),
  // each of a finger's region length at most (its end) - (the other side's
  // allowed limit). Both sides hold each length to at most its allowed one.
  auto side_bound = [&](bool sigma) {
    const std::vector<std::size_t> fingers = sigma ? step1_fingers_ : epsilon_fingers();
    const std::size_t dims = fingers.size();
    std::array<Interval, 2> box{};
    for (std::size_t d = 0; d < dims; ++d) box[d] = allowed_[fingers[d]];
    auto point = [&](const std::array<double, 2>& q) -> std::optional<Vec2> {
      if (sigma) return point_x(std::vector<double>(q.begin(), q.begin() + dims));
      if (y_finger_) return edge_point(*y_finger_, q[0]);
      return meet_hk(q[0], q[1]);
    };
    std::array<double, 2> origin{box[0].lo, dims == 2 ? box[1].lo : 0.0};
    const std::optional<Vec2> p0 = point(origin);
    if (!p0) return -kInf;
    std::vector<Affine> forms{{kInf, {0.0, 0.0}}};
    const std::array<std::size_t, 3>& roles = sigma ? kSigmaRoles : kEpsilonRoles;
    for (std::size_t r : roles) {
      const std::size_t f = finger_[r];
      // Length of f's region, as far as this side's end decides it.
      const double towards = sigma ? side_ : -side_;
      const double other_limit = sigma ? epsilon_limit(f) : sigma_limit(f);
      const PlaneForm& cut = sigma ? sigma_cut_[r] : epsilon_cut_[r];
      Affine form{towards * (cut.at(*p0) - other_limit), {0.0, 0.0}};
      for (std::size_t d = 0; d < dims; ++d) {
        std::array<double, 2> q = origin;
        q[d] += 1.0;
        const std::optional<Vec2> p = point(q);
        if (!p) return -kInf;
        form.g[d] = towards * (cut.at(*p) - cut.at(*p0));
      }
      form.c -= form.g[0] * origin[0] + form.g[1] * origin[1];
      forms.push_back(form);
      forms.front().c = std::min(forms.front().c, allowed_[f].length());
    }
    return max_min(forms, dims, box);
  };
  if (degenerate_) return -kInf;
  double bound = std::min(side_bound(true), side_bound(false));
  for (const Interval& iv : reach()) bound = std::min(bound, iv.length());
  return std::isnan(bound) ? -kInf : bound;
}

}  // namespace fcregions
