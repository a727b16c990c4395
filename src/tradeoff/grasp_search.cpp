#include "tradeoff/grasp_search.hpp"

#include <algorithm>
#include <exception>
#include <nlopt.hpp>

#include "constraints/constraints.hpp"
#include "geometry/kinematics.hpp"

namespace fcregions {

Feasible::Feasible(const Problem& problem) : problem_(problem) {
  for (std::size_t i = 0; i < problem.fingers.size(); ++i) pieces_.push_back(problem.allowed_pieces(i));
}

bool Feasible::empty() const {
  return std::any_of(pieces_.begin(), pieces_.end(), [](const auto& p) { return p.empty(); });
}

std::optional<Interval> Feasible::piece(std::size_t i, double s) const {
  for (const Interval& p : pieces_[i])
    if (p.lo <= s && s <= p.hi) return p;
  return std::nullopt;
}

bool Feasible::operator()(const std::vector<double>& t) const {
  std::vector<Interval> box;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!piece(i, t[i])) return false;
    box.push_back({t[i], t[i]});
  }
  if (constraint_violation(problem_, box)) return false;
  for (const DistanceLimit& d : problem_.distances) {
    const double r = kinematics::distance(edge(d.i), t[d.i], edge(d.j), t[d.j]);
    if ((d.min && r < *d.min) || (d.max && r > *d.max)) return false;
  }
  return true;
}

double Feasible::draw(std::mt19937_64& rng, std::size_t i) const {
  double total = 0;
  for (const Interval& p : pieces_[i]) total += p.length();
  double x = std::uniform_real_distribution<double>(0, total)(rng);
  for (const Interval& p : pieces_[i]) {
    if (x <= p.length()) return p.lo + x;
    x -= p.length();
  }
  return pieces_[i].back().hi;
}

Scored compass(const Feasible& feasible, const Epsilon& epsilon, Scored x, double floor_step,
               const std::vector<Interval>& bounds) {
  std::vector<double> step;
  for (const Interval& b : bounds) step.push_back(b.length() / 4);
  for (int round = 0; round < kCompassRounds && *std::max_element(step.begin(), step.end()) > floor_step; ++round) {
    bool moved = false;
    for (std::size_t i = 0; i < x.grasp.size(); ++i) {
      for (const double sign : {1.0, -1.0}) {
        std::vector<double> y = x.grasp;
        y[i] = std::clamp(y[i] + sign * step[i], bounds[i].lo, bounds[i].hi);
        if (y[i] == x.grasp[i] || !feasible(y)) continue;
        const double e = epsilon(y);
        if (e > x.epsilon) {
          x = {e, y};
          moved = true;
        }
      }
    }
    if (!moved)
      for (double& s : step) s /= 2;
  }
  return x;
}

Scored compass(const Feasible& feasible, const Epsilon& epsilon, const Scored& x, double floor_step) {
  std::vector<Interval> bounds;
  for (std::size_t i = 0; i < x.grasp.size(); ++i) bounds.push_back(*feasible.piece(i, x.grasp[i]));
  return compass(feasible, epsilon, x, floor_step, bounds);
}

Scored subplex(const Feasible& feasible, const Epsilon& epsilon, const Scored& x, double step_floor) {
  const std::size_t n = x.grasp.size();
  std::vector<double> lower, upper, step;
  for (std::size_t i = 0; i < n; ++i) {
    const Interval p = *feasible.piece(i, x.grasp[i]);
    lower.push_back(p.lo);
    upper.push_back(p.hi);
    step.push_back(std::max(p.length() / 8, step_floor));
  }
  struct Data {
    const Feasible* feasible;
    const Epsilon* epsilon;
    Scored best;
  } data{&feasible, &epsilon, x};
  auto objective = [](unsigned m, const double* v, double*, void* raw) {
    Data& d = *static_cast<Data*>(raw);
    const std::vector<double> t(v, v + m);
    if (!(*d.feasible)(t)) return -1.0;
    const double e = (*d.epsilon)(t);
    if (e > d.best.epsilon) d.best = {e, t};
    return e;
  };
  nlopt::opt opt(nlopt::LN_SBPLX, static_cast<unsigned>(n));
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  opt.set_max_objective(objective, &data);
  opt.set_initial_step(step);
  opt.set_xtol_abs(step_floor);
  opt.set_maxeval(kMinPolishEvaluations + kPolishEvaluationsPerCoordinate * static_cast<int>(n));
  std::vector<double> v = x.grasp;
  double value = 0;
  try {
    opt.optimize(v, value);
  } catch (const std::exception&) {
    // A failed run keeps the best point it met.
  }
  return data.best;
}

}  // namespace fcregions
