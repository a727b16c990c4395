#include "pipeline/threshold_exact.hpp"

#include <algorithm>
#include <limits>
#include <optional>
#include <queue>

#include "base/tolerance.hpp"
#include "geometry/kinematics.hpp"
#include "methods/method.hpp"
#include "pipeline/threshold_refine.hpp"
#include "quality/ball_bound.hpp"
#include "quality/boundary_search.hpp"

namespace fcregions {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Halvings of the bisection for a node's bound and its point: 2^-45 of a
// length is 3e-14 of it, far below kExactGap.
constexpr int kBoundSteps = 45;
// Halvings of the bisections that reduce a node: each keeps the side that
// is sure (nothing feasible is cut off), so fewer only leave it wider.
constexpr int kReduceSteps = 20;
// How much longer than the best box the reductions seek boxes, relative:
// where the best box is the optimum to a few ulps, a node at the optimum
// is emptied by its reduction only when the best box is at least as long
// as the floating-point optimum, and one a few ulps short left a node
// whose bound then closed only linearly (star-mu0.02-N8 at q = 0.05, 36
// ulps: 128 nodes where the optimum to the last bit took 19). Four orders
// below kExactGap, so a closed bracket is still closed; the bound reported
// is at least this far above the best box.
constexpr double kReduceMargin = 1e-13;
// The nodes whose box is polished (polish_due): every other one of the
// first kPolishEarly, then the 64th, 128th, ... (powers of two). The facet
// refinement costs about what a node does, and the best-first order
// reaches the optimum's region within a few nodes, where the polish finds
// the optimum's box that the nodes' own points only near; a search that
// runs on for hundreds of nodes has found its box by then, and its nodes
// only bring the bound down.
constexpr std::size_t kPolishEarly = 32;

struct Node {
  double ub;
  std::vector<double> p, q;  // the node's low corners: P <= A <= Q
  std::vector<bool> deciding;  // the fingers of the facets, caps or cuts that decide ub
  double reduced = 0.0;  // the best box's length when the node was reduced
  bool operator<(const Node& other) const { return ub < other.ub; }
};

class Exact {
 public:
  explicit Exact(const ThresholdSearch& search)
      : search_(search), frame_(search.frame()), problem_(search.problem()), q_(frame_.threshold()),
        n_(frame_.size()), o_(frame_.closure().model().orientation),
        slack_(tol::kConstraint * frame_.length_scale()), ball_(frame_) {
    for (std::size_t i = 0; i < n_; ++i) {
      std::vector<std::pair<double, double>> pieces;
      for (const Interval& r : problem_.allowed_pieces(i))
        pieces.push_back(o_ > 0 ? std::pair{r.lo, r.hi} : std::pair{-r.hi, -r.lo});
      pieces_.push_back(std::move(pieces));
    }
    for (std::size_t i = 0; i < n_; ++i)
      for (std::size_t j = i + 1; j < n_; ++j)
        if (twins(i, j)) twins_.push_back({i, j});
  }

  ExactThreshold run(const std::optional<std::vector<Interval>>& incumbent, double known, std::size_t budget) {
    ExactThreshold out;
    if (incumbent) {
      out.lower = min_length(*incumbent);
      note_best(*incumbent);
    }
    std::vector<double> lo, hi;
    for (std::size_t i = 0; i < n_; ++i) lo.push_back(frame_.lo(i)), hi.push_back(frame_.hi(i));
    std::priority_queue<Node> open;
    push(open, reduced(lo, hi, out), out);
    // Once the known bound meets the best box the search only gets
    // kMetNodes more (a few nodes may still tighten it to the last bits),
    // none when it is the best box's length: nothing is left to tighten.
    auto met = [&] { return known <= out.lower * (1 + kKnownMeets); };
    while (!open.empty() && !closed(open.top().ub, out.lower) && !(known <= out.lower)) {
      if (out.nodes >= (met() ? std::min(budget, kMetNodes) : budget)) break;
      Node node = open.top();
      open.pop();
      // A node reduced under a shorter best box than there is now is
      // reduced again before it is split (its bound can only fall): nodes
      // made before the best box reached the optimum's region kept bounds
      // their reduction would now lower (a random problem with an annulus,
      // where the optimum was found only at node 200: 3 872 nodes left the
      // bound 2e-2 above it).
      if (node.reduced < out.lower) {
        push(open, reduced(std::move(node.p), std::move(node.q), out), out);
        continue;
      }
      ++out.nodes;
      const std::optional<std::vector<Interval>> own = consider(node, out);
      if (own && polish_due(out.nodes)) polish(*own, out);
      const std::size_t k = split_finger(node);
      if (!(node.q[k] > node.p[k])) continue;  // a point: its bound is its own box, considered
      const double mid = node.p[k] + (node.q[k] - node.p[k]) / 2;
      Node low_half = node, high_half = node;
      low_half.q[k] = mid;
      high_half.p[k] = mid;
      push(open, reduced(std::move(low_half.p), std::move(low_half.q), out), out);
      push(open, reduced(std::move(high_half.p), std::move(high_half.q), out), out);
    }
    const double open_bound = open.empty() ? out.lower : open.top().ub;
    out.upper = std::max(out.lower, std::min(known, std::max(open_bound, dropped_)));
    out.closed = closed(out.upper, out.lower);
    return out;
  }

 private:
  static bool closed(double upper, double lower) { return upper <= lower + kExactGap * lower; }

  // The node [p, q] reduced under the best box so far (make_node).
  Node reduced(std::vector<double> p, std::vector<double> q, const ExactThreshold& out) {
    Node node = make_node(std::move(p), std::move(q), reduction(out));
    node.reduced = out.lower;
    return node;
  }

  // The length the reductions seek boxes longer than: the best box's, and
  // kReduceMargin more, kept in dropped_ (the bound reported covers the
  // boxes between them, so it stays proven).
  double reduction(const ExactThreshold& out) {
    const double length = out.lower + kReduceMargin * out.lower;
    dropped_ = std::max(dropped_, length);
    return length;
  }

  // A node that can hold a longer box than the best is searched; one whose
  // bound is within kExactGap of the best box is not, but its bound is kept
  // in dropped_ (the reported bound stays proven, not just within the gap).
  void push(std::priority_queue<Node>& open, Node node, const ExactThreshold& out) {
    if (!(node.ub > out.lower)) return;
    if (closed(node.ub, out.lower))
      dropped_ = std::max(dropped_, node.ub);
    else
      open.push(std::move(node));
  }

  // The boxes of the node's point where c_up first reaches q on P -> Q,
  // and of that point raised to the start of each finger's longest piece
  // in the node (where the cap of an annulus piece is met: c_up only
  // rises), as long as they keep q and every constraint; the incumbent
  // when longer. The longer of the two is returned (none when neither
  // keeps q).
  std::optional<std::vector<Interval>> consider(const Node& node, ExactThreshold& out) {
    auto at = [&](double s) {
      std::vector<double> a = node.p;
      for (std::size_t i = 0; i < n_; ++i) a[i] += s * (node.q[i] - node.p[i]);
      return a;
    };
    std::vector<double> along(n_);
    for (std::size_t i = 0; i < n_; ++i) along[i] = node.q[i] - node.p[i];
    // c_up rises along P -> Q.
    const std::vector<double> a =
        at(rising_boundary([&](double s) { return frame_.up_probe(node.p, along, s); }, 0.0, 1.0, kBoundSteps)
               .second);
    std::optional<std::vector<Interval>> own = consider_point(a, out);
    std::vector<double> raised = a;
    for (std::size_t i = 0; i < n_; ++i) {
      double longest = -kInf;
      for (const auto& [lo, hi] : pieces_[i])
        if (lo <= node.q[i] && hi >= node.p[i] && hi - std::max(node.p[i], lo) > longest)
          longest = hi - std::max(node.p[i], lo), raised[i] = std::min(node.q[i], std::max(a[i], lo));
    }
    if (raised == a) return own;
    std::optional<std::vector<Interval>> other = consider_point(raised, out);
    if (other && (!own || min_length(*other) > min_length(*own))) return other;
    return own;
  }

  // The cuts of the ball where it is nearest the hull at the best box's
  // corners, for the ball's bound of every node made after it.
  void note_best(const std::vector<Interval>& box) {
    best_cuts_ = ball_.cuts(frame_.up(frame_.low(box)).direction, frame_.down(frame_.high(box)).direction);
  }

  // Whether the node just opened (the nodes-th) is one whose box is polished.
  static bool polish_due(std::size_t nodes) {
    return (nodes <= kPolishEarly && nodes % 2 == 1) || (nodes & (nodes - 1)) == 0;
  }

  // The facet refinement (threshold_refine.hpp) from a node's own box, as
  // the incumbent when longer: the best-first order leads to the region of
  // the optimum long before its bound shrinks there, and a local step
  // reaches the optimum's box that the node's single point only nears.
  // (NLopt over the low corner first, as the other starts take, was a
  // third of a search's time at N = 8 and found no longer box on the bench
  // instances.)
  void polish(const std::vector<Interval>& box, ExactThreshold& out) {
    const std::vector<Interval> polished = refine(search_, box);
    if (min_length(polished) > out.lower && search_.keeps(polished)) {
      out.lower = min_length(polished);
      out.box = polished;
      note_best(polished);
    }
  }

  // The longest box [a, a + z] that keeps q and every constraint, as the
  // incumbent when longer; returned (none when no such box).
  std::optional<std::vector<Interval>> consider_point(const std::vector<double>& a, ExactThreshold& out) {
    double cap = kInf;
    for (std::size_t i = 0; i < n_; ++i) cap = std::min(cap, frame_.hi(i) - a[i]);
    // Fingers on one edge keep their order min_gap apart: a linear limit,
    // met exactly here rather than by the bisection.
    for (std::size_t i = 0; i < n_; ++i)
      for (std::size_t j = i + 1; j < n_; ++j)
        if (problem_.fingers[i].edge == problem_.fingers[j].edge)
          cap = std::min(cap, std::abs(a[j] - a[i]) - problem_.min_gap);
    if (!(cap > 0)) return std::nullopt;
    auto box = [&](double z) {
      std::vector<double> b = a;
      for (double& v : b) v += z;
      return frame_.box(a, b);
    };
    if (!search_.keeps(box(0))) return std::nullopt;
    // c_up(a) keeps q (box(0)); c_down(a + z) falls with z.
    const std::vector<double> ones(n_, 1.0);
    const double z = falling_boundary(
                         [&](double s) {
                           if (!search_.within_constraints(box(s))) return Probe{false, s};
                           return frame_.down_probe(a, ones, s);
                         },
                         0.0, cap, kBoundSteps)
                         .second;
    const std::vector<Interval> found = box(z);
    if (!search_.keeps(found)) return std::nullopt;
    if (z > out.lower) {
      out.lower = z;
      out.box = found;
      note_best(found);
    }
    return found;
  }

  // The node [p, q] reduced (monotonic optimisation's reduction) to the
  // low corners A of boxes longer than `lower` that keep q: up(A) >= q
  // needs up(Q with A_i) >= q, so A_i is at least where that starts;
  // down(A + z) >= q with z > lower needs down(P with A_i, + lower) >= q,
  // so A_i is at most where that ends; and A_i <= hi_i - lower. Then its
  // bound; ub = 0 when the reduction empties it.
  Node make_node(std::vector<double> p, std::vector<double> q, double lower) const {
    for (std::size_t i = 0; i < n_; ++i) q[i] = std::min(q[i], frame_.hi(i) - lower);
    order_twins(p, q, lower);
    auto empty = [&] { return Node{0.0, p, q, std::vector<bool>(n_, false)}; };
    if (!reducible(p, q) || !frame_.up_keeps(q)) return empty();
    for (std::size_t i = 0; i < n_ && reducible(p, q); ++i) {
      // up(Q with A_i) >= q_ from A_i = q_i down to some point: A_i starts there.
      std::vector<double> base = q, along(n_, 0.0);
      base[i] = 0;
      along[i] = 1;
      p[i] = rising_boundary([&](double t) { return frame_.up_probe(base, along, t); }, p[i], q[i], kReduceSteps)
                 .first;
    }
    std::vector<double> shifted = p;
    for (double& v : shifted) v += lower;
    if (!reducible(p, q) || !frame_.down_keeps(shifted)) return empty();
    for (std::size_t i = 0; i < n_ && reducible(p, q); ++i) {
      // down(P with A_i, + lower) >= q_ from A_i = p_i up to some point: A_i ends there.
      std::vector<double> base = p, along(n_, 0.0);
      for (double& v : base) v += lower;
      base[i] = lower;
      along[i] = 1;
      q[i] = falling_boundary([&](double t) { return frame_.down_probe(base, along, t); }, p[i], q[i], kReduceSteps)
                 .first;
    }
    if (!reducible(p, q)) return empty();
    return bound(std::move(p), std::move(q));
  }
  // Whether fingers i and j can trade places: one edge, the whole of it
  // allowed to both (no reach, workspace or face), one friction, and no
  // distance limit on either. Then swapping their regions maps every box
  // to one of the same lengths, constraints and wrenches, so the search
  // keeps to the boxes with A_i <= A_j (on one edge: i's region first).
  bool twins(std::size_t i, std::size_t j) const {
    const Finger &a = problem_.fingers[i], &b = problem_.fingers[j];
    auto plain = [&](const Finger& f) { return !f.reach && !f.workspace && !f.face_last; };
    auto limited = [&](std::size_t k) {
      return std::any_of(problem_.distances.begin(), problem_.distances.end(),
                         [&](const DistanceLimit& d) { return d.i == k || d.j == k; });
    };
    return a.edge == b.edge && plain(a) && plain(b) && problem_.friction_of(i) == problem_.friction_of(j) &&
           !limited(i) && !limited(j);
  }

  // The node cut to twins in order: A_i + z + min_gap <= A_j (less the
  // checker's slack) with z > lower.
  void order_twins(std::vector<double>& p, std::vector<double>& q, double lower) const {
    const double apart = lower + problem_.min_gap - slack_;
    for (const auto& [i, j] : twins_) {
      q[i] = std::min(q[i], q[j] - apart);
      p[j] = std::max(p[j], p[i] + apart);
    }
  }

  static bool reducible(const std::vector<double>& p, const std::vector<double>& q) {
    for (std::size_t i = 0; i < p.size(); ++i)
      if (!(p[i] <= q[i])) return false;
    return true;
  }

  // The node's cap from the allowed pieces and the shared edges' order;
  // the fingers that decide it into `deciding`.
  double cap(const std::vector<double>& p, const std::vector<double>& q, std::vector<bool>& deciding) const {
    std::vector<double> each(n_, -kInf);
    for (std::size_t i = 0; i < n_; ++i)
      for (const auto& [lo, hi] : pieces_[i])
        if (lo <= q[i] && hi >= p[i]) each[i] = std::max(each[i], hi - std::max(p[i], lo));
    for (std::size_t i = 0; i < n_; ++i)
      for (std::size_t j = i + 1; j < n_; ++j)
        if (problem_.fingers[i].edge == problem_.fingers[j].edge) {
          const bool in_order = std::find(twins_.begin(), twins_.end(), std::pair{i, j}) != twins_.end();
          const double order = (in_order ? q[j] - p[i] : std::max(q[j] - p[i], q[i] - p[j])) - problem_.min_gap;
          each[i] = std::min(each[i], order);
          each[j] = std::min(each[j], order);
        }
    const double c = *std::min_element(each.begin(), each.end());
    for (std::size_t i = 0; i < n_; ++i)
      if (each[i] == c) deciding[i] = true;
    return c;
  }

  // Whether every distance limit holds on the core [Q, P + z] of the
  // node's boxes of length z, for the limits whose two fingers have one.
  bool core_keeps(const std::vector<double>& p, const std::vector<double>& q, double z) const {
    for (const DistanceLimit& d : problem_.distances) {
      if (!(q[d.i] <= p[d.i] + z && q[d.j] <= p[d.j] + z)) continue;
      auto arc = [&](std::size_t i) { return o_ > 0 ? Interval{q[i], p[i] + z} : Interval{-(p[i] + z), -q[i]}; };
      const Edge& e_i = problem_.polygon.edge(problem_.fingers[d.i].edge);
      const Edge& e_j = problem_.polygon.edge(problem_.fingers[d.j].edge);
      if (d.max && kinematics::max_distance(e_i, arc(d.i), e_j, arc(d.j)).distance > *d.max + slack_) return false;
      if (d.min && kinematics::min_distance(e_i, arc(d.i), e_j, arc(d.j)).distance < *d.min - slack_) return false;
    }
    return true;
  }

  // The fingers of the facet on which the support s of the wrenches at x
  // attains its minimum (none on the equator).
  void mark_facet(const std::vector<double>& x, const Support& s, std::vector<bool>& deciding) const {
    if (s.direction.z() == 0) return;
    const std::vector<Eigen::Vector3d> w = frame_.wrenches(x);
    const auto& primitives = frame_.closure().model().primitives;
    for (std::size_t j = 0; j < w.size() && j < primitives.size(); ++j)
      if (s.direction.dot(w[j]) >= s.value - tol::kBindingQuality) deciding[primitives[j].finger] = true;
  }

  // The node [p, q] with its bound (module comment); ub = 0 when no box
  // of it keeps q.
  Node bound(std::vector<double> p, std::vector<double> q) const {
    Node node{0.0, std::move(p), std::move(q), std::vector<bool>(n_, false)};
    const Support up = frame_.up(node.q);
    if (up.value < q_) return node;
    const double c = cap(node.p, node.q, node.deciding);
    auto shifted = [&](double z) {
      std::vector<double> b = node.p;
      for (double& v : b) v += z;
      return b;
    };
    const std::vector<double> ones(n_, 1.0);
    auto probe = [&](double z) {
      const Probe down = frame_.down_probe(node.p, ones, z);
      return down.holds ? Probe{core_keeps(node.p, node.q, z), z} : down;
    };
    if (!(c >= 0) || !probe(0).holds) return node;
    const auto [fails, holds] = falling_boundary(probe, 0.0, c, kBoundSteps);
    if (holds < c) {
      for (std::size_t i = 0; i < n_; ++i) node.deciding[i] = false;  // the cap does not decide
      if (!core_keeps(node.p, node.q, fails))
        for (const DistanceLimit& d : problem_.distances) node.deciding[d.i] = node.deciding[d.j] = true;
    }
    node.ub = holds < c ? fails : c;  // the side that fails (or the cap): no box of the node is longer
    mark_facet(node.q, up, node.deciding);
    const Support down = frame_.down(shifted(holds));
    mark_facet(shifted(holds), down, node.deciding);
    // The ball's bound (quality/ball_bound.hpp) from the directions where
    // the ball is nearest the hull at the node's corners, and from those
    // at the best box's corners (note_best: near the optimum, where it
    // touches the hull at the optimum): near an optimum it is the optimum,
    // or above it by a small slope times the width, where the bound above
    // exceeds it by about its own slope.
    const BallCuts own = ball_.cuts(up.direction, down.direction);
    for (const BallCuts* cuts : {&own, &best_cuts_}) {
      if (!(node.ub > 0)) break;
      BallBoundResult ball = ball_.bound(node.p, node.q, node.ub, *cuts);
      if (ball.length < node.ub) {
        node.ub = ball.length;
        node.deciding = std::move(ball.deciding);
      }
    }
    return node;
  }

  // The widest finger among those that decide the node's bound, else the
  // widest of all.
  std::size_t split_finger(const Node& node) const {
    std::size_t best = 0;
    double width = -1;
    for (const bool only_deciding : {true, false}) {
      for (std::size_t i = 0; i < n_; ++i)
        if ((!only_deciding || node.deciding[i]) && node.q[i] - node.p[i] > width)
          best = i, width = node.q[i] - node.p[i];
      if (width > 0) break;
    }
    return best;
  }

  const ThresholdSearch& search_;
  const QualityFrame& frame_;
  const Problem& problem_;
  const double q_;
  const std::size_t n_;
  const int o_;
  const double slack_;
  const BallBound ball_;
  std::vector<std::vector<std::pair<double, double>>> pieces_;  // each finger's allowed pieces, frame coordinates
  std::vector<std::pair<std::size_t, std::size_t>> twins_;      // fingers i < j that can trade places (twins)
  BallCuts best_cuts_;  // note_best
  double dropped_ = 0.0;  // the largest bound of the nodes not searched for being within kExactGap of the best
};

}  // namespace

ExactThreshold exact_threshold(const ThresholdSearch& search, const std::optional<std::vector<Interval>>& incumbent,
                               double known, std::size_t budget) {
  return Exact(search).run(incumbent, known, budget);
}

}  // namespace fcregions
