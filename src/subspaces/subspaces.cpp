#include "subspaces/subspaces.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/directions.hpp"
#include "model/dependent_sets.hpp"
#include "base/tolerance.hpp"

namespace fcregions {
namespace {

// A minimal positively dependent pair or triple, members increasing or in
// the order they were found, weights normalised to sum 1.
struct Dependence {
  std::array<std::size_t, 3> members{};
  std::array<double, 3> weights{};
  std::size_t size = 0;

  bool has(std::size_t x) const { return weight(x) > 0; }
  double weight(std::size_t x) const {
    for (std::size_t m = 0; m < size; ++m)
      if (members[m] == x) return weights[m];
    return 0.0;
  }
};

std::optional<Dependence> dependence(const std::vector<Vec2>& forces, const std::vector<std::size_t>& members) {
  const std::vector<double> w = dependence_weights(forces);
  if (w.empty()) return std::nullopt;
  Dependence d;
  d.size = w.size();
  std::copy(members.begin(), members.end(), d.members.begin());
  std::copy(w.begin(), w.end(), d.weights.begin());
  return d;
}

// Four forces in the roles h, k, i, j with the weights of v = {h, k, i}
// (k's is 0 when v is the pair {h, i}) and of w = {h, k, j} (h's is 0 when w
// is the pair {k, j}), in that order.
struct Quad {
  std::array<std::size_t, 4> roles{};
  std::array<double, 3> v{};
  std::array<double, 3> w{};
};

// The roles of the four forces of two minimal dependent sets whose union has
// four members, chosen canonically so that every positively spanning set of
// four forces gets one set of roles however it is found (docs/subspaces.md):
//  - two triples: {h, k} = their common pair (h < k), i < j;
//  - a pair and a triple: h = the common force, i = the other of the pair,
//    k < j the others of the triple;
//  - two pairs: v = the pair with the smallest member, h < i and k < j.
Quad roles(Dependence a, Dependence b) {
  std::array<std::size_t, 4> all{};
  std::size_t n = 0;
  for (const Dependence* d : {&a, &b})
    for (std::size_t m = 0; m < d->size; ++m)
      if (std::find(all.begin(), all.begin() + n, d->members[m]) == all.begin() + n) all[n++] = d->members[m];
  std::sort(all.begin(), all.end());
  std::vector<std::size_t> shared;
  for (std::size_t x : all)
    if (a.has(x) && b.has(x)) shared.push_back(x);
  auto others = [&](const Dependence& d) {
    std::vector<std::size_t> o;
    for (std::size_t x : all)
      if (d.has(x) && std::find(shared.begin(), shared.end(), x) == shared.end()) o.push_back(x);
    return o;
  };
  std::size_t h = 0, k = 0, i = 0, j = 0;
  if (shared.size() == 2) {
    if (others(a)[0] > others(b)[0]) std::swap(a, b);
    h = shared[0], k = shared[1], i = others(a)[0], j = others(b)[0];
  } else if (shared.size() == 1) {
    if (a.size == 3) std::swap(a, b);
    h = shared[0], i = others(a)[0], k = others(b)[0], j = others(b)[1];
  } else {
    if (!a.has(all[0])) std::swap(a, b);
    h = others(a)[0], i = others(a)[1], k = others(b)[0], j = others(b)[1];
  }
  return {{h, k, i, j}, {a.weight(h), a.weight(k), a.weight(i)}, {b.weight(h), b.weight(k), b.weight(j)}};
}

// The two minimal dependent subsets of four forces, when there are exactly
// two and together they hold all four: exactly when the four positively span
// the plane. Members are the positions 0..3 in `forces`.
std::optional<Quad> quad_of_four(const std::array<Vec2, 4>& forces) {
  std::vector<Dependence> found;
  for (std::size_t a = 0; a < 4; ++a)
    for (std::size_t b = a + 1; b < 4; ++b) {
      if (auto d = dependence({forces[a], forces[b]}, {a, b})) found.push_back(*d);
      for (std::size_t c = b + 1; c < 4; ++c)
        if (auto d = dependence({forces[a], forces[b], forces[c]}, {a, b, c})) found.push_back(*d);
    }
  if (found.size() != 2) return std::nullopt;
  std::size_t covered = 0;
  for (std::size_t x = 0; x < 4; ++x) covered += found[0].has(x) || found[1].has(x);
  if (covered != 4) return std::nullopt;
  return roles(found[0], found[1]);
}

// A force's range is Limited when it is in both dependent sets: only h (in
// w unless w is the pair {k, j}) and k (in v unless v is the pair {h, i}) can be.
std::array<RangeType, 4> range_types(const Quad& q) {
  auto type = [](bool both) { return both ? RangeType::limited : RangeType::infinite; };
  return {type(q.w[0] > 0), type(q.v[1] > 0), RangeType::infinite, RangeType::infinite};
}

// 0 - a / b: the beta of a weight, never -0.
double neg_ratio(double a, double b) { return 0.0 - a / b; }

Subspace make_subspace(const GraspModel& model, const Quad& q, int sign) {
  Subspace s;
  s.forces = q.roles;
  s.sign = sign;
  s.lambda_i = q.v[2];
  s.lambda_j = q.w[2];
  s.beta_i = {neg_ratio(q.v[0], q.v[2]), neg_ratio(q.v[1], q.v[2])};
  s.beta_j = {neg_ratio(q.w[0], q.w[2]), neg_ratio(q.w[1], q.w[2])};
  s.ranges = range_types(q);
  const bool h_limited = s.ranges[0] == RangeType::limited, k_limited = s.ranges[1] == RangeType::limited;
  // A force only in v is free towards the side where sign * T_v < 0 stays
  // true, one only in w towards sign * T_w > 0 (docs/subspaces.md).
  s.infinite_toward = {h_limited ? 0 : -sign, k_limited ? 0 : sign, -sign, sign};
  auto form = [&](const Beta& b, std::size_t last) {
    AffineForm f{0.0, std::vector<double>(model.finger_count, 0.0)};
    const std::array<std::pair<std::size_t, double>, 3> terms{{{q.roles[0], b.jk}, {q.roles[1], b.kj}, {last, -1.0}}};
    for (const auto& [index, c] : terms) {
      const Primitive& p = model.primitives[index];
      f.constant += c * p.tau0;
      f.coef[p.finger] += c * p.kappa;
    }
    return f;
  };
  s.sigma = form(s.beta_i, q.roles[2]);
  s.epsilon = form(s.beta_j, q.roles[3]);
  return s;
}

void emit(const GraspModel& model, const Quad& q, const std::function<void(const Subspace&)>& visit) {
  visit(make_subspace(model, q, +1));
  visit(make_subspace(model, q, -1));
}

// The paper's Algorithm 1 with closed cones (docs/subspaces.md).
void algorithm1(const GraspModel& model, const std::function<void(const Subspace&)>& visit) {
  const auto& prims = model.primitives;
  const std::size_t n = prims.size();
  std::vector<char> antiparallel(n * n, 0);
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b)
      antiparallel[a * n + b] = a != b && !dependence_weights({prims[a].force, prims[b].force}).empty();
  std::vector<Dependence> cone;
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b) {
      // Step 1: f_a, f_b as f_h, f_k. Parallel or antiparallel ones bound no
      // cone; whether their ranges are Limited is not asked (see the docs).
      // The test of dependent_sets.hpp: no triple holding both counts then.
      if (lines_parallel(prims[a].force, prims[b].force)) continue;
      // Step 2: the forces in the closed cone [-f_h, -f_k], each with its
      // dependent set: the triple {h, k, x} inside, a pair on either ray.
      cone.clear();
      for (std::size_t x = 0; x < n; ++x) {
        if (x == a || x == b) continue;
        if (auto d = dependence({prims[a].force, prims[b].force, prims[x].force}, {a, b, x}))
          cone.push_back(*d);
        else if (antiparallel[a * n + x])
          cone.push_back(Dependence{{a, x, 0}, {0.5, 0.5, 0}, 2});
        else if (antiparallel[b * n + x])
          cone.push_back(Dependence{{b, x, 0}, {0.5, 0.5, 0}, 2});
      }
      // Step 3: every two of them, except two on the same ray (with f_k
      // unused, those do not span the plane), each set of four once.
      for (std::size_t p = 0; p < cone.size(); ++p)
        for (std::size_t q = p + 1; q < cone.size(); ++q) {
          if (cone[p].size == 2 && cone[q].size == 2 && cone[p].members[0] == cone[q].members[0]) continue;
          const Quad quad = roles(cone[p], cone[q]);
          const auto [h, k] = std::minmax(quad.roles[0], quad.roles[1]);
          if (h == a && k == b) emit(model, quad, visit);
        }
    }
}

// Every 4-subset on its own: the reference Algorithm 1 is checked against.
void enumeration(const GraspModel& model, const std::function<void(const Subspace&)>& visit) {
  const auto& prims = model.primitives;
  const std::size_t n = prims.size();
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b)
      for (std::size_t c = b + 1; c < n; ++c)
        for (std::size_t d = c + 1; d < n; ++d) {
          const std::array<std::size_t, 4> set{a, b, c, d};
          std::optional<Quad> q = quad_of_four({prims[a].force, prims[b].force, prims[c].force, prims[d].force});
          if (!q) continue;
          for (std::size_t& r : q->roles) r = set[r];  // increasing: the roles stay canonical
          emit(model, *q, visit);
        }
}

}  // namespace

std::string to_string(RangeType r) { return r == RangeType::limited ? "limited" : "infinite"; }

std::optional<Beta> beta(const Vec2& fi, const Vec2& fj, const Vec2& fk) {
  // sin(a - b) = cross(f_b, f_a) for unit vectors at angles a and b.
  if (lines_parallel(fk, fj)) return std::nullopt;  // as dependent_sets.hpp decides
  const double d = accurate_cross(fk, fj);
  return Beta{accurate_cross(fk, fi) / d, accurate_cross(fi, fj) / d};
}

std::optional<std::array<RangeType, 4>> directional_ranges(const std::array<Vec2, 4>& forces) {
  const std::optional<Quad> q = quad_of_four(forces);
  if (!q) return std::nullopt;
  const std::array<RangeType, 4> types = range_types(*q);
  std::array<RangeType, 4> out{};
  for (std::size_t r = 0; r < 4; ++r) out[q->roles[r]] = types[r];
  return out;
}

double Subspace::margin(const std::vector<double>& t) const {
  return std::min(sign * lambda_i * sigma.at(t), -sign * lambda_j * epsilon.at(t));
}

double Subspace::max_margin(const std::vector<Interval>& box) const {
  // max_t min(g1, g2) = min over theta in [0, 1] of max_t (theta g1 + (1 - theta) g2),
  // with g1 = sign lambda_i sigma and g2 = -sign lambda_j epsilon. The right
  // side is convex and piecewise linear in theta, with breaks only where a
  // coefficient of the mixture changes sign, so its minimum is at 0, 1 or one
  // of those breaks.
  const double a = sign * lambda_i, b = -sign * lambda_j;
  auto mixture_max = [&](double theta) {
    AffineForm m{theta * a * sigma.constant + (1 - theta) * b * epsilon.constant, sigma.coef};
    for (std::size_t f = 0; f < m.coef.size(); ++f)
      m.coef[f] = theta * a * sigma.coef[f] + (1 - theta) * b * epsilon.coef[f];
    return m.max_over(box);
  };
  double best = std::min(mixture_max(0.0), mixture_max(1.0));
  for (std::size_t f = 0; f < sigma.coef.size(); ++f) {
    const double c1 = a * sigma.coef[f], c2 = b * epsilon.coef[f];
    if ((c1 > 0 && c2 < 0) || (c1 < 0 && c2 > 0)) best = std::min(best, mixture_max(c2 / (c2 - c1)));
  }
  return best;
}

Closure Subspace::contains(const std::vector<double>& t, double length_scale) const {
  return classify(margin(t), tol::kMargin * length_scale);
}

void for_each_fc_subspace(const GraspModel& model, const std::function<void(const Subspace&)>& visit,
                          SubspaceSearch search) {
  if (search == SubspaceSearch::algorithm1) algorithm1(model, visit);
  else enumeration(model, visit);
}

std::vector<Subspace> fc_subspaces(const GraspModel& model, SubspaceSearch search) {
  std::vector<Subspace> out;
  for_each_fc_subspace(model, [&](const Subspace& s) { out.push_back(s); }, search);
  return out;
}

double best_margin(const std::vector<Subspace>& subspaces, const std::vector<double>& t) {
  double best = -std::numeric_limits<double>::infinity();
  for (const Subspace& s : subspaces) best = std::max(best, s.margin(t));
  return best;
}

Closure in_fc_space(const std::vector<Subspace>& subspaces, const std::vector<double>& t, double length_scale) {
  return classify(best_margin(subspaces, t), tol::kMargin * length_scale);
}

}  // namespace fcregions
