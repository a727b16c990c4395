#include "subspaces/algorithm2.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "base/number_text.hpp"
#include "base/tolerance.hpp"

namespace fcregions {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::array<std::size_t, 3> kSigmaRoles{0, 1, 2};    // h, k, i
constexpr std::array<std::size_t, 3> kEpsilonRoles{0, 1, 3};  // h, k, j

// A finger that two of the three roles share, if any.
std::optional<std::size_t> shared_finger(const std::array<std::size_t, 4>& finger,
                                         const std::array<std::size_t, 3>& roles) {
  for (std::size_t a = 0; a < 3; ++a)
    for (std::size_t b = a + 1; b < 3; ++b)
      if (finger[roles[a]] == finger[roles[b]]) return finger[roles[a]];
  return std::nullopt;
}

}  // namespace

ConvexPolygon clip(const ConvexPolygon& polygon, const PlaneForm& f) {
  const std::vector<Vec2>& v = polygon.vertices;
  ConvexPolygon out;
  auto push = [&](const Vec2& p) {
    if (out.vertices.empty() || out.vertices.back() != p) out.vertices.push_back(p);
  };
  for (std::size_t a = 0; a < v.size(); ++a) {
    const Vec2& p = v[a];
    const Vec2& q = v[(a + 1) % v.size()];
    const double fp = f.at(p), fq = f.at(q);
    if (fp <= 0) push(p);
    if ((fp <= 0) != (fq <= 0)) {
      // From the inside vertex towards the outside one, so that the edge
      // taken in either direction gives the same point.
      const Vec2& in = fp <= 0 ? p : q;
      const Vec2& outside = fp <= 0 ? q : p;
      const double fin = std::min(fp, fq), fout = std::max(fp, fq);
      push(in + (fin / (fin - fout)) * (outside - in));
    }
  }
  if (out.vertices.size() > 1 && out.vertices.front() == out.vertices.back()) out.vertices.pop_back();
  return out;
}

double area(const ConvexPolygon& polygon) {
  const std::vector<Vec2>& v = polygon.vertices;
  double twice = 0;
  for (std::size_t a = 1; a + 1 < v.size(); ++a) twice += cross(v[a] - v[0], v[a + 1] - v[0]);
  return std::abs(twice) / 2;
}

Vec2 centre(const ConvexPolygon& polygon) {
  const std::vector<Vec2>& v = polygon.vertices;
  Vec2 weighted = Vec2::Zero();
  double total = 0;
  for (std::size_t a = 1; a + 1 < v.size(); ++a) {
    const double w = cross(v[a] - v[0], v[a + 1] - v[0]);
    weighted += w * (v[0] + v[a] + v[a + 1]) / 3;
    total += w;
  }
  if (total != 0) return weighted / total;
  Vec2 mean = Vec2::Zero();
  for (const Vec2& p : v) mean += p;
  return mean / static_cast<double>(v.size());
}

Placement place_regions(const std::vector<Interval>& candidates, const EdgeOrder& order, double min_gap) {
  Placement out{candidates, kInf, order};
  std::vector<bool> chained(candidates.size(), false);
  for (const std::vector<std::size_t>& chain : order) {
    const double z = chain_capacity(candidates, chain, min_gap);
    out.min_length = std::min(out.min_length, z);
    double next = -kInf;
    for (std::size_t f : chain) {
      chained[f] = true;
      const double lo = std::max(candidates[f].lo, next);
      out.box[f] = {lo, std::max(lo, std::min(lo + z, candidates[f].hi))};
      next = lo + z + min_gap;
    }
  }
  for (std::size_t f = 0; f < candidates.size(); ++f)
    if (!chained[f]) out.min_length = std::min(out.min_length, candidates[f].length());
  // std::min drops a NaN operand; a candidate that is not a number must not
  // vanish into a finite length.
  for (const Interval& c : candidates)
    if (std::isnan(c.lo) || std::isnan(c.hi)) out.min_length = kNaN;
  return out;
}

Placement place_regions(const std::vector<Interval>& candidates, const std::vector<std::size_t>& edges,
                        double min_gap) {
  EdgeOrder order;
  for (std::vector<std::size_t> group : same_edge_groups(edges)) {
    std::vector<std::size_t> best = group;
    double best_z = -kInf;
    do {
      const double z = chain_capacity(candidates, group, min_gap);
      if (z > best_z) {
        best_z = z;
        best = group;
      }
    } while (std::next_permutation(group.begin(), group.end()));
    order.push_back(best);
  }
  return place_regions(candidates, order, min_gap);
}

int proposition3_condition(const Subspace& s) { return s.sign > 0 ? 1 : 2; }

SubspaceSummary subspace_details(const GraspModel& model, const Subspace& s) {
  SubspaceSummary out;
  for (std::size_t r = 0; r < 4; ++r) {
    out.forces[r] = label(model.primitives[s.forces[r]]);
    out.ranges[r] = to_string(s.ranges[r]);
  }
  std::string type;
  for (std::size_t a = 0; a < 4 && type.empty(); ++a)
    for (std::size_t b = a + 1; b < 4 && type.empty(); ++b)
      if (model.primitives[s.forces[a]].finger == model.primitives[s.forces[b]].finger)
        type = s.ranges[a] == RangeType::infinite && s.ranges[b] == RangeType::infinite ? "c" : "d";
  if (type.empty()) {
    const auto limited = std::count(s.ranges.begin(), s.ranges.end(), RangeType::limited);
    type = limited == 2 ? "a" : limited == 1 ? "b" : "four infinite";
  }
  out.sign = s.sign;
  out.condition = proposition3_condition(s);
  out.fig5 = type;
  return out;
}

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

Vec2 Algorithm2::edge_point(std::size_t finger, double s) const {
  const Edge& e = problem_.polygon.edge(problem_.fingers[finger].edge);
  return ((e.start - origin_) + s * e.direction) / scale_;
}

Algorithm2::Algorithm2(const Problem& problem, const GraspModel& model, const Subspace& subspace,
                       std::vector<Interval> allowed)
    : problem_(problem),
      subspace_(subspace),
      allowed_(std::move(allowed)),
      origin_(problem.center_of_mass),
      scale_(problem.length_scale()) {
  for (const Finger& f : problem.fingers) edges_.push_back(f.edge);
  side_ = subspace.sign * model.orientation;
  std::array<PlaneForm, 4> projection, along;
  for (std::size_t r = 0; r < 4; ++r) {
    const Primitive& p = model.primitives[subspace.forces[r]];
    finger_[r] = p.finger;
    force_[r] = p.force;
    const Edge& e = problem.polygon.edge(problem.fingers[p.finger].edge);
    const Vec2 start = (e.start - origin_) / scale_;
    // s(y) = L ((y - start) . d - ((y - start) . n) tan(phi)), in plane
    // coordinates; tan(phi) = (f . d) / (f . n) with f . n = o * kappa.
    const double tangent = model.orientation * p.force.dot(e.direction) / p.kappa;
    const Vec2 grad = scale_ * (e.direction - tangent * e.inward);
    projection[r] = {grad, -grad.dot(start)};
    along[r] = {scale_ * e.direction, -scale_ * e.direction.dot(start)};
  }
  x_finger_ = shared_finger(finger_, kSigmaRoles);
  y_finger_ = shared_finger(finger_, kEpsilonRoles);
  // A point on the role's own edge is its own cut: (y - start) . n is zero
  // there but for rounding, which tan(phi) would blow up at large friction.
  auto cut = [&](std::size_t r, const std::optional<std::size_t>& on_edge_of) {
    const PlaneForm& f = on_edge_of == finger_[r] ? along[r] : projection[r];
    degenerate_ = degenerate_ || !(f.grad.allFinite() && std::isfinite(f.constant));
    return f;
  };
  for (std::size_t r : kSigmaRoles) sigma_cut_[r] = cut(r, x_finger_);
  for (std::size_t r : kEpsilonRoles) epsilon_cut_[r] = cut(r, y_finger_);
  step1_fingers_ = x_finger_ ? std::vector<std::size_t>{*x_finger_} : std::vector<std::size_t>{finger_[0], finger_[1]};
  if (y_finger_) step5_fingers_ = {*y_finger_};
}

double Algorithm2::sigma_limit(std::size_t f) const { return side_ > 0 ? allowed_[f].hi : allowed_[f].lo; }
double Algorithm2::epsilon_limit(std::size_t f) const { return side_ > 0 ? allowed_[f].lo : allowed_[f].hi; }

std::optional<Vec2> Algorithm2::meet_hk(double sh, double sk) const {
  const Vec2 ph = edge_point(finger_[0], sh), pk = edge_point(finger_[1], sk);
  const double c = cross(force_[0], force_[1]);
  if (!(std::abs(c) > tol::kAngle)) return std::nullopt;
  const Vec2 x = ph + (cross(pk - ph, force_[1]) / c) * force_[0];
  if (!x.allFinite()) return std::nullopt;
  return x;
}

std::optional<Vec2> Algorithm2::point_x(const std::vector<double>& step1) const {
  if (!x_finger_) return meet_hk(step1[0], step1[1]);
  const Vec2 x = edge_point(*x_finger_, step1[0]);
  if (!x.allFinite()) return std::nullopt;
  return x;
}

Vec2 Algorithm2::point_y(const std::vector<double>& step5) const {
  if (y_finger_) return edge_point(*y_finger_, step5[0]);
  return {step5[0], step5[1]};
}

std::vector<double> Algorithm2::step5_of(const Vec2& y) const {
  if (!y_finger_) return {y.x(), y.y()};
  const Edge& e = problem_.polygon.edge(problem_.fingers[*y_finger_].edge);
  return {scale_ * (y - (e.start - origin_) / scale_).dot(e.direction)};
}

std::vector<Interval> Algorithm2::directional_regions(const Vec2& x, const Vec2& y) const {
  std::vector<Interval> regions(allowed_.size(), Interval{-kInf, kInf});
  for (std::size_t r : kSigmaRoles) (side_ > 0 ? regions[finger_[r]].hi : regions[finger_[r]].lo) = sigma_cut_[r].at(x);
  for (std::size_t r : kEpsilonRoles) (side_ > 0 ? regions[finger_[r]].lo : regions[finger_[r]].hi) = epsilon_cut_[r].at(y);
  return regions;
}

std::vector<Interval> Algorithm2::candidates(const std::vector<Interval>& directional) const {
  std::vector<Interval> c;
  for (std::size_t f = 0; f < allowed_.size(); ++f)
    c.push_back({std::max(directional[f].lo, allowed_[f].lo), std::min(directional[f].hi, allowed_[f].hi)});
  return c;
}

double Algorithm2::sigma_end(std::size_t f, const Vec2& x) const {
  for (std::size_t r : kSigmaRoles)
    if (finger_[r] == f) {
      const double s = sigma_cut_[r].at(x);
      return side_ > 0 ? std::min(s, allowed_[f].hi) : std::max(s, allowed_[f].lo);
    }
  return sigma_limit(f);
}

std::optional<std::size_t> Algorithm2::step3_failure(const Vec2& x) const {
  for (std::size_t r : kSigmaRoles)
    if (!(side_ * (sigma_end(finger_[r], x) - epsilon_limit(finger_[r])) > 0)) return finger_[r];
  return std::nullopt;
}

ConvexPolygon Algorithm2::step4_region(const Vec2& x) const {
  // side * (s_r(Y) - sigma end) <= 0: the epsilon end before the sigma end.
  auto before_sigma_end = [&](std::size_t r) {
    return PlaneForm{side_ * epsilon_cut_[r].grad, side_ * (epsilon_cut_[r].constant - sigma_end(finger_[r], x))};
  };
  // side * (epsilon limit - s_r(Y)) <= 0: the epsilon end inside the allowed interval.
  auto inside_limit = [&](std::size_t r) {
    return PlaneForm{-side_ * epsilon_cut_[r].grad, side_ * (epsilon_limit(finger_[r]) - epsilon_cut_[r].constant)};
  };
  ConvexPolygon region;
  std::vector<PlaneForm> cuts;
  if (y_finger_) {
    const std::size_t g = *y_finger_;
    region.vertices = {edge_point(g, epsilon_limit(g)), edge_point(g, sigma_end(g, x))};
    for (std::size_t r : kEpsilonRoles) {
      if (finger_[r] == g) continue;
      cuts.push_back(before_sigma_end(r));
      if (r != 3) cuts.push_back(inside_limit(r));
    }
  } else {
    // The strips of f_h's and f_k's epsilon ends make a parallelogram.
    const std::size_t fh = finger_[0], fk = finger_[1];
    const double h[2] = {epsilon_limit(fh), sigma_end(fh, x)}, k[2] = {epsilon_limit(fk), sigma_end(fk, x)};
    for (const auto& [a, b] : {std::pair{0, 0}, {1, 0}, {1, 1}, {0, 1}}) {
      const std::optional<Vec2> corner = meet_hk(h[a], k[b]);
      if (!corner) return {};
      region.vertices.push_back(*corner);
    }
    cuts.push_back(before_sigma_end(3));
  }
  for (const PlaneForm& cut : cuts) region = clip(region, cut);
  return region;
}

Vec2 Algorithm2::widest_y(const Vec2& x) const {
  if (y_finger_) return edge_point(*y_finger_, epsilon_limit(*y_finger_));
  return meet_hk(epsilon_limit(finger_[0]), epsilon_limit(finger_[1])).value_or(x);
}

namespace {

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

void Algorithm2::place(Run& r, const EdgeOrder* order) const {
  r.candidates = candidates(directional_regions(*r.x, r.y));
  r.placement = order ? place_regions(r.candidates, *order, problem_.min_gap)
                      : place_regions(r.candidates, edges_, problem_.min_gap);
  // Pinned ends that overflowed would be cut to the allowed limits as if
  // they were free: no number from such a run may count.
  bool finite = r.y.allFinite();
  for (std::size_t role : kSigmaRoles) finite = finite && std::isfinite(sigma_cut_[role].at(*r.x));
  for (std::size_t role : kEpsilonRoles) finite = finite && std::isfinite(epsilon_cut_[role].at(r.y));
  if (!finite) r.placement.min_length = kNaN;
  if (r.failed_step == 0 && !(r.placement.min_length > tol::kRegion * scale_)) {
    r.failed_step = 6;
    r.reason = "step 6: cut to the allowed intervals and kept min_gap apart, the shortest region has length " +
               format_number(r.placement.min_length);
  }
}

Algorithm2::Run Algorithm2::start(const std::vector<double>& step1) const {
  Run r;
  r.step1 = step1;
  if (!degenerate_) r.x = point_x(step1);
  if (!r.x) {
    r.failed_step = 2;
    r.reason = degenerate_ ? "step 2: a line of action cuts its edge at no finite point (its force is parallel "
                             "to the edge to working precision)"
                           : "step 2: the lines of action of f_h and f_k are parallel, or X is not finite";
  }
  return r;
}

Algorithm2::Run Algorithm2::run(const std::vector<double>& step1, const EdgeOrder* order) const {
  Run r = start(step1);
  if (!r.x) return r;
  if (const std::optional<std::size_t> f = step3_failure(*r.x)) {
    r.failed_step = 3;
    r.reason = "step 3: the lines of action through X leave finger " + std::to_string(*f) +
               " no room in its allowed interval";
    r.y = widest_y(*r.x);
  } else {
    const ConvexPolygon region = step4_region(*r.x);
    // In plane coordinates: lengths relative to L.
    const bool empty = y_finger_ ? !(region.vertices.size() >= 2 &&
                                     (region.vertices.front() - region.vertices.back()).norm() > tol::kRegion)
                                 : !(area(region) > tol::kRegion * tol::kRegion);
    if (empty) {
      r.failed_step = 4;
      r.reason = "step 4: the conditions on Y are incompatible (its region is empty)";
      r.y = widest_y(*r.x);
    } else {
      r.y = centre(region);
    }
  }
  place(r, order);
  return r;
}

Algorithm2::Run Algorithm2::run_at(const std::vector<double>& step1, const Vec2& y, const EdgeOrder* order) const {
  Run r = start(step1);
  if (!r.x) return r;
  r.y = y;
  place(r, order);
  return r;
}

Algorithm2::Run Algorithm2::run_from_box(const std::vector<Interval>& box, const EdgeOrder& order) const {
  auto sigma_end_of = [&](std::size_t f) { return side_ > 0 ? box[f].hi : box[f].lo; };
  auto epsilon_end_of = [&](std::size_t f) { return side_ > 0 ? box[f].lo : box[f].hi; };
  std::vector<double> step1;
  for (std::size_t f : step1_fingers_) step1.push_back(sigma_end_of(f));
  const std::optional<Vec2> y = y_finger_ ? std::optional<Vec2>(edge_point(*y_finger_, epsilon_end_of(*y_finger_)))
                                          : meet_hk(epsilon_end_of(finger_[0]), epsilon_end_of(finger_[1]));
  if (y) return run_at(step1, *y, &order);
  Run r = start(step1);
  if (r.x) {
    r.failed_step = 5;
    r.reason = "step 5: the lines through the box's epsilon-side ends meet at no finite point";
  }
  return r;
}

std::vector<std::vector<double>> Algorithm2::step1_choices() const {
  std::vector<std::vector<double>> values;
  for (std::size_t f : step1_fingers_) {
    std::vector<double> v;
    for (double t : {0.5, 0.25, 0.75}) v.push_back(epsilon_limit(f) + t * (sigma_limit(f) - epsilon_limit(f)));
    values.push_back(v);
  }
  std::vector<std::vector<double>> choices{{}};
  for (const std::vector<double>& v : values) {
    std::vector<std::vector<double>> next;
    for (const std::vector<double>& c : choices)
      for (double s : v) {
        next.push_back(c);
        next.back().push_back(s);
      }
    choices = std::move(next);
  }
  return choices;
}

Algorithm2Choices Algorithm2::choices(const Run& r) const {
  Algorithm2Choices c;
  for (std::size_t a = 0; a < r.step1.size(); ++a) c.step1.push_back({step1_fingers_[a], r.step1[a]});
  c.y = to_world(r.y);
  if (r.x) {
    c.x = to_world(*r.x);
    c.step4_region.emplace();
    for (const Vec2& v : step4_region(*r.x).vertices) c.step4_region->push_back(to_world(v));
  }
  if (!step5_fingers_.empty()) c.y_on_edge_of_finger = step5_fingers_[0];
  return c;
}

}  // namespace fcregions
