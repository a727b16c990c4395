// The global method (global.hpp) and its pair LP (pair_lp.hpp): closed
// forms; never below the best single subspace (the `lp` method, GLPK);
// optimality shown by counter-examples to every longer box; the pair LP
// three ways (the closed form and its box called directly, the simplex,
// GLPK's box LP), on random pairs and on near-degenerate triples; pruning
// that loses nothing; regions grown until no end can move. Against an
// independent certified search: test_global_search.cpp.

#include <catch2/catch.hpp>
#include <cmath>

#include "io/method_details_json.hpp"
#include "subspaces/box_lp.hpp"
#include "fcregions/closure.hpp"
#include "model/dependent_sets.hpp"
#include "global/global.hpp"
#include "subspaces/grow.hpp"
#include "base/large_array.hpp"
#include "pipeline/hand_limits.hpp"
#include "pipeline/size_limits.hpp"
#include "model/problem_json.hpp"
#include "base/tolerance.hpp"
#include "support/closed_forms.hpp"
#include "support/random_problems.hpp"
#include "support/refuted_box.hpp"
#include "support/shipped_problems.hpp"
#include "support/transforms.hpp"
#include "support/run_cli.hpp"
#include "constraints/constraints.hpp"

using namespace fcregions;
using namespace fcregions::test;
using Catch::Matchers::WithinAbs;

namespace {

// Two computations of one optimum length (closed forms, the dense simplex,
// GLPK with tolerances of 1e-11 on data scaled by L) agree within
// kConstraint * L / cos(phi_max): each is exact in torque up to rounding or
// solver tolerance far below kConstraint * L, and torques move with arc
// length at the rate cos(phi) (docs/theory.md section 3), so with huge friction a
// torque tolerance buys 1 / cos(phi) times more length.
double length_for_torque(const Problem& p, double torque) {
  double mu = 0;
  for (std::size_t i = 0; i < p.fingers.size(); ++i) mu = std::max(mu, p.friction_of(i));
  return torque * p.length_scale() / std::cos(std::atan(mu));
}
double same_length(const Problem& p) { return length_for_torque(p, tol::kConstraint); }

// The closed form and the simplex, both exact up to rounding, on one pair
// without order constraints: the simplex may step past a constraint by its
// pivot tolerance, 1e-12 of scaled torque (simplex.hpp), so they agree
// within a few times that (7.7e-13 * L measured on the sweeps below).
constexpr double kSimplexAgree = 1e-11;

// A closed-form optimum and the method's, relative: a handful of roundings
// of data of order one.
constexpr double kClosedForm = 1e-12;

// Two simplex solves of one LP whose rows come in another order, relative to
// L: a few dozen pivots on data of order one round by about 1e-15.
constexpr double kSimplexRounding = 1e-14;

std::optional<std::vector<Interval>> allowed_intervals(const Problem& p) {
  std::vector<Interval> allowed;
  for (std::size_t i = 0; i < p.fingers.size(); ++i) {
    const std::optional<Interval> a = p.allowed(i);
    if (!a) return std::nullopt;
    allowed.push_back(*a);
  }
  return allowed;
}

// The k-th random problem of the method sweeps: the general sweep, every
// fifth one degenerate (parallel edges, shared edges, mu = tan(pi/n)), and
// every third fingers on distinct edges of a near-regular polygon; redrawn
// until every method accepts it (pipeline/size_limits.hpp: not too many orders of the
// fingers sharing an edge).
Problem method_sweep_problem(Rng& rng, int k) {
  for (;;) {
    Problem p = [&] {
      if (k % 5 == 4) return degenerate_problem(rng, 2 + k % 5, k % 2 == 1);
      if (k % 3 != 2) return sweep_problem(rng, k);
      const double mu = k % 4 == 1 ? 0.0 : std::uniform_real_distribution<double>(0.1, 1.0)(rng);
      return near_regular_problem(rng, mu == 0 ? 4 + k % 4 : 2 + k % 4, mu, k % 8 == 1 ? 0.0 : 0.03);
    }();
    bool accepted = true;
    for (Method m : kAllMethods) accepted = accepted && !size_limits::refusal(p, m);
    if (accepted) return p;
  }
}

// The single-subspace optimum reported by the lp method, before growing.
double lp_subspace_optimum(const Result& lp) { return details_json(lp.details).value("subspace_min_length", 0.0); }

// Solves `p` with global and lp and checks every claim that relates them.
struct Compared {
  int found = 0, beats_lp = 0;
};
void check_global_against_lp(const Problem& p, Compared& c) {
  INFO(describe(p, {}));
  const Result global = solve(p, Method::global), lp = solve(p, Method::lp);
  INFO("global: " << global.reason << "  lp: " << lp.reason);
  if (lp.status == Status::found) REQUIRE(global.status == Status::found);
  if (global.status == Status::none) return;
  ++c.found;
  CHECK(global.certified);
  // Both certificates, independently of solve()'s own check.
  const GraspModel model = build_grasp_model(p);
  const std::vector<Interval> box = box_of(global.regions);
  CHECK(certify_box(model, box).closure != Closure::not_fc);
  CHECK(ClosureModel(model).certify(box).closure != Closure::not_fc);
  CHECK_FALSE(constraint_violation(p, box));
  // Growing never lengthens the shortest region beyond the optimum.
  const std::vector<Interval> allowed = *allowed_intervals(p);
  const ClosureModel closure(model);
  const std::optional<GlobalOptimum> optimum = global_optimum(p, closure, allowed);
  REQUIRE(optimum);
  CHECK_THAT(global.min_length(), WithinAbs(optimum->best.length, same_length(p)));
  // The single-subspace scope is the best box of one paper subspace, which
  // the lp method finds by GLPK: two computations of one number.
  const std::optional<GlobalOptimum> one = global_optimum(p, closure, allowed, GlobalScope::single_subspace);
  CHECK_THAT(one ? one->best.length : 0.0, WithinAbs(lp_subspace_optimum(lp), same_length(p)));
  if (lp.status == Status::none) return;
  CHECK(global.min_length() >= lp.min_length() - same_length(p));
  CHECK(global.min_length() >= lp_subspace_optimum(lp) - same_length(p));
  c.beats_lp += global.min_length() > 1.01 * lp.min_length();
}

// Several fingers on the edges of a centrally symmetric polygon (opposite
// edges parallel, so opposite fingers have antiparallel forces) with one
// vertex moved by delta * L, delta log-uniform in [1e-12, 1e-7]: the two
// edges at that vertex turn by about delta rad from their opposite ones, and
// the triples they make have one weight of about delta. Frictionless in
// half of the cases.
Problem near_degenerate_problem(Rng& rng, int k) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const std::size_t half = 2 + k % 3, n = 2 * half;
  std::vector<double> angles;
  for (std::size_t i = 0; i < half; ++i) angles.push_back(3.14159 * (i + 0.2 + 0.6 * unit(rng)) / half);
  std::vector<Vec2> v(n);
  for (std::size_t i = 0; i < half; ++i) {
    const double r = 0.5 + unit(rng);
    v[i] = r * Vec2(std::cos(angles[i]), std::sin(angles[i]));
    v[i + half] = -v[i];
  }
  const std::size_t moved = k % n;
  const double delta = std::pow(10.0, -12 + 5 * unit(rng)), turn = 6.28318 * unit(rng);
  v[moved] += delta * 1.5 * Vec2(std::cos(turn), std::sin(turn));
  // Fingers on the two edges at the moved vertex and on their opposites.
  std::vector<Finger> fingers;
  for (std::size_t e : {moved + n - 1, moved, moved + half - 1, moved + half}) fingers.push_back(Finger{e % n, {}, {}, {}, {}});
  const double mu = k % 2 == 0 ? 0.0 : 0.1 + unit(rng);
  Polygon poly(v);
  const Vec2 com = poly.centroid() + 0.05 * Vec2(unit(rng) - 0.5, unit(rng) - 0.5);
  return Problem{"near-degenerate", std::move(poly), com, mu, std::move(fingers), 0.0, std::nullopt};
}

// What check_pair saw.
struct PairCounts {
  int compared = 0, feasible = 0, ordered = 0;
  int glpk_missed = 0;  // feasible pairs whose box is below GLPK's resolution, which GLPK called infeasible
  int amplified = 0;  // feasible pairs with a shared finger where c_i / d_i or d_i / c_i > 1e6
};

// How far a pair's box may miss a coupling constraint, relative to L: the
// closed form and the simplex build it exactly up to the rounding of a few
// dozen operations on data of size L (about 1e-15 * L; the sweeps below
// measure at most 1e-15 * L), three orders below the certificate's band
// tol::kMargin * L. A construction that amplifies rounding, as placing a
// finger with d_i << c_i by T_w did, misses by far more.
constexpr double kCoupling = 1e-12;

// A box of a pair: within the constraints, every region of its length, and
// both coupling constraints met: T_v >= 0 at the low corner, T_w <= 0 at the
// high corner.
void check_pair_box(const Problem& p, const ClosureModel& closure, std::size_t v, std::size_t w, const PairBox& box) {
  const double L = p.length_scale();
  CHECK_FALSE(constraint_violation(p, box.box));
  for (const Interval& iv : box.box) CHECK_THAT(iv.length(), WithinAbs(box.length, 1e-12 * L));
  CHECK(closure.torques()[v].at(closure.low_corner(box.box)) >= -kCoupling * L);
  CHECK(closure.torques()[w].at(closure.high_corner(box.box)) <= kCoupling * L);
}

// The pair (v, w) under `order` three ways: the closed form (its value and
// the box it builds, called directly, never through the simplex fallback of
// PairLp::solve), the dense simplex, and GLPK's box LP (box_lp.hpp, written
// for the lp method).
void check_pair(const Problem& p, const ClosureModel& closure, const std::vector<Interval>& allowed,
                const EdgeOrder& order, const PairLp& lp, std::size_t v, std::size_t w, PairCounts& n) {
  INFO(describe(p, {}) << "  v " << v << "  w " << w);
  BoxLp glpk = box_lp_of(p, allowed);
  glpk.nonnegative = closure.sets()[v].torque;
  glpk.nonpositive = closure.sets()[w].torque;
  const BoxLpSolution reference = solve_box_lp(glpk, order);
  const std::optional<PairBox> simplex = lp.solve_by_simplex(v, w);
  const double bound = lp.closed_form(v, w), tolerance = same_length(p);
  ++n.compared;
  n.ordered += lp.has_order_constraints();
  REQUIRE(reference.status != LpStatus::failed);
  if (!lp.has_order_constraints() && std::abs(bound) > tolerance) {
    CHECK((bound > 0) == simplex.has_value());
    if ((bound > 0) != (reference.status == LpStatus::optimal)) {
      // GLPK proves infeasibility to its primal tolerance, tol::kSolver on
      // rows of order one. On a near-degenerate pair (a finger both sets
      // use, with c_i / d_i beyond 1e6) a box a few times `tolerance` long
      // moves a row by less than that, and GLPK may call it infeasible
      // (seen with clang: a box of 1.3e-9 * L, its rows met to 1e-16,
      // GLP_NOFEAS). Then the closed form's box is the witness, checked
      // directly against both coupling constraints and the constraints,
      // and such misses must stay rare.
      ++n.glpk_missed;
      CHECK(bound > 0);
      const std::optional<PairBox> box = lp.solve_by_closed_form(v, w);
      REQUIRE(box);
      check_pair_box(p, closure, v, w, *box);
    }
  }
  if (reference.status != LpStatus::optimal || !simplex || simplex->length <= tolerance) return;
  ++n.feasible;
  CHECK_THAT(simplex->length, WithinAbs(reference.min_length, tolerance));
  check_pair_box(p, closure, v, w, *simplex);
  if (lp.has_order_constraints()) {
    CHECK(bound >= simplex->length - tolerance);  // the closed form bounds it
    return;
  }
  CHECK_THAT(bound, WithinAbs(simplex->length, length_for_torque(p, kSimplexAgree)));
  CHECK_THAT(bound, WithinAbs(reference.min_length, tolerance));
  const std::optional<PairBox> box = lp.solve_by_closed_form(v, w);
  REQUIRE(box);
  CHECK(box->length == bound);
  check_pair_box(p, closure, v, w, *box);
  const TorqueRow &V = closure.torques()[v], &W = closure.torques()[w];
  for (std::size_t i = 0; i < p.fingers.size(); ++i) {
    const double c = std::abs(V.coefficient(i)), d = std::abs(W.coefficient(i));
    if (c > 0 && d > 0 && std::max(c / d, d / c) > 1e6) {
      ++n.amplified;
      break;
    }
  }
}

}  // namespace

TEST_CASE("two friction fingers on opposite edges of a square get min(mu, 1) * w, as lp does") {
  for (double w : {0.01, 1.0, 30.0})
    for (double mu : {0.2, 0.5, 1.0, 2.0}) {
      CAPTURE(w, mu);
      const Problem p = square_opposite_fingers(w, mu);
      for (Method m : {Method::global, Method::lp}) {
        const Result r = solve(p, m);
        REQUIRE(r.status == Status::found);
        CHECK(r.certified);
        CHECK_THAT(r.min_length(), WithinAbs(std::min(mu, 1.0) * w, kClosedForm * w));
      }
    }
}

TEST_CASE("on a square with dyadic side and friction, global's min(mu, 1) * w is exact to the last bit") {
  // Axis-parallel edges and dyadic data make the cone rows exact
  // (problem.hpp), so the closed form divides exact numbers: the optimum,
  // a dyadic number, comes out exactly (it was an ulp short from rows
  // built with cos(atan(mu)), e.g. 1.4999999999999998 for w = 3, mu = 0.5).
  for (double w : {1.0, 3.0, 6.0, 0.375})
    for (double mu : {0.25, 0.5, 0.75, 1.0, 1.5}) {
      CAPTURE(w, mu);
      const Result r = solve(square_opposite_fingers(w, mu), Method::global);
      REQUIRE(r.status == Status::found);
      CHECK(r.certified);
      CHECK(r.min_length() == std::min(mu, 1.0) * w);
    }
}

TEST_CASE("the frictionless pinwheel on [-1, 1]^2 gets regions of length 1, as lp does") {
  for (Method m : {Method::global, Method::lp}) {
    const Result r = solve(square_pinwheel(), m);
    REQUIRE(r.status == Status::found);
    CHECK(r.certified);
    CHECK_THAT(r.min_length(), WithinAbs(1.0, kClosedForm));
  }
}

TEST_CASE("global never falls below lp on shipped and random problems, and both certificates accept it") {
  Compared shipped, random;
  for (const std::string& file : shipped_problem_files()) {
    INFO(file);
    const Problem p = load_problem(file);
    // Under a hand's kinematic limits phase 1 is sound, not optimal
    // (docs/kinematics.md section 7; tests/test_kinematic_limits.cpp).
    if (!hand_limits::active(p)) check_global_against_lp(p, shipped);
  }
  Rng rng(31337);
  for (int k = 0; k < sample_cases(700); ++k) check_global_against_lp(method_sweep_problem(rng, k), random);
  CHECK(random.found >= sample_cases(500));
  // The whole FC-space pays: a good share of the random problems gain > 1 %.
  CHECK(random.beats_lp > random.found / 20);
}

TEST_CASE("at least three shipped problems beat lp by more than 5 % and carry both values") {
  int count = 0;
  for (const std::string& file : shipped_problem_files()) {
    const nlohmann::json j = read_json_file(file);
    if (!j.contains("expected") || !j["expected"].contains("global") || !j["expected"].contains("lp")) continue;
    const double global = j["expected"]["global"]["min_length"], lp = j["expected"]["lp"]["min_length"];
    INFO(file << "  global " << global << "  lp " << lp);
    if (global <= 1.05 * lp) continue;
    const Problem p = parse_problem(j, "");
    CHECK_THAT(solve(p, Method::global).min_length(), WithinAbs(global, 1e-9 * global));
    CHECK_THAT(solve(p, Method::lp).min_length(), WithinAbs(lp, 1e-9 * lp));
    ++count;
  }
  CHECK(count >= 3);
}

TEST_CASE("every box 0.1 % longer than the optimum near it fails both certificates with a counter-example") {
  std::vector<Problem> problems;
  for (const std::string& file : shipped_problem_files())
    if (Problem p = load_problem(file); !hand_limits::active(p)) problems.push_back(std::move(p));  // as above
  Rng rng(2718);
  for (int k = 0; problems.size() < shipped_problem_files().size() + cases(300); ++k) {
    Problem p = method_sweep_problem(rng, k);
    if (solve(p, Method::global).status == Status::found) problems.push_back(std::move(p));
  }
  int tested = 0;
  for (const Problem& p : problems) {
    INFO(describe(p, {}));
    const Result r = solve(p, Method::global);
    if (r.status == Status::none) continue;
    const double z = r.min_length();
    // The constraints alone (GLPK's box LP without forms) may leave no room;
    // when they do, it may be in another order of the fingers sharing an
    // edge, so boxes are drawn near the optimum and near that box in turn.
    const BoxLpSolution roomiest = solve_box_lp(box_lp_of(p, *allowed_intervals(p)));
    CAPTURE(z, roomiest.min_length);
    CHECK(z <= roomiest.min_length + same_length(p));
    if (1.001 * z > roomiest.min_length) {
      CHECK(z >= 0.999 * roomiest.min_length);
      continue;
    }
    const GraspModel model = build_grasp_model(p);
    const ClosureModel fast(model);
    int boxes = 0;
    for (int attempt = 0; attempt < 50000 && boxes < 1000; ++attempt) {
      const std::vector<Interval>& near = attempt % 2 == 0 ? box_of(r.regions) : roomiest.box;
      const std::optional<std::vector<Interval>> box = longer_box_near(rng, p, near, 1.001 * z);
      if (!box) continue;
      ++boxes;
      check_refuted(fast, *box, "a box 0.1 % longer than the optimum");
    }
    CHECK(boxes >= 1000);
    ++tested;
  }
  CHECK(tested >= cases(300) / 3);
}

TEST_CASE("the pair LP's closed form, its simplex and GLPK's box LP agree on random pairs") {
  Rng rng(161803);
  PairCounts n;
  for (int k = 0; k < cases(300); ++k) {
    const Problem p = method_sweep_problem(rng, k);
    const std::optional<std::vector<Interval>> allowed = allowed_intervals(p);
    if (!allowed) continue;
    const ClosureModel closure(build_grasp_model(p));
    if (closure.sets().size() < 2 || closure.forces_span() != Closure::fc) continue;
    std::vector<std::size_t> edges;
    for (const Finger& f : p.fingers) edges.push_back(f.edge);
    std::uniform_int_distribution<std::size_t> pick(0, closure.sets().size() - 1);
    const std::vector<EdgeOrder> orders = same_edge_orders(edges);
    for (const EdgeOrder& order : orders) {
      const PairLp lp(closure, *allowed, order, p.min_gap);
      for (std::size_t pair = 0; pair < std::max<std::size_t>(4, 40 / orders.size()); ++pair)
        check_pair(p, closure, *allowed, order, lp, pick(rng), pick(rng), n);
    }
  }
  CHECK(n.feasible > n.compared / 10);
  CHECK(n.ordered > n.compared / 20);
  CHECK(n.glpk_missed <= n.compared / 1000);
}

TEST_CASE("the closed-form box meets both coupling constraints on near-degenerate triples, without the simplex") {
  // The quadrilateral's edges 1 and 3 (and 0 and 2) are 2.5e-11 rad from
  // antiparallel: each triple has one weight of about 1e-11, so a finger
  // both sets use has d_i / c_i around 1e-11 (or c_i / d_i). The first is
  // the smallest input of the issue, the second one where the closed-form
  // box placed by T_w alone missed T_v >= 0 by 2.8e-7 (tolerance 1e-9 * L),
  // the third the fuzzer's 12-gon, where it missed by 4.1e-7.
  const std::vector<std::string> inputs = {
      R"({"polygon": [[1,0],[0,1],[-0.99999999995,0],[0,-1]], "fingers": [{"edge":0},{"edge":1},{"edge":2},{"edge":3}]})",
      R"({"polygon": [[1,0],[0,1],[-0.9999999999,0],[0,-1]], "fingers": [{"edge":0},{"edge":1},{"edge":2},{"edge":3}]})",
      read_json_file(test::source_dir() + "/tests/fuzz/regressions/global-closed-form-uncertified.json")
          .dump()};
  for (const std::string& text : inputs) {
    const Problem p = parse_problem(nlohmann::json::parse(text), "near-degenerate");
    const std::vector<Interval> allowed = *allowed_intervals(p);
    const ClosureModel closure(build_grasp_model(p));
    const PairLp lp(closure, allowed, {}, p.min_gap);
    PairCounts n;
    for (std::size_t v = 0; v < closure.sets().size(); ++v)
      for (std::size_t w = 0; w < closure.sets().size(); ++w)
        if (v != w) check_pair(p, closure, allowed, {}, lp, v, w, n);
    CHECK(n.feasible >= 2);
    CHECK(n.amplified >= 2);
  }
}

TEST_CASE("the closed form agrees with the simplex and GLPK on random near-degenerate triples") {
  Rng rng(141421);
  PairCounts n;
  for (int k = 0; k < cases(200); ++k) {
    const Problem p = near_degenerate_problem(rng, k);
    const std::vector<Interval> allowed = *allowed_intervals(p);
    const ClosureModel closure(build_grasp_model(p));
    if (closure.sets().size() < 2 || closure.forces_span() != Closure::fc) continue;
    const PairLp lp(closure, allowed, {}, p.min_gap);
    std::uniform_int_distribution<std::size_t> pick(0, closure.sets().size() - 1);
    for (int pair = 0; pair < 30; ++pair) check_pair(p, closure, allowed, {}, lp, pick(rng), pick(rng), n);
  }
  CAPTURE(n.compared, n.feasible, n.amplified, n.glpk_missed);
  CHECK(n.feasible > n.compared / 10);
  CHECK(n.glpk_missed <= n.compared / 1000);
  // A good share of the pairs has a shared finger with c_i / d_i or d_i / c_i
  // beyond 1e6: the amplification the closed-form box must avoid.
  CHECK(n.amplified > n.feasible / 10);
}

TEST_CASE("pruning loses nothing: the optimum equals the best of every pair under every order") {
  Rng rng(4669);
  int compared = 0;
  for (int k = 0; k < cases(250); ++k) {
    const Problem p = method_sweep_problem(rng, k);
    const std::optional<std::vector<Interval>> allowed = allowed_intervals(p);
    if (!allowed) continue;
    const ClosureModel closure(build_grasp_model(p));
    if (closure.forces_span() != Closure::fc) continue;
    INFO(describe(p, {}));
    std::vector<std::size_t> edges;
    for (const Finger& f : p.fingers) edges.push_back(f.edge);
    for (GlobalScope scope : {GlobalScope::whole_fc_space, GlobalScope::single_subspace}) {
      double best = tol::kRegion * p.length_scale();
      for (const EdgeOrder& order : same_edge_orders(edges)) {
        const PairLp lp(closure, *allowed, order, p.min_gap);
        for (std::size_t v = 0; v < closure.sets().size(); ++v)
          for (std::size_t w = 0; w < closure.sets().size(); ++w) {
            if (v == w) continue;
            if (scope == GlobalScope::single_subspace &&
                !within_one_subspace(closure.model(), closure.sets()[v], closure.sets()[w]))
              continue;
            if (const std::optional<PairBox> box = lp.solve(v, w)) best = std::max(best, box->length);
          }
      }
      const std::optional<GlobalOptimum> pruned = global_optimum(p, closure, *allowed, scope);
      const double found = pruned ? pruned->best.length : tol::kRegion * p.length_scale();
      // The same pair solved by the same code: equal. With fingers sharing an
      // edge the brute force also solves the orders that only swap
      // interchangeable fingers, which global skips; the simplex rounds those
      // differently, by up to 3.6e-16 * L in this sweep.
      if (same_edge_orders(edges).front().empty())
        CHECK(found == best);
      else
        CHECK_THAT(found, WithinAbs(best, kSimplexRounding * p.length_scale()));
      ++compared;
    }
  }
  CHECK(compared > cases(250));
}

TEST_CASE("pruning solves a small share of the pairs on regular polygons with friction") {
  for (std::size_t n : {5, 8, 12}) {
    std::vector<Finger> fingers(n);
    for (std::size_t i = 0; i < n; ++i) fingers[i].edge = i;
    const Problem p{"regular", Polygon(regular_polygon(n, 0.1)), Vec2(0.01, 0.02), 0.4, fingers, 0.0, std::nullopt};
    const Result r = solve(p, Method::global);
    CAPTURE(n, details_json(r.details).dump());
    REQUIRE(r.status == Status::found);
    const nlohmann::json search = details_json(r.details).at("search");
    const double pairs = search.at("pairs"), solved = search.at("pairs_solved");
    CHECK(solved < pairs / 20);
  }
}

TEST_CASE("the bounding sets are certificates and their lines of action meet where reported") {
  Rng rng(5772);
  int concurrent = 0;
  for (int k = 0; k < cases(200); ++k) {
    const Problem p = method_sweep_problem(rng, k);
    const Result r = solve(p, Method::global);
    if (r.status == Status::none) continue;
    INFO(describe(p, {}) << "  " << details_json(r.details).dump());
    const GraspModel model = build_grasp_model(p);
    const double tolerance = tol::kMargin * model.length_scale;
    const nlohmann::json sets = details_json(r.details).at("bounding_sets");
    REQUIRE(sets.size() == 2);
    CHECK(sets[0]["torque"].get<double>() >= -tolerance);  // ccw: T_v >= 0 at the low corner
    CHECK(sets[1]["torque"].get<double>() <= tolerance);   // cw: T_w <= 0 at the high corner
    for (const nlohmann::json& set : sets) {
      if (std::abs(set["torque"].get<double>()) > tolerance || !set.contains("point")) continue;
      const Vec2 point(set["point"][0].get<double>(), set["point"][1].get<double>());
      const std::vector<double> grasp = set["grasp"];
      for (const auto& label_json : set["forces"]) {
        const std::string name = label_json;
        for (const Primitive& f : model.primitives) {
          if (label(f) != name) continue;
          const Vec2 contact = p.polygon.edge(p.fingers[f.finger].edge).point_at(grasp[f.finger]);
          CHECK(std::abs(cross(point - contact, f.force)) <= 1e-7 * model.length_scale);
        }
      }
      ++concurrent;
    }
  }
  CHECK(concurrent > cases(200) / 10);
}

TEST_CASE("regions are grown until no end can move out without breaking a constraint or independence") {
  Rng rng(1414);
  int ends = 0;
  for (int k = 0; k < cases(150); ++k) {
    const Problem p = method_sweep_problem(rng, k);
    const Result r = solve(p, Method::global);
    if (r.status == Status::none) continue;
    INFO(describe(p, {}));
    const GraspModel model = build_grasp_model(p);
    const ClosureModel closure(model);
    // Far beyond the critical band for every set whose weight on the finger
    // is not tiny (the band is 1e-9 * L).
    const double step = 1e-4 * model.length_scale;
    for (std::size_t i = 0; i < r.regions.size(); ++i)
      for (int direction : {-1, +1}) {
        std::vector<Interval> box = box_of(r.regions);
        (direction < 0 ? box[i].lo : box[i].hi) += direction * step;
        CAPTURE(i, direction);
        // Each certificate on its own.
        CHECK((constraint_violation(p, box) || certify_box(model, box).closure == Closure::not_fc));
        CHECK((constraint_violation(p, box) || closure.certify(box).closure == Closure::not_fc));
        ++ends;
      }
  }
  CHECK(ends > cases(150));
}

namespace {

// docs/theory.md section 9 read literally, as a reference for grow_regions:
// each end in turn moves out by the least of its constraint room and its
// independence room, both from a fresh pass over every set at the current
// corner (O(N D)); no bookkeeping carried from one end to the next.
std::vector<Interval> grown_by_fresh_passes(const Problem& p, const ClosureModel& closure, std::vector<Interval> box) {
  if (closure.forces_span() != Closure::fc) return box;  // no grasp is FC: nothing to grow
  const int o = closure.model().orientation;
  const LargeArray<TorqueRow>& rows = closure.torques();
  for (std::size_t i = 0; i < box.size(); ++i)
    for (int need : {+1, -1}) {
      const int direction = need * -o;
      const Interval allowed = *p.allowed(i);  // every finger has one (the test case skips the others)
      double limit = direction < 0 ? box[i].lo - allowed.lo : allowed.hi - box[i].hi;
      for (std::size_t j = 0; j < box.size(); ++j) {
        if (j == i || p.fingers[j].edge != p.fingers[i].edge) continue;
        const bool below = box[j].lo + box[j].hi < box[i].lo + box[i].hi;
        if (direction < 0 && below) limit = std::min(limit, box[i].lo - box[j].hi - p.min_gap);
        if (direction > 0 && !below) limit = std::min(limit, box[j].lo - box[i].hi - p.min_gap);
      }
      const std::vector<double> corner = need > 0 ? closure.low_corner(box) : closure.high_corner(box);
      std::size_t alive = 0, alive_using = 0;
      double best = 0;
      for (const TorqueRow& row : rows) {
        const double value = need * row.at(corner);
        if (value < -closure.tolerance()) continue;
        ++alive;
        if (row.coefficient(i) == 0) continue;
        ++alive_using;
        best = std::max(best, std::max(value, 0.0) / std::abs(row.coefficient(i)));
      }
      const double step = std::min(std::max(limit, 0.0), alive > alive_using ? INFINITY : best);
      (direction < 0 ? box[i].lo : box[i].hi) += direction * step;
    }
  return box;
}

}  // namespace

namespace {

// What grows_as_fresh_passes saw: the optimum's box, the regions grown from
// it on the model as the search left it, and how growth read its sets on
// the model whose every row was made first.
struct GrownTwice {
  std::vector<Interval> optimum, grown;
  GrowthReads every_row_made;
};

// grow_regions from global's optimum of p against the reference, to the
// bit: on the model as the search left it, and on one whose every row was
// made first (then a corner's sets come from the surface when it is
// selective, else from the rows, read from the last, and a long read asks
// the surface again). Nothing when global finds nothing.
std::optional<GrownTwice> grows_as_fresh_passes(const Problem& p) {
  std::vector<Interval> allowed;
  for (std::size_t i = 0; i < p.fingers.size() && p.allowed(i); ++i) allowed.push_back(*p.allowed(i));
  if (allowed.size() < p.fingers.size()) return std::nullopt;  // a finger with nowhere to go: solve() answers none
  const GraspModel model = build_grasp_model(p);
  const ClosureModel searched(model), every(model);
  const std::optional<GlobalOptimum> optimum = global_optimum(p, searched, allowed);
  if (!optimum) return std::nullopt;
  every.rows();
  GrownTwice out{optimum->best.box, {}, {}};
  const std::vector<Interval> reference = grown_by_fresh_passes(p, every, optimum->best.box);
  for (const ClosureModel* closure : {&searched, &every}) {
    const bool made = closure == &every;
    std::vector<Interval> fast = grow_regions(p, *closure, optimum->best.box, made ? &out.every_row_made : nullptr);
    INFO((made ? "every row made first" : "the model as the search left it"));
    REQUIRE(fast.size() == reference.size());
    for (std::size_t i = 0; i < fast.size(); ++i) {
      CAPTURE(i);
      CHECK(fast[i].lo == reference[i].lo);
      CHECK(fast[i].hi == reference[i].hi);
    }
    if (!made) out.grown = std::move(fast);
  }
  return out;
}

}  // namespace

TEST_CASE("growing the regions gives what fresh passes over every set give, to the last bit") {
  // grow_regions reads, per end, only the sets that counted when last read,
  // until one that does not use the finger; the reference reads every set
  // again for every end. The bench instances: on the star family's high
  // corner most sets count, on nearregular's a dozen; where the search made
  // no rows (sets on demand, from 24 primitives: star at N = 16 to 64, the
  // easy instance) grow_regions reads a corner where most sets count from
  // the cursor, starting with the surface's set there; alternate-mu0 at
  // N = 32 and 64 (every row made by the search) has one set counting at
  // its low corner, which the surface finds, and most at its high one,
  // read from the last rows until a long read asks the surface again.
  for (const char* name : {"star-mu0.02-N16", "star-mu0.02-N32", "nearregular-mu0.01-N32", "alternate-mu0-N16",
                           "alternate-mu0-N32", "alternate-mu0-N64", "star-mu0.02-N64", "easy-alternate-mu0.1-N64",
                           "nearregular-mu0.01-N64"}) {
    INFO(name);
    const std::optional<GrownTwice> g =
        grows_as_fresh_passes(load_problem(test::source_dir() + "/problems/bench/" + name + ".json"));
    REQUIRE(g);
    if (std::string(name).rfind("alternate-mu0-N", 0) == 0 && std::string(name) != "alternate-mu0-N16") {
      const GrowthReads& r = g->every_row_made;
      CHECK(r.surface_found[0] == 1);       // the low corner's one set
      CHECK(r.surface_declined[1] == 1);    // most count at the high corner
      CHECK(r.long_reads_found[1] == 1);    // until the ends have moved
      CHECK(r.rows_read[1] < 1024);         // of 1 136 and 9 952 sets
      CHECK(r.cursor_read[0] + r.cursor_read[1] == 0);
    }
  }
  Rng rng(1415);
  int grown = 0;
  for (int k = 0; k < sample_cases(150); ++k) {
    const Problem p = method_sweep_problem(rng, k);
    INFO(describe(p, {}));
    const std::optional<GrownTwice> g = grows_as_fresh_passes(p);
    if (!g) continue;
    for (std::size_t i = 0; i < g->grown.size(); ++i)
      grown += g->grown[i].lo != g->optimum[i].lo || g->grown[i].hi != g->optimum[i].hi;
  }
  WARN(grown << " regions grown");
  CHECK(grown > sample_cases(150));  // about two regions grown a problem
}

TEST_CASE("growing the regions from hundreds of sets gives what fresh passes give, to the last bit") {
  // From 512 sets a corner asks the surface even where every row is made:
  // random problems of 24, 34 and 44 fingers without friction and 12, 16
  // and 20 with (shared edges, min_gap and kinematic limits among them),
  // and regular polygons with a finger on every other edge (every bound
  // tied in exact arithmetic) and on every edge.
  Rng rng(3131);
  int found = 0, asked = 0, surface = 0, long_reads = 0;
  const auto tally = [&](const std::optional<GrownTwice>& g) {
    ++asked;
    if (!g) return;
    ++found;
    for (int c : {0, 1}) {
      surface += g->every_row_made.surface_found[c];
      long_reads += g->every_row_made.long_reads_found[c] + g->every_row_made.long_reads_declined[c];
    }
  };
  for (int k = 0; k < sample_cases(24); ++k) {
    RandomProblemOptions o;
    const bool friction = k % 3 == 2;
    const std::size_t size = static_cast<std::size_t>(k / 3 % 3);
    o.fingers = friction ? 12 + 4 * size : 24 + 10 * size;
    o.friction = friction ? 0.02 : 0.0;
    o.convex = k % 2 == 0;
    o.min_vertices = o.fingers;
    o.max_vertices = o.fingers + 8;
    o.kinematic_limits = k % 4 == 1;
    o.shared_edges = k % 6 == 3;
    const Problem p = random_problem(rng, o);
    INFO(describe(p, {}));
    tally(grows_as_fresh_passes(p));
  }
  for (std::size_t n : {48, 64, 80}) {
    for (std::size_t step : {1, 2}) {
      std::vector<Finger> f;
      for (std::size_t e = 0; e < n; e += step) f.push_back(Finger{e, {}, {}, {}, {}});
      const Problem p{"regular", Polygon(regular_polygon(n, 0.1)), Vec2(0.003, -0.002), 0.0, f, 0.0, std::nullopt};
      INFO(n << "-gon, a finger on every " << (step == 1 ? "edge" : "other edge"));
      tally(grows_as_fresh_passes(p));
    }
  }
  INFO("asked " << asked << ", found " << found << ", corners found by the surface " << surface
                << ", long reads " << long_reads);
  CHECK(found >= asked / 2);
  CHECK(surface >= 1);     // the surface answers at a corner where every row is made (5 of the 58 here)
  CHECK(long_reads >= 1);  // and a long read asks it again (9)
}

TEST_CASE("a clockwise polygon gets the same optimum as its counter-clockwise twin") {
  // The pair LP works in the frame x = o * s; reversing the vertex order
  // flips o, the arc lengths and the order of fingers sharing an edge.
  Rng rng(6626);
  int found = 0;
  for (int k = 0; k < cases(200); ++k) {
    const Problem p = method_sweep_problem(rng, k), q = reversed(p);
    INFO(describe(p, {}));
    const Result a = solve(p, Method::global), b = solve(q, Method::global);
    REQUIRE(a.status == b.status);
    if (a.status == Status::none) continue;
    CHECK(b.certified);
    CHECK_THAT(b.min_length(), WithinAbs(a.min_length(), same_length(p)));
    ++found;
  }
  CHECK(found > cases(200) / 2);
}

TEST_CASE("huge friction coefficients keep global certified and never below lp") {
  Rng rng(6022);
  Compared c;
  for (double mu : {10.0, 1e3, kMaxFriction})  // solve() refuses more (validate)
    for (int k = 0; k < cases(30); ++k) {
      RandomProblemOptions o;
      o.fingers = 2 + k % 3;
      o.friction = mu;
      o.convex = k % 2 == 0;
      o.kinematic_limits = k % 3 == 0;
      check_global_against_lp(random_problem(rng, o), c);
    }
  CHECK(c.found > cases(30));
}

TEST_CASE("pairs that tie with the incumbent are not solved again: one simplex run on a star-shaped 16-gon") {
  // Shared edges, min_gap: many pairs attain the optimum, each with a
  // closed-form bound an ulp above it (docs/theory.md section 6). Without
  // the tie rule every one of them ran the simplex; the brute force below
  // still does, and global must give its optimum up to kPairTieUlps.
  const Problem p = load_problem(test::source_dir() + "/problems/bench/star-mu0.02-N16.json");
  const std::optional<std::vector<Interval>> allowed = allowed_intervals(p);
  REQUIRE(allowed);
  const ClosureModel closure(build_grasp_model(p));
  const std::optional<GlobalOptimum> optimum = global_optimum(p, closure, *allowed);
  REQUIRE(optimum);
  CHECK(optimum->stats.simplex_solves <= 2);
  std::vector<std::size_t> edges;
  for (const Finger& f : p.fingers) edges.push_back(f.edge);
  double best = tol::kRegion * p.length_scale();
  std::size_t simplex_runs = 0;
  for (const EdgeOrder& order : same_edge_orders(edges)) {
    const PairLp lp(closure, *allowed, order, p.min_gap);
    for (std::size_t v = 0; v < closure.sets().size(); ++v) {
      if (!(lp.ccw_bound(v) > best)) continue;
      for (std::size_t w = 0; w < closure.sets().size(); ++w) {
        if (v == w || !(lp.cw_bound(w) > best) || !(lp.closed_form(v, w) > best)) continue;
        const std::optional<PairBox> box = lp.solve(v, w);
        simplex_runs += box && box->by_simplex;
        if (box) best = std::max(best, box->length);
      }
    }
  }
  CHECK(simplex_runs > 1000);  // what the rule saves
  CHECK(optimum->best.length <= best);
  CHECK(optimum->best.length >= best - kPairTieUlps * std::numeric_limits<double>::epsilon() / 2 * best);
}
