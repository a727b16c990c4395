#include "global/pair_lp.hpp"

#include <algorithm>
#include <limits>

#include "model/dependent_sets.hpp"
#include "fcregions/error.hpp"
#include "solvers/simplex.hpp"

namespace fcregions {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

PairLp::PairLp(const ClosureModel& closure, const std::vector<Interval>& allowed, EdgeOrder order, double min_gap)
    : PairLp(closure, closure.rows(), allowed, std::move(order), min_gap) {}

PairLp::PairLp(const ClosureModel& closure, const DependentRows& sets, const std::vector<Interval>& allowed,
               EdgeOrder order, double min_gap)
    : closure_(&closure),
      sets_(&sets),
      orientation_(closure.model().orientation),
      scale_(closure.model().length_scale),
      gap_(min_gap),
      cap_(kInf) {
  std::vector<Interval> in_frame;
  for (const Interval& iv : allowed) {
    in_frame.push_back(orientation_ > 0 ? iv : Interval{-iv.hi, -iv.lo});
    lo_.push_back(in_frame.back().lo);
    hi_.push_back(in_frame.back().hi);
    cap_ = std::min(cap_, iv.length());
  }
  for (std::vector<std::size_t>& chain : order) {
    if (orientation_ < 0) std::reverse(chain.begin(), chain.end());
    cap_ = std::min(cap_, chain_capacity(in_frame, chain, gap_));
    chains_.push_back(std::move(chain));
  }
}

double PairLp::ccw_bound(std::size_t v) const {
  double ccw, cw;
  bounds(v, ccw, cw);
  return ccw;
}

double PairLp::cw_bound(std::size_t w) const {
  double ccw, cw;
  bounds(w, ccw, cw);
  return cw;
}

PairLp::FrameRow PairLp::frame_row(std::size_t k) const {
  FrameRow f{sets_->cone[k], 0.0, 0.0};
  for (double& c : f.row.coef) {
    c = frame(c);
    f.slope += c;
  }
  f.at_lo = f.row.at(lo_);
  return f;
}

bool PairLp::disjoint(std::size_t v, std::size_t w) const { return disjoint(frame_row(v), w); }

bool PairLp::disjoint(const FrameRow& V, std::size_t w) const {
  for (std::size_t k = 0; k < 3; ++k)
    if (V.row.coef[k] > 0 && coefficient(w, V.row.finger[k]) > 0) return false;
  return true;
}

double PairLp::closed_form(std::size_t v, std::size_t w) const {
  return closed_form(v, w, ccw_bound(v), cw_bound(w));
}

double PairLp::closed_form(std::size_t v, std::size_t w, double ccw_bound_v, double cw_bound_w) const {
  return closed_form(frame_row(v), w, frame_row(w), ccw_bound_v, cw_bound_w);
}

double PairLp::closed_form(const FrameRow& V, std::size_t w, const FrameRow& W, double ccw_bound_v,
                           double cw_bound_w) const {
  double z = std::min(ccw_bound_v, cw_bound_w);  // theta = 0, and theta -> infinity
  // w's coefficients of v's fingers, read once (the loops below read each up to four times).
  double dw[3];
  for (std::size_t j = 0; j < 3; ++j) dw[j] = coefficient(w, V.row.finger[j]);
  for (std::size_t k = 0; k < 3; ++k) {
    const double c = V.row.coef[k], d = c > 0 ? dw[k] : 0.0;
    if (d == 0) continue;
    const double theta = c / d;
    double num = V.at_lo - theta * W.at_lo, den = theta * W.slope;
    for (std::size_t j = 0; j < 3; ++j) {
      const std::size_t i = V.row.finger[j];
      const double e = V.row.coef[j] - theta * dw[j];
      if (e <= 0) continue;
      num += e * (hi_[i] - lo_[i]);
      den += e;
    }
    z = std::min(z, largest_root(num, den));
  }
  return z;
}

PairBox PairLp::to_arc_length(const std::vector<double>& low_ends, double z) const {
  PairBox out{z, {}};
  for (double a : low_ends)
    out.box.push_back(orientation_ > 0 ? Interval{a, a + z} : Interval{-(a + z), -a});
  return out;
}

// A box of length z certified by (v, w), z at most the closed form: fingers
// only v uses go to their upper ends, all others start at their lower ends,
// and the fingers both use rise, best ratio c_i / d_i first (the greedy
// fractional knapsack maximising T_v under T_w(a + z) <= 0) until T_v(a) >= 0.
// A rising finger is placed by the constraint in which it has the larger
// coefficient: T_v(a) = 0 when c_i >= d_i, T_w(a + z) = 0 otherwise. An
// error e in `need` or `room` then moves the other constraint by at most e,
// where placing by T_w alone would move T_v by e * c_i / d_i (docs/theory.md
// section 6).
PairBox PairLp::closed_form_box(std::size_t v, std::size_t w, double z) const {
  const FrameRow V = frame_row(v), W = frame_row(w);
  std::vector<double> a = lo_;
  struct Shared {
    std::size_t finger;
    double c, d;
  };
  std::vector<Shared> shared;
  for (std::size_t k = 0; k < 3; ++k) {
    if (V.row.coef[k] == 0) continue;
    const std::size_t i = V.row.finger[k];
    const double d = coefficient(w, i);
    if (d == 0)
      a[i] = hi_[i] - z;
    else
      shared.push_back({i, V.row.coef[k], d});
  }
  std::sort(shared.begin(), shared.end(), [](const Shared& x, const Shared& y) { return x.c * y.d > y.c * x.d; });
  double need = -V.row.at(a);                 // how far T_v(a) is below 0
  double room = -(W.row.at(a) + z * W.slope);  // how far T_w(a + z) is below 0
  for (const Shared& s : shared) {
    if (need <= 0) break;
    const double step =
        std::clamp(s.c >= s.d ? need / s.c : room / s.d, 0.0, std::max(0.0, hi_[s.finger] - z - lo_[s.finger]));
    a[s.finger] += step;
    need -= s.c * step;
    room -= s.d * step;
  }
  return to_arc_length(a, z);
}

std::optional<PairBox> PairLp::solve_by_closed_form(std::size_t v, std::size_t w) const {
  const double z = closed_form(v, w);
  if (!(z >= 0)) return std::nullopt;
  return closed_form_box(v, w, z);
}

bool PairLp::keeps_order(const PairBox& box) const {
  for (const std::vector<std::size_t>& chain : chains_)
    for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
      const Interval &p = box.box[chain[k]], &q = box.box[chain[k + 1]];
      // In the frame, chain[k]'s region ends min_gap or more before chain[k + 1]'s begins.
      if (orientation_ > 0 ? !(p.hi + gap_ <= q.lo) : !(q.hi + gap_ <= p.lo)) return false;
    }
  return true;
}

std::optional<PairBox> PairLp::solve(std::size_t v, std::size_t w) const {
  std::optional<PairBox> box = solve_by_closed_form(v, w);
  // With order constraints the closed form solves the relaxation without
  // them; a box of it that keeps the order anyway is optimal for the pair.
  if (has_order_constraints() && !(box && keeps_order(*box))) return solve_by_simplex(v, w);
  // A guard, not a path any known input takes: should rounding ever leave
  // the closed form's box outside a coupling constraint beyond the
  // certificate's tolerance, the simplex decides the pair.
  const double tol = closure_->tolerance();
  if (box && (sets_->torque[v].at(closure_->low_corner(box->box)) < -tol ||
              sets_->torque[w].at(closure_->high_corner(box->box)) > tol))
    return solve_by_simplex(v, w);
  return box;
}

std::optional<PairBox> PairLp::solve_by_simplex(std::size_t v, std::size_t w) const {
  // Variables beta_i = (a_i - lo_i) / L >= 0 and z / L >= 0, in the frame.
  const auto n = static_cast<Eigen::Index>(lo_.size());
  Eigen::Index links = 0;
  for (const auto& chain : chains_) links += static_cast<Eigen::Index>(chain.size()) - 1;
  const double L = scale_;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n + links + 2, n + 1);
  Eigen::VectorXd b(n + links + 2), c = Eigen::VectorXd::Zero(n + 1);
  c(n) = 1.0;
  Eigen::Index r = 0;
  for (Eigen::Index i = 0; i < n; ++i, ++r) {  // a_i + z <= hi_i
    A(r, i) = 1.0;
    A(r, n) = 1.0;
    b(r) = (hi_[i] - lo_[i]) / L;
  }
  for (const auto& chain : chains_)
    for (std::size_t k = 0; k + 1 < chain.size(); ++k, ++r) {  // a_p + z + gap <= a_q
      const auto p = static_cast<Eigen::Index>(chain[k]), q = static_cast<Eigen::Index>(chain[k + 1]);
      A(r, p) = 1.0;
      A(r, q) = -1.0;
      A(r, n) = 1.0;
      b(r) = (lo_[q] - lo_[p] - gap_) / L;
    }
  const FrameRow V = frame_row(v), W = frame_row(w);
  for (std::size_t k = 0; k < 3; ++k) {
    A(r, V.row.finger[k]) -= V.row.coef[k];      // T_v(a) >= 0
    A(r + 1, W.row.finger[k]) += W.row.coef[k];  // T_w(a + z) <= 0
  }
  b(r) = V.at_lo / L;
  A(r + 1, n) = W.slope;
  b(r + 1) = -W.at_lo / L;
  const SimplexResult lp = simplex_maximize(A, b, c);
  // A pair nobody could solve would make global's optimum unproven: say so
  // loudly (no known input does this; GLPK failing on a pair LP of a few
  // dozen rows would be a bug).
  if (lp.status == SimplexStatus::failed)
    throw InternalError("pair LP: neither the small simplex nor GLPK proved an answer");
  if (lp.status != SimplexStatus::optimal) return std::nullopt;
  std::vector<double> a(lo_.size());
  for (Eigen::Index i = 0; i < n; ++i) a[i] = lo_[i] + lp.x(i) * L;
  PairBox out = to_arc_length(a, lp.x(n) * L);
  out.by_simplex = true;
  return out;
}

}  // namespace fcregions
