// The LP certificate started from the sets that decided the corners
// (closure/deciding_sets.hpp) against its usual start from the rows' basis:
// the same verdict and, up to the simplex's tolerance, the same margin on
// random boxes straddling the boundary of the FC-space (the sets from the
// scan of every set, and from the hull's surface where that decides); the
// started runs end without a pivot (the basis is the optimum's), where the
// usual start pivots and the corners' sets swapped (each LP started from
// the other corner's set) would too; a start that is not optimal (the set
// of the *smallest* T at the corner) still ends at the same verdict. Each
// LP from the deciding sets is solved on that set's rows first (a
// relaxation, rows below its optimum added), and almost always decided
// there without the full LP.

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include "base/tolerance.hpp"
#include "closure/closure_model.hpp"
#include "closure/deciding_sets.hpp"
#include "model/dependent_sets.hpp"
#include "fcregions/solve.hpp"
#include "support/random_problems.hpp"
#include "support/run_cli.hpp"
#include "support/transforms.hpp"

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
  int boxes = 0, fc = 0, not_fc = 0, envelope = 0;
  int started = 0, started_without_pivots = 0;  // LPs started from a triple
  int usual_pivots = 0, swapped_pivots = 0;     // of the usual start's LPs and of swapped starts
  int lps = 0, on_set_rows = 0;                 // LPs from the deciding sets, decided without every row
  std::size_t set_rows = 0;                     // the rows those had in all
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
    CertificateRuns runs, usual_runs, swapped_runs;
    same_verdict(usual, certify_box(model, box, deciding, &runs), L);
    certify_box(model, box, DecidingSets{}, &usual_runs);
    const DecidingSets swapped{deciding.cw, deciding.ccw};
    same_verdict(usual, certify_box(model, box, swapped, &swapped_runs), L);
    for (int k = 0; k < 2; ++k) {
      CHECK(!usual_runs.lp[k].started);
      CHECK(usual_runs.lp[k].rows == model.primitives.size());
      if (model.primitives.size() >= kSetRowsFrom) ++seen.lps;
      if (runs.lp[k].rows < model.primitives.size()) {
        ++seen.on_set_rows;
        seen.set_rows += runs.lp[k].rows;
      }
      if (!runs.lp[k].started) continue;
      ++seen.started;
      seen.started_without_pivots += runs.lp[k].pivots == 0;
      seen.usual_pivots += usual_runs.lp[k].pivots;
      seen.swapped_pivots += swapped_runs.lp[k].pivots;
    }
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
  // Each also listed clockwise: the corners and every t's starting bound swap.
  for (int k = 0; k < problems; ++k) {
    const Problem p = sweep_problem(rng, k);
    check_starts(rng, p, seen);
    check_starts(rng, reversed(p), seen);
  }
  for (int k = 0; k < sample_cases(40); ++k) check_starts(rng, near_regular_problem(rng, 8, 0.3, 0.01), seen);
  INFO("boxes " << seen.boxes << ", fc " << seen.fc << ", not fc " << seen.not_fc << ", from the surface "
                << seen.envelope << "; LPs started from a triple " << seen.started << ", of which without a pivot "
                << seen.started_without_pivots << "; their pivots from the usual start " << seen.usual_pivots
                << ", from the swapped sets " << seen.swapped_pivots << "; LPs from the deciding sets " << seen.lps
                << ", decided on the set's rows " << seen.on_set_rows << " (" << seen.set_rows << " rows)");
  CHECK(seen.boxes >= problems * 4);
  CHECK(seen.fc >= seen.boxes / 10);
  CHECK(seen.not_fc >= seen.boxes / 10);
  CHECK(seen.envelope >= seen.boxes / 2);
  // The corners' triples make the optimum's basis: no pivot (where rounding
  // made another set the optimum, a few), against two or more an LP from
  // the usual start or from the other corner's set.
  CHECK(seen.started >= seen.boxes);
  CHECK(seen.started_without_pivots >= seen.started * 99 / 100);
  CHECK(seen.usual_pivots >= 2 * seen.started);
  CHECK(seen.swapped_pivots >= seen.started);
  // The deciding set's rows, and a few more for a pair's, give the full
  // LP's optimum: the full LP is solved only where they do not.
  CHECK(seen.on_set_rows >= seen.lps * 9 / 10);
  CHECK(seen.set_rows <= 5 * static_cast<std::size_t>(seen.on_set_rows));
}

TEST_CASE("the LP certificate of global's regions on the bench instances is decided on the corners' sets' rows",
          "[certificate]") {
  namespace fs = std::filesystem;
  int instances = 0, pairs = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(source_dir()) / "problems" / "bench")) {
    if (entry.path().extension() != ".json" || entry.path().filename().string().rfind("object-", 0) == 0) continue;
    INFO(entry.path().filename().string());
    const Problem p = load_problem(entry.path().string());
    const Result r = solve(p, Method::global);
    REQUIRE(r.status == Status::found);
    std::vector<Interval> box;
    for (const Region& g : r.regions) box.push_back(g.s);
    const GraspModel model = build_grasp_model(p);
    const ClosureModel closure(model);
    DecidingSets deciding;
    closure.certify(box, &deciding);
    CertificateRuns runs;
    const ClosureVerdict usual = certify_box(model, box);
    same_verdict(usual, certify_box(model, box, deciding, &runs), model.length_scale);
    CHECK(usual.closure != Closure::not_fc);
    for (int k = 0; k < 2; ++k)
      CHECK((runs.lp[k].rows < model.primitives.size()) == (model.primitives.size() >= kSetRowsFrom));
    pairs += (deciding.ccw.count == 2) + (deciding.cw.count == 2);
    ++instances;
  }
  CHECK(instances >= 20);
  CHECK(pairs >= 10);  // antiparallel pairs decide many of these corners
}

// A reviewer's case: a friction-one square turned by 0.387 rad, started
// from rows that decide nothing ({0, 8} and {0, 9, 10}). From that nearly
// singular basis GLPK's point on the rows {0, 9, 10} fell short of its own
// objective, and the LP on the set's rows called the critical box FC with
// a margin of 0.086. GLPK's optimum and m at its point must agree
// (kStartSlack), else the full LP decides from the usual start.
TEST_CASE("the LP on a start's rows is not taken where GLPK's point is not its optimum", "[certificate]") {
  const double c = 0.9260972821783515, s = 0.37728480481179044;
  std::vector<Finger> fingers;
  for (std::size_t e : {0, 2, 0, 0, 1, 1}) fingers.push_back(Finger{e, {}, {}, {}, {}});
  const Problem p{"turned-square", Polygon({{c, s}, {-s, c}, {-c, -s}, {s, -c}}),
                  Vec2(-1.1102230246251565e-16, -5.551115123125783e-17), 0.9999999999999999, fingers,
                  0.12422393591618201, std::nullopt};
  const GraspModel model = build_grasp_model(p);
  const std::vector<Interval> box = {{1.4140420078610041, 1.4142135623730949}, {1.413367875655122, 1.4142135623730949},
                                     {1.4141219599574788, 1.4142135623730949}, {1.3748292934071646, 1.4142135623730949},
                                     {0.50892743969350607, 0.50946814280519781},
                                     {0.32183454359154501, 0.32267860646406066}};
  DecidingSets rows;
  rows.ccw.index = {0, 8, 0};
  rows.ccw.count = 2;
  rows.cw.index = {0, 9, 10};
  rows.cw.count = 3;
  const ClosureVerdict usual = certify_box(model, box);
  REQUIRE(usual.closure == Closure::critical);
  same_verdict(usual, certify_box(model, box, rows), model.length_scale);
}
