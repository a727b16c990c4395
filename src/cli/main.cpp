// fcregions: the command line (README.md "Commands"). A thin layer over
// the library: parse arguments, call, print, choose the exit status. Every
// option's value is checked by the parser (validators.hpp), so a value out
// of range is a usage error naming the option, before anything runs.

#include <CLI/CLI.hpp>
#include <functional>
#include <iostream>

#include "commands.hpp"
#include "base/number_text.hpp"
#include "fcregions/library.hpp"
#include "library/library_options.hpp"
#include "validators.hpp"
#include "version.hpp"

namespace fcregions::cli {
namespace {

// The values of every subcommand's options, as CLI11 fills them in. The
// subcommands that take the same option share its value (`problem`,
// `min_quality`): the command line runs one subcommand only.
struct Options {
  std::string problem, result, method = "global", out, svg;
  std::vector<std::string> positions;
  double min_quality = 0;
  long long points = 9;
  bool json = false;
  LibraryArgs lib;
  double friction = 0;
  QueryArgs query;
  double min_length = 0;
  std::string merged;
  std::vector<std::string> shards;
};

// A subcommand declared on the app, and the call that runs it once the
// command line is parsed.
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

// The value of an option without a default of its own: nothing when the
// command line does not give it.
std::optional<double> given(const CLI::Option* option, double value) {
  return option->count() ? std::optional<double>(value) : std::nullopt;
}

void add_problem(CLI::App& command, Options& o) {
  command.add_option("PROBLEM", o.problem, "problem JSON file")->required();
}

// --min-quality of solve, check and library: a threshold on epsilon.
CLI::Option* add_min_quality(CLI::App& command, Options& o, const std::string& help) {
  return command.add_option("--min-quality", o.min_quality, help)->check(number(0));
}

// --method: one of the methods (and "all" when `with_all`).
// `rule`, when given, checks it instead (library's: library/library_options.hpp).
void add_method(CLI::App& command, std::string& method, bool with_all, const CLI::Validator* rule = nullptr) {
  const std::vector<std::string> names = method_names(with_all);
  std::string listed;
  for (const std::string& name : names) listed += (listed.empty() ? "" : ", ") + name;
  command.add_option("--method", method, listed + " (default global)")->check(rule ? *rule : one_of(names));
}

// Each add_* declares one subcommand and its options.
Command add_fc(CLI::App& app, Options& o) {
  CLI::App* fc = app.add_subcommand("fc", "Test one grasp exactly: is it force-closure, its margin and quality");
  add_problem(*fc, o);
  fc->add_option("S", o.positions, "arc length of each finger on its edge, in finger order")->required();
  fc->add_flag("--json", o.json, "print the verdict as one JSON object (docs/formats.md)");
  return {fc, [&o] { return run_fc(o.problem, o.positions, o.json); }};
}

Command add_check(CLI::App& app, Options& o) {
  CLI::App* check = app.add_subcommand("check", "Certify that a result's regions are independent");
  add_problem(*check, o);
  check->add_option("RESULT", o.result, "result JSON file")->required();
  const CLI::Option* min_quality =
      add_min_quality(*check, o,
                      "also require every grasp's Ferrari-Canny epsilon to be at least this "
                      "(default: the problem's min_quality)");
  check->add_flag("--json", o.json, "print the verdicts as one JSON object (docs/formats.md)");
  return {check, [&o, min_quality] {
            return run_check(o.problem, o.result, given(min_quality, o.min_quality), o.json);
          }};
}

Command add_solve(CLI::App& app, Options& o) {
  CLI::App* solve = app.add_subcommand("solve", "Compute independent regions");
  add_problem(*solve, o);
  add_method(*solve, o.method, true);
  solve->add_option("--out", o.out, "write the result JSON here (-: standard output, instead of the summary)")
      ->check(output_path());
  solve->add_option("--svg", o.svg, "draw the regions (Fig. 5 of the paper); .svg, .png or .pdf by extension")
      ->check(figure_path());
  const CLI::Option* min_quality =
      add_min_quality(*solve, o, "every grasp's Ferrari-Canny epsilon at least this (overrides min_quality)");
  solve->add_flag("--json", o.json, "print the summary as one JSON object (docs/formats.md)");
  return {solve, [&o, min_quality] {
            return run_solve({o.problem, o.method, o.out, o.svg, given(min_quality, o.min_quality), o.json});
          }};
}

Command add_tradeoff(CLI::App& app, Options& o) {
  CLI::App* tradeoff =
      app.add_subcommand("tradeoff", "The longest regions against the quality threshold q, 0 to q_max");
  add_problem(*tradeoff, o);
  tradeoff->add_option("--points", o.points, "points K of the curve, q = 0 to q_max (default 9)")
      ->transform(whole_number(2, kMaxTradeoffPoints));
  add_method(*tradeoff, o.method, false);
  tradeoff->add_option("-o,--out", o.out, "write the curve's JSON here and print a table (default -: standard output)")
      ->check(output_path());
  tradeoff->add_option("--svg", o.svg, "draw the curve; .svg, .png or .pdf by extension")->check(figure_path());
  return {tradeoff, [&o] { return run_tradeoff(o.problem, o.points, o.method, o.out, o.svg); }};
}

Command add_subspaces(CLI::App& app, Options& o) {
  CLI::App* subspaces = app.add_subcommand("subspaces", "List the convex FC-subspaces (paper's Algorithm 1)");
  add_problem(*subspaces, o);
  subspaces->add_flag("--json", o.json, "print {\"subspaces\": [...]} instead of a table");
  return {subspaces, [&o] { return run_subspaces(o.problem, o.json); }};
}

// library's options but --min-quality and --friction, which have no default of their own.
void add_library_options(CLI::App& library, LibraryArgs& lib) {
  library.add_option("--fingers", lib.fingers, "number of fingers N")->required()->transform(whole_number(1));
  // The rules Python's fcregions.library checks too (library/library_options.hpp).
  const CLI::Validator method_rule = checked_by(method_error);
  add_method(library, lib.method, false, &method_rule);
  library
      .add_option("--out", lib.out,
                  "FILE.jsonl (JSON Lines) or LIB.sqlite / LIB.db (SQLite, by extension), resumed when it exists "
                  "(default -: JSON Lines on standard output)")
      ->check(output_path());
  library.add_option("--jobs", lib.jobs, "worker threads (default 0: one per core)")
      ->transform(whole_number(0, kMaxJobs));
  library.add_option("--shard", lib.shard, "take slice I of K (1-based), e.g. 2/3")
      ->check(checked_by(shard_error));
  library.add_option("--top", lib.top, "keep only the K best lines (default 0: all)")->transform(whole_number(0));
  library.add_option("--details", lib.details, "method details in each line: none, summary or full (default)")
      ->check(checked_by(details_error));
}

Command add_library(CLI::App& app, Options& o) {
  CLI::App* library = app.add_subcommand(
      "library", "Solve every assignment of N fingers to the object's edges, into JSON Lines or SQLite (.sqlite)");
  library->add_option("OBJECT", o.lib.object_file, "object JSON file (a problem file; its fingers are ignored)")
      ->required();
  add_library_options(*library, o.lib);
  const CLI::Option* friction =
      library->add_option("--friction", o.friction, "friction mu of every finger (default: the object's)")
          ->check(number_checked_by(friction_error, "NUMBER in 0.." + format_number(kMaxFriction)));
  const CLI::Option* min_quality =
      library
          ->add_option("--min-quality", o.min_quality,
                       "every grasp's Ferrari-Canny epsilon at least this (overrides min_quality)")
          ->check(number_checked_by(min_quality_error, "NUMBER >= 0"));
  return {library, [&o, friction, min_quality] {
            o.lib.friction = given(friction, o.friction);
            o.lib.min_quality = given(min_quality, o.min_quality);
            return run_library(o.lib);
          }};
}

Command add_query(CLI::App& app, Options& o) {
  QueryArgs& args = o.query;
  CLI::App* query = app.add_subcommand("query", "Print the best assignments of a library (SQLite or JSON Lines)");
  query->add_option("LIBRARY", args.library, "LIB.sqlite or LIB.db (SQLite), else a JSON Lines library")->required();
  query->add_option("--edge", args.edges, "a finger on this edge; repeat for more fingers or edges")
      ->transform(whole_number(0));
  const CLI::Option* min_length =
      query->add_option("--min-length", o.min_length, "only assignments whose shortest region is this long")
          ->check(number());
  const CLI::Option* min_quality =
      query->add_option("--min-quality", o.min_quality, "only assignments whose regions' worst epsilon is this high")
          ->check(number());
  query->add_option("--top", args.top, "print the K best matches (default 10; 0: all)")->transform(whole_number(0));
  query->add_flag("--json", args.json, "print the matching library lines (JSON Lines)");
  return {query, [&o, min_length, min_quality] {
            o.query.min_length = given(min_length, o.min_length);
            o.query.min_quality = given(min_quality, o.min_quality);
            return run_query(o.query);
          }};
}

Command add_library_merge(CLI::App& app, Options& o) {
  CLI::App* merge = app.add_subcommand("library-merge", "Merge SQLite library shards of one run");
  merge->add_option("OUT", o.merged, "the merged SQLite library (must not exist)")
      ->required()
      ->check(accepted_by([](const std::string& s) { return s != "-" && !s.empty(); },
                          "a file (an SQLite library cannot go to standard output)"));
  merge->add_option("SHARD", o.shards, "SQLite libraries of shards of one run")->required();
  return {merge, [&o] { return run_library_merge(o.merged, o.shards); }};
}

// The first word that is not an option names the command (the app's own
// options, --help and --version, take no value); when it names none, what
// to say, else "".
std::string unknown_command(int argc, char** argv, const std::vector<Command>& commands) {
  std::string names;
  for (const Command& c : commands) names += (names.empty() ? "" : ", ") + c.app->get_name();
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (!word.empty() && word[0] == '-') continue;
    for (const Command& c : commands)
      if (c.app->get_name() == word) return "";
    return "'" + word + "' is not a command; the commands are " + names;
  }
  return "";
}

// Runs the subcommand the command line named; bad input is one line on
// stderr and exit status 2, anything else thrown a bug (3).
int dispatch(const std::vector<Command>& commands) {
  try {
    for (const Command& c : commands)
      if (c.app->parsed()) return c.run();
  } catch (const fcregions::FileError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const fcregions::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "BUG: " << e.what() << " (please report it with the input files)\n";
    return 3;
  }
  return 2;
}

}  // namespace
}  // namespace fcregions::cli

int main(int argc, char** argv) {
  using namespace fcregions::cli;
  CLI::App app{"fcregions: force-closure independent regions on planar polygons"};
  app.require_subcommand(1);
  app.set_version_flag("--version", version_text(), "print the version and the git commit, and exit");
  Options o;
  // In the order `fcregions --help` lists them.
  const std::vector<Command> commands{add_fc(app, o),       add_check(app, o),     add_solve(app, o),
                                      add_tradeoff(app, o), add_subspaces(app, o), add_library(app, o),
                                      add_query(app, o),    add_library_merge(app, o)};
  if (const std::string unknown = unknown_command(argc, argv, commands); !unknown.empty()) {
    std::cerr << "error: " << unknown << "\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version
    return app.exit(e);
  } catch (const CLI::ValidationError& e) {  // already names the option and its rule
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const CLI::ParseError& e) {
    std::cerr << "error: " << e.what() << " (see fcregions --help)\n";
    return 2;
  }
  return dispatch(commands);
}
