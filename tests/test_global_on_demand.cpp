// global with its sets found on demand (OnDemandOrder, ClosureModel::reaching;
// docs/theory.md section 12) against global reading every set (the same
// search on a ClosureModel whose rows() were made first, which makes both
// take the full read): the same optimum, box and bounding sets to the bit,
// the same statistics (the pairs visited are the same pairs, in the same
// order), and the same grown regions. On random problems from 12 fingers
// with friction and 24 without (24 primitive forces, from which global finds
// sets on demand), convex
// and star-shaped, with shared edges, min_gap and kinematic limits, on
// regular polygons (ties everywhere, mu = tan(pi / n)) and on the bench
// instances from 24 primitive forces.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <filesystem>

#include "base/tolerance.hpp"
#include "closure/closure_model.hpp"
#include "global/bound_order.hpp"
#include "global/global.hpp"
#include "global/pair_lp.hpp"
#include "global/set_table.hpp"
#include "subspaces/box_lp.hpp"
#include "subspaces/grow.hpp"
#include "support/random_problems.hpp"
#include "support/run_cli.hpp"

using namespace fcregions;
using namespace fcregions::test;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool same_row(const TorqueRow& a, const TorqueRow& b) {
  return same_bits(a.constant, b.constant) && std::memcmp(a.coef.data(), b.coef.data(), sizeof a.coef) == 0 &&
         a.finger == b.finger;
}

bool same_set(const SetRow& a, const SetRow& b) {
  return a.members.count == b.members.count && std::equal(a.members.begin(), a.members.end(), b.members.begin()) &&
         same_row(a.torque, b.torque) && same_row(a.cone, b.cone);
}

void require_same_boxes(const std::vector<Interval>& a, const std::vector<Interval>& b) {
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    CAPTURE(i);
    CHECK(same_bits(a[i].lo, b[i].lo));
    CHECK(same_bits(a[i].hi, b[i].hi));
  }
}

// Whether global found its sets on demand: the rows were never all made.
struct Outcome {
  bool on_demand = false;
  bool found = false;
};

Outcome check_same_search(const Problem& p) {
  INFO(problem_text(p));
  std::vector<Interval> allowed;
  for (std::size_t i = 0; i < p.fingers.size(); ++i) {
    const std::optional<Interval> a = p.allowed(i);
    if (!a) return {};
    allowed.push_back(*a);
  }
  const GraspModel model = build_grasp_model(p);
  const ClosureModel fresh(model), every(model);
  const std::size_t count = every.rows().members.size();  // every set made: global reads them all
  const std::optional<GlobalOptimum> a = global_optimum(p, fresh, allowed);
  Outcome out;
  out.on_demand = !fresh.has_rows();
  const std::optional<GlobalOptimum> b = global_optimum(p, every, allowed);
  REQUIRE(a.has_value() == b.has_value());
  if (!a) return out;
  out.found = true;
  CHECK(same_bits(a->best.length, b->best.length));
  require_same_boxes(a->best.box, b->best.box);
  CHECK(a->best.by_simplex == b->best.by_simplex);
  CHECK(same_set(a->ccw_set, b->ccw_set));
  CHECK(same_set(a->cw_set, b->cw_set));
  CHECK(a->stats.sets == count);
  CHECK(b->stats.sets == count);
  CHECK(a->stats.pairs_solved == b->stats.pairs_solved);
  CHECK(a->stats.simplex_solves == b->stats.simplex_solves);
  CHECK(a->stats.edge_orders == b->stats.edge_orders);
  // Growing from the corners' sets found on demand, or from every set.
  const ClosureModel fresh_again(model);
  require_same_boxes(grow_regions(p, fresh_again, a->best.box), grow_regions(p, every, b->best.box));
  // Counted without the rows, or read from them: the same number.
  CHECK(ClosureModel(model).set_count() == count);
  return out;
}

}  // namespace

TEST_CASE("global finds the same optimum, sets and statistics on demand as from every set", "[global]") {
  Rng rng(6401);
  int on_demand = 0, found = 0, asked = 0;
  for (int k = 0; k < sample_cases(24); ++k) {
    RandomProblemOptions o;
    const bool friction = k % 3 != 2;
    o.fingers = friction ? 12 + 5 * static_cast<std::size_t>(k % 5) : 24 + 20 * static_cast<std::size_t>(k % 3);
    o.friction = friction ? 0.01 + 0.05 * (k % 4) : 0.0;
    o.convex = k % 2 == 0;
    o.min_vertices = o.fingers;
    o.max_vertices = o.fingers + 8;
    o.kinematic_limits = k % 4 == 1;
    o.shared_edges = k % 6 == 3;
    const Outcome r = check_same_search(random_problem(rng, o));
    ++asked;
    on_demand += r.on_demand;
    found += r.found;
  }
  // Jittered regular polygons, a finger with little friction on every
  // edge: the family where few sets reach the optimum's bounds.
  for (int k = 0; k < sample_cases(8); ++k) {
    const std::size_t n = 12 + static_cast<std::size_t>(k % 4) * 16;
    std::uniform_real_distribution<double> shake(-0.1 / n, 0.1 / n);  // 1.6 % of an edge
    std::vector<Vec2> v = regular_polygon(n, 0.37 * k);
    for (Vec2& x : v) x += Vec2(shake(rng), shake(rng));
    std::vector<Finger> f;
    for (std::size_t e = 0; e < n; ++e) f.push_back(Finger{e, {}, {}, {}, {}});
    Polygon poly(v);
    const Vec2 com = poly.centroid();
    const Outcome r = check_same_search(Problem{"near-regular", std::move(poly), com, 0.01 + 0.02 * (k % 3), f,
                                                k % 4 == 3 ? 0.01 : 0.0, std::nullopt});
    ++asked;
    on_demand += r.on_demand;
    found += r.found;
  }
  // Regular polygons: equal bounds everywhere (ties broken by the sets'
  // order), antiparallel forces, and mu = tan(pi / n).
  for (std::size_t n : {24, 40, 64, 66, 72}) {
    std::vector<Finger> fingers;
    for (std::size_t e = 0; e < n; e += 2) fingers.push_back(Finger{e, {}, {}, {}, {}});
    for (double mu : {0.0, std::tan(3.14159265358979323846 / n), 0.05}) {
      std::vector<Finger> f = fingers;
      if (mu == 0.0)
        for (std::size_t e = 1; e < n; e += 2) f.push_back(Finger{e, {}, {}, {}, {}});
      const Outcome r = check_same_search(
          Problem{"regular", Polygon(regular_polygon(n, 0.1)), Vec2(0.003, -0.002), mu, f, 0.0, std::nullopt});
      ++asked;
      on_demand += r.on_demand;
      found += r.found;
    }
  }
  INFO("asked " << asked << ", found " << found << ", on demand " << on_demand);
  CHECK(found >= asked / 2);
  CHECK(on_demand >= sample_cases(8) / 2);
}

TEST_CASE("global finds the same optimum on demand on the bench instances from 24 primitive forces", "[global]") {
  namespace fs = std::filesystem;
  int instances = 0, on_demand = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(source_dir()) / "problems" / "bench")) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() != ".json" || name.rfind("object-", 0) == 0) continue;
    const Problem p = load_problem(entry.path().string());
    if (build_grasp_model(p).primitives.size() < 24) continue;
    INFO(name);
    const Outcome r = check_same_search(p);
    CHECK(r.found);
    on_demand += r.on_demand;
    ++instances;
  }
  CHECK(instances >= 12);
  // 9 of the 12: nearregular-mu0.01 at N = 12 to 64 (at 16 its second band
  // is narrowed until the surface is selective for it: 8 without),
  // star-mu0.02 at 16 to 64 and two of the frictionless.
  CHECK(on_demand >= 9);
}

namespace {

// Problem p's allowed intervals and its first order of the shared-edge fingers.
std::vector<Interval> allowed_of(const Problem& p) {
  std::vector<Interval> allowed;
  for (std::size_t i = 0; i < p.fingers.size(); ++i) allowed.push_back(*p.allowed(i));
  return allowed;
}

EdgeOrder first_order(const Problem& p) {
  std::vector<std::size_t> edges;
  for (const Finger& f : p.fingers) edges.push_back(f.edge);
  return same_edge_orders(edges).front();
}

// One order's sequence (bound bits, set key) from every set read
// (BoundOrder) and found on demand band by band (OnDemandOrder), from one
// floor; false when the surface declines the first band (the search would
// read every set then).
bool same_sequence(const Problem& p, bool ccw, double floor) {
  const std::vector<Interval> allowed = allowed_of(p);
  const EdgeOrder order = first_order(p);
  const GraspModel model = build_grasp_model(p);
  const ClosureModel every(model), fresh(model);
  const DependentRows& rows = every.rows();
  const PairLp full_lp(every, rows, allowed, order, p.min_gap);
  auto orders = BoundOrder::of(full_lp, rows.members.size(), floor);
  BoundOrder& full = ccw ? orders.first : orders.second;
  SetTable table;
  const PairLp lp(fresh, table.rows(), allowed, order, p.min_gap);
  OnDemandOrder bands(fresh, lp, table, ccw, floor);
  if (!bands.start(floor)) return false;
  for (std::size_t k = 0;; ++k) {
    CAPTURE(k);
    const std::optional<Candidate> want = full.at(k), got = bands.at(k, floor);
    REQUIRE(want.has_value() == got.has_value());
    if (!want) break;
    REQUIRE(same_bits(want->bound, got->bound));
    REQUIRE(set_key(rows.members[want->set]) == table.key(got->set));
  }
  return true;
}

}  // namespace

// Floors from an ulp below the largest bound down to a thousandth of it:
// where the first band is a few ulps wide, where a band the surface is not
// selective for is narrowed, and where the last band reaches the floor (the
// narrowing had looped on these before it left the last band alone and
// kept the bands' reach; the four random problems with shared edges and
// reach limits are ones it hung on).
TEST_CASE("the bands give the full order's sequence from floors near and far below the largest bound", "[global]") {
  namespace fs = std::filesystem;
  std::vector<Problem> problems;
  for (const char* name : {"nearregular-mu0.01-N16", "nearregular-mu0.01-N32", "star-mu0.02-N16"})
    problems.push_back(load_problem((fs::path(source_dir()) / "problems" / "bench" / (std::string(name) + ".json")).string()));
  for (const auto& entry : fs::directory_iterator(fs::path(source_dir()) / "tests" / "fixtures" / "bands"))
    problems.push_back(load_problem(entry.path().string()));
  int compared = 0;
  for (const Problem& p : problems) {
    INFO(p.name);
    const GraspModel model = build_grasp_model(p);
    const ClosureModel every(model);
    const PairLp lp(every, every.rows(), allowed_of(p), first_order(p), p.min_gap);
    for (bool ccw : {true, false}) {
      auto orders = BoundOrder::of(lp, every.rows().members.size(), 0.0);
      const std::optional<Candidate> first = (ccw ? orders.first : orders.second).at(0);
      REQUIRE(first.has_value());
      const double top = first->bound, ulp = std::nextafter(top, 2 * top) - top;
      std::vector<double> floors;
      for (int k : {1, 3, 16, 31, 64, 1000}) floors.push_back(top - k * ulp);
      for (double f : {0.99, 0.9, 0.5, 0.05, 1e-3}) floors.push_back(top * f);
      for (double floor : floors) {
        CAPTURE(ccw, floor, top);
        compared += same_sequence(p, ccw, floor);
      }
    }
  }
  CHECK(compared >= 40);
}

// BoundOrder's sequence is that of every candidate sorted by the total
// order (bound, then set index): the best picked through a buffer cut back
// at twice kPopsBeforeSort, popped from a heap, then the rest sorted by
// radix. On instances with thousands of sets tied within rounding
// (alternate-mu0) and with few ties, from the floor 0 and from one that
// leaves fewer sets than the buffer holds.
TEST_CASE("the bound order is every candidate sorted", "[global]") {
  namespace fs = std::filesystem;
  for (const char* name : {"alternate-mu0-N32", "alternate-mu0-N64", "nearregular-mu0.01-N16", "star-mu0.02-N32"}) {
    INFO(name);
    const Problem p = load_problem((fs::path(source_dir()) / "problems" / "bench" / (std::string(name) + ".json")).string());
    const GraspModel model = build_grasp_model(p);
    const ClosureModel every(model);
    const std::size_t count = every.rows().members.size();
    const PairLp lp(every, every.rows(), allowed_of(p), first_order(p), p.min_gap);
    for (bool ccw : {true, false}) {
      std::vector<Candidate> all;
      for (std::size_t k = 0; k < count; ++k) all.push_back({k, ccw ? lp.ccw_bound(k) : lp.cw_bound(k)});
      std::sort(all.begin(), all.end(), [](const Candidate& a, const Candidate& b) {
        return a.bound > b.bound || (a.bound == b.bound && a.set < b.set);
      });
      // Floors that leave every set, and about 256 (kPopsBeforeSort: the
      // heap's size, each side of it), 300, and 512 (the buffer's) above them.
      REQUIRE_FALSE(all.empty());
      std::vector<double> floors{0.0};
      for (std::size_t at : {255, 256, 257, 300, 511, 512, 513})
        floors.push_back(all[std::min<std::size_t>(all.size() - 1, at)].bound);
      for (double floor : floors) {
        CAPTURE(ccw, floor);
        auto orders = BoundOrder::of(lp, count, floor);
        BoundOrder& order = ccw ? orders.first : orders.second;
        std::size_t k = 0;
        for (; k < all.size() && all[k].bound > floor; ++k) {
          const std::optional<Candidate> got = order.at(k);
          REQUIRE(got);
          REQUIRE(got->set == all[k].set);
          REQUIRE(same_bits(got->bound, all[k].bound));
        }
        CHECK_FALSE(order.at(k));
        if (floor == 0.0) CHECK(k > 2 * 256);  // past the buffer (twice kPopsBeforeSort)
      }
    }
  }
}

TEST_CASE("alternate-mu0's bounds are all half an edge, apart by rounding only: no band of them is selective",
          "[global]") {
  // docs/theory.md section 12.1: on a regular 2N-gon without friction, the
  // centre of mass at the centre and fingers on alternate edges, a finger's
  // torque is t_i - s/2 (s the edge's length) in the frame, so every set's
  // T_v(hi - z) is s/2 - z and both its bounds are s/2 in exact arithmetic.
  // The computed ones differ only by the input's rounding, far below the
  // surface's allowance, so global's first band declines (every set read):
  // what makes this family cost every set, however few pairs it solves.
  namespace fs = std::filesystem;
  for (const char* name : {"alternate-mu0-N32", "alternate-mu0-N64"}) {
    INFO(name);
    const Problem p = load_problem((fs::path(source_dir()) / "problems" / "bench" / (std::string(name) + ".json")).string());
    const double s = p.polygon.edge(p.fingers[0].edge).length;
    const GraspModel model = build_grasp_model(p);
    const ClosureModel every(model), fresh(model);
    const DependentRows& rows = every.rows();
    const PairLp lp(every, rows, allowed_of(p), first_order(p), p.min_gap);
    double lowest = INFINITY, highest = -INFINITY;
    for (std::size_t k = 0; k < rows.members.size(); ++k) {
      double ccw, cw;
      lp.bounds(k, ccw, cw);
      lowest = std::min({lowest, ccw, cw});
      highest = std::max({highest, ccw, cw});
    }
    CAPTURE(rows.members.size(), lowest, highest, s / 2);
    CHECK(std::abs(lowest - s / 2) < 1e-12 * s);  // the input has 15 decimals
    CHECK(std::abs(highest - s / 2) < 1e-12 * s);
    CHECK(highest > lowest);  // not tied as computed: the answer to the bit reads each
    SetTable table;
    const PairLp table_lp(fresh, table.rows(), allowed_of(p), first_order(p), p.min_gap);
    const double floor = tol::kRegion * model.length_scale;
    OnDemandOrder ccw(fresh, table_lp, table, true, floor), cw(fresh, table_lp, table, false, floor);
    CHECK_FALSE((ccw.start(floor) && cw.start(floor)));
    CHECK_FALSE(fresh.has_rows());  // declined without making a set
  }
}
