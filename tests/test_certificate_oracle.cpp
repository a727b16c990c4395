// Both box certificates against an independent oracle, the convex hull of
// the primitive wrenches by qhull (support/wrench_hull.hpp), on random boxes
// that straddle the boundary of the FC-space: around a grasp within 1e-6 L
// of it (grasp_near_critical), each region 1e-6 L to 1e-1 L long
// (log-uniform). If a certificate calls a box FC, every corner of it
// (every one of the 2^N when N <= 5, else both extreme ones and 30 at
// random) has the origin strictly inside its hull; if a sampled grasp
// (those corners and 8 inner points) is clearly not FC (the origin 1e-7
// outside the hull, in the hull's units of wrenches scaled by L), the
// certificate says not FC. Each certificate asked on its own, the LP from
// its usual start and from the sets that decided the corners.

#include <catch2/catch.hpp>
#include <cmath>
#include <functional>

#include "closure/closure_model.hpp"
#include "closure/deciding_sets.hpp"
#include "fcregions/closure.hpp"
#include "support/random_problems.hpp"
#include "support/wrench_hull.hpp"

using namespace fcregions;
using namespace fcregions::test;

namespace {

using Certificate = std::function<ClosureVerdict(const GraspModel&, const ClosureModel&, const std::vector<Interval>&)>;

// The grasps the oracle looks at: corners (bit i of k: finger i at its
// upper end), then inner points.
std::vector<std::vector<double>> samples(Rng& rng, const std::vector<Interval>& box, std::vector<bool>& corner) {
  const std::size_t n = box.size();
  auto at = [&](std::uint64_t k) {
    std::vector<double> t;
    for (std::size_t i = 0; i < n; ++i) t.push_back((k >> i) & 1 ? box[i].hi : box[i].lo);
    return t;
  };
  std::vector<std::vector<double>> out;
  const std::uint64_t all = std::uint64_t{1} << n;
  if (n <= 5) {
    for (std::uint64_t k = 0; k < all; ++k) out.push_back(at(k));
  } else {
    out.push_back(at(0));
    out.push_back(at(all - 1));
    std::uniform_int_distribution<std::uint64_t> pick(1, all - 2);
    for (int k = 0; k < 30; ++k) out.push_back(at(pick(rng)));
  }
  corner.assign(out.size(), true);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int k = 0; k < 8; ++k) {
    std::vector<double> t;
    for (const Interval& iv : box) t.push_back(iv.lo + unit(rng) * (iv.hi - iv.lo));
    out.push_back(t);
    corner.push_back(false);
  }
  return out;
}

struct Seen {
  int boxes = 0, certified = 0, refuted = 0, straddling = 0;
};

void check_against_hull(const Certificate& certify, std::uint64_t seed) {
  Rng rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Seen seen;
  const int problems = sample_cases(80);
  for (int k = 0; k < problems; ++k) {
    const Problem p = sweep_problem(rng, k);
    const GraspModel model = build_grasp_model(p);
    const ClosureModel closure(model);
    bool reachable = true;
    for (std::size_t i = 0; i < p.fingers.size(); ++i) reachable = reachable && p.allowed(i).has_value();
    if (closure.forces_span() != Closure::fc || !reachable) continue;
    const double L = model.length_scale;
    for (int b = 0; b < 3; ++b) {
      const std::vector<double> c = grasp_near_critical(rng, p, model, 1e-6 * L * unit(rng));
      const std::vector<Interval> box = box_around(rng, p, c, L);
      const ClosureVerdict v = certify(model, closure, box);
      if (v.solver_failed) continue;
      ++seen.boxes;
      std::vector<bool> is_corner;
      bool clearly_out = false, some_inside = false;
      for (const std::vector<double>& t : samples(rng, box, is_corner)) {
        const double q = hull_quality(scaled_wrenches(model, t));
        INFO(describe(p, t) << "  box of the grasp " << describe(p, c) << "  qhull quality " << q << "  verdict "
                            << to_string(v.closure));
        if (v.closure == Closure::fc) CHECK(q > 0);
        some_inside = some_inside || q > 0;
        clearly_out = clearly_out || q < -1e-7;
      }
      if (clearly_out) {
        INFO("a grasp of the box is clearly not FC: " << describe(p, c));
        CHECK(v.closure == Closure::not_fc);
      }
      seen.certified += v.closure == Closure::fc;
      seen.refuted += clearly_out;
      seen.straddling += clearly_out && some_inside;
    }
  }
  // Not vacuous: boxes of every kind, many straddling the boundary.
  INFO("boxes " << seen.boxes << ", certified " << seen.certified << ", clearly refuted " << seen.refuted
                << ", straddling " << seen.straddling);
  CHECK(seen.boxes >= problems * 2);
  CHECK(seen.certified >= seen.boxes / 10);
  CHECK(seen.refuted >= seen.boxes / 10);
  CHECK(seen.straddling >= seen.boxes / 20);
}

}  // namespace

TEST_CASE("the two-corner certificate agrees with qhull on random boxes straddling the boundary", "[certificate]") {
  check_against_hull([](const GraspModel&, const ClosureModel& closure,
                        const std::vector<Interval>& box) { return closure.certify(box); },
                     2701);
}

TEST_CASE("the LP certificate agrees with qhull on random boxes straddling the boundary", "[certificate]") {
  check_against_hull([](const GraspModel& model, const ClosureModel&,
                        const std::vector<Interval>& box) { return certify_box(model, box); },
                     2702);
}

TEST_CASE("the LP certificate started from the deciding sets agrees with qhull on random boxes straddling the boundary",
          "[certificate]") {
  check_against_hull([](const GraspModel& model, const ClosureModel& closure, const std::vector<Interval>& box) {
    DecidingSets deciding;
    closure.certify(box, &deciding);
    return certify_box(model, box, deciding);
  }, 2702);  // the problems and boxes of the usual start's case
}
