#include "methods/optimize.hpp"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "subspaces/algorithm2.hpp"
#include "constraints/constraints.hpp"
#include "methods/polish.hpp"
#include "solvers/nlopt_program.hpp"
#include "quality/quality.hpp"
#include "quality/quality_frame.hpp"
#include "subspaces/subspaces.hpp"
#include "base/tolerance.hpp"

namespace fcregions {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Local starts per subspace and order: the best two of the global stage.
constexpr std::size_t kStarts = 2;
using nlopt_program::Row;

// One subspace and one order, as NLopt sees it. Variables, all lengths / L:
// x = [q: the step-1 arc lengths, then Y in plane coordinates ((Y - centre
//      of mass) / L, algorithm2.hpp) or Y's arc length on its edge; a_f, b_f
//      of each finger on a shared edge or in a distance limit; z].
// The affine rows keep every region within its construction and allowed
// interval; the distance limits are smooth constraints on the a_f, b_f of
// their two fingers (kinematics.hpp: four per bound).
class Program {
 public:
  // every_end: every finger's a_f, b_f are variables (the threshold's
  // program), not only those of shared edges and distance limits.
  Program(const Algorithm2& algorithm, const Problem& problem, const std::vector<Interval>& allowed,
          const EdgeOrder& order, const std::vector<DistanceLimit>& distances, bool every_end = false)
      : algorithm_(algorithm), problem_(problem), L_(problem.length_scale()), order_(order), distances_(distances) {
    m1_ = algorithm.step1_fingers().size();
    m_ = m1_ + algorithm.step5_size();
    std::vector<std::size_t> slotted;
    for (const std::vector<std::size_t>& chain : order) slotted.insert(slotted.end(), chain.begin(), chain.end());
    std::vector<std::size_t> more;
    for (const DistanceLimit& d : distances) more.insert(more.end(), {d.i, d.j});
    if (every_end)
      for (std::size_t f = 0; f < allowed.size(); ++f) more.push_back(f);
    for (std::size_t f : more)
      if (std::find(slotted.begin(), slotted.end(), f) == slotted.end()) slotted.push_back(f);
    slot_.assign(allowed.size(), -1);
    for (std::size_t s = 0; s < slotted.size(); ++s) slot_[slotted[s]] = static_cast<int>(m_ + 2 * s);
    n_ = m_ + 2 * slotted.size() + 1;
    bounds(allowed);
    rows(allowed);
  }

  std::size_t size() const { return n_; }
  // Whether every coefficient is a finite number (not so when the
  // construction overflows): NLopt runs only on programs that are.
  bool finite() const {
    for (const Row& r : rows_) {
      if (!std::isfinite(r.constant)) return false;
      for (double c : r.coef)
        if (!std::isfinite(c)) return false;
    }
    return true;
  }
  const std::vector<Row>& constraints() const { return rows_; }
  const std::vector<DistanceLimit>& distances() const { return distances_; }
  std::size_t distance_constraint_count() const { return nlopt_program::distance_constraint_count(distances_); }
  // The distance constraints at x (<= 0 when kept), in units of L^2, and
  // their gradients (n_ per constraint) when `grad` is not null.
  void distance_constraints(double* result, const double* x, double* grad) const {
    nlopt_program::distance_constraints(problem_, distances_, slot_, L_, n_, x, result, grad);
  }
  // The regions of the fingers in a distance limit at x, cut to `box` (the
  // construction's regions there); the other regions as in `box`.
  std::vector<Interval> with_limited_ends(const std::vector<double>& x, std::vector<Interval> box) const {
    for (const DistanceLimit& d : distances_)
      for (std::size_t f : {d.i, d.j}) {
        const Interval nlopt{x[slot_[f]] * L_, x[slot_[f] + 1] * L_};
        box[f] = {std::max(box[f].lo, nlopt.lo), std::min(box[f].hi, std::max(nlopt.hi, nlopt.lo))};
        box[f].hi = std::max(box[f].hi, box[f].lo);
      }
    return box;
  }
  // The regions [a_f, b_f] of the variables (every_end programs).
  std::vector<Interval> ends(const std::vector<double>& x) const {
    std::vector<Interval> box;
    for (int s : slot_) box.push_back({x[s] * L_, x[s + 1] * L_});
    return box;
  }
  const std::vector<double>& lower() const { return lower_; }
  const std::vector<double>& upper() const { return upper_; }

  // The step-1 arc lengths and Y of the variables.
  std::vector<double> step1(const std::vector<double>& x) const {
    std::vector<double> s;
    for (std::size_t a = 0; a < m1_; ++a) s.push_back(x[a] * L_);
    return s;
  }
  Vec2 y_of(const std::vector<double>& x) const {
    if (m_ - m1_ == 1) return algorithm_.point_y({x[m1_] * L_});
    return {x[m1_], x[m1_ + 1]};
  }

  // The start of a run: its parameters, its regions for the shared fingers
  // and z at its shortest region, which satisfies every constraint.
  std::vector<double> start(const Algorithm2::Run& run) const {
    std::vector<double> x(n_, 0.0);
    for (std::size_t a = 0; a < m1_; ++a) x[a] = run.step1[a] / L_;
    if (m_ - m1_ == 1) {
      x[m1_] = algorithm_.step5_of(run.y)[0] / L_;
    } else {
      x[m1_] = run.y.x();
      x[m1_ + 1] = run.y.y();
    }
    for (std::size_t f = 0; f < slot_.size(); ++f)
      if (slot_[f] >= 0) {
        x[slot_[f]] = run.placement.box[f].lo / L_;
        x[slot_[f] + 1] = run.placement.box[f].hi / L_;
      }
    x[n_ - 1] = run.placement.min_length / L_;
    for (std::size_t v = 0; v < n_; ++v) x[v] = std::clamp(x[v], lower_[v], upper_[v]);
    return x;
  }

 private:
  // The directional regions (in units of L) at the parameters q; NaN when
  // X does not exist there.
  std::vector<Interval> regions_at(const std::vector<double>& q) const {
    std::vector<double> x(n_, 0.0);
    std::copy(q.begin(), q.end(), x.begin());
    const Vec2 nowhere = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
    std::vector<Interval> r = algorithm_.directional_regions(algorithm_.point_x(step1(x)).value_or(nowhere), y_of(x));
    for (Interval& iv : r) iv = {iv.lo / L_, iv.hi / L_};
    return r;
  }

  void bounds(const std::vector<Interval>& allowed) {
    lower_.assign(n_, -HUGE_VAL);
    upper_.assign(n_, HUGE_VAL);
    for (std::size_t a = 0; a < m1_; ++a) {
      const Interval& iv = allowed[algorithm_.step1_fingers()[a]];
      lower_[a] = iv.lo / L_;
      upper_[a] = iv.hi / L_;
    }
    for (std::size_t f = 0; f < slot_.size(); ++f)
      if (slot_[f] >= 0)
        for (int e : {0, 1}) {
          lower_[slot_[f] + e] = allowed[f].lo / L_;
          upper_[slot_[f] + e] = allowed[f].hi / L_;
        }
  }

  void rows(const std::vector<Interval>& allowed) {
    // The pinned ends as affine functions of q, from the construction's
    // values at q = 0 and at the unit points.
    const std::vector<Interval> base = regions_at(std::vector<double>(m_, 0.0));
    std::vector<std::vector<Interval>> unit;
    for (std::size_t k = 0; k < m_; ++k) {
      std::vector<double> q(m_, 0.0);
      q[k] = 1.0;
      unit.push_back(regions_at(q));
    }
    // sign * (the pinned end of finger f) as a row.
    auto end_row = [&](std::size_t f, bool upper, double sign) {
      const double at_zero = upper ? base[f].hi : base[f].lo;
      Row r{std::vector<double>(n_, 0.0), sign * at_zero};
      for (std::size_t k = 0; k < m_; ++k) r.coef[k] = sign * ((upper ? unit[k][f].hi : unit[k][f].lo) - at_zero);
      return r;
    };
    auto constant_row = [&](double c) { return Row{std::vector<double>(n_, 0.0), c}; };
    const std::size_t z = n_ - 1;
    for (std::size_t f = 0; f < allowed.size(); ++f) {
      const bool lo_pinned = std::isfinite(base[f].lo), hi_pinned = std::isfinite(base[f].hi);
      if (slot_[f] >= 0) {
        const std::size_t a = slot_[f], b = slot_[f] + 1;
        Row length = constant_row(0.0);  // z - b + a <= 0
        length.coef[z] = 1, length.coef[b] = -1, length.coef[a] = 1;
        rows_.push_back(length);
        if (lo_pinned) {  // lo(q) - a <= 0
          Row r = end_row(f, false, 1.0);
          r.coef[a] -= 1;
          rows_.push_back(r);
        }
        if (hi_pinned) {  // b - hi(q) <= 0
          Row r = end_row(f, true, -1.0);
          r.coef[b] += 1;
          rows_.push_back(r);
        }
        continue;
      }
      // z - upper + lower <= 0 for every pair of candidate ends.
      std::vector<Row> uppers{constant_row(-allowed[f].hi / L_)}, lowers{constant_row(allowed[f].lo / L_)};
      if (hi_pinned) uppers.push_back(end_row(f, true, -1.0));
      if (lo_pinned) lowers.push_back(end_row(f, false, 1.0));
      for (const Row& u : uppers)
        for (const Row& l : lowers) {
          Row r{std::vector<double>(n_, 0.0), u.constant + l.constant};
          for (std::size_t v = 0; v < n_; ++v) r.coef[v] = u.coef[v] + l.coef[v];
          r.coef[z] += 1;
          rows_.push_back(r);
        }
    }
    for (const std::vector<std::size_t>& chain : order_)
      for (std::size_t k = 0; k + 1 < chain.size(); ++k) {  // b_p + gap - a_q <= 0
        Row r = constant_row(problem_.min_gap / L_);
        r.coef[slot_[chain[k]] + 1] = 1;
        r.coef[slot_[chain[k + 1]]] = -1;
        rows_.push_back(r);
      }
  }

  const Algorithm2& algorithm_;
  const Problem& problem_;
  double L_;
  EdgeOrder order_;
  std::vector<DistanceLimit> distances_;
  std::size_t m1_ = 0, m_ = 0, n_ = 0;
  std::vector<int> slot_;  // per finger: index of a_f (b_f follows), -1 when not a variable
  std::vector<Row> rows_;
  std::vector<double> lower_, upper_;
};

void constraints(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
  nlopt_program::rows_at(static_cast<const Program*>(data)->constraints(), m, result, n, x, grad);
}

void distance_constraints(unsigned, double* result, unsigned, const double* x, double* grad, void* data) {
  static_cast<const Program*>(data)->distance_constraints(result, x, grad);
}

struct LocalResult {
  std::vector<double> x;
  int code = 0;  // nlopt::result
  int evaluations = 0;
};

LocalResult refine(const Program& program, std::vector<double> x) {
  nlopt::opt opt = nlopt_program::slsqp_maximising_z(program.lower(), program.upper());
  opt.add_inequality_mconstraint(constraints, const_cast<Program*>(&program),
                                 std::vector<double>(program.constraints().size(), tol::kSolver));
  if (program.distance_constraint_count() > 0)
    opt.add_inequality_mconstraint(distance_constraints, const_cast<Program*>(&program),
                                   std::vector<double>(program.distance_constraint_count(), tol::kSolver));
  LocalResult out;
  double value = 0;
  try {
    opt.optimize(x, value);
  } catch (const std::exception&) {
    // Roundoff-limited and failed runs keep their last point; the caller
    // rebuilds the box from it and keeps it only if it is better.
  }
  out.code = opt.last_optimize_result();
  out.evaluations = opt.get_numevals();
  out.x = std::move(x);
  return out;
}

struct Candidate {
  Placement placement;
  Algorithm2Choices choices;
  NloptSummary nlopt;
  // Where it came from: the subspace (index into run_optimize's
  // algorithms), the order, and Algorithm 2's free choices.
  std::size_t algorithm = 0, order = 0;
  std::vector<double> step1;
  Vec2 y = Vec2::Zero();
};

// The best box so far. A candidate replaces it only when longer by more than
// the resolution of every length check (tol::kConstraint * L), and the first
// must beat the shortest region a method reports (tol::kRegion * L): rounding
// never decides between equally long boxes (the first one found stays,
// whatever frame the problem is in).
class Incumbent {
 public:
  explicit Incumbent(double length_scale) : L_(length_scale) {}
  double to_beat() const { return subspace_ ? best_.placement.min_length + tol::kConstraint * L_ : tol::kRegion * L_; }
  void consider(const Subspace& s, Candidate c) {
    if (c.placement.min_length > to_beat()) {
      subspace_ = s;
      best_ = std::move(c);
    }
  }
  const std::optional<Subspace>& subspace() const { return subspace_; }
  const Candidate& best() const { return best_; }

 private:
  double L_;
  std::optional<Subspace> subspace_;
  Candidate best_;
};

// One (subspace, order) of the branch and bound, with its upper bound on the
// min length (Algorithm2::length_bound, and the regions laid in
// Algorithm2::reach in that order).
struct Item {
  double bound;
  std::size_t algorithm, order;
};

// Every (subspace, order), by decreasing bound.
std::vector<Item> by_bound(const std::vector<Algorithm2>& algorithms, const std::vector<EdgeOrder>& orders,
                           double min_gap) {
  std::vector<Item> queue;
  for (std::size_t a = 0; a < algorithms.size(); ++a) {
    const double bound = algorithms[a].length_bound();
    const std::vector<Interval> reach = algorithms[a].reach();
    for (std::size_t o = 0; o < orders.size(); ++o) {
      // NaN would break the sort's ordering; no regions are known there.
      const double b = std::min(bound, place_regions(reach, orders[o], min_gap).min_length);
      queue.push_back({std::isnan(b) ? -kInf : b, a, o});
    }
  }
  std::stable_sort(queue.begin(), queue.end(), [](const Item& a, const Item& b) { return a.bound > b.bound; });
  return queue;
}

struct Effort {
  std::size_t local_runs = 0;
  int evaluations = 0;
};

// The placement within the distance limits of `limited` (fitted to them,
// kinematic_limits.hpp; the limits NLopt kept leave nothing to fit but its
// tolerance), or nothing when its centre breaks one.
std::optional<Placement> within_limits(const Problem& limited, Placement p) {
  if (limited.distances.empty()) return p;
  const std::optional<std::vector<Interval>> fitted = fit_distances(limited, p.box);
  if (!fitted) return std::nullopt;
  p.box = *fitted;
  p.min_length = kInf;
  for (const Interval& r : p.box) p.min_length = std::min(p.min_length, r.length());
  return p;
}

// One (subspace, order): the global stage runs the heuristic's choices, best
// first; the local stage refines the best kStarts of them with SLSQP.
// `limited` is the problem with the distance limits the method honours.
void explore(const Algorithm2& algorithm, const EdgeOrder& order, const Item& item, const Problem& limited,
             const std::vector<Interval>& allowed, Incumbent& incumbent, Effort& effort) {
  const Subspace& s = algorithm.subspace();
  std::vector<Algorithm2::Run> runs;
  for (const std::vector<double>& choice : algorithm.step1_choices()) {
    Algorithm2::Run run = algorithm.run(choice, &order);
    if (run.x && std::isfinite(run.placement.min_length)) runs.push_back(std::move(run));
  }
  if (runs.empty()) return;
  std::stable_sort(runs.begin(), runs.end(), [](const Algorithm2::Run& a, const Algorithm2::Run& b) {
    return a.placement.min_length > b.placement.min_length;
  });
  if (runs.front().failed_step == 0)
    if (std::optional<Placement> p = within_limits(limited, runs.front().placement))
      incumbent.consider(s, {*p, algorithm.choices(runs.front()), {}, item.algorithm, item.order, runs.front().step1,
                             runs.front().y});
  const Program program(algorithm, limited, allowed, order, limited.distances);
  if (!program.finite()) return;
  for (std::size_t r = 0; r < std::min(kStarts, runs.size()); ++r) {
    const LocalResult local = refine(program, program.start(runs[r]));
    ++effort.local_runs;
    effort.evaluations += local.evaluations;
    const Algorithm2::Run refined = algorithm.run_at(program.step1(local.x), program.y_of(local.x), &order);
    if (refined.failed_step != 0) continue;
    Placement placed = refined.placement;
    placed.box = program.with_limited_ends(local.x, placed.box);
    if (std::optional<Placement> p = within_limits(limited, placed))
      incumbent.consider(s, {*p, algorithm.choices(refined), {NloptRun{"LD_SLSQP", local.code, local.evaluations, r}},
                             item.algorithm, item.order, refined.step1, refined.y});
  }
}

// The box shrunk about its centre as little as keeps the threshold and the
// constraints (the boxes are nested, so the worst quality only rises, and
// gaps to the neighbours on an edge only widen, as it shrinks); nothing
// when the centre grasp itself breaks one.
std::optional<std::vector<Interval>> shrunk_to(const Problem& problem, const QualityFrame& frame,
                                               const std::vector<Interval>& box) {
  auto about_centre = [&](double s) {  // s = 0: the box, 1: its centre
    std::vector<Interval> b = box;
    for (Interval& r : b) {
      const double mid = r.lo + (r.hi - r.lo) / 2, half = (1 - s) * (r.hi - r.lo) / 2;
      r = {std::max(r.lo, mid - half), std::min(r.hi, mid + half)};
    }
    return b;
  };
  auto keeps = [&](double s) {
    const std::vector<Interval> b = about_centre(s);
    return !constraint_violation(problem, b) && frame.keeps(frame.low(b), frame.high(b));
  };
  for (const Interval& r : box)
    if (!(r.lo <= r.hi)) return std::nullopt;
  if (!keeps(1.0)) return std::nullopt;
  return about_centre(smallest_keeping(keeps, 0.0, 1.0));
}

// The quality constraint of the threshold program: q - min(c_up(A),
// c_down(B)) <= 0 for the box of the variables (docs/quality.md, Theorem 2).
struct ThresholdConstraint {
  const Program& program;
  const QualityFrame& frame;
};

double below_threshold(unsigned n, const double* x, double*, void* data) {
  const auto& c = *static_cast<const ThresholdConstraint*>(data);
  const std::vector<Interval> box = c.program.ends(std::vector<double>(x, x + n));
  return c.frame.threshold() - std::min(c.frame.up(c.frame.low(box)).value, c.frame.down(c.frame.high(box)).value);
}

// With min_quality q > 0 (docs/quality.md section 7.1): NLopt's COBYLA over
// Algorithm 2's free choices and every region's ends in the best subspace
// and order, maximising z under the construction's rows (each region within
// the construction at those choices), the distance limits and the threshold
// (derivative-free: the corner qualities are piecewise smooth), from the
// best box shrunk about its centre until it keeps q. The longer of that
// start and the run's end (shrunk the same way, which also takes back what
// COBYLA's tolerance left outside a constraint); nothing when the best
// box's centre is below q.
std::optional<std::vector<Interval>> threshold_regions(const Algorithm2& algorithm, const EdgeOrder& order,
                                                       const Problem& limited, const std::vector<Interval>& allowed,
                                                       const Candidate& best, const QualityFrame& frame) {
  const std::optional<std::vector<Interval>> start = shrunk_to(limited, frame, best.placement.box);
  if (!start || !(min_length(*start) > 0)) return start;  // no step to start COBYLA with
  const Program program(algorithm, limited, allowed, order, limited.distances, true);
  if (!program.finite()) return start;
  Algorithm2::Run run;
  run.step1 = best.step1;
  run.y = best.y;
  run.placement.box = *start;
  run.placement.min_length = min_length(*start);
  std::vector<double> x = program.start(run);
  nlopt::opt opt =
      nlopt_program::cobyla(program.lower(), program.upper(), run.placement.min_length / limited.length_scale() / 4);
  opt.set_max_objective([](unsigned n, const double* v, double*, void*) { return v[n - 1]; }, nullptr);
  opt.add_inequality_mconstraint(constraints, const_cast<Program*>(&program),
                                 std::vector<double>(program.constraints().size(), tol::kSolver));
  if (program.distance_constraint_count() > 0)
    opt.add_inequality_mconstraint(distance_constraints, const_cast<Program*>(&program),
                                   std::vector<double>(program.distance_constraint_count(), tol::kSolver));
  ThresholdConstraint quality{program, frame};
  opt.add_inequality_constraint(below_threshold, &quality, 0.0);
  x = nlopt_program::optimize_from(opt, std::move(x));
  const std::optional<std::vector<Interval>> end = shrunk_to(limited, frame, program.ends(x));
  if (!end || !fit_distances(limited, *end) ||
      !(min_length(*end) > min_length(*start) + tol::kConstraint * limited.length_scale()))
    return start;
  return fit_distances(limited, *end);
}

}  // namespace

// Branch and bound over (subspace, order), by decreasing upper bound; the
// rest is skipped once the bound cannot beat the best.
MethodOutcome run_optimize(const SolveContext& context) {
  const Problem& problem = context.problem;
  const GraspModel& model = context.closure.model();
  std::vector<std::size_t> edges;
  for (const Finger& f : problem.fingers) edges.push_back(f.edge);
  const std::vector<EdgeOrder> orders = same_edge_orders(edges);
  std::vector<Algorithm2> algorithms;
  for (const Subspace& s : fc_subspaces(model)) algorithms.emplace_back(problem, model, s, context.allowed);
  const std::vector<Item> queue = by_bound(algorithms, orders, problem.min_gap);
  Problem limited = problem;
  limited.distances = context.distances;
  Incumbent incumbent(problem.length_scale());
  Effort effort;
  std::size_t explored = 0;
  for (const Item& item : queue) {
    if (item.bound <= incumbent.to_beat()) break;
    ++explored;
    explore(algorithms[item.algorithm], orders[item.order], item, limited, context.allowed, incumbent, effort);
  }
  const std::size_t subspaces = algorithms.size();
  MethodOutcome out;
  OptimizeDetails& details = out.details.emplace<OptimizeDetails>();
  details.subspaces = subspaces;
  details.subspaces_and_orders = queue.size();
  details.explored = explored;
  details.local_runs = effort.local_runs;
  details.evaluations = effort.evaluations;
  if (!incumbent.subspace() && !context.distances.empty()) {
    // A local run stays on the side of a minimum distance it starts on, so
    // from every start NLopt can miss the boxes that keep the limits: then
    // optimize's box without them, polished within them as global polishes
    // its own (limit_polish.hpp, from slid starts too), competes as the
    // answer (run_combinations fits both and keeps the longer).
    MethodOutcome free = run_optimize(SolveContext{problem, context.closure, context.allowed});
    if (free.box) {
      free.within_distances = polish_within_distances(context, *free.box, true);
      if (free.within_distances) {
        auto& d = std::get<OptimizeDetails>(free.details);
        d.explored += explored;
        d.local_runs += effort.local_runs;
        d.evaluations += effort.evaluations;
        return free;
      }
    }
  }
  if (!incumbent.subspace()) {
    out.reason = subspaces == 0 ? "no convex FC-subspace: no four primitive forces positively span the plane"
                                : "NLopt found no box of positive size in any of the " + std::to_string(subspaces) +
                                      " subspaces";
    return out;
  }
  const Candidate& best = incumbent.best();
  out.box = best.placement.box;
  details.subspace = subspace_details(model, *incumbent.subspace());
  details.subspace_min_length = best.placement.min_length;
  details.choices = best.choices;
  details.nlopt = best.nlopt;
  if (min_quality(problem) > 0) {
    const QualityFrame frame(context.closure, torque_scale(problem), min_quality(problem), context.allowed);
    out.within_threshold = threshold_regions(algorithms[best.algorithm], orders[best.order], limited,
                                             context.allowed, best, frame);
  }
  return out;
}

}  // namespace fcregions
