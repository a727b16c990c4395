// libFuzzer target: any bytes as a command line of fcregions, parsed by the
// CLI's own parser (src/cli/app.hpp: the same subcommands, options and
// validators) without running the command. The bytes are the words after
// `fcregions`, one per line (a NUL also ends a word), so a seed reads as a
// command line does: tests/fuzz/options/. Parsing must end in a CLI11
// parse error or the project's InputError (a word that names no command),
// each with a message, or in a command line whose every value lies inside
// its option's rule and is the one its text says (a whole number's decimal
// digits, the double nearest a number); anything else (another exception,
// a crash, UB) is a find.

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <sstream>

#include "app.hpp"
#include "fcregions/figure.hpp"
#include "fcregions/library.hpp"
#include "validators.hpp"

namespace {

using namespace fcregions::cli;

// More words than any real command line has only costs time.
constexpr std::size_t kMaxWords = 64;

std::vector<std::string> words_of(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> words(1);
  for (std::size_t i = 0; i < size && words.size() <= kMaxWords; ++i) {
    if (data[i] == '\n' || data[i] == '\0')
      words.emplace_back();
    else
      words.back() += static_cast<char>(data[i]);
  }
  if (words.back().empty()) words.pop_back();  // a file's last newline ends the last word, starts none
  return words;
}

void require(bool ok) {
  if (!ok) __builtin_trap();
}

bool given(const CLI::App& app, const std::string& command, const std::string& option) {
  return app.get_subcommand(command)->get_option(option)->count() > 0;
}

bool in(const std::string& value, const std::vector<std::string>& names) {
  return std::find(names.begin(), names.end(), value) != names.end();
}

// A value of a number() rule: finite, and in [lo, hi].
bool within(const std::optional<double>& v, double lo, double hi) {
  return !v || (std::isfinite(*v) && *v >= lo && *v <= hi);
}

// An output path that was given (the default is none, or "-") is not empty;
// a figure path is one a figure can be written to.
bool out_ok(const CLI::App& app, const std::string& command, const std::string& option, const std::string& path) {
  return !given(app, command, option) || !path.empty();
}
bool figure_ok(const std::string& path) {
  return path.empty() || (fcregions::figure_format(path).has_value() && fcregions::figures_available());
}

// The values of the parsed command against the rules of its options (app.cpp).
void check_values(const CLI::App& app, const CommandLine& c) {
  const double inf = std::numeric_limits<double>::infinity();
  const std::string& k = c.command;
  if (k == "fc") require(!c.fc.positions.empty());
  if (k == "check") require(within(c.check.min_quality, 0, inf));
  if (k == "solve") {
    require(in(c.solve.method, method_names(true)) && within(c.solve.min_quality, 0, inf));
    require(out_ok(app, k, "--out", c.solve.out) && figure_ok(c.solve.svg));
  }
  if (k == "tradeoff") {
    require(c.tradeoff.points >= 2 && c.tradeoff.points <= kMaxTradeoffPoints);
    require(in(c.tradeoff.method, method_names(false)) && figure_ok(c.tradeoff.svg));
    require(out_ok(app, k, "--out", c.tradeoff.out));
  }
  if (k == "library") {
    const LibraryArgs& l = c.library;
    require(l.fingers >= 1 && l.jobs <= kMaxJobs && in(l.method, method_names(false)) && !l.out.empty());
    require(fcregions::shard_from_string(l.shard).has_value() && fcregions::details_from_string(l.details));
    require(within(l.friction, 0, fcregions::kMaxFriction) && within(l.min_quality, 0, inf));
  }
  if (k == "query") {
    require(within(c.query.min_length, -inf, inf) && within(c.query.min_quality, -inf, inf));
    // whole_number(0) takes at most INT64_MAX: an edge a JSON number can name.
    for (std::size_t e : c.query.edges) require(e <= static_cast<std::size_t>(INT64_MAX));
  }
  if (k == "library-merge") require(!c.merge.out.empty() && c.merge.out != "-" && !c.merge.shards.empty());
  if (k == "report") require(!c.report.html.empty() && c.report.top <= kMaxReportFigures);
}

// The texts given to option `name` after the command's word, in order
// (`NAME VALUE` or `NAME=VALUE`), up to a `--`.
std::vector<std::string> texts_of(const std::vector<std::string>& words, const std::string& name) {
  std::vector<std::string> texts;
  auto it = std::find_if(words.begin() + 1, words.end(), [](const std::string& w) { return w.empty() || w[0] != '-'; });
  for (; it != words.end() && *it != "--"; ++it) {
    if (*it == name && it + 1 != words.end())
      texts.push_back(*++it);
    else if (it->rfind(name + "=", 0) == 0)
      texts.push_back(it->substr(name.size() + 1));
  }
  return texts;
}

// A whole number's value is its decimal digits' ("010" is ten), a number's
// the double nearest its text, as the validators read them.
template <class T>
void check_whole(const std::vector<std::string>& words, const std::string& name, const std::vector<T>& values) {
  const std::vector<std::string> texts = texts_of(words, name);
  if (texts.size() != values.size()) return;  // a default, or words the scan cannot tell apart
  for (std::size_t k = 0; k < texts.size(); ++k) {
    std::int64_t value = 0;
    const std::string& t = texts[k];
    require(std::from_chars(t.data(), t.data() + t.size(), value).ptr == t.data() + t.size());
    require(value >= 0 && static_cast<std::uint64_t>(value) == static_cast<std::uint64_t>(values[k]));
  }
}
void check_number(const std::vector<std::string>& words, const std::string& name, const std::optional<double>& value) {
  const std::vector<std::string> texts = texts_of(words, name);
  if (texts.size() != 1 || !value) return;
  const std::string& t = texts[0];
  const std::size_t skip = !t.empty() && t[0] == '+' ? 1 : 0;
  double expected = 0;
  require(std::from_chars(t.data() + skip, t.data() + t.size(), expected).ptr == t.data() + t.size());
  require(expected == *value);
}

// The values of the parsed command are the ones its words say.
void check_as_written(const std::vector<std::string>& words, const CommandLine& c) {
  const std::string& k = c.command;
  if (k == "tradeoff") check_whole(words, "--points", std::vector<long long>{c.tradeoff.points});
  if (k == "library") {
    check_whole(words, "--fingers", std::vector<std::size_t>{c.library.fingers});
    check_whole(words, "--jobs", std::vector<unsigned>{c.library.jobs});
    check_whole(words, "--top", std::vector<std::uint64_t>{c.library.top});
    check_number(words, "--friction", c.library.friction);
    check_number(words, "--min-quality", c.library.min_quality);
  }
  if (k == "query") {
    check_whole(words, "--edge", c.query.edges);
    check_whole(words, "--top", std::vector<std::uint64_t>{c.query.top});
    check_number(words, "--min-length", c.query.min_length);
    check_number(words, "--min-quality", c.query.min_quality);
  }
  if (k == "solve") check_number(words, "--min-quality", c.solve.min_quality);
  if (k == "report") check_whole(words, "--top", std::vector<std::uint64_t>{c.report.top});
  if (k == "check") check_number(words, "--min-quality", c.check.min_quality);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> words = words_of(data, size);
  words.insert(words.begin(), "fcregions");
  std::vector<const char*> argv;
  for (const std::string& w : words) argv.push_back(w.c_str());
  CLI::App app;
  CommandLine line;
  declare_app(app, line);
  try {
    parse_command_line(app, line, static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::Success& e) {  // --help, --version: printed as main prints them
    std::ostringstream out, err;
    require(app.exit(e, out, err) == 0 && !out.str().empty());
    return 0;
  } catch (const CLI::ParseError& e) {
    std::ostringstream out, err;
    require(std::string(e.what()).size() > 0 && app.exit(e, out, err) != 0);
    return 0;
  } catch (const fcregions::InputError& e) {
    require(std::string(e.what()).size() > 0);
    return 0;
  }
  // Exactly one command was parsed, and it is the one named.
  const std::vector<CLI::App*> parsed = app.get_subcommands();
  require(parsed.size() == 1 && parsed.front()->get_name() == line.command);
  check_values(app, line);
  check_as_written(words, line);
  return 0;
}
