// fcregions compare (src/report/comparison*.cpp, docs/formats.md
// "Comparison reports"): over every shipped problem, its results and ratios
// are exactly those of each problem's own `solve --method all`; its HTML
// holds a figure pair per problem and fetches nothing.

#include <catch2/catch.hpp>
#include <algorithm>
#include <filesystem>
#include <fstream>

#include "fcregions/figure.hpp"
#include "support/run_cli.hpp"
#include "support/shipped_problems.hpp"

using fcregions::test::run_cli;
using fcregions::test::scratch_dir;
using fcregions::test::slurp;
namespace fs = std::filesystem;
using nlohmann::json;

TEST_CASE("compare over the shipped problems agrees exactly with each problem's solve --method all") {
  const std::vector<std::string> files = fcregions::test::shipped_problem_share();
  const fs::path dir = scratch_dir("compare_shipped");
  std::string args;
  for (const std::string& f : files) args += " " + f;
  const auto r = run_cli("compare" + args + " --json " + (dir / "c.json").string() + " --html " + (dir / "c.html").string());
  REQUIRE(r.status == 0);
  const json compared = json::parse(slurp(dir / "c.json"));
  REQUIRE(compared["problems"].size() == files.size());
  for (std::size_t p = 0; p < files.size(); ++p) {
    INFO(files[p]);
    const auto solved = run_cli("solve " + files[p] + " --method all --json");
    REQUIRE(solved.status != 2);
    const json all = json::parse(solved.out);
    const json& mine = compared["problems"][p];
    CHECK(mine["problem"] == all["problem"]);
    CHECK(mine["file"] == files[p]);
    REQUIRE(mine["results"].size() == all["results"].size());
    const json* global = nullptr;
    for (const json& s : all["results"])
      if (s["method"] == "global") global = &s;
    REQUIRE(global);
    for (std::size_t k = 0; k < all["results"].size(); ++k) {
      const json &c = mine["results"][k], &s = all["results"][k];
      INFO(s["method"]);
      CHECK(c["method"] == s["method"]);
      CHECK(c["status"] == s["status"]);
      CHECK(c["min_length"].get<double>() == s["min_length"].get<double>());  // exactly: the same solve
      CHECK(c["certified"] == s["certified"]);
      if (s["method"] == "global") continue;
      // The ratio as solve's own numbers give it: found over found, global's above 0.
      const bool defined = s["status"] == "found" && (*global)["status"] == "found" &&
                           (*global)["min_length"].get<double>() > 0;
      const json& ratio = mine["ratio_to_global"][s["method"].get<std::string>()];
      if (defined)
        CHECK(ratio.get<double>() == s["min_length"].get<double>() / (*global)["min_length"].get<double>());
      else
        CHECK(ratio.is_null());
    }
  }
  const std::string html = slurp(dir / "c.html");
  // Each problem's pair of figures, their ids prefixed apart (p0a-, p0g-, ...).
  if (fcregions::figures_available()) {
    CHECK(html.find("<?xml") == std::string::npos);
    CHECK(html.find("id=\"p0g-") != std::string::npos);
  }
  CHECK(html.find("<figure id=\"ratios\"><svg") != std::string::npos);
  CHECK(html.find("<link") == std::string::npos);
  CHECK(html.find(" src=") == std::string::npos);
}

TEST_CASE("compare: bad input is one line naming the file, exit 2, nothing written") {
  const fs::path dir = scratch_dir("compare_bad");
  const fs::path bad = dir / "bad.json", out = dir / "c.json";
  { std::ofstream(bad) << "{\"polygon\": []}"; }
  const auto r = run_cli("compare " + fcregions::test::shipped_problem_files().front() + " " + bad.string() +
                         " --json " + out.string());
  CHECK(r.status == 2);
  CHECK(r.err.rfind("error: " + bad.string() + ": ", 0) == 0);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK(!fs::exists(out));
  const auto both = run_cli("compare " + fcregions::test::shipped_problem_files().front() + " --json - --html -");
  CHECK(both.status == 2);
  CHECK(both.out.empty());
}
