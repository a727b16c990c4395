#include "methods/optimize.hpp"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "base/tolerance.hpp"
#include "constraints/constraints.hpp"
#include "methods/polish.hpp"
#include "methods/subspace_program.hpp"
#include "quality/quality.hpp"
#include "quality/quality_frame.hpp"
#include "solvers/nlopt_program.hpp"
#include "subspaces/algorithm2.hpp"
#include "subspaces/subspaces.hpp"

namespace fcregions {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Local starts per subspace and order: the best two of the global stage.
constexpr std::size_t kStarts = 2;

// Where one SLSQP run ended, with its result code and evaluations.
struct LocalResult {
  std::vector<double> x;
  int code = 0;  // nlopt::result
  int evaluations = 0;
};

LocalResult refine(const SubspaceProgram& program, std::vector<double> x) {
  // Roundoff-limited and failed runs keep their last point; the caller
  // rebuilds the box from it and keeps it only if it is better.
  nlopt::opt opt = program.slsqp();
  LocalResult out;
  out.x = nlopt_program::optimize_from(opt, std::move(x));
  out.code = opt.last_optimize_result();
  out.evaluations = opt.get_numevals();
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
  double to_beat() const { return subspace_ ? tol::tie_bound(best_.placement.min_length, L_) : tol::kRegion * L_; }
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
// constraints/constraints.hpp; the limits NLopt kept leave nothing to fit
// but its tolerance), or nothing when its centre breaks one.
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
  const SubspaceProgram program(algorithm, limited, allowed, order);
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
  const SubspaceProgram& program;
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
  const SubspaceProgram program(algorithm, limited, allowed, order, true);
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
  program.constrain(opt);
  ThresholdConstraint quality{program, frame};
  opt.add_inequality_constraint(below_threshold, &quality, 0.0);
  x = nlopt_program::optimize_from(opt, std::move(x));
  const std::optional<std::vector<Interval>> end = shrunk_to(limited, frame, program.ends(x));
  if (!end || !fit_distances(limited, *end) ||
      !tol::longer(min_length(*end), min_length(*start), limited.length_scale()))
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
    // its own (methods/polish.hpp, from slid starts too), competes as the
    // answer (the combination search fits both and keeps the longer).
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
