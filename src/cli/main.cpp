// fcregions: the command line (README.md "Commands"). A thin layer over
// the library: parse arguments, call, print, choose the exit status.

#include <CLI/CLI.hpp>
#include <functional>
#include <iostream>

#include "commands.hpp"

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

// Each add_* declares one subcommand and its options.
Command add_fc(CLI::App& app, Options& o) {
  CLI::App* fc = app.add_subcommand("fc", "Test one grasp exactly: is it force-closure, its margin and quality");
  add_problem(*fc, o);
  fc->add_option("S", o.positions, "arc length of each finger on its edge, in finger order")->required();
  return {fc, [&o] { return run_fc(o.problem, o.positions); }};
}

Command add_check(CLI::App& app, Options& o) {
  CLI::App* check = app.add_subcommand("check", "Certify that a result's regions are independent");
  add_problem(*check, o);
  check->add_option("RESULT", o.result, "result JSON file")->required();
  const CLI::Option* min_quality = check->add_option(
      "--min-quality", o.min_quality, "also require every grasp's Ferrari-Canny epsilon to be at least this (default: the problem's min_quality)");
  return {check, [&o, min_quality] { return run_check(o.problem, o.result, given(min_quality, o.min_quality)); }};
}

Command add_solve(CLI::App& app, Options& o) {
  CLI::App* solve = app.add_subcommand("solve", "Compute independent regions");
  add_problem(*solve, o);
  solve->add_option("--method", o.method, "heuristic, optimize, lp, global (default) or all");
  solve->add_option("--out", o.out, "write the result JSON here");
  solve->add_option("--svg", o.svg, "draw the regions (Fig. 5 of the paper); .svg, .png or .pdf by extension");
  const CLI::Option* min_quality = solve->add_option(
      "--min-quality", o.min_quality, "every grasp's Ferrari-Canny epsilon at least this (overrides min_quality)");
  return {solve, [&o, min_quality] {
            return run_solve(o.problem, o.method, o.out, o.svg, given(min_quality, o.min_quality));
          }};
}

Command add_tradeoff(CLI::App& app, Options& o) {
  CLI::App* tradeoff =
      app.add_subcommand("tradeoff", "The longest regions against the quality threshold q, 0 to q_max");
  add_problem(*tradeoff, o);
  tradeoff->add_option("--points", o.points, "points K of the curve, q = 0 to q_max (default 9; at least 2)");
  tradeoff->add_option("--method", o.method, "heuristic, optimize, lp or global (default)");
  tradeoff->add_option("-o,--out", o.out, "write the curve's JSON here (default: stdout) and print a table");
  tradeoff->add_option("--svg", o.svg, "draw the curve; .svg, .png or .pdf by extension");
  return {tradeoff, [&o] { return run_tradeoff(o.problem, o.points, o.method, o.out, o.svg); }};
}

Command add_subspaces(CLI::App& app, Options& o) {
  CLI::App* subspaces = app.add_subcommand("subspaces", "List the convex FC-subspaces (paper's Algorithm 1)");
  add_problem(*subspaces, o);
  subspaces->add_flag("--json", o.json, "print {\"subspaces\": [...]} instead of a table");
  return {subspaces, [&o] { return run_subspaces(o.problem, o.json); }};
}

Command add_library(CLI::App& app, Options& o) {
  LibraryArgs& lib = o.lib;
  CLI::App* library = app.add_subcommand("library", "Solve every assignment of N fingers to the object's edges");
  library->add_option("OBJECT", lib.object_file, "object JSON file (a problem file; its fingers are ignored)")
      ->required();
  library->add_option("--fingers", lib.fingers, "number of fingers N")->required();
  const CLI::Option* friction =
      library->add_option("--friction", o.friction, "friction mu of every finger (default: the object's)");
  library->add_option("--method", lib.method, "heuristic, optimize, lp or global (default)");
  library->add_option("--out", lib.out, "JSON Lines file, resumed when it exists (default: stdout)");
  library->add_option("--jobs", lib.jobs, "worker threads (default 0: one per core)");
  library->add_option("--shard", lib.shard, "take slice I of K (1-based), e.g. 2/3");
  library->add_option("--top", lib.top, "keep only the K best lines (default 0: all)");
  library->add_option("--details", lib.details, "method details in each line: none, summary or full (default)");
  const CLI::Option* min_quality = library->add_option(
      "--min-quality", o.min_quality, "every grasp's Ferrari-Canny epsilon at least this (overrides min_quality)");
  return {library, [&o, friction, min_quality] {
            o.lib.friction = given(friction, o.friction);
            o.lib.min_quality = given(min_quality, o.min_quality);
            return run_library(o.lib);
          }};
}

Command add_query(CLI::App& app, Options& o) {
  QueryArgs& args = o.query;
  CLI::App* query = app.add_subcommand("query", "Print the best assignments of an SQLite library");
  query->add_option("LIBRARY", args.library, "SQLite library (library --out LIB.sqlite)")->required();
  query->add_option("--edge", args.edges, "a finger on this edge; repeat for more fingers or edges");
  const CLI::Option* min_length =
      query->add_option("--min-length", o.min_length, "only assignments whose shortest region is this long");
  const CLI::Option* min_quality =
      query->add_option("--min-quality", o.min_quality, "only assignments whose regions' worst epsilon is this high");
  query->add_option("--top", args.top, "print the K best matches (default 10; 0: all)");
  query->add_flag("--json", args.json, "print the matching library lines (JSON Lines)");
  return {query, [&o, min_length, min_quality] {
            o.query.min_length = given(min_length, o.min_length);
            o.query.min_quality = given(min_quality, o.min_quality);
            return run_query(o.query);
          }};
}

Command add_library_merge(CLI::App& app, Options& o) {
  CLI::App* merge = app.add_subcommand("library-merge", "Merge SQLite library shards of one run");
  merge->add_option("OUT", o.merged, "the merged SQLite library (must not exist)")->required();
  merge->add_option("SHARD", o.shards, "SQLite libraries of shards of one run")->required();
  return {merge, [&o] { return run_library_merge(o.merged, o.shards); }};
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
  Options o;
  // In the order `fcregions --help` lists them.
  const std::vector<Command> commands{add_fc(app, o),       add_check(app, o),     add_solve(app, o),
                                      add_tradeoff(app, o), add_subspaces(app, o), add_library(app, o),
                                      add_query(app, o),    add_library_merge(app, o)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "error: " << e.what() << " (see fcregions --help)\n";
    return 2;
  }
  return dispatch(commands);
}
