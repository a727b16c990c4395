#include "methods/polish.hpp"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "closure/certificate.hpp"
#include "constraints/constraints.hpp"
#include "model/dependent_sets.hpp"
#include "solvers/nlopt_program.hpp"
#include "solvers/region_program.hpp"

namespace fcregions {
namespace {

using nlopt_program::Row;

// The region program (solvers/region_program.hpp) over every finger's ends,
// x = [a_0, b_0, ..., a_{N-1}, b_{N-1}, z], with the boxes the dependent
// sets v and w certify (polish.hpp): its rows are each region's length, the
// order of fingers on shared edges and the two corner torques.
class CertifiedProgram : public RegionProgram {
 public:
  CertifiedProgram(const SolveContext& context, const Problem& limited, std::size_t v, std::size_t w,
                   const std::vector<Interval>& start)
      : RegionProgram(limited, 0, every_finger(start.size())) {
    const std::size_t N = start.size();
    for (std::size_t i = 0; i < N; ++i) add_length_row(i);  // z <= b_i - a_i
    // Fingers on one edge keep the order they have in `start`, min_gap apart
    // (equal lower ends, as slid starts can have, by index).
    std::vector<std::size_t> by_start = every_finger(N);
    std::stable_sort(by_start.begin(), by_start.end(),
                     [&](std::size_t p, std::size_t q) { return start[p].lo < start[q].lo; });
    for (std::size_t x = 0; x < N; ++x)
      for (std::size_t y = x + 1; y < N; ++y) {
        const std::size_t p = by_start[x], q = by_start[y];
        if (limited.fingers[p].edge == limited.fingers[q].edge) add_gap_row(p, q);
      }
    // -T_v(low corner) <= 0 and T_w(high corner) <= 0: a positive
    // coefficient reads the lower end at the low corner.
    const TorqueRow& V = context.closure.torques()[v];
    const TorqueRow& W = context.closure.torques()[w];
    Row rv = constant_row(-V.constant / L_), rw = constant_row(W.constant / L_);
    for (std::size_t k = 0; k < 3; ++k) {
      rv.coef[slot(V.finger[k]) + (V.coef[k] > 0 ? 0 : 1)] -= V.coef[k];
      rw.coef[slot(W.finger[k]) + (W.coef[k] > 0 ? 1 : 0)] += W.coef[k];
    }
    add_row(std::move(rv));
    add_row(std::move(rw));
    bound_ends(context.allowed);
    bound(size() - 1, 0.0, HUGE_VAL);
  }

  // The box at x, each region at least a point.
  std::vector<Interval> box(const std::vector<double>& x) const {
    std::vector<Interval> out = ends(x);
    for (Interval& r : out) r.hi = std::max(r.hi, r.lo);
    return out;
  }

 private:
  static std::vector<std::size_t> every_finger(std::size_t N) {
    std::vector<std::size_t> fingers(N);
    std::iota(fingers.begin(), fingers.end(), 0);
    return fingers;
  }
};

// The sets v, w whose torques are largest at the low corner and smallest at
// the high one: they certify the box if any pair does (closure/closure_model.hpp).
std::pair<std::size_t, std::size_t> certifying_pair(const ClosureModel& closure, const std::vector<Interval>& box) {
  const std::vector<double> low = closure.low_corner(box), high = closure.high_corner(box);
  std::size_t v = 0, w = 0;
  const LargeArray<TorqueRow>& rows = closure.torques();
  for (std::size_t k = 1; k < rows.size(); ++k) {
    if (rows[k].at(low) > rows[v].at(low)) v = k;
    if (rows[k].at(high) < rows[w].at(high)) w = k;
  }
  return {v, w};
}

// Fingers in distance limits beyond which only the start itself is
// polished: 2^k slid starts, each an SLSQP run (about 0.2 ms with five
// fingers), for each of global's starts and each combination of pieces.
constexpr std::size_t kMaxSlidFingers = 5;

// Whether a box keeps every constraint of the context and its limits
// exactly and passes both certificates: what the pipeline checks.
bool valid(const SolveContext& context, const Problem& limited, const std::optional<std::vector<Interval>>& box) {
  return box && !constraint_violation(limited, *box) && passes_certificates(limited, context.closure, *box);
}

// One SLSQP run from `start`, with the pair that certifies it best: its end
// fitted to the limits exactly, or nothing when that is not valid.
std::optional<std::vector<Interval>> polish_from(const SolveContext& context, const Problem& limited,
                                                 const std::vector<Interval>& start) {
  const auto [ccw_set, cw_set] = certifying_pair(context.closure, start);
  const CertifiedProgram program(context, limited, ccw_set, cw_set, start);
  const double L = limited.length_scale();
  std::vector<double> x;
  for (std::size_t i = 0; i < start.size(); ++i) {
    x.push_back(std::clamp(start[i].lo / L, program.lower()[2 * i], program.upper()[2 * i]));
    x.push_back(std::clamp(start[i].hi / L, program.lower()[2 * i + 1], program.upper()[2 * i + 1]));
  }
  x.push_back(std::max(0.0, min_length(start) / L));
  // A failed or roundoff-limited run keeps its last point, judged below.
  nlopt::opt opt = program.slsqp();
  x = nlopt_program::optimize_from(opt, std::move(x));
  // SLSQP keeps constraints to within its tolerance: fit the distance limits
  // exactly, and keep the box only if it passes everything the pipeline checks.
  std::optional<std::vector<Interval>> polished = fit_distances(limited, program.box(x));
  if (!valid(context, limited, polished)) return std::nullopt;
  return polished;
}

// The starts besides `found` itself: every placement of the regions of the
// fingers in a distance limit at the low or the high end of their allowed
// intervals (lengths kept), since a minimum distance limit is kept on
// either side of the grasps it forbids, and SLSQP stays on one side.
std::vector<std::vector<Interval>> slid_starts(const SolveContext& context, const std::vector<Interval>& found) {
  std::vector<std::size_t> fingers;
  for (const DistanceLimit& d : context.distances)
    for (std::size_t i : {d.i, d.j})
      if (std::find(fingers.begin(), fingers.end(), i) == fingers.end()) fingers.push_back(i);
  std::vector<std::vector<Interval>> out;
  if (fingers.size() > kMaxSlidFingers) return out;
  for (std::size_t mask = 0; mask < (std::size_t{1} << fingers.size()); ++mask) {
    std::vector<Interval> box = found;
    for (std::size_t k = 0; k < fingers.size(); ++k) {
      const std::size_t i = fingers[k];
      const Interval& a = context.allowed[i];
      const double length = std::min(found[i].length(), a.length());
      box[i] = (mask >> k) & 1 ? Interval{a.hi - length, a.hi} : Interval{a.lo, a.lo + length};
    }
    out.push_back(std::move(box));
  }
  return out;
}

}  // namespace

std::optional<std::vector<Interval>> polish_within_distances(const SolveContext& context,
                                                             const std::vector<Interval>& found, bool slide) {
  Problem limited = context.problem;
  limited.distances = context.distances;
  const std::optional<std::vector<Interval>> fitted_start = fit_distances(limited, found);
  std::optional<std::vector<Interval>> best = valid(context, limited, fitted_start) ? fitted_start : std::nullopt;
  std::vector<std::vector<Interval>> starts{fitted_start ? *fitted_start : found};
  if (slide)
    for (std::vector<Interval>& s : slid_starts(context, found)) starts.push_back(std::move(s));
  for (const std::vector<Interval>& start : starts)
    if (std::optional<std::vector<Interval>> polished = polish_from(context, limited, start))
      if (!best || min_length(*polished) > min_length(*best)) best = std::move(polished);
  return best;
}

}  // namespace fcregions
