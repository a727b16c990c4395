#include "methods/polish.hpp"

#include <nlopt.hpp>

#include <algorithm>
#include <numeric>

#include "model/dependent_sets.hpp"
#include "constraints/constraints.hpp"
#include "solvers/nlopt_program.hpp"
#include "closure/certificate.hpp"
#include "base/tolerance.hpp"

namespace fcregions {
namespace {

using nlopt_program::Row;

// Variables x = [a_0, b_0, ..., a_{N-1}, b_{N-1}, z], every length / L; the
// rows are <= 0.
class Program {
 public:
  Program(const SolveContext& context, const Problem& limited, std::size_t v, std::size_t w,
          const std::vector<Interval>& start)
      : limited_(limited), L_(limited.length_scale()), n_(2 * start.size() + 1) {
    const std::size_t N = start.size();
    auto row = [&] { return Row{std::vector<double>(n_, 0.0), 0.0}; };
    for (std::size_t i = 0; i < N; ++i) {  // z <= b_i - a_i
      Row r = row();
      r.coef[2 * i] = 1.0;
      r.coef[2 * i + 1] = -1.0;
      r.coef[n_ - 1] = 1.0;
      rows_.push_back(r);
    }
    // Fingers on one edge keep the order they have in `start`, min_gap apart
    // (equal lower ends, as slid starts can have, by index).
    std::vector<std::size_t> by_start(N);
    std::iota(by_start.begin(), by_start.end(), 0);
    std::stable_sort(by_start.begin(), by_start.end(),
                     [&](std::size_t p, std::size_t q) { return start[p].lo < start[q].lo; });
    for (std::size_t x = 0; x < N; ++x)
      for (std::size_t y = x + 1; y < N; ++y) {
        const std::size_t p = by_start[x], q = by_start[y];
        if (limited.fingers[p].edge != limited.fingers[q].edge) continue;
        Row r = row();  // b_p + gap - a_q <= 0
        r.coef[2 * p + 1] = 1.0;
        r.coef[2 * q] = -1.0;
        r.constant = limited.min_gap / L_;
        rows_.push_back(r);
      }
    // -T_v(low corner) <= 0 and T_w(high corner) <= 0: a positive
    // coefficient reads the lower end at the low corner.
    const TorqueRow& V = context.closure.torques()[v];
    const TorqueRow& W = context.closure.torques()[w];
    Row rv = row(), rw = row();
    rv.constant = -V.constant / L_;
    rw.constant = W.constant / L_;
    for (std::size_t k = 0; k < 3; ++k) {
      rv.coef[2 * V.finger[k] + (V.coef[k] > 0 ? 0 : 1)] -= V.coef[k];
      rw.coef[2 * W.finger[k] + (W.coef[k] > 0 ? 1 : 0)] += W.coef[k];
    }
    rows_.push_back(rv);
    rows_.push_back(rw);
    for (std::size_t i = 0; i < N; ++i)
      for (int e = 0; e < 2; ++e) {
        lower_.push_back(context.allowed[i].lo / L_);
        upper_.push_back(context.allowed[i].hi / L_);
      }
    lower_.push_back(0.0);
    upper_.push_back(HUGE_VAL);
    for (std::size_t i = 0; i < N; ++i) slot_.push_back(static_cast<int>(2 * i));
  }

  const std::vector<Row>& rows() const { return rows_; }
  std::size_t distance_count() const { return nlopt_program::distance_constraint_count(limited_.distances); }
  const std::vector<double>& lower() const { return lower_; }
  const std::vector<double>& upper() const { return upper_; }

  // The distance constraints at x (<= 0 when kept), in units of L^2.
  void distances(double* result, const double* x, double* grad) const {
    nlopt_program::distance_constraints(limited_, limited_.distances, slot_, L_, n_, x, result, grad);
  }

  std::vector<Interval> box(const std::vector<double>& x) const {
    std::vector<Interval> out;
    for (std::size_t i = 0; 2 * i + 1 < n_; ++i) {
      const double a = x[2 * i] * L_, b = std::max(x[2 * i + 1] * L_, a);
      out.push_back({a, b});
    }
    return out;
  }

 private:
  const Problem& limited_;
  double L_;
  std::size_t n_;
  std::vector<Row> rows_;
  std::vector<double> lower_, upper_;
  std::vector<int> slot_;  // finger f's a_f is x[2 f]
};

void linear(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
  nlopt_program::rows_at(static_cast<const Program*>(data)->rows(), m, result, n, x, grad);
}

void distances(unsigned, double* result, unsigned, const double* x, double* grad, void* data) {
  static_cast<const Program*>(data)->distances(result, x, grad);
}

// The sets v, w whose torques are largest at the low corner and smallest at
// the high one: they certify the box if any pair does (fast_closure.hpp).
std::pair<std::size_t, std::size_t> certifying_pair(const ClosureModel& closure, const std::vector<Interval>& box) {
  const std::vector<double> low = closure.low_corner(box), high = closure.high_corner(box);
  std::size_t v = 0, w = 0;
  const std::vector<TorqueRow>& rows = closure.torques();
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
  const Program program(context, limited, ccw_set, cw_set, start);
  nlopt::opt opt = nlopt_program::slsqp_maximising_z(program.lower(), program.upper());
  opt.add_inequality_mconstraint(linear, const_cast<Program*>(&program),
                                 std::vector<double>(program.rows().size(), tol::kSolver));
  if (program.distance_count() > 0)
    opt.add_inequality_mconstraint(distances, const_cast<Program*>(&program),
                                   std::vector<double>(program.distance_count(), tol::kSolver));
  const double L = limited.length_scale();
  std::vector<double> x;
  for (std::size_t i = 0; i < start.size(); ++i) {
    x.push_back(std::clamp(start[i].lo / L, program.lower()[2 * i], program.upper()[2 * i]));
    x.push_back(std::clamp(start[i].hi / L, program.lower()[2 * i + 1], program.upper()[2 * i + 1]));
  }
  x.push_back(std::max(0.0, min_length(start) / L));
  double value = 0;
  try {
    opt.optimize(x, value);
  } catch (const std::exception&) {
    // A failed or roundoff-limited run keeps its last point, judged below.
  }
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
