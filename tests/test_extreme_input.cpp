// Extreme input: huge friction (refused above kMaxFriction, the half-plane
// limit below it), workspace disks of radius 0 and of a few nanometres, and
// GLPK runs that prove nothing (src/glpk_simplex.hpp).

#include <glpk.h>

#include <catch2/catch.hpp>
#include <cfloat>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>

#include "model/problem_json.hpp"
#include "fcregions/solve.hpp"
#include "solvers/glpk_simplex.hpp"
#include "support/random_problems.hpp"
#include "support/run_cli.hpp"

using namespace fcregions;
using namespace fcregions::test;
using nlohmann::json;

namespace {

// How far an answer may be from the mu -> infinity limit (relative).
constexpr double kNearLimit = 1e-6;

// Arc lengths on an edge are computed from coordinates of order L, so an
// end is exact to a few ulps of L: 8 leaves room for the two or three
// roundings of start + s * direction.
double rounding(double L) { return 8 * DBL_EPSILON * L; }

// Three fingers on a trapezoid (edges 0 and 3 have length 1, edge 1 length
// sqrt 2), the input on which `lp` hung in glp_simplex at friction 5e7.
const char* kTrapezoid = R"({"polygon": [[0,0],[1,0],[2,1],[0,1]], "min_gap": 0.9,
                             "fingers": [{"edge": 1}, {"edge": 0}, {"edge": 3}]})";

json read(const std::string& name) { return json::parse(slurp(shipped_problem(name + ".json"))); }

// The answer as mu -> infinity. Two friction fingers are FC when the segment
// between them lies strictly inside both cones: on opposite sides of a
// square of side w when |y_1 - y_2| < mu w; on the trapezoid's edges 0 and
// 3 (perpendicular, at (x, 0) and (0, y)) when 1/mu < y/x < mu, whatever
// the third finger does. As mu grows every grasp of the open edges becomes
// FC, so the limit is the longest shortest region the allowed intervals and
// min_gap permit, in closed form from each file's numbers.
struct LimitCase {
  std::string name;
  json problem;
  double limit;
};

std::vector<LimitCase> limit_cases() {
  const double w = 3;  // side of every square-friction problem
  return {{"square-friction-mu0.2", read("square-friction-mu0.2"), w},
          {"square-friction-mu0.5", read("square-friction-mu0.5"), w},
          {"square-friction-mu1", read("square-friction-mu1"), w},
          {"square-friction-mu2", read("square-friction-mu2"), w},
          // Fingers 0 and 2 share the right edge 0.6 apart.
          {"square-friction-min-gap", read("square-friction-min-gap"), (w - 0.6) / 2},
          // Reach intervals [0, 1] and [0, 1.7].
          {"square-friction-reach", read("square-friction-reach"), 1.0},
          // Chords of the disks: 2 sqrt(0.5^2 - 0.3^2) = 0.8 and 2 sqrt(0.5^2 - 0.2^2).
          {"square-friction-workspace", read("square-friction-workspace"),
           std::min(2 * std::sqrt(0.25 - 0.09), 2 * std::sqrt(0.25 - 0.04))},
          {"trapezoid", json::parse(kTrapezoid), 1.0}};
}

bool finite(const Result& r) {
  if (!std::isfinite(r.min_length())) return false;
  for (const Region& g : r.regions)
    if (!std::isfinite(g.s.lo) || !std::isfinite(g.s.hi)) return false;
  return true;
}

// The InputError field that parsing `j` raises, or "" when it is accepted.
std::string refused_field(const json& j) {
  try {
    parse_problem(j, "t");
  } catch (const InputError& e) {
    return e.field();
  }
  return "";
}

}  // namespace

TEST_CASE("friction cones keep cos(phi) to an ulp at any friction, beyond the maximum too") {
  // Built directly (parse_problem refuses mu > kMaxFriction): the model
  // itself must stay exact, since kappa = o cos(phi) is what every torque's
  // slope is. Closed form: cos(atan mu) = 1 / sqrt(1 + mu^2), written as
  // (1 / mu) / sqrt(1 + 1 / mu^2) for mu >= 1 so that it does not overflow.
  for (double mu : {0.5, 1e3, kMaxFriction, 1e8, 1e15, 1e300}) {
    CAPTURE(mu);
    for (bool clockwise : {false, true}) {
      const json j = {{"polygon", clockwise ? json::parse("[[0,3],[3,3],[3,0],[0,0]]")
                                            : json::parse("[[0,0],[3,0],[3,3],[0,3]]")},
                      {"fingers", json::parse(R"([{"edge": 1}, {"edge": 2}])")}};
      Problem p = parse_problem(j, "square");
      p.friction = mu;
      const GraspModel model = build_grasp_model(p);
      const double cos_phi = mu < 1 ? 1 / std::sqrt(1 + mu * mu) : (1 / mu) / std::sqrt(1 + 1 / (mu * mu));
      REQUIRE(model.primitives.size() == 4);
      for (const Primitive& q : model.primitives) {
        CAPTURE(label(q), clockwise);
        const Edge& e = p.polygon.edge(p.fingers[q.finger].edge);
        CHECK(q.kappa * model.orientation > 0);
        CHECK_THAT(q.kappa * model.orientation, Catch::Matchers::WithinAbs(cos_phi, 2 * DBL_EPSILON * cos_phi));
        CHECK_THAT(q.force.norm(), Catch::Matchers::WithinAbs(1.0, 4 * DBL_EPSILON));
        // `l` turned counter-clockwise from the inward normal, `r` clockwise.
        CHECK((cross(e.inward, q.force) > 0) == (q.kind == PrimitiveKind::left));
        // The torque about the centre of mass at both ends of the edge, from
        // its definition (p - c) x f, to rounding of terms of order L.
        for (double s : {0.0, e.length}) {
          const double torque = cross(e.point_at(s) - p.center_of_mass, q.force);
          CHECK_THAT(q.torque(s), Catch::Matchers::WithinAbs(torque, rounding(p.length_scale())));
        }
        if (mu == 0.5) {  // atan is accurate here: the old construction, independently
          const double phi = (q.kind == PrimitiveKind::left ? 1 : -1) * std::atan(mu);
          const Vec2 turned(std::cos(phi) * e.inward.x() - std::sin(phi) * e.inward.y(),
                            std::sin(phi) * e.inward.x() + std::cos(phi) * e.inward.y());
          CHECK((q.force - turned).norm() <= 4 * DBL_EPSILON);
        }
      }
    }
  }
}

TEST_CASE("as friction grows every method tends to the half-plane limit, or the friction is refused") {
  for (const LimitCase& c : limit_cases())
    for (double mu : {1e3, 1e6, 1e9, 1e12, 1e15, 1e300}) {
      json j = c.problem;
      j["friction"] = mu;
      CAPTURE(c.name, mu, j.dump());
      if (mu > kMaxFriction) {
        CHECK(refused_field(j) == "friction");
        continue;
      }
      const Problem p = parse_problem(j, c.name);
      for (Method m : kAllMethods) {
        CAPTURE(to_string(m));
        const Result r = solve(p, m);
        REQUIRE(r.status == Status::found);
        CHECK(r.certified);
        REQUIRE(finite(r));
        // The heuristic too: on square-friction-min-gap two subspaces tie
        // at 0.75 before growing, and it keeps the one that grows to the limit.
        CHECK_THAT(r.min_length(), Catch::Matchers::WithinAbs(c.limit, kNearLimit * c.limit));
      }
    }
}

TEST_CASE("friction above the maximum is refused naming the field, at the maximum it is accepted") {
  json j = json::parse(kTrapezoid);
  j["friction"] = 5e7;  // where lp hung
  CHECK(refused_field(j) == "friction");
  j["friction"] = kMaxFriction;
  CHECK(refused_field(j).empty());
  j["friction"] = 0.5;
  j["fingers"][1]["friction"] = 1e300;
  CHECK(refused_field(j) == "fingers[1].friction");
  j["fingers"][1]["friction"] = std::nextafter(kMaxFriction, 2 * kMaxFriction);
  CHECK(refused_field(j) == "fingers[1].friction");

  const std::filesystem::path file = scratch_dir("extreme") / "huge-friction.json";
  j["fingers"][1]["friction"] = 1e300;
  std::ofstream(file) << j.dump();
  const CliRun run = run_cli("solve " + file.string() + " --method all");
  CHECK(run.status == 2);
  CHECK(run.out.empty());
  CHECK_THAT(run.err, Catch::StartsWith("error: " + file.string() + ": fingers[1].friction: "));
}

TEST_CASE("at the maximum friction every method's answer on random problems is certified and finite") {
  Rng rng(10000);
  int found = 0;
  for (int k = 0; k < cases(100); ++k) {
    Problem p = sweep_problem(rng, k);
    p.friction = kMaxFriction;
    for (Finger& f : p.fingers) f.friction.reset();
    CAPTURE(k, to_json(p).dump());
    for (Method m : kAllMethods) {
      CAPTURE(to_string(m));
      const Result r = solve(p, m);
      if (r.status != Status::found) continue;  // none, or refused by pipeline/size_limits.hpp
      ++found;
      CHECK(r.certified);
      CHECK(finite(r));
    }
  }
  CHECK(found > cases(100) * 3);  // most problems have regions for every method
}

TEST_CASE("a radius-0 workspace disk centred on a slanted edge allows one point, inside the disk to rounding") {
  // The disk's centre is 0.74 along edge 0, whose line it misses by 2.4e-17
  // in exact arithmetic. A half-chord by subtraction gave an interval of
  // length 2.1e-8 (the square root of the rounding), and every method a
  // region 1e-8 outside the disk.
  const Problem p = parse_problem(json::parse(R"({"polygon":[[-0.6598162824642664,-1.2508566957869456],
      [1.2508566957869456,-0.6598162824642664],[0.6598162824642664,1.2508566957869456],
      [-1.2508566957869456,0.6598162824642664]],"friction":0.0,"fingers":[{"edge":0,"workspace":
      {"center":[0.04713271948868203,-1.0321717428575543],"radius":0.0}},{"edge":1},{"edge":2},{"edge":3}]})"),
                                  "zero-disk");
  const double L = p.length_scale();
  const std::optional<Interval> a = p.allowed(0);
  REQUIRE(a);
  CHECK(a->length() <= rounding(L));
  const Edge& e = p.polygon.edge(0);
  for (double s : {a->lo, a->hi}) CHECK((e.point_at(s) - p.fingers[0].workspace->center).norm() <= rounding(L));
  for (Method m : kAllMethods) {
    CAPTURE(to_string(m));
    CHECK(solve(p, m).status == Status::none);
  }
}

TEST_CASE("a workspace disk of radius 3e-9 on an edge allows its chord of 6e-9, and the methods find it") {
  // Square of side 3, mu = 0.5, finger 0 on the right edge (s = y) limited
  // to a disk of radius r around (3, 1.5): the chord is [1.5 - r, 1.5 + r].
  // Any position of finger 1 within mu * 3 = 1.5 of 1.5 is FC with it, so
  // the shortest region is the chord, 2r = 6e-9 > kRegion * L. The
  // half-chord by subtraction was sqrt(2.25 - (2.25 - r^2)) = 0.
  const double r = 3e-9;
  json j = read("square-friction-mu0.5");
  j["fingers"][0]["workspace"] = {{"center", {3.0, 1.5}}, {"radius", r}};
  const Problem p = parse_problem(j, "tiny-disk");
  const std::optional<Interval> a = p.allowed(0);
  REQUIRE(a);
  CHECK_THAT(a->lo, Catch::Matchers::WithinAbs(1.5 - r, rounding(1.5)));
  CHECK_THAT(a->hi, Catch::Matchers::WithinAbs(1.5 + r, rounding(1.5)));
  for (Method m : kAllMethods) {
    CAPTURE(to_string(m));
    const Result res = solve(p, m);
    REQUIRE(res.status == Status::found);
    CHECK(res.certified);
    // The heuristic's default choices need not reach the optimum.
    if (m != Method::heuristic) CHECK_THAT(res.min_length(), Catch::Matchers::WithinAbs(2 * r, 2 * rounding(1.5)));
  }
}

TEST_CASE("GLPK's return code and status prove an outcome only together") {
  using glpk::Outcome;
  CHECK(glpk::outcome(0, GLP_OPT) == Outcome::optimal);
  CHECK(glpk::outcome(0, GLP_NOFEAS) == Outcome::infeasible);
  CHECK(glpk::outcome(0, GLP_UNBND) == Outcome::unbounded);
  for (int status : {GLP_UNDEF, GLP_FEAS, GLP_INFEAS}) CHECK(glpk::outcome(0, status) == Outcome::failed);
  for (int code : {GLP_EBADB, GLP_ESING, GLP_ECOND, GLP_EBOUND, GLP_EFAIL, GLP_EOBJLL, GLP_EOBJUL, GLP_EITLIM,
                   GLP_ETMLIM})
    for (int status : {GLP_UNDEF, GLP_FEAS, GLP_INFEAS, GLP_NOFEAS, GLP_OPT, GLP_UNBND}) {
      CAPTURE(code, status);
      CHECK(glpk::outcome(code, status) == Outcome::failed);
    }
}

namespace {

using GlpProblem = std::unique_ptr<glp_prob, decltype(&glp_delete_prob)>;

// max x + y  s.t.  x + 2y <= 4, 3x + y <= 6, x, y >= 0: optimum 2.8 at
// (1.6, 1.2), two pivots from the slack basis.
GlpProblem two_pivot_lp() {
  GlpProblem p(glp_create_prob(), glp_delete_prob);
  glp_set_obj_dir(p.get(), GLP_MAX);
  glp_add_cols(p.get(), 2);
  glp_add_rows(p.get(), 2);
  for (int c : {1, 2}) {
    glp_set_col_bnds(p.get(), c, GLP_LO, 0, 0);
    glp_set_obj_coef(p.get(), c, 1);
  }
  glp_set_row_bnds(p.get(), 1, GLP_UP, 0, 4);
  glp_set_row_bnds(p.get(), 2, GLP_UP, 0, 6);
  int ia[] = {0, 1, 1, 2, 2}, ja[] = {0, 1, 2, 1, 2};
  double ar[] = {0, 1, 2, 3, 1};
  glp_load_matrix(p.get(), 4, ia, ja, ar);
  return p;
}

}  // namespace

TEST_CASE("a simplex run stopped by its pivot limit proves nothing, and a run within it proves the optimum") {
  GlpProblem stopped = two_pivot_lp();
  const glpk::Run cut = glpk::simplex(stopped.get(), 1);
  CHECK(cut.simplex_code == GLP_EITLIM);
  CHECK(cut.outcome == glpk::Outcome::failed);
  CHECK(cut.attempts == 2);  // retried once, with the same limit
  CHECK_THAT(glpk::describe(cut), Catch::Contains("pivot limit"));

  GlpProblem solved = two_pivot_lp();
  const glpk::Run run = glpk::simplex(solved.get());
  CHECK(run.outcome == glpk::Outcome::optimal);
  CHECK(run.attempts == 1);
  CHECK_THAT(glp_get_obj_val(solved.get()), Catch::Matchers::WithinAbs(2.8, 4 * DBL_EPSILON));
}

TEST_CASE("a box LP on which GLPK's primal simplex cycled ends with the optimum") {
  // The box LP of one subspace of a random problem at mu = 1e4, before its
  // torque rows were divided by their largest coefficient (box_lp.cpp):
  // columns a_1..a_5, b_1..b_5, z; rows b_i - a_i - z >= 0, the nonnegative
  // row on a_2, a_3, a_5 and the nonpositive row on b_3, b_5. GLPK pivoted on
  // it for ever. The nonpositive row bounds b_3 and b_5 from above, and
  // nothing else binds (every allowed interval is far longer), so
  // z* = c0 / (c_5 + c_3) with b_3 = b_5 = z, a_3 = a_5 = 0.
  const double lo[] = {0.703768517474527, 0, 0, 0.333944422209617, 0};
  const double hi[] = {1.00278046029917, 1.44195264594462, 0.486687800933395, 0.772096431707856, 0.663986946218494};
  const double c0 = 9.83659330662404e-09, c3 = 2.02113003535457e-08, c5 = 2.00002911905484e-4;
  GlpProblem p(glp_create_prob(), glp_delete_prob);
  glp_set_obj_dir(p.get(), GLP_MAX);
  glp_add_cols(p.get(), 11);
  for (int i = 0; i < 5; ++i)
    for (int col : {1 + i, 6 + i}) glp_set_col_bnds(p.get(), col, GLP_DB, lo[i], hi[i]);
  glp_set_col_bnds(p.get(), 11, GLP_LO, 0, 0);
  glp_set_obj_coef(p.get(), 11, 1);
  glp_add_rows(p.get(), 7);
  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0};
  auto put = [&](int r, int c, double v) { ia.push_back(r), ja.push_back(c), ar.push_back(v); };
  for (int i = 0; i < 5; ++i) {
    put(1 + i, 6 + i, 1), put(1 + i, 1 + i, -1), put(1 + i, 11, -1);
    glp_set_row_bnds(p.get(), 1 + i, GLP_LO, 0, 0);
  }
  put(6, 5, 1.00002912405484e-4), put(6, 3, c3), put(6, 2, 9.99999995e-05);
  glp_set_row_bnds(p.get(), 6, GLP_LO, c0, 0);
  put(7, 10, c5), put(7, 8, c3);
  glp_set_row_bnds(p.get(), 7, GLP_UP, 0, c0);
  glp_load_matrix(p.get(), static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());
  const glpk::Run run = glpk::simplex(p.get());
  REQUIRE(run.outcome == glpk::Outcome::optimal);
  // GLPK may violate the nonpositive row by kSolver, which moves z by kSolver / c5.
  CHECK_THAT(glp_get_obj_val(p.get()), Catch::Matchers::WithinAbs(c0 / (c5 + c3), tol::kSolver / c5));
}
