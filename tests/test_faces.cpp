// Regions on faces (issue 28): the disk's closed form, faces against single
// edges, random faces on fine polygons checked by an enumeration of pieces
// written here (not model/face's) with the LP certificate and by sampled
// grasps with the reference test, and the formats and bad input of faces.

#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "faces/face_certificate.hpp"
#include "fcregions/closure.hpp"
#include "fcregions/solve.hpp"
#include "io/result_json.hpp"
#include "support/random_problems.hpp"
#include "support/reference_closure.hpp"
#include "support/run_cli.hpp"
#include "support/face_checks.hpp"

using namespace fcregions;
using namespace fcregions::test;

namespace {

const double kPi = std::acos(-1.0);

// The best min length of global over every choice of one edge per finger
// of the faces, each solved on its own; 0 when none has regions.
double best_single_edges(const Problem& p) {
  std::vector<Walk> walks;
  for (std::size_t i = 0; i < p.fingers.size(); ++i) walks.push_back(walk(p, i));
  std::vector<std::size_t> at(walks.size(), 0);
  double best = 0.0;
  while (true) {
    std::vector<std::size_t> edges;
    for (std::size_t i = 0; i < at.size(); ++i) edges.push_back(walks[i].edges[at[i]]);
    const Result r = solve(on_edges(p, edges), Method::global);
    if (r.status == Status::found) best = std::max(best, r.min_length());
    std::size_t i = at.size();
    while (i > 0 && ++at[i - 1] == walks[i - 1].edges.size()) at[--i] = 0;
    if (i == 0) return best;
  }
}

// Two fingers on faces of 40 edges about vertex 0 (angle 0) and vertex 128
// (angle pi) of the 256-gon, and global's result there (solved once).
const Problem& disk_faces() {
  static const Problem p = disk_problem({on_face(236, 19), on_face(108, 147)});
  return p;
}
const Result& disk_faces_result() {
  static const Result r = solve(disk_faces(), Method::global);
  return r;
}

// A fine star-shaped outline: a smooth radius r(t) = 1 + a sin(3 t + b),
// a in [0, 0.25], sampled at n sorted random angles.
std::vector<Vec2> smooth_star(Rng& rng, std::size_t n) {
  std::uniform_real_distribution<double> amplitude(0.0, 0.25), phase(0.0, 2 * kPi), jitter(-0.35, 0.35);
  const double a = amplitude(rng), b = phase(rng);
  std::vector<Vec2> v;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = (i + 0.5 + jitter(rng)) * 2 * kPi / n, r = 1 + a * std::sin(3 * t + b);
    v.emplace_back(r * std::cos(t), r * std::sin(t));
  }
  return v;
}

}  // namespace

TEST_CASE("faces: two fingers on antipodal faces of a 256-gon hold arcs of 2 atan(mu) each, one edge without faces") {
  // The closed form, on the unit circle. Contacts at angles t1 and t2 push
  // along the inward normals (towards the centre) with friction mu. Two
  // fingers are FC iff the segment joining the contacts lies inside both
  // friction cones (their forces can then cancel along it, and squeeze
  // against any torque). The chord from t1 to t2 meets the radius at either
  // end at the angle |t1 - t2 - pi| / 2 (an isosceles triangle with the
  // centre, apex angle pi - |t1 - t2 - pi|), so the grasp is FC iff
  // |t1 - t2 - pi| < 2 atan(mu). With regions t1 in c1 +- L1/2 and t2 in
  // c2 +- L2/2, the difference t1 - t2 - pi runs over (c1 - c2 - pi) +-
  // (L1 + L2)/2, so every grasp holds iff |c1 - c2 - pi| + (L1 + L2)/2 <=
  // 2 atan(mu): the max-min is L1 = L2 = 2 atan(mu) = 0.5829 at mu = 0.3,
  // on antipodal centres. The 256-gon's edges are within 3e-5 of the arcs'
  // lengths and its normals within pi/256 of the circle's, hence 2 %.
  const double expected = 2 * std::atan(0.3);
  const Problem& faces = disk_faces();
  const Result& r = disk_faces_result();
  REQUIRE(r.status == Status::found);
  REQUIRE(r.certified);
  for (const Region& g : r.regions) {
    CAPTURE(g.finger, g.s.lo, g.s.hi);
    CHECK(std::abs(g.s.length() - expected) <= 0.02 * expected);
  }
  require_every_combination_certified(faces, r.regions);
  Rng rng(28);
  require_sampled_grasps_fc(rng, faces, r.regions, 1000);
  // On single edges (antipodal ones, 0 and 128): at most the edge.
  const Result single = solve(disk_problem({Finger{0, {}, {}, {}, {}}, Finger{128, {}, {}, {}, {}}}), Method::global);
  REQUIRE(single.status == Status::found);
  const double edge = faces.polygon.edge(0).length;
  CHECK(single.min_length() <= edge);
  CHECK(single.min_length() >= edge * (1 - 1e-12));
  CHECK(r.min_length() > 20 * edge);
}

TEST_CASE("faces: random faces on fine polygons are certified piece by piece, never shorter than single edges") {
  Rng rng(2828);
  std::uniform_int_distribution<std::size_t> vertices(60, 300);
  std::uniform_real_distribution<double> friction(0.3, 0.8), unit(0.0, 1.0);
  int found = 0, longer = 0;
  const int n_cases = sample_cases(8);
  for (int k = 0; k < n_cases; ++k) {
    const std::size_t n = vertices(rng), m = 2 + k % 2;
    Polygon polygon(k % 4 < 2 ? random_convex_polygon(rng, n) : smooth_star(rng, n));
    std::vector<Finger> fingers;
    const std::size_t start = rng() % n, most = m == 2 ? 8 : 4;
    for (std::size_t i = 0; i < m; ++i) {
      const std::size_t size = 2 + rng() % (most - 1), centre = (start + i * n / m + rng() % 5) % n;
      fingers.push_back(on_face((centre + n - size / 2) % n, (centre + n - size / 2 + size - 1) % n));
    }
    const Problem p{"random-faces", polygon, polygon.centroid(), friction(rng), fingers, 0.0, std::nullopt};
    INFO("case " << k << ":\n" << problem_text(p));
    const Result r = solve(p, Method::global);
    const double single = best_single_edges(p);
    if (single == 0) {
      REQUIRE(r.status == Status::none);
      continue;
    }
    REQUIRE(r.status == Status::found);
    REQUIRE(r.certified);
    ++found;
    CHECK(r.min_length() >= single - 1e-9 * p.length_scale());
    if (r.min_length() > 1.5 * single) ++longer;
    require_every_combination_certified(p, r.regions);
    require_sampled_grasps_fc(rng, p, r.regions, 1000);
  }
  // Tests that can fail: regions are found, and some cross vertices.
  CHECK(found >= n_cases / 2);
  CHECK(longer >= 1);
}

TEST_CASE("faces: a face of one edge is the edge, and a result on an edge grows no new members") {
  const Problem p = parse_problem_text(
      R"({"polygon": [[0,0],[1,0],[1,1],[0,1]], "friction": 0.5, "fingers": [{"face": [0, 0]}, 2]})", "square");
  REQUIRE(!p.fingers[0].face_last);
  REQUIRE(!p.has_faces());
  const Result r = solve(p, Method::global);
  const nlohmann::json j = to_json(r, p);
  CHECK(!j.contains("faces"));
  for (const auto& region : j.at("regions")) {
    CHECK(region.contains("edge"));
    CHECK(!region.contains("face"));
    CHECK(!region.contains("pieces"));
  }
  CHECK(problem_text(p).find("\"face\"") == std::string::npos);
  // Pieces belong to regions on faces: on an edge they are bad input.
  nlohmann::json bad = j;
  bad["regions"][0]["pieces"] = nlohmann::json::array();
  std::string field;
  try {
    parse_result_file_text(bad.dump(), p);
  } catch (const InputError& e) {
    field = e.field();
  }
  CHECK(field == "regions[0].pieces");
}

TEST_CASE("faces: a result on faces carries face, arc length and pieces, and reads back") {
  const Problem p = disk_problem({on_face(250, 6), on_face(122, 134)});
  const Result r = solve(p, Method::global);
  REQUIRE(r.status == Status::found);
  const nlohmann::json j = to_json(r, p);
  const nlohmann::json& region = j.at("regions").at(0);
  CHECK(region.at("face") == nlohmann::json{250, 6});
  CHECK(!region.contains("edge"));
  const nlohmann::json& pieces = region.at("pieces");
  REQUIRE(pieces.size() >= 2);
  double total = 0;
  for (const auto& piece : pieces) total += piece.at("s")[1].get<double>() - piece.at("s")[0].get<double>();
  CHECK(total == Approx(region.at("length").get<double>()).epsilon(1e-12));
  const std::vector<Result> back = parse_result_file_text(j.dump(), p);
  CHECK(back.at(0).regions.at(1).s.lo == r.regions.at(1).s.lo);
  // The problem text keeps the faces.
  const Problem again = parse_problem_text(problem_text(p), "again");
  CHECK(again.fingers.at(0).face_last == std::optional<std::size_t>(6));
}

TEST_CASE("faces: bad faces name their field") {
  auto field_of = [](const std::string& fingers) {
    const std::string text = R"({"polygon": [[0,0],[2,0],[3,1],[2,2],[0,2],[-1,1]], "friction": 0.5, "fingers": )" +
                             fingers + "}";
    try {
      parse_problem_text(text, "bad");
    } catch (const InputError& e) {
      return e.field();
    }
    FAIL("accepted: " << fingers);
    return std::string();
  };
  CHECK(field_of(R"([{"face": [0, 6]}, 3])") == "fingers[0].face[1]");
  CHECK(field_of(R"([{"face": [-1, 2]}, 3])") == "fingers[0].face[0]");
  CHECK(field_of(R"([{"face": [0, 1], "edge": 0}, 3])") == "fingers[0].face");
  CHECK(field_of(R"([{"face": [1, 0]}, 3])") == "fingers[0].face");     // every edge: a ring
  CHECK(field_of(R"([{"face": [0, 4]}, 3])") == "fingers[0].face");     // turns by 240 degrees
  CHECK(field_of(R"([{"face": [0, 1], "reach": [0, 4]}, 3])") == "fingers[0].reach");  // the face is 2 + sqrt 2 long
  CHECK(field_of(R"([{"face": [0]}, 3])") == "fingers[0].face");
  CHECK(field_of(R"([{"face": [0, 1], "pieces": 2}, 3])") == "fingers[0].pieces");
}

TEST_CASE("faces: check certifies a result on faces, and names the combination and grasp that fail") {
  const std::filesystem::path dir = scratch_dir("faces-check");
  { std::ofstream(dir / "disk.json") << problem_text(disk_faces()); }
  { std::ofstream(dir / "r.json") << result_file_text({disk_faces_result()}, disk_faces()).value(); }
  const CliRun ok = run_cli("check " + (dir / "disk.json").string() + " " + (dir / "r.json").string());
  CHECK(ok.status == 0);
  CHECK(ok.out.find("combinations of pieces") != std::string::npos);
  // Finger 0's region widened to the whole face, 0.98 long: L1 + L2 > 4 atan(mu), not independent.
  nlohmann::json j = nlohmann::json::parse(slurp(dir / "r.json"));
  j["regions"][0]["s"] = {0.0, 0.98};
  j["regions"][0].erase("pieces");
  { std::ofstream(dir / "bad.json") << j.dump(); }
  const CliRun bad = run_cli("check " + (dir / "disk.json").string() + " " + (dir / "bad.json").string());
  CHECK(bad.status == 1);
  CHECK(bad.out.find("not independent: on the pieces edge ") != std::string::npos);
  CHECK(bad.out.find("the grasp s = ") != std::string::npos);
}

TEST_CASE("faces: `faces --max-turn` cuts a rounded rectangle at its sharp vertices, and a smooth ring into faces of 180 degrees") {
  // Four quarter circles of 16 edges (radius 0.5, corners of a 4 x 2
  // rectangle) joined by four flat sides: 68 edges. A vertex inside an arc
  // turns by 90/16 = 5.625 degrees, one where an arc meets a side by half of
  // it, 2.8125 (the side is the arc's tangent there).
  std::vector<Vec2> v;
  const double corners[4][3] = {{1.5, 0.5, 0}, {-1.5, 0.5, 90}, {-1.5, -0.5, 180}, {1.5, -0.5, 270}};
  for (const auto& c : corners)
    for (int k = 0; k <= 16; ++k) {
      const double t = (c[2] + 90.0 * k / 16) * kPi / 180;
      v.emplace_back(c[0] + 0.5 * std::cos(t), c[1] + 0.5 * std::sin(t));
    }
  const std::filesystem::path dir = scratch_dir("faces-rounded");
  {
    std::ofstream(dir / "object.json")
        << problem_text(Problem{"rounded", Polygon(v), Vec2(0.0, 0.0), 0.3, {Finger{}}, 0.0, std::nullopt});
  }
  auto faces_of_run = [&](const std::string& degrees) {
    const CliRun run = run_cli("faces " + (dir / "object.json").string() + " --max-turn " + degrees + " --json");
    REQUIRE(run.status == 0);
    return nlohmann::json::parse(run.out).at("faces");
  };
  // Below 5.625 degrees: every arc vertex cuts; a side keeps the arc edge on
  // either side of it. 4 faces of 3 edges and 4 x 14 single arc edges.
  const nlohmann::json fine = faces_of_run("5");
  CHECK(fine.size() == 60);
  std::size_t three = 0, edges = 0;
  for (const auto& f : fine) {
    three += f.at("edges") == 3;
    edges += f.at("edges").get<std::size_t>();
  }
  CHECK(three == 4);
  CHECK(edges == 68);
  // At 10 degrees no vertex cuts: the ring, 360 degrees, cut greedily from
  // its sharpest vertex into faces of at most 180 degrees (two, here), every
  // edge in one face; the turns of the faces and of the vertices between
  // them make the whole turn.
  const nlohmann::json ring = faces_of_run("10");
  REQUIRE(ring.size() == 2);
  double turned = 0;
  edges = 0;
  const Polygon polygon(v);
  for (const auto& f : ring) {
    CHECK(std::abs(f.at("turn").get<double>()) <= 180 + 1e-9);
    turned += f.at("turn").get<double>();
    edges += f.at("edges").get<std::size_t>();
    const std::size_t first = f.at("face")[0];
    const Vec2 a = polygon.edge((first + 67) % 68).direction, b = polygon.edge(first).direction;
    turned += std::atan2(cross(a, b), a.dot(b)) * 180 / kPi;
  }
  CHECK(edges == 68);
  CHECK(turned == Approx(360).margin(1e-9));
}

// Two fingers on one face of the 256-gon (edges 0.0245 long), min_gap 0.005:
// regions [0.100, 0.105] and [0.107, 0.112] both lie on the face's fifth
// edge (edge 240, from arc length 4 x 0.0245 = 0.098), 0.002 apart, and are
// refused; the second moved to [0.1115, 0.1165], 0.0065 apart, is certified.
TEST_CASE("faces: check refuses two regions on one edge of a face closer than min_gap, and certifies them apart") {
  const std::filesystem::path dir = scratch_dir("faces-gap");
  Problem p = disk_problem({on_face(236, 19), on_face(236, 19), on_face(108, 147)});
  p.min_gap = 0.005;
  { std::ofstream(dir / "p.json") << problem_text(p); }
  auto result = [&](const char* name, double second_lo) {
    nlohmann::json r = {{"status", "found"},
                        {"regions", {{{"finger", 0}, {"s", {0.100, 0.105}}},
                                     {{"finger", 1}, {"s", {second_lo, second_lo + 0.005}}},
                                     {{"finger", 2}, {"s", {0.48, 0.50}}}}}};
    std::ofstream(dir / name) << r.dump();
    return (dir / name).string();
  };
  const CliRun close = run_cli("check " + (dir / "p.json").string() + " " + result("close.json", 0.107));
  CHECK(close.status == 1);
  CHECK_THAT(close.out, Catch::StartsWith("not within the constraints: on the pieces edge 240") &&
                            Catch::Contains("fingers 0 and 1 share edge 240 and their regions are closer than min_gap"));
  const CliRun apart = run_cli("check " + (dir / "p.json").string() + " " + result("apart.json", 0.1115));
  CHECK(apart.status == 0);
  CHECK_THAT(apart.out, Catch::StartsWith("certified"));
}

// The certificate checks every combination of the regions' pieces: on the
// disk's two faces of 40 edges of 0.0245, global's regions (arcs of about
// 0.58) cross some 24 edges each, and the count of combinations checked is
// the product of the pieces enumerated here (support/face_checks, not
// model/face's code), each region's pieces counted.
TEST_CASE("faces: the certificate checks the product of the regions' pieces, every piece of every region") {
  const Problem& p = disk_faces();
  const Result& r = disk_faces_result();
  REQUIRE(r.status == Status::found);
  std::vector<Interval> box;
  std::size_t product = 1;
  for (const Region& region : r.regions) {
    box.push_back(region.s);
    const std::size_t pieces = pieces_of(p, walk(p, region.finger), region.s).size();
    CAPTURE(region.finger, region.s.lo, region.s.hi, pieces);
    CHECK(pieces >= 20);
    product *= pieces;
  }
  for (const FaceCheckLevel level : {FaceCheckLevel::corners, FaceCheckLevel::full}) {
    const FaceCheck check = check_face_regions(p, box, level, 0.0);
    CHECK(check.independent);
    CHECK(check.combinations == product);
  }
}
