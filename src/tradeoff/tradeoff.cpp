#include "fcregions/tradeoff.hpp"

#include <algorithm>

#include "base/number_text.hpp"
#include "closure/closure_model.hpp"
#include "fcregions/error.hpp"
#include "fcregions/solve.hpp"
#include "quality/quality.hpp"
#include "tradeoff/binding.hpp"
#include "tradeoff/q_max_bound.hpp"

namespace fcregions {
namespace {

// The probes of q_max: solve() at q_max (1 + kProbeMargin), at most kProbes
// times, each one that finds regions restarting the search from them. The
// margin is the relative resolution to which q_max is checked against the
// method; a few probes suffice (one was always enough on the tests'
// problems).
constexpr double kProbeMargin = 1e-6;
constexpr std::size_t kProbes = 4;

// q_max: the best single grasp within the regions of `first` (the plain
// answer), then the probes: the method itself just above q_max. Regions
// it finds there hold better grasps: the search restarts from them.
BestGrasp probed_q_max(const Problem& problem, Method method, const Result& first) {
  BestGrasp q_max =
      best_single_grasp(problem, first.status == Status::found ? box_of(first.regions) : std::vector<Interval>{});
  for (std::size_t probe = 0; probe < kProbes && q_max.epsilon > 0; ++probe) {
    Problem above = problem;
    above.min_quality = q_max.epsilon * (1 + kProbeMargin);
    const Result r = solve(above, method);
    if (r.status != Status::found) break;
    BestGrasp better = best_single_grasp(problem, box_of(r.regions));
    if (!(better.epsilon > q_max.epsilon)) break;  // cannot happen: its worst grasp keeps the probe's q
    better.probes = q_max.probes + 1;
    q_max = better;
  }
  return q_max;
}

// The result at p.q: `first` at q = 0, none at q_max (`last`), else solve().
Result result_at(const Problem& problem, Method method, const Result& first, double q, bool last) {
  if (q == 0) return first;
  if (last) {
    // At q_max the one grasp known to keep q is the best one: regions of
    // length 0, no answer (solve() answers none below tol::kRegion * L).
    Result r;
    r.problem = problem.name;
    r.method = to_string(method);
    r.status = Status::none;
    r.reason = "q_max: the best grasp found, of quality " + exact_number(q) +
               ", is the only grasp known to keep it (regions of length 0); not solved";
    return r;
  }
  Problem at = problem;
  at.min_quality = q;
  return solve(at, method);
}

// The point's bounds and binding from its found result.
void bound_point(TradeoffPoint& p, Method method, const ClosureModel& closure, double rho) {
  const Result& r = p.result;
  if (r.status != Status::found) return;
  p.lower = r.min_length();
  if (r.bounds && r.bounds->kind == LengthBounds::Kind::proven) {
    p.upper = r.bounds->upper;
    p.upper_is = "proven";
  } else if (method == Method::global && p.q == 0 && !r.bounds) {
    p.upper = r.min_length();  // global's exact optimum over the FC-space
    p.upper_is = "exact";
  }
  p.binds = binding_of(closure, rho, p.q, r);
}

// The envelopes (tradeoff.hpp).
void add_envelopes(std::vector<TradeoffPoint>& points) {
  const std::size_t n = points.size();
  for (std::size_t k = 0; k < n; ++k) {
    TradeoffPoint& p = points[k];
    if (p.upper) p.upper_envelope = k > 0 && points[k - 1].upper_envelope
                                        ? std::min(*p.upper, *points[k - 1].upper_envelope)
                                        : *p.upper;
    else if (k > 0) p.upper_envelope = points[k - 1].upper_envelope;
  }
  for (std::size_t k = n; k-- > 0;) {
    TradeoffPoint& p = points[k];
    const TradeoffPoint* next = k + 1 < n ? &points[k + 1] : nullptr;
    p.lower_envelope = next ? next->lower_envelope : 0.0;
    p.lower_from = next ? next->lower_from : std::nullopt;
    if (p.lower && *p.lower >= p.lower_envelope) {
      p.lower_envelope = *p.lower;
      p.lower_from = k;
    }
  }
}

// The knees: a found point at q > 0 whose binding differs from the previous one's.
void mark_knees(std::vector<TradeoffPoint>& points) {
  const TradeoffPoint* previous = nullptr;
  for (TradeoffPoint& p : points) {
    if (!p.binds || p.q == 0) continue;
    p.knee = previous && previous->binds->label != p.binds->label;
    previous = &p;
  }
}

}  // namespace

Tradeoff tradeoff_curve(const Problem& problem, Method method, std::size_t points) {
  if (points < 2) throw InputError("points", "must be at least 2 (q = 0 and q_max)");
  validate(problem);
  Problem plain = problem;
  plain.min_quality = std::nullopt;
  Tradeoff curve;
  curve.problem = problem.name;
  curve.method = to_string(method);
  const Result first = solve(plain, method);
  curve.q_max = probed_q_max(problem, method, first);
  curve.q_max.upper = q_max_upper(problem, curve.q_max.epsilon).upper;
  const ClosureModel closure(build_grasp_model(problem));
  const double rho = torque_scale(problem);
  for (std::size_t k = 0; k < points; ++k) {
    TradeoffPoint p;
    p.q = k + 1 == points ? curve.q_max.epsilon : curve.q_max.epsilon * static_cast<double>(k) / (points - 1);
    p.result = result_at(problem, method, first, p.q, k + 1 == points);
    bound_point(p, method, closure, rho);
    curve.points.push_back(std::move(p));
  }
  add_envelopes(curve.points);
  mark_knees(curve.points);
  return curve;
}

}  // namespace fcregions
