// Figures (figure.hpp, `solve --svg`): valid files in every format, the same
// look at every object size, the construction drawn from the details.

#include <cairo.h>
#include <expat.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>

#include "fcregions/figure.hpp"
#include "fcregions/solve.hpp"
#include "figures/figure_hand.hpp"
#include "figures/figure_legend.hpp"
#include "figures/figure_limits.hpp"
#include "figures/figure_scene.hpp"
#include "support/closed_forms.hpp"
#include "support/run_cli.hpp"
#include "support/shipped_problems.hpp"
#include "support/transforms.hpp"

using namespace fcregions;
namespace fs = std::filesystem;

namespace {

struct SvgCheck {
  bool parsed = false;
  std::string root;
  std::string width, height;
  int elements = 0;
};

// Parses the whole file with expat: well-formed XML, and what its root says.
SvgCheck check_svg(const fs::path& file) {
  const std::string text = test::slurp(file);
  SvgCheck c;
  std::unique_ptr<XML_ParserStruct, decltype(&XML_ParserFree)> parser(XML_ParserCreate(nullptr), XML_ParserFree);
  XML_SetUserData(parser.get(), &c);
  XML_SetStartElementHandler(parser.get(), [](void* data, const XML_Char* name, const XML_Char** attributes) {
    auto& check = *static_cast<SvgCheck*>(data);
    if (check.elements++ > 0) return;
    check.root = name;
    for (const XML_Char** a = attributes; *a; a += 2) {
      if (std::string(a[0]) == "width") check.width = a[1];
      if (std::string(a[0]) == "height") check.height = a[1];
    }
  });
  c.parsed = XML_Parse(parser.get(), text.data(), static_cast<int>(text.size()), 1) == XML_STATUS_OK;
  return c;
}

using Image = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;

Image read_png(const fs::path& file) {
  Image image(cairo_image_surface_create_from_png(file.c_str()), cairo_surface_destroy);
  REQUIRE(cairo_surface_status(image.get()) == CAIRO_STATUS_SUCCESS);
  return image;
}

std::uint32_t pixel(cairo_surface_t* image, int x, int y) {
  const unsigned char* row = cairo_image_surface_get_data(image) + y * cairo_image_surface_get_stride(image);
  return reinterpret_cast<const std::uint32_t*>(row)[x];
}

// Share of the pixels that are not white.
double ink(cairo_surface_t* image) {
  const int w = cairo_image_surface_get_width(image), h = cairo_image_surface_get_height(image);
  std::size_t inked = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) inked += (pixel(image, x, y) & 0xffffff) != 0xffffff;
  return double(inked) / (double(w) * h);
}

// Share of the pixels where the two images differ by more than a faint
// anti-aliasing step in some channel.
double difference(cairo_surface_t* a, cairo_surface_t* b) {
  const int w = cairo_image_surface_get_width(a), h = cairo_image_surface_get_height(a);
  REQUIRE(cairo_image_surface_get_width(b) == w);
  REQUIRE(cairo_image_surface_get_height(b) == h);
  std::size_t differ = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::uint32_t p = pixel(a, x, y), q = pixel(b, x, y);
      for (int shift : {0, 8, 16})
        if (std::abs(int((p >> shift) & 0xff) - int((q >> shift) & 0xff)) > 48) {
          ++differ;
          break;
        }
    }
  return double(differ) / (double(w) * h);
}

// The values of a style property in an SVG as cairo writes it (a style
// attribute "...;stroke-dasharray:3,3;..." or an attribute
// stroke-dasharray="3 3"), with separators as commas and no spaces:
// "3,3", "rgb(0%,0%,0%)".
std::vector<std::string> svg_values(const std::string& svg, const std::string& property) {
  std::vector<std::string> out;
  for (std::size_t at = svg.find(property); at != std::string::npos; at = svg.find(property, at + 1)) {
    std::size_t from = at + property.size();
    if (from < svg.size() && svg[from] == '=') ++from;
    if (from >= svg.size() || (svg[from] != ':' && svg[from] != '"')) continue;
    std::string value, raw = svg.substr(from + 1, svg.find_first_of(";\"", from + 1) - from - 1);
    for (std::size_t k = 0; k < raw.size(); ++k) {
      if (raw[k] != ' ') value += raw[k];
      else if (!value.empty() && value.back() != ',' && k + 1 < raw.size() && raw[k + 1] != ',') value += ',';
    }
    out.push_back(value);
  }
  return out;
}

std::size_t count_of(const std::vector<std::string>& values, const std::string& value) {
  return std::count(values.begin(), values.end(), value);
}

void check_pdf(const fs::path& file) {
  const std::string text = test::slurp(file);
  CHECK(text.rfind("%PDF-", 0) == 0);
  CHECK(text.find("%%EOF", text.size() > 64 ? text.size() - 64 : 0) != std::string::npos);
}

// The pinwheel with its known regions (closed_forms.hpp), as a method would
// report them.
Result pinwheel_result(const std::vector<Interval>& box) {
  Result r;
  r.problem = "square-pinwheel";
  r.method = "known";
  r.status = Status::found;
  r.certified = true;
  for (std::size_t i = 0; i < box.size(); ++i) r.regions.push_back({i, box[i]});
  return r;
}

}  // namespace

TEST_CASE("every shipped problem is drawn as a valid SVG, PNG and PDF of the asked size") {
  const fs::path dir = test::scratch_dir("figures");
  const FigureOptions options{800, 600};
  const std::vector<std::string> files = test::shipped_problem_files();
  REQUIRE(files.size() >= 4);
  for (const fs::path file : files) {
    INFO(file.filename().string());
    const Problem problem = load_problem(file.string());
    for (Method m : kAllMethods) {
      const Result result = solve(problem, m);
      INFO(to_string(m) << ": " << to_string(result.status) << " " << result.reason);
      const fs::path stem = dir / (file.stem().string() + "-" + to_string(m));
      write_figure(problem, result, stem.string() + ".svg", options);
      write_figure(problem, result, stem.string() + ".png", options);
      write_figure(problem, result, stem.string() + ".pdf", options);

      const SvgCheck svg = check_svg(stem.string() + ".svg");
      CHECK(svg.parsed);
      CHECK(svg.root == "svg");
      CHECK(svg.width == "800px");
      CHECK(svg.height == "600px");
      CHECK(svg.elements > 20);

      const Image png = read_png(stem.string() + ".png");
      CHECK(cairo_image_surface_get_width(png.get()) == 800);
      CHECK(cairo_image_surface_get_height(png.get()) == 600);
      CHECK(ink(png.get()) > 0.1);  // the polygon's fill alone covers more

      check_pdf(stem.string() + ".pdf");
    }
  }
}

TEST_CASE("a figure looks the same for a 1 mm object as for a 10 m one") {
  // The pinwheel square is 2 units wide: scaled to 1 mm and to 10 m. Only
  // the numbers in the legend and on the scale bar may differ.
  const fs::path dir = test::scratch_dir("figure-scale");
  const Problem unit = test::square_pinwheel();
  const std::vector<Interval> box = test::pinwheel_regions();
  write_figure(unit, pinwheel_result(box), (dir / "unit.png").string());
  const Image reference = read_png(dir / "unit.png");
  CHECK(ink(reference.get()) > 0.1);
  for (double scale : {0.0005, 5.0}) {
    INFO("scale " << scale);
    const test::Similarity t{scale, 0.0, Vec2(3 * scale, -7 * scale)};
    std::vector<Interval> scaled;
    for (const Interval& iv : box) scaled.push_back({iv.lo * scale, iv.hi * scale});
    const fs::path file = dir / ("scaled-" + std::to_string(scale) + ".png");
    write_figure(test::transformed(unit, t), pinwheel_result(scaled), file.string());
    CHECK(difference(read_png(file).get(), reference.get()) < 0.01);
  }
}

// A subspace of the pinwheel's four normals, as the methods report it.
SubspaceSummary pinwheel_subspace() {
  return {{"0n", "2n", "1n", "3n"}, {"infinite", "infinite", "infinite", "infinite"}, 1, 1, "four infinite"};
}

TEST_CASE("the construction a method reports is read and drawn, and nothing malformed is made up") {
  const Problem problem = test::square_pinwheel();  // fingers on edges 1, 3, 2, 0: x = 1, x = -1, y = 1, y = -1
  const Result plain = pinwheel_result(test::pinwheel_regions());
  const double nan = std::numeric_limits<double>::quiet_NaN();

  SECTION("Algorithm 2: the lines of f_h, f_k, f_i through X and of f_h, f_k, f_j through Y") {
    Result r = plain;
    HeuristicDetails& d = r.details.emplace<HeuristicDetails>();
    d.subspace = pinwheel_subspace();
    d.choices = Algorithm2Choices{{}, Vec2(1, 1), std::vector<Vec2>{{-0.5, -0.5}, {0, -0.8}, {0.3, -0.2}, {1, nan}},
                                  Vec2(-1, nan), std::nullopt};
    const Construction c = construction_of(problem, r);
    REQUIRE(c.points.size() == 1);  // Y is not a point
    CHECK(c.points[0].name == "X");
    REQUIRE(c.points[0].point);
    CHECK(c.points[0].point->isApprox(Vec2(1, 1)));
    REQUIRE(c.points[0].lines.size() == 3);
    CHECK(c.points[0].lines[2].force == "1n");
    CHECK(c.points[0].lines[2].point.isApprox(Vec2(1, 1)));
    CHECK(c.points[0].lines[2].direction.isApprox(Vec2(1, 0)));  // inward normal of x = -1
    CHECK(c.step4_region.size() == 3);
    const fs::path dir = test::scratch_dir("figure-algorithm2");
    write_figure(problem, r, (dir / "with.png").string());
    write_figure(problem, plain, (dir / "without.png").string());
    CHECK(difference(read_png(dir / "with.png").get(), read_png(dir / "without.png").get()) > 0.005);
  }

  SECTION("global: the bounding sets' lines through the corner grasps, and X only where they meet") {
    Result r = plain;
    GlobalDetails& d = r.details.emplace<GlobalDetails>();
    d.bounding_sets = std::vector<BoundingSet>{
        {BoundingRole::ccw, {"0n", "2n", "9n"}, {1, 1, 0, 0}, 0, std::nullopt, Vec2(1, 0)},
        {BoundingRole::cw, {"1n", "3n"}, {2, 2, 1, 1}, 0.25, std::nullopt, Vec2(0, 0)},
        {BoundingRole::cw, {"1n"}, {0, 0, 0}, 0, std::nullopt, std::nullopt}};  // a grasp of 3 fingers
    const Construction c = construction_of(problem, r);
    REQUIRE(c.points.size() == 2);
    CHECK(c.points[0].name == "X");
    REQUIRE(c.points[0].point);
    REQUIRE(c.points[0].lines.size() == 2);  // "9n" names no force
    // Finger 0 at s = 1 on edge 1 (x = 1, from y = -1 up): the contact (1, 0).
    CHECK(c.points[0].lines[0].point.isApprox(Vec2(1, 0)));
    CHECK(c.points[0].lines[0].direction.isApprox(Vec2(-1, 0)));
    CHECK(c.points[1].name == "Y");
    CHECK_FALSE(c.points[1].point);  // a torque of 0.25: these lines do not meet
    CHECK(c.points[1].lines.size() == 2);
    CHECK(c.step4_region.empty());
  }

  SECTION("no details, or no regions: nothing") {
    CHECK(construction_of(problem, plain).points.empty());
    Result none;
    HeuristicDetails& d = none.details.emplace<HeuristicDetails>();
    d.subspace = pinwheel_subspace();
    d.choices = Algorithm2Choices{{}, Vec2(1, 1), std::nullopt, Vec2(0, 0), std::nullopt};
    CHECK(construction_of(problem, none).points.empty());
  }
}

TEST_CASE("solve --svg writes the figure in the format of its extension, and refuses other extensions") {
  const fs::path dir = test::scratch_dir("figure-cli");
  const std::string pinwheel = test::shipped_problem("square-pinwheel.json");
  const test::CliRun ok = test::run_cli("solve " + pinwheel + " --svg " + (dir / "FIG.SVG").string());
  CHECK(ok.status <= 1);
  CHECK(check_svg(dir / "FIG.SVG").parsed);
  const test::CliRun png = test::run_cli("solve " + pinwheel + " --method all --svg " + (dir / "f.png").string());
  CHECK(png.status <= 1);
  CHECK(cairo_image_surface_get_width(read_png(dir / "f.png").get()) == FigureOptions{}.width);

  for (const char* name : {"f.txt", "f", "f.svg.gz"}) {
    const test::CliRun bad = test::run_cli("solve " + pinwheel + " --svg " + (dir / name).string() + " --out " +
                                           (dir / "r.json").string());
    INFO(name << ": " << bad.err);
    CHECK(bad.status == 2);
    CHECK(std::count(bad.err.begin(), bad.err.end(), '\n') == 1);
    CHECK_THAT(bad.err, Catch::StartsWith("error: --svg: "));
    CHECK_FALSE(fs::exists(dir / name));
    CHECK_FALSE(fs::exists(dir / "r.json"));
  }
}

// What a figure at the default size (one unit = one pixel) draws for a
// hand's limits, told apart by the marks' own styles (figure.cpp): the
// workspace circles dashed 3,3, the distance limits dotted 1,3, the fixed
// ends filled black; each once more in the key when it is drawn at all.
struct LimitMarks {
  std::size_t circles, distance_lines, fixed_marks;
};

LimitMarks limit_marks(const Problem& problem, const Result& result, const fs::path& file) {
  write_figure(problem, result, file.string());
  const std::string svg = test::slurp(file);
  CHECK(check_svg(file).parsed);
  const std::vector<std::string> dashes = svg_values(svg, "stroke-dasharray"), fills = svg_values(svg, "fill");
  const auto drawn = [](std::size_t n) { return n > 0 ? n - 1 : 0; };  // without the key's
  return {drawn(count_of(dashes, "3,3")), drawn(count_of(dashes, "1,3")), drawn(count_of(fills, "rgb(0%,0%,0%)"))};
}

TEST_CASE("a figure draws the annuli, the bases, the distance limits and the ends a limit fixes",
          "[figure][kinematics]") {
  const fs::path dir = test::scratch_dir("figure-limits");

  SECTION("the three-finger hand: two circles per annulus, one distance limit, the hole fixes one end") {
    const Problem p = load_problem(test::shipped_problem("hand-three-fingers-l-shape.json"));
    const Result r = solve(p, Method::global);
    REQUIRE(r.status == Status::found);
    const std::vector<FixedEnd> fixed = fixed_ends(p, r);
    // Finger 0's region is a whole piece of its edge: one end at the edge's
    // vertex (no limit), the other on the inner circle, 2 - sqrt(0.75) from
    // a vertex. Fingers 1 and 2 reach their whole edges, and fingers 0 and 1
    // are at least 4 apart, far from their minimum 1.
    REQUIRE(fixed.size() == 1);
    CHECK(fixed[0].finger == 0);
    CHECK(fixed[0].by == FixedBy::allowed_set);
    const double hole = 2 - std::sqrt(0.75);
    CHECK(std::min(std::abs(fixed[0].s - hole), std::abs(fixed[0].s - (4 - hole))) < 1e-12);
    const LimitMarks m = limit_marks(p, r, dir / "hand.svg");
    CHECK(m.circles == 6);
    CHECK(m.distance_lines == 1);
    CHECK(m.fixed_marks == 1);
  }

  SECTION("the gripper: the maximum opening fixes every end, at two tied corner pairs") {
    const Problem p = load_problem(test::shipped_problem("gripper-square-max-opening.json"));
    const Result r = solve(p, Method::global);
    REQUIRE(r.status == Status::found);
    const std::vector<FixedEnd> fixed = fixed_ends(p, r);
    // Aligned regions on the right (s = y) and left (s = 3 - y) edges: the
    // pairs (a_0, a_1) and (b_0, b_1) are the diagonals, both 3.2 long.
    REQUIRE(fixed.size() == 4);
    for (const FixedEnd& f : fixed) {
      CHECK(f.by == FixedBy::distance);
      CHECK((f.s == r.regions[f.finger].s.lo || f.s == r.regions[f.finger].s.hi));
    }
    const Edge& e0 = p.polygon.edge(1);
    const Edge& e1 = p.polygon.edge(3);
    const Interval s0 = r.regions[0].s, s1 = r.regions[1].s;
    CHECK(std::abs((e0.point_at(s0.lo) - e1.point_at(s1.lo)).norm() - 3.2) < 1e-9);
    CHECK(std::abs((e0.point_at(s0.hi) - e1.point_at(s1.hi)).norm() - 3.2) < 1e-9);
    const LimitMarks m = limit_marks(p, r, dir / "gripper.svg");
    CHECK(m.circles == 0);
    CHECK(m.distance_lines == 1);
    CHECK(m.fixed_marks == fixed.size());
  }

  SECTION("closed forms on one edge: a reach end, a minimum and a maximum distance") {
    // The square [0, 3]^2, fingers 0 and 1 on the bottom edge (s = x).
    Problem p = parse_problem_text(R"({"polygon": [[0, 0], [3, 0], [3, 3], [0, 3]], "fingers": [
        {"edge": 0, "reach": [0.25, 3]}, {"edge": 0}],
        "distances": [{"fingers": [1, 0], "min": 1, "max": 2.25}]})", "one-edge");
    Result r;
    r.status = Status::found;
    r.regions = {{0, {0.25, 1}}, {1, {2, 2.5}}};
    const std::vector<FixedEnd> fixed = fixed_ends(p, r);
    const auto has = [&](std::size_t finger, double s, FixedBy by) {
      return std::count_if(fixed.begin(), fixed.end(), [&](const FixedEnd& f) {
               return f.finger == finger && f.s == s && f.by == by;
             }) == 1;
    };
    CHECK(fixed.size() == 5);
    CHECK(has(0, 0.25, FixedBy::allowed_set));  // the reach
    CHECK(has(0, 0.25, FixedBy::distance));      // 2.5 - 0.25 = 2.25, the maximum
    CHECK(has(1, 2.5, FixedBy::distance));
    CHECK(has(0, 1, FixedBy::distance));  // 2 - 1 = 1, the minimum
    CHECK(has(1, 2, FixedBy::distance));
  }

  SECTION("a problem without limits has none of these marks, a plain disk its circle") {
    for (const char* name : {"square-pinwheel.json", "triangle-three-frictionless.json"}) {
      INFO(name);
      const Problem p = load_problem(test::shipped_problem(name));
      const Result r = solve(p, Method::global);
      CHECK(fixed_ends(p, r).empty());
      const LimitMarks m = limit_marks(p, r, dir / (std::string(name) + ".svg"));
      CHECK(m.circles == 0);
      CHECK(m.distance_lines == 0);
      CHECK(m.fixed_marks == 0);
    }
    const Problem disk = load_problem(test::shipped_problem("square-friction-workspace.json"));
    std::size_t disks = 0;
    for (const Finger& f : disk.fingers) disks += f.workspace.has_value();
    REQUIRE(disks > 0);
    const LimitMarks m = limit_marks(disk, solve(disk, Method::global), dir / "disk.svg");
    CHECK(m.circles == disks);
    CHECK(m.distance_lines == 0);
  }
}

TEST_CASE("a min_quality result's figure marks its worst-case grasp and the disturbance it resists least",
          "[figure][quality]") {
  const fs::path dir = test::scratch_dir("figure-quality");
  Problem p = load_problem(test::shipped_problem("square-pinwheel.json"));
  // The strokes in the worst grasp's colour (figure_paint.hpp kWorst,
  // 0.8, 0, 0.4): one ring per finger and the arrow of -u, each also once in the key.
  const auto worst_strokes = [&](const Result& r, const std::string& name) {
    write_figure(p, r, (dir / name).string());
    CHECK(check_svg(dir / name).parsed);
    return count_of(svg_values(test::slurp(dir / name), "stroke"), "rgb(80%,0%,40%)");
  };

  SECTION("q = 0.1: a ring at each finger of the worst grasp, and the arrow of -u") {
    p.min_quality = 0.1;
    const Result r = solve(p, Method::global);
    REQUIRE(r.status == Status::found);
    REQUIRE(r.threshold);
    REQUIRE(r.quality);
    CHECK(r.quality->epsilon >= 0.1);
    // The pinwheel's worst direction has a force part (|u_f| = 0.64 here,
    // the arrow is drawn from 0.15 up: 60 units long at |u_f| = 1, head 9).
    REQUIRE(std::hypot(r.quality->direction[0], r.quality->direction[1]) > 0.15);
    CHECK(worst_strokes(r, "q.svg") == p.fingers.size() + 1 + 2);
    // A direction that is all torque draws the rings and no arrow.
    Result torque = r;
    torque.quality->direction = {0, 0, 1};
    CHECK(worst_strokes(torque, "torque.svg") == p.fingers.size() + 1);
  }

  SECTION("q = 0 (regions end at critical grasps, epsilon 0): nothing of it") {
    const Result r = solve(p, Method::global);
    REQUIRE(r.status == Status::found);
    REQUIRE_FALSE(r.threshold);
    CHECK(worst_strokes(r, "plain.svg") == 0);
  }
}

TEST_CASE("an optimize result that kept the heuristic's box says so in the legend, with NLopt's optimum") {
  // optimize keeps the heuristic's box there (test_optimize.cpp).
  const fs::path dir = test::scratch_dir("figure-kept-heuristic");
  const Problem p = test::triangle_two_fingers_per_edge();
  const Result kept = solve(p, Method::optimize);
  REQUIRE(std::get<OptimizeDetails>(kept.details).nlopt_min_length);
  Result unmarked = kept;
  std::get<OptimizeDetails>(unmarked.details).nlopt_min_length.reset();
  write_figure(p, kept, (dir / "kept.svg").string());
  write_figure(p, unmarked, (dir / "unmarked.svg").string());
  CHECK(check_svg(dir / "kept.svg").parsed);
  // The one legend row more: more glyphs, the rest the same.
  CHECK(test::slurp(dir / "kept.svg").size() > test::slurp(dir / "unmarked.svg").size());
}

TEST_CASE("a figure draws a region on a face along its face, across the vertices") {
  // Two fingers on antipodal faces of 40 edges of a 256-gon (tests/test_faces.cpp):
  // regions 0.577 long, 23 edges each. Drawn whole they differ from the same
  // regions cut to a hundredth of their length about their middles by their
  // arcs (and the legend's numbers); two such cuts, at the middles and a
  // little off, differ by the legend's numbers and specks only.
  const double pi = std::acos(-1.0);
  std::vector<Vec2> v;
  for (int i = 0; i < 256; ++i) v.emplace_back(std::cos(2 * pi * i / 256), std::sin(2 * pi * i / 256));
  std::vector<Finger> fingers(2);
  fingers[0].edge = 236, fingers[0].face_last = 19;
  fingers[1].edge = 108, fingers[1].face_last = 147;
  const Problem problem{"disk-faces", Polygon(v), Vec2(0.0, 0.0), 0.3, fingers, 0.0, std::nullopt};
  const Result whole = solve(problem, Method::global);
  REQUIRE(whole.status == Status::found);
  REQUIRE(whole.min_length() > 0.5);
  auto cut = [&](double shift) {
    Result r = whole;
    for (Region& g : r.regions) {
      const double mid = (g.s.lo + g.s.hi) / 2 + shift * g.s.length(), half = g.s.length() / 200;
      g.s = {mid - half, mid + half};
    }
    return r;
  };
  const fs::path dir = test::scratch_dir("figure-faces");
  const FigureOptions options{800, 600};
  write_figure(problem, whole, (dir / "whole.png").string(), options);
  write_figure(problem, cut(0), (dir / "cut.png").string(), options);
  write_figure(problem, cut(0.1), (dir / "cut-off.png").string(), options);
  write_figure(problem, whole, (dir / "whole.svg").string(), options);
  CHECK(check_svg(dir / "whole.svg").parsed);
  const Image a = read_png(dir / "whole.png"), b = read_png(dir / "cut.png"), c = read_png(dir / "cut-off.png");
  const double arcs = difference(a.get(), b.get()), specks = difference(b.get(), c.get());
  CAPTURE(arcs, specks);
  CHECK(arcs > 3 * specks);
  CHECK(arcs > 0.002);
}

namespace {

// A drawing context on a canvas of the default size, for a Scene.
struct Canvas {
  Image surface{cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 960, 720), cairo_surface_destroy};
  std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr{cairo_create(surface.get()), cairo_destroy};
};

Problem hand_problem() { return load_problem(test::shipped_problem("hand-three-fingers-l-shape.json")); }

}  // namespace

TEST_CASE("a figure's canvas is its size in px, and a PNG has dpi / 96 pixels a px", "[figure][cli]") {
  const fs::path dir = test::scratch_dir("figure-size");
  SECTION("write_figure: SVG in px whatever the dpi, a PNG scaled") {
    const Problem problem = test::square_pinwheel();
    const Result result = pinwheel_result(test::pinwheel_regions());
    for (double dpi : {48.0, 96.0, 192.0}) {
      INFO("dpi " << dpi);
      write_figure(problem, result, (dir / "f.svg").string(), {600, 450, dpi});
      const SvgCheck svg = check_svg(dir / "f.svg");
      CHECK(svg.width == "600px");  // vector: no dpi
      CHECK(svg.height == "450px");
      write_figure(problem, result, (dir / "f.png").string(), {600, 450, dpi});
      const Image png = read_png(dir / "f.png");
      CHECK(cairo_image_surface_get_width(png.get()) == int(600 * dpi / 96));
      CHECK(cairo_image_surface_get_height(png.get()) == int(450 * dpi / 96));
      CHECK(ink(png.get()) > 0.1);  // the drawing scaled with it: the polygon's fill alone covers more
    }
  }
  const std::string square = test::shipped_problem("square-pinwheel.json");
  SECTION("solve --size --dpi, tradeoff --size, compare --size") {
    const test::CliRun solved = test::run_cli("solve " + square + " --svg " + (dir / "s.png").string() +
                                              " --size 640x480 --dpi 144");
    REQUIRE(solved.status == 0);
    const Image png = read_png(dir / "s.png");
    CHECK(cairo_image_surface_get_width(png.get()) == 960);
    CHECK(cairo_image_surface_get_height(png.get()) == 720);
    const std::string curve = test::shipped_problem("square-friction-mu0.5.json");
    const test::CliRun traded = test::run_cli("tradeoff " + curve + " --points 2 --out " + (dir / "t.json").string() +
                                              " --svg " + (dir / "t.svg").string() + " --size 700x500");
    REQUIRE(traded.status == 0);
    CHECK(check_svg(dir / "t.svg").width == "700px");
    CHECK(check_svg(dir / "t.svg").height == "500px");
    const test::CliRun compared = test::run_cli("compare " + test::shipped_problem("fig5a-quadrilateral.json") +
                                                " --html " + (dir / "c.html").string() + " --size 600x450");
    REQUIRE(compared.status == 0);
    const std::string page = test::slurp(dir / "c.html");
    std::size_t figures = 0;  // the paper method's and global's, inline
    for (std::size_t at = page.find("width=\"600px\" height=\"450px\""); at != std::string::npos;
         at = page.find("width=\"600px\" height=\"450px\"", at + 1))
      ++figures;
    CHECK(figures == 2);
  }
  SECTION("out of range: one line naming the option, exit 2") {
    const std::string png = " --svg " + (dir / "bad.png").string();
    for (const auto& [args, option] : std::vector<std::pair<std::string, std::string>>{
             {" --size 640", "--size"},
             {" --size 100x480", "--size"},
             {" --size 640x9000", "--size"},
             {" --size 640x-480", "--size"},
             {" --dpi 0", "--dpi"},
             {" --dpi 2000", "--dpi"},
             {" --size 8000x8000 --dpi 1200", "--dpi"}}) {  // a PNG of 10^5 pixels a side
      INFO(args);
      const test::CliRun run = test::run_cli("solve " + square + png + args);
      CHECK(run.status == 2);
      CHECK(run.err.find(option) != std::string::npos);
      CHECK(std::count(run.err.begin(), run.err.end(), '\n') == 1);
      CHECK_FALSE(fs::exists(dir / "bad.png"));
    }
  }
}

TEST_CASE("the hand's figure frames the object, its regions and fingers, and the annuli leave it, marked",
          "[figure][kinematics]") {
  const Problem p = hand_problem();
  const Result r = solve(p, Method::global);
  REQUIRE(r.status == Status::found);
  const fs::path dir = test::scratch_dir("figure-frame");
  write_figure(p, r, (dir / "hand.png").string());
  const Image png = read_png(dir / "hand.png");
  // The polygon's fill (0.93 grey: 238 in each channel, as cairo rounds it) bounds the object
  // on the canvas; the drawing area is left of the legend column, which
  // starts at 960 - 0.3 * 960 = 672.
  // A row or column of the object holds 20 pixels of the fill or more (an
  // anti-aliased dash may hit the grey in a pixel or two anywhere).
  std::vector<int> rows(720), columns(672);
  for (int y = 0; y < 720; ++y)
    for (int x = 0; x < 672; ++x)
      if ((pixel(png.get(), x, y) & 0xffffff) == 0xeeeeee) ++rows[y], ++columns[x];
  const auto span = [](const std::vector<int>& counts, int& lo, int& hi) {
    lo = int(counts.size()), hi = -1;
    for (int k = 0; k < int(counts.size()); ++k)
      if (counts[k] >= 20) lo = std::min(lo, k), hi = std::max(hi, k);
  };
  int x0, x1, y0, y1;
  span(columns, x0, x1);
  span(rows, y0, y1);
  REQUIRE(x1 > x0);
  // The object is 4 x 4 and the frame holds it with the bases (0.5 to 1.5
  // beyond it) and the elbows (to 1.13 and 0.63 beyond, by the law of
  // cosines: 6.6 x 6.1 in all, fitted into the 560 x 584 px the margins
  // leave, so the L is 338 px: 47% of the height). At least 40%, where the
  // annuli (14 x 11.5) left it 160 px, a fifth.
  const double share = double(y1 - y0) / 720;
  INFO("the object spans " << (x1 - x0) << " x " << (y1 - y0) << " px");
  CHECK(share > 0.4);
  CHECK(share < 0.5);  // and the bases and elbows are in the frame too

  Canvas canvas;
  const figure::Scene scene(p, r, canvas.cr.get(), {});
  std::size_t leaving = 0;
  for (const Finger& f : p.fingers) {
    const Vec2 c = scene.view()(f.workspace->center);
    CHECK(scene.visible(c));  // the bases are framed
    const double outer = f.workspace->radius * scene.view().scale();
    leaving += figure::circle_in_frame(scene, c, outer) == figure::InFrame::leaves;
  }
  CHECK(leaving == 3);  // every outer circle, radius 4 about a base beyond the object
}

TEST_CASE("where a circle crosses the frame: closed forms", "[figure]") {
  // Centre (100, 100), radius 50, canvas 120 x 1000: the side x = 120 at
  // y = 100 +- sqrt(50^2 - 20^2); a tangent circle touches once.
  const std::vector<Vec2> cut = figure::frame_crossings({100, 100}, 50, 120, 1000);
  REQUIRE(cut.size() == 2);
  const double h = std::sqrt(2500.0 - 400.0);
  CHECK(cut[0].isApprox(Vec2(120, 100 - h)));
  CHECK(cut[1].isApprox(Vec2(120, 100 + h)));
  CHECK(figure::frame_crossings({100, 100}, 20, 120, 1000).size() == 1);  // tangent to x = 120
  CHECK(figure::frame_crossings({100, 100}, 10, 120, 1000).empty());
  CHECK(figure::frame_crossings({100, 100}, 5000, 120, 1000).empty());  // the canvas inside the circle
}

TEST_CASE("the hand's links: base, elbow and fingertip, links of the hand block's lengths", "[figure][kinematics]") {
  const Problem p = hand_problem();
  const Result r = solve(p, Method::global);
  const std::vector<figure::Chain> chains = figure::hand_chains(p, r);
  // The file's hand block: bases (-0.5, 2), (5.5, 0.75), (0.75, 5.5), links 2.5 and 1.5.
  const std::vector<Vec2> bases{{-0.5, 2}, {5.5, 0.75}, {0.75, 5.5}};
  REQUIRE(chains.size() == 3);
  const double rounding = 1e-12;  // a few roundings of numbers near 5
  for (std::size_t i = 0; i < 3; ++i) {
    INFO("finger " << i);
    const figure::Chain& c = chains[i];
    CHECK(c.finger == i);
    CHECK((c.base - bases[i]).norm() < rounding);
    CHECK(std::abs((c.elbow - c.base).norm() - 2.5) < rounding);
    CHECK(std::abs((c.tip - c.elbow).norm() - 1.5) < rounding);
    const Edge& e = p.polygon.edge(p.fingers[i].edge);
    CHECK((c.tip - e.point_at((r.regions[i].s.lo + r.regions[i].s.hi) / 2)).norm() < rounding);
    // Bent away from the object: the elbow farther from the centre of mass
    // than its mirror image in the base-tip line.
    const Vec2 u = (c.tip - c.base) / (c.tip - c.base).norm(), rel = c.elbow - c.base;
    const Vec2 mirror = c.base + 2 * rel.dot(u) * u - rel;
    CHECK((c.elbow - p.center_of_mass).norm() > (mirror - p.center_of_mass).norm());
  }
  CHECK(figure::hand_chains(test::square_pinwheel(), pinwheel_result(test::pinwheel_regions())).empty());
  // A disk is any reach, not a chain; a tip out of reach has none.
  Problem disk = p;
  disk.fingers[0].workspace->inner_radius = 0;
  CHECK_FALSE(figure::chain_to(disk, 0, {0, 0.5}, p.center_of_mass));
  CHECK_FALSE(figure::chain_to(p, 0, {10, 10}, p.center_of_mass));
}

TEST_CASE("the legend lists what the canvas shows, and only that", "[figure]") {
  Canvas canvas;
  SECTION("the hand: cones, annuli leaving the frame, bases, links, the distance limit, the fixed end") {
    const Problem p = hand_problem();
    Result r = solve(p, Method::global);
    r.details = {};  // the construction's lines are the pinwheel's below
    const figure::Scene scene(p, r, canvas.cr.get(), {});
    CHECK(figure::key_texts(scene) == std::vector<std::string>{
                                          "friction cones at region ends", "workspace annuli",
                                          "where a workspace circle leaves the frame",
                                          "finger bases (workspace centres)",
                                          "hand links: base, elbow, tip",
                                          "distance limits between fingers", "region end fixed by a limit"});
  }
  SECTION("a concurrency point beyond the frame is not listed; its lines, across the canvas, are") {
    const Problem problem = test::square_pinwheel();
    for (const auto& [x, listed] : std::vector<std::pair<Vec2, bool>>{{{1, 1}, true}, {{1e3, 1e3}, false}}) {
      INFO("X at " << x.x() << ", " << x.y());
      Result r = pinwheel_result(test::pinwheel_regions());
      HeuristicDetails& d = r.details.emplace<HeuristicDetails>();
      d.subspace = pinwheel_subspace();
      d.choices = Algorithm2Choices{{}, x, std::nullopt, Vec2(-1, std::numeric_limits<double>::quiet_NaN()), std::nullopt};  // no Y
      const figure::Scene scene(problem, r, canvas.cr.get(), {});
      const std::vector<std::string> key = figure::key_texts(scene);
      REQUIRE(scene.construction().points.size() == 1);
      CHECK(scene.visible(scene.view()(x)) == listed);
      CHECK(std::count(key.begin(), key.end(), "X: where they meet") == (listed ? 1 : 0));
      CHECK(std::count_if(key.begin(), key.end(), [](const std::string& s) { return s.rfind("X: lines of action", 0) == 0; }) == 1);
      CHECK(std::none_of(key.begin(), key.end(), [](const std::string& s) { return s.find("workspace") != std::string::npos; }));
    }
  }
}
