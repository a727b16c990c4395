#pragma once
// The command line's grammar: every subcommand and option of fcregions,
// declared on a CLI11 app, and parsed into what the subcommand will be
// called with. Nothing here runs a command (main.cpp does), so that the
// fuzzer (tests/fuzz/fuzz_options.cpp) parses exactly what the program
// parses, with the same validators, without solving anything.

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"

namespace fcregions::cli {

struct FcArgs {
  std::string problem_file;
  std::vector<std::string> positions;  // read by run_fc, which names each bad one
  bool json = false;
};

struct CheckArgs {
  std::string problem_file, result_file;
  std::optional<double> min_quality;  // default: the problem's
  bool json = false;
};

struct TradeoffArgs {
  std::string problem_file;
  long long points = 9;
  std::string method = "global";
  std::string out, svg;  // out empty or "-": standard output
  FigureArgs figure;     // --svg's canvas
};

struct SubspacesArgs {
  std::string problem_file;
  bool json = false;
};

struct FacesArgs {
  std::string problem_file;
  double max_turn = 0.0;
  bool json = false;
};

struct MergeArgs {
  std::string out;
  std::vector<std::string> shards;
};

// What a parsed command line asks for: `command` names the subcommand, and
// only its member is filled in.
struct CommandLine {
  std::string command;
  FcArgs fc;
  CheckArgs check;
  SolveArgs solve;
  TradeoffArgs tradeoff;
  SubspacesArgs subspaces;
  FacesArgs faces;
  LibraryArgs library;
  QueryArgs query;
  MergeArgs merge;
  ReportArgs report;
  CompareArgs compare;
};

// Declares the whole command line on `app`: its description, --version,
// and the subcommands with their options (in the order `fcregions --help`
// lists them), each filling its member of `line`, which must outlive
// `app`'s parsing.
void declare_app(CLI::App& app, CommandLine& line);

// Parses argv with an app that declare_app made, then sets
// line.command. Throws CLI::Success (--help, --version: app.exit prints
// them), another CLI::ParseError for a bad command line (a
// CLI::ValidationError names the option and its rule), and InputError
// when the first word that is not an option names no command.
void parse_command_line(CLI::App& app, CommandLine& line, int argc, const char* const* argv);

}  // namespace fcregions::cli
