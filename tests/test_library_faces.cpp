// library --faces (issue 28; docs/library.md, "Faces"): a face of one edge
// is that edge (the 12-gon's library on faces of one edge is its library on
// edges to the last bit, but for seconds), the rounded rectangle's library on
// its faces certified line by line by checks written here (every piece
// combination by the LP certificate, sampled grasps by the reference test)
// and its best lines listed by query from both stores, resume across edges
// and faces refused, and bad --faces.

#include <catch2/catch.hpp>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "fcregions/library.hpp"
#include "support/face_checks.hpp"
#include "support/random_problems.hpp"
#include "support/run_cli.hpp"

using namespace fcregions;
using nlohmann::json;
using fcregions::test::run_cli;
namespace fs = std::filesystem;

namespace {

const std::string k12gon = test::shipped_problem("regular-12gon.json");

std::vector<json> lines_of(const std::string& text) {
  std::vector<json> lines;
  std::istringstream in(text);
  for (std::string row; std::getline(in, row);)
    if (!row.empty()) lines.push_back(json::parse(row));
  return lines;
}

// The rounded rectangle with `k` edges a corner, written by the shipped
// script (problems/objects/make_rounded_rectangle.py) into `dir`.
std::string rounded_rectangle(std::size_t k, const fs::path& dir) {
  const std::string path = (dir / ("rounded-rectangle-" + std::to_string(k) + ".json")).string();
  const std::string script = (fs::path(test::source_dir()) / "problems" / "objects" / "make_rounded_rectangle.py").string();
  REQUIRE(std::system(("/usr/bin/python3 " + script + " " + std::to_string(k) + " " + path).c_str()) == 0);
  return path;
}

// The problem a line of library --faces solved: the object with a finger
// on each face of `assigned_faces` (a face of one edge is an edge), and the
// line's friction; and the line's regions.
std::pair<Problem, std::vector<Region>> line_problem(const Problem& object, const json& line) {
  Problem p = object;
  p.friction = line.at("friction");
  for (const json& f : line.at("assigned_faces")) {
    Finger finger{f[0], std::nullopt, std::nullopt, std::nullopt, std::nullopt};
    if (f[1] != f[0]) finger.face_last = f[1].get<std::size_t>();
    p.fingers.push_back(finger);
  }
  std::vector<Region> regions;
  for (const json& r : line.at("regions")) regions.push_back({r.at("finger"), {r.at("s")[0], r.at("s")[1]}});
  return {p, regions};
}

// Whether the face [first, last] holds edge e (it wraps around vertex 0 when last < first).
bool holds(const json& face, std::size_t e) {
  const std::size_t first = face[0], last = face[1];
  return first <= last ? first <= e && e <= last : e >= first || e <= last;
}

}  // namespace

TEST_CASE("library --faces 0 on the 12-gon (every face one edge) is its library on edges, to the last bit") {
  // The 12-gon turns by 30 degrees at every vertex: at 0 degrees every face
  // is one edge, [k, k], which is that edge (docs/formats.md, "Faces").
  const test::CliRun edges = run_cli("library " + k12gon + " --fingers 2 --jobs 1");
  const test::CliRun faces = run_cli("library " + k12gon + " --fingers 2 --jobs 1 --faces 0");
  REQUIRE(edges.status == 0);
  REQUIRE(faces.status == 0);
  CHECK_THAT(faces.err, Catch::Contains("on 12 faces (--faces 0)"));
  std::vector<json> a = lines_of(edges.out), b = lines_of(faces.out);
  REQUIRE(a.size() == 78);  // C(12 + 1, 2)
  REQUIRE(b.size() == a.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    INFO("line " << k + 1 << ": " << b[k].dump());
    CHECK(b[k].at("max_turn") == 0.0);
    json as_edges = json::array();
    for (const json& f : b[k].at("assigned_faces")) {
      CHECK(f[0] == f[1]);
      as_edges.push_back(f[0]);
    }
    b[k].erase("assigned_faces");
    b[k].erase("max_turn");
    b[k]["edges"] = as_edges;
    a[k].erase("seconds");
    b[k].erase("seconds");
    CHECK(b[k].dump() == a[k].dump());  // every number in shortest round-trip form: equal bits
  }
}

TEST_CASE("library --faces 10 on a rounded rectangle: every line certified, independently, and query lists the best") {
  // Corners of 16 edges turn by 5.625 degrees at each inner vertex and half
  // that where they meet the flat sides, so at 10 degrees the outline is one
  // smooth ring, cut into faces of at most 180 degrees of turning
  // (model/smooth_faces.hpp): two faces, each of more than one edge.
  const fs::path dir = test::scratch_dir("library-faces");
  const std::string object_file =
      (fs::path(test::source_dir()) / "problems" / "objects" / "rounded-rectangle.json").string();
  const Problem object = load_object(object_file);
  const std::string jsonl = (dir / "lib.jsonl").string(), sqlite = (dir / "lib.sqlite").string();
  const test::CliRun a = run_cli("library " + object_file + " --fingers 3 --faces 10 --jobs 2 --out " + sqlite);
  INFO(a.err);
  REQUIRE(a.status == 0);
  // The JSON Lines library is the SQLite one's lines (docs/library.md: byte
  // for byte what the run would write), without a second run.
  const test::CliRun all = run_cli("query " + sqlite + " --top 0 --json");
  REQUIRE(all.status == 0);
  std::ofstream(jsonl) << all.out;

  const test::CliRun listed = run_cli("faces " + object_file + " --max-turn 10 --json");
  REQUIRE(listed.status == 0);
  const json faces = json::parse(listed.out).at("faces");
  std::vector<json> spans;
  for (const json& f : faces) spans.push_back(f.at("face"));
  REQUIRE(spans.size() >= 2);
  CHECK(std::all_of(faces.begin(), faces.end(), [](const json& f) { return f.at("edges") > 1; }));

  const std::vector<json> lines = lines_of(test::slurp(jsonl));
  // Every multiset of three of the faces once: C(m + 2, 3).
  const std::size_t m = spans.size();
  REQUIRE(lines.size() == m * (m + 1) * (m + 2) / 6);
  test::Rng rng(28);
  std::size_t found = 0;
  for (const json& line : lines) {
    INFO(line.dump());
    REQUIRE(line.at("max_turn") == 10.0);
    for (const json& f : line.at("assigned_faces")) CHECK(std::find(spans.begin(), spans.end(), f) != spans.end());
    if (line.at("status") != "found") continue;
    ++found;
    REQUIRE(line.at("certified") == true);
    const auto [problem, regions] = line_problem(object, line);
    CHECK(test::require_every_combination_certified(problem, regions) >= 1);
    test::require_sampled_grasps_fc(rng, problem, regions, test::cases(200));
  }
  CHECK(found > 0);

  // The best lines, ranked: found ones by min_length, longest first.
  double longest = 0.0;
  for (const json& line : lines)
    if (line.at("status") == "found") longest = std::max(longest, line.at("min_length").get<double>());
  for (const std::string& library : {jsonl, sqlite}) {
    INFO(library);
    const test::CliRun q = run_cli("query " + library + " --top 3 --json");
    REQUIRE(q.status == 0);
    const std::vector<json> best = lines_of(q.out);
    REQUIRE(best.size() == std::min<std::size_t>(3, lines.size()));
    CHECK(best[0].at("min_length") == longest);
    for (std::size_t k = 0; k < best.size(); ++k) {
      CHECK(best[k].at("assigned_faces") == lines[k].at("assigned_faces"));
      if (k > 0) CHECK(best[k - 1].at("min_length") >= best[k].at("min_length"));
    }
    const test::CliRun table = run_cli("query " + library + " --top 3");
    CHECK_THAT(table.out, Catch::Contains("faces  regions") && Catch::Contains("  f"));

    // --edge E: a finger on the face that holds edge E; twice, two fingers on it.
    const std::size_t e = object.polygon.size() - 1;  // on a face that wraps around vertex 0, or ends there
    for (int count : {1, 2}) {
      std::size_t want = 0;
      for (const json& line : lines) {
        const json& assigned = line.at("assigned_faces");
        want += std::count_if(assigned.begin(), assigned.end(), [&](const json& f) { return holds(f, e); }) >= count;
      }
      const std::string edge = " --edge " + std::to_string(e);
      const test::CliRun on = run_cli("query " + library + " --top 0 --json" + edge + (count == 2 ? edge : ""));
      INFO("--edge " << e << " x" << count << ": " << on.err);
      CHECK(lines_of(on.out).size() == want);
    }
  }
  // report draws edges: a library on faces is refused in one line, not misdrawn.
  const test::CliRun report = run_cli("report " + sqlite + " --html " + (dir / "report.html").string());
  CHECK(report.status == 2);
  CHECK_THAT(report.err, Catch::Contains("assigned_faces: is a line of library --faces"));
}

TEST_CASE("a library on edges and one on faces are other runs: resuming one with the other is refused") {
  const fs::path dir = test::scratch_dir("library-faces-resume");
  for (const char* out : {"lib.jsonl", "lib.sqlite"}) {
    const std::string path = (dir / out).string();
    REQUIRE(run_cli("library " + k12gon + " --fingers 1 --out " + path).status == 1);  // one finger: no regions
    const std::string before = test::slurp(path);
    const test::CliRun r = run_cli("library " + k12gon + " --fingers 1 --faces 0 --out " + path);
    INFO(r.err);
    CHECK(r.status == 2);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK_THAT(r.err, Catch::Contains(std::string(out) == "lib.jsonl"
                                          ? "line 1: was written for another run (on edges, this run's is --faces 0)"
                                          : "meta.max_turn: was written for another run"));
    CHECK(test::slurp(path) == before);
  }
}

TEST_CASE("library --faces out of 0 to 180 degrees, not a number, or with too many assignments is bad input naming it") {
  const fs::path dir = test::scratch_dir("library-faces-bad");
  const std::string out = (dir / "never.jsonl").string();
  for (const char* flags : {"--faces -1", "--faces 180.5", "--faces ten", "--faces nan", "--faces inf", "--faces",
                            "--faces 10 --fingers 40"}) {
    INFO(flags);
    const std::string fingers = std::string(flags).find("--fingers") == std::string::npos ? " --fingers 2" : "";
    const test::CliRun r = run_cli("library " + k12gon + fingers + " " + flags + " --out " + out);
    CHECK(r.status == 2);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK_THAT(r.err, Catch::StartsWith("error: ") &&
                          Catch::Contains(std::string(flags).find("40") == std::string::npos ? "--faces" : "faces make more"));
    CHECK_FALSE(fs::exists(out));
  }
}

TEST_CASE("the shipped rounded rectangle is its script's output") {
  const fs::path dir = test::scratch_dir("library-faces-script");
  CHECK(test::slurp(rounded_rectangle(16, dir)) ==
        test::slurp(fs::path(test::source_dir()) / "problems" / "objects" / "rounded-rectangle.json"));
}
