// The command line's grammar (src/cli/app.hpp), parsed in process: what
// each option's text becomes. The CLI parses with the same code.

#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "app.hpp"
#include "base/number_text.hpp"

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

namespace {

// The double just below and just above `x`.
double below(double x) { return std::nextafter(x, -HUGE_VAL); }
double above(double x) { return std::nextafter(x, HUGE_VAL); }

// Every value of `values`, written exactly as the last word after
// `words`, is refused by its range rule (the message names the rule).
void check_refused(std::vector<std::string> words, const std::vector<double>& values, const std::string& rule) {
  for (double v : values) {
    std::vector<std::string> line = words;
    line.push_back(fcregions::exact_number(v));
    CAPTURE(line.back());
    CHECK_THROWS_WITH(parsed(line), Catch::Contains(rule));
  }
}

std::vector<std::string> with(std::vector<std::string> words, double value) {
  words.push_back(fcregions::exact_number(value));
  return words;
}

}  // namespace

// The ranges of the number options are inclusive to the last double: the
// ends themselves are read, the doubles next to them outside are refused.
// The ends are the documented ones (docs/library.md, docs/formats.md), not
// the constants of the code.
TEST_CASE("faces --max-turn reads 0 and 180 degrees and refuses the doubles just outside them") {
  const std::vector<std::string> words{"faces", "p.json", "--max-turn"};
  CHECK(parsed(with(words, 0.0)).faces.max_turn == 0.0);
  CHECK(parsed(with(words, 180.0)).faces.max_turn == 180.0);
  check_refused(words, {below(0.0), above(180.0), -1, 360}, "must be a number from 0 to 180");
}

TEST_CASE("solve --dpi reads 24 and 1200 and refuses the doubles just outside them") {
  const std::vector<std::string> words{"solve", "p.json", "--svg", "f.png", "--dpi"};
  CHECK(parsed(with(words, 24.0)).solve.figure.dpi == 24.0);
  CHECK(parsed(with(words, 1200.0)).solve.figure.dpi == 1200.0);
  check_refused(words, {below(24.0), above(1200.0), 0, -96}, "must be a number from 24 to 1200");
}

TEST_CASE("tradeoff --dpi reads 24 and 1200 and refuses the doubles just outside them") {
  const std::vector<std::string> words{"tradeoff", "p.json", "--svg", "f.png", "--dpi"};
  CHECK(parsed(with(words, 24.0)).tradeoff.figure.dpi == 24.0);
  CHECK(parsed(with(words, 1200.0)).tradeoff.figure.dpi == 1200.0);
  check_refused(words, {below(24.0), above(1200.0), 1e6}, "must be a number from 24 to 1200");
}

TEST_CASE("query --min-length refuses every number below 0 and reads 0 and above") {
  const std::vector<std::string> words{"query", "lib.jsonl", "--min-length"};
  CHECK(parsed(with(words, 0.0)).query.min_length == 0.0);
  CHECK(parsed(with(words, 2.5)).query.min_length == 2.5);
  check_refused(words, {below(0.0), -1e-300, -1}, "must be a finite number >= 0");
}

TEST_CASE("query --min-quality refuses every number below 0 and reads 0 and above") {
  const std::vector<std::string> words{"query", "lib.jsonl", "--min-quality"};
  CHECK(parsed(with(words, 0.0)).query.min_quality == 0.0);
  CHECK(parsed(with(words, 0.125)).query.min_quality == 0.125);
  check_refused(words, {below(0.0), -1e-300, -1}, "must be a finite number >= 0");
}
