#include "support/independent_search.hpp"

#include <algorithm>
#include <cmath>

#include "fcregions/closure.hpp"
#include "closure/closure_model.hpp"
#include "quality/quality.hpp"
#include "fcregions/result.hpp"
#include "fcregions/problem.hpp"
#include "constraints/constraints.hpp"

namespace fcregions::test {
namespace {

// Proposals one climb may make: a bound on its time, far above the thousand
// or so it takes to halve its step from 0.1 * L to 1e-8 * L.
constexpr int kMaxProposals = 20000;

// Judges boxes [a_i, a_i + z] of one problem.
class BoxJudge {
 public:
  BoxJudge(const Problem& problem, std::vector<Interval> allowed)
      : problem_(problem),
        model_(build_grasp_model(problem)),
        closure_(model_),
        q_(problem.min_quality.value_or(0.0)),
        rho_(torque_scale(problem)),
        allowed_(std::move(allowed)),
        kinematic_(!problem.distances.empty() ||
                   std::any_of(problem.fingers.begin(), problem.fingers.end(),
                               [](const Finger& f) { return f.workspace && f.workspace->inner_radius > 0; })) {}

  std::size_t size() const { return allowed_.size(); }
  const Interval& allowed(std::size_t i) const { return allowed_[i]; }

  std::vector<Interval> box(const std::vector<double>& a, double z) const {
    std::vector<Interval> out;
    for (double lo : a) out.push_back({lo, lo + z});
    return out;
  }

  // Within every constraint: each region inside its allowed interval and
  // regions on one edge at least min_gap apart, exactly (no slack); with an
  // annulus or distance limits also constraint_violation's checks of them
  // (with its slack).
  bool fits(const std::vector<double>& a, double z) const {
    if (kinematic_ && constraint_violation(problem_, box(a, z))) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (!(a[i] >= allowed_[i].lo && a[i] + z <= allowed_[i].hi)) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
      for (std::size_t j = i + 1; j < a.size(); ++j)
        if (problem_.fingers[i].edge == problem_.fingers[j].edge &&
            std::max(a[j] - (a[i] + z), a[i] - (a[j] + z)) < problem_.min_gap)
          return false;
    return true;
  }

  // The certificate's margin of the box when it fits and every grasp of the
  // closed box is FC; nothing otherwise. With a threshold q > 0: how far the
  // box's worst quality (box_quality) exceeds q, when it does.
  std::optional<double> margin(const std::vector<double>& a, double z) const {
    if (!fits(a, z)) return std::nullopt;
    if (q_ > 0) return above_threshold(box_quality(closure_, rho_, box(a, z)).epsilon);
    const ClosureVerdict v = certify_box(model_, box(a, z));
    if (v.closure != Closure::fc || !v.margin) return std::nullopt;
    return *v.margin;
  }

  // The LP test's margin of grasp a when it is FC and fits (with q > 0: how
  // far its quality exceeds q); nothing otherwise.
  std::optional<double> fc_margin(const std::vector<double>& a) const {
    if (!fits(a, 0.0)) return std::nullopt;
    if (q_ > 0) return above_threshold(grasp_quality(model_, rho_, a).epsilon);
    const ClosureVerdict v = grasp_verdict(model_, a);
    if (v.closure != Closure::fc || !v.margin) return std::nullopt;
    return *v.margin;
  }

 private:
  std::optional<double> above_threshold(double epsilon) const {
    if (!(epsilon >= q_)) return std::nullopt;
    return epsilon - q_;
  }

  const Problem& problem_;
  GraspModel model_;
  ClosureModel closure_;
  double q_, rho_;
  std::vector<Interval> allowed_;
  bool kinematic_;
};

// From the certified box `from`, random proposals: every position moved by
// up to `step` (along one axis or in a random direction) and the length by
// between -step/4 and 3 step/4. A proposal is kept when it is certified and
// raises z + margin / 2: the margin shrinks by at most the length gained
// (a torque of unit forces moves by at most 1 per unit of arc length), so
// this rewards longer boxes and, at one length, deeper ones, which can then
// grow. The step grows by half after a kept proposal (up to `largest`) and
// halves after `patience` rejected ones in a row, until it falls below
// `smallest`. Returns the longest box met.
CertifiedBox climb(const BoxJudge& judge, Rng& rng, const CertifiedBox& from, double largest, double smallest,
                   int patience) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_int_distribution<std::size_t> axis(0, judge.size() - 1);
  std::vector<double> a;
  for (const Interval& iv : from.box) a.push_back(iv.lo);
  const std::optional<double> margin = judge.margin(a, from.length);
  if (!margin) return from;
  double z = from.length, score = z + *margin / 2, step = largest;
  CertifiedBox best = from;
  int rejected = 0;
  for (int proposal = 0; proposal < kMaxProposals && step > smallest; ++proposal) {
    std::vector<double> d(judge.size(), 0.0);
    if (unit(rng) < 0.5) {
      d[axis(rng)] = unit(rng) < 0.5 ? -1.0 : 1.0;
    } else {
      double norm = 0;
      for (double& x : d) {
        x = normal(rng);
        norm += x * x;
      }
      for (double& x : d) x /= std::sqrt(norm);
    }
    const double move = step * unit(rng), z2 = std::max(0.0, z + step * (unit(rng) - 0.25));
    std::vector<double> a2 = a;
    for (std::size_t i = 0; i < a2.size(); ++i) {
      const Interval& iv = judge.allowed(i);
      a2[i] = std::min(std::max(a[i] + move * d[i], iv.lo), iv.hi - z2);
    }
    if (unit(rng) < 1.0 / 3) {  // one region against the nearer end of its allowed interval
      const std::size_t i = axis(rng);
      const Interval& iv = judge.allowed(i);
      a2[i] = a2[i] - iv.lo < iv.hi - z2 - a2[i] ? iv.lo : iv.hi - z2;
    }
    const std::optional<double> m = judge.margin(a2, z2);
    if (m && z2 + *m / 2 > score) {
      a = std::move(a2);
      z = z2;
      score = z + *m / 2;
      if (z > best.length) best = {z, judge.box(a, z)};
      step = std::min(1.5 * step, largest);
      rejected = 0;
    } else if (++rejected >= patience) {
      step /= 2;
      rejected = 0;
    }
  }
  return best;
}

}  // namespace

std::optional<CertifiedBox> certified_search(const Problem& problem, Rng& rng, const SearchOptions& o) {
  std::vector<Interval> allowed;
  for (std::size_t i = 0; i < problem.fingers.size(); ++i) {
    const std::optional<Interval> iv = problem.allowed(i);
    if (!iv) return std::nullopt;
    allowed.push_back(*iv);
  }
  const BoxJudge judge(problem, allowed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  // FC grasps by decreasing margin: the first half of the starts are the
  // deepest inside the FC-space, the rest drawn among all of them.
  std::vector<std::pair<double, std::vector<double>>> fc;
  for (int g = 0; g < o.grasps; ++g) {
    std::vector<double> a;
    for (const Interval& iv : allowed) a.push_back(iv.lo + unit(rng) * iv.length());
    if (const std::optional<double> margin = judge.fc_margin(a)) fc.emplace_back(*margin, std::move(a));
  }
  if (fc.empty()) return std::nullopt;
  std::sort(fc.begin(), fc.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
  std::uniform_int_distribution<std::size_t> any(0, fc.size() - 1);
  const double L = problem.length_scale();
  std::vector<CertifiedBox> climbed;
  for (int s = 0; s < o.starts; ++s) {
    const std::vector<double>& start = fc[s < o.starts / 2 ? std::min<std::size_t>(s, fc.size() - 1) : any(rng)].second;
    climbed.push_back(climb(judge, rng, {0.0, judge.box(start, 0.0)}, 0.1 * L, o.coarse * L, o.patience));
  }
  std::sort(climbed.begin(), climbed.end(), [](const auto& x, const auto& y) { return x.length > y.length; });
  climbed.resize(std::min<std::size_t>(climbed.size(), o.refined));
  CertifiedBox best;
  for (const CertifiedBox& c : climbed) {
    CertifiedBox found = climb(judge, rng, c, 4 * o.coarse * L, o.resolution * L, o.patience);
    if (found.length > best.length) best = std::move(found);
  }
  return best;
}

}  // namespace fcregions::test
