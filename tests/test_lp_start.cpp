// The LP certificate started from the sets that decided the corners
// (closure/deciding_sets.hpp) against its usual start from the rows' basis:
// the same verdict and, up to the simplex's tolerance, the same margin on
// random boxes straddling the boundary of the FC-space (the sets from the
// scan of every set, and from the hull's surface where that decides);
// a start that is not optimal (the set of the *smallest* T at the corner)
// or names no set of the model ends the same way. And the thread's kept
// GLPK problem (solvers/glpk_problems.hpp): threads that free their
// environment after each LP or only at their exit (before or after the
// kept problem goes), and models of other sizes in turn, leave every
// verdict as the main thread's (AddressSanitizer would see a problem used
// after its environment was freed, LeakSanitizer an environment left).

#include <glpk.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <thread>

#include "base/tolerance.hpp"
#include "closure/closure_model.hpp"
#include "closure/deciding_sets.hpp"
#include "model/dependent_sets.hpp"
#include "solvers/glpk_problems.hpp"
#include "support/random_problems.hpp"

using namespace fcregions;
using namespace fcregions::test;

namespace {

// Two margins of one box by two runs of the simplex: each is the LP's
// optimum recomputed at the solver's (y, t), which stops within kSolver
// of the optimum on data of order one, so they agree within a few times
// that of L (and 100 times below the band kMargin that the verdicts read).
constexpr double kSameMargin = 10 * tol::kSolver;

// The set with the smallest T at t: a start that is not optimal (the
// largest is), unless every set ties.
SetMembers worst_set(const ClosureModel& closure, const std::vector<double>& t) {
  const LargeArray<TorqueRow>& rows = closure.torques();
  std::size_t worst = 0;
  for (std::size_t k = 1; k < rows.size(); ++k)
    if (rows[k].at(t.data()) < rows[worst].at(t.data())) worst = k;
  return closure.members(worst);
}

void same_verdict(const ClosureVerdict& a, const ClosureVerdict& b, double L) {
  REQUIRE(!a.solver_failed);
  REQUIRE(!b.solver_failed);
  REQUIRE(a.margin.has_value());
  REQUIRE(b.margin.has_value());
  CHECK(std::abs(*a.margin - *b.margin) <= kSameMargin * L);
  // Within kSameMargin of a band's edge the two may read either side.
  const double edge = std::min(std::abs(std::abs(*a.margin) - tol::kMargin * L), std::abs(*a.margin));
  if (edge > kSameMargin * L) CHECK(a.closure == b.closure);
}

struct Seen {
  int boxes = 0, fc = 0, not_fc = 0, envelope = 0, started = 0;
};

void check_starts(Rng& rng, const Problem& p, Seen& seen) {
  const GraspModel model = build_grasp_model(p);
  const ClosureModel closure(model);
  for (std::size_t i = 0; i < p.fingers.size(); ++i)
    if (!p.allowed(i)) return;
  if (closure.forces_span() != Closure::fc) return;
  const double L = model.length_scale;
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int b = 0; b < 3; ++b) {
    const std::vector<double> c = grasp_near_critical(rng, p, model, 1e-6 * L * unit(rng));
    const std::vector<Interval> box = box_around(rng, p, c, L);
    INFO(describe(p, c) << "  box lengths from " << box.front().hi - box.front().lo);
    const ClosureVerdict usual = certify_box(model, box);
    if (usual.solver_failed) continue;
    ++seen.boxes;
    seen.fc += usual.closure == Closure::fc;
    seen.not_fc += usual.closure == Closure::not_fc;
    // The sets of the scan of every set, and of the hull's surface where it decides.
    DecidingSets deciding;
    closure.certify_by_scan(box, &deciding);
    REQUIRE(deciding.ccw.count >= 2);
    REQUIRE(deciding.cw.count >= 2);
    seen.started += deciding.ccw.count == 3 || deciding.cw.count == 3;
    same_verdict(usual, certify_box(model, box, deciding), L);
    DecidingSets from_surface;
    if (closure.certify_by_envelope(box, &from_surface)) {
      ++seen.envelope;
      same_verdict(usual, certify_box(model, box, from_surface), L);
    }
    const DecidingSets worse{worst_set(closure, closure.low_corner(box)), deciding.cw};
    same_verdict(usual, certify_box(model, box, worse), L);
    DecidingSets none = deciding;
    none.ccw.index = {0, 1, static_cast<std::uint32_t>(model.primitives.size())};
    none.ccw.count = 3;
    same_verdict(usual, certify_box(model, box, none), L);
  }
}

}  // namespace

TEST_CASE("the LP certificate started from the deciding sets gives the usual start's verdict", "[certificate]") {
  Rng rng(3301);
  Seen seen;
  const int problems = sample_cases(400);
  for (int k = 0; k < problems; ++k) check_starts(rng, sweep_problem(rng, k), seen);
  for (int k = 0; k < sample_cases(40); ++k) check_starts(rng, near_regular_problem(rng, 8, 0.3, 0.01), seen);
  INFO("boxes " << seen.boxes << ", fc " << seen.fc << ", not fc " << seen.not_fc << ", from the surface "
                << seen.envelope << ", started from a triple " << seen.started);
  CHECK(seen.boxes >= problems * 2);
  CHECK(seen.fc >= seen.boxes / 10);
  CHECK(seen.not_fc >= seen.boxes / 10);
  CHECK(seen.started >= seen.boxes / 2);
  CHECK(seen.envelope >= seen.boxes / 2);
}

TEST_CASE("the thread's kept GLPK problem: threads that free their environment and models of other sizes",
          "[certificate]") {
  Rng rng(3302);
  std::vector<std::pair<GraspModel, std::vector<Interval>>> cases;
  for (int k = 0; k < 12; ++k) {
    const Problem p = sweep_problem(rng, k);
    bool reachable = true;
    for (std::size_t i = 0; i < p.fingers.size(); ++i) reachable = reachable && p.allowed(i).has_value();
    if (!reachable) continue;
    const GraspModel model = build_grasp_model(p);
    cases.emplace_back(model, box_around(rng, p, random_grasp(rng, p), model.length_scale));
  }
  REQUIRE(cases.size() >= 8);
  std::vector<ClosureVerdict> here;
  for (const auto& [model, box] : cases) here.push_back(certify_box(model, box));
  // Thread a frees its environment after every LP (free_environment, as
  // the library's workers do at their end); thread b frees it only at its
  // exit, by a thread_local made before its first LP, so destroyed after
  // the kept problem's (the problem goes while the environment is there);
  // thread c by one made after its first LP, destroyed first, through
  // free_environment (as the Python module's threads do): either order.
  struct FreeEnvironmentAtExit {
    bool forget_kept;
    ~FreeEnvironmentAtExit() {
      if (forget_kept)
        glpk::free_environment();
      else
        glp_free_env();
    }
  };
  const auto run = [&](int how, std::vector<ClosureVerdict>& out) {
    if (how == 1) thread_local const FreeEnvironmentAtExit at_exit{false};
    for (const auto& [model, box] : cases) {
      out.push_back(certify_box(model, box));
      if (how == 0) glpk::free_environment();
      if (how == 2) thread_local const FreeEnvironmentAtExit at_exit{true};
    }
  };
  std::vector<ClosureVerdict> freeing, at_exit_after, at_exit_before;
  for (auto [how, out] : {std::pair{0, &freeing}, std::pair{1, &at_exit_after}, std::pair{2, &at_exit_before}}) {
    std::thread t(run, how, std::ref(*out));
    t.join();
  }
  for (std::size_t k = 0; k < cases.size(); ++k) {
    INFO("case " << k);
    for (const std::vector<ClosureVerdict>* other : {&freeing, &at_exit_after, &at_exit_before}) {
      REQUIRE(other->size() == cases.size());
      CHECK((*other)[k].closure == here[k].closure);
      CHECK((*other)[k].solver_failed == here[k].solver_failed);
      if (here[k].margin && (*other)[k].margin) CHECK(*(*other)[k].margin == *here[k].margin);
    }
  }
}
