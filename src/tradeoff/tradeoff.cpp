#include "fcregions/tradeoff.hpp"

#include "closure/closure_model.hpp"
#include "fcregions/solve.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <set>
#include <variant>

#include <nlopt.hpp>

#include "fcregions/error.hpp"
#include "geometry/kinematics.hpp"
#include "base/number_text.hpp"
#include "quality/quality.hpp"
#include "base/tolerance.hpp"
#include "constraints/constraints.hpp"

namespace fcregions {
namespace {

// Random feasible grasps evaluated before the searches: a base and a number
// per finger (a grasp's epsilon costs 1 to 100 us up to 16 fingers, so a
// few hundred cost milliseconds), drawn from at most kDrawsPerSample times
// as many draws (draws that break min_gap or a distance limit are
// rejected). The seed is fixed: the curve is reproducible.
constexpr std::size_t kBaseSamples = 128;
constexpr std::size_t kSamplesPerFinger = 32;
constexpr std::size_t kDrawsPerSample = 20;
constexpr std::uint64_t kSeed = 11;
// Rounds of a compass search (as the threshold stage's: 30 halvings take a
// quarter of a piece below 1e-9 of it, the rest allow moves; on a ridge
// between facets moves can go on in ever smaller gains).
constexpr int kCompassRounds = 200;
// Compass searches run from the best distinct starts, and Subplex runs
// (each followed by a compass search) from the best of their ends.
constexpr std::size_t kSearches = 8;
constexpr std::size_t kPolishes = 3;
// Subplex's budget: per coordinate, plus a floor (as the threshold stage's
// COBYLA runs; a run stopped early only leaves epsilon lower).
constexpr int kPolishEvaluationsPerCoordinate = 100;
constexpr int kMinPolishEvaluations = 300;
// The probes of q_max: solve() at q_max (1 + kProbeMargin), at most kProbes
// times, each one that finds regions restarting the search from them. The
// margin is the relative resolution to which q_max is checked against the
// method; a few probes suffice (one was always enough on the tests'
// problems).
constexpr double kProbeMargin = 1e-6;
constexpr std::size_t kProbes = 4;
// Fingers up to which the start's box gives its 2^N corners as starts too.
constexpr std::size_t kCornerFingers = 10;

// The allowed pieces of every finger, and whether a grasp is feasible:
// every finger in one of its pieces, the point box within the constraints
// (shared edges' order and min_gap), every distance limit kept.
class Feasible {
 public:
  explicit Feasible(const Problem& problem) : problem_(problem) {
    for (std::size_t i = 0; i < problem.fingers.size(); ++i) pieces_.push_back(problem.allowed_pieces(i));
  }
  bool empty() const {
    return std::any_of(pieces_.begin(), pieces_.end(), [](const auto& p) { return p.empty(); });
  }
  // The piece of finger i that holds s, if any.
  std::optional<Interval> piece(std::size_t i, double s) const {
    for (const Interval& p : pieces_[i])
      if (p.lo <= s && s <= p.hi) return p;
    return std::nullopt;
  }
  bool operator()(const std::vector<double>& t) const {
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
  // Finger i uniformly on its allowed set (pieces weighted by length).
  double draw(std::mt19937_64& rng, std::size_t i) const {
    double total = 0;
    for (const Interval& p : pieces_[i]) total += p.length();
    double x = std::uniform_real_distribution<double>(0, total)(rng);
    for (const Interval& p : pieces_[i]) {
      if (x <= p.length()) return p.lo + x;
      x -= p.length();
    }
    return pieces_[i].back().hi;
  }

 private:
  const Edge& edge(std::size_t finger) const { return problem_.polygon.edge(problem_.fingers[finger].edge); }
  const Problem& problem_;
  std::vector<std::vector<Interval>> pieces_;
};

struct Scored {
  double epsilon;
  std::vector<double> grasp;
};

// Compass search: each coordinate moved by +-its step within its bounds,
// a move kept when it stays feasible and raises epsilon; all steps halved
// when no move does, until they are below tol::kConstraint * L or after
// kCompassRounds rounds. The steps start at a quarter of the bounds.
Scored compass(const Feasible& feasible, const std::function<double(const std::vector<double>&)>& epsilon,
               Scored x, double floor_step, const std::vector<Interval>& bounds) {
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

// The compass search within the pieces that hold x.
Scored compass(const Feasible& feasible, const std::function<double(const std::vector<double>&)>& epsilon,
               const Scored& x, double floor_step) {
  std::vector<Interval> bounds;
  for (std::size_t i = 0; i < x.grasp.size(); ++i) bounds.push_back(*feasible.piece(i, x.grasp[i]));
  return compass(feasible, epsilon, x, floor_step, bounds);
}

// NLopt's Subplex (derivative-free, for epsilon's kinks, where a compass
// search can stall: a ridge between two facets rises along no coordinate)
// from x within its pieces; an infeasible grasp scores -1, below every
// epsilon. Returns the best point met.
Scored subplex(const Feasible& feasible, const std::function<double(const std::vector<double>&)>& epsilon,
               const Scored& x, double step_floor) {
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
    const std::function<double(const std::vector<double>&)>* epsilon;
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

// Every facet at which the corner's hemisphere minimum `value` is attained
// (within tol::kBindingQuality: symmetric problems tie), each as the labels
// of the primitive wrenches on its plane: the supporting planes through
// three wrenches with their normal in the hemisphere (docs/quality.md,
// Theorem 1) and the equator's direction. min_support gives one minimiser;
// the label needs them all, or a tie would be a knee.
std::vector<std::vector<std::string>> minimum_facets(const GraspModel& model, const std::vector<Eigen::Vector3d>& w,
                                                     Hemisphere hemisphere, double value) {
  double largest = 0;
  for (const Eigen::Vector3d& x : w) largest = std::max(largest, x.norm());
  const double slack = tol::kHullPlane * largest;
  std::set<std::vector<std::string>> facets;
  auto add = [&](const Eigen::Vector3d& u, double d) {
    if (std::abs(d - value) > tol::kBindingQuality) return;
    std::vector<std::string> on;
    for (std::size_t j = 0; j < w.size(); ++j) {
      const double x = u.dot(w[j]);
      if (x > d + slack) return;  // not a supporting plane
      if (x >= d - slack) on.push_back(label(model.primitives[j]));
    }
    facets.insert(on);
  };
  const Support equator = equator_support(w);
  add(equator.direction, equator.value);
  for (std::size_t i = 0; i < w.size(); ++i)
    for (std::size_t j = i + 1; j < w.size(); ++j)
      for (std::size_t k = j + 1; k < w.size(); ++k) {
        const Eigen::Vector3d a = w[j] - w[i], b = w[k] - w[i];
        const Eigen::Vector3d n = a.cross(b);
        if (!(n.norm() > 0)) continue;
        for (const double side : {1.0, -1.0}) {
          const Eigen::Vector3d u = side * n / n.norm();
          if ((hemisphere == Hemisphere::up && u.z() < 0) || (hemisphere == Hemisphere::down && u.z() > 0)) continue;
          add(u, u.dot(w[i]));
        }
      }
  return {facets.begin(), facets.end()};
}

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : " ") + w;
  return out;
}

// The dependent sets a result's details report: global's bounding sets,
// else the four forces of the subspace.
std::vector<std::vector<std::string>> detail_sets(const MethodDetails& details) {
  std::vector<std::vector<std::string>> sets;
  if (const auto* g = std::get_if<GlobalDetails>(&details)) {
    if (g->bounding_sets)
      for (const BoundingSet& b : *g->bounding_sets) sets.push_back(b.forces);
    return sets;
  }
  std::visit(
      [&](const auto& d) {
        if constexpr (!std::is_same_v<std::decay_t<decltype(d)>, std::monostate> &&
                      !std::is_same_v<std::decay_t<decltype(d)>, GlobalDetails>) {
          if (d.subspace) sets.push_back({d.subspace->forces.begin(), d.subspace->forces.end()});
        }
      },
      details);
  return sets;
}

Binding binding_of(const ClosureModel& closure, double rho, double q, const Result& r) {
  Binding b;
  b.sets = detail_sets(r.details);
  if (q == 0) {
    std::vector<std::string> words;
    for (const auto& set : b.sets) words.push_back("{" + joined(set) + "}");
    b.label = words.empty() ? "force closure" : "sets " + joined(words);
    return b;
  }
  const std::vector<Interval> box = box_of(r.regions);
  std::vector<std::string> parts;
  for (const bool low : {true, false}) {
    const std::vector<double> t = low ? closure.low_corner(box) : closure.high_corner(box);
    const std::vector<Eigen::Vector3d> w = quality_wrenches(closure.model(), rho, t);
    const Support s = min_support(w, low ? Hemisphere::up : Hemisphere::down);
    CornerFacet f;
    f.corner = low ? "low" : "high";
    f.value = s.value;
    f.facets = minimum_facets(closure.model(), w, low ? Hemisphere::up : Hemisphere::down, s.value);
    f.binds = s.value <= q + tol::kBindingQuality;
    if (f.binds) {
      std::vector<std::string> words;
      for (const auto& facet : f.facets) words.push_back("{" + joined(facet) + "}");
      parts.push_back(f.corner + " " + joined(words));
    }
    b.facets.push_back(std::move(f));
  }
  b.label = parts.empty() ? "kinematic limits" : parts.size() == 1 ? parts[0] : parts[0] + "; " + parts[1];
  return b;
}

}  // namespace

BestGrasp best_single_grasp(const Problem& problem, const std::vector<Interval>& box) {
  BestGrasp out;
  const Feasible feasible(problem);
  if (feasible.empty()) return out;
  const GraspModel model = build_grasp_model(problem);
  const double rho = torque_scale(problem);
  const auto epsilon = [&](const std::vector<double>& t) { return grasp_quality(model, rho, t).epsilon; };
  const double floor_step = tol::kConstraint * problem.length_scale();
  // The box's search, as the threshold stage's (docs/quality.md section
  // 7.1): from the best of its centre and, up to kCornerFingers fingers,
  // its corners, within the box. Its starts join the pool below.
  std::vector<Scored> met, ends;
  if (box.size() == problem.fingers.size()) {
    std::vector<double> centre;
    for (const Interval& r : box) centre.push_back((r.lo + r.hi) / 2);
    if (feasible(centre)) met.push_back({epsilon(centre), centre});
    if (box.size() <= kCornerFingers)
      for (std::size_t mask = 0; mask < (std::size_t{1} << box.size()); ++mask) {
        std::vector<double> corner;
        for (std::size_t i = 0; i < box.size(); ++i) corner.push_back(mask >> i & 1 ? box[i].hi : box[i].lo);
        if (feasible(corner)) met.push_back({epsilon(corner), corner});
      }
    if (!met.empty()) {
      const auto start = std::max_element(met.begin(), met.end(),
                                          [](const Scored& a, const Scored& b) { return a.epsilon < b.epsilon; });
      ends.push_back(compass(feasible, epsilon, *start, floor_step, box));
    }
  }
  const std::size_t starts = met.size();
  std::mt19937_64 rng(kSeed);
  const std::size_t samples = kBaseSamples + kSamplesPerFinger * problem.fingers.size();
  for (std::size_t draw = 0; draw < kDrawsPerSample * samples && met.size() < samples + starts; ++draw) {
    std::vector<double> t;
    for (std::size_t i = 0; i < problem.fingers.size(); ++i) t.push_back(feasible.draw(rng, i));
    if (feasible(t)) met.push_back({epsilon(t), t});
  }
  out.sampled = met.size();
  if (met.empty()) return out;
  const auto better = [](const Scored& a, const Scored& b) { return a.epsilon > b.epsilon; };
  std::stable_sort(met.begin(), met.end(), better);
  std::size_t searched = 0;
  for (std::size_t k = 0; k < met.size() && searched < kSearches; ++k) {
    if (k > 0 && met[k].grasp == met[k - 1].grasp) continue;
    ends.push_back(compass(feasible, epsilon, met[k], floor_step));
    ++searched;
  }
  out.searches = ends.size();
  std::stable_sort(ends.begin(), ends.end(), better);
  Scored best = ends.front();
  for (std::size_t k = 0; k < std::min(kPolishes, ends.size()); ++k) {
    const Scored found = compass(feasible, epsilon, subplex(feasible, epsilon, ends[k], floor_step), floor_step);
    if (found.epsilon > best.epsilon) best = found;
  }
  out.epsilon = best.epsilon;
  out.grasp = best.grasp;
  return out;
}

Tradeoff tradeoff_curve(const Problem& problem, Method method, std::size_t points) {
  if (points < 2) throw InputError("points", "must be at least 2 (q = 0 and q_max)");
  validate(problem);
  Problem plain = problem;
  plain.min_quality = std::nullopt;
  Tradeoff curve;
  curve.problem = problem.name;
  curve.method = to_string(method);
  const Result first = solve(plain, method);
  curve.q_max = best_single_grasp(problem, first.status == Status::found ? box_of(first.regions) : std::vector<Interval>{});
  // The probe: the method itself just above q_max. Regions it finds there
  // hold better grasps: the search restarts from them.
  for (std::size_t probe = 0; probe < kProbes && curve.q_max.epsilon > 0; ++probe) {
    Problem above = problem;
    above.min_quality = curve.q_max.epsilon * (1 + kProbeMargin);
    const Result r = solve(above, method);
    if (r.status != Status::found) break;
    BestGrasp better = best_single_grasp(problem, box_of(r.regions));
    if (!(better.epsilon > curve.q_max.epsilon)) break;  // cannot happen: its worst grasp keeps the probe's q
    better.probes = curve.q_max.probes + 1;
    curve.q_max = better;
  }
  const ClosureModel closure(build_grasp_model(problem));
  const double rho = torque_scale(problem);
  for (std::size_t k = 0; k < points; ++k) {
    TradeoffPoint p;
    p.q = k + 1 == points ? curve.q_max.epsilon : curve.q_max.epsilon * static_cast<double>(k) / (points - 1);
    if (p.q == 0) {
      p.result = first;
    } else if (k + 1 == points) {
      // At q_max the one grasp known to keep q is the best one: regions of
      // length 0, no answer (solve() answers none below tol::kRegion * L).
      p.result.problem = problem.name;
      p.result.method = to_string(method);
      p.result.status = Status::none;
      p.result.reason = "q_max: the best grasp found, of quality " + exact_number(p.q) +
                        ", is the only grasp known to keep it (regions of length 0); not solved";
    } else {
      Problem at = problem;
      at.min_quality = p.q;
      p.result = solve(at, method);
    }
    const Result& r = p.result;
    if (r.status == Status::found) {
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
    curve.points.push_back(std::move(p));
  }
  // The envelopes (tradeoff.hpp) and the knees.
  for (std::size_t k = 0; k < points; ++k) {
    TradeoffPoint& p = curve.points[k];
    if (p.upper) p.upper_envelope = k > 0 && curve.points[k - 1].upper_envelope
                                        ? std::min(*p.upper, *curve.points[k - 1].upper_envelope)
                                        : *p.upper;
    else if (k > 0) p.upper_envelope = curve.points[k - 1].upper_envelope;
  }
  for (std::size_t k = points; k-- > 0;) {
    TradeoffPoint& p = curve.points[k];
    const TradeoffPoint* next = k + 1 < points ? &curve.points[k + 1] : nullptr;
    p.lower_envelope = next ? next->lower_envelope : 0.0;
    p.lower_from = next ? next->lower_from : std::nullopt;
    if (p.lower && *p.lower >= p.lower_envelope) {
      p.lower_envelope = *p.lower;
      p.lower_from = k;
    }
  }
  const TradeoffPoint* previous = nullptr;
  for (TradeoffPoint& p : curve.points) {
    if (!p.binds || p.q == 0) continue;
    p.knee = previous && previous->binds->label != p.binds->label;
    previous = &p;
  }
  return curve;
}

}  // namespace fcregions
