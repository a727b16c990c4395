// Metamorphic tests of solve: moving, turning, scaling, mirroring the vertex
// order, relabelling the edges or reordering the fingers of a problem must
// not change its optimum (lengths scale with the problem; for optimize,
// NLopt's optimum where either frame kept the heuristic's box).

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <numeric>

#include "fcregions/closure.hpp"
#include "model/problem_json.hpp"
#include "fcregions/solve.hpp"
#include "support/random_problems.hpp"
#include "support/transforms.hpp"
#include "constraints/constraints.hpp"

using namespace fcregions;
using namespace fcregions::test;

namespace {

// Optima of the same problem computed in two frames agree to this relative
// accuracy: the solvers work on data scaled by L and are exact up to
// rounding, so 1e-7 leaves ample room for rounding in the transforms.
constexpr double kSameOptimum = 1e-7;

Problem random_case(Rng& rng, int k) {
  RandomProblemOptions o;
  o.friction = k % 2 == 0 ? 0.0 : std::uniform_real_distribution<double>(0.1, 1.5)(rng);
  o.fingers = o.friction == 0 ? 4 + k % 2 : 2 + k % 3;
  o.convex = k % 3 != 0;
  o.kinematic_limits = k % 4 == 0;
  o.shared_edges = k % 5 == 0;
  return random_problem(rng, o);
}

// Cases where both frames found regions; a sweep whose cases mostly end in
// `none` would compare nothing, so each test requires most to be found.
struct Compared {
  int found = 0, total = 0;
  int kept_heuristic = 0;  // optimize comparisons on NLopt's optima only
};

// When an optimize result kept the heuristic's box (it grew longer than
// NLopt's, result.hpp), NLopt's optimum of the construction: the
// paper's heuristic depends on how the fingers and edges are labelled, so
// where either frame kept it only NLopt's optima have to agree.
std::optional<double> nlopt_optimum(const Result& r) {
  const auto* d = std::get_if<OptimizeDetails>(&r.details);
  if (!d) return std::nullopt;
  return d->nlopt_min_length ? d->nlopt_min_length : d->subspace_min_length;
}

bool kept_heuristic(const Result& r) {
  const auto* d = std::get_if<OptimizeDetails>(&r.details);
  return d && d->nlopt_min_length;
}

// Solves `a` and `b` (the same problem in two frames, lengths scaled by
// `scale`) with `m`: both give the same status and, when found, certified
// regions whose minimum lengths agree.
Result check_same_optimum(const Problem& a, const Problem& b, double scale, Method m, Compared& compared) {
  const Result ra = solve(a, m), rb = solve(b, m);
  INFO("method " << to_string(m) << "  original: " << to_json(a).dump() << "  transformed: " << to_json(b).dump());
  REQUIRE(ra.status == rb.status);
  ++compared.total;
  if (ra.status != Status::found) return ra;
  ++compared.found;
  CHECK(ra.certified);
  CHECK(rb.certified);
  const bool nlopt_only = kept_heuristic(ra) || kept_heuristic(rb);
  compared.kept_heuristic += nlopt_only;
  const double x = nlopt_only ? *nlopt_optimum(ra) : ra.min_length();
  const double y = nlopt_only ? *nlopt_optimum(rb) : rb.min_length();
  CHECK_THAT(y, Catch::Matchers::WithinAbs(scale * x, kSameOptimum * scale * x + 1e-12 * scale));
  return ra;
}

// At least half of the random cases have regions (about 80 % do).
// optimize keeps the heuristic's box rarely (about 1 % of random problems):
// most comparisons are of the regions themselves.
void require_mostly_found(const Compared& c) {
  INFO(c.found << " of " << c.total << " comparisons had regions, " << c.kept_heuristic
               << " of optimize's NLopt optima only");
  REQUIRE(2 * c.found >= c.total);
  REQUIRE(20 * c.kept_heuristic <= c.found);
}

}  // namespace

TEST_CASE("moving, turning and scaling a problem scales its optimum and changes nothing else") {
  Rng rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Compared compared;
  for (int k = 0; k < sample_cases(60); ++k) {
    const Problem p = random_case(rng, k);
    // Shifted by up to 1000 times its size: far enough to lose three digits.
    const double scale = std::pow(10.0, -6 + 12 * unit(rng));
    const Similarity t{scale, 6.3 * unit(rng), 1e3 * scale * Vec2(unit(rng), -unit(rng))};
    CAPTURE(k, t.scale, t.angle);
    const Problem moved = transformed(p, t);
    for (Method m : kAllMethods) {
      // The original's regions, mapped, are an answer to the moved problem
      // too: independent, within its constraints. (The moved problem may
      // pick another box of the same minimum where the optimum is not unique.)
      const Result original = check_same_optimum(p, moved, t.scale, m, compared);
      if (original.status != Status::found) continue;
      std::vector<Interval> mapped;
      for (const Region& r : original.regions) mapped.push_back({t.scale * r.s.lo, t.scale * r.s.hi});
      CHECK(certify_box(build_grasp_model(moved), mapped).closure != Closure::not_fc);
      CHECK_FALSE(constraint_violation(moved, mapped));
    }
  }
  require_mostly_found(compared);
}

TEST_CASE("reversing the vertex order or relabelling the edges changes no optimum") {
  Rng rng(12);
  Compared compared;
  for (int k = 0; k < sample_cases(60); ++k) {
    const Problem p = random_case(rng, k);
    CAPTURE(k);
    for (Method m : {Method::optimize, Method::lp, Method::global}) {
      check_same_optimum(p, reversed(p), 1.0, m, compared);
      check_same_optimum(p, relabelled(p, 1 + k % 3), 1.0, m, compared);
    }
  }
  require_mostly_found(compared);
}

TEST_CASE("listing the fingers in another order changes no optimum") {
  Rng rng(13);
  Compared compared;
  for (int k = 0; k < sample_cases(60); ++k) {
    const Problem p = random_case(rng, k);
    std::vector<std::size_t> order(p.fingers.size());
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), rng);
    CAPTURE(k);
    for (Method m : {Method::optimize, Method::lp, Method::global})
      check_same_optimum(p, permuted(p, order), 1.0, m, compared);
  }
  require_mostly_found(compared);
}
