// The one-dimensional boundary searches of the threshold stages
// (quality/boundary_search.hpp) and the probes that feed them
// (QualityFrame::up_probe, down_probe): the bracket returned always holds
// the boundary, whatever the probes' guesses (a guess is never trusted,
// only probed), is as narrow as bisection's, and lands on the boundary in
// a few probes when the guesses are good; and on seeded problems the
// frame's cuts are sure (no point short of a cut keeps q, checked by
// up_keeps and down_keeps themselves) and its searches find what a plain
// bisection on up_keeps / down_keeps finds, in fewer probes.

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "closure/closure_model.hpp"
#include "fcregions/solve.hpp"
#include "quality/boundary_search.hpp"
#include "quality/quality.hpp"
#include "quality/quality_frame.hpp"
#include "support/random_problems.hpp"

using namespace fcregions;
using test::Rng;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A step at b on [0, 1], probed with a cut and a guess made by `advise`
// from the probe point (and b: the test's oracle, not the search's).
struct Step {
  double b;
  int probes = 0;
  template <class Advise>
  Probe at(double x, Advise advise) {
    ++probes;
    if (x >= b) return {true, x};
    const auto [cut, guess] = advise(x);
    return {false, cut, guess};
  }
};

}  // namespace

TEST_CASE("a rising boundary's bracket holds the step whatever the probes guess", "[boundary]") {
  Rng rng(20261224);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  constexpr int kSteps = 30;
  const double resolution = std::ldexp(1.0, -kSteps);
  for (int k = 0; k < test::cases(2000); ++k) {
    const double b = unit(rng);
    INFO("k " << k << ", b " << b);
    // Bisection alone (no cut, no guess): the bracket of bisection.
    Step plain{b};
    const auto [sure, holding] =
        rising_boundary([&](double x) { return plain.at(x, [&](double y) { return std::pair{y, kNaN}; }); }, 0.0,
                        1.0, kSteps);
    CHECK(sure <= b);
    CHECK(holding >= b);
    CHECK(holding - sure <= resolution);
    // Exact guesses land on the step: the guess, then the point just short of it.
    Step guessed{b};
    const auto [gs, gh] =
        rising_boundary([&](double x) { return guessed.at(x, [&](double y) { return std::pair{y, b}; }); }, 0.0,
                        1.0, kSteps);
    CHECK(gs <= b);
    CHECK(gh >= b);
    CHECK(gh - gs <= resolution);
    CHECK(guessed.probes <= 3);
    // Sure cuts that reach the step land on it at once.
    Step cut{b};
    const auto [cs, ch] =
        rising_boundary([&](double x) { return cut.at(x, [&](double) { return std::pair{b, kNaN}; }); }, 0.0, 1.0,
                        kSteps);
    CHECK(cs == b);
    CHECK(ch == b);
    // Guesses anywhere, cuts anywhere short of the step: the bracket still holds it.
    Step wild{b};
    const auto [ws, wh] = rising_boundary(
        [&](double x) {
          return wild.at(x, [&](double y) { return std::pair{y + unit(rng) * (b - y), unit(rng) * 1.2 - 0.1}; });
        },
        0.0, 1.0, kSteps);
    CHECK(ws <= b);
    CHECK(wh >= b);
    CHECK(wild.probes <= 2 * kSteps);
  }
}

TEST_CASE("a falling boundary is the rising one mirrored", "[boundary]") {
  Rng rng(7);
  std::uniform_real_distribution<double> unit(-2.0, 3.0);
  for (int k = 0; k < test::cases(1000); ++k) {
    const double b = unit(rng);
    INFO("k " << k << ", b " << b);
    // Holds on [-2, b], fails above; cuts point down (nothing above them holds).
    const auto [sure, holding] = falling_boundary(
        [&](double x) { return x <= b ? Probe{true, x} : Probe{false, x - 0.5 * (x - b), b}; }, -2.0, 3.0, 40);
    CHECK(sure >= b);
    CHECK(holding <= b);
    CHECK(sure - holding <= std::ldexp(5.0, -40));
  }
}

TEST_CASE("the frame's cuts are sure and its searches find bisection's boundary", "[boundary]") {
  Rng rng(31);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int searched = 0, with_cut = 0;
  long probes_cut = 0, probes_plain = 0;
  for (int k = 0; k < test::sample_cases(120); ++k) {
    test::RandomProblemOptions options;
    options.fingers = 2 + k % 4;
    options.friction = k % 3 == 0 ? 0.0 : 0.3;
    options.convex = k % 5 != 4;
    const std::optional<Problem> p = test::with_reachable_threshold(test::random_problem(rng, options), 0.5);
    if (!p) continue;
    INFO("k " << k << ": " << problem_text(*p));
    std::vector<Interval> allowed;
    for (std::size_t i = 0; i < p->fingers.size(); ++i) allowed.push_back(p->allowed(i).value());
    const ClosureModel closure(build_grasp_model(*p));
    const QualityFrame frame(closure, torque_scale(*p), *p->min_quality, allowed);
    const std::size_t n = frame.size();
    // A path from a random grasp towards the allowed intervals' high ends
    // (c_up rises along it, c_down falls), every finger moving or one.
    std::vector<double> base(n), dir(n);
    for (std::size_t i = 0; i < n; ++i) {
      base[i] = frame.lo(i) + unit(rng) * (frame.hi(i) - frame.lo(i)) / 2;
      dir[i] = k % 2 == 0 || i == 0 ? (frame.hi(i) - base[i]) : 0.0;
    }
    auto point = [&](double s) {
      std::vector<double> x = base;
      for (std::size_t i = 0; i < n; ++i) x[i] += s * dir[i];
      return x;
    };
    for (const bool up : {true, false}) {
      auto keeps = [&](double s) { return up ? frame.up_keeps(point(s)) : frame.down_keeps(point(s)); };
      // Sure cuts: along the path, no sampled point short of one keeps q.
      for (int t = 0; t < 5; ++t) {
        const double s = unit(rng);
        const Probe probe = up ? frame.up_probe(base, dir, s) : frame.down_probe(base, dir, s);
        CHECK(probe.holds == keeps(s));
        if (probe.holds || probe.cut == s) continue;
        ++with_cut;
        CHECK((up ? probe.cut > s : probe.cut < s));
        for (int m = 1; m < 8; ++m) {
          const double short_of = s + (std::min(1.0, std::max(0.0, probe.cut)) - s) * m / 8.0;
          INFO("s " << s << ", cut " << probe.cut << ", short of it " << short_of);
          CHECK(!keeps(short_of));
        }
      }
      // Where the predicate changes on [0, 1], both searches bracket one point.
      if (keeps(0.0) == keeps(1.0)) continue;
      ++searched;
      constexpr int kSteps = 40;
      int cut_probes = 0, plain_probes = 0;
      auto probe = [&](double s) {
        ++cut_probes;
        return up ? frame.up_probe(base, dir, s) : frame.down_probe(base, dir, s);
      };
      auto plain = [&](double s) {
        ++plain_probes;
        return Probe{keeps(s), s};
      };
      const auto found = up ? rising_boundary(probe, 0.0, 1.0, kSteps) : falling_boundary(probe, 0.0, 1.0, kSteps);
      const auto bisected = up ? rising_boundary(plain, 0.0, 1.0, kSteps) : falling_boundary(plain, 0.0, 1.0, kSteps);
      CHECK(keeps(found.second));
      CHECK(std::abs(found.first - bisected.first) <= 2 * std::ldexp(1.0, -kSteps));
      probes_cut += cut_probes;
      probes_plain += plain_probes;
    }
  }
  WARN(searched << " boundaries searched: " << probes_cut << " probes with cuts and guesses, " << probes_plain
                << " by bisection; " << with_cut << " cuts checked");
  CHECK(searched >= test::sample_cases(120) / 4);
  CHECK(probes_cut * 2 < probes_plain);
}
