// The fcregions command: exit statuses, one-line errors, nothing written on
// bad input (README.md "Commands").

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>

#include "io/result_json.hpp"
#include "fcregions/solve.hpp"
#include "base/tolerance.hpp"
#include "support/closed_forms.hpp"
#include "support/run_cli.hpp"
#include "closure/certificate.hpp"
#include "constraints/constraints.hpp"

namespace fs = std::filesystem;

namespace {

using fcregions::test::CliRun;
using fcregions::test::run_cli;
using fcregions::test::shipped_problem;

fs::path write(const std::string& name, const std::string& text) {
  static const fs::path dir = fcregions::test::scratch_dir("cli-test");
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p;
}

std::size_t lines(const std::string& s) { return std::count(s.begin(), s.end(), '\n'); }

const char* kSquare = R"({"polygon": [[-1,-1],[1,-1],[1,1],[-1,1]], "fingers": [{"edge": 1}, {"edge": 7}]})";

// Eight fingers on the bottom edge of a square of side 3 and one on the top,
// friction 0.5. The paper's methods would solve 8! = 40320 orders of the
// eight; the global method takes them as one (they are interchangeable).
// The answer is 3/8: eight regions share an edge of length 3, and any
// position of the top finger lies within 3/8 < 0.5 * 3 of every point of the
// bottom region under it, an antipodal FC pair (so every grasp is FC).
const char* kEightOnOneEdge = R"({"polygon": [[0,0],[3,0],[3,3],[0,3]], "friction": 0.5, "fingers": [
    {"edge": 0}, {"edge": 0}, {"edge": 0}, {"edge": 0}, {"edge": 0}, {"edge": 0}, {"edge": 0}, {"edge": 0},
    {"edge": 2}]})";

nlohmann::json read_json(const fs::path& p) { return nlohmann::json::parse(fcregions::test::slurp(p)); }

}  // namespace

TEST_CASE("bad input gives exit status 2 and one line naming the file and the field") {
  const fs::path bad = write("bad-edge.json", kSquare);
  const fs::path out = bad.parent_path() / "never-written.json";
  fs::remove(out);
  for (const std::string& cmd : {"fc " + bad.string() + " 1 1", "check " + bad.string() + " " + bad.string(),
                                 "solve " + bad.string() + " --out " + out.string()}) {
    INFO(cmd);
    const CliRun r = run_cli(cmd);
    CHECK(r.status == 2);
    CHECK(lines(r.err) == 1);
    CHECK(r.err == "error: " + bad.string() + ": fingers[1].edge: 7 is out of range (the polygon has 4 edges)\n");
    CHECK(r.out.empty());
  }
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("unreadable files, invalid JSON and bad arguments are bad input too") {
  const fs::path garbage = write("garbage.json", "{\"polygon\": [[0,0],");
  const fs::path overflow = write("overflow.json", R"({"polygon": [[0,0],[1,0],[1,1e400]], "fingers": [{"edge": 0}]})");
  const std::string pinwheel = shipped_problem("square-pinwheel.json");
  for (const std::string& cmd : std::vector<std::string>
       {"fc " + garbage.string() + " 1", "fc /nonexistent/problem.json 1", "fc " + pinwheel + " 1 1 1",
        "fc " + pinwheel + " 1 1 1 x", "fc " + pinwheel + " 1 1 1 2.5", std::string("frobnicate"), std::string(),
        "solve " + pinwheel + " --method fastest", "check " + pinwheel + " " + garbage.string(),
        "fc " + overflow.string() + " 0", "solve " + garbage.parent_path().string()}) {
    INFO(cmd);
    const CliRun r = run_cli(cmd);
    CHECK(r.status == 2);
    CHECK(lines(r.err) == 1);
    CHECK(r.err.rfind("error: ", 0) == 0);
  }
}

TEST_CASE("fc answers 0 for a force-closure grasp and 1 otherwise") {
  const std::string pinwheel = shipped_problem("square-pinwheel.json");
  const CliRun yes = run_cli("fc " + pinwheel + " 1.5 1.5 0.5 0.5");
  CHECK(yes.status == 0);
  CHECK(yes.out.rfind("FC", 0) == 0);
  const CliRun critical = run_cli("fc " + pinwheel + " 0.5 1.5 0.5 0.5");
  CHECK(critical.status == 1);
  CHECK_THAT(critical.out, Catch::Contains("critical"));
  const CliRun no = run_cli("fc " + pinwheel + " 0.2 1.5 0.5 0.5");
  CHECK(no.status == 1);
  CHECK(no.out.rfind("not FC", 0) == 0);
}

TEST_CASE("check certifies independent regions and prints a counter-example for others") {
  const std::string pinwheel = shipped_problem("square-pinwheel.json");
  const fs::path good = write("good.json", R"({"status": "found", "regions": [
      {"finger": 0, "s": [1, 2]}, {"finger": 1, "s": [1, 2]}, {"finger": 2, "s": [0, 1]}, {"finger": 3, "s": [0, 1]}]})");
  const fs::path bad = write("bad.json", R"({"status": "found", "regions": [
      {"finger": 0, "s": [0.5, 2]}, {"finger": 1, "s": [1, 2]}, {"finger": 2, "s": [0, 1]}, {"finger": 3, "s": [0, 1]}]})");
  const fs::path misfit = write("misfit.json", R"({"status": "found", "regions": [
      {"finger": 0, "s": [1, 2]}, {"finger": 0, "s": [1, 2]}, {"finger": 2, "s": [0, 1]}, {"finger": 3, "s": [0, 1]}]})");
  const CliRun ok = run_cli("check " + pinwheel + " " + good.string());
  CHECK(ok.status == 0);
  CHECK_THAT(ok.out, Catch::StartsWith("certified"));
  const CliRun no = run_cli("check " + pinwheel + " " + bad.string());
  CHECK(no.status == 1);
  CHECK_THAT(no.out, Catch::Contains("not independent") && Catch::Contains("s = "));
  const CliRun wrong = run_cli("check " + pinwheel + " " + misfit.string());
  CHECK(wrong.status == 2);
  CHECK(wrong.err == "error: " + misfit.string() + ": regions[1].finger: finger 0 appears twice\n");
}

TEST_CASE("check reads the array that solve --method all writes and rejects a result for other edges") {
  const std::string pinwheel = shipped_problem("square-pinwheel.json");
  const fs::path all = write("all.json", "");
  REQUIRE(run_cli("solve " + pinwheel + " --method all --out " + all.string()).status == 0);
  const CliRun ok = run_cli("check " + pinwheel + " " + all.string());
  CHECK(ok.status == 0);
  CHECK(std::count(ok.out.begin(), ok.out.end(), '\n') == 4);
  const fs::path other = write("other.json", R"({"status": "found", "regions": [
      {"finger": 0, "edge": 2, "s": [1, 2]}, {"finger": 1, "s": [1, 2]}, {"finger": 2, "s": [0, 1]}, {"finger": 3, "s": [0, 1]}]})");
  const CliRun wrong = run_cli("check " + pinwheel + " " + other.string());
  CHECK(wrong.status == 2);
  CHECK_THAT(wrong.err, Catch::Contains("regions[0].edge"));
}

TEST_CASE("a method that refuses a problem as too large is a row of solve --method all, not bad input") {
  const fs::path problem = write("eight-on-one-edge.json", kEightOnOneEdge);
  const fs::path out = problem.parent_path() / "eight-all.json";
  const CliRun all = run_cli("solve " + problem.string() + " --method all --out " + out.string());
  INFO(all.out << all.err);
  CHECK(all.status == 0);  // global found certified regions
  CHECK(all.err.empty());
  for (const char* method : {"heuristic", "optimize", "lp"}) {
    CHECK_THAT(all.out, Catch::Contains(std::string("eight-on-one-edge  ") + method + ": refused"));
    // The table's columns: method (9 wide), status (7), min length (12, right-aligned), ms, certified.
    CHECK_THAT(all.out, Catch::Contains(std::string("\n") + method + std::string(9 - std::strlen(method), ' ') +
                                        "  refused  " + std::string(11, ' ') + "-  "));
  }
  CHECK_THAT(all.out, Catch::Contains("ordered in 40320 ways; lp accepts at most 5040"));
  CHECK_THAT(all.out, Catch::Contains("\nglobal     found           0.375  "));
  const nlohmann::json results = read_json(out);
  REQUIRE(results.size() == 4);
  for (std::size_t k = 0; k < 3; ++k) {
    INFO(results[k].dump());
    CHECK(results[k]["status"] == "refused");
    CHECK(results[k]["refusal"] == nlohmann::json({{"count", "finger_orders"}, {"value", 40320}, {"limit", 5040}}));
    CHECK_THAT(results[k]["reason"].get<std::string>(), Catch::Contains("40320 ways"));
    CHECK(results[k]["regions"].empty());
    CHECK(results[k]["certified"] == false);
  }
  CHECK(results[3]["status"] == "found");
  CHECK(results[3]["certified"] == true);
  // 3/8 up to the slack regions sharing an edge may have (tol::kConstraint * L).
  const double L = std::hypot(1.5, 1.5);
  CHECK_THAT(results[3]["min_length"].get<double>(), Catch::Matchers::WithinAbs(3.0 / 8, fcregions::tol::kConstraint * L));

  // check certifies global's regions and has nothing to certify in the others.
  const CliRun check = run_cli("check " + problem.string() + " " + out.string());
  CHECK(check.status == 0);
  CHECK_THAT(check.out, Catch::Contains("lp: nothing to certify: the result has status refused (the fingers sharing"));
  CHECK_THAT(check.out, Catch::Contains("global: certified"));
  CHECK(lines(check.out) == 4);
}

TEST_CASE("a refused single method exits 4 and writes its refusal") {
  const fs::path problem = write("eight-on-one-edge.json", kEightOnOneEdge);
  const fs::path out = problem.parent_path() / "eight-lp.json";
  const CliRun lp = run_cli("solve " + problem.string() + " --method lp --out " + out.string());
  CHECK(lp.status == 4);
  CHECK(lp.err.empty());
  CHECK_THAT(lp.out, Catch::StartsWith("eight-on-one-edge  lp: refused  ("));
  const nlohmann::json result = read_json(out);
  CHECK(result["status"] == "refused");
  CHECK(result["refusal"]["count"] == "finger_orders");
  // A file of refusals only has nothing to certify.
  const CliRun check = run_cli("check " + problem.string() + " " + out.string());
  CHECK(check.status == 1);
  CHECK_THAT(check.out, Catch::StartsWith("nothing to certify: the result has status refused"));
}

TEST_CASE("nothing uncertified is written: the result file is empty of it, whatever else there is") {
  const fcregions::Problem problem = fcregions::test::square_pinwheel();
  fcregions::Result good;
  good.method = "global";
  good.status = fcregions::Status::found;
  good.certified = true;
  const std::vector<fcregions::Interval> box = fcregions::test::pinwheel_regions();
  for (std::size_t i = 0; i < box.size(); ++i) good.regions.push_back({i, box[i]});
  fcregions::Result refused;
  refused.method = "lp";
  refused.status = fcregions::Status::refused;
  refused.reason = "too large";
  refused.refusal = fcregions::Refusal{"finger_orders", 40320, 5040, "too large"};
  fcregions::Result bad = good;
  bad.method = "heuristic";
  bad.certified = false;
  REQUIRE(fcregions::result_file_text({good}, problem));
  const std::optional<std::string> both = fcregions::result_file_text({good, refused}, problem);
  REQUIRE(both);
  const nlohmann::json j = nlohmann::json::parse(*both);
  REQUIRE(j.size() == 2);
  CHECK(j[1]["status"] == "refused");
  CHECK(j[1]["reason"] == "too large");
  CHECK(j[1]["refusal"]["limit"] == 5040);
  CHECK_FALSE(fcregions::result_file_text({bad}, problem));
  CHECK_FALSE(fcregions::result_file_text({good, refused, bad}, problem));
}

TEST_CASE("a box with an end that is not a finite number is never within the constraints or certified") {
  const fcregions::Problem problem = fcregions::test::square_pinwheel();
  const fcregions::ClosureModel closure(fcregions::build_grasp_model(problem));
  const std::vector<fcregions::Interval> good = fcregions::test::pinwheel_regions();
  REQUIRE_FALSE(fcregions::constraint_violation(problem, good));
  REQUIRE(fcregions::passes_certificates(problem, closure, good));
  for (double x : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                   -std::numeric_limits<double>::infinity()})
    for (std::size_t i = 0; i < good.size(); ++i)
      for (bool lo : {true, false}) {
        std::vector<fcregions::Interval> box = good;
        (lo ? box[i].lo : box[i].hi) = x;
        INFO("finger " << i << (lo ? " lo " : " hi ") << x);
        const std::optional<std::string> why = fcregions::constraint_violation(problem, box);
        REQUIRE(why);
        CHECK_THAT(*why, Catch::Contains("not a finite number"));
        CHECK_FALSE(fcregions::passes_certificates(problem, closure, box));
      }
  std::vector<fcregions::Interval> reversed = good;
  std::swap(reversed[0].lo, reversed[0].hi);
  CHECK_THAT(*fcregions::constraint_violation(problem, reversed), Catch::Contains("reversed"));
  CHECK_FALSE(fcregions::passes_certificates(problem, closure, reversed));
  const std::vector<fcregions::Interval> short_box{good[0], good[1], good[2]};
  CHECK_THAT(*fcregions::constraint_violation(problem, short_box), Catch::Contains("3 regions for 4 fingers"));
  CHECK_FALSE(fcregions::passes_certificates(problem, closure, short_box));
}

TEST_CASE("fc prints the grasp's Ferrari-Canny epsilon after its verdict and margin") {
  // The pinwheel grasp at a = 0.5 (tests/test_quality.cpp): b = a / sqrt(2),
  // epsilon = b / sqrt(1 + 4 b^2) = 1 / (2 sqrt(3)).
  const std::string pinwheel = shipped_problem("square-pinwheel.json");
  const CliRun yes = run_cli("fc " + pinwheel + " 1.5 1.5 0.5 0.5");
  CHECK(yes.status == 0);
  CHECK_THAT(yes.out, Catch::StartsWith("FC  margin ") && Catch::Contains("  epsilon 0.288675"));
  const CliRun no = run_cli("fc " + pinwheel + " 0.2 1.5 0.5 0.5");
  CHECK(no.status == 1);
  CHECK_THAT(no.out, Catch::StartsWith("not FC") && Catch::Contains("  epsilon 0"));
}

TEST_CASE("check --min-quality certifies a quality threshold and prints the worst grasp below it") {
  // The pinwheel box with a in [0.25, 1] per finger: worst epsilon
  // 0.25 / sqrt(2 + 1.25^2) = 0.13245323570650439, at a corner.
  const std::string pinwheel = shipped_problem("square-pinwheel.json");
  const fs::path box = write("quality.json", R"({"status": "found", "regions": [
      {"finger": 0, "s": [1.25, 2]}, {"finger": 1, "s": [1.25, 2]}, {"finger": 2, "s": [0, 0.75]}, {"finger": 3, "s": [0, 0.75]}]})");
  const CliRun plain = run_cli("check " + pinwheel + " " + box.string());
  CHECK(plain.status == 0);
  CHECK_THAT(plain.out, Catch::StartsWith("certified") && Catch::Contains("  quality 0.132453"));
  const CliRun above = run_cli("check " + pinwheel + " " + box.string() + " --min-quality 0.13");
  CHECK(above.status == 0);
  CHECK_THAT(above.out, Catch::Contains(">= 0.13"));
  const CliRun below = run_cli("check " + pinwheel + " " + box.string() + " --min-quality 0.14");
  CHECK(below.status == 1);
  CHECK_THAT(below.out, Catch::StartsWith("below the quality threshold: the grasp s = ") &&
                            Catch::Contains("has epsilon 0.132453 < 0.14") && Catch::Contains("< 0.14"));
  const CliRun bad = run_cli("check " + pinwheel + " " + box.string() + " --min-quality -1");
  CHECK(bad.status == 2);
  CHECK_THAT(bad.err, Catch::Contains("--min-quality"));
}

TEST_CASE("solve --out writes the regions' worst quality, which check accepts") {
  const std::string problem = shipped_problem("square-friction-mu0.5.json");
  const fs::path out = write("solved-quality.json", "");
  REQUIRE(run_cli("solve " + problem + " --out " + out.string()).status == 0);
  const nlohmann::json j = read_json(out);
  REQUIRE(j.contains("quality"));
  CHECK(j["quality"]["grasp"].size() == 2);
  CHECK(j["quality"]["direction"].size() == 3);
  CHECK(run_cli("check " + problem + " " + out.string()).status == 0);
}

// Two fingers on the bottom edge of the unit square (min_gap 0.2 between
// their regions) and one on the top. check refuses regions 0.15 apart as
// outside the constraints, whatever their force closure; 0.25 apart they
// are within them (the verdict is then about force closure alone).
TEST_CASE("check refuses regions on a shared edge closer than min_gap, and takes them min_gap apart") {
  const fs::path problem = write("gap-problem.json", R"({"polygon": [[0,0],[1,0],[1,1],[0,1]], "friction": 0.5,
      "min_gap": 0.2, "fingers": [{"edge": 0}, {"edge": 0}, {"edge": 2}]})");
  auto result = [](double second_lo) {
    return R"({"status": "found", "regions": [{"finger": 0, "s": [0.1, 0.3]}, {"finger": 1, "s": [)" +
           std::to_string(second_lo) + R"(, 0.8]}, {"finger": 2, "s": [0.3, 0.6]}]})";
  };
  const fs::path close = write("gap-close.json", result(0.45)), apart = write("gap-apart.json", result(0.55));
  const CliRun refused = run_cli("check " + problem.string() + " " + close.string());
  CHECK(refused.status == 1);
  CHECK_THAT(refused.out, Catch::StartsWith("not within the constraints") &&
                              Catch::Contains("fingers 0 and 1 share edge 0 and their regions are closer than min_gap"));
  const CliRun as_json = run_cli("check " + problem.string() + " " + close.string() + " --json");
  CHECK(nlohmann::json::parse(as_json.out)["results"][0]["verdict"] == "outside_constraints");
  const CliRun within = run_cli("check " + problem.string() + " " + apart.string() + " --json");
  CHECK(nlohmann::json::parse(within.out)["results"][0]["verdict"] != "outside_constraints");
}
