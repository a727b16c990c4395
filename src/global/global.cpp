#include "global/global.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <utility>

#include "model/dependent_sets.hpp"
#include "global/bound_order.hpp"
#include "global/set_table.hpp"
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

// One bounding set at a corner grasp: its forces, its torque there, and
// where its lines of action meet (exactly when the torque is 0): a point for
// a triple (the two most transversal lines meet there), the common line
// (through both contacts) for an antiparallel pair.
BoundingSet bounding_set(const Problem& problem, const ClosureModel& closure, const SetRow& set,
                         const std::vector<double>& grasp, BoundingRole role) {
  BoundingSet out;
  out.role = role;
  std::vector<Vec2> contacts, directions;
  for (std::size_t m : set.members) {
    const Primitive& p = closure.model().primitives[m];
    out.forces.push_back(label(p));
    contacts.push_back(problem.polygon.edge(problem.fingers[p.finger].edge).point_at(grasp[p.finger]));
    directions.push_back(p.force);
  }
  out.grasp = grasp;
  out.torque = set.torque.at(grasp);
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

// The sets a search reads, and how: every set's rows read once into a
// BoundOrder, or, from kOnDemandFromPrimitives primitive forces on (about
// 580 sets in general position, P^3 / 24), only those with a bound the
// loops reach, found band by band (OnDemandOrder) into a SetTable. Below
// that, making every set costs no more than the surface's bands and the
// sets made for them. Measured (whole calls without the quality, minima of
// 3 000): from 24 on, star-mu0.02 at N = 16 takes 51 us instead of 85 and
// nearregular-mu0.01 at N = 12 52 instead of 67, while nearregular at
// N = 16, alternate-mu0.1 at 12 and alternate-mu0 at 32 (whose second band
// reads every set) lose 1 to 3 %; from 16 on, nearregular at N = 8 lost
// 17 % and star at N = 8 9 %.
constexpr std::size_t kOnDemandFromPrimitives = 24;

class SearchSets {
 public:
  explicit SearchSets(const ClosureModel& closure)
      : on_demand_(closure.model().primitives.size() >= kOnDemandFromPrimitives &&
                   closure.model().primitives.size() < kMaxKeyedPrimitive) {}

  bool on_demand() const { return on_demand_; }
  SetTable& table() { return table_; }

 private:
  bool on_demand_;
  SetTable table_;
};

// One order of sets as the walk of pair_loops reads it: the sets read
// (bounds non-increasing) and the next one, asked of the order only when
// the walk needs its bound (an on-demand order may have to find a band of
// sets, or run its cursor down every set tied at the cap, to give it).
template <class Order>
class OrderReader {
  static constexpr double kNone = -std::numeric_limits<double>::infinity();

 public:
  explicit OrderReader(Order& order) : order_(&order) {}

  const std::vector<Candidate>& read() const { return read_; }
  // The read sets' rows in the pair LP's frame, made once each (rows()[k] is read()[k]'s).
  const std::vector<PairLp::FrameRow>& rows() const { return rows_; }
  // The next set (none past the last whose bound beats `stop`), fetched on the first ask.
  const std::optional<Candidate>& next(double stop) {
    if (!fetched_) {
      next_ = order_->at(read_.size(), stop);
      fetched_ = true;
    }
    return next_;
  }
  // At least the bound of every set not read, without fetching: the next
  // one's once fetched, else the last read's (+inf before the first).
  double unread_at_most() const {
    if (fetched_) return next_ ? next_->bound : kNone;
    return read_.empty() ? std::numeric_limits<double>::infinity() : read_.back().bound;
  }
  // The order's largest bound (its first set's; kNone without one).
  double best(double stop) {
    if (!read_.empty()) return read_.front().bound;
    return next(stop) ? next_->bound : kNone;
  }
  // The next set is read; `row` is its frame row.
  void take(PairLp::FrameRow row) {
    read_.push_back(*next_);
    rows_.push_back(std::move(row));
    fetched_ = false;
  }

 private:
  Order* order_;
  std::vector<Candidate> read_;
  std::vector<PairLp::FrameRow> rows_;
  std::optional<Candidate> next_;
  bool fetched_ = false;
};

// The pairs of one order, about best first: the two orders of sets (v,
// ccw; w, cw) read as one, the set with the larger bound next (but one of
// each first), each paired with every set of the other order read before
// it; a pair's bound is the smaller of its two sets' (docs/theory.md
// section 8). An unread set can beat the incumbent only with a set of the
// other order, so an order is read on while its next bound and the other's
// best both beat it, and the walk ends when neither order is. It reads the
// pairs whose bound beats the incumbent of their turn, in about the order
// of their bounds (before, the w loop of the first v ran on to its first set
// without a common finger: 98 of the 731 pairs on nearregular-mu0.01 at
// N = 8, where 100 have a bound above the optimum).
template <class Order>
void pair_loops(const GraspModel& model, const DependentRows& sets, const PairLp& lp, Order& ccw, Order& cw,
                GlobalScope scope, double& incumbent, std::optional<GlobalOptimum>& best, GlobalStats& stats) {
  // The closed form bounds the pair's optimum (it is the optimum without
  // order constraints); only a pair whose bound beats the incumbent by more
  // than `tie` (kPairTieUlps with order constraints, else nothing) is
  // solved, and the incumbent rises only to a length that a box attains.
  // The closed form is the least of terms that include both sets' bounds
  // (PairLp::closed_form), so a pair whose bound does not beat the
  // incumbent by more than `tie` is not solved (with order constraints
  // star-mu0.02 at N = 64 had read 71 307 sets for one v within 4 ulps of
  // the incumbent, none of whose pairs could be solved).
  const auto stop = [&] {
    return incumbent +
           (lp.has_order_constraints() ? kPairTieUlps * std::numeric_limits<double>::epsilon() / 2 * incumbent : 0.0);
  };
  // Without order constraints and without a common finger a pair's optimum
  // is its bound: no pair of at most that bound beats it (`attained`).
  double attained = -std::numeric_limits<double>::infinity();
  const auto beats = [&](double bound) { return bound > std::max(stop(), attained); };
  const auto pair = [&](const Candidate& v, const PairLp::FrameRow& v_row, const Candidate& w,
                        const PairLp::FrameRow& w_row, double bound) {
    if (v.set == w.set) return;
    if (scope == GlobalScope::single_subspace &&
        !members_within_one_subspace(model, sets.members[v.set], sets.members[w.set]))
      return;
    ++stats.pairs_solved;
    if (lp.closed_form(v_row, w.set, w_row, v.bound, w.bound) > stop()) {
      std::optional<PairBox> box = lp.solve(v.set, w.set);
      // Without a box, the pair ran the simplex exactly when it has order constraints.
      stats.simplex_solves += box ? box->by_simplex : lp.has_order_constraints();
      if (box && box->length > incumbent) {
        incumbent = box->length;
        best = GlobalOptimum{std::move(*box), set_row(sets, v.set), set_row(sets, w.set), {}};
      }
    }
    if (!lp.has_order_constraints() && lp.disjoint(v_row, w.set)) attained = std::max(attained, bound);
  };
  OrderReader<Order> ccw_reader{ccw}, cw_reader{cw};
  // Whether `a` is read on: every pair with an unread set of `a` has a
  // bound of at most min(a's next bound, b's best), and a's next is
  // fetched only when the last one read (at least it) and b's best beat
  // the incumbent (b's first is fetched for that when b has none read).
  const auto on = [&](OrderReader<Order>& a, OrderReader<Order>& b) {
    if (!beats(a.unread_at_most())) return false;
    const double other = b.best(stop());
    return beats(other) && a.next(stop()) && beats(std::min(a.next(stop())->bound, other));
  };
  const std::vector<Candidate>&read_ccw = ccw_reader.read(), &read_cw = cw_reader.read();
  // The order read next: one set of each first (the other order's next is
  // then not asked for), then the one with the larger next bound.
  const auto next_order = [&]() -> OrderReader<Order>* {
    if (read_ccw.empty() != read_cw.empty()) {
      OrderReader<Order>& unread = read_ccw.empty() ? ccw_reader : cw_reader;
      OrderReader<Order>& other = read_ccw.empty() ? cw_reader : ccw_reader;
      return on(unread, other) ? &unread : on(other, unread) ? &other : nullptr;
    }
    const bool ccw_on = on(ccw_reader, cw_reader), cw_on = on(cw_reader, ccw_reader);
    if (ccw_on && cw_on)
      return ccw_reader.next(stop())->bound >= cw_reader.next(stop())->bound ? &ccw_reader : &cw_reader;
    return ccw_on ? &ccw_reader : cw_on ? &cw_reader : nullptr;
  };
  while (OrderReader<Order>* const reader = next_order()) {
    const bool from_ccw = reader == &ccw_reader;
    const Candidate next = *reader->next(stop());
    PairLp::FrameRow next_row = lp.frame_row(next.set);
    const OrderReader<Order>& other = from_ccw ? cw_reader : ccw_reader;
    for (std::size_t k = 0; k < other.read().size(); ++k) {
      const Candidate& o = other.read()[k];
      const double bound = std::min(next.bound, o.bound);  // non-increasing along `other`
      if (!beats(bound)) break;
      if (from_ccw)
        pair(next, next_row, o, other.rows()[k], bound);
      else
        pair(o, other.rows()[k], next, next_row, bound);
    }
    reader->take(std::move(next_row));
  }
}

// The pairs of one order of the shared-edge fingers whose box beats
// `incumbent`: the best of them goes into `best`, and `incumbent` rises to
// its length. On demand while both orders' first bands are found so.
void search_order(const ClosureModel& closure, SearchSets& sets, const std::vector<Interval>& allowed,
                  EdgeOrder order, double min_gap, GlobalScope scope, double& incumbent,
                  std::optional<GlobalOptimum>& best, GlobalStats& stats) {
  if (sets.on_demand()) {
    const PairLp lp(closure, sets.table().rows(), allowed, order, min_gap);
    if (lp.length_cap() <= incumbent) return;
    OnDemandOrder ccw(closure, lp, sets.table(), true, incumbent), cw(closure, lp, sets.table(), false, incumbent);
    if (ccw.start(incumbent) && cw.start(incumbent)) {
      pair_loops(closure.model(), sets.table().rows(), lp, ccw, cw, scope, incumbent, best, stats);
      return;
    }
  }
  const PairLp lp(closure, closure.rows(), allowed, std::move(order), min_gap);
  if (lp.length_cap() <= incumbent) return;
  auto [ccw, cw] = BoundOrder::of(lp, closure.set_count(), incumbent);
  pair_loops(closure.model(), closure.rows(), lp, ccw, cw, scope, incumbent, best, stats);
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
  SearchSets sets(closure);
  for (EdgeOrder& order : orders) {
    double incumbent = tol::kRegion * closure.model().length_scale;
    std::optional<GlobalOptimum> best;
    search_order(closure, sets, allowed, std::move(order), problem.min_gap, GlobalScope::whole_fc_space, incumbent,
                 best, stats);
    if (best) out.push_back(std::move(best->best.box));
  }
  return out;
}

}  // namespace

std::optional<GlobalOptimum> global_optimum(const Problem& problem, const ClosureModel& closure,
                                            const std::vector<Interval>& allowed, GlobalScope scope) {
  std::optional<GlobalOptimum> best;
  GlobalStats stats;
  double incumbent = tol::kRegion * closure.model().length_scale;
  SearchSets sets(closure);
  for (EdgeOrder& order : edge_orders(problem, allowed)) {
    ++stats.edge_orders;
    search_order(closure, sets, allowed, std::move(order), problem.min_gap, scope, incumbent, best, stats);
  }
  stats.sets = closure.set_count();  // after the search: the rows' size if it made them, else counted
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
