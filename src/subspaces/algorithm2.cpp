#include "subspaces/algorithm2.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "base/number_text.hpp"
#include "base/tolerance.hpp"
#include "geometry/directions.hpp"
#include "subspaces/algorithm2_roles.hpp"

namespace fcregions {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A finger that two of the three roles share, if any.
std::optional<std::size_t> shared_finger(const std::array<std::size_t, 4>& finger,
                                         const std::array<std::size_t, 3>& roles) {
  for (std::size_t a = 0; a < 3; ++a)
    for (std::size_t b = a + 1; b < 3; ++b)
      if (finger[roles[a]] == finger[roles[b]]) return finger[roles[a]];
  return std::nullopt;
}

}  // namespace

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
  // Parallel lines meet nowhere, by the test of dependent_sets.hpp: f_h and
  // f_k of two triples always meet (each triple's third weight is their sine).
  if (lines_parallel(force_[0], force_[1])) return std::nullopt;
  const double c = cross(force_[0], force_[1]);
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
  if (r.failed_step == 0 && !tol::is_region(r.placement.min_length, scale_)) {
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
