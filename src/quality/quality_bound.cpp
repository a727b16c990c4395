#include "quality/quality_bound.hpp"

#include <algorithm>
#include <limits>
#include <queue>
#include <set>

namespace fcregions {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The cuts of the relaxation: up[k] asks A_i >= up[k][i] of some finger i,
// down[k] asks B_i <= down[k][i] of some finger i.
struct Cuts {
  std::vector<std::vector<double>> up, down;
};

// The exact best-first search of the relaxation over the fingers that meet
// each cut (quality_bound.hpp): nodes are expanded by decreasing worth, so
// the first node that meets every cut is the optimum, and when the budget
// runs out the worth of the best open node bounds every box left.
class Search {
 public:
  Search(const Cuts& cuts, double floor, std::size_t budget) : cuts_(&cuts), floor_(floor), budget_(budget) {}

  void start(const std::vector<double>& low, const std::vector<double>& high) {
    push({worth(low, high), low, high});
  }
  // The next node that meets every cut, by decreasing worth: false when
  // no other beats the floor, or the budget ran out (exhausted()).
  bool next() {
    while (!open_.empty()) {
      const Node node = open_.top();
      bool unmet = false;
      const std::vector<Child> children = branch(node, unmet);
      if (!unmet) {
        open_.pop();
        low_ = node.low;
        high_ = node.high;
        length_ = node.worth;
        return true;
      }
      if (expanded_ >= budget_) {
        exhausted_ = true;
        return false;
      }
      open_.pop();
      ++expanded_;
      for (const Child& c : children) {
        Node child = node;
        (c.up ? child.low : child.high)[c.finger] = c.to;
        child.worth = c.worth;
        push(std::move(child));
      }
    }
    return false;
  }
  // No box of the relaxation not yet returned by next() is longer.
  double bound() const { return open_.empty() ? floor_ : open_.top().worth; }
  bool exhausted() const { return exhausted_; }
  std::size_t expanded() const { return expanded_; }
  // The last node next() returned.
  double length() const { return length_; }
  const std::vector<double>& low() const { return low_; }
  const std::vector<double>& high() const { return high_; }

 private:
  struct Node {
    double worth;
    std::vector<double> low, high;
    bool operator<(const Node& other) const { return worth < other.worth; }
  };
  struct Child {
    std::size_t finger;
    bool up;  // raises L_finger (an up cut), else lowers R_finger
    double to;
    double worth;
  };

  static double worth(const std::vector<double>& low, const std::vector<double>& high) {
    double w = kInf;
    for (std::size_t i = 0; i < low.size(); ++i) w = std::min(w, high[i] - low[i]);
    return w;
  }
  // A node reached before by meeting the same cuts in another order is
  // not searched again.
  void push(Node node) {
    if (!(node.worth > floor_)) return;
    std::vector<double> key = node.low;
    key.insert(key.end(), node.high.begin(), node.high.end());
    if (seen_.insert(std::move(key)).second) open_.push(std::move(node));
  }

  // The children of the unmet cut with the fewest children that beat the
  // floor; `unmet` is false when every cut is met.
  std::vector<Child> branch(const Node& node, bool& unmet) const {
    std::vector<Child> fewest;
    unmet = false;
    auto consider = [&](const std::vector<double>& cut, bool up) {
      std::vector<Child> children;
      for (std::size_t i = 0; i < cut.size(); ++i) {
        if (up ? node.low[i] >= cut[i] : node.high[i] <= cut[i]) return;  // met already
        if (!(up ? cut[i] < kInf : cut[i] > -kInf)) continue;
        // The new range of finger i is shorter than its old one, so the
        // child's worth is the smaller of the two.
        const double w = std::min(node.worth, up ? node.high[i] - cut[i] : cut[i] - node.low[i]);
        if (w > floor_) children.push_back({i, up, cut[i], w});
      }
      if (!unmet || children.size() < fewest.size()) fewest = std::move(children);
      unmet = true;
    };
    for (const std::vector<double>& cut : cuts_->up) consider(cut, true);
    for (const std::vector<double>& cut : cuts_->down) consider(cut, false);
    return fewest;
  }

  const Cuts* cuts_;
  double floor_;
  std::size_t budget_;
  std::size_t expanded_ = 0;
  bool exhausted_ = false;
  std::priority_queue<Node> open_;
  std::set<std::vector<double>> seen_;
  double length_ = 0.0;
  std::vector<double> low_, high_;
};

// A cut at the worst direction of a corner; `violated`: only when that
// corner breaks q, and the cut separates it (every threshold beyond its
// coordinate; a corner on the boundary up to rounding is not cut). A cut
// from a corner that keeps q is valid too, and binds where the corner's
// worst facet does. `up`: a low corner and the up hemisphere, else a high
// corner and the down one. Whether it was added.
bool add_cut(const QualityFrame& frame, Cuts& cuts, const std::vector<double>& x, bool up, bool violated) {
  const Support s = up ? frame.up(x) : frame.down(x);
  if (violated && s.value >= frame.threshold()) return false;
  std::vector<double> cut = up ? frame.up_thresholds(s.direction) : frame.down_thresholds(s.direction);
  for (std::size_t i = 0; i < cut.size() && violated; ++i)
    if (!(up ? cut[i] > x[i] : cut[i] < x[i])) return false;
  (up ? cuts.up : cuts.down).push_back(std::move(cut));
  return true;
}

// What refining one node did: added a cut that removes every box of it,
// found a box of it that keeps q, or neither.
enum class Step { cut, keeps, stuck };

// The last node the search returned, which meets every cut, of length z:
// a cut that removes every box of it, or a box of it that keeps q (the
// first such box into out.found).
Step refine(const QualityFrame& frame, Cuts& cuts, const Search& search,
            const std::function<bool(const std::vector<Interval>&)>& feasible, QualityBound& out) {
  auto add_up = [&](const std::vector<double>& a, bool violated) { return add_cut(frame, cuts, a, true, violated); };
  auto add_down = [&](const std::vector<double>& b, bool violated) { return add_cut(frame, cuts, b, false, violated); };
  const double z = search.length();
  const std::vector<double>& low = search.low();
  std::vector<double> top = search.high(), bottom = low;
  for (double& x : top) x -= z;     // the largest low corner of the node's boxes of length z
  for (double& x : bottom) x += z;  // the smallest high corner
  // A cut at the largest low corner that breaks q removes every box of
  // the node, as does one at the smallest high corner.
  if (add_up(top, true) || add_down(bottom, true)) return Step::cut;
  // Both extremes keep q: along a(s) = L + s (top - L) the up value rises
  // and the down value at a(s) + z falls.
  auto at = [&](double s) {
    std::vector<double> a = low;
    for (std::size_t i = 0; i < a.size(); ++i) a[i] += s * (top[i] - low[i]);
    return a;
  };
  const double s = smallest_keeping([&](double t) { return frame.up_keeps(at(t)); }, 0.0, 1.0);
  const std::vector<double> a = at(s);
  std::vector<double> b = a;
  for (double& x : b) x += z;
  if (frame.down_keeps(b)) {
    const std::vector<Interval> box = frame.box(a, b);
    if (!feasible(box)) return Step::stuck;  // it breaks the order constraints the relaxation drops
    if (!out.found) out.found = box;      // the nodes come longest first
    return Step::keeps;
  }
  const bool cut = add_down(b, true);
  return (s > 0 && add_up(at(s / 2), true)) || cut ? Step::cut : Step::stuck;
}

}  // namespace

QualityBound bound_min_length(const QualityFrame& frame, double floor, const std::vector<std::vector<Interval>>& seeds,
                              const std::function<bool(const std::vector<Interval>&)>& feasible) {
  Cuts cuts;
  for (const std::vector<Interval>& seed : seeds) {
    add_cut(frame, cuts, frame.low(seed), true, false);
    add_cut(frame, cuts, frame.high(seed), false, false);
  }
  std::vector<double> lo, hi;
  for (std::size_t i = 0; i < frame.size(); ++i) {
    lo.push_back(frame.lo(i));
    hi.push_back(frame.hi(i));
  }
  QualityBound out;
  out.upper = kInf;
  std::size_t expanded = 0;
  for (std::size_t round = 0; round < kMaxCutRounds; ++round) {
    Search search(cuts, floor, kMaxExpansions - expanded);
    search.start(lo, hi);
    bool cut = false, exact = false;
    for (std::size_t node = 0; node < kNodesPerRound; ++node) {
      if (!search.next()) {
        // Nothing beats the floor, or the budget ran out: bound() holds.
        if (node == 0) out.upper = std::min(out.upper, search.bound());
        break;
      }
      if (node == 0) out.upper = std::min(out.upper, search.length());
      const Step step = refine(frame, cuts, search, feasible, out);
      cut = cut || step == Step::cut;
      // The relaxation's optimum keeps q: it is the optimum.
      if (node == 0 && step == Step::keeps) exact = true;
      if (exact) break;
    }
    out.complete = out.complete && !search.exhausted();
    expanded += search.expanded();
    if (exact || !cut || search.exhausted()) break;  // optimal, or no cut separates: the bound cannot improve
  }
  out.cuts = cuts.up.size() + cuts.down.size();
  return out;
}

}  // namespace fcregions
