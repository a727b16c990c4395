#include <catch2/catch.hpp>

#include "fcregions/error.hpp"
#include "fcregions/geometry.hpp"

using namespace fcregions;
using Catch::Matchers::WithinAbs;

// Areas of polygons with small integer coordinates: a few exact products,
// at most a rounding of the final sum.
constexpr double kExact = 1e-14;

TEST_CASE("a polygon that is not simple throws InputError naming the polygon, with the loader's message") {
  try {
    Polygon({{0, 0}, {2, 0}, {0, 2}, {2, 2}});  // two edges cross
    FAIL("accepted a self-intersecting polygon");
  } catch (const InputError& e) {
    CHECK(e.field() == "polygon");
    const std::optional<std::string> why = simplicity_error({{0, 0}, {2, 0}, {0, 2}, {2, 2}});
    REQUIRE(why);
    CHECK(std::string(e.what()) == "polygon: " + *why);
  }
}

TEST_CASE("a counter-clockwise square has inward normals to the left of its edges") {
  const Polygon p({{0, 0}, {2, 0}, {2, 2}, {0, 2}});
  CHECK(p.orientation() == 1);
  CHECK_THAT(p.signed_area(), WithinAbs(4, kExact));
  CHECK(p.edge(0).inward.isApprox(Vec2(0, 1)));
  CHECK(p.edge(1).inward.isApprox(Vec2(-1, 0)));
  CHECK(p.edge(1).point_at(0.5).isApprox(Vec2(2, 0.5)));
  CHECK(p.centroid().isApprox(Vec2(1, 1)));
}

TEST_CASE("a clockwise polygon keeps its edge numbering and still gets inward normals") {
  const Polygon p({{0, 0}, {0, 2}, {2, 2}, {2, 0}});
  CHECK(p.orientation() == -1);
  CHECK(p.edge(0).inward.isApprox(Vec2(1, 0)));  // edge 0 is the left side, going up
  CHECK(p.edge(3).inward.isApprox(Vec2(0, 1)));  // edge 3 is the bottom, going left
}

TEST_CASE("the centroid of a non-convex L shape is the area centroid, not the vertex mean") {
  const Polygon p({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}});
  CHECK_THAT(p.signed_area(), WithinAbs(3, kExact));
  CHECK(p.centroid().isApprox(Vec2(5.0 / 6, 5.0 / 6)));
}

TEST_CASE("polygons that are not simple are named for what is wrong with them") {
  using V = std::vector<Vec2>;
  CHECK_THAT(*simplicity_error(V{{0, 0}, {1, 0}}), Catch::Contains("at least 3 vertices"));
  CHECK_THAT(*simplicity_error(V{{0, 0}, {1, 0}, {1, 0}, {0, 1}}), Catch::Contains("zero length"));
  CHECK_THAT(*simplicity_error(V{{0, 0}, {2, 0}, {1, 1}, {2, 2}, {0, 2}, {1, 1}}), Catch::Contains("repeated"));
  CHECK_THAT(*simplicity_error(V{{0, 0}, {2, 2}, {2, 0}, {0, 2}}), Catch::Contains("intersect"));
  CHECK_THAT(*simplicity_error(V{{0, 0}, {1, 0}, {2, 0}}), Catch::Contains("fold back"));
  // Simple in exact arithmetic, but its area underflows to zero.
  CHECK_THAT(*simplicity_error(V{{0, 0}, {1e-170, 0}, {0, 1e-170}}), Catch::Contains("zero area"));
  CHECK_THAT(*simplicity_error(V{{0, 0}, {2, 0}, {1, 0}, {1, 1}}), Catch::Contains("fold back"));
  CHECK_THAT(*simplicity_error(V{{0, 0}, {1e300, 0}, {0, 1e300}}), Catch::Contains("too large"));
  // A vertex touching a non-adjacent edge.
  CHECK_THAT(*simplicity_error(V{{0, 0}, {2, 0}, {2, 2}, {1, 0}, {0, 2}}), Catch::Contains("intersect"));
  CHECK_FALSE(simplicity_error(V{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}));
}

TEST_CASE("a small polygon far from the origin is still simple and keeps its area") {
  const std::vector<Vec2> v = {{1e6, -1e6}, {1e6 + 1e-4, -1e6}, {1e6, -1e6 + 1e-4}};
  CHECK_FALSE(simplicity_error(v));
  // Coordinates near 1e6 are stored to 1.2e-10, i.e. 1.2e-6 of the 1e-4 sides.
  CHECK(Polygon(v).signed_area() == Approx(0.5e-8).epsilon(5e-6));
}
