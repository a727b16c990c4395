// The grasp library (library.hpp, `fcregions library`): enumeration, pruning,
// sharding, parallel runs, resume, and --min-quality.

#include <sqlite3.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "fcregions/closure.hpp"
#include "fcregions/library.hpp"
#include "library/library_json.hpp"
#include "model/problem_json.hpp"
#include "support/random_problems.hpp"
#include "support/run_cli.hpp"
#include "support/wrench_hull.hpp"

using namespace fcregions;
using fcregions::test::run_cli;
using fcregions::test::shipped_problem;
using fcregions::test::slurp;
using fcregions::test::complete_lines_of;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// Method of the library runs that check files, shards, threads and resume:
// all methods share that machinery, and the heuristic builds the 12-gon
// library in under a second (optimize takes 25 s).
const std::string kMethod = "heuristic";

// Binomial coefficients by Pascal's triangle: independent of the product
// formula in library.cpp.
std::uint64_t binomial(std::size_t n, std::size_t k) {
  std::vector<std::vector<std::uint64_t>> c(n + 1, std::vector<std::uint64_t>(n + 1, 0));
  for (std::size_t i = 0; i <= n; ++i) {
    c[i][0] = 1;
    for (std::size_t j = 1; j <= i; ++j) c[i][j] = c[i - 1][j - 1] + c[i - 1][j];
  }
  return c[n][k];
}

// The lines with "seconds" (wall time, the one field that may differ) removed.
std::vector<std::string> without_seconds(const std::string& text) {
  std::vector<std::string> out;
  for (const std::string& line : complete_lines_of(text)) {
    json j = json::parse(line);
    j.erase("seconds");
    out.push_back(j.dump());
  }
  return out;
}

// Whether unit directions at these angles (radians) positively span the
// plane: no angular gap between consecutive directions of pi or more.
bool directions_span(std::vector<double> angles) {
  constexpr double kTwoPi = 6.283185307179586;
  for (double& a : angles) a = std::fmod(std::fmod(a, kTwoPi) + kTwoPi, kTwoPi);
  std::sort(angles.begin(), angles.end());
  double gap = angles.front() + kTwoPi - angles.back();
  for (std::size_t i = 1; i < angles.size(); ++i) gap = std::max(gap, angles[i] - angles[i - 1]);
  return gap < kTwoPi / 2 - 1e-9;
}

const std::string k12gon = shipped_problem("regular-12gon.json");

// The fingers of the library the file, shard, thread and resume checks
// share: four (1365 assignments); three (364) when the cases are scaled
// down, as under the sanitizers, where every run costs ten times as much.
std::size_t library_fingers() { return test::case_scale < 1 ? 3 : 4; }

// The fingers of the --min-quality libraries: three (364 assignments, 180
// pruned); two (78, 60 pruned, 6 with regions at q = 0.05) when the cases
// are scaled down.
std::size_t quality_fingers() { return test::case_scale < 1 ? 2 : 3; }

std::string library_command(const std::string& extra) {
  return "library " + k12gon + " --fingers " + std::to_string(library_fingers()) + " --method " + kMethod + " " +
         extra;
}

}  // namespace

TEST_CASE("assignments are the multisets of edges, in lexicographic order, as many as the closed form says") {
  for (std::size_t n = 1; n <= 7; ++n)
    for (std::size_t fingers = 1; fingers <= 5; ++fingers) {
      INFO(n << " edges, " << fingers << " fingers");
      const std::vector<Assignment> all = edge_assignments(n, fingers);
      CHECK(all.size() == binomial(n + fingers - 1, fingers));
      CHECK(assignment_count(n, fingers) == all.size());
      for (const Assignment& a : all) {
        CHECK(a.size() == fingers);
        CHECK(std::is_sorted(a.begin(), a.end()));
        CHECK(a.back() < n);
      }
      CHECK(std::adjacent_find(all.begin(), all.end(), std::greater_equal<>()) == all.end());
    }
  CHECK(assignment_count(12, 4) == 1365);
  CHECK(assignment_count(64, 64) == std::numeric_limits<std::uint64_t>::max());
}

TEST_CASE("K shards cover every assignment exactly once") {
  const std::vector<Assignment> all = edge_assignments(6, 3);
  for (std::size_t k = 1; k <= 7; ++k) {
    std::multiset<Assignment> covered;
    for (std::size_t i = 0; i < k; ++i)
      for (const Assignment& a : shard_of(all, Shard{i, k})) covered.insert(a);
    CHECK(covered == std::multiset<Assignment>(all.begin(), all.end()));
  }
}

TEST_CASE("a shard is written I/K with 1 <= I <= K") {
  const auto s = shard_from_string("2/3");
  REQUIRE(s);
  CHECK(s->index == 1);
  CHECK(s->count == 3);
  CHECK(to_string(*s) == "2/3");
  for (const char* bad : {"0/3", "4/3", "3", "/3", "1/", "a/b", "1/0", "-1/2", "1/2/3", " 1/2"}) {
    INFO(bad);
    CHECK_FALSE(shard_from_string(bad));
  }
}

TEST_CASE("an object file's fingers are ignored, even when they are bad or absent") {
  json j = read_json_file(k12gon);
  j["fingers"] = json::array({{{"edge", 99}}});
  CHECK(parse_object(j, "x").fingers.empty());
  j.erase("fingers");
  CHECK(parse_object(j, "x").polygon.size() == 12);
  j["polygon"] = json::array({{0, 0}, {1, 0}});
  CHECK_THROWS_AS(parse_object(j, "x"), InputError);
}

TEST_CASE("exactly the assignments whose forces cannot span the plane are pruned, before solving") {
  const Problem object = load_object(k12gon);
  const double phi = std::atan(object.friction), kDegree = std::acos(-1.0) / 180;
  for (const Assignment& edges : edge_assignments(12, 3)) {
    // The inward normal of edge k of this counter-clockwise 12-gon points at
    // 30k + 15 + 180 degrees; the primitive forces are at +-phi from it.
    std::vector<double> angles;
    for (std::size_t e : edges)
      for (double side : {-1.0, 1.0}) angles.push_back((30.0 * e + 195.0) * kDegree + side * phi);
    const LibraryEntry entry = solve_assignment(object, edges, LibraryOptions{Method::global, std::nullopt, 1, {}, std::nullopt});
    INFO(json(edges).dump());
    CHECK(entry.pruned == !directions_span(angles));
    if (entry.pruned) {
      CHECK(entry.result.status == Status::none);
      CHECK_THAT(entry.result.reason, Catch::Contains("pruned"));
      CHECK(std::holds_alternative<std::monostate>(entry.result.details));  // nothing was solved
    }
  }
}

TEST_CASE("an assignment too large for the method is a refused line, not a failed run") {
  const Problem object = load_object(k12gon);
  // Eight fingers on edge 0 can be ordered in 8! ways; with one on the
  // opposite edge the forces span the plane, so it is not pruned.
  const Assignment edges{0, 0, 0, 0, 0, 0, 0, 0, 6};
  const LibraryEntry entry = solve_assignment(object, edges, LibraryOptions{Method::lp, std::nullopt, 1, {}, std::nullopt});
  CHECK_FALSE(entry.pruned);
  CHECK(entry.result.status == Status::refused);
  CHECK_THAT(entry.result.reason, Catch::Contains("ordered in 40320 ways"));
  const json line = to_json(entry, object);
  CHECK(line["status"] == "refused");
  CHECK(line["refusal"] == json({{"count", "finger_orders"}, {"value", 40320}, {"limit", 5040}}));
  CHECK(line["edges"] == json(edges));
  const RankKey key = rank_key(line);  // a refused line reads back, ranked with those without regions
  CHECK_FALSE(key.found);
  CHECK(key.edges == edges);
  // The global method takes the eight as one order: they are interchangeable.
  const LibraryEntry global = solve_assignment(object, edges, LibraryOptions{Method::global, std::nullopt, 1, {}, std::nullopt});
  CHECK(global.result.status != Status::refused);
  CHECK_FALSE(global.result.failed_certificate());
}

TEST_CASE("a given friction replaces the object's for every finger") {
  const Problem object = load_object(k12gon);
  const Problem p = assignment_problem(object, {0, 0, 5}, 0.0);
  REQUIRE(p.fingers.size() == 3);
  CHECK(p.fingers[1].edge == 0);
  CHECK(p.friction_of(2) == 0.0);
  CHECK(assignment_problem(object, {1}, std::nullopt).friction_of(0) == object.friction);
  // Frictionless, three fingers cannot be FC: everything is pruned or none.
  for (const Assignment& edges : edge_assignments(12, 3))
    CHECK(solve_assignment(object, edges, LibraryOptions{Method::global, 0.0, 1, {}, std::nullopt}).result.status == Status::none);
}

TEST_CASE("the 12-gon library of four friction fingers: every assignment once, ranked, found ones certified") {
  const std::size_t fingers = library_fingers();
  const std::uint64_t assignments = binomial(12 + fingers - 1, fingers);
  // One plain run, shared by the sections (Catch2 enters the case once per section).
  static const fs::path dir = test::scratch_dir("library");
  static const test::CliRun run = run_cli(library_command("--jobs 1 --out " + (dir / "all.jsonl").string()));
  INFO(run.err);
  REQUIRE(run.status == 0);
  const std::vector<std::string> lines = complete_lines_of(slurp(dir / "all.jsonl"));
  REQUIRE(lines.size() == assignments);
  std::set<Assignment> seen;
  std::size_t pruned = 0, found = 0;
  RankKey previous;
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const json j = json::parse(lines[k]);
    INFO(lines[k]);
    const RankKey key = rank_key(j);
    CHECK(seen.insert(key.edges).second);
    if (k > 0) CHECK(ranks_before(previous, key));
    previous = key;
    CHECK(j["method"] == kMethod);
    CHECK(j["friction"] == 0.3);
    if (j["status"] == "found") {
      ++found;
      CHECK(j["certified"] == true);
      for (std::size_t i = 0; i < fingers; ++i) CHECK(j["regions"][i]["edge"] == key.edges[i]);
    } else {
      CHECK(j["reason"].get<std::string>().size() > 0);
    }
    pruned += j["pruned"].get<bool>();
  }
  CHECK(found > 0);
  CHECK(pruned > 0);
  // One summary line, and no progress bar: stderr is not a terminal here.
  CHECK(std::count(run.err.begin(), run.err.end(), '\n') == 1);
  CHECK_THAT(run.err, Catch::Contains(std::to_string(assignments) + " assignments") &&
                          Catch::Contains(std::to_string(pruned) + " pruned") &&
                          Catch::Contains(std::to_string(found) + " with regions"));

  SECTION("two threads write the same file as one") {
    const test::CliRun two = run_cli(library_command("--jobs 2 --out " + (dir / "two.jsonl").string()));
    REQUIRE(two.status == 0);
    CHECK(without_seconds(slurp(dir / "two.jsonl")) == without_seconds(slurp(dir / "all.jsonl")));
  }

  SECTION("shards 1/3, 2/3, 3/3 are disjoint, and merged they are the unsharded run") {
    std::string merged;
    std::size_t total = 0;
    for (int i = 1; i <= 3; ++i) {
      const fs::path shard = dir / ("shard" + std::to_string(i) + ".jsonl");
      const std::string flag = "--shard " + std::to_string(i) + "/3 --out " + shard.string();
      REQUIRE(run_cli(library_command(flag)).status == 0);
      const std::string text = slurp(shard);
      total += complete_lines_of(text).size();
      merged += text;
    }
    CHECK(total == lines.size());
    // The merge docs/library.md shows: concatenate, then let a run over the
    // whole space re-rank it (everything is already there: nothing is solved).
    std::ofstream(dir / "merged.jsonl") << merged;
    const test::CliRun merge = run_cli(library_command("--out " + (dir / "merged.jsonl").string()));
    REQUIRE(merge.status == 0);
    CHECK_THAT(merge.err, Catch::Contains(std::to_string(assignments) + " resumed, 0 solved"));
    CHECK(without_seconds(slurp(dir / "merged.jsonl")) == without_seconds(slurp(dir / "all.jsonl")));
  }

  SECTION("an interrupted run resumes without recomputing what is written") {
    // What an interruption leaves: complete lines, then a torn one.
    const std::string text = slurp(dir / "all.jsonl");
    const std::size_t kept = lines.size() * 3 / 8;  // 511 of 1365, 136 of 364
    std::string cut;
    for (std::size_t k = 0; k < kept; ++k) cut += lines[k] + "\n";
    cut += lines[kept].substr(0, lines[kept].size() / 2);
    std::ofstream(dir / "resumed.jsonl") << cut;
    const test::CliRun resumed = run_cli(library_command("--jobs 2 --out " + (dir / "resumed.jsonl").string()));
    REQUIRE(resumed.status == 0);
    CHECK_THAT(resumed.err, Catch::Contains(std::to_string(kept) + " resumed, " +
                                            std::to_string(assignments - kept) + " solved"));
    const std::string after = slurp(dir / "resumed.jsonl");
    CHECK(without_seconds(after) == without_seconds(text));
    // The resumed lines are the old ones, byte for byte, times included.
    const std::vector<std::string> after_lines = complete_lines_of(after);
    const std::set<std::string> now(after_lines.begin(), after_lines.end());
    for (std::size_t k = 0; k < kept; ++k) CHECK(now.count(lines[k]));
    for (const auto& entry : fs::directory_iterator(dir)) CHECK(entry.path().extension() != ".tmp");
  }

  SECTION("a file of another run is refused and left alone") {
    const std::string file = (dir / "all.jsonl").string(), before = slurp(file);
    for (const std::string& cmd : {library_command("--shard 2/3 --out " + file),
                                   library_command("--friction 0.5 --out " + file),
                                   "library " + k12gon + " --fingers " + std::to_string(fingers - 1) +
                                       " --method " + kMethod + " --out " + file}) {
      INFO(cmd);
      const test::CliRun refused = run_cli(cmd);
      CHECK(refused.status == 2);
      CHECK(std::count(refused.err.begin(), refused.err.end(), '\n') == 1);
      CHECK_THAT(refused.err, Catch::StartsWith("error: " + file + ": line "));
      CHECK(slurp(file) == before);
    }
    // A broken line that is not the last is not an interruption's doing.
    const std::string corrupt = (dir / "corrupt.jsonl").string();
    std::ofstream(corrupt) << lines[0] << "\n{\"edges\": [0, 0\n" << lines[1] << "\n";
    const std::string corrupt_before = slurp(corrupt);
    const test::CliRun refused = run_cli(library_command("--out " + corrupt));
    CHECK(refused.status == 2);
    CHECK(refused.err == "error: " + corrupt + ": line 2: is not JSON\n");
    CHECK(slurp(corrupt) == corrupt_before);
  }
}

TEST_CASE("the 12-gon library is certified line by line with lp and with global, the default method") {
  for (const char* method : {"lp", "global"}) {
    INFO(method);
    const std::size_t fingers = library_fingers();
    const test::CliRun run = run_cli("library " + k12gon + " --fingers " + std::to_string(fingers) + " --method " + method);
    INFO(run.err);
    CHECK(run.status == 0);
    const std::vector<std::string> lines = complete_lines_of(run.out);
    CHECK(lines.size() == binomial(12 + fingers - 1, fingers));
    std::size_t uncertified = 0;
    for (const std::string& line : lines) {
      const json j = json::parse(line);
      if (j["status"] == "found" && j["certified"] != true) {
        if (++uncertified <= 3) UNSCOPED_INFO("not certified: " << j["edges"].dump());
      }
    }
    CHECK(uncertified == 0);
  }
}

TEST_CASE("library options that make no sense are bad input, and nothing is written") {
  const fs::path dir = test::scratch_dir("library-bad");
  const std::string out = (dir / "never.jsonl").string();
  for (const char* flags : {"--fingers 0", "--fingers 4 --shard 4/3", "--fingers 4 --shard x",
                                   "--fingers 4 --friction -1", "--fingers 4 --method fastest",
                                   "--fingers 40", "--fingers 4 --details most", "--fingers 4 --min-quality -1",
                                   "--fingers 4 --min-quality nan", "--fingers 4 --min-quality inf"}) {
    INFO(flags);
    const test::CliRun r = run_cli("library " + k12gon + " " + std::string(flags) + " --out " + out);
    CHECK(r.status == 2);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK_THAT(r.err, Catch::StartsWith("error: "));
    CHECK_FALSE(fs::exists(out));
  }
}

TEST_CASE("a resumed line whose regions failed their certificate is solved again, reported, and exits 3") {
  const fs::path dir = test::scratch_dir("library-uncertified");
  const std::string file = (dir / "pairs.jsonl").string();
  const std::string command = "library " + k12gon + " --fingers 2 --out " + file;
  REQUIRE(run_cli(command).status == 0);
  const std::string original = slurp(file);
  const std::vector<std::string> lines = complete_lines_of(original);
  REQUIRE(lines.size() == binomial(12 + 2 - 1, 2));
  // Hand-write what a buggy run would have left: the best line, found but
  // not certified (certified false, or no certified field at all).
  for (const bool field : {true, false}) {
    INFO("certified field present: " << field);
    json bad = json::parse(lines[0]);
    REQUIRE(bad["status"] == "found");
    if (field)
      bad["certified"] = false;
    else
      bad.erase("certified");
    CHECK(failed_certificate(bad));
    CHECK_FALSE(rank_key(bad).found);
    std::string text = bad.dump() + "\n";
    for (std::size_t k = 1; k < lines.size(); ++k) text += lines[k] + "\n";
    std::ofstream(file) << text;
    const test::CliRun resumed = run_cli(command);
    CHECK(resumed.status == 3);
    CHECK_THAT(resumed.err, Catch::Contains("77 resumed, 1 solved"));
    CHECK_THAT(resumed.err, Catch::Contains("BUG: ") &&
                                Catch::Contains("dropped and solved again (line 1 " + bad["edges"].dump() + ")"));
    // Solved again, the line is the certified one of the first run.
    CHECK(without_seconds(slurp(file)) == without_seconds(original));
    const test::CliRun again = run_cli(command);
    CHECK(again.status == 0);
    CHECK_THAT(again.err, Catch::Contains("78 resumed, 0 solved"));
  }
}

namespace {

// qhull's epsilon (tests/support/wrench_hull.hpp, torques over L) of the
// grasp, 0 when the origin is not inside the hull.
double qhull_epsilon(const GraspModel& model, const std::vector<double>& t) {
  return std::max(0.0, test::hull_quality(test::scaled_wrenches(model, t)));
}

// The least qhull epsilon over the 2^N corner grasps of a line's regions:
// the region set's worst quality (docs/quality.md, Theorem 2, checked against
// corners and samples in test_quality.cpp), computed without box_quality.
double corner_min_epsilon(const Problem& object, const json& line) {
  const Problem p = assignment_problem(object, line.at("edges").get<Assignment>(), std::nullopt);
  const GraspModel model = build_grasp_model(p);
  const json& regions = line.at("regions");
  double least = INFINITY;
  for (std::size_t mask = 0; mask < (std::size_t{1} << regions.size()); ++mask) {
    std::vector<double> t;
    for (std::size_t i = 0; i < regions.size(); ++i) t.push_back(regions[i].at("s")[(mask >> i) & 1].get<double>());
    least = std::min(least, qhull_epsilon(model, t));
  }
  return least;
}

// Every line of a --min-quality q run of `object`: min_quality q on each;
// found lines certified, their quality at least q by the independent corner
// minimum (within qhull's 1e-9 agreement of test_quality.cpp), their epsilon
// that minimum. Returns the number of found lines.
std::size_t check_quality_lines(const Problem& object, const std::vector<std::string>& lines, double q) {
  std::size_t found = 0;
  for (const std::string& text : lines) {
    const json line = json::parse(text);
    INFO(text);
    CHECK(line.at("min_quality") == q);
    if (line.at("status") != "found") {
      CHECK_FALSE(line.contains("quality"));
      // Without regions only the method's counters, though the threshold
      // stage started from a force-closure box (schema/result.schema.json).
      for (const char* construction : {"subspace", "subspace_min_length", "choices", "alternative", "from_lp_box",
                                       "nlopt", "order", "glpk", "bounding_sets", "search"})
        CHECK_FALSE(line.contains(construction));
      continue;
    }
    ++found;
    CHECK(line.at("certified") == true);
    CHECK(line.at("threshold").at("min_quality") == q);
    const double epsilon = line.at("quality").at("epsilon").get<double>(), corners = corner_min_epsilon(object, line);
    CHECK(epsilon >= q);
    CHECK(corners >= q - 1e-9);
    CHECK(std::abs(epsilon - corners) <= 1e-9);
    CHECK(line.at("quality").at("torque_scale") == object.length_scale());
  }
  return found;
}

}  // namespace

TEST_CASE("library --min-quality q: every line records q, every found line has quality >= q, resumes check q",
          "[library][quality]") {
  // One run at q, shared by the sections (Catch2 enters the case once per
  // section); no section writes its file but to refuse a run, which leaves it.
  static const fs::path dir = test::scratch_dir("library-quality");
  const Problem object = load_object(k12gon);
  const double q = 0.05;
  const std::string file = (dir / "q.jsonl").string();
  const std::size_t fingers = quality_fingers();
  const std::string by_heuristic = " --fingers " + std::to_string(fingers) + " --method heuristic";
  const std::string command = "library " + k12gon + by_heuristic;
  static const test::CliRun run = run_cli(command + " --min-quality 0.05 --out " + file);
  INFO(run.err);
  REQUIRE(run.status == 0);
  static const std::string original = slurp(file);
  const std::vector<std::string> lines = complete_lines_of(original);
  REQUIRE(lines.size() == binomial(12 + fingers - 1, fingers));
  // Some assignments keep q and some do not (the 12-gon with mu = 0.3).
  const std::size_t found = check_quality_lines(object, lines, q);
  CHECK(found > 0);
  const std::size_t pruned = static_cast<std::size_t>(
      std::count_if(lines.begin(), lines.end(), [](const std::string& l) { return json::parse(l).at("pruned") == true; }));
  CHECK(pruned == (fingers == 3 ? 180 : 60));
  CHECK(found < lines.size() - pruned);

  SECTION("global, on two fingers") {
    const test::CliRun global = run_cli("library " + k12gon + " --fingers 2 --min-quality 0.1");
    CHECK(global.status == 0);
    CHECK(check_quality_lines(object, complete_lines_of(global.out), 0.1) > 0);
  }

  SECTION("an object file's min_quality is the run's, as --min-quality gives it") {
    json j = read_json_file(k12gon);
    j["min_quality"] = q;
    const std::string object_file = (dir / "regular-12gon.json").string();
    std::ofstream(object_file) << j.dump();
    const test::CliRun from_file = run_cli("library " + object_file + by_heuristic);
    CHECK(from_file.status == 0);
    CHECK(without_seconds(from_file.out) == without_seconds(original));
    // Another torque scale is another run: its epsilons are of other wrenches.
    j.erase("min_quality");
    j["torque_scale"] = 0.2;
    std::ofstream(object_file) << j.dump();
    const test::CliRun rho = run_cli("library " + object_file + by_heuristic + " --min-quality 0.05 "
                                     "--out " + file);
    CHECK(rho.status == 2);
    CHECK(std::count(rho.err.begin(), rho.err.end(), '\n') == 1);
    CHECK_THAT(rho.err, Catch::Contains(".quality.torque_scale: is 0.1") && Catch::Contains("this run's is 0.2"));
    CHECK(slurp(file) == original);
    j.erase("torque_scale");
    j["min_quality"] = q;
    std::ofstream(object_file) << j.dump();
    // --min-quality overrides it.
    const test::CliRun overridden =
        run_cli("library " + object_file + by_heuristic + " --min-quality 0.02");
    CHECK(overridden.status == 0);
    check_quality_lines(object, complete_lines_of(overridden.out), 0.02);
  }

  SECTION("the same q resumes every line; another q, or none, is refused in one line and the file kept") {
    const test::CliRun again = run_cli(command + " --min-quality 0.05 --out " + file);
    CHECK(again.status == 0);
    CHECK_THAT(again.err, Catch::Contains(std::to_string(lines.size()) + " resumed, 0 solved"));
    for (const char* other : {"", " --min-quality 0.1", " --min-quality 0"}) {
      INFO("other: '" << other << "'");
      const test::CliRun refused = run_cli(command + other + " --out " + file);
      CHECK(refused.status == 2);
      CHECK(std::count(refused.err.begin(), refused.err.end(), '\n') == 1);
      CHECK_THAT(refused.err, Catch::Contains("line 1: was written for another run (its min_quality is 0.05, this "
                                              "run's is "));
      CHECK(slurp(file) == original);
    }
  }

  SECTION("lines written before lines recorded min_quality: 0, or a found line's threshold") {
    // The q = 0 fixture of the previous implementation (no quality, no
    // min_quality) resumes whole at q = 0 and is refused at q > 0.
    const std::string old_file = (dir / "old.jsonl").string();
    fs::copy_file(fs::path(test::source_dir()) / "tests" / "fixtures" / "library-regular-12gon-2-global.jsonl",
                  old_file);
    const std::string pairs = "library " + k12gon + " --fingers 2 --out " + old_file;
    const test::CliRun resumed = run_cli(pairs);
    CHECK(resumed.status == 0);
    CHECK_THAT(resumed.err, Catch::Contains("78 resumed, 0 solved"));
    const test::CliRun refused = run_cli(pairs + " --min-quality 0.1");
    CHECK(refused.status == 2);
    CHECK_THAT(refused.err, Catch::Contains("its min_quality is 0.0, this run's is 0.1"));
    // A found line of a q run without its min_quality field is still that q run's.
    json line = json::parse(lines[0]);
    REQUIRE(line.at("status") == "found");
    line.erase("min_quality");
    CHECK(line_min_quality(line) == q);
    const std::string mixed_file = (dir / "mixed.jsonl").string();
    std::ofstream(mixed_file) << line.dump() << "\n";
    const test::CliRun mixed = run_cli(command + " --out " + mixed_file);
    CHECK(mixed.status == 2);
    CHECK_THAT(mixed.err, Catch::Contains("its min_quality is 0.05, this run's is 0.0"));
  }

  SECTION("compact lines keep the quality's epsilon and torque_scale") {
    for (const char* details : {"summary", "none"}) {
      INFO(details);
      const test::CliRun compact = run_cli(command + " --min-quality 0.05 --details " + details);
      CHECK(compact.status == 0);
      const std::vector<std::string> short_lines = complete_lines_of(compact.out);
      REQUIRE(short_lines.size() == lines.size());
      for (std::size_t k = 0; k < lines.size(); ++k) {
        const json full = json::parse(lines[k]), line = json::parse(short_lines[k]);
        CHECK(line.at("min_quality") == q);
        if (!full.contains("quality")) {
          CHECK_FALSE(line.contains("quality"));
          continue;
        }
        CHECK(line.at("quality") == json{{"epsilon", full["quality"]["epsilon"]},
                                         {"torque_scale", full["quality"]["torque_scale"]}});
      }
    }
  }
}

TEST_CASE("an SQLite library records min_quality in meta: another q is refused, an old meta means 0, query filters",
          "[library][quality]") {
  const fs::path dir = test::scratch_dir("library-quality-sqlite");
  const std::size_t fingers = quality_fingers();
  const std::string command = "library " + k12gon + " --fingers " + std::to_string(fingers) + " --method heuristic";
  const std::string db = (dir / "q.sqlite").string(), jsonl = (dir / "q.jsonl").string();
  REQUIRE(run_cli(command + " --min-quality 0.05 --out " + db).status == 0);
  REQUIRE(run_cli(command + " --min-quality 0.05 --out " + jsonl).status == 0);
  const test::CliRun again = run_cli(command + " --min-quality 0.05 --out " + db);
  CHECK(again.status == 0);
  CHECK_THAT(again.err,
             Catch::Contains(std::to_string(binomial(12 + fingers - 1, fingers)) + " resumed, 0 solved"));
  const test::CliRun refused = run_cli(command + " --out " + db);
  CHECK(refused.status == 2);
  CHECK(std::count(refused.err.begin(), refused.err.end(), '\n') == 1);
  CHECK_THAT(refused.err, Catch::Contains("meta.min_quality: was written for another run (min_quality is 0.05, "
                                          "this run's is 0.0)"));

  SECTION("query --min-quality: the lines whose epsilon is at least X, as a scan of the JSON Lines file says") {
    const std::vector<std::string> lines = complete_lines_of(slurp(jsonl));
    for (const double x : {0.0, 0.05, 0.06, 0.08, 1.0}) {
      INFO("x " << x);
      std::vector<std::string> expected;
      for (const std::string& text : lines) {
        const json line = json::parse(text);
        if (line.contains("quality") && line["quality"]["epsilon"].get<double>() >= x) expected.push_back(text);
      }
      std::ostringstream flag;
      flag << x;
      const test::CliRun query = run_cli("query " + db + " --top 0 --json --min-quality " + flag.str());
      CHECK(query.status == (expected.empty() ? 1 : 0));
      CHECK(without_seconds(query.out) == without_seconds([&] {
              std::string text;
              for (const std::string& e : expected) text += e + "\n";
              return text;
            }()));
    }
  }

  SECTION("a library whose meta has no min_quality (written before it did) is a q = 0 run's") {
    const std::string old = (dir / "old.sqlite").string();
    REQUIRE(run_cli("library " + k12gon + " --fingers 2 --method heuristic --out " + old).status == 0);
    sqlite3* handle = nullptr;
    REQUIRE(sqlite3_open(old.c_str(), &handle) == SQLITE_OK);
    CHECK(sqlite3_exec(handle, "DELETE FROM meta WHERE key = 'min_quality'", nullptr, nullptr, nullptr) == SQLITE_OK);
    CHECK(sqlite3_changes(handle) == 1);
    sqlite3_close(handle);
    for (const char* flag : {"", " --min-quality 0"}) {
      INFO("flag '" << flag << "'");
      const test::CliRun resumed =
          run_cli("library " + k12gon + " --fingers 2 --method heuristic" + flag + " --out " + old);
      CHECK(resumed.status == 0);
      CHECK_THAT(resumed.err, Catch::Contains("78 resumed, 0 solved"));
    }
    const test::CliRun other =
        run_cli("library " + k12gon + " --fingers 2 --method heuristic --min-quality 0.1 --out " + old);
    CHECK(other.status == 2);
    CHECK_THAT(other.err, Catch::Contains("meta.min_quality"));
  }
}
