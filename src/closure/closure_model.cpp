#include "closure/closure_model.hpp"

#include <algorithm>
#include <Eigen/Geometry>
#include <limits>
#include <optional>
#include <utility>

#include "closure/deciding_sets.hpp"
#include "model/dependent_sets.hpp"
#include "model/set_cursor.hpp"
#include "model/set_finder.hpp"
#include "model/wrench_vectors.hpp"
#include "base/lazy.hpp"
#include "base/tolerance.hpp"
#include "geometry/hull_surface.hpp"

namespace fcregions {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Rounding allowed for on the envelope's numbers, relative to the larger
// of L and the largest |torque|: each is a sum of a few products of numbers
// of that size (a few eps of it); 1e-12 leaves hundreds of times that, and
// is 1000 times below the band kMargin (1e-9 L) that the verdicts compare
// with, so only grasps within 1e-12 of a band's edge go to the full scan.
constexpr double kEnvelopeRounding = 1e-12;

// The fewest sets for which certify() asks the hull's surface first: a
// scan of both corners costs about 1 ns a set, the surface about 1 us at
// four to eight fingers (0.96 against 0.73 us at the 166 sets of
// nearregular-mu0.01-N8; 7.8 against 358 us at its 87 360 at N = 64).
constexpr std::size_t kEnvelopeFromSets = 512;

// The fast test's switch to the surface: after this many sets per
// primitive wrench (see test()); measured 64: the surface at 128 wrenches
// took 8 us, a set about 1 ns.
constexpr std::size_t kSetsPerWrench = 64;

// The sets that reach a value are found on demand only while the pairs
// that may hold them close at most P^3 / kReachingShare triples (P
// primitives; each triple counted from up to three of its pairs), about a
// quarter of the sets in general position (P^3 / 24; counting the sets
// would cost O(P^2) of its own): a set found on demand costs about 100 ns
// (its pairs' sines computed for it alone, a sort), one of the enumeration
// of every set about 15 ns with its reads, so past that the enumeration is
// cheaper.
constexpr std::size_t kReachingShare = 4 * 24;

// Once every set's row is made, reading one costs about 3 ns (a row at a
// grasp, growth's read), a set found on demand about 100 ns: the surface is
// asked only while the candidates number at most this share of the sets.
constexpr std::size_t kMadeRowsShare = 32;

}  // namespace

struct ClosureModel::Made {
  Lazy<std::vector<DependentSet>> dense;
  Lazy<DependentRows> rows;
  Lazy<SetFinder> finder;
  Lazy<std::size_t> count;
  Lazy<std::vector<std::size_t>> order;
};

// The primitives' angular order: their forces' alone, the same at every
// grasp (the surfaces' wrap and the finder read it; an atan2 a primitive and
// a sort, made once).
const std::vector<std::size_t>& ClosureModel::angular() const {
  return made_->order.get([this] { return angular_order(wrenches(model_, std::vector<double>(model_.finger_count, 0.0))); });
}

std::optional<double> ClosureModel::envelope_bound(const std::vector<double>& t, double sign, double& value,
                                                   SetMembers* members) const {
  std::vector<Eigen::Vector3d> w = wrenches(model_, t);
  double size = model_.length_scale;
  for (Eigen::Vector3d& x : w) {
    x.z() *= sign;
    size = std::max(size, std::abs(x.z()));
  }
  const std::optional<Triple> above = surface_above_origin(w, angular(), true);
  if (!above) return std::nullopt;
  const std::optional<SetRow> set = triangle_set(model_, *above, t, sign);
  if (!set) return std::nullopt;
  // Every dependent set's T at t is the height at the origin of the plane
  // through its lifted wrenches (f, sign * tau): below that of the
  // triangle's plane plus the most any wrench rises above that plane. A
  // rise beyond rounding is a wrap that rounding bent: the scan decides
  // (and the margin stays the best set's, not a bound on it).
  const auto& [a, b, c] = *above;
  Eigen::Vector3d n = (w[b] - w[a]).cross(w[c] - w[a]);
  if (n.z() < 0) n = -n;
  if (!(n.z() > 0)) return std::nullopt;
  double rise = 0;
  for (const Eigen::Vector3d& x : w) rise = std::max(rise, n.dot(x - w[a]) / n.z());
  const double slack = kEnvelopeRounding * size;
  if (rise > slack) return std::nullopt;
  const double at_origin = n.dot(w[a]) / n.z();
  value = sign * set->torque.at(t.data());
  if (members) *members = set->members;
  return std::max(value, at_origin) + rise + slack;
}

const SetFinder& ClosureModel::finder() const {
  return made_->finder.get([this] { return SetFinder(model_, angular()); });
}

double TorqueRow::coefficient(std::size_t i) const {
  double c = 0;
  for (std::size_t k = 0; k < 3; ++k)
    if (finger[k] == i) c += coef[k];
  return c;
}

ClosureModel::ClosureModel(GraspModel model)
    : model_(std::move(model)),
      made_(std::make_shared<Made>()),
      span_(forces_span_plane(model_)),
      tolerance_(tol::kMargin * model_.length_scale) {}

const DependentRows& ClosureModel::rows() const {
  return made_->rows.get([this] {
    // The finder's side table when it has one (made on demand first).
    return made_->finder.made() ? dependent_rows(model_, made_->finder.made_value().sides()) : dependent_rows(model_);
  });
}

bool ClosureModel::has_rows() const { return made_->rows.made(); }

SetCursor ClosureModel::cursor() const { return SetCursor(model_, finder().sides()); }

std::size_t ClosureModel::set_count() const {
  if (made_->rows.made()) return made_->rows.made_value().members.size();
  return made_->count.get([this] { return finder().count(); });
}
const SetMembers& ClosureModel::members(std::size_t k) const { return rows().members[k]; }
const LargeArray<TorqueRow>& ClosureModel::torques() const { return rows().torque; }
const LargeArray<TorqueRow>& ClosureModel::cone_torques() const { return rows().cone; }

std::optional<DependentRows> ClosureModel::reaching(const std::vector<double>& t, double sign, double floor) const {
  if (!made_->rows.made()) return finder().reaching(t, sign, floor, reaching_limit());
  // Below kEnvelopeFromSets sets, reading them costs less than the surface.
  if (set_count() < kEnvelopeFromSets) return std::nullopt;
  return finder().reaching(t, sign, floor, set_count() / kMadeRowsShare);
}

bool ClosureModel::each_reaching(const std::vector<double>& t, double sign, double floor,
                                 const std::function<void(const SetRow&)>& found) const {
  return !made_->rows.made() && finder().each_reaching(t, sign, floor, reaching_limit(), found);
}

std::size_t ClosureModel::reaching_limit() const {
  const std::size_t p = model_.primitives.size();
  return p * p * p / kReachingShare;
}

std::optional<SetRow> ClosureModel::top_set(const std::vector<double>& t, double sign) const {
  return finder().top(t, sign);
}

const std::vector<DependentSet>& ClosureModel::sets() const {
  return made_->dense.get([this] { return dependent_sets(model_); });
}

ClosureModel::ClosureModel(const ClosureModel&) = default;
ClosureModel::ClosureModel(ClosureModel&&) noexcept = default;
ClosureModel& ClosureModel::operator=(const ClosureModel&) = default;
ClosureModel& ClosureModel::operator=(ClosureModel&&) noexcept = default;
ClosureModel::~ClosureModel() = default;

double ClosureModel::best_ccw(const std::vector<double>& t) const {
  double best = -kInf;
  for (const TorqueRow& r : torques()) best = std::max(best, r.at(t.data()));
  return best;
}

double ClosureModel::best_cw(const std::vector<double>& t) const {
  double best = kInf;
  for (const TorqueRow& r : torques()) best = std::min(best, r.at(t.data()));
  return best;
}

double ClosureModel::margin(const std::vector<double>& t) const {
  double ccw = -kInf, cw = kInf;
  for (const TorqueRow& r : torques()) {
    const double v = r.at(t.data());
    ccw = std::max(ccw, v);
    cw = std::min(cw, v);
  }
  return std::min(ccw, -cw);
}

Closure ClosureModel::test(const std::vector<double>& t) const {
  if (span_ != Closure::fc) return span_;
  const double* x = t.data();
  double ccw = -kInf, cw = kInf;
  // A grasp that the first switch_at sets leave open (most often one that
  // is not FC, which reads every set) asks the hull's surface, when at
  // least as many sets are left: the surface costs about as much as
  // reading kSetsPerWrench sets a wrench (8 us, or 8 000 sets, at the 128
  // wrenches of 64 fingers with friction), so an FC grasp that the scan
  // settles soon never pays it, and no grasp pays more than twice what
  // the cheaper of the two would have cost (the rent-or-buy rule).
  const std::size_t switch_at = kSetsPerWrench * model_.primitives.size();
  const LargeArray<TorqueRow>& rows = torques();
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const double v = rows[k].at(x);
    ccw = std::max(ccw, v);
    cw = std::min(cw, v);
    if (ccw > tolerance_ && cw < -tolerance_) return Closure::fc;  // nothing later can change it
    if (k + 1 == switch_at && rows.size() >= 2 * switch_at)
      if (const std::optional<Closure> c = test_by_envelope(t)) return *c;
  }
  return classify(std::min(ccw, -cw), tolerance_);
}

std::optional<Closure> ClosureModel::test_by_envelope(const std::vector<double>& t) const {
  if (span_ != Closure::fc) return span_;
  double ccw = 0, minus_cw = 0;
  const std::optional<double> ccw_bound = envelope_bound(t, 1.0, ccw);
  if (!ccw_bound) return std::nullopt;
  const std::optional<double> minus_cw_bound = envelope_bound(t, -1.0, minus_cw);
  if (!minus_cw_bound) return std::nullopt;
  const Closure at_least = classify(std::min(ccw, minus_cw), tolerance_);
  const Closure at_most = classify(std::min(*ccw_bound, *minus_cw_bound), tolerance_);
  if (at_least != at_most) return std::nullopt;
  return at_least;
}

std::vector<double> ClosureModel::low_corner(const std::vector<Interval>& box) const {
  std::vector<double> t;
  t.reserve(box.size());
  for (const Interval& iv : box) t.push_back(model_.orientation > 0 ? iv.lo : iv.hi);
  return t;
}

std::vector<double> ClosureModel::high_corner(const std::vector<Interval>& box) const {
  std::vector<double> t;
  t.reserve(box.size());
  for (const Interval& iv : box) t.push_back(model_.orientation > 0 ? iv.hi : iv.lo);
  return t;
}

ClosureVerdict ClosureModel::certify(const std::vector<Interval>& box, DecidingSets* deciding) const {
  if (set_count() >= kEnvelopeFromSets && span_ == Closure::fc)
    if (std::optional<ClosureVerdict> v = certify_by_envelope(box, deciding)) return *std::move(v);
  return certify_by_scan(box, deciding);
}

ClosureVerdict ClosureModel::certify_by_scan(const std::vector<Interval>& box, DecidingSets* deciding) const {
  ClosureVerdict v;
  if (span_ != Closure::fc) {
    v.closure = Closure::not_fc;
    v.counter_example = low_corner(box);
    v.reason = "the force directions do not positively span the plane";
    return v;
  }
  v.forces_span = true;
  const std::vector<double> low = low_corner(box), high = high_corner(box);
  if (!deciding) {
    fill_verdict(best_ccw(low), best_cw(high), low, high, v);
    return v;
  }
  // best_ccw(low) and best_cw(high), and the first set reaching each.
  const LargeArray<TorqueRow>& rows = torques();
  double ccw = -kInf, cw = kInf;
  std::size_t at_ccw = rows.size(), at_cw = rows.size();
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (const double x = rows[k].at(low.data()); x > ccw) ccw = x, at_ccw = k;
    if (const double x = rows[k].at(high.data()); x < cw) cw = x, at_cw = k;
  }
  *deciding = DecidingSets{};
  if (at_ccw < rows.size()) deciding->ccw = members(at_ccw);
  if (at_cw < rows.size()) deciding->cw = members(at_cw);
  fill_verdict(ccw, cw, low, high, v);
  return v;
}

void ClosureModel::fill_verdict(double ccw, double cw, const std::vector<double>& low, const std::vector<double>& high,
                                ClosureVerdict& v) const {
  v.margin = std::min(ccw, -cw);
  v.closure = classify(*v.margin, tolerance_);
  if (v.closure == Closure::not_fc) {
    const bool ccw_fails = ccw < -tolerance_;
    v.counter_example = ccw_fails ? low : high;
    v.reason = std::string("no combination of the finger forces makes a pure ") +
               (ccw_fails ? "counter-clockwise" : "clockwise") + " torque";
  } else if (v.closure == Closure::critical) {
    v.reason = "critical: the lines of action of some forces are concurrent";
  }
}

std::optional<ClosureVerdict> ClosureModel::certify_by_envelope(const std::vector<Interval>& box,
                                                                DecidingSets* deciding) const {
  if (span_ != Closure::fc) return std::nullopt;
  // max_v T_v(low) in [ccw, ccw_bound], min_w T_w(high) in [cw_bound, cw]
  // (cw's numbers from the mirror image, sign -1). The verdict, and which
  // corner fails, are the scan's when they are the same at both ends of
  // those brackets.
  const std::vector<double> low = low_corner(box), high = high_corner(box);
  double ccw = 0, minus_cw = 0;
  DecidingSets sets;
  const std::optional<double> ccw_bound = envelope_bound(low, 1.0, ccw, &sets.ccw);
  if (!ccw_bound) return std::nullopt;
  const std::optional<double> minus_cw_bound = envelope_bound(high, -1.0, minus_cw, &sets.cw);
  if (!minus_cw_bound) return std::nullopt;
  const double cw = -minus_cw, cw_bound = -*minus_cw_bound;
  const Closure at_least = classify(std::min(ccw, -cw), tolerance_);
  const Closure at_most = classify(std::min(*ccw_bound, -cw_bound), tolerance_);
  if (at_least != at_most) return std::nullopt;
  const bool ccw_fails = ccw < -tolerance_, ccw_may_fail = *ccw_bound < -tolerance_;
  if (at_least == Closure::not_fc && ccw_fails != ccw_may_fail) return std::nullopt;  // which corner fails
  ClosureVerdict v;
  v.forces_span = true;
  fill_verdict(ccw, cw, low, high, v);
  if (deciding) *deciding = sets;
  return v;
}

}  // namespace fcregions
