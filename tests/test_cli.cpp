// The fcregions command: exit statuses, one-line errors, nothing written on
// bad input (SPEC.md "Command line").

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "support/run_cli.hpp"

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
        "fc " + overflow.string() + " 0"}) {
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
