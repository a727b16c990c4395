// best_single_grasp (tradeoff.hpp): the searches from the box's best start
// and from the best of seeded random grasps, then Subplex from the best
// few ends.

#include "fcregions/tradeoff.hpp"

#include <algorithm>
#include <cstdint>
#include <random>

#include "base/tolerance.hpp"
#include "quality/quality.hpp"
#include "tradeoff/grasp_search.hpp"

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
// Compass searches run from the best distinct starts, and Subplex runs
// (each followed by a compass search) from the best of their ends.
constexpr std::size_t kSearches = 8;
constexpr std::size_t kPolishes = 3;
// Fingers up to which the start's box gives its 2^N corners as starts too.
constexpr std::size_t kCornerFingers = 10;

// The box's search, as the threshold stage's (docs/quality.md section
// 7.1): from the best of its centre and, up to kCornerFingers fingers, its
// corners, within the box. Its starts go to `met` (they join the pool of
// the searches), its end to `ends`.
void search_box(const Feasible& feasible, const Epsilon& epsilon, const std::vector<Interval>& box, double floor_step,
                std::vector<Scored>& met, std::vector<Scored>& ends) {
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
    const auto start =
        std::max_element(met.begin(), met.end(), [](const Scored& a, const Scored& b) { return a.epsilon < b.epsilon; });
    ends.push_back(compass(feasible, epsilon, *start, floor_step, box));
  }
}

// Seeded random feasible grasps, added to `met`.
void sample(const Problem& problem, const Feasible& feasible, const Epsilon& epsilon, std::vector<Scored>& met) {
  const std::size_t starts = met.size();
  std::mt19937_64 rng(kSeed);
  const std::size_t samples = kBaseSamples + kSamplesPerFinger * problem.fingers.size();
  for (std::size_t draw = 0; draw < kDrawsPerSample * samples && met.size() < samples + starts; ++draw) {
    std::vector<double> t;
    for (std::size_t i = 0; i < problem.fingers.size(); ++i) t.push_back(feasible.draw(rng, i));
    if (feasible(t)) met.push_back({epsilon(t), t});
  }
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
  std::vector<Scored> met, ends;
  if (box.size() == problem.fingers.size()) search_box(feasible, epsilon, box, floor_step, met, ends);
  sample(problem, feasible, epsilon, met);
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

}  // namespace fcregions
