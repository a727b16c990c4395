#include "quality/ball_bound.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fcregions {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
// Newton steps of longest_under_cuts: each function it meets is piecewise
// linear with at most a few pieces per finger, so the steps end on the
// root's piece within a handful; the cap only guards against rounding
// that would keep a step from settling (every step is an upper bound).
constexpr int kNewtonSteps = 32;
// The error of a triangle's barycentric weights by Cramer's rule, in units
// of eps / |det|: the numerator and the determinant are each a cross
// product of differences of vectors of norm <= 1 (unit forces, |y_f| <= q
// <= 1), correct to about 16 ulps, and a weight's error is about the
// numerator's plus the weight (<= 1) times the determinant's, over |det|.
// A weight computed within that below 0 may be 0 (y_f on an edge), so the
// triangle counts as holding y_f and the weight is taken as 0; the cut is
// loosened by what the weights' errors can move its sum.
constexpr double kWeightUlps = 32;
// The sphere's radius below q, relative: the direction's normalisation
// rounds |y| by a few ulps, and a point outside the ball by d would need
// its cut loosened by d / u_tau, unbounded on steep facets.
constexpr double kRadiusUlps = 4;

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// One pair of cuts over one node: the functions of z whose roots bound it.
class PairCuts {
 public:
  PairCuts(const BallCut* up, const BallCut* down, const std::vector<double>& p, const std::vector<double>& q,
           const std::vector<double>& hi)
      : up_(up), down_(down), p_(p), q_(q), hi_(hi) {
    if (down_)
      for (std::size_t k = 0; k < down_->terms; ++k) {
        sigma_ += down_->coef[k];
        down_at_p_ += down_->coef[k] * p_[down_->finger[k]];
      }
    if (up_) {
      for (std::size_t k = 0; k < up_->terms; ++k) order_[k] = k;
      // The fractional knapsack raises first the fingers that cost the
      // high corner's cut least per unit of the low corner's.
      std::sort(order_.begin(), order_.begin() + up_->terms, [&](std::size_t a, std::size_t b) {
        return cost(a) * up_->coef[b] < cost(b) * up_->coef[a];
      });
      need_ = up_->rhs;
      for (std::size_t k = 0; k < up_->terms; ++k) need_ -= up_->coef[k] * p_[up_->finger[k]];
    }
  }

  // The longest z of the pair (longest_under_cuts).
  double longest(double zmax) const {
    double z = zmax;
    for (std::size_t i = 0; i < p_.size(); ++i) z = std::min(z, hi_[i] - p_[i]);
    if (!(z >= 0)) return -1.0;
    if (up_) {
      if (capacity(0).value < 0) return -1.0;
      z = root(z, [&](double t) { return capacity(t); });
    }
    if (down_) {
      if (slack(0).value < 0) return -1.0;
      z = root(z, [&](double t) { return slack(t); });
    }
    return std::max(0.0, z);
  }

 private:
  struct Value {
    double value;
    double slope;  // the left derivative: a supergradient, the function being concave
  };

  // The high corner's coefficient of the low corner's k-th finger.
  double cost(std::size_t k) const { return down_ ? down_->of(up_->finger[k]) : 0.0; }
  // How far finger i's low end can rise at z, min(q_i, hi_i - z) - p_i,
  // and its left derivative.
  double room(std::size_t i, double z) const { return std::min(q_[i], hi_[i] - z) - p_[i]; }
  double room_slope(std::size_t i, double z) const { return hi_[i] - z < q_[i] ? -1.0 : 0.0; }

  // The largest sum of the low corner's cut over the node's corners at z,
  // less its right-hand side: concave and nonincreasing in z.
  Value capacity(double z) const {
    Value c{-need_, 0.0};
    for (std::size_t k = 0; k < up_->terms; ++k) {
      c.value += up_->coef[k] * room(up_->finger[k], z);
      c.slope += up_->coef[k] * room_slope(up_->finger[k], z);
    }
    return c;
  }

  // The high corner's cut's room at z under the cheapest low corner that
  // meets the low corner's cut: concave and nonincreasing in z (the
  // knapsack's cost is convex and nonincreasing in the rooms, which are
  // concave in z).
  Value slack(double z) const {
    double spent = 0.0, slope = 0.0;
    if (up_ && need_ > 0) {
      double need = need_;
      std::size_t last = 0;
      for (std::size_t t = 0; t < up_->terms && need > 0; ++t) {
        const std::size_t k = order_[t];
        const double room_k = std::max(0.0, room(up_->finger[k], z)), use = need / up_->coef[k];
        last = t;
        if (use <= room_k) {  // the last one raised: it meets the need
          spent += cost(k) * use;
          break;
        }
        spent += cost(k) * room_k;
        need -= up_->coef[k] * room_k;
      }
      // The fingers raised to their room give way to the last one raised
      // as their rooms change.
      const std::size_t m = order_[last];
      const double rate = cost(m) / up_->coef[m];
      for (std::size_t t = 0; t < last; ++t) {
        const std::size_t k = order_[t];
        slope += (cost(k) - rate * up_->coef[k]) * room_slope(up_->finger[k], z);
      }
    }
    return {down_->rhs - down_at_p_ - sigma_ * z - spent, -sigma_ - slope};
  }

  // From z (where f may be below 0) Newton's steps towards the largest
  // root of the concave nonincreasing f: each tangent lies above f, so each
  // step stays at or beyond the root, an upper bound on it.
  template <class F>
  static double root(double z, F f) {
    for (int step = 0; step < kNewtonSteps; ++step) {
      const Value v = f(z);
      if (v.value >= 0 || !(v.slope < 0)) break;
      const double next = z - v.value / v.slope;
      if (!(next < z)) break;
      z = next;
    }
    return z;
  }

  const BallCut* up_;
  const BallCut* down_;
  const std::vector<double>& p_;
  const std::vector<double>& q_;
  const std::vector<double>& hi_;
  std::array<std::size_t, 3> order_{};
  double sigma_ = 0.0, down_at_p_ = 0.0, need_ = 0.0;
};

}  // namespace

double BallCut::of(std::size_t i) const {
  for (std::size_t k = 0; k < terms; ++k)
    if (finger[k] == i) return coef[k];
  return 0.0;
}

double longest_under_cuts(const BallCut* up, const BallCut* down, const std::vector<double>& p,
                          const std::vector<double>& q, const std::vector<double>& hi, double zmax) {
  return PairCuts(up, down, p, q, hi).longest(zmax);
}

BallBound::BallBound(const QualityFrame& frame) : frame_(frame) {
  std::vector<double> zero(frame.size(), 0.0);
  const std::vector<Eigen::Vector3d> w = frame.wrenches(zero);
  const auto& primitives = frame.closure().model().primitives;
  for (std::size_t j = 0; j < w.size(); ++j) {
    force_.push_back(w[j].head<2>());
    torque0_.push_back(w[j].z());
    rate_.push_back(frame.torque_rate(j));
    finger_.push_back(primitives[j].finger);
    for (const double x : {frame.lo(finger_[j]), frame.hi(finger_[j])})
      torque_ = std::max(torque_, std::abs(torque0_.back() + rate_.back() * x));
  }
}

BallCuts BallBound::cuts(const Eigen::Vector3d& up, const Eigen::Vector3d& down) const {
  BallCuts out;
  if (!(up.norm() > 0) || !(down.norm() > 0) || !up.allFinite() || !down.allFinite()) return out;
  const double radius = frame_.threshold() * (1 - kRadiusUlps * kEps);
  out.usable = true;
  out.low = cuts_of(radius * up.normalized(), Hemisphere::up);
  out.high = cuts_of(radius * down.normalized(), Hemisphere::down);
  return out;
}

std::vector<BallCut> BallBound::cuts_of(const Eigen::Vector3d& y, Hemisphere side) const {
  const Eigen::Vector2d yf = y.head<2>();
  std::vector<BallCut> out;
  const std::size_t n = force_.size();
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b)
      for (std::size_t c = b + 1; c < n; ++c) {
        const double det = cross(force_[b] - force_[a], force_[c] - force_[a]);
        // Two equal forces: no vertex of the weights holds both, and the
        // triangles with one of them hold every vertex that the other has.
        if (det == 0) continue;
        const double weight[3] = {cross(force_[b] - yf, force_[c] - yf) / det,
                                  cross(force_[c] - yf, force_[a] - yf) / det,
                                  cross(force_[a] - yf, force_[b] - yf) / det};
        const double error = kWeightUlps * kEps / std::abs(det);
        if (std::min({weight[0], weight[1], weight[2]}) < -error) continue;
        BallCut cut;
        double sum0 = 0.0;
        const std::size_t js[3] = {a, b, c};
        for (int k = 0; k < 3; ++k) {
          const double lambda = std::min(weight[k], 1.0);
          if (!(lambda > 0)) continue;  // no term: the cut's coefficients are > 0
          const std::size_t f = finger_[js[k]];
          std::size_t t = 0;
          while (t < cut.terms && cut.finger[t] != f) ++t;
          if (t == cut.terms) cut.finger[cut.terms++] = f;
          cut.coef[t] += lambda * rate_[js[k]];
          sum0 += lambda * torque0_[js[k]];
        }
        // The weights are known to `error` each, and the sums to a few ulps
        // of their terms: the cut is loosened by what both can move it.
        const double slack = (3 * error + 8 * kEps) * torque_ + 8 * kEps * y.norm();
        cut.rhs = side == Hemisphere::up ? y.z() - sum0 - slack : y.z() - sum0 + slack;
        out.push_back(cut);
      }
  return out;
}

BallBoundResult BallBound::bound(const std::vector<double>& p, const std::vector<double>& q, double zmax,
                                 const BallCuts& cuts) const {
  const std::size_t n = p.size();
  BallBoundResult result{zmax, std::vector<bool>(n, false)};
  if (!cuts.usable) return result;
  std::vector<double> hi(n);
  for (std::size_t i = 0; i < n; ++i) hi[i] = frame_.hi(i);
  // Each cut's own longest box, which bounds every pair it is in; the
  // pairs in the order of those.
  using Alone = std::pair<double, const BallCut*>;
  std::vector<Alone> lows, highs;
  for (const BallCut& c : cuts.low) lows.push_back({longest_under_cuts(&c, nullptr, p, q, hi, zmax), &c});
  for (const BallCut& c : cuts.high) highs.push_back({longest_under_cuts(nullptr, &c, p, q, hi, zmax), &c});
  auto longer = [](const Alone& a, const Alone& b) { return a.first > b.first; };
  std::sort(lows.begin(), lows.end(), longer);
  std::sort(highs.begin(), highs.end(), longer);
  // A pair beats the best so far only when both its cuts do.
  double best = 0.0;
  const BallCut *best_low = nullptr, *best_high = nullptr;
  for (const auto& [low_length, v] : lows) {
    if (!(low_length > best)) break;
    for (const auto& [high_length, w] : highs) {
      if (!(high_length > best)) break;
      const double z = longest_under_cuts(v, w, p, q, hi, zmax);
      if (z > best) {
        best = z;
        best_low = v;
        best_high = w;
      }
      if (best >= zmax) return result;
    }
  }
  result.length = best;
  for (const BallCut* c : {best_low, best_high})
    if (c)
      for (std::size_t k = 0; k < c->terms; ++k) result.deciding[c->finger[k]] = true;
  return result;
}

}  // namespace fcregions
