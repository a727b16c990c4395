#include "global/global.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <utility>

#include "model/dependent_sets.hpp"
#include "base/large_array.hpp"
#include "base/radix_sort.hpp"
#include "subspaces/grow.hpp"
#include "methods/polish.hpp"
#include "fcregions/result.hpp"
#include "base/tolerance.hpp"
#include "constraints/constraints.hpp"

namespace fcregions {
namespace {

// Fingers i and j on one edge are interchangeable when they have the same
// primitive forces and the same allowed interval: swapping their positions
// maps every box to a box with the same lengths and the same verdict, so only
// the orders listing them by index are needed.
bool interchangeable(const Problem& problem, const std::vector<Interval>& allowed, std::size_t i, std::size_t j) {
  return problem.friction_of(i) == problem.friction_of(j) && allowed[i].lo == allowed[j].lo &&
         allowed[i].hi == allowed[j].hi;
}

// Every order of the fingers sharing each edge, up to swaps of
// interchangeable fingers.
std::vector<EdgeOrder> edge_orders(const Problem& problem, const std::vector<Interval>& allowed) {
  const std::vector<Finger>& f = problem.fingers;
  bool shared = false;
  for (std::size_t i = 0; i < f.size() && !shared; ++i)
    for (std::size_t j = i + 1; j < f.size() && !shared; ++j) shared = f[i].edge == f[j].edge;
  if (!shared) return {{}};
  std::vector<std::size_t> edges;
  for (const Finger& finger : f) edges.push_back(finger.edge);
  return same_edge_orders(edges, [&](const std::vector<std::size_t>& chain) {
    for (std::size_t a = 0; a < chain.size(); ++a)
      for (std::size_t b = a + 1; b < chain.size(); ++b)
        if (chain[a] > chain[b] && interchangeable(problem, allowed, chain[a], chain[b])) return false;
    return true;
  });
}

struct Candidate {
  std::size_t set;
  double bound;
};

// The sets whose bound beats `floor`, best first (equal bounds by index),
// made on demand. The loops of search_order stop at the first bound that
// does not beat the incumbent (docs/theory.md section 8), usually after a
// few sets: sorting all D of them (O(D log D), 87 360 at N = 64) was most
// of global_optimum's time, and a heap of all D (make_heap, then a pop a
// read) still a fifth of a solve at N = 64. So the kPopsBeforeSort best of
// both orders are picked in one read of every set's row (`of`: a heap of
// the best so far whose root, the worst kept, each better candidate
// replaces; about one comparison a candidate) and served from a heap of
// their own. The others are not kept: only a loop that reads on past the
// best (with order constraints no dominated set stops the w loop: it can
// read thousands) has them made, by a second read of the rows, and sorted
// (writing every candidate of both orders, 2.8 MB at N = 64, was a tenth
// of a solve there). The rest is sorted by radix (base/radix_sort.hpp;
// std::sort of those 81 440 was 7 % of the solve; the radix sort takes
// about 2 ms where it took 3.5 ms): by set, then stably by bound, which is
// the order of `worse` exactly. `worse` is a strict total order, so every
// correct selection and sort of it gives one sequence: the pops',
// std::sort's and this one; and the rest, the candidates worse than the
// worst kept, are exactly those not kept.
class BoundOrder {
  // The best served from a heap before the rest is made and sorted in one
  // go: with chains (no dominated sets, section 8 step 3) the w loop can
  // read thousands of sets, and a pop costs more than its share of a sort.
  static constexpr std::size_t kPopsBeforeSort = 256;

 public:
  // Both orders of `lp`'s `count` sets (which must outlive them).
  static std::pair<BoundOrder, BoundOrder> of(const PairLp& lp, std::size_t count, double floor) {
    std::pair<BoundOrder, BoundOrder> out{BoundOrder(lp, count, true, floor), BoundOrder(lp, count, false, floor)};
    for (std::size_t k = 0; k < count; ++k) {
      double ccw, cw;
      lp.bounds(k, ccw, cw);
      out.first.offer({k, ccw});
      out.second.offer({k, cw});
    }
    out.first.serve();
    out.second.serve();
    return out;
  }

  // The k-th best (from 0), nothing past the last: the best popped first,
  // then, once made and sorted, the rest.
  std::optional<Candidate> at(std::size_t k) {
    while (popped_.size() <= k && !best_.empty()) {
      std::pop_heap(best_.begin(), best_.end(), worse);
      popped_.push_back(best_.back());
      best_.pop_back();
    }
    if (k < popped_.size()) return popped_[k];
    if (!rest_sorted_) {  // a long read: make the rest and sort it at once
      make_rest();
      sort_rest(floor_);
      rest_sorted_ = true;
    }
    if (k - popped_.size() < rest_.size()) return rest_[k - popped_.size()];
    return std::nullopt;
  }

 private:
  BoundOrder(const PairLp& lp, std::size_t count, bool ccw, double floor)
      : lp_(&lp), count_(count), ccw_(ccw), floor_(floor) {
    best_.reserve(kPopsBeforeSort);
  }

  // A strict total order: a lower bound, or an equal one and a later set.
  // Function objects, which the heap algorithms inline (a function passed
  // by name is called through its pointer).
  struct Worse {
    bool operator()(const Candidate& a, const Candidate& b) const {
      return a.bound < b.bound || (a.bound == b.bound && a.set > b.set);
    }
  };
  struct Better {
    bool operator()(const Candidate& a, const Candidate& b) const { return Worse{}(b, a); }
  };
  static constexpr Worse worse{};
  static constexpr Better better{};

  // One set, in index order: kept while fewer than kPopsBeforeSort are,
  // then in place of the worst kept when better (best_ is then a heap of
  // `better`, its root the worst kept).
  void offer(const Candidate& c) {
    if (!(c.bound > floor_)) return;
    if (best_.size() < kPopsBeforeSort) {
      best_.push_back(c);
      if (best_.size() == kPopsBeforeSort) std::make_heap(best_.begin(), best_.end(), better);
      return;
    }
    has_rest_ = true;
    if (worse(best_.front(), c)) {
      std::pop_heap(best_.begin(), best_.end(), better);
      best_.back() = c;
      std::push_heap(best_.begin(), best_.end(), better);
    }
  }

  // After the last offer: best_ becomes a heap of `worse`, for popping.
  void serve() {
    if (has_rest_) worst_kept_ = best_.front();
    std::make_heap(best_.begin(), best_.end(), worse);
  }

  // The candidates not kept: those beating the floor and worse than the
  // worst kept, in index order.
  void make_rest() {
    if (!has_rest_) return;
    rest_.reserve(count_);
    for (std::size_t k = 0; k < count_; ++k) {
      const Candidate c{k, ccw_ ? lp_->ccw_bound(k) : lp_->cw_bound(k)};
      if (c.bound > floor_ && worse(c, worst_kept_)) rest_.push_back(c);
    }
  }

  // rest_ best first: by ascending set, then stably by descending bound,
  // so that equal bounds keep ascending sets (ties are common: on the star
  // family's symmetric hands runs of equal bounds made std::sort of each
  // run cost more than the whole radix sort). Every bound here beats a
  // floor >= 0 (the incumbent, from kRegion * L up), so it is positive (or
  // +inf), never NaN nor -0, and on positive doubles the order of their bit
  // patterns as unsigned integers is the order of the numbers: equal bounds
  // have equal bits, and ~bits puts the larger first. A negative floor (none
  // today) would allow -0 == +0 with different bits: it takes std::sort.
  void sort_rest(double floor) {
    if (!(floor >= 0)) {
      std::sort(rest_.begin(), rest_.end(), better);
      return;
    }
    LargeArray<Candidate> scratch;
    radix_sort(rest_, scratch, [](const Candidate& c) { return static_cast<std::uint64_t>(c.set); });
    radix_sort(rest_, scratch, [](const Candidate& c) {
      std::uint64_t bits;
      std::memcpy(&bits, &c.bound, sizeof bits);
      return ~bits;
    });
  }

  const PairLp* lp_;
  std::size_t count_;
  bool ccw_;
  double floor_;                   // every candidate's bound beats it
  std::vector<Candidate> best_;    // a heap of the kPopsBeforeSort best not yet popped
  std::vector<Candidate> popped_;  // the best popped, best first
  bool has_rest_ = false;          // more than kPopsBeforeSort beat the floor
  Candidate worst_kept_{0, 0.0};   // then the worst of the best
  LargeArray<Candidate> rest_;     // the others, once made: best first
  bool rest_sorted_ = false;
};

// One bounding set at a corner grasp: its forces, its torque there, and
// where its lines of action meet (exactly when the torque is 0): a point for
// a triple (the two most transversal lines meet there), the common line
// (through both contacts) for an antiparallel pair.
BoundingSet bounding_set(const Problem& problem, const ClosureModel& closure, std::size_t set,
                         const std::vector<double>& grasp, BoundingRole role) {
  BoundingSet out;
  out.role = role;
  std::vector<Vec2> contacts, directions;
  for (std::size_t m : closure.members(set)) {
    const Primitive& p = closure.model().primitives[m];
    out.forces.push_back(label(p));
    contacts.push_back(problem.polygon.edge(problem.fingers[p.finger].edge).point_at(grasp[p.finger]));
    directions.push_back(p.force);
  }
  out.grasp = grasp;
  out.torque = closure.torques()[set].at(grasp);
  if (contacts.size() == 2) {
    out.line = std::array<Vec2, 2>{contacts[0], contacts[1]};
    return out;
  }
  std::size_t a = 0, b = 1;
  for (std::size_t x = 0; x < 3; ++x)
    for (std::size_t y = x + 1; y < 3; ++y)
      if (std::abs(cross(directions[x], directions[y])) > std::abs(cross(directions[a], directions[b]))) a = x, b = y;
  const double s = cross(contacts[b] - contacts[a], directions[b]) / cross(directions[a], directions[b]);
  const Vec2 point = contacts[a] + s * directions[a];
  out.point = point;
  return out;
}

}  // namespace

namespace {

// Whether the union of two sets' members (ranges of primitive indices) is
// within one subspace (within_one_subspace).
template <class V, class W>
bool members_within_one_subspace(const GraspModel& model, const V& v, const W& w) {
  std::vector<std::size_t> forces(v.begin(), v.end());
  for (std::size_t m : w)
    if (std::find(forces.begin(), forces.end(), m) == forces.end()) forces.push_back(m);
  if (forces.size() > 4) return false;
  GraspModel four = model;
  four.primitives.clear();
  for (std::size_t m : forces) four.primitives.push_back(model.primitives[m]);
  return forces_span_plane(four) == Closure::fc;
}

}  // namespace

bool within_one_subspace(const GraspModel& model, const DependentSet& v, const DependentSet& w) {
  return members_within_one_subspace(model, v.members, w.members);
}

namespace {

// The pairs of one order (its PairLp) whose box beats `incumbent`: the best
// of them goes into `best`, and `incumbent` rises to its length.
void search_order(const ClosureModel& closure, const PairLp& lp, GlobalScope scope, double& incumbent,
                  std::optional<GlobalOptimum>& best, GlobalStats& stats) {
  if (lp.length_cap() <= incumbent) return;
  auto [ccw, cw] = BoundOrder::of(lp, closure.set_count(), incumbent);
  // The closed form bounds the pair's optimum (it is the optimum without
  // order constraints); only a pair whose bound beats the incumbent by more
  // than `tie` (kPairTieUlps with order constraints, else nothing) is
  // solved, and the incumbent rises only to a length that a box attains.
  // The closed form is the least of terms that include both sets' bounds
  // (PairLp::closed_form), so a set whose bound does not beat the incumbent
  // by more than `tie` solves no pair, nor does any set after it: the loops
  // stop there (with order constraints, where no dominated set ends the w
  // loop, star-mu0.02 at N = 64 read 71 307 sets for one v within 4 ulps
  // of the incumbent, none of whose pairs could be solved).
  const auto tie = [&] {
    return lp.has_order_constraints() ? kPairTieUlps * std::numeric_limits<double>::epsilon() / 2 * incumbent : 0.0;
  };
  for (std::size_t i = 0;; ++i) {
    const std::optional<Candidate> v = ccw.at(i);
    if (!v || v->bound <= incumbent + tie()) break;
    for (std::size_t j = 0;; ++j) {
      const std::optional<Candidate> w = cw.at(j);
      if (!w || w->bound <= incumbent + tie() || v->bound <= incumbent + tie()) break;
      if (w->set == v->set) continue;
      if (scope == GlobalScope::single_subspace &&
          !members_within_one_subspace(closure.model(), closure.members(v->set), closure.members(w->set)))
        continue;
      ++stats.pairs_solved;
      if (lp.closed_form(v->set, w->set) > incumbent + tie()) {
        std::optional<PairBox> box = lp.solve(v->set, w->set);
        // Without a box, the pair ran the simplex exactly when it has order constraints.
        stats.simplex_solves += box ? box->by_simplex : lp.has_order_constraints();
        if (box && box->length > incumbent) {
          incumbent = box->length;
          best = GlobalOptimum{std::move(*box), v->set, w->set, {}};
        }
      }
      // Without order constraints and without a common finger, the pair's
      // optimum is min(v.bound, w.bound), which no later w can beat.
      if (!lp.has_order_constraints() && lp.disjoint(v->set, w->set)) break;
    }
  }
}

// Orders of the shared-edge fingers beyond which best_of_each_order gives
// nothing: each order is a whole pair search, and each of its boxes is
// polished from up to 2^5 + 1 starts (methods/polish.cpp).
constexpr std::size_t kMaxOrderStarts = 6;

// Under distance limits, the best box of each order of the shared-edge
// fingers (none when no finger shares an edge, or more than
// kMaxOrderStarts orders): the limits can keep the best order's box far from
// every box that keeps them, and the polish (methods/polish.hpp) keeps the
// order of its start. Interchangeable fingers (above) count: a distance
// limit may hold one of them and not the other.
std::vector<std::vector<Interval>> best_of_each_order(const Problem& problem, const ClosureModel& closure,
                                                      const std::vector<Interval>& allowed) {
  std::vector<std::size_t> edges;
  for (const Finger& finger : problem.fingers) edges.push_back(finger.edge);
  std::vector<EdgeOrder> orders = same_edge_orders(edges);
  std::vector<std::vector<Interval>> out;
  if (orders.size() < 2 || orders.size() > kMaxOrderStarts) return out;
  GlobalStats stats;
  for (EdgeOrder& order : orders) {
    double incumbent = tol::kRegion * closure.model().length_scale;
    std::optional<GlobalOptimum> best;
    search_order(closure, PairLp(closure, allowed, std::move(order), problem.min_gap), GlobalScope::whole_fc_space,
                 incumbent, best, stats);
    if (best) out.push_back(std::move(best->best.box));
  }
  return out;
}

}  // namespace

std::optional<GlobalOptimum> global_optimum(const Problem& problem, const ClosureModel& closure,
                                            const std::vector<Interval>& allowed, GlobalScope scope) {
  std::optional<GlobalOptimum> best;
  GlobalStats stats;
  stats.sets = closure.set_count();
  double incumbent = tol::kRegion * closure.model().length_scale;
  for (EdgeOrder& order : edge_orders(problem, allowed)) {
    ++stats.edge_orders;
    search_order(closure, PairLp(closure, allowed, std::move(order), problem.min_gap), scope, incumbent, best, stats);
  }
  if (best) best->stats = stats;
  return best;
}

MethodOutcome solve_global(const SolveContext& context) {
  MethodOutcome out;
  const std::optional<GlobalOptimum> optimum = global_optimum(context.problem, context.closure, context.allowed);
  if (!optimum) {
    out.reason = "no independent regions of positive length: no pair of dependent force sets certifies a box "
                 "within the constraints";
    return out;
  }
  const ClosureModel& closure = context.closure;
  const std::vector<Interval>& box = optimum->best.box;
  out.box = box;
  // Under distance limits the box is the bound. The answer is the best of
  // that box, the best box of each order of the shared-edge fingers and
  // optimize's (which keeps the limits in its NLopt run), each polished
  // within the limits from slid starts too, and of optimize's grown and the
  // heuristic's as found and grown (what solve() makes of theirs, so
  // global >= optimize >= heuristic), polished as they are
  // (methods/polish.hpp).
  if (!context.distances.empty()) {
    std::vector<std::pair<std::vector<Interval>, bool>> starts{{box, true}};  // (box, slid starts too)
    const auto add = [&](std::vector<Interval> start, bool slide) {  // once: a start costs up to 2^5 + 1 SLSQP runs
      const auto same = [&](const std::pair<std::vector<Interval>, bool>& b) {
        return std::equal(b.first.begin(), b.first.end(), start.begin(), start.end(),
                          [](const Interval& x, const Interval& y) { return x.lo == y.lo && x.hi == y.hi; });
      };
      if (std::none_of(starts.begin(), starts.end(), same)) starts.emplace_back(std::move(start), slide);
    };
    for (std::vector<Interval>& b : best_of_each_order(context.problem, closure, context.allowed))
      add(std::move(b), true);
    const auto add_method = [&](const MethodOutcome& o, bool slide) {  // as found (slid too), and grown
      if (!o.box || constraint_violation(context.problem, *o.box)) return;
      add(*o.box, slide);
      add(grow_regions(context.problem, closure, *o.box), false);
    };
    const Seeds seeds = context.seeds(context);
    add_method(seeds.optimize, true);
    add_method(seeds.heuristic, false);
    for (const auto& [start, slide] : starts) {
      std::optional<std::vector<Interval>> polished = polish_within_distances(context, start, slide);
      if (polished && (!out.within_distances || min_length(*polished) > min_length(*out.within_distances)))
        out.within_distances = std::move(polished);
    }
  }
  GlobalDetails& details = out.details.emplace<GlobalDetails>();
  details.bounding_sets = std::vector<BoundingSet>{
      bounding_set(context.problem, closure, optimum->ccw_set, closure.low_corner(box), BoundingRole::ccw),
      bounding_set(context.problem, closure, optimum->cw_set, closure.high_corner(box), BoundingRole::cw)};
  const GlobalStats& s = optimum->stats;
  details.search = GlobalSearch{s.sets, s.sets * s.sets, s.pairs_solved, s.simplex_solves, s.edge_orders};
  return out;
}

}  // namespace fcregions
