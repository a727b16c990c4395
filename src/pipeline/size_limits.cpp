#include "pipeline/size_limits.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>
#include <vector>

#include "pipeline/hand_limits.hpp"
#include "base/number_text.hpp"

namespace fcregions::size_limits {
namespace {

double choose(double n, int k) {
  double c = 1;
  for (int i = 0; i < k; ++i) c = c * (n - i) / (i + 1);
  return n < k ? 0 : c;
}

std::string count(double x) {
  if (!std::isfinite(x)) return "more than 1e308";
  if (x < 1e15) return std::to_string(static_cast<long long>(x));
  return format_number(x, 3);
}

double primitive_forces(const Problem& problem) {
  double p = 0;
  for (std::size_t i = 0; i < problem.fingers.size(); ++i) p += problem.friction_of(i) > 0 ? 2 : 1;
  return p;
}

// Orders of the fingers on shared edges: all of them (the product over edges
// of k!), and the distinguishable ones (k! over the product of m! for each
// class of m interchangeable fingers on the edge: same friction and the same
// allowed interval, as global.cpp swaps them).
struct Orders {
  double all = 1, distinguishable = 1;
};

Orders orders(const Problem& problem) {
  // Each finger's class on its edge: its friction and its allowed interval
  // (none sorts first). Sorted, the fingers of one edge come together in the
  // order of their classes, each class together: the order in which a map
  // of the edges, and of each edge's classes, had visited them (the same
  // products, rounded the same way), without a node a finger (solve() asks
  // this every call).
  using Class = std::tuple<std::size_t, double, bool, double, double>;  // edge, friction, has interval, lo, hi
  std::vector<Class> classes;
  classes.reserve(problem.fingers.size());
  for (std::size_t i = 0; i < problem.fingers.size(); ++i) {
    const std::optional<Interval> allowed = problem.allowed(i);
    classes.emplace_back(problem.fingers[i].edge, problem.friction_of(i), allowed.has_value(),
                         allowed ? allowed->lo : 0.0, allowed ? allowed->hi : 0.0);
  }
  std::sort(classes.begin(), classes.end());
  Orders o;
  int k = 0, j = 0;  // fingers so far on this edge, and in this class
  for (std::size_t x = 0; x < classes.size(); ++x) {
    const bool same_edge = x > 0 && std::get<0>(classes[x]) == std::get<0>(classes[x - 1]);
    k = same_edge ? k + 1 : 1;
    j = same_edge && classes[x] == classes[x - 1] ? j + 1 : 1;
    o.all *= k;
    o.distinguishable *= static_cast<double>(k) / j;
  }
  return o;
}

std::optional<Refusal> too_many_orders(double value, double limit, const std::string& kind, Method method) {
  if (value <= limit) return std::nullopt;
  return Refusal{"finger_orders", value, limit,
                 "the fingers sharing edges can be ordered in " + count(value) + kind + " ways; " + to_string(method) +
                     " accepts at most " + count(limit)};
}

std::optional<Refusal> too_many_sets(const Problem& problem, const std::string& who) {
  const double primitives = primitive_forces(problem);
  const double sets = choose(primitives, 2) + choose(primitives, 3);
  if (sets <= kMaxDependentSets) return std::nullopt;
  return Refusal{"dependent_sets", sets, kMaxDependentSets,
                 "up to " + count(sets) + " dependent force sets from " + count(primitives) + " primitive forces; " +
                     who + " accepts at most " + count(kMaxDependentSets)};
}

}  // namespace

std::optional<Refusal> closure_refusal(const Problem& problem) { return too_many_sets(problem, "the exact test"); }

std::optional<Refusal> refusal(const Problem& problem, Method method) {
  const double pieces = hand_limits::combination_count(problem);
  if (pieces > kMaxPieceCombinations)
    return Refusal{"piece_combinations", pieces, kMaxPieceCombinations,
                   "the annulus pieces of the fingers combine in " + count(pieces) + " ways; " + to_string(method) +
                       " accepts at most " + count(kMaxPieceCombinations)};
  const Orders o = orders(problem);
  if (method == Method::global) {
    if (auto why = too_many_orders(o.all, kMaxListedOrders, "", method)) return why;
    if (auto why = too_many_orders(o.distinguishable, kMaxDistinguishableOrders, " distinguishable", method))
      return why;
    return too_many_sets(problem, to_string(method));
  }
  if (auto why = too_many_orders(o.all, kMaxOrders, "", method)) return why;
  const double primitives = primitive_forces(problem);
  const double visits = 2 * choose(primitives, 4) * o.all;
  if (visits > kMaxSubspaceVisits)
    return Refusal{"subspace_visits", visits, kMaxSubspaceVisits,
                   "up to " + count(visits) + " subspace-and-order pairs from " + count(primitives) +
                       " primitive forces and " + count(o.all) + " finger orders; " + to_string(method) +
                       " accepts at most " + count(kMaxSubspaceVisits) + " (global takes larger problems)"};
  return too_many_sets(problem, to_string(method));
}

}  // namespace fcregions::size_limits
