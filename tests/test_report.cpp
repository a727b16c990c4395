// fcregions report (src/report/, docs/formats.md "Library reports"): the
// page holds every line of the library, as the library says, the figures of
// the best lines, and nothing from the network; bad input is one line, exit
// 2, nothing written. (Its script is tested in a browser: tests/browser/.)

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "fcregions/figure.hpp"
#include "support/run_cli.hpp"

using fcregions::test::run_cli;
using fcregions::test::scratch_dir;
using fcregions::test::shipped_problem;
using fcregions::test::slurp;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// The JSON of <script type="application/json" id="ID"> in the page, its
// \u003c escapes read back by the JSON parser itself.
json embedded(const std::string& page, const std::string& id) {
  const std::string open = "<script type=\"application/json\" id=\"" + id + "\">";
  const std::size_t begin = page.find(open);
  REQUIRE(begin != std::string::npos);
  const std::size_t from = begin + open.size(), end = page.find("</script>", from);
  REQUIRE(end != std::string::npos);
  return json::parse(page.substr(from, end - from));
}

std::vector<json> jsonl(const fs::path& path) {
  std::vector<json> lines;
  std::ifstream in(path);
  for (std::string text; std::getline(in, text);) lines.push_back(json::parse(text));
  return lines;
}

// The 12-gon's pairs of fingers (78 assignments, 18 with regions), JSON Lines.
fs::path pairs_library(const fs::path& dir) {
  const fs::path library = dir / "pairs.jsonl";
  REQUIRE(run_cli("library " + shipped_problem("regular-12gon.json") + " --fingers 2 --method heuristic --out " +
                  library.string())
              .status == 0);
  return library;
}

}  // namespace

TEST_CASE("a library report holds every line as the library has it, and figures of the best --top") {
  const fs::path dir = scratch_dir("report_lines");
  const fs::path library = pairs_library(dir), page = dir / "pairs.html";
  const std::string object = shipped_problem("regular-12gon.json");
  const auto r = run_cli("report " + library.string() + " --object " + object + " --top 5 --html " + page.string());
  REQUIRE(r.status == 0);
  const std::string html = slurp(page);
  const json data = embedded(html, "data");
  json figures = json::array();
  for (int k = 0; html.find("id=\"figure-" + std::to_string(k) + "\"") != std::string::npos; ++k)
    figures.push_back(embedded(html, "figure-" + std::to_string(k)));
  const std::vector<json> lines = jsonl(library);  // ranked: a finished library file is
  REQUIRE(lines.size() == 78);
  REQUIRE(data["fingers"] == 2);
  const std::string status = data["status"];
  REQUIRE(status.size() == lines.size());
  std::size_t found = 0, region_at = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const json& line = lines[i];
    INFO("rank " << i + 1 << ": " << line.dump());
    const char expected = line["status"] == "found" ? 'f' : line["status"] == "refused" ? 'r'
                          : line.value("pruned", false)  ? 'p'
                                                         : 'n';
    CHECK(status[i] == expected);
    for (std::size_t k = 0; k < 2; ++k) CHECK(data["edges"][2 * i + k] == line["edges"][k]);
    // 7 significant digits of min_length, 4 of epsilon.
    const double length = line["min_length"];
    CHECK(std::abs(data["length"][i].get<double>() - length) <= 5e-7 * std::abs(length));
    if (line.contains("quality")) {
      const double q = line["quality"]["epsilon"];
      CHECK(std::abs(data["quality"][i].get<double>() - q) <= 5e-4 * std::abs(q));
    } else {
      CHECK(data["quality"][i].is_null());
    }
    if (expected != 'f') continue;
    ++found;
    for (const json& region : line["regions"]) {
      const std::size_t finger = region["finger"];
      for (std::size_t end = 0; end < 2; ++end) {
        const double s = region["s"][end];
        CHECK(std::abs(data["regions"][region_at + 2 * finger + end].get<double>() - s) <= 5e-4 * std::abs(s) + 1e-300);
      }
    }
    region_at += 4;
  }
  CHECK(found == 18);
  CHECK(data["regions"].size() == region_at);
  // The 5 best lines with regions are drawn: the first five ranks (found lines rank first).
  CHECK(data["figures"] == json({0, 1, 2, 3, 4}));
  REQUIRE(figures.size() == (fcregions::figures_available() ? 5u : 0u));
  // Inline SVG, each glyph (in the page's pool, once) referred to, not repeated.
  for (const json& svg : figures) {
    CHECK(svg.get<std::string>().rfind("<svg", 0) == 0);
    CHECK(svg.get<std::string>().find("<symbol") == std::string::npos);
    if (svg.get<std::string>().find("<use") != std::string::npos)
      CHECK(svg.get<std::string>().find("href=\"#fcg") != std::string::npos);
  }
  CHECK(r.err.find("report: 78 lines, 5 drawn") != std::string::npos);
}

TEST_CASE("a library report fetches nothing: no external script, style, font or image") {
  const fs::path dir = scratch_dir("report_offline");
  const fs::path library = pairs_library(dir);
  const auto r = run_cli("report " + library.string() + " --object " + shipped_problem("regular-12gon.json") +
                         " --html -");
  REQUIRE(r.status == 0);
  REQUIRE(r.out.rfind("<!DOCTYPE html>", 0) == 0);
  // Every URL in the page is an XML namespace name (an identifier, never fetched).
  for (const char* scheme : {"http://", "https://", "ftp://"}) {
    for (std::size_t at = r.out.find(scheme); at != std::string::npos; at = r.out.find(scheme, at + 1)) {
      const std::string u = r.out.substr(at, r.out.find_first_of("\\\"' )<", at) - at);
      INFO(u);
      CHECK((u == "http://www.w3.org/2000/svg" || u == "http://www.w3.org/1999/xlink"));
    }
  }
  for (const char* fetches : {"<link", " src=", "@import", "url(http", "@font-face"}) {
    INFO(fetches);
    CHECK(r.out.find(fetches) == std::string::npos);
  }
}

TEST_CASE("report: bad input is one line naming the file, exit 2, and nothing written") {
  const fs::path dir = scratch_dir("report_bad");
  const fs::path library = pairs_library(dir), page = dir / "out.html";
  const auto check_bad = [&](const std::string& args, const std::string& names) {
    INFO(args);
    const auto r = run_cli("report " + args + " --html " + page.string());
    CHECK(r.status == 2);
    CHECK(r.err.find(names) != std::string::npos);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK(!fs::exists(page));
  };
  // A JSON Lines file does not hold its object.
  check_bad(library.string(), library.string() + ": a JSON Lines library does not hold its object");
  // Another object than the library's.
  check_bad(library.string() + " --object " + shipped_problem("fig5a-quadrilateral.json"), "line 1.problem");
  const fs::path torn = dir / "not-a-library.jsonl";
  std::ofstream(torn) << "{\"edges\": [0, 1]}\n";
  check_bad(torn.string() + " --object " + shipped_problem("regular-12gon.json"), torn.string() + ": line 1");
  check_bad((dir / "missing.sqlite").string(), "missing.sqlite");
}

TEST_CASE("an SQLite library's report takes its object from the library's meta") {
  const fs::path dir = scratch_dir("report_sqlite");
  const fs::path library = dir / "pairs.sqlite", page = dir / "pairs.html";
  REQUIRE(run_cli("library " + shipped_problem("regular-12gon.json") + " --fingers 2 --method heuristic --out " +
                  library.string())
              .status == 0);
  const auto r = run_cli("report " + library.string() + " --html " + page.string());
  REQUIRE(r.status == 0);
  const std::string html = slurp(page);
  CHECK(embedded(html, "data")["status"].get<std::string>().size() == 78);
  // The meta table lists the run's record (library_meta.hpp's keys).
  for (const char* key : {"<th>fingers</th><td>2</td>", "<th>method</th><td>heuristic</td>", "<th>shard_count</th>"}) {
    INFO(key);
    CHECK(html.find(key) != std::string::npos);
  }
}

TEST_CASE("report --size: each drawn line's figure on that canvas") {
  const fs::path dir = scratch_dir("report_size");
  const fs::path library = pairs_library(dir);
  const auto r = run_cli("report " + library.string() + " --object " + shipped_problem("regular-12gon.json") +
                         " --top 2 --size 600x450 --html -");
  REQUIRE(r.status == 0);
  // Each figure is a JSON string in the page: its quotes escaped.
  const std::string canvas = "width=\\\"600px\\\" height=\\\"450px\\\"";
  std::size_t figures = 0;
  for (std::size_t at = r.out.find(canvas); at != std::string::npos; at = r.out.find(canvas, at + 1)) ++figures;
  CHECK(figures == 2);
  CHECK(r.out.find("width=\\\"960px\\\"") == std::string::npos);
}
