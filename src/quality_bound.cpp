#include "fcregions/quality_bound.hpp"

#include <algorithm>
#include <limits>

namespace fcregions {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The cuts of the relaxation: up[k] asks A_i >= up[k][i] of some finger i,
// down[k] asks B_i <= down[k][i] of some finger i.
struct Cuts {
  std::vector<std::vector<double>> up, down;
};

// The exact depth-first search of the relaxation over the fingers that meet
// each cut (quality_bound.hpp), pruned at the best length found.
class Search {
 public:
  Search(const Cuts& cuts, double floor, std::size_t budget) : cuts_(&cuts), best_(floor), budget_(budget) {}

  // The relaxation's optimum, or a bound above it when the budget ran out;
  // never below the floor.
  double run(std::vector<double> low, std::vector<double> high) { return std::max(best_, node(low, high)); }
  bool exhausted() const { return exhausted_; }
  // The best node whose ranges meet every cut, when one beat the floor.
  bool found() const { return !low_.empty(); }
  double length() const { return best_; }
  const std::vector<double>& low() const { return low_; }
  const std::vector<double>& high() const { return high_; }

 private:
  struct Child {
    std::size_t finger;
    bool up;        // raises L_finger (an up cut), else lowers R_finger
    double to;
    double bound;
  };

  // The children of the unmet cut with the fewest children that can beat
  // the best; nothing in `unmet` when every cut is met.
  std::vector<Child> branch(const std::vector<double>& low, const std::vector<double>& high, double bound,
                            bool& unmet) const {
    std::vector<Child> fewest;
    unmet = false;
    auto consider = [&](const std::vector<double>& cut, bool up) {
      std::vector<Child> children;
      for (std::size_t i = 0; i < cut.size(); ++i) {
        if (up ? low[i] >= cut[i] : high[i] <= cut[i]) return;  // met already
        if (!(up ? cut[i] < kInf : cut[i] > -kInf)) continue;
        const double b = std::min(bound, up ? high[i] - cut[i] : cut[i] - low[i]);
        if (b > best_) children.push_back({i, up, cut[i], b});
      }
      if (!unmet || children.size() < fewest.size()) fewest = std::move(children);
      unmet = true;
    };
    for (const std::vector<double>& cut : cuts_->up) consider(cut, true);
    for (const std::vector<double>& cut : cuts_->down) consider(cut, false);
    return fewest;
  }

  double node(std::vector<double>& low, std::vector<double>& high) {
    double bound = kInf;
    for (std::size_t i = 0; i < low.size(); ++i) bound = std::min(bound, high[i] - low[i]);
    if (bound <= best_) return bound;
    bool unmet = false;
    std::vector<Child> children = branch(low, high, bound, unmet);
    if (!unmet) {
      best_ = bound;
      low_ = low;
      high_ = high;
      return bound;
    }
    if (nodes_ >= budget_) {
      exhausted_ = true;
      return bound;
    }
    ++nodes_;
    std::sort(children.begin(), children.end(), [](const Child& a, const Child& b) { return a.bound > b.bound; });
    double out = -kInf;
    for (const Child& c : children) {
      if (c.bound <= best_) continue;  // its subtree cannot beat the best: bounded by it
      double& end = c.up ? low[c.finger] : high[c.finger];
      const double kept = end;
      end = c.to;
      out = std::max(out, node(low, high));
      end = kept;
    }
    return out;
  }

  const Cuts* cuts_;
  double best_;
  std::size_t budget_;
  std::size_t nodes_ = 0;
  bool exhausted_ = false;
  std::vector<double> low_, high_;
};

}  // namespace

QualityBound bound_min_length(const QualityFrame& frame, double floor, const std::vector<std::vector<Interval>>& seeds,
                              const std::function<bool(const std::vector<Interval>&)>& feasible) {
  const double q = frame.threshold();
  Cuts cuts;
  // A cut at the worst direction of a corner; `violated`: only when that
  // corner breaks q, and the cut separates it (every threshold beyond its
  // coordinate; a corner on the boundary up to rounding is not cut). A cut
  // from a corner that keeps q is valid too, and binds where the corner's
  // worst facet does.
  auto add_up = [&](const std::vector<double>& a, bool violated) {
    const Support s = frame.up(a);
    if (violated && s.value >= q) return false;
    std::vector<double> cut = frame.up_thresholds(s.direction);
    for (std::size_t i = 0; i < cut.size() && violated; ++i)
      if (!(cut[i] > a[i])) return false;
    cuts.up.push_back(std::move(cut));
    return true;
  };
  auto add_down = [&](const std::vector<double>& b, bool violated) {
    const Support s = frame.down(b);
    if (violated && s.value >= q) return false;
    std::vector<double> cut = frame.down_thresholds(s.direction);
    for (std::size_t i = 0; i < cut.size() && violated; ++i)
      if (!(cut[i] < b[i])) return false;
    cuts.down.push_back(std::move(cut));
    return true;
  };
  for (const std::vector<Interval>& seed : seeds) {
    add_up(frame.low(seed), false);
    add_down(frame.high(seed), false);
  }
  std::vector<double> lo, hi;
  for (std::size_t i = 0; i < frame.size(); ++i) {
    lo.push_back(frame.lo(i));
    hi.push_back(frame.hi(i));
  }
  QualityBound out;
  out.upper = kInf;
  for (std::size_t round = 0; round < kMaxCutRounds; ++round) {
    Search search(cuts, floor, kMaxSearchNodes);
    out.upper = std::min(out.upper, search.run(lo, hi));
    out.complete = out.complete && !search.exhausted();
    if (!search.found()) break;  // nothing beats the floor: it is the optimum
    const double z = search.length();
    std::vector<double> top = search.high(), bottom = search.low();
    for (double& x : top) x -= z;     // the largest low corner of the node's boxes of length z
    for (double& x : bottom) x += z;  // the smallest high corner
    // A cut at the largest low corner that breaks q removes every box of
    // the node, as does one at the smallest high corner.
    if (add_up(top, true) || add_down(bottom, true)) continue;
    // Both extremes keep q: along a(s) = L + s (top - L) the up value rises
    // and the down value at a(s) + z falls.
    const std::vector<double>& low = search.low();
    auto at = [&](double s) {
      std::vector<double> a = low;
      for (std::size_t i = 0; i < a.size(); ++i) a[i] += s * (top[i] - low[i]);
      return a;
    };
    auto plus = [&](std::vector<double> a) {
      for (double& x : a) x += z;
      return a;
    };
    const double s = smallest_keeping([&](double t) { return frame.up(at(t)).value >= q; }, 0.0, 1.0);
    const std::vector<double> a = at(s), b = plus(a);
    if (frame.down(b).value >= q) {
      const std::vector<Interval> box = frame.box(a, b);
      if (feasible(box)) out.found = box;
      break;  // the relaxation's optimum keeps q: exact, unless the order constraints it drops break it
    }
    const bool cut = add_down(b, true);
    if (!((s > 0 && add_up(at(s / 2), true)) || cut)) break;  // no cut separates: the bound cannot improve
  }
  out.cuts = cuts.up.size() + cuts.down.size();
  return out;
}

}  // namespace fcregions
