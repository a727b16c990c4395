#include "pipeline/threshold_search.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <nlopt.hpp>

#include "constraints/constraints.hpp"
#include "methods/method.hpp"
#include "pipeline/hand_limits.hpp"
#include "quality/boundary_search.hpp"
#include "solvers/nlopt_program.hpp"

namespace fcregions {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Halvings for length_at: 2^-64 of the cap is below the rounding of any
// length in it, so its bisection ends at adjacent doubles.
constexpr int kLengthSteps = 64;
// grow's resolution, 2^-40 of an end's room (a few 1e-13 of it): the
// regions beyond the min length need no more (the min length, the
// objective, is decided to kExactGap = 1e-9), and the searches to
// 2^-64 spent 30 to 80 probes an end where it moved by 1e-8 to 1e-6.
constexpr int kGrowSteps = 40;
// The rungs of grow's ladder, as powers of two below the room: the first
// at 2^-48 of it (below which a move is beyond any length's rounding).
constexpr int kGrowRungs[] = {48, 36, 24, 12};

using Objective = std::function<double(const std::vector<double>&)>;

// Runs COBYLA from x within [lower, upper], maximising f subject to
// g(x) <= 0; returns the best point it met (its last one when it failed).
std::vector<double> cobyla(const Objective& f, const Objective& g, std::vector<double> x,
                           const std::vector<double>& lower, const std::vector<double>& upper, double step) {
  auto eval = [](unsigned n, const double* v, double*, void* data) {
    return (*static_cast<const Objective*>(data))(std::vector<double>(v, v + n));
  };
  nlopt::opt opt = nlopt_program::cobyla(lower, upper, step);
  opt.set_max_objective(eval, const_cast<Objective*>(&f));
  opt.add_inequality_constraint(eval, const_cast<Objective*>(&g), 0.0);
  return nlopt_program::optimize_from(opt, std::move(x));
}

}  // namespace

ThresholdSearch::ThresholdSearch(const Problem& problem, const QualityFrame& frame)
    : problem_(&problem), frame_(&frame), check_(problem), kinematic_(hand_limits::active(problem)) {}

bool ThresholdSearch::keeps(const std::vector<Interval>& box) const {
  // Annulus pieces and distance limits without the checker's slack: a box
  // grown onto a limit stays within it, and below the bounds proven on
  // the limits themselves.
  return within_constraints(box) && frame_->keeps(frame_->low(box), frame_->high(box));
}

bool ThresholdSearch::within_constraints(const std::vector<Interval>& box) const {
  return !check_.violation(box) && (!kinematic_ || within_hand_limits(box));
}

bool ThresholdSearch::within_hand_limits(const std::vector<Interval>& box) const {
  for (std::size_t i = 0; i < box.size(); ++i) {
    const std::vector<Interval> pieces = problem_->allowed_pieces(i);
    if (std::none_of(pieces.begin(), pieces.end(),
                     [&](const Interval& piece) { return box[i].lo >= piece.lo && box[i].hi <= piece.hi; }))
      return false;
  }
  return !distances_violation(*problem_, box, 0.0);
}

double ThresholdSearch::length_at(const std::vector<double>& a, const EdgeOrder& order) const {
  double cap = kInf;
  for (std::size_t i = 0; i < a.size(); ++i) cap = std::min(cap, frame_->hi(i) - a[i]);
  for (const auto& [i, j] : order) cap = std::min(cap, a[j] - a[i] - problem_->min_gap);
  if (cap < 0) return cap;
  const double q = frame_->threshold();
  const double at0 = frame_->down(a).value;
  if (at0 < q) return (at0 - q) * frame_->length_scale();
  // The box [a, a + z] grows with z: its quality and every constraint can
  // only break once (annulus pieces and distance limits included).
  const std::vector<double> ones(a.size(), 1.0);
  auto probe = [&](double z) {
    if (kinematic_) {
      std::vector<double> b = a;
      for (double& v : b) v += z;
      if (check_.violation(frame_->box(a, b))) return Probe{false, z};
    }
    return frame_->down_probe(a, ones, z);
  };
  return falling_boundary(probe, 0.0, cap, kLengthSteps).second;
}

std::vector<Interval> ThresholdSearch::improve(const std::vector<Interval>& box) const {
  if (!(min_length(box) > 0)) return box;  // no step to start COBYLA with (a grasp of quality exactly q)
  const std::vector<double> a0 = frame_->low(box);
  const EdgeOrder order = order_of(a0);
  const double q = frame_->threshold();
  const Objective length = [&](const std::vector<double>& a) { return length_at(a, order); };
  const Objective below = [&](const std::vector<double>& a) { return q - frame_->up(a).value; };
  std::vector<double> lower, upper;
  for (std::size_t i = 0; i < a0.size(); ++i) {
    lower.push_back(frame_->lo(i));
    upper.push_back(frame_->hi(i));
  }
  const std::vector<double> end = cobyla(length, below, a0, lower, upper, min_length(box) / 4);
  // COBYLA may end a hair outside its constraint: moving towards
  // max(end, a0), where c_up >= c_up(a0) >= q, raises c_up monotonically.
  auto towards = [&](double s) {
    std::vector<double> x = end;
    for (std::size_t i = 0; i < x.size(); ++i) x[i] += s * (std::max(end[i], a0[i]) - end[i]);
    return x;
  };
  const std::vector<double> a = towards(smallest_keeping([&](double s) { return below(towards(s)) <= 0; }, 0.0, 1.0));
  const double z = length_at(a, order);
  if (!(z > min_length(box))) return box;
  std::vector<double> b = a;
  for (double& v : b) v += z;
  const std::vector<Interval> out = frame_->box(a, b);
  return keeps(out) ? out : box;
}

namespace {

// How far an end may move, up to `room`, keeping what `probe` tests (it
// holds at 0 and, being monotone, up to some boundary), to the rounding of
// the end's coordinate (`scale`: its magnitude; 2^-52 of it, finer moves
// leave it as it is) or 2^-kGrowSteps of the room. The whole room first
// (one probe, where nothing stops the end), then a ladder of probes from
// the end outwards: at an optimum most ends cannot move, or by less than a
// rounding, where a search over the whole room took 50 to 100 probes (its
// first probes miss on planes far from the one that binds, whose cuts and
// guesses are poor); from the rung below the boundary it takes a few.
template <class ProbeAt>
double end_boundary(ProbeAt probe, double room, double scale) {
  if (probe(room).holds) return room;
  double lo = 0.0, hi = room;
  for (const int rung : kGrowRungs) {
    const double t = std::ldexp(room, -rung);
    if (!probe(t).holds) {
      hi = t;
      break;
    }
    lo = t;
  }
  const double resolution = std::max(std::ldexp(room, -kGrowSteps), scale * std::numeric_limits<double>::epsilon());
  const int steps = std::clamp(static_cast<int>(std::ceil(std::log2((hi - lo) / resolution))), 1, kGrowSteps);
  return falling_boundary(probe, lo, hi, steps).second;
}

}  // namespace

std::vector<Interval> ThresholdSearch::grow(std::vector<Interval> box) const {
  for (std::size_t i = 0; i < box.size(); ++i) {
    const Interval allowed = *problem_->allowed(i);
    for (const bool low_end : {true, false}) {
      const double room = low_end ? box[i].lo - allowed.lo : allowed.hi - box[i].hi;
      if (!(room > 0)) continue;
      // In the frame the end is the low corner's coordinate moving down
      // (c_up falls) or the high corner's moving up (c_down falls); the
      // box is made from the frame point each probe judges.
      const bool low_corner = low_end == (frame_->orientation() > 0);
      const std::vector<double> a = frame_->low(box), b = frame_->high(box);
      std::vector<double> along(box.size(), 0.0);
      along[i] = low_corner ? -1.0 : 1.0;
      auto moved = [&](double t) {
        std::vector<double> x = low_corner ? a : b;
        x[i] += t * along[i];
        return low_corner ? frame_->box(x, b) : frame_->box(a, x);
      };
      auto probe = [&](double t) {
        if (!within_constraints(moved(t))) return Probe{false, t};
        return low_corner ? frame_->up_probe(a, along, t) : frame_->down_probe(b, along, t);
      };
      const double coordinate = (low_corner ? a : b)[i];
      box = moved(end_boundary(probe, room, std::abs(coordinate) + room));
    }
  }
  return box;
}

EdgeOrder ThresholdSearch::order_of(const std::vector<double>& a) const {
  EdgeOrder order;
  for (std::size_t i = 0; i < a.size(); ++i) {
    std::optional<std::size_t> next;
    for (std::size_t j = 0; j < a.size(); ++j)
      if (j != i && problem_->fingers[j].edge == problem_->fingers[i].edge && a[j] > a[i] &&
          (!next || a[j] < a[*next]))
        next = j;
    if (next) order.push_back({i, *next});
  }
  return order;
}

}  // namespace fcregions
