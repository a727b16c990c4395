// The two-corner certificate from the hull's surface
// (ClosureModel::certify_by_envelope, docs/theory.md section 12) against the
// scan of every dependent set at both corners (certify_by_scan, which
// test_certificate_oracle checks against qhull): wherever the envelope
// decides, the same verdict and the same counter-example corner, and the
// margin within rounding (it is one set's T, the scan's the best set's);
// and it decides nearly everywhere, the maximal boxes of global (whose
// corners sit on the critical band) included. Boxes straddling the
// boundary (support/random_problems: grasp_near_critical, box_around),
// random boxes, global's regions on random and degenerate problems
// (regular polygons, mu = tan(pi / n): antiparallel forces, the origin on
// chords of the wrap) and on the benchmark instances up to 64 fingers.

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include "closure/closure_model.hpp"
#include "fcregions/closure.hpp"
#include "fcregions/solve.hpp"
#include "support/random_problems.hpp"
#include "support/run_cli.hpp"

using namespace fcregions;
using namespace fcregions::test;

namespace {

// Margins agree to this, relative to L: both are T values of sets, sums of
// a few products of numbers of order L (a few eps L each); the envelope's
// set is within kEnvelopeRounding (1e-12 of L or the largest torque) of
// the best. 1e-11 L is 100 times below the band, 1e-9 L.
constexpr double kAgree = 1e-11;

struct Count {
  int asked = 0, decided = 0;
};

// The envelope's verdict is the scan's wherever it decides.
void require_same(const Problem& p, const ClosureModel& closure, const std::vector<Interval>& box, Count& count) {
  ++count.asked;
  const std::optional<ClosureVerdict> e = closure.certify_by_envelope(box);
  const ClosureVerdict s = closure.certify_by_scan(box);
  INFO(problem_text(p));
  if (!e) return;
  ++count.decided;
  REQUIRE(e->closure == s.closure);
  REQUIRE(e->counter_example == s.counter_example);
  REQUIRE(e->forces_span == s.forces_span);
  REQUIRE(e->margin.has_value());
  REQUIRE_THAT(*e->margin, Catch::Matchers::WithinAbs(*s.margin, kAgree * closure.model().length_scale));
  // One set's T: never above the scan's best.
  CHECK(*e->margin <= *s.margin + kAgree * closure.model().length_scale);
  CHECK(closure.certify(box).closure == s.closure);
}

std::vector<Interval> regions_of(const Result& r) {
  std::vector<Interval> box;
  for (const Region& g : r.regions) box.push_back(g.s);
  return box;
}

bool reachable(const Problem& p) {
  for (std::size_t i = 0; i < p.fingers.size(); ++i)
    if (!p.allowed(i)) return false;
  return true;
}

}  // namespace

TEST_CASE("the envelope certificate is the scan's on boxes straddling the boundary", "[certificate]") {
  Rng rng(9101);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Count count;
  int not_fc = 0, fc = 0;
  for (int k = 0; k < sample_cases(200); ++k) {
    const Problem p = sweep_problem(rng, k);
    const GraspModel model = build_grasp_model(p);
    const ClosureModel closure(model);
    if (closure.forces_span() != Closure::fc || !reachable(p)) continue;
    for (int b = 0; b < 4; ++b) {
      const std::vector<double> c = grasp_near_critical(rng, p, model, 1e-6 * model.length_scale * unit(rng));
      const std::vector<Interval> box = box_around(rng, p, c, model.length_scale);
      require_same(p, closure, box, count);
      const Closure verdict = closure.certify_by_scan(box).closure;
      not_fc += verdict == Closure::not_fc;
      fc += verdict == Closure::fc;
    }
  }
  INFO("asked " << count.asked << ", decided " << count.decided << ", fc " << fc << ", not fc " << not_fc);
  CHECK(count.decided >= count.asked * 9 / 10);
  CHECK(fc >= count.asked / 10);
  CHECK(not_fc >= count.asked / 10);
}

TEST_CASE("the envelope certificate is the scan's on global's regions of random and degenerate problems",
          "[certificate]") {
  Rng rng(9102);
  Count count;
  for (int k = 0; k < sample_cases(160); ++k) {
    const Problem p = k % 2 == 0 ? sweep_problem(rng, k)
                                 : degenerate_problem(rng, 2 + static_cast<std::size_t>(k % 5), k % 4 != 1);
    if (!reachable(p)) continue;
    const Result r = solve(p, Method::global);
    if (r.status != Status::found) continue;
    const ClosureModel closure(build_grasp_model(p));
    std::vector<Interval> box = regions_of(r);
    require_same(p, closure, box, count);
    // Each region grown by 1 % of L at its low end (or what is left of the
    // allowed interval): past the critical corner, not FC.
    for (std::size_t i = 0; i < box.size(); ++i) box[i].lo = std::max(p.allowed(i)->lo, box[i].lo - 0.01 * closure.model().length_scale);
    require_same(p, closure, box, count);
  }
  INFO("asked " << count.asked << ", decided " << count.decided);
  CHECK(count.decided >= count.asked * 3 / 4);
}

TEST_CASE("the envelope certificate is the scan's on global's regions of the benchmark instances", "[certificate]") {
  namespace fs = std::filesystem;
  Count count;
  for (const auto& entry : fs::directory_iterator(fs::path(source_dir()) / "problems" / "bench")) {
    if (entry.path().extension() != ".json" || entry.path().filename().string().rfind("object-", 0) == 0) continue;
    const Problem p = load_problem(entry.path().string());
    const Result r = solve(p, Method::global);
    REQUIRE(r.status == Status::found);
    const ClosureModel closure(build_grasp_model(p));
    INFO(entry.path().filename().string());
    require_same(p, closure, regions_of(r), count);
  }
  // Every instance, the antiparallel (frictionless, regular) ones too.
  CHECK(count.decided == count.asked);
  CHECK(count.asked >= 20);
}

TEST_CASE("the envelope's fast test is the scan's on grasps near the boundary", "[certificate]") {
  Rng rng(9103);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int asked = 0, decided = 0, not_fc = 0;
  for (int k = 0; k < sample_cases(200); ++k) {
    const Problem p = k % 3 == 2 ? degenerate_problem(rng, 2 + static_cast<std::size_t>(k % 5), k % 2 == 0)
                                 : sweep_problem(rng, k);
    const GraspModel model = build_grasp_model(p);
    const ClosureModel closure(model);
    if (closure.forces_span() != Closure::fc || !reachable(p)) continue;
    for (int g = 0; g < 4; ++g) {
      // Near the boundary (within 1e-6 L), or at random.
      const std::vector<double> t = g % 2 == 0 ? grasp_near_critical(rng, p, model, 1e-6 * model.length_scale * unit(rng))
                                               : random_grasp(rng, p);
      const Closure scan = classify(closure.margin(t), closure.tolerance());
      INFO(problem_text(p) << describe(p, t));
      REQUIRE(closure.test(t) == scan);
      ++asked;
      not_fc += scan == Closure::not_fc;
      if (const std::optional<Closure> e = closure.test_by_envelope(t)) {
        ++decided;
        REQUIRE(*e == scan);
      }
    }
  }
  INFO("asked " << asked << ", decided " << decided << ", not fc " << not_fc);
  CHECK(decided >= asked * 9 / 10);
  CHECK(not_fc >= asked / 10);
}
