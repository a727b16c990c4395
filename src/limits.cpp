#include "fcregions/limits.hpp"

#include <cstdio>
#include <map>

namespace fcregions::limits {
namespace {

double choose(double n, int k) {
  double c = 1;
  for (int i = 0; i < k; ++i) c = c * (n - i) / (i + 1);
  return n < k ? 0 : c;
}

std::string count(double x) {
  if (x < 1e15) return std::to_string(static_cast<long long>(x));
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", x);
  return text;
}

}  // namespace

std::optional<std::string> refusal(const Problem& problem, Method method) {
  double primitives = 0;
  std::map<std::size_t, int> per_edge;
  for (std::size_t i = 0; i < problem.fingers.size(); ++i) {
    primitives += problem.friction_of(i) > 0 ? 2 : 1;
    ++per_edge[problem.fingers[i].edge];
  }
  double orders = 1;
  for (const auto& [edge, k] : per_edge)
    for (int j = 2; j <= k; ++j) orders *= j;
  if (orders > kMaxOrders)
    return "the fingers sharing edges can be ordered in " + count(orders) + " ways; every method accepts at most " +
           count(kMaxOrders);
  if (method == Method::global) {
    const double sets = choose(primitives, 2) + choose(primitives, 3);
    if (sets > kMaxDependentSets)
      return "up to " + count(sets) + " dependent force sets from " + count(primitives) +
             " primitive forces; global accepts at most " + count(kMaxDependentSets);
    return std::nullopt;
  }
  const double visits = 2 * choose(primitives, 4) * orders;
  if (visits > kMaxSubspaceVisits)
    return "up to " + count(visits) + " subspace-and-order pairs from " + count(primitives) +
           " primitive forces and " + count(orders) + " finger orders; " + to_string(method) +
           " accepts at most " + count(kMaxSubspaceVisits) + " (global takes larger problems)";
  return std::nullopt;
}

}  // namespace fcregions::limits
