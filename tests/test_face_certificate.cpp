// The certificate of regions on faces (faces/face_certificate.hpp) asked
// directly, on boxes where every piece but the first is what fails: a
// square's face over a corner (closed forms, both vertex orders), the
// 256-gon's regions pushed past their ends, the worst quality and the
// threshold over every combination, a distance minimum met on one piece
// only, and random faces against an enumeration of pieces written in
// tests/support (the LP certificate on each combination's edge problem).
// Through `solve` the growth hides a certificate that skips pieces (the
// regions it grows are checked, the wrong boxes it refuses are not seen).

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "faces/face_certificate.hpp"
#include "fcregions/closure.hpp"
#include "fcregions/solve.hpp"
#include "quality/quality.hpp"
#include "support/face_checks.hpp"
#include "support/random_problems.hpp"

using namespace fcregions;
using namespace fcregions::test;

namespace {

const FaceCheckLevel kLevels[] = {FaceCheckLevel::corners, FaceCheckLevel::full};

// The square [-1, 1]^2, counter-clockwise (edge 1 the right side, s = y + 1;
// edge 2 the top, s = 1 - x; edge 3 the left, s = 1 - y) or clockwise (edge
// 0 the left, s = y + 1; edge 2 the right, s = 1 - y; edge 3 the bottom,
// s = 1 - x). Finger 0 on the face of the right side and the edge after it
// (the top, or the bottom when clockwise), from the right side's first
// vertex; finger 1 on the left side.
Problem square_corner(bool clockwise, double mu) {
  const Polygon ccw({{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}), cw({{-1, -1}, {-1, 1}, {1, 1}, {1, -1}});
  const std::vector<Finger> fingers =
      clockwise ? std::vector<Finger>{on_face(2, 3), Finger{0, {}, {}, {}, {}}}
                : std::vector<Finger>{on_face(1, 2), Finger{3, {}, {}, {}, {}}};
  return Problem{clockwise ? "square-cw" : "square-ccw", clockwise ? cw : ccw, Vec2(0, 0), mu, fingers, 0.0,
                 std::nullopt};
}

// The regions of square_corner: finger 1 at y in [0.3, 0.5] (mirrored to
// [-0.5, -0.3] when clockwise), finger 0 from y = 0.3 (-0.3) to the corner,
// `beyond` further along the next edge.
std::vector<Interval> corner_box(double beyond) { return {{1.3, 2.0 + beyond}, {0.5, 0.7}}; }

// The failing grasp of a check, in the faces' arc length.
std::vector<double> grasp_on_faces(const Problem& p, const FaceCheck& check) {
  std::vector<double> out;
  for (std::size_t i = 0; i < check.combination.size(); ++i) {
    const Walk w = walk(p, i);
    std::size_t k = 0;
    while (w.edges[k] != check.combination[i].edge) ++k;
    out.push_back(w.starts[k] + check.grasp[i]);
  }
  return out;
}

// A failure of the box by `check`: not independent, its grasp not FC by
// the reference test on the combination's edges.
void require_refuted(const Problem& p, const FaceCheck& check) {
  CAPTURE(check.reason);
  REQUIRE(!check.independent);
  CHECK(check.failure == "not_independent");
  REQUIRE(check.combination.size() == p.fingers.size());
  REQUIRE(check.grasp.size() == p.fingers.size());
  std::vector<std::size_t> edges;
  for (const FacePiece& piece : check.combination) edges.push_back(piece.edge);
  CHECK(reference_margin_on_edges(p, edges, check.grasp) <= 1e-12);
}

// Two facing friction fingers on the square hold iff |y0 - y1| < mu w
// (w = 2): with mu = 0.5 finger 0 may run up to y = 1.3 against finger 1's
// y >= 0.3, so the corner (y = 1) is what ends it. On the next edge its
// force points along -y (+y when clockwise), and a segment from there to
// the left side meets that normal at atan(1.7 / 0.7) = 68 degrees or more,
// outside the cone of atan(0.5) = 27: no grasp there holds with finger 1.
void check_corner(bool clockwise) {
  const Problem p = square_corner(clockwise, 0.5);
  INFO(problem_text(p));
  for (const FaceCheckLevel level : kLevels) {
    const FaceCheck up_to = check_face_regions(p, corner_box(0.0), level, 0.0);
    CHECK(up_to.independent);
    CHECK(up_to.combinations == 1);
    CHECK(lp_on_every_combination(p, corner_box(0.0)).independent);
    for (const double beyond : {1e-6, 0.01, 0.3}) {
      CAPTURE(beyond);
      const FaceCheck past = check_face_regions(p, corner_box(beyond), level, 0.0);
      require_refuted(p, past);
      CHECK(past.combinations == 2);  // the right side's piece passes, the next edge's fails
      CHECK(past.combination[0].edge == (clockwise ? 3u : 2u));
      CHECK(!lp_on_every_combination(p, corner_box(beyond)).independent);
    }
  }
}

// Global's regions on the 256-gon's faces about angles 0 and pi (grown: they
// touch critical grasps), and their middle halves (worst quality > 0).
const Problem& disk_faces() {
  static const Problem p = disk_problem({on_face(236, 19), on_face(108, 147)});
  return p;
}
const std::vector<Interval>& disk_box() {
  static const std::vector<Interval> box = [] {
    const Result r = solve(disk_faces(), Method::global);
    REQUIRE(r.status == Status::found);
    std::vector<Interval> b;
    for (const Region& g : r.regions) b.push_back(g.s);
    return b;
  }();
  return box;
}
std::vector<Interval> disk_half_box() {
  std::vector<Interval> half;
  for (const Interval& s : disk_box()) half.push_back({s.lo + s.length() / 4, s.hi - s.length() / 4});
  return half;
}

// The box quality of the combination of every finger's first piece.
double first_pieces_quality(const Problem& p, const std::vector<Interval>& box) {
  std::vector<Interval> first;
  for (std::size_t i = 0; i < box.size(); ++i) {
    const auto pieces = pieces_of(p, walk(p, i), box[i]);
    const Walk w = walk(p, i);
    std::size_t k = 0;
    while (w.edges[k] != pieces.front().first) ++k;
    first.push_back({w.starts[k] + pieces.front().second.lo, w.starts[k] + pieces.front().second.hi});
  }
  return worst_combination_quality(p, first);
}

}  // namespace

TEST_CASE("face certificate: a square's face over a corner holds facing fingers up to the corner only") {
  check_corner(false);
}

TEST_CASE("face certificate: the clockwise square's face over a corner holds facing fingers up to the corner only") {
  check_corner(true);
}

// Each region of the disk's grown regions ends where moving it out breaks
// independence (the growth), so each end pushed out over a vertex (a
// piece of its own) fails, on a grasp beyond the old end.
TEST_CASE("face certificate: the 256-gon's regions pushed past either end fail, on a grasp beyond the old end") {
  const Problem& p = disk_faces();
  const double edge = p.polygon.edge(0).length;
  for (std::size_t i = 0; i < 2; ++i)
    for (const bool high : {true, false}) {
      std::vector<Interval> box = disk_box();
      const Interval old = box[i];
      // Out by 1.5 edges, or at the low end (which the regions' place on
      // the face brings within 1.3 edges of its start) by 3/4 of the way.
      if (high) box[i].hi += 1.5 * edge;
      else box[i].lo -= std::min(1.5 * edge, 0.75 * box[i].lo);
      REQUIRE(pieces_of(p, walk(p, i), box[i]).size() > pieces_of(p, walk(p, i), old).size());
      CAPTURE(i, high, box[0].lo, box[0].hi, box[1].lo, box[1].hi);
      CHECK(!lp_on_every_combination(p, box).independent);
      for (const FaceCheckLevel level : kLevels) {
        const FaceCheck check = check_face_regions(p, box, level, 0.0);
        require_refuted(p, check);
        const double at = grasp_on_faces(p, check)[i], slack = 1e-12 * p.length_scale();
        CAPTURE(at, old.lo, old.hi);
        CHECK((high ? at >= old.hi - slack : at <= old.lo + slack));
      }
    }
}

// The worst quality of regions on faces is the least over every
// combination of their pieces (enumerated in tests/support, each combination
// its edge problem's box_quality); on the disk's regions the combination of
// the first pieces is far from it (the test can tell them apart).
TEST_CASE("face certificate: the worst quality of regions on faces is the least over every combination of pieces") {
  const Problem& p = disk_faces();
  const std::vector<Interval> box = disk_half_box();
  const double worst = worst_combination_quality(p, box), first = first_pieces_quality(p, box);
  CAPTURE(worst, first);
  REQUIRE(worst > 0);
  REQUIRE(first > 1.5 * worst);
  const FaceCheck check = check_face_regions(p, box, FaceCheckLevel::full, 0.0);
  REQUIRE(check.independent);
  REQUIRE(check.quality);
  CHECK(std::abs(check.quality->epsilon - worst) <= 1e-12 * worst);
  REQUIRE(check.quality->grasp.size() == 2);
  for (std::size_t i = 0; i < 2; ++i) {
    CHECK(check.quality->grasp[i] >= box[i].lo);
    CHECK(check.quality->grasp[i] <= box[i].hi);
  }
}

// A threshold between the worst combination's quality and the first
// pieces' is missed on a later piece: below_quality, with that piece's
// worst grasp under q; just under the worst it is kept.
TEST_CASE("face certificate: regions on faces that keep a threshold on their first pieces only are below it") {
  const Problem& p = disk_faces();
  const std::vector<Interval> box = disk_half_box();
  const double worst = worst_combination_quality(p, box), first = first_pieces_quality(p, box);
  REQUIRE(first > 1.5 * worst);
  const double q = (worst + first) / 2;
  CAPTURE(worst, first, q);
  for (const FaceCheckLevel level : kLevels) {
    FaceCertifier certifier(p, q);
    const FaceCheck below = certifier.check(box, level);
    CHECK(!below.independent);
    CHECK(below.failure == "below_quality");
    REQUIRE(below.below);
    CHECK(below.below->epsilon < q);
    const FaceCheck kept = check_face_regions(p, box, level, worst * (1 - 1e-6));
    CHECK(kept.independent);
  }
}

// Global's regions on the disk's faces under the threshold that the middle
// halves of its force-closure regions keep: every combination of their
// pieces keeps it (independent enumeration) and holds by the LP
// certificate, and they are about as long as those halves.
TEST_CASE("face certificate: global's regions on faces under a threshold keep it on every combination of pieces") {
  Problem p = disk_faces();
  const std::vector<Interval> half = disk_half_box();
  p.min_quality = worst_combination_quality(p, half);
  const Result r = solve(p, Method::global);
  REQUIRE(r.status == Status::found);
  std::vector<Interval> box;
  for (const Region& g : r.regions) box.push_back(g.s);
  CAPTURE(*p.min_quality, box[0].lo, box[0].hi, box[1].lo, box[1].hi);
  const PiecesVerdict lp = lp_on_every_combination(p, box);
  CHECK(lp.independent);
  CHECK(lp.combinations >= 100);
  CHECK(worst_combination_quality(p, box) >= *p.min_quality * (1 - 1e-12));
  // The growth across vertices is a heuristic (to 1e-7 L per end): near
  // the halves, not above them (measured: 4.5e-8 relative below).
  CHECK(r.min_length() >= 0.9 * std::min(half[0].length(), half[1].length()));
}

// A distance minimum between the fingers is checked on every piece: with
// mu = 5 the square_corner box running 0.3 over the corner holds on both
// pieces (the top piece's segment to the left side meets its normal at
// atan(2 / 0.5) = 76 degrees or less, inside atan 5 = 78.7), the right
// side is 2 or more from the left one, and the top piece comes within
// sqrt(1.7^2 + 0.5^2) = 1.772 of finger 1's region.
TEST_CASE("face certificate: a distance minimum is checked on every piece of a region on a face") {
  Problem p = square_corner(false, 5.0);
  const std::vector<Interval> box = corner_box(0.3);
  REQUIRE(lp_on_every_combination(p, box).independent);
  for (const FaceCheckLevel level : kLevels) CHECK(check_face_regions(p, box, level, 0.0).independent);
  for (const auto& [min, holds] : {std::pair{1.7, true}, std::pair{1.9, false}}) {
    CAPTURE(min);
    p.distances = {{0, 1, min, std::nullopt}};
    for (const FaceCheckLevel level : kLevels) {
      const FaceCheck check = check_face_regions(p, box, level, 0.0);
      CHECK(check.independent == holds);
      if (!holds) CHECK(check.failure == "outside_constraints");
    }
  }
}

// Random faces on convex polygons: global's regions, shrunk or pushed out
// over vertices at random, judged by one certifier (the failing
// combination cached from box to box) as by the enumeration of pieces; the
// boxes whose first pieces alone hold but some later piece fails are
// counted (the test can tell a certificate that skips pieces).
TEST_CASE("face certificate: random boxes on random faces are judged as every combination of their pieces is") {
  Rng rng(2929);
  std::uniform_real_distribution<double> friction(0.3, 0.8), unit(0.0, 1.0);
  // Ten problems at every scale of the cases (0.05 s): the share of boxes
  // failing on a later piece is asserted on all of them.
  const int n_cases = 10;
  int boxes = 0, later = 0, found = 0;
  for (int k = 0; k < n_cases; ++k) {
    const std::size_t n = 40 + rng() % 60;
    const Polygon polygon(random_convex_polygon(rng, n));
    const std::size_t start = rng() % n;
    std::vector<Finger> fingers;
    for (std::size_t i = 0; i < 2; ++i) {
      const std::size_t first = (start + i * n / 2 + n - 2) % n;
      fingers.push_back(on_face(first, (first + 3 + rng() % 3) % n));
    }
    const Problem p{"random-faces", polygon, polygon.centroid(), friction(rng), fingers, 0.0, std::nullopt};
    INFO("case " << k << ":\n" << problem_text(p));
    const Result r = solve(p, Method::global);
    if (r.status != Status::found) continue;
    ++found;
    FaceCertifier certifier(p, 0.0);
    for (int b = 0; b < 12; ++b) {
      std::vector<Interval> box;
      for (std::size_t i = 0; i < 2; ++i) {
        const Walk w = walk(p, i);
        const Interval s = r.regions[i].s;
        // Shrunk by up to a third, or pushed out to a random point of the face.
        box.push_back(b % 3 == 0 ? Interval{s.lo + unit(rng) * s.length() / 3, s.hi - unit(rng) * s.length() / 3}
                                 : Interval{s.lo * unit(rng), s.hi + unit(rng) * (w.length - s.hi)});
      }
      CAPTURE(b, box[0].lo, box[0].hi, box[1].lo, box[1].hi);
      const PiecesVerdict oracle = lp_on_every_combination(p, box);
      for (const FaceCheckLevel level : kLevels) {
        const FaceCheck check = certifier.check(box, level);
        CHECK(check.independent == oracle.independent);
        if (!check.independent) {
          CHECK(check.failure == "not_independent");
          CHECK(check.combinations >= 1);
        }
      }
      ++boxes;
      if (!oracle.independent && first_pieces_quality(p, box) > 0) ++later;
    }
  }
  WARN(found << " problems with regions, " << boxes << " boxes, " << later
             << " failing on a later piece with the first pieces FC");
  CHECK(found >= n_cases / 2);
  CHECK(later >= boxes / 10);
}
