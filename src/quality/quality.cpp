#include "quality/quality.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <optional>
#include <tuple>

#include "closure/closure_model.hpp"
#include "base/tolerance.hpp"
#include "model/wrench_vectors.hpp"
#include "geometry/hull_surface.hpp"

namespace fcregions {
namespace {

constexpr double kPi = 3.14159265358979323846;

bool in_hemisphere(const Eigen::Vector3d& u, Hemisphere hemisphere) {
  switch (hemisphere) {
    case Hemisphere::up: return u.z() >= 0;
    case Hemisphere::down: return u.z() <= 0;
    case Hemisphere::whole: break;
  }
  return true;
}

// The wrenches that can be vertices of the hull: of those sharing one force
// (fingers on one edge with one friction), the least and the largest torque
// only. The others lie on the segment between these two, so every plane
// that supports the hull through three non-collinear wrenches also passes
// through three non-collinear ones kept, and the forces, hence the equator,
// are unchanged (docs/quality.md, section 3).
std::vector<Eigen::Vector3d> extreme_torques(std::vector<Eigen::Vector3d> w) {
  std::sort(w.begin(), w.end(), [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::tie(a.x(), a.y(), a.z()) < std::tie(b.x(), b.y(), b.z());
  });
  std::vector<Eigen::Vector3d> kept;
  for (std::size_t k = 0; k < w.size(); ++k) {
    const bool first = k == 0 || w[k].head<2>() != w[k - 1].head<2>();
    const bool last = k + 1 == w.size() || w[k].head<2>() != w[k + 1].head<2>();
    if (first || last) kept.push_back(w[k]);
  }
  return kept;
}

double largest_norm(const std::vector<Eigen::Vector3d>& wrenches) {
  double r = 0;
  for (const Eigen::Vector3d& w : wrenches) r = std::max(r, w.norm());
  return r;
}

// A screen on the planes of min_support, before the exact test: a side of
// the plane through w_i with normal `normal` (not yet normalised) is closed
// when its offset is surely not below the best so far, or when a wrench
// surely lies beyond it by more than the slack; the exact test would refuse
// it either way, so the answer is the exact test's, bit for bit. "Surely":
// by kScreenMargin * R (R the largest |w|) beyond the bound, in squares
// with kScreenRelative of headroom, so that no square root is taken.
// The exact test computes its offset and its sides within ~10 eps R of the
// true values (three-term dot products of a unit normal with wrenches of
// norm <= R, after one division), and the screen's own squares within a
// few eps relative; kScreenMargin = 1e-12 (450 times 10 eps) and
// kScreenRelative = 1e-12 cover both many times over, and cost nothing:
// a plane within 1e-12 R of the bound is simply tested exactly.
// The wrench that refused a side last is tried first: on a convex hull
// the same few wrenches refuse most planes.
class PlaneScreen {
  static constexpr double kScreenMargin = 1e-12;
  static constexpr double kScreenRelative = 1e-12;
  // Below this |normal|^2 (nearly collinear wrenches) the squares could
  // underflow and lose their relative accuracy: such planes go to the exact
  // test unscreened. Wrenches have norm at least 1 (unit forces), so
  // bound^2 * n2 stays above 1e-224, far from the subnormals.
  static constexpr double kScreenSmallest = 1e-200;

 public:
  PlaneScreen(const std::vector<Eigen::Vector3d>& wrenches, double largest, double slack)
      : wrenches_(wrenches), margin_(kScreenMargin * largest), slack_(slack) {}

  // Which sides (open[0]: the normal, open[1]: its opposite) the exact
  // test must still see; false when none.
  bool any_open(const Eigen::Vector3d& normal, std::size_t i, double best, bool open[2]) {
    const double n2 = normal.squaredNorm();
    const double q = normal.dot(wrenches_[i]);
    if (!(n2 > kScreenSmallest)) return open[0] = open[1] = true;
    for (int s = 0; s < 2; ++s) {
      const double side = s == 0 ? 1.0 : -1.0;
      open[s] = !(surely_not_below(side * q, n2, best) || surely_beyond(normal, q, n2, side));
    }
    return open[0] || open[1];
  }

  // The exact test of min_support: every wrench on the inner side of the
  // plane u . w = offset; the first that is not becomes the side's witness.
  bool supports(const Eigen::Vector3d& u, double offset, double side) {
    for (std::size_t m = 0; m < wrenches_.size(); ++m)
      if (u.dot(wrenches_[m]) > offset) {
        witness_[side > 0 ? 0 : 1] = m;
        return false;
      }
    return true;
  }

 private:
  // side * offset >= best + margin, from the unnormalised offset p = side * q.
  bool surely_not_below(double p, double n2, double best) const {
    const double bound = best + margin_;
    return bound > 0 && p > 0 && p * p > bound * bound * n2 * (1 + kScreenRelative);
  }
  // The side's witness lies beyond the plane by more than slack + margin.
  bool surely_beyond(const Eigen::Vector3d& normal, double q, double n2, double side) const {
    const double r = side * (normal.dot(wrenches_[witness_[side > 0 ? 0 : 1]]) - q);
    const double bound = slack_ + margin_;
    return r > 0 && r * r > bound * bound * n2 * (1 + kScreenRelative);
  }

  const std::vector<Eigen::Vector3d>& wrenches_;
  double margin_, slack_;
  std::size_t witness_[2] = {0, 0};
};

}  // namespace

double torque_scale(const Problem& problem) { return problem.torque_scale.value_or(problem.length_scale()); }

std::vector<Eigen::Vector3d> quality_wrenches(const GraspModel& model, double rho, const std::vector<double>& t) {
  std::vector<Eigen::Vector3d> w = wrenches(model, t);
  for (Eigen::Vector3d& x : w) x.z() /= rho;
  return w;
}

Support equator_support(const std::vector<Eigen::Vector3d>& wrenches) {
  std::vector<double> angle;
  angle.reserve(wrenches.size());
  for (const Eigen::Vector3d& w : wrenches) angle.push_back(std::atan2(w.y(), w.x()));
  std::sort(angle.begin(), angle.end());
  // The widest gap between consecutive directions, the last one wrapping
  // round to the first; u bisects it (the direction farthest from every
  // force), and h(u) = cos(G / 2).
  double gap = 2 * kPi - (angle.back() - angle.front()), from = angle.back();
  for (std::size_t k = 1; k < angle.size(); ++k)
    if (angle[k] - angle[k - 1] > gap) {
      gap = angle[k] - angle[k - 1];
      from = angle[k - 1];
    }
  const double middle = from + gap / 2;
  return {std::cos(gap / 2), {std::cos(middle), std::sin(middle), 0.0}};
}

namespace {

// One triple's planes, as the scan of min_support tries them: the plane
// through w_i, w_j, w_k (i < j < k), oriented either way, whose normal lies
// in the hemisphere, whose offset d is below bound() and which supports
// every wrench (with the slack of kHullPlane), is handed to found(d, u),
// whose true return stops the scan. Most constructions are refused by the
// screen before the plane is normalised. Returns whether found stopped it.
template <class Bound, class Found>
[[gnu::always_inline]] inline bool try_triple(const std::vector<Eigen::Vector3d>& wrenches, const Triple& t, Hemisphere hemisphere,
                PlaneScreen& screen, double slack, Bound& bound, Found& found) {
  const auto [i, j, k] = t;
  const Eigen::Vector3d a = wrenches[j] - wrenches[i], b = wrenches[k] - wrenches[i];
  const Eigen::Vector3d normal = a.cross(b);
  bool open[2];
  if (!screen.any_open(normal, i, bound(), open)) return false;
  Eigen::Vector3d u = normal;
  const double length = u.norm();
  if (!(length > 0)) return false;  // collinear or repeated wrenches: no plane
  u /= length;
  const double offset = u.dot(wrenches[i]);
  for (const double side : {1.0, -1.0}) {
    if (!open[side > 0 ? 0 : 1]) continue;
    const Eigen::Vector3d v = side * u;
    const double d = side * offset;
    if (d < bound() && in_hemisphere(v, hemisphere) && screen.supports(v, d + slack, side) && found(d, v))
      return true;
  }
  return false;
}

// Wrenches within this distance (relative to the largest |w|) of a surface
// triangle's plane count as on its facet: every triple among them is a
// candidate, as the full scan would try it. 1000 times kHullPlane, so that
// the triples the scan accepts on a flat or nearly flat facet (within
// kHullPlane of supporting, their wrenches within a few kHullPlane of the
// facet) are all there, and far below any real gap between facets.
constexpr double kOnFacet = 1e-9;

// Every triple of the wrenches `on`, ascending.
void add_every_triple(std::vector<std::size_t>& on, std::vector<Triple>& triples) {
  std::sort(on.begin(), on.end());
  for (std::size_t a = 0; a < on.size(); ++a)
    for (std::size_t b = a + 1; b < on.size(); ++b)
      for (std::size_t c = b + 1; c < on.size(); ++c) triples.push_back({on[a], on[b], on[c]});
}

// The triples on the cylinder's side: of two forces next to each other
// in angle, the wrenches of either (two of one force when fingers share
// it, so three or four wrenches on a vertical plane, u_tau = 0, in both
// hemispheres). Their offset is the equator's minimum or more in exact
// arithmetic (the chord of the widest gap attains it), so they matter only
// as the full scan meets them: rounded, one can come out an ulp below
// equator_support.
void add_side_triples(const std::vector<Eigen::Vector3d>& w, const std::vector<std::size_t>& order,
                      std::vector<Triple>& triples) {
  // Where each run of one force starts in the angular order.
  std::vector<std::size_t> starts;
  for (std::size_t k = 0; k < order.size(); ++k)
    if (k == 0 || w[order[k - 1]].head<2>() != w[order[k]].head<2>()) starts.push_back(k);
  if (starts.size() < 2) return;
  std::vector<std::size_t> on;
  for (std::size_t r = 0; r < starts.size(); ++r) {
    const std::size_t next = (r + 1) % starts.size();
    const std::size_t end = next + 1 < starts.size() ? starts[next + 1] : order.size();
    if ((r + 1 < starts.size() ? starts[r + 1] : order.size()) - starts[r] + end - starts[next] < 3) continue;
    on.assign(order.begin() + static_cast<std::ptrdiff_t>(starts[r]),
              order.begin() + static_cast<std::ptrdiff_t>(r + 1 < starts.size() ? starts[r + 1] : order.size()));
    on.insert(on.end(), order.begin() + static_cast<std::ptrdiff_t>(starts[next]),
              order.begin() + static_cast<std::ptrdiff_t>(end));
    add_every_triple(on, triples);
  }
}

// The wraps of the surfaces facing the hemisphere (both for the whole
// sphere), from one angular order; `triangles` empty when a side has none
// (fewer than three distinct forces).
struct Surfaces {
  std::vector<std::size_t> order;
  std::vector<Triple> triangles;
  std::size_t upper = 0;  // triangles[0, upper) are the upper surface's, the rest the lower's
};

Surfaces surfaces(const std::vector<Eigen::Vector3d>& w, Hemisphere hemisphere) {
  Surfaces s{angular_order(w), {}, 0};
  for (const bool upper : {true, false}) {
    if (hemisphere == (upper ? Hemisphere::down : Hemisphere::up)) continue;
    const std::vector<Triple> side = hull_surface(w, s.order, upper);
    if (side.empty()) return {};
    s.triangles.insert(s.triangles.end(), side.begin(), side.end());
    if (upper) s.upper = side.size();
  }
  return s;
}

// Wrenches on one facet from which its triples are made as they are read
// rather than stored and sorted: the 64 coplanar wrenches of
// easy-alternate-mu0.1's top facet (N = 64) have 41 664, whose sort was
// nearly all of the quality's 18 ms.
constexpr std::size_t kStreamedFacet = 16;

// The triples of facet_triples, read in ascending order, each once: `few`
// (sorted, unique) merged with every triple of each large facet's
// wrenches (each list ascending), made as the merge reaches them.
struct FacetTriples {
  std::vector<Triple> few;
  std::vector<std::vector<std::size_t>> large;

  // Calls visit(t) on each triple in ascending order until it returns true;
  // returns whether one did.
  template <class Visit>
  bool each(Visit visit) const {
    // Each large facet's next triple, as positions (a < b < c) in its list.
    std::vector<std::array<std::size_t, 3>> at(large.size(), {0, 1, 2});
    const auto triple = [&](std::size_t f) {
      const std::vector<std::size_t>& on = large[f];
      return Triple{on[at[f][0]], on[at[f][1]], on[at[f][2]]};
    };
    const auto done = [&](std::size_t f) { return at[f][0] + 2 >= large[f].size(); };
    const auto advance = [&](std::size_t f) {
      std::array<std::size_t, 3>& p = at[f];
      const std::size_t n = large[f].size();
      if (++p[2] < n) return;
      if (++p[1] + 1 < n) {
        p[2] = p[1] + 1;
        return;
      }
      ++p[0];
      p[1] = p[0] + 1;
      p[2] = p[0] + 2;
    };
    std::size_t next_few = 0;
    while (true) {
      std::optional<Triple> least;
      if (next_few < few.size()) least = few[next_few];
      for (std::size_t f = 0; f < large.size(); ++f)
        if (!done(f) && (!least || triple(f) < *least)) least = triple(f);
      if (!least) return false;
      if (visit(*least)) return true;
      while (next_few < few.size() && few[next_few] == *least) ++next_few;
      for (std::size_t f = 0; f < large.size(); ++f)
        while (!done(f) && triple(f) == *least) advance(f);
    }
  }
};

// The triples of the surfaces' facets, every triple of wrenches on one
// facet, ascending; nothing when the wrap cannot stand in for the full
// scan: a triangle that rounding bent (its plane not pointing to its
// side, or some wrench beyond it by more than the slack). With
// `without_triangles`, a triangle with no other wrench on its facet is
// left out (the caller has tried it).
std::optional<FacetTriples> facet_triples(const std::vector<Eigen::Vector3d>& w, const Surfaces& s, double largest,
                                          double slack, bool without_triangles) {
  FacetTriples out;
  std::vector<Triple>& triples = out.few;
  std::vector<std::size_t> on;
  std::vector<std::vector<std::size_t>> facets;  // the wrenches of each flat facet met (more than three)
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    const bool upper = t < s.upper;
    const auto& [i, j, k] = s.triangles[t];
    Eigen::Vector3d u = (w[j] - w[i]).cross(w[k] - w[i]);
    u.normalize();
    if (upper != (u.z() > 0)) u = -u;
    if (!(upper ? u.z() > 0 : u.z() < 0)) return std::nullopt;
    const double d = u.dot(w[i]);
    on.clear();
    for (std::size_t m = 0; m < w.size(); ++m) {
      const double side = u.dot(w[m]) - d;
      if (side > slack) return std::nullopt;
      if (side >= -kOnFacet * largest) on.push_back(m);
    }
    if (on.size() == 3 && without_triangles) continue;
    // A flat facet's triangles share its wrenches: their triples once.
    if (on.size() > 3 && std::find(facets.begin(), facets.end(), on) != facets.end()) continue;
    if (on.size() > 3) facets.push_back(on);
    if (on.size() >= kStreamedFacet)
      out.large.push_back(on);  // ascending: the wrenches in index order
    else
      add_every_triple(on, triples);
  }
  add_side_triples(w, s.order, triples);
  std::sort(triples.begin(), triples.end());
  triples.erase(std::unique(triples.begin(), triples.end()), triples.end());
  return out;
}

// The fewest wrenches for which PlaneSource::fastest takes the facets. At
// 8 wrenches (four fingers with friction) the two cost about the same on
// the benchmark instances' grasps and the scan 1.6 times less on the
// regular 24-gon with two fingers on one edge (its screen refuses most of
// the 56 planes at once); from 10 on the facets cost less on every set
// measured (1.2-1.9 times at 10 and 12, 3.4-4.8 at 16, 32 at 64 on
// random sets; one machine, -O3).
constexpr std::size_t kFacetsFrom = 10;

// The candidate planes of min_support (docs/quality.md, Theorem 1): those
// of try_triple, over the triples of the hull's facets in the hemisphere
// (facet_triples), else over every triple i < j < k, in ascending order
// either way. With `first_found` (planes_reach, whose found stops at the
// first plane it is given), the wrap's own triangles are tried before
// anything else: a plane that try_triple accepts is one the full scan
// accepts too, so stopping there gives the scan's answer, and most answers
// come before the facets' other triples are made. Returns whether found
// stopped it.
template <class Bound, class Found>
bool scan_planes(const std::vector<Eigen::Vector3d>& wrenches, Hemisphere hemisphere, Bound bound, Found found,
                 PlaneSource source, bool first_found) {
  const double largest = largest_norm(wrenches);
  const double slack = tol::kHullPlane * largest;
  PlaneScreen screen(wrenches, largest, slack);
  if (source == PlaneSource::facets || (source == PlaneSource::fastest && wrenches.size() >= kFacetsFrom)) {
    const Surfaces s = surfaces(wrenches, hemisphere);
    if (!s.triangles.empty()) {
      if (first_found)
        for (const Triple& t : s.triangles)
          if (try_triple(wrenches, t, hemisphere, screen, slack, bound, found)) return true;
      if (const std::optional<FacetTriples> triples = facet_triples(wrenches, s, largest, slack, first_found))
        return triples->each(
            [&](const Triple& t) { return try_triple(wrenches, t, hemisphere, screen, slack, bound, found); });
    }
  }
  const std::size_t n = wrenches.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (std::size_t k = j + 1; k < n; ++k)
        if (try_triple(wrenches, {i, j, k}, hemisphere, screen, slack, bound, found)) return true;
  return false;
}

}  // namespace

Support min_support(const std::vector<Eigen::Vector3d>& all, Hemisphere hemisphere, PlaneSource source) {
  // Candidates: the equator and the planes of scan_planes. A plane can only
  // help when its offset is below the best so far, so most are never tested.
  const std::vector<Eigen::Vector3d> wrenches = extreme_torques(all);
  Support best = equator_support(wrenches);
  scan_planes(
      wrenches, hemisphere, [&] { return best.value; },
      [&](double d, const Eigen::Vector3d& v) {
        best = {d, v};
        return false;
      },
      source, false);
  return best;
}

bool planes_reach(const std::vector<Eigen::Vector3d>& all, Hemisphere hemisphere, double q, PlaneSource source) {
  return !plane_below(all, hemisphere, q, source);
}

std::optional<Support> plane_below(const std::vector<Eigen::Vector3d>& all, Hemisphere hemisphere, double q,
                                   PlaneSource source) {
  // min_support's value is the least of the equator and of every candidate
  // plane's offset, whatever the order they are met in; so no candidate
  // below q may support the wrenches. Planes at q or above need no support
  // test, and the first one found below q settles it.
  std::optional<Support> below;
  scan_planes(
      extreme_torques(all), hemisphere, [q] { return q; },
      [&](double d, const Eigen::Vector3d& v) {
        below = Support{d, v};
        return true;
      },
      source, true);
  return below;
}

GraspQuality grasp_quality(const GraspModel& model, double rho, const std::vector<double>& t) {
  const Support s = min_support(quality_wrenches(model, rho, t), Hemisphere::whole);
  return {std::max(0.0, s.value), to_direction(s.direction)};
}

BoxQuality box_quality(const ClosureModel& closure, double rho, const std::vector<Interval>& box) {
  // Every u . w_j(t) is nondecreasing along the box from A to B when
  // u_tau >= 0 and nonincreasing when u_tau <= 0 (docs/quality.md, Lemma 2).
  const std::vector<double> a = closure.low_corner(box), b = closure.high_corner(box);
  const Support up = min_support(quality_wrenches(closure.model(), rho, a), Hemisphere::up);
  const Support down = min_support(quality_wrenches(closure.model(), rho, b), Hemisphere::down);
  const bool up_binds = up.value <= down.value;
  const Support& s = up_binds ? up : down;
  return {std::max(0.0, s.value), up_binds ? a : b, to_direction(s.direction), rho};
}

}  // namespace fcregions
