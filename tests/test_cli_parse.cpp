// The command line's grammar (src/cli/app.hpp), parsed in process: what
// each option's text becomes. The CLI parses with the same code.

#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "app.hpp"

namespace {

using fcregions::cli::CommandLine;

// `fcregions WORDS...`, parsed.
CommandLine parsed(const std::vector<std::string>& words) {
  std::vector<const char*> argv{"fcregions"};
  for (const std::string& w : words) argv.push_back(w.c_str());
  CLI::App app;
  CommandLine line;
  fcregions::cli::declare_app(app, line);
  fcregions::cli::parse_command_line(app, line, static_cast<int>(argv.size()), argv.data());
  return line;
}

}  // namespace

TEST_CASE("a number option gets the double nearest its text even just past the middle between two doubles") {
  // 0.1's double, its next one up, and a text a hair above the middle
  // between them: the nearest double is the upper one. Before: CLI11 read
  // the text as a long double (the middle exactly) and rounded that to even,
  // the lower one (a find of tests/fuzz/fuzz_options.cpp).
  const double low = 0.1, high = std::nextafter(low, 1.0);
  const std::string text = "0.10000000000000001249000902703301107976585626602172851562510";
  CHECK(parsed({"query", "lib.jsonl", "--min-length", text}).query.min_length == high);
  CHECK(parsed({"query", "lib.jsonl", "--min-quality", "+" + text}).query.min_quality == high);
  CHECK(parsed({"solve", "p.json", "--min-quality", text}).solve.min_quality == high);
  CHECK(parsed({"check", "p.json", "r.json", "--min-quality=+" + text}).check.min_quality == high);
  const CommandLine library =
      parsed({"library", "o.json", "--fingers", "2", "--friction", text, "--min-quality", text});
  CHECK(library.library.friction == high);
  CHECK(library.library.min_quality == high);
  // Plain texts, and the sign of zero, as ever.
  CHECK(parsed({"query", "lib.jsonl", "--min-length", "0.1"}).query.min_length == low);
  const std::optional<double> zero = parsed({"query", "lib.jsonl", "--min-length", "-0"}).query.min_length;
  REQUIRE(zero);
  CHECK((*zero == 0 && std::signbit(*zero)));
  CHECK_FALSE(parsed({"query", "lib.jsonl"}).query.min_length);
}

// --min-quality of solve and check: a number from 0 up (number(0),
// validators.hpp), so below 0 is refused at parse time by its rule, however
// little below, and 0 and above are read as they are.
TEST_CASE("solve --min-quality refuses every number below 0 and reads 0 and above") {
  for (const char* text : {"-1", "-1e-300", "-4.9e-324"}) {
    CAPTURE(text);
    CHECK_THROWS_WITH(parsed({"solve", "p.json", "--min-quality", text}),
                      Catch::Contains("must be a finite number >= 0"));
  }
  CHECK(parsed({"solve", "p.json", "--min-quality", "0"}).solve.min_quality == 0.0);
  CHECK(parsed({"solve", "p.json", "--min-quality", "0.25"}).solve.min_quality == 0.25);
}

TEST_CASE("check --min-quality refuses every number below 0 and reads 0 and above") {
  for (const char* text : {"-1", "-1e-300", "-4.9e-324"}) {
    CAPTURE(text);
    CHECK_THROWS_WITH(parsed({"check", "p.json", "r.json", "--min-quality", text}),
                      Catch::Contains("must be a finite number >= 0"));
  }
  CHECK(parsed({"check", "p.json", "r.json", "--min-quality", "0.5"}).check.min_quality == 0.5);
}
