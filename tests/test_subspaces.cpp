// The FC-space decomposition of paper section 3 (docs/subspaces.md): the
// beta coefficients and directional ranges of four forces, Algorithm 1, and
// membership in the union of the convex FC-subspaces against the exact LP
// test of closure.hpp.

#include "model/problem_json.hpp"
#include "subspaces/subspaces.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "model/dependent_sets.hpp"
#include "base/tolerance.hpp"
#include "model/wrench_vectors.hpp"
#include "support/closed_forms.hpp"
#include "support/random_problems.hpp"
#include "support/reference_closure.hpp"
#include "support/run_cli.hpp"

using namespace fcregions;
using namespace fcregions::test;
using Catch::Matchers::WithinAbs;

namespace {

// Two computations of one quantity (sines against weights, a form against
// the primitives' torques) agree to rounding: a few products of numbers of
// order one (L is about 1 in these problems), errors near 1e-15. Large
// betas (near-antiparallel forces) are compared relative to their size.
constexpr double kRounding = 1e-12;

Vec2 unit_at(double degrees) {
  const double a = degrees * 3.14159265358979323846 / 180;
  return {std::cos(a), std::sin(a)};
}

Problem from_json(const std::string& text) { return parse_problem(nlohmann::json::parse(text), "inline"); }

std::vector<std::string> labels(const GraspModel& model, const Subspace& s) {
  std::vector<std::string> out;
  for (std::size_t f : s.forces) out.push_back(label(model.primitives[f]));
  return out;
}

// sigma or epsilon evaluated straight from the primitives' torques, eq. (21).
double paper_form(const GraspModel& model, const Subspace& s, const Beta& b, std::size_t last,
                  const std::vector<double>& t) {
  auto tau = [&](std::size_t f) { return model.primitives[f].torque(t[model.primitives[f].finger]); };
  return b.jk * tau(s.forces[0]) + b.kj * tau(s.forces[1]) - tau(last);
}

// A grasp inside `s`, searched for on the edges' lines (directional ranges
// see infinite edges): random arc lengths within +-10 L.
std::optional<std::vector<double>> point_inside(Rng& rng, const Subspace& s, double L) {
  std::uniform_real_distribution<double> u(-10 * L, 10 * L);
  for (int tries = 0; tries < 20000; ++tries) {
    std::vector<double> t(s.sigma.coef.size());
    for (double& x : t) x = u(rng);
    if (s.contains(t, L) == Closure::fc) return t;
  }
  return std::nullopt;
}

// The 4-subsets, 5-subsets, ... of n indices, visited until `visit` says stop.
bool any_subset(std::size_t n, std::size_t size, const std::function<bool(const std::vector<std::size_t>&)>& visit) {
  std::vector<std::size_t> c(size);
  for (std::size_t i = 0; i < size; ++i) c[i] = i;
  if (size > n) return false;
  while (true) {
    if (visit(c)) return true;
    std::size_t i = size;
    while (i > 0 && c[i - 1] == n - size + i - 1) --i;
    if (i == 0) return false;
    ++c[i - 1];
    for (std::size_t j = i; j < size; ++j) c[j] = c[j - 1] + 1;
  }
}

// Whether some `size` of the grasp's wrenches positively span R^3, by the
// facet-enumeration reference (independent of LPs and of subspaces).
bool some_subset_spans(const GraspModel& model, const std::vector<double>& t, std::size_t size) {
  std::vector<Eigen::Vector3d> w = wrenches(model, t);
  for (auto& x : w) x.z() /= model.length_scale;
  return any_subset(w.size(), size, [&](const std::vector<std::size_t>& c) {
    std::vector<Eigen::Vector3d> sub;
    for (std::size_t i : c) sub.push_back(w[i]);
    return reference_margin(sub) > 1e-9;  // a literal: the reference does not move with tol::kMargin
  });
}

// Why membership by subspaces and the exact test disagree on one grasp.
enum class Disagreement { none, lp_critical, steinitz, unexplained };

// The only disagreements the theory allows (docs/subspaces.md, "Measure
// zero"): the LP itself finds the grasp critical, or the grasp is FC only
// through a set of 5 or 6 wrenches (no 4 of them positively span) and lies
// on a concurrency T_v = 0 of some minimal dependent set v, the null set
// outside which some 4 wrenches always positively span.
Disagreement classify(const GraspModel& model, const std::vector<DependentSet>& sets, const std::vector<double>& t,
                      Closure lp, Closure by_subspaces) {
  if (lp == by_subspaces) return Disagreement::none;
  if (lp == Closure::critical && by_subspaces == Closure::not_fc) return Disagreement::lp_critical;
  if (lp != Closure::fc) return Disagreement::unexplained;  // subspaces never claim more than the LP
  bool on_concurrency = false;
  for (const DependentSet& v : sets)
    on_concurrency = on_concurrency || std::abs(v.torque.at(t)) <= tol::kMargin * model.length_scale;
  if (on_concurrency && !some_subset_spans(model, t, 4) &&
      (some_subset_spans(model, t, 5) || some_subset_spans(model, t, 6)))
    return Disagreement::steinitz;
  return Disagreement::unexplained;
}

struct Tally {
  long grasps = 0, fc = 0, lp_critical = 0, critical_directions = 0, steinitz = 0;
};

// Compares membership by subspaces with grasp_verdict on `grasps` grasps of one
// problem; any unexplained disagreement fails with the input printed.
void compare(const Problem& problem, int grasps, Rng& rng, bool on_concurrency, Tally& tally) {
  const GraspModel model = build_grasp_model(problem);
  const std::vector<Subspace> subspaces = fc_subspaces(model);
  const std::vector<DependentSet> sets = dependent_sets(model);
  for (int g = 0; g < grasps; ++g) {
    const std::vector<double> t = on_concurrency ? grasp_on_concurrency(rng, problem, model) : random_grasp(rng, problem);
    const ClosureVerdict verdict = grasp_verdict(model, t);
    const Closure lp = verdict.closure;
    const Closure mine = in_fc_space(subspaces, t, model.length_scale);
    const Disagreement d = classify(model, sets, t, lp, mine);
    ++tally.grasps;
    tally.fc += lp == Closure::fc;
    tally.lp_critical += d == Disagreement::lp_critical && verdict.forces_span;
    tally.critical_directions += d == Disagreement::lp_critical && !verdict.forces_span;
    tally.steinitz += d == Disagreement::steinitz;
    if (d == Disagreement::unexplained)
      FAIL("LP says " << to_string(lp) << ", subspaces say " << to_string(mine) << ": " << describe(problem, t));
  }
}

void report(const char* family, const Tally& t) {
  WARN(family << ": " << t.grasps << " grasps compared with the LP test (" << t.fc << " FC); disagreements: "
              << t.critical_directions << " critical by the LP because the force directions span the plane "
              << "only critically, " << t.lp_critical << " with an LP margin within tolerance of 0, " << t.steinitz
              << " FC only through 5 or 6 wrenches on a concurrency");
}

// Five frictionless fingers on [-1,1]^2: two on the bottom edge (edge 0,
// s = x + 1), one on the top (edge 2, s = 1 - x), one on the right (edge 1,
// s = y + 1) and one on the left (edge 3, s = 1 - y).
Problem square_with_two_bottom_fingers() {
  return from_json(R"({"polygon": [[-1,-1],[1,-1],[1,1],[-1,1]],
    "fingers": [{"edge": 0}, {"edge": 0}, {"edge": 2}, {"edge": 1}, {"edge": 3}]})");
}

}  // namespace

TEST_CASE("beta expresses one force through two others as in eqs. 10-11") {
  Rng rng(1);
  std::uniform_real_distribution<double> angle(0, 360);
  for (int n = 0; n < 1000; ++n) {
    const Vec2 fi = unit_at(angle(rng)), fj = unit_at(angle(rng)), fk = unit_at(angle(rng));
    const std::optional<Beta> b = beta(fi, fj, fk);
    REQUIRE(b);
    const Vec2 back = b->jk * fj + b->kj * fk;
    CHECK_THAT(back.x(), WithinAbs(fi.x(), kRounding));
    CHECK_THAT(back.y(), WithinAbs(fi.y(), kRounding));
  }
  CHECK_FALSE(beta(unit_at(10), unit_at(30), unit_at(210)));
  CHECK_FALSE(beta(unit_at(10), unit_at(30), unit_at(30)));
}

TEST_CASE("in the general case a range is Limited exactly when two pairs of its betas are non-positive") {
  // Proposition 1 read literally: count, for force x, the pairs {y, z} of the
  // other three with beta_{x,yz} <= 0 and beta_{x,zy} <= 0.
  Rng rng(2);
  std::uniform_real_distribution<double> angle(0, 360);
  int general = 0;
  for (int n = 0; n < 2000; ++n) {
    std::array<Vec2, 4> f;
    for (Vec2& x : f) x = unit_at(angle(rng));
    const auto ranges = directional_ranges(f);
    if (!ranges) continue;
    ++general;
    int limited = 0;
    for (std::size_t x = 0; x < 4; ++x) {
      int pairs = 0;
      for (std::size_t y = 0; y < 4; ++y)
        for (std::size_t z = y + 1; z < 4; ++z) {
          if (y == x || z == x) continue;
          const auto b = beta(f[x], f[y], f[z]);
          pairs += b && b->jk <= 0 && b->kj <= 0;
        }
      REQUIRE((pairs == 1 || pairs == 2));
      CHECK(((*ranges)[x] == RangeType::limited) == (pairs == 2));
      limited += pairs == 2;
    }
    CHECK(limited == 2);  // Proposition 2, general case
  }
  CHECK(general > 500);
}

TEST_CASE("four forces that do not positively span the plane have no directional ranges") {
  CHECK_FALSE(directional_ranges({unit_at(0), unit_at(40), unit_at(100), unit_at(170)}));
  CHECK_FALSE(directional_ranges({unit_at(0), unit_at(180), unit_at(180), unit_at(90)}));  // k unused
  CHECK_FALSE(directional_ranges({unit_at(0), unit_at(180), unit_at(0), unit_at(180)}));   // rank one
}

TEST_CASE("one antiparallel pair gives one Limited range: the pair's member in the dependent triple") {
  // f0 = -f1; f0 lies between f2 and f3, so {1, 2, 3} is the triple.
  const auto r = directional_ranges({unit_at(0), unit_at(180), unit_at(70), unit_at(-60)});
  REQUIRE(r);
  CHECK((*r == std::array<RangeType, 4>{RangeType::infinite, RangeType::limited, RangeType::infinite,
                                        RangeType::infinite}));
}

TEST_CASE("the square pinwheel has two subspaces with all four ranges Infinite that hold the pinwheel and its mirror") {
  const Problem problem = square_pinwheel();
  const GraspModel model = build_grasp_model(problem);
  const std::vector<Subspace> subspaces = fc_subspaces(model);
  REQUIRE(subspaces.size() == 2);
  for (const Subspace& s : subspaces) {
    CHECK(labels(model, s) == std::vector<std::string>{"0n", "2n", "1n", "3n"});
    CHECK(s.ranges == std::array<RangeType, 4>{RangeType::infinite, RangeType::infinite, RangeType::infinite,
                                               RangeType::infinite});
    // The right and left normals are antiparallel: sigma = -tau_h - tau_i
    // with tau = s - 1 on both edges; likewise epsilon for top and bottom.
    CHECK_THAT(s.beta_i.jk, WithinAbs(-1, kRounding));
    CHECK(s.beta_i.kj == 0);
    CHECK(s.beta_j.jk == 0);
    CHECK_THAT(s.beta_j.kj, WithinAbs(-1, kRounding));
    CHECK_THAT(s.sigma.constant, WithinAbs(2, kRounding));
    CHECK(s.sigma.coef == std::vector<double>{-1, -1, 0, 0});
    CHECK_THAT(s.epsilon.constant, WithinAbs(2, kRounding));
    CHECK(s.epsilon.coef == std::vector<double>{0, 0, -1, -1});
    CHECK(s.infinite_toward == std::array<int, 4>{-s.sign, s.sign, -s.sign, s.sign});  // Lemma 1
  }
  CHECK(subspaces[0].sign == 1);
  CHECK(subspaces[1].sign == -1);
  // The pinwheel (sigma < 0 < epsilon) and its mirror fill one subspace each.
  for (const auto& [regions, inside] : {std::pair{pinwheel_regions(), 1}, std::pair{mirror_pinwheel_regions(), 0}}) {
    CHECK_THAT(subspaces[inside].max_margin(regions), WithinAbs(1, kRounding));
    CHECK(subspaces[1 - inside].max_margin(regions) <= 0);  // touches it at a corner
    std::vector<double> mid;
    for (const Interval& iv : regions) mid.push_back((iv.lo + iv.hi) / 2);
    CHECK(subspaces[inside].contains(mid, model.length_scale) == Closure::fc);
  }
}

TEST_CASE("a Limited range is bounded both ways and an Infinite one unbounded the way Lemma 1 says") {
  // Four frictionless fingers: each torque is moved alone along its edge's
  // line (directional ranges ignore the edge's ends) from a grasp inside
  // the subspace, far past where sigma or epsilon would change sign; the
  // exact LP test then says whether the grasp is still FC.
  Rng rng(3);
  std::vector<Problem> problems{square_pinwheel(),
                                from_json(R"({"polygon": [[-1,-1],[1,-1],[1,1],[-1,1]],
                                  "fingers": [{"edge": 1}, {"edge": 3}, {"edge": 2}, {"edge": 0}],
                                  "center_of_mass": [0.2, -0.1]})")};
  for (int n = 0; n < 40; ++n) problems.push_back(random_problem(rng, {}));
  // One antiparallel pair: a triangle-ish quadrilateral with two parallel edges.
  problems.push_back(from_json(R"({"polygon": [[0,0],[4,0],[3,2],[1,2]],
    "fingers": [{"edge": 0}, {"edge": 1}, {"edge": 2}, {"edge": 3}]})"));
  std::map<int, int> limited_counts;
  for (const Problem& problem : problems) {
    const GraspModel model = build_grasp_model(problem);
    const double L = model.length_scale;
    for (const Subspace& s : fc_subspaces(model)) {
      const auto inside = point_inside(rng, s, L);
      if (!inside) continue;
      int limited = 0;
      for (std::size_t r = 0; r < 4; ++r) {
        const Primitive& p = model.primitives[s.forces[r]];
        const double c_sigma = s.sigma.coef[p.finger], c_eps = s.epsilon.coef[p.finger];
        // Far enough that a bounded side has crossed sigma = 0 or epsilon = 0.
        double far = 10 * L;
        if (c_sigma != 0) far = std::max(far, 2 * std::abs(s.sigma.at(*inside) / c_sigma));
        if (c_eps != 0) far = std::max(far, 2 * std::abs(s.epsilon.at(*inside) / c_eps));
        for (int torque_dir : {+1, -1}) {
          std::vector<double> t = *inside;
          t[p.finger] += torque_dir * (p.kappa > 0 ? 1 : -1) * far;  // dtau/ds = kappa
          const bool unbounded = s.ranges[r] == RangeType::infinite && s.infinite_toward[r] == torque_dir;
          INFO(describe(problem, t) << " force " << label(p) << " moved " << torque_dir);
          CHECK((grasp_verdict(model, t).closure == Closure::fc) == unbounded);
        }
        limited += s.ranges[r] == RangeType::limited;
      }
      ++limited_counts[limited];
    }
  }
  CHECK(limited_counts[2] > 0);  // general case
  CHECK(limited_counts[1] > 0);  // one antiparallel pair
  CHECK(limited_counts[0] > 0);  // two (the pinwheels)
}

TEST_CASE("sigma and epsilon are eqs. 21-22 and equal -T_v / lambda for the dependent sets") {
  Rng rng(4);
  for (int n = 0; n < 60; ++n) {
    const Problem problem = n % 3 == 0   ? degenerate_problem(rng, 3 + n % 4, n % 2 == 0)
                            : n % 3 == 1 ? random_problem(rng, {5, 0.0, n % 2 == 0})
                                         : random_problem(rng, {3, 0.4, false, 3, 8, false, true});
    const GraspModel model = build_grasp_model(problem);
    std::map<std::vector<std::size_t>, const DependentSet*> by_members;
    const std::vector<DependentSet> sets = dependent_sets(model);
    for (const DependentSet& d : sets) by_members[d.members] = &d;
    for (const Subspace& s : fc_subspaces(model)) {
      const std::vector<double> t = random_grasp(rng, problem);
      INFO(describe(problem, t) << " subspace " << labels(model, s)[0] << labels(model, s)[1]
                                << labels(model, s)[2] << labels(model, s)[3]);
      CHECK_THAT(s.sigma.at(t), WithinAbs(paper_form(model, s, s.beta_i, s.forces[2], t), kRounding));
      CHECK_THAT(s.epsilon.at(t), WithinAbs(paper_form(model, s, s.beta_j, s.forces[3], t), kRounding));
      for (const auto& [form, lambda, last, b] :
           {std::tuple{&s.sigma, s.lambda_i, s.forces[2], s.beta_i}, {&s.epsilon, s.lambda_j, s.forces[3], s.beta_j}}) {
        CHECK(b.jk <= 0);
        CHECK(b.kj <= 0);  // Proposition 1
        std::vector<std::size_t> members{last};
        if (b.jk != 0) members.push_back(s.forces[0]);
        if (b.kj != 0) members.push_back(s.forces[1]);
        std::sort(members.begin(), members.end());
        REQUIRE(by_members.count(members));
        CHECK_THAT(-lambda * form->at(t), WithinAbs(by_members[members]->torque.at(t), kRounding));
        if (members.size() == 3) {  // a triple: the paper's sines give the same betas
          const auto paper = beta(model.primitives[last].force, model.primitives[s.forces[0]].force,
                                  model.primitives[s.forces[1]].force);
          REQUIRE(paper);
          CHECK_THAT(paper->jk, WithinAbs(b.jk, kRounding * std::max(1.0, std::abs(b.jk))));
          CHECK_THAT(paper->kj, WithinAbs(b.kj, kRounding * std::max(1.0, std::abs(b.kj))));
        }
      }
    }
  }
}

TEST_CASE("Algorithm 1 finds exactly the subspaces of the enumeration of all four-force subsets") {
  Rng rng(5);
  int total = 0;
  for (int n = 0; n < cases(150); ++n) {
    const std::size_t fingers = 2 + n % 7;
    const bool friction = n % 2 == 0;
    const Problem problem = n % 3 == 0 ? degenerate_problem(rng, fingers + 2, friction)
                                       : random_problem(rng, {fingers + (friction ? 0 : 2), friction ? 0.5 : 0.0,
                                                              n % 3 == 1, 3, 8, false, n % 5 == 0});
    const GraspModel model = build_grasp_model(problem);
    auto key = [](const Subspace& s) { return std::pair{s.forces, s.sign}; };
    std::map<std::pair<std::array<std::size_t, 4>, int>, const Subspace*> reference;
    const std::vector<Subspace> enumerated = fc_subspaces(model, SubspaceSearch::enumeration);
    for (const Subspace& s : enumerated) reference[key(s)] = &s;
    const std::vector<Subspace> found = fc_subspaces(model);
    INFO(describe(problem, {}));
    REQUIRE(found.size() == enumerated.size());
    for (const Subspace& s : found) {
      REQUIRE(reference.count(key(s)));
      const Subspace& r = *reference[key(s)];
      CHECK(s.ranges == r.ranges);
      CHECK_THAT(s.sigma.constant, WithinAbs(r.sigma.constant, kRounding * std::max(1.0, std::abs(r.sigma.constant))));
      CHECK_THAT(s.epsilon.constant, WithinAbs(r.epsilon.constant, kRounding * std::max(1.0, std::abs(r.epsilon.constant))));
    }
    total += static_cast<int>(found.size());
  }
  CHECK(total > 1000);
}

TEST_CASE("several fingers on one edge give subspaces whose two Infinite forces share a direction") {
  // Two fingers on the bottom edge of a triangle: {0n, 2n, 3n} and
  // {1n, 2n, 3n} are the dependent triples, so 2n, 3n are Limited.
  const Problem problem = from_json(R"({"polygon": [[0,0],[4,0],[1.5,3]],
    "fingers": [{"edge": 0}, {"edge": 0}, {"edge": 1}, {"edge": 2}]})");
  const GraspModel model = build_grasp_model(problem);
  const std::vector<Subspace> subspaces = fc_subspaces(model);
  REQUIRE(subspaces.size() == 2);
  CHECK(labels(model, subspaces[0]) == std::vector<std::string>{"2n", "3n", "0n", "1n"});
  CHECK(subspaces[0].ranges == std::array<RangeType, 4>{RangeType::limited, RangeType::limited,
                                                        RangeType::infinite, RangeType::infinite});
  // Same direction, so the same betas: sigma - epsilon = tau_1 - tau_0 = s1 - s0.
  CHECK_THAT(subspaces[0].beta_i.jk, WithinAbs(subspaces[0].beta_j.jk, kRounding * std::max(1.0, std::abs(subspaces[0].beta_j.jk))));
  CHECK_THAT(subspaces[0].beta_i.kj, WithinAbs(subspaces[0].beta_j.kj, kRounding * std::max(1.0, std::abs(subspaces[0].beta_j.kj))));
}

TEST_CASE("both primitives of one friction finger can be the two Infinite forces or split between roles") {
  // Paper Fig. 5c (f_1r, f_2r Limited; f_3r, f_3l Infinite) and Fig. 5d
  // (f_1l, f_3l Limited; f_2r, f_3r Infinite) on a triangle, fingers 0, 1, 2
  // standing for the paper's 1, 2, 3.
  const Problem problem = from_json(R"({"polygon": [[0,0],[4,0],[1.5,3]], "friction": 0.5,
    "fingers": [{"edge": 0}, {"edge": 1}, {"edge": 2}]})");
  const GraspModel model = build_grasp_model(problem);
  bool fig5c = false, fig5d = false;
  Rng rng(6);
  for (const Subspace& s : fc_subspaces(model)) {
    std::array<std::size_t, 4> finger;
    for (std::size_t r = 0; r < 4; ++r) finger[r] = model.primitives[s.forces[r]].finger;
    const bool infinite_pair = finger[2] == finger[3];
    const bool split = finger[0] == finger[3] || finger[0] == finger[2] || finger[1] == finger[2] ||
                       finger[1] == finger[3];
    fig5c = fig5c || infinite_pair;
    fig5d = fig5d || split;
    if (!infinite_pair && !split) continue;
    // Eq. (7) ties the finger's two torques through its one arc length: the
    // forms are eqs. 25-26 evaluated at that one s, and grasps inside are FC.
    const std::vector<double> t = random_grasp(rng, problem);
    CHECK_THAT(s.sigma.at(t), WithinAbs(paper_form(model, s, s.beta_i, s.forces[2], t), kRounding));
    CHECK_THAT(s.epsilon.at(t), WithinAbs(paper_form(model, s, s.beta_j, s.forces[3], t), kRounding));
    for (int g = 0; g < 200; ++g) {
      const std::vector<double> u = random_grasp(rng, problem);
      if (s.contains(u, model.length_scale) == Closure::fc) CHECK(grasp_verdict(model, u).closure == Closure::fc);
    }
  }
  CHECK(fig5c);
  CHECK(fig5d);
}

TEST_CASE("the largest margin over a box is reached at a corner or where the two constraints balance on an edge") {
  Rng rng(7);
  std::uniform_real_distribution<double> unit(0, 1);
  int checked = 0;
  for (int n = 0; n < 40; ++n) {
    const Problem problem = random_problem(rng, {3 + static_cast<std::size_t>(n % 2), n % 2 ? 0.0 : 0.3});
    const GraspModel model = build_grasp_model(problem);
    const std::size_t N = model.finger_count;
    for (const Subspace& s : fc_subspaces(model)) {
      std::vector<Interval> box;
      for (std::size_t i = 0; i < N; ++i) {
        const double len = problem.polygon.edge(problem.fingers[i].edge).length;
        double a = unit(rng) * len, b = unit(rng) * len;
        box.push_back({std::min(a, b), std::max(a, b)});
      }
      // Reference: the optimum of max z, z <= g1, z <= g2 over the box is a
      // vertex: a corner, or a point of a box edge where g1 = g2.
      double best = -std::numeric_limits<double>::infinity();
      for (unsigned corner = 0; corner < (1u << N); ++corner) {
        std::vector<double> t(N);
        for (std::size_t i = 0; i < N; ++i) t[i] = corner >> i & 1 ? box[i].hi : box[i].lo;
        best = std::max(best, s.margin(t));
        for (std::size_t free = 0; free < N; ++free) {  // the edge through this corner along `free`
          std::vector<double> lo = t, hi = t;
          lo[free] = box[free].lo, hi[free] = box[free].hi;
          const double d_lo = s.sign * s.lambda_i * s.sigma.at(lo) + s.sign * s.lambda_j * s.epsilon.at(lo);
          const double d_hi = s.sign * s.lambda_i * s.sigma.at(hi) + s.sign * s.lambda_j * s.epsilon.at(hi);
          if ((d_lo > 0) == (d_hi > 0) || d_lo == d_hi) continue;
          std::vector<double> m = lo;
          m[free] = lo[free] + (hi[free] - lo[free]) * d_lo / (d_lo - d_hi);
          best = std::max(best, s.margin(m));
        }
      }
      CHECK_THAT(s.max_margin(box), WithinAbs(best, kRounding));
      ++checked;
    }
  }
  CHECK(checked > 100);
}

TEST_CASE("a grasp FC only through five wrenches is the measure-zero disagreement the theory predicts") {
  // Left and right fingers at one height make the antiparallel pair {3n, 4n}
  // collinear (T = 0); the bottom fingers straddle the top one. The five
  // wrenches positively span R^3 but every four of them are at best critical.
  const Problem problem = square_with_two_bottom_fingers();
  const GraspModel model = build_grasp_model(problem);
  const std::vector<Subspace> subspaces = fc_subspaces(model);
  const std::vector<DependentSet> sets = dependent_sets(model);
  const std::vector<double> t{0.5, 1.6, 0.9, 1.2, 0.8};  // x = -0.5, 0.6 below, x = 0.1 above, y = 0.2 both sides
  const ClosureVerdict lp = grasp_verdict(model, t);
  CHECK(lp.closure == Closure::fc);
  CHECK(in_fc_space(subspaces, t, model.length_scale) == Closure::critical);
  CHECK(classify(model, sets, t, lp.closure, Closure::critical) == Disagreement::steinitz);
  // Off the concurrency, the grasp is FC through four wrenches again.
  std::vector<double> moved = t;
  moved[3] += 1e-3;
  CHECK(in_fc_space(subspaces, moved, model.length_scale) == Closure::fc);
  CHECK(grasp_verdict(model, moved).closure == Closure::fc);
}

TEST_CASE("membership in the subspaces equals the exact test on random grasps up to measure zero") {
  // >= 1e5 grasps against the LP in total: random convex and non-convex
  // polygons, frictionless N = 4..10 and friction N = 2..8, forced degenerate
  // directions, and grasps put on a concurrency on purpose.
  Rng rng(8);
  const int problems = cases(300), grasps = 50;
  auto family = [&](const char* name, auto make, bool on_concurrency) {
    Tally tally;
    for (int n = 0; n < problems; ++n) compare(make(n), grasps, rng, on_concurrency, tally);
    report(name, tally);
    CHECK(tally.fc > tally.grasps / 20);  // the comparison is not all "not FC"
    return tally;
  };
  std::uniform_real_distribution<double> mu(0.1, 1.2);
  auto frictionless = [&](bool convex) {
    return [&, convex](int n) {
      return random_problem(rng, {4 + static_cast<std::size_t>(n % 7), 0.0, convex, 3, 8, false, n % 4 == 0});
    };
  };
  auto with_friction = [&](bool convex) {
    return [&, convex](int n) {
      return random_problem(rng, {2 + static_cast<std::size_t>(n % 7), mu(rng), convex, 3, 8, false, n % 4 == 0});
    };
  };
  auto degenerate = [&](bool friction) {
    return [&, friction](int n) {
      return degenerate_problem(rng, friction ? 2 + n % 7 : 4 + n % 7, friction);
    };
  };
  family("frictionless, convex, N = 4..10", frictionless(true), false);
  family("frictionless, non-convex, N = 4..10", frictionless(false), false);
  family("friction, convex, N = 2..8", with_friction(true), false);
  family("friction, non-convex, N = 2..8", with_friction(false), false);
  family("degenerate directions, frictionless", degenerate(false), false);
  family("degenerate directions, friction", degenerate(true), false);
  family("degenerate directions on a concurrency, frictionless", degenerate(false), true);
  family("degenerate directions on a concurrency, friction", degenerate(true), true);
}

TEST_CASE("the paper's step 2 read with open cones and h and k Limited misses FC grasps of positive measure") {
  // Read literally, step 2 keeps f_i strictly inside (-f_h, -f_k): only the
  // subspaces whose h and k are both Limited. Friction fingers on a square
  // (the l forces of opposite edges are antiparallel) lose FC grasps then.
  const Problem problem = from_json(R"({"polygon": [[-1,-1],[1,-1],[1,1],[-1,1]], "friction": 0.4,
    "fingers": [{"edge": 0}, {"edge": 1}, {"edge": 2}]})");
  const GraspModel model = build_grasp_model(problem);
  std::vector<Subspace> literal;
  for (const Subspace& s : fc_subspaces(model))
    if (s.ranges[0] == RangeType::limited && s.ranges[1] == RangeType::limited) literal.push_back(s);
  Rng rng(9);
  int fc = 0, lost = 0;
  for (int g = 0; g < 2000; ++g) {
    const std::vector<double> t = random_grasp(rng, problem);
    if (grasp_verdict(model, t).closure != Closure::fc) continue;
    ++fc;
    lost += in_fc_space(literal, t, model.length_scale) != Closure::fc;
  }
  CHECK(lost > fc / 20);
  // And the square pinwheel, FC on whole boxes, has no such subspace at all.
  for (const Subspace& s : fc_subspaces(build_grasp_model(square_pinwheel())))
    CHECK(s.ranges[0] == RangeType::infinite);
}

TEST_CASE("fcregions subspaces prints a table or JSON with one object per subspace") {
  const CliRun table = run_cli("subspaces " + shipped_problem("square-pinwheel.json"));
  CHECK(table.status == 0);
  CHECK(table.out.find("2 convex FC-subspaces") != std::string::npos);
  CHECK(table.out.find("0n  2n  1n  3n") != std::string::npos);
  CHECK(table.out.find("I I I I") != std::string::npos);
  CHECK(table.out.find("sigma < 0, epsilon > 0") != std::string::npos);

  const CliRun json = run_cli("subspaces --json " + shipped_problem("square-pinwheel.json"));
  CHECK(json.status == 0);
  const auto j = nlohmann::json::parse(json.out);
  REQUIRE(j.at("subspaces").size() == 2);
  CHECK(j["subspaces"][0]["forces"] == nlohmann::json{"0n", "2n", "1n", "3n"});
  CHECK(j["subspaces"][0]["ranges"][0] == "infinite");
  CHECK(j["subspaces"][1]["sign"] == -1);
}

TEST_CASE("fcregions subspaces gives an empty list and status 1 when the problem admits no FC grasp") {
  for (const char* name : {"triangle-three-frictionless.json", "workspace-misses-edge.json"}) {
    const CliRun run = run_cli("subspaces --json " + shipped_problem(name));
    CHECK(run.status == 1);
    CHECK(nlohmann::json::parse(run.out) == nlohmann::json{{"subspaces", nlohmann::json::array()}});
  }
}
