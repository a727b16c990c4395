#include "tradeoff/q_max_bound.hpp"

#include <algorithm>
#include <optional>
#include <queue>
#include <vector>

#include "closure/closure_model.hpp"
#include "pipeline/threshold_exact.hpp"
#include "quality/quality.hpp"
#include "quality/quality_frame.hpp"

namespace fcregions {
namespace {

struct Box {
  double ub;                 // no grasp of the box has a larger epsilon
  std::vector<double> a, b;  // its corners in the frame
  bool operator<(const Box& other) const { return ub < other.ub; }
};

double epsilon_at(const QualityFrame& frame, const std::vector<double>& x) {
  return std::max(0.0, std::min(frame.up(x).value, frame.down(x).value));
}

Box make_box(const QualityFrame& frame, std::vector<double> a, std::vector<double> b) {
  const double ub = std::max(0.0, std::min(frame.up(b).value, frame.down(a).value));
  return Box{ub, std::move(a), std::move(b)};
}

bool closed(double upper, double lower) { return upper <= lower + kExactGap * lower; }

}  // namespace

QMaxBound q_max_upper(const Problem& problem, double best, std::size_t budget) {
  std::vector<Interval> allowed;
  for (std::size_t i = 0; i < problem.fingers.size(); ++i) {
    const std::optional<Interval> a = problem.allowed(i);
    if (!a) return {};  // a finger with no position: no grasp at all
    allowed.push_back(*a);
  }
  const ClosureModel closure(build_grasp_model(problem));
  const QualityFrame frame(closure, torque_scale(problem), 0.0, allowed);
  std::vector<double> lo, hi;
  for (std::size_t i = 0; i < frame.size(); ++i) lo.push_back(frame.lo(i)), hi.push_back(frame.hi(i));
  // `lower`: the best epsilon of a grasp of the allowed intervals (best's
  // grasp is feasible, the centres met are within the intervals), so the
  // boxes pruned below it hold no grasp above the bound returned.
  double lower = std::max(0.0, best);
  std::priority_queue<Box> open;
  open.push(make_box(frame, lo, hi));
  QMaxBound out;
  double unsplit = 0.0;  // the bounds of boxes too narrow to halve
  while (!open.empty() && !closed(open.top().ub, lower) && out.nodes < budget) {
    const Box box = open.top();
    open.pop();
    ++out.nodes;
    std::vector<double> centre = box.a;
    std::size_t k = 0;
    for (std::size_t i = 0; i < centre.size(); ++i) {
      centre[i] += (box.b[i] - box.a[i]) / 2;
      if (box.b[i] - box.a[i] > box.b[k] - box.a[k]) k = i;
    }
    lower = std::max(lower, epsilon_at(frame, centre));
    if (!(centre[k] > box.a[k] && centre[k] < box.b[k])) {  // adjacent doubles: kept as it is
      unsplit = std::max(unsplit, box.ub);
      continue;
    }
    std::vector<double> mid_b = box.b, mid_a = box.a;
    mid_b[k] = mid_a[k] = centre[k];
    for (Box half : {make_box(frame, box.a, mid_b), make_box(frame, mid_a, box.b)})
      if (half.ub > lower) open.push(std::move(half));
  }
  out.upper = std::max({lower, unsplit, open.empty() ? 0.0 : open.top().ub});
  return out;
}

}  // namespace fcregions
