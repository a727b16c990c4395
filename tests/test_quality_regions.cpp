// Regions whose every grasp keeps a quality threshold (Problem::min_quality,
// docs/quality.md section 7): the frictionless pinwheel's closed form,
// every found result certified above q (box_quality and sampled grasps),
// global's bounds against every method, q = 0 changing nothing, the
// format and the command line.

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "fcregions/error.hpp"
#include "closure/closure_model.hpp"
#include "methods/optimize.hpp"
#include "quality/quality.hpp"
#include "pipeline/threshold.hpp"
#include "pipeline/threshold_exact.hpp"
#include "io/result_json.hpp"
#include "fcregions/solve.hpp"
#include "base/tolerance.hpp"
#include "support/closed_forms.hpp"
#include "support/independent_search.hpp"
#include "support/random_problems.hpp"
#include "support/run_cli.hpp"
#include "support/shipped_problems.hpp"
#include "constraints/constraints.hpp"

using namespace fcregions;
using test::pinwheel_length;
using test::Rng;
namespace fs = std::filesystem;

namespace {

// The text of the results without their times (the only field that differs
// between two runs of one problem).
std::string without_seconds(const Result& r, const Problem& p) {
  Result copy = r;
  copy.seconds = 0;
  return result_file_text({copy}, p).value_or("uncertified");
}

// Every grasp of the result's regions keeps q: box_quality (exact), the
// corners' and sampled grasps' epsilon (independent of the two-corner
// theorem), within the rounding of the plane computation.
void check_keeps(Rng& rng, const Problem& p, const Result& r, double q) {
  const std::vector<Interval> box = box_of(r.regions);
  const ClosureModel closure(build_grasp_model(p));
  const double rho = torque_scale(p);
  CHECK(r.certified);
  CHECK(box_quality(closure, rho, box).epsilon >= q);
  REQUIRE(r.quality);
  CHECK(r.quality->epsilon >= q);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int k = 0; k < 40; ++k) {
    std::vector<double> t;
    for (const Interval& s : box) t.push_back(k < 2 ? (k == 0 ? s.lo : s.hi) : s.lo + unit(rng) * s.length());
    CHECK(grasp_quality(closure.model(), rho, t).epsilon >= q - 1e-12);
  }
}

// The problem without its threshold.
Problem without_threshold(Problem p) {
  p.min_quality.reset();
  return p;
}

// Random problem k (k picks the friction and convexity) with a threshold
// that some grasp of global's force-closure box reaches: a fraction of the
// epsilon of its centre grasp; nothing when global finds no box or that
// epsilon is tiny.
std::optional<Problem> thresholded(Rng& rng, int k, std::size_t fingers, bool kinematic_limits) {
  test::RandomProblemOptions options;
  options.fingers = fingers;
  options.friction = k % 3 == 0 ? 0.0 : 0.2 + 0.6 * (k % 5) / 4.0;
  options.convex = k % 4 != 3;
  options.kinematic_limits = kinematic_limits;
  return test::with_reachable_threshold(test::random_problem(rng, options), 0.2 + 0.6 * (k % 4) / 3.0);
}

// Lengths that agree up to the slack with which regions are compared with
// the constraints (tolerance.hpp).
double same_length(const Problem& p) { return tol::kConstraint * p.length_scale(); }

}  // namespace

TEST_CASE("global with min_quality brackets the pinwheel's closed form", "[quality]") {
  Problem p = load_problem(test::shipped_problem("square-pinwheel.json"));
  Rng rng(11);
  for (const double q : {0.02, 0.05, 0.1, 0.2, 0.3}) {
    CAPTURE(q);
    p.min_quality = q;
    const double z = pinwheel_length(q);
    // The symmetric box of length z keeps q (it is feasible), so the proven
    // upper bound is at least z; the lower bound is a length attained.
    const ClosureModel closure(build_grasp_model(p));
    const std::vector<Interval> symmetric{{2 - z, 2}, {2 - z, 2}, {0, z}, {0, z}};
    CHECK(std::abs(box_quality(closure, torque_scale(p), symmetric).epsilon - q) <= 1e-12);
    const Result r = solve(p, Method::global);
    REQUIRE(r.status == Status::found);
    check_keeps(rng, p, r, q);
    REQUIRE(r.bounds);
    CHECK(r.bounds->kind == LengthBounds::Kind::proven);
    CHECK(r.bounds->upper >= z - 1e-12);
    CHECK(r.min_length() <= r.bounds->upper);
    // The exact stage (docs/quality.md section 7.4) closes the bracket on
    // it (measured: the box within 6.1e-12 below z, the bound within
    // 3e-10 above it, since global runs the exact stage first).
    CHECK(r.min_length() >= z - 1e-9);
    CHECK(r.bounds->upper <= z * (1 + kExactGap));
    WARN("q = " << q << ": lower - z = " << r.min_length() - z << ", upper - z = " << r.bounds->upper - z);
    REQUIRE(r.threshold);
    CHECK(r.threshold->made == ThresholdRegions::Made::optimal);
    CHECK(r.threshold->min_quality == q);
    // optimize reaches it too; no method passes the proven bound (heuristic
    // and lp only shrink their boxes, which may hold no grasp of quality q).
    for (Method m : {Method::heuristic, Method::optimize, Method::lp}) {
      const Result other = solve(p, m);
      CAPTURE(to_string(m));
      if (m == Method::heuristic || m == Method::lp) {
        if (other.status == Status::none) continue;
      }
      REQUIRE(other.status == Status::found);
      check_keeps(rng, p, other, q);
      CHECK(other.min_length() <= r.bounds->upper + same_length(p));
      if (m == Method::optimize) CHECK(other.min_length() >= z - 1e-9);
    }
  }
}

// Two friction fingers facing each other on a square of side w (centre of
// mass at its centre, default rho = w / sqrt(2)), regions y in [-h, h] on
// the right and the left edge. Both torques grow with the right finger's y
// and fall with the left one's, so the low corner is R at -h, L at +h, and
// its wrenches are those of the two midpoint fingers (docs/quality.md
// section 5) moved by -c H along the torque axis (H = h / rho, c = cos phi,
// K = (w / 2) / rho): the tetrahedron's up-hemisphere facets, normals
// (-+K s, -+c K, c) / sqrt(K^2 + c^2), drop from the offset c K s / sqrt(K^2 +
// c^2) by c H c / sqrt(K^2 + c^2), and the equator gives min(sin phi, cos phi),
// never lower. Reflecting y maps the low corner to the high one and the up
// hemisphere to the down one, so
//   worst epsilon = c (K s - c H) / sqrt(K^2 + c^2),
// positive iff 2h < mu w (the force-closure condition).
double facing_quality(double w, double mu, double h) {
  const double c = 1 / std::hypot(1.0, mu), s = mu * c, rho = w / std::sqrt(2.0), K = w / 2 / rho, H = h / rho;
  return c * (K * s - c * H) / std::hypot(K, c);
}

TEST_CASE("global with min_quality brackets two facing friction fingers' closed form", "[quality]") {
  Rng rng(12);
  for (const double w : {2.0, 0.5}) {
    for (const double mu : {0.3, 1.0, 2.0}) {
      const double a = w / 2;
      Finger right, left;
      right.edge = 1;
      left.edge = 3;
      Problem p{"facing", Polygon({{-a, -a}, {a, -a}, {a, a}, {-a, a}}), Vec2(0, 0), mu, {right, left}, 0.0, std::nullopt};
      const ClosureModel closure(build_grasp_model(p));
      // The right edge runs up (y = s - w/2), the left one down (y = w/2 - s).
      auto box = [&](double h) { return std::vector<Interval>{{w / 2 - h, w / 2 + h}, {w / 2 - h, w / 2 + h}}; };
      for (const double h : {0.0, 0.1, 0.3}) {
        if (2 * h * 1.0001 >= std::min(mu, 1.0) * w) continue;
        CAPTURE(w, mu, h);
        CHECK(std::abs(box_quality(closure, torque_scale(p), box(h * w)).epsilon - facing_quality(w, mu, h * w)) <=
              1e-14);
      }
      // Thresholds: 0.8, 0.5, 0.2 of the midpoint grasp's epsilon (the first
      // test::cases(3) of them: the sanitizer run takes one).
      const double fractions[] = {0.8, 0.5, 0.2};
      for (int k = 0; k < std::min(3, test::cases(3)); ++k) {
        const double q = fractions[k] * facing_quality(w, mu, 0);
        // facing_quality(h) = q at h = rho (K s - q sqrt(K^2 + c^2) / c) / c, capped by the edge.
        const double c = 1 / std::hypot(1.0, mu), s = mu * c, rho = w / std::sqrt(2.0), K = 1 / std::sqrt(2.0);
        const double z = std::min(w, 2 * rho * (K * s - q * std::hypot(K, c) / c) / c);
        CAPTURE(w, mu, q, z);
        CHECK(box_quality(closure, torque_scale(p), box(z / 2)).epsilon >= q - 1e-14);
        p.min_quality = q;
        const Result r = solve(p, Method::global);
        REQUIRE(r.status == Status::found);
        check_keeps(rng, p, r, q);
        REQUIRE(r.bounds);
        CHECK(r.bounds->upper >= z - 1e-12 * w);  // the centred box keeps q
        CHECK(r.min_length() <= r.bounds->upper + same_length(p));
        // The exact stage closes the bracket on the centred box (measured:
        // both ends within 6.7e-16 of z; before it, the bound was above z
        // by up to 1.03e-3 w).
        CHECK(r.min_length() >= z - 1e-9 * w);
        CHECK(r.bounds->upper <= z * (1 + kExactGap));
        REQUIRE(r.threshold);
        CHECK(r.threshold->made == ThresholdRegions::Made::optimal);
        WARN("w " << w << " mu " << mu << " q " << q << ": lower - z = " << r.min_length() - z
                  << ", upper - z = " << r.bounds->upper - z);
      }
    }
  }
}

TEST_CASE("every method's regions keep min_quality, below global's proven bound", "[quality]") {
  Rng rng(1101);
  int found = 0, cases = 0, closed = 0;
  for (int k = 0; k < test::cases(60); ++k) {
    const std::optional<Problem> with_q = thresholded(rng, k, 3 + k % 2, k % 5 == 4);
    if (!with_q) continue;
    const Problem& p = *with_q;
    const double q = *p.min_quality;
    const Result plain = solve(without_threshold(p), Method::global);
    INFO(problem_text(p));
    ++cases;
    const Result global = solve(p, Method::global);
    REQUIRE(global.status == Status::found);  // the centre grasp keeps q, so shrinking global's box does
    check_keeps(rng, p, global, q);
    REQUIRE(global.bounds);
    CHECK(global.min_length() <= global.bounds->upper + same_length(p));
    CHECK(global.bounds->upper <= plain.min_length() + same_length(p));  // quality >= q > 0 implies FC
    closed += global.bounds->upper - global.min_length() <= 1e-6 * p.length_scale();
    for (Method m : {Method::heuristic, Method::optimize, Method::lp}) {
      const Result r = solve(p, m);
      CAPTURE(to_string(m));
      if (r.status != Status::found) continue;
      ++found;
      check_keeps(rng, p, r, q);
      CHECK(r.min_length() <= global.bounds->upper + same_length(p));
    }
  }
  WARN(cases << " problems, " << found << " other results found, global's gap below 1e-6 L on " << closed);
  CHECK(cases >= test::cases(60) / 3);
}

TEST_CASE("optimize builds regions under the threshold over Algorithm 2's choices, and global stays above it",
          "[quality]") {
  // The box optimize builds with min_quality q (NLopt over Algorithm 2's
  // free choices and the region ends, under c_up(A) >= q and c_down(B) >=
  // q): it must keep q by box_quality and the sampled grasps, the threshold
  // stage with it must never end shorter than without it, and global must
  // end at least as long as optimize.
  Rng rng(1201);
  int cases = 0, built = 0, longer = 0;
  for (int k = 0; k < test::cases(60); ++k) {
    const std::optional<Problem> with_q = thresholded(rng, k, 3 + k % 3, false);
    if (!with_q) continue;
    const Problem& p = *with_q;
    const double q = *p.min_quality;
    INFO(problem_text(p));
    ++cases;
    const ClosureModel closure(build_grasp_model(p));
    std::vector<Interval> allowed;
    for (std::size_t i = 0; i < p.fingers.size(); ++i) allowed.push_back(*p.allowed(i));
    MethodOutcome outcome = run_optimize(SolveContext{p, closure, allowed});
    if (!outcome.box) continue;
    const ThresholdOutcome with = meet_threshold(p, closure, allowed, Method::optimize, outcome, false);
    if (outcome.within_threshold) {
      ++built;
      const std::vector<Interval>& box = *outcome.within_threshold;
      CHECK(!constraint_violation(p, box));
      CHECK(box_quality(closure, torque_scale(p), box).epsilon >= q);
      std::uniform_real_distribution<double> unit(0, 1);
      for (int g = 0; g < 40; ++g) {
        std::vector<double> t;
        for (const Interval& s : box) t.push_back(s.lo + unit(rng) * s.length());
        CHECK(grasp_quality(closure.model(), torque_scale(p), t).epsilon >= q - 1e-12);
      }
    }
    outcome.within_threshold.reset();
    const ThresholdOutcome without = meet_threshold(p, closure, allowed, Method::optimize, outcome, false);
    if (without.box) {
      REQUIRE(with.box);
      CHECK(min_length(*with.box) >= min_length(*without.box));
      longer += min_length(*with.box) > min_length(*without.box) + same_length(p);
    }
    const Result global = solve(p, Method::global), optimize = solve(p, Method::optimize);
    if (optimize.status == Status::found) {
      REQUIRE(global.status == Status::found);
      CHECK(global.min_length() >= optimize.min_length() - same_length(p));
    }
  }
  WARN(cases << " problems, optimize built a box under the threshold on " << built << ", longer than without it on "
             << longer);
  CHECK(built >= cases / 2);
}

TEST_CASE("global with min_quality is at least as long as a certified random search, below its proven bound",
          "[quality]") {
  // The search (tests/support/independent_search.hpp) climbs over boxes of
  // one length judged by box_quality >= q alone: none of global's parts.
  // Its boxes must keep q, stay below global's proven upper bound, and not
  // beat global's answer (before the facet refinement of docs/quality.md
  // section 7.1 step 5, they did on 2 of these 14 problems, by up to
  // 8.9e-5 L: COBYLA stalled at a kink of the corner qualities).
  Rng rng(1301);
  test::SearchOptions options;
  options.starts = 8;
  int cases = 0, searched = 0, closed = 0;
  double closest = INFINITY;  // smallest global - search, relative to L
  for (int k = 0; k < test::cases(24); ++k) {
    const std::optional<Problem> with_q = thresholded(rng, k, 2 + k % 3, false);
    if (!with_q) continue;
    const Problem& p = *with_q;
    INFO(problem_text(p));
    ++cases;
    const Result global = solve(p, Method::global);
    REQUIRE(global.status == Status::found);  // the centre grasp keeps q
    REQUIRE(global.bounds);
    const std::optional<test::CertifiedBox> search = test::certified_search(p, rng, options);
    if (!search || search->length == 0) continue;
    ++searched;
    CHECK(box_quality(ClosureModel(build_grasp_model(p)), torque_scale(p), search->box).epsilon >= *p.min_quality);
    CHECK(search->length <= global.bounds->upper + same_length(p));
    // Only a closed bracket (made == optimal) proves that nothing is longer;
    // an improved box is a lower bound, which a search may beat: built with
    // clang, COBYLA stops elsewhere and the search beat global by 1 % of L
    // on one of these problems (the input above; issue 31 closes brackets).
    REQUIRE(global.threshold);
    if (global.threshold->made == ThresholdRegions::Made::optimal) {
      ++closed;
      CHECK(global.min_length() >= search->length - same_length(p));
    }
    closest = std::min(closest, (global.min_length() - search->length) / p.length_scale());
  }
  WARN(cases << " problems, the search found a box on " << searched << ", global's bracket closed on " << closed
             << "; global - search >= " << closest << " L");
  CHECK(searched >= cases / 2);
  CHECK(closed >= searched / 5);  // 6 of 15 at the full scale
}

TEST_CASE("a threshold at the best grasp's quality ends in regions or none, never in an error", "[quality]") {
  // The pinwheel's best grasp (every finger at its edge's middle) has
  // quality 1/sqrt(6) (docs/quality.md section 5): at that q the shrunk box
  // has length 0, and COBYLA refused its zero first step (the CLI's "BUG:
  // zero step size", exit 3).
  const double best = 1 / std::sqrt(6.0);
  for (double q : {best, std::nextafter(best, 0.0), std::nextafter(best, 1.0)}) {
    Problem p = test::square_pinwheel();
    p.min_quality = q;
    for (Method m : kAllMethods) {
      CAPTURE(q, to_string(m));
      Result r;
      REQUIRE_NOTHROW(r = solve(p, m));
      CHECK((r.status == Status::none || (r.status == Status::found && r.certified)));
    }
  }
}

TEST_CASE("min_quality 0 or absent changes no result", "[quality]") {
  std::vector<Problem> problems;
  for (const std::string& f : test::shipped_problem_files()) problems.push_back(load_problem(f));
  Rng rng(1102);
  for (int k = 0; k < test::cases(20); ++k) problems.push_back(test::sweep_problem(rng, k));
  for (Problem p : problems) {
    INFO(problem_text(p));
    p.min_quality.reset();
    Problem zero = p;
    zero.min_quality = 0.0;
    for (Method m : kAllMethods) {
      const Result a = solve(p, m), b = solve(zero, m);
      CHECK(!b.threshold);
      CHECK(without_seconds(a, p) == without_seconds(b, p));
    }
  }
}

TEST_CASE("min_quality is read, validated and written back", "[quality]") {
  const std::string base = R"({"polygon": [[-1, -1], [1, -1], [1, 1], [-1, 1]], "fingers": [{"edge": 1}, {"edge": 3}, {"edge": 2}, {"edge": 0}])";
  const Problem p = parse_problem_text(base + R"(, "min_quality": 0.125})", "q");
  REQUIRE(p.min_quality);
  CHECK(*p.min_quality == 0.125);
  CHECK(parse_problem_text(problem_text(p), "q").min_quality == p.min_quality);
  CHECK(!parse_problem_text(base + "}", "q").min_quality);
  CHECK(!parse_problem_text(problem_text(parse_problem_text(base + "}", "q")), "q").min_quality);
  for (const std::string bad : {"-0.5", "\"high\"", "true"}) {
    CAPTURE(bad);
    try {
      parse_problem_text(base + R"(, "min_quality": )" + bad + "}", "q");
      FAIL("accepted");
    } catch (const InputError& e) {
      CHECK(e.field() == "min_quality");
    }
  }
  Problem nan = p;
  nan.min_quality = std::nan("");
  CHECK_THROWS_AS(validate(nan), InputError);
}

TEST_CASE("a result's threshold record is written and read back", "[quality]") {
  Problem p = load_problem(test::shipped_problem("square-pinwheel.json"));
  p.min_quality = 0.1;
  const Result r = solve(p, Method::global);
  REQUIRE(r.threshold);
  const std::optional<std::string> text = result_file_text({r}, p);
  REQUIRE(text);
  const nlohmann::json j = nlohmann::json::parse(*text);
  CHECK(j["threshold"]["min_quality"] == 0.1);
  CHECK(j["threshold"]["cuts"] == r.threshold->cuts);
  CHECK(j["bounds"]["upper_is"] == "proven");
  const std::vector<Result> back = parse_result_file_text(*text, p);
  REQUIRE(back.size() == 1);
  REQUIRE(back[0].threshold);
  CHECK(back[0].threshold->made == r.threshold->made);
  CHECK(back[0].threshold->cuts == r.threshold->cuts);
  CHECK(back[0].threshold->min_quality == 0.1);
}

TEST_CASE("solve --min-quality overrides the problem's, and check certifies it", "[quality]") {
  const std::string pinwheel = test::shipped_problem("square-pinwheel.json");
  const std::string out = (test::scratch_dir("quality-regions") / "q.json").string();
  const test::CliRun run = test::run_cli("solve " + pinwheel + " --min-quality 0.1 --out " + out);
  CHECK(run.status == 0);
  CHECK_THAT(run.out, Catch::Contains("every grasp has quality >= 0.1") && Catch::Contains("proven upper bound"));
  CHECK(test::run_cli("check " + pinwheel + " " + out + " --min-quality 0.1").status == 0);
  const nlohmann::json j = nlohmann::json::parse(test::slurp(out));
  CHECK(std::abs(j["min_length"].get<double>() - pinwheel_length(0.1)) <= 1e-9);
  // check takes the problem's min_quality when --min-quality is absent.
  const fs::path dir = test::scratch_dir("quality-regions-check");
  Problem strict = load_problem(pinwheel);
  strict.min_quality = 0.2;
  const std::string strict_file = (dir / "strict.json").string();
  std::ofstream(strict_file) << problem_text(strict);
  CHECK(test::run_cli("check " + strict_file + " " + out).status == 1);
  CHECK(test::run_cli("check " + strict_file + " " + out + " --min-quality 0.1").status == 0);
  const test::CliRun bad = test::run_cli("solve " + pinwheel + " --min-quality -1");
  CHECK(bad.status == 2);
  CHECK_THAT(bad.err, Catch::Contains("--min-quality"));
}
