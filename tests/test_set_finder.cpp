// The sets found on demand (model/set_finder.hpp, docs/theory.md section 12)
// against the enumeration of every set (dependent_rows): the same count;
// the same set, rows to the bit, for given members; and at a grasp, for
// both senses and floors from the critical band to the best sets' values,
// exactly the sets whose row reaches the floor, in the same order, with
// the same rows; and the cursor (set_cursor.hpp), every set in order, rows
// to the bit. On random, degenerate (regular polygons, mu = tan(pi / n),
// fingers sharing edges) and tilted-square problems on both sides of
// tol::kAngle, and on the benchmark instances up to 64 fingers, at random
// grasps, near-critical ones and the corners of global's regions.

#include <catch2/catch.hpp>
#include <cstring>
#include <filesystem>
#include <limits>

#include "fcregions/closure.hpp"
#include "fcregions/solve.hpp"
#include "model/dependent_sets.hpp"
#include "model/set_cursor.hpp"
#include "model/set_finder.hpp"
#include "model/set_numbers.hpp"
#include "model/side_table.hpp"
#include "support/random_problems.hpp"
#include "support/run_cli.hpp"

using namespace fcregions;
using namespace fcregions::test;

namespace {

constexpr std::size_t kNoLimit = std::numeric_limits<std::size_t>::max();

bool same_bits(const TorqueRow& a, const TorqueRow& b) {
  return std::memcmp(&a.constant, &b.constant, sizeof a.constant) == 0 &&
         std::memcmp(a.coef.data(), b.coef.data(), sizeof a.coef) == 0 && a.finger == b.finger;
}

bool same_members(const SetMembers& a, const SetMembers& b) {
  return a.count == b.count && std::equal(a.begin(), a.end(), b.begin());
}

struct Tally {
  int asked = 0, answered = 0;
};

// reaching(t, sign, floor) is the full list cut to the rows that reach floor.
void check_reaching(const SetFinder& finder, const DependentRows& all, const std::vector<double>& t, double sign,
                    double floor, Tally& tally) {
  ++tally.asked;
  const std::optional<DependentRows> found = finder.reaching(t, sign, floor, kNoLimit);
  if (!found) return;
  ++tally.answered;
  std::size_t next = 0;
  for (std::size_t k = 0; k < all.members.size(); ++k) {
    if (!(sign * all.torque[k].at(t) >= floor)) continue;
    REQUIRE(next < found->members.size());
    REQUIRE(same_members(found->members[next], all.members[k]));
    REQUIRE(same_bits(found->torque[next], all.torque[k]));
    REQUIRE(same_bits(found->cone[next], all.cone[k]));
    ++next;
  }
  REQUIRE(next == found->members.size());
}

// Floors at t: the critical band below 0, 0, and the values of the best,
// the 10th and the 200th set (so that the answer is a few sets, or many).
std::vector<double> floors_at(const DependentRows& all, const std::vector<double>& t, double sign, double band) {
  std::vector<double> values;
  for (const TorqueRow& row : all.torque) values.push_back(sign * row.at(t));
  std::sort(values.begin(), values.end(), std::greater<double>());
  std::vector<double> floors{-band, 0.0};
  for (std::size_t k : {0, 9, 199})
    if (k < values.size()) floors.push_back(values[k]);
  return floors;
}

void check_finder(const Problem& p, Rng& rng, const std::vector<std::vector<double>>& extra_grasps, Tally& tally) {
  INFO(problem_text(p));
  const GraspModel model = build_grasp_model(p);
  const DependentRows all = dependent_rows(model);
  const SetFinder finder(model);
  REQUIRE(finder.count() == all.members.size());
  {
    // The cursor gives every set in order, its rows to the bit.
    const SideTable sides(model.primitives);
    SetCursor cursor(model, sides);
    for (std::size_t k = 0; k < all.members.size(); ++k) {
      const std::optional<SetRow> row = cursor.next();
      REQUIRE(row);
      REQUIRE(same_members(row->members, all.members[k]));
      REQUIRE(same_bits(row->torque, all.torque[k]));
      REQUIRE(same_bits(row->cone, all.cone[k]));
    }
    REQUIRE_FALSE(cursor.next());
    CHECK(cursor.made() == all.members.size());
  }
  const std::size_t step = std::max<std::size_t>(1, all.members.size() / 300);
  for (std::size_t k = 0; k < all.members.size(); k += step) {
    const std::optional<SetRow> row = finder.set(all.members[k].begin(), all.members[k].count);
    REQUIRE(row);
    CHECK(same_members(row->members, all.members[k]));
    CHECK(same_bits(row->torque, all.torque[k]));
    CHECK(same_bits(row->cone, all.cone[k]));
  }
  if (forces_span_plane(model) != Closure::fc) return;
  for (std::size_t i = 0; i < p.fingers.size(); ++i)
    if (!p.allowed(i)) return;
  std::vector<std::vector<double>> grasps = extra_grasps;
  for (int g = 0; g < 3; ++g) grasps.push_back(random_grasp(rng, p));
  grasps.push_back(grasp_near_critical(rng, p, model, 0.0));
  const double band = tol::kMargin * model.length_scale;
  for (const std::vector<double>& t : grasps) {
    INFO(describe(p, t));
    for (double sign : {1.0, -1.0})
      for (double floor : floors_at(all, t, sign, band)) check_reaching(finder, all, t, sign, floor, tally);
  }
}

}  // namespace

TEST_CASE("the sets found on demand are the enumeration's, counted, by members and at a grasp", "[sets]") {
  Rng rng(7301);
  Tally tally;
  for (int k = 0; k < cases(60); ++k) check_finder(sweep_problem(rng, k), rng, {}, tally);
  for (int k = 0; k < cases(30); ++k) check_finder(degenerate_problem(rng, 2 + k % 6, k % 2 == 1), rng, {}, tally);
  // More than 64 forces: the bit rows span several words.
  for (std::size_t n : {33, 40, 50}) {
    std::vector<Finger> fingers;
    for (std::size_t e = 0; e < n; ++e) fingers.push_back(Finger{e, {}, {}, {}, {}});
    check_finder(Problem{"regular", Polygon(regular_polygon(n, 0.1)), Vec2(0.01, -0.02), 0.05, fingers, 0.0,
                         std::nullopt},
                 rng, {}, tally);
  }
  // Across tol::kAngle: the pair of the tilted side is antiparallel below
  // it, inside triples above it, and within kSideSlack of it the count
  // decides the triples by their sines.
  for (double eps : {0.0, 1e-14, 9.9e-13, 9.99e-13, 1e-12, 1.001e-12, 1.01e-12, 3e-12, 1e-8})
    for (double mu : {0.0, 0.3})
      check_finder(Problem{"tilted-square", Polygon({{0, 0}, {1, 0}, {1 + eps, 1}, {0, 1}}), Vec2(0.5, 0.5), mu,
                           {Finger{1, {}, {}, {}, {}}, Finger{3, {}, {}, {}, {}}, Finger{0, {}, {}, {}, {}}},
                           0.0, std::nullopt},
                   rng, {}, tally);
  // Many parallel forces, where the count's sides of 0 come in classes:
  // up to ten fingers on one edge of a square (classes of equal forces,
  // every three of them a triangle of sides 0), those on the opposite edge
  // antiparallel to them, 40 fingers (80 forces with friction: two words a
  // bit row), and tilted by eps around kAngle.
  for (double eps : {0.0, 1e-12, 1.001e-12, 1e-6})
    for (double mu : {0.0, 0.2})
      for (std::size_t per_edge : {3, 4, 10}) {
        std::vector<Finger> fingers;
        for (std::size_t e = 0; e < 4; ++e)
          for (std::size_t k = 0; k < (e == 1 ? 1 : per_edge); ++k) fingers.push_back(Finger{e, {}, {}, {}, {}});
        check_finder(Problem{"parallel-square", Polygon({{0, 0}, {1, 0}, {1 + eps, 1}, {0, 1}}), Vec2(0.5, 0.5), mu,
                             fingers, 0.0, std::nullopt},
                     rng, {}, tally);
      }
  INFO("asked " << tally.asked << ", answered " << tally.answered);
  CHECK(tally.answered >= tally.asked * 9 / 10);
}

// set_row_of, and the enumeration's pair numbers, run in copies for FMA
// processors where the machine has FMA (base/fma_clones.hpp). This file is
// built for the baseline x86-64, so here std::fma is libm's: the same
// operations inline give the rows the copies must give, to the bit.
TEST_CASE("the sets' FMA copies give the rows of the baseline code", "[sets]") {
  Rng rng(7303);
  std::vector<Problem> problems;
  for (int k = 0; k < cases(60); ++k)
    problems.push_back(k % 3 == 0 ? degenerate_problem(rng, 2 + k % 6, k % 2 == 1) : sweep_problem(rng, k));
  for (const char* name : {"star-mu0.02-N16", "nearregular-mu0.01-N16", "alternate-mu0-N32"})
    problems.push_back(load_problem(source_dir() + "/problems/bench/" + name + ".json"));
  std::size_t triples = 0;
  for (const Problem& p : problems) {
    INFO(problem_text(p));
    const GraspModel model = build_grasp_model(p);
    const DependentRows all = dependent_rows(model);
    const std::vector<Primitive>& prims = model.primitives;
    for (std::size_t s = 0; s < all.members.size(); ++s) {
      const SetMembers& m = all.members[s];
      if (m.count != 3) continue;
      const std::size_t a = m.index[0], b = m.index[1], c = m.index[2];
      const PairNumber cycle[3] = {pair_number(prims[b], prims[c]), pair_number(prims[c], prims[a]),
                                   pair_number(prims[a], prims[b])};
      const PairNumber* const numbers[3] = {&cycle[0], &cycle[1], &cycle[2]};
      double weights[3], cone_w[3];
      REQUIRE(triple_weights(numbers, weights, cone_w));
      const std::size_t members[3] = {a, b, c};
      TorqueRow torque, cone;
      set_rows(model, members, 3, weights, cone_w, torque, cone);
      CHECK(same_bits(torque, all.torque[s]));
      CHECK(same_bits(cone, all.cone[s]));
      const std::optional<SetRow> row = set_row_of(model, m.begin(), 3);
      REQUIRE(row);
      CHECK(same_bits(row->torque, torque));
      CHECK(same_bits(row->cone, cone));
      ++triples;
    }
  }
  CHECK(triples > 3000);
}

TEST_CASE("the sets found on demand are the enumeration's at the corners of global's regions", "[sets]") {
  namespace fs = std::filesystem;
  Rng rng(7302);
  Tally tally;
  const auto corners = [](const Problem& p, const Result& r) {
    std::vector<double> low, high;
    const int o = build_grasp_model(p).orientation;
    for (const Region& g : r.regions) {
      low.push_back(o > 0 ? g.s.lo : g.s.hi);
      high.push_back(o > 0 ? g.s.hi : g.s.lo);
    }
    return std::vector<std::vector<double>>{low, high};
  };
  for (int k = 0; k < cases(60); ++k) {
    const Problem p = k % 2 == 0 ? sweep_problem(rng, k) : degenerate_problem(rng, 2 + k % 5, k % 4 != 1);
    const Result r = solve(p, Method::global);
    if (r.status == Status::found) check_finder(p, rng, corners(p, r), tally);
  }
  int instances = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(source_dir()) / "problems" / "bench")) {
    if (entry.path().extension() != ".json" || entry.path().filename().string().rfind("object-", 0) == 0) continue;
    const Problem p = load_problem(entry.path().string());
    INFO(entry.path().filename().string());
    const Result r = solve(p, Method::global);
    REQUIRE(r.status == Status::found);
    check_finder(p, rng, corners(p, r), tally);
    ++instances;
  }
  CHECK(instances >= 20);
  INFO("asked " << tally.asked << ", answered " << tally.answered);
  CHECK(tally.answered >= tally.asked * 9 / 10);
}
