// The command line is strict at its edges (issue 26): every option's value
// is range-checked by the parser, naming the option, exit status 2; `--out -`
// is standard output; fc, check and solve speak JSON with --json; query
// reads both library formats, prints a header and the quality, and warns on
// a partial library. Each case here is a row of the issue's before/after
// table (the "before" in the comment above it, from the binary of 9dd516a).
// No test's name starts with "-": ctest hands the name to Catch, which
// would take it for an option.

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "support/run_cli.hpp"

namespace fs = std::filesystem;

namespace {

using fcregions::test::CliRun;
using fcregions::test::run_cli;
using fcregions::test::lines_of;
using fcregions::test::shipped_problem;
using fcregions::test::slurp;
using nlohmann::json;

const fs::path& dir() {
  static const fs::path d = fcregions::test::scratch_dir("cli-strict");
  return d;
}

const std::string& twelve() {
  static const std::string p = shipped_problem("regular-12gon.json");
  return p;
}

// The 12-gon's library of two fingers (78 assignments), in each format, or of
// one shard or the top five, built once: NAME.jsonl or NAME.sqlite.
std::string library(const std::string& name, const std::string& flags = "") {
  const std::string path = (dir() / name).string();
  if (!fs::exists(path)) {
    const CliRun r = run_cli("library " + twelve() + " --fingers 2 --jobs 1 " + flags + " --out " + path);
    REQUIRE(r.status == 0);
  }
  return path;
}

// A library line or a result without its timings, which differ between runs.
json without_seconds(json j) {
  j.erase("seconds");
  return j;
}
std::vector<json> lines_without_seconds(const std::string& text) {
  std::vector<json> out;
  for (const std::string& line : lines_of(text)) out.push_back(without_seconds(json::parse(line)));
  return out;
}

// A usage error: exit 2, exactly `message` on stderr, nothing on stdout.
void check_refused(const std::string& args, const std::string& message) {
  INFO("fcregions " << args);
  const CliRun r = run_cli(args);
  CHECK(r.status == 2);
  CHECK(r.err == message + "\n");
  CHECK(r.out.empty());
}


// Each command's options out of range: refused by the parser, naming the
// option, exit 2, nothing written.
using Refusals = std::vector<std::pair<std::string, std::string>>;
void check_all_refused(const Refusals& cases) {
  for (const auto& [args, message] : cases) check_refused(args, message);
  CHECK_FALSE(fs::exists(dir() / "never.jsonl"));
  CHECK_FALSE(fs::exists("-"));
}

std::string library_args() { return "library " + twelve() + " --out " + (dir() / "never.jsonl").string() + " --fingers "; }
const std::string& pinwheel() {
  static const std::string p = shipped_problem("square-pinwheel.json");
  return p;
}

}  // namespace

TEST_CASE("library's options out of range are refused by the parser, naming the option, and nothing is written") {
  const std::string lib = library_args();
  check_all_refused({
      // before: "--fingers: 18446744073709551615 fingers on 12 edges make more than 10000000 assignments"
      {lib + "-1", "error: --fingers: must be at least 1"},
      {lib + "2.5", "error: --fingers: '2.5' is not a whole number"},
      {lib + "99999999999999999999", "error: --fingers: '99999999999999999999' is too large"},
      // before: taken as "all", exit 0
      {lib + "2 --top -1", "error: --top: must be at least 0"},
      // before: accepted, one thread per assignment
      {lib + "2 --jobs 100000", "error: --jobs: must be from 0 to 1024"},
      {lib + "2 --jobs -1", "error: --jobs: must be from 0 to 1024"},
      {lib + "2 --friction nan",
       "error: --friction: must be a number from 0 to 10000 (the largest friction a problem accepts)"},
      {lib + "2 --shard 3/2", "error: --shard: '3/2' is not I/K with 1 <= I <= K"},
      {lib + "2 --details some", "error: --details: 'some' is not one of none, summary, full"},
      {lib + "2 --method all", "error: --method: 'all' is not one of heuristic, optimize, lp, global"},
      {"library " + twelve() + " --fingers 2 --out ''", "error: --out: must not be empty (- is standard output)"},
  });
}

TEST_CASE("library's quality threshold below 0 is refused by the parser, and nothing is written") {
  check_all_refused({{library_args() + "2 --min-quality -1", "error: --min-quality: must be a finite number >= 0"},
                     {library_args() + "2 --min-quality -1e-300", "error: --min-quality: must be a finite number >= 0"}});
}

TEST_CASE("query's options out of range are refused by the parser, naming the option") {
  const std::string db = library("lib.sqlite");
  check_all_refused({
      // before: "LIB.sqlite: datatype mismatch"
      {"query " + db + " --top -3", "error: --top: must be at least 0"},
      // before: "query: 0 of 0 matching assignments", exit 1
      {"query " + db + " --edge -1", "error: --edge: must be at least 0"},
      // before: "Could not convert: --edge = 08"
      {"query " + db + " --edge 0x8", "error: --edge: '0x8' is not a whole number"},
      {"query " + db + " --min-length nan", "error: --min-length: must be a finite number >= 0"},
      {"query " + db + " --min-quality inf", "error: --min-quality: must be a finite number >= 0"},
  });
}

TEST_CASE("query's length and quality bounds below 0 are refused by the parser, naming the option") {
  const std::string db = library("lib.sqlite");
  // before: accepted, as if no bound were given
  check_all_refused({{"query " + db + " --min-length -0.5", "error: --min-length: must be a finite number >= 0"},
                     {"query " + db + " --min-quality -1e-9", "error: --min-quality: must be a finite number >= 0"}});
}

TEST_CASE("solve's options out of range are refused by the parser, naming the option, and nothing is written") {
  check_all_refused({
      {"solve " + pinwheel() + " --method fastest",
       "error: --method: 'fastest' is not one of heuristic, optimize, lp, global, all"},
      {"solve " + pinwheel() + " --svg figure.txt", "error: --svg: 'figure.txt' does not end in .svg, .png or .pdf"},
      // before: exit 0, nothing written
      {"solve " + pinwheel() + " --out ''", "error: --out: must not be empty (- is standard output)"},
  });
}

TEST_CASE("solve's quality threshold below 0 is refused by the parser, and nothing is written") {
  check_all_refused({{"solve " + pinwheel() + " --min-quality -1", "error: --min-quality: must be a finite number >= 0"},
                     {"solve " + pinwheel() + " --min-quality -0.5 --out " + (dir() / "never.jsonl").string(),
                      "error: --min-quality: must be a finite number >= 0"}});
}

TEST_CASE("check's quality threshold out of range is refused by the parser, naming the option") {
  check_all_refused({{"check " + pinwheel() + " " + pinwheel() + " --min-quality nan",
                      "error: --min-quality: must be a finite number >= 0"},
                     {"check " + pinwheel() + " " + pinwheel() + " --min-quality -2",
                      "error: --min-quality: must be a finite number >= 0"}});
}

TEST_CASE("tradeoff's options out of range are refused by the parser, naming the option, and nothing is written") {
  check_all_refused({
      // before: runs for ever
      {"tradeoff " + pinwheel() + " --points 99999999999999", "error: --points: must be from 2 to 1000"},
      {"tradeoff " + pinwheel() + " --points 1", "error: --points: must be from 2 to 1000"},
      {"tradeoff " + pinwheel() + " --method all",
       "error: --method: 'all' is not one of heuristic, optimize, lp, global"},
      {"tradeoff " + pinwheel() + " -o ''", "error: --out: must not be empty (- is standard output)"},
  });
}

TEST_CASE("faces' turning angle outside 0 to 180 degrees is refused by the parser, naming the option") {
  check_all_refused({{"faces " + pinwheel() + " --max-turn -1", "error: --max-turn: must be a number from 0 to 180"},
                     {"faces " + pinwheel() + " --max-turn 180.5",
                      "error: --max-turn: must be a number from 0 to 180"}});
}

TEST_CASE("library-merge refuses standard output as its output") {
  // before: merged into a file named "-"
  check_all_refused({{"library-merge - " + library("lib.sqlite"),
                      "error: OUT: '-' is not a file (an SQLite library cannot go to standard output)"}});
}


TEST_CASE("a whole number is read in decimal: 010 is ten, not CLI11's octal eight") {
  // before: `query LIB --edge 010` answered for edge 8
  const std::string db = library("lib.sqlite");
  const CliRun ten = run_cli("query " + db + " --edge 10 --top 0 --json");
  const CliRun padded = run_cli("query " + db + " --edge 010 --top 0 --json");
  CHECK(padded.status == 0);
  CHECK(padded.out == ten.out);
  for (const json& line : lines_without_seconds(padded.out)) {
    const auto edges = line["edges"].get<std::vector<std::size_t>>();
    CHECK(std::count(edges.begin(), edges.end(), 10) >= 1);
  }
}

TEST_CASE("an edge or a number of fingers that no assignment of the library has is a usage error, in both formats") {
  const std::string db = library("lib.sqlite"), text = library("lib.jsonl");
  // before (SQLite): "query: 0 of 0 matching assignments", exit 1; (JSON Lines): "file is not a database"
  check_refused("query " + db + " --edge 30",
                "error: --edge: 30 is not an edge of the library's object, which has 12 (0 to 11)");
  check_refused("query " + db + " --edge 12",
                "error: --edge: 12 is not an edge of the library's object, which has 12 (0 to 11)");
  check_refused("query " + text + " --edge 30",
                "error: --edge: 30 is not an edge of the library's assignments, whose lines use edges 0 to 11");
  for (const std::string& file : {db, text})
    check_refused("query " + file + " --edge 11 --edge 11 --edge 11",
                  "error: --edge: asks for 3 fingers; the library's assignments have 2");
}

TEST_CASE("a command that does not exist is named as such") {
  // before: "error: A subcommand is required (see fcregions --help)"
  check_refused("summary x",
                "error: 'summary' is not a command; the commands are fc, check, solve, tradeoff, subspaces, "
                "faces, library, query, library-merge, report, compare");
  check_refused("solv " + shipped_problem("square-pinwheel.json"),
                "error: 'solv' is not a command; the commands are fc, check, solve, tradeoff, subspaces, faces, "
                "library, query, library-merge, report, compare");
}

TEST_CASE("out - is standard output for solve, tradeoff and library, and no file named - is written") {
  const std::string pinwheel = shipped_problem("square-pinwheel.json");
  const fs::path file = dir() / "pinwheel.json";
  // before: the summary on stdout and the result in a file named "-"
  const CliRun solved = run_cli("solve " + pinwheel + " --out -");
  REQUIRE(run_cli("solve " + pinwheel + " --out " + file.string()).status == 0);
  CHECK(solved.status == 0);
  CHECK(solved.err.empty());
  CHECK(without_seconds(json::parse(solved.out)) == without_seconds(json::parse(slurp(file))));
  // before: JSON Lines in a file named "-"
  const CliRun lines = run_cli("library " + twelve() + " --fingers 2 --out -");
  const CliRun plain = run_cli("library " + twelve() + " --fingers 2");
  CHECK(lines.status == 0);
  CHECK(lines_without_seconds(lines.out) == lines_without_seconds(plain.out));
  CHECK(lines_of(lines.out).size() == 78);
  // before: the table on stdout and the curve in a file named "-"
  const CliRun curve = run_cli("tradeoff " + pinwheel + " --points 3 -o -");
  CHECK(curve.status == 0);
  CHECK(json::parse(curve.out)["points"].size() == 3);
  CHECK_FALSE(fs::exists("-"));
  // Standard output holds one document.
  check_refused("solve " + pinwheel + " --out - --json",
                "error: --json: cannot share standard output with --out - (the result file); give --out a file");
}

TEST_CASE("fc --json gives the verdict, the margin and epsilon that fc prints, as one JSON object") {
  // before: "error: The following argument was not expected: --json (see fcregions --help)"
  const std::string pinwheel = shipped_problem("square-pinwheel.json");
  const CliRun yes = run_cli("fc " + pinwheel + " 1.5 1.5 0.5 0.5 --json");
  CHECK(yes.status == 0);
  const json v = json::parse(yes.out);
  CHECK(v.size() == 5);
  CHECK(v["problem"] == "square-pinwheel");
  CHECK(v["closure"] == "fc");
  CHECK(v["positions"] == json::array({1.5, 1.5, 0.5, 0.5}));
  CHECK(v["margin"].get<double>() == Approx(0.5));
  CHECK(v["epsilon"].get<double>() == Approx(1 / (2 * std::sqrt(3.0))));  // fc's 0.288675
  CHECK_THAT(run_cli("fc " + pinwheel + " 1.5 1.5 0.5 0.5").out, Catch::StartsWith("FC  margin 0.5  epsilon 0.288675"));
  const CliRun no = run_cli("fc " + pinwheel + " 0.2 1.5 0.5 0.5 --json");
  CHECK(no.status == 1);
  CHECK(json::parse(no.out)["closure"] == "not_fc");
  CHECK(json::parse(no.out)["epsilon"] == 0.0);
}

TEST_CASE("check --json gives a verdict per result, with what shows it, and the exit status of check") {
  // before: "error: The following argument was not expected: --json (see fcregions --help)"
  const std::string pinwheel = shipped_problem("square-pinwheel.json");
  const fs::path all = dir() / "pinwheel-all.json", bad = dir() / "pinwheel-bad.json";
  REQUIRE(run_cli("solve " + pinwheel + " --method all --out " + all.string()).status == 0);
  // Finger 0 from 0.5: the grasp at its low end is not FC (test_cli.cpp's "bad.json").
  std::ofstream(bad) << R"({"status": "found", "regions": [{"finger": 0, "s": [0.5, 2]}, {"finger": 1, "s": [1, 2]},
      {"finger": 2, "s": [0, 1]}, {"finger": 3, "s": [0, 1]}]})";
  const CliRun ok = run_cli("check " + pinwheel + " " + all.string() + " --json");
  CHECK(ok.status == 0);
  const json checked = json::parse(ok.out);
  CHECK(checked["problem"] == "square-pinwheel");
  REQUIRE(checked["results"].size() == 4);
  for (const json& r : checked["results"]) {
    CHECK(r["verdict"] == "certified");
    CHECK(r["closure"] == "critical");
  }
  CHECK(checked["results"][3]["method"] == "global");
  CHECK(checked["results"][3]["min_length"].get<double>() == Approx(1.0));
  const CliRun no = run_cli("check " + pinwheel + " " + bad.string() + " --json");
  CHECK(no.status == 1);
  const json rejected = json::parse(no.out)["results"][0];
  CHECK(rejected["verdict"] == "not_independent");
  CHECK(rejected["counter_example"].size() == 4);
  const CliRun low = run_cli("check " + pinwheel + " " + all.string() + " --json --min-quality 0.5");
  CHECK(low.status == 1);
  CHECK(json::parse(low.out)["min_quality"] == 0.5);
  CHECK(json::parse(low.out)["results"][0]["verdict"] == "below_quality");
}

TEST_CASE("solve --json prints the summary as one JSON object: the result file but the methods' details") {
  // before: "error: The following argument was not expected: --json (see fcregions --help)"
  const std::string problem = shipped_problem("fig5c-triangle-friction.json");
  const fs::path file = dir() / "triangle-all.json";
  const CliRun r = run_cli("solve " + problem + " --method all --json --out " + file.string());
  CHECK(r.status == 0);
  const json summary = json::parse(r.out);  // the whole of stdout
  const json written = json::parse(slurp(file));
  CHECK(summary["problem"] == "fig5c-triangle-friction");
  REQUIRE(summary["results"].size() == 4);
  for (std::size_t k = 0; k < 4; ++k) {
    for (const auto& [key, value] : summary["results"][k].items()) CHECK(written[k][key] == value);
    CHECK_FALSE(summary["results"][k].contains("problem"));
    CHECK(written[k].size() > summary["results"][k].size());  // the details
  }
}

TEST_CASE("the version option prints the version and the git commit the build was configured from") {
  // before: "error: A subcommand is required (see fcregions --help)"
  const CliRun r = run_cli("--version");
  CHECK(r.status == 0);
  std::smatch m;
  REQUIRE(std::regex_match(r.out, m,
                           std::regex("fcregions [0-9]+\\.[0-9]+\\.[0-9]+ \\(commit ([0-9a-f]{12}|unknown)\\)\n")));
  // The commit git names for the source tree, or "unknown" outside a checkout (a tarball).
  std::string expected = "unknown", top;
  const std::string git =
      "git -C " + fcregions::test::source_dir() + " rev-parse --show-toplevel --short=12 HEAD 2>/dev/null";
  if (std::FILE* p = ::popen(git.c_str(), "r")) {
    char buffer[4096];
    std::string text;
    while (std::fgets(buffer, sizeof buffer, p)) text += buffer;
    const std::vector<std::string> words = lines_of(text);
    if (::pclose(p) == 0 && words.size() == 2 && fs::equivalent(fs::path(words[0]), fs::path(fcregions::test::source_dir())))
      expected = words[1];
  }
  CHECK(m[1] == expected);
}

TEST_CASE("library --help says where SQLite libraries go") {
  // before: no word of .sqlite
  const CliRun r = run_cli("library --help");
  CHECK(r.status == 0);
  CHECK_THAT(r.out, Catch::Contains("LIB.sqlite") && Catch::Contains("JSON Lines"));
}

TEST_CASE("query reads a JSON Lines library as it reads an SQLite one") {
  // before: "error: LIB.jsonl: file is not a database"
  const std::string db = library("lib.sqlite"), text = library("lib.jsonl");
  for (const char* args : {"", " --top 0", " --top 1", " --edge 3", " --edge 3 --edge 3 --top 0", " --edge 0 --edge 6",
                           " --min-length 0.01 --top 0", " --min-quality 0.02 --top 0", " --min-length 1"}) {
    INFO("query LIB" << args);
    const CliRun from_db = run_cli("query " + db + args + " --json"),
                 from_text = run_cli("query " + text + args + " --json");
    CHECK(from_text.status == from_db.status);
    CHECK(lines_without_seconds(from_text.out) == lines_without_seconds(from_db.out));
    CHECK(from_text.err == from_db.err);
    const CliRun table_db = run_cli("query " + db + args), table_text = run_cli("query " + text + args);
    CHECK(table_text.out == table_db.out);
  }
}

TEST_CASE("query prints a header line and each row's quality, which --min-quality filters on") {
  // before: no header; no quality, also with --min-quality
  const std::string db = library("lib.sqlite");
  const CliRun all = run_cli("query " + db + " --top 0");
  const std::vector<std::string> rows = lines_of(all.out);
  REQUIRE(rows.size() == 79);
  CHECK(rows[0] == "rank  status    min_length      quality  edges  regions");
  CHECK(rows[1] == "   1  found      0.0517638    0.0208794  [1,7]  e1 [0, 0.0517638]  e7 [0, 0.0517638]");
  CHECK_THAT(rows.back(), Catch::Matches(" *78  none +0 +-  \\[[0-9,]+\\]  \\(pruned\\)"));
  const CliRun good = run_cli("query " + db + " --top 0 --min-quality 0.02");
  const std::vector<std::string> kept = lines_of(good.out);
  REQUIRE(kept.size() > 1);
  for (std::size_t k = 1; k < kept.size(); ++k) CHECK(std::stod(kept[k].substr(28, 11)) >= 0.02);
  // An empty answer still has its header.
  const CliRun none = run_cli("query " + db + " --min-length 1");
  CHECK(none.status == 1);
  CHECK(none.out == rows[0] + "\n");
}

TEST_CASE("query says whether more match than it shows, without counting every match") {
  // before: "query: K of M matching assignments", M a count of every match (3.7 s on a 100-gon library)
  const std::string db = library("lib.sqlite");
  CHECK(run_cli("query " + db + " --top 3").err ==
        "query: the best 3 matching assignments; more match (--top 0 shows them all)\n");
  CHECK(run_cli("query " + db + " --top 0").err == "query: 78 matching assignments\n");
  CHECK(run_cli("query " + db + " --edge 0 --top 12").err == "query: 12 matching assignments\n");
  CHECK(run_cli("query " + db + " --edge 0 --top 11").err ==
        "query: the best 11 matching assignments; more match (--top 0 shows them all)\n");
  CHECK(run_cli("query " + db + " --edge 0 --edge 0 --top 1").err == "query: 1 matching assignment\n");
}

TEST_CASE("query warns on a partial library: a missing shard, missing lines, a torn last line") {
  // before: no warning
  const std::string shard = library("shard.sqlite", "--shard 1/2"), top = library("top.sqlite", "--top 5");
  const CliRun half = run_cli("query " + shard + " --top 1");
  CHECK(half.status == 0);
  CHECK_THAT(half.err, Catch::StartsWith("warning: " + shard +
                                         ": holds shards [1] of 2: a partial library "
                                         "(library-merge joins the shards of a run)\n"));
  CHECK_THAT(run_cli("query " + top).err,
             Catch::StartsWith("warning: " + top +
                               ": holds 5 of the 78 assignments of its run: a partial library "
                               "(an interrupted run, or library --top)\n"));
  // The JSON Lines library but its last line, and a torn one after it.
  std::vector<std::string> lines = lines_of(slurp(library("lib.jsonl")));
  const std::string torn = (dir() / "torn.jsonl").string();
  {
    std::ofstream out(torn);
    for (std::size_t k = 0; k + 1 < lines.size(); ++k) out << lines[k] << "\n";
    out << lines.back().substr(0, 40);
  }
  const CliRun cut = run_cli("query " + torn + " --top 1");
  CHECK(cut.status == 0);
  CHECK(cut.err == "warning: " + torn +
                       ": holds 77 of the 78 assignments of 2 fingers on 12 edges (as many as its "
                       "lines use): a partial library (an interrupted run, a shard, or library --top)\n"
                       "warning: " +
                       torn +
                       ": its last line is cut short (an interrupted run) and is "
                       "left out\n"
                       "query: the best 1 matching assignment; more match (--top 0 shows them all)\n");
  // Complete libraries get no warning.
  for (const std::string& file : {library("lib.sqlite"), library("lib.jsonl")})
    CHECK(run_cli("query " + file + " --top 0").err == "query: 78 matching assignments\n");
  // A line of another run is not part of the library.
  const std::string mixed = (dir() / "mixed.jsonl").string();
  json other = json::parse(lines[0]);
  other["friction"] = 0.25;
  std::ofstream(mixed) << lines[0] << "\n" << other.dump() << "\n";
  check_refused("query " + mixed, "error: " + mixed +
                                      ": line 2: is of another run than line 1 (its problem, method, "
                                      "friction, details, min_quality, number of fingers or --faces differ)");
}

TEST_CASE("the solve --method all table is aligned: each column starts or ends where its header does") {
  // before: "heuristic    found   0.32487545  13.2  yes" over "lp           found   0.79014398  0.264  yes"
  const CliRun r = run_cli("solve " + shipped_problem("fig5c-triangle-friction.json") + " --method all");
  const std::vector<std::string> lines = lines_of(r.out);
  const auto header =
      std::find_if(lines.begin(), lines.end(), [](const std::string& l) { return l.rfind("method ", 0) == 0; });
  REQUIRE(header != lines.end());
  REQUIRE(lines.end() - header == 5);
  const std::size_t status = header->find("status"), length_end = header->find("min length") + 10,
                    ms_end = header->find(" ms") + 3, certified = header->find("certified");
  for (auto row = header + 1; row != lines.end(); ++row) {
    INFO(*header << "\n" << *row);
    CHECK(((*row)[status - 1] == ' ' && (*row)[status] != ' '));
    CHECK(((*row)[length_end - 1] != ' ' && (*row)[length_end] == ' '));
    CHECK(((*row)[ms_end - 1] != ' ' && (*row)[ms_end] == ' '));
    CHECK(row->substr(certified) == "yes");
  }
}
