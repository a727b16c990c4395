// fcregions: the command line (README.md "Commands"). A thin layer over
// the library: parse arguments, call, print, choose the exit status.

#include <CLI/CLI.hpp>
#include <iostream>

#include "commands.hpp"

int main(int argc, char** argv) {
  using namespace fcregions::cli;
  CLI::App app{"fcregions: force-closure independent regions on planar polygons"};
  app.require_subcommand(1);

  std::string problem, result, method = "global", out, svg;
  std::vector<std::string> positions;

  CLI::App* fc = app.add_subcommand("fc", "Test one grasp exactly: is it force-closure, its margin and quality");
  fc->add_option("PROBLEM", problem, "problem JSON file")->required();
  fc->add_option("S", positions, "arc length of each finger on its edge, in finger order")->required();

  CLI::App* check = app.add_subcommand("check", "Certify that a result's regions are independent");
  check->add_option("PROBLEM", problem, "problem JSON file")->required();
  check->add_option("RESULT", result, "result JSON file")->required();
  double min_quality = 0;
  CLI::Option* min_quality_option = check->add_option(
      "--min-quality", min_quality, "also require every grasp's Ferrari-Canny epsilon to be at least this (default: the problem's min_quality)");

  CLI::App* solve = app.add_subcommand("solve", "Compute independent regions");
  solve->add_option("PROBLEM", problem, "problem JSON file")->required();
  solve->add_option("--method", method, "heuristic, optimize, lp, global (default) or all");
  solve->add_option("--out", out, "write the result JSON here");
  solve->add_option("--svg", svg, "draw the regions (Fig. 5 of the paper); .svg, .png or .pdf by extension");
  double solve_quality = 0;
  CLI::Option* solve_quality_option = solve->add_option(
      "--min-quality", solve_quality, "every grasp's Ferrari-Canny epsilon at least this (overrides min_quality)");

  long long points = 9;
  CLI::App* tradeoff = app.add_subcommand("tradeoff", "The longest regions against the quality threshold q, 0 to q_max");
  tradeoff->add_option("PROBLEM", problem, "problem JSON file")->required();
  tradeoff->add_option("--points", points, "points K of the curve, q = 0 to q_max (default 9; at least 2)");
  tradeoff->add_option("--method", method, "heuristic, optimize, lp or global (default)");
  tradeoff->add_option("-o,--out", out, "write the curve's JSON here (default: stdout) and print a table");
  tradeoff->add_option("--svg", svg, "draw the curve; .svg, .png or .pdf by extension");

  bool json = false;
  CLI::App* subspaces = app.add_subcommand("subspaces", "List the convex FC-subspaces (paper's Algorithm 1)");
  subspaces->add_option("PROBLEM", problem, "problem JSON file")->required();
  subspaces->add_flag("--json", json, "print {\"subspaces\": [...]} instead of a table");

  LibraryArgs lib;
  double mu = 0;
  CLI::App* library = app.add_subcommand("library", "Solve every assignment of N fingers to the object's edges");
  library->add_option("OBJECT", lib.object_file, "object JSON file (a problem file; its fingers are ignored)")
      ->required();
  library->add_option("--fingers", lib.fingers, "number of fingers N")->required();
  CLI::Option* friction = library->add_option("--friction", mu, "friction mu of every finger (default: the object's)");
  library->add_option("--method", lib.method, "heuristic, optimize, lp or global (default)");
  library->add_option("--out", lib.out, "JSON Lines file, resumed when it exists (default: stdout)");
  library->add_option("--jobs", lib.jobs, "worker threads (default 0: one per core)");
  library->add_option("--shard", lib.shard, "take slice I of K (1-based), e.g. 2/3");
  library->add_option("--top", lib.top, "keep only the K best lines (default 0: all)");
  library->add_option("--details", lib.details, "method details in each line: none, summary or full (default)");
  double library_quality = 0;
  CLI::Option* library_quality_option = library->add_option(
      "--min-quality", library_quality, "every grasp's Ferrari-Canny epsilon at least this (overrides min_quality)");

  QueryArgs query_args;
  double min_length = 0;
  CLI::App* query = app.add_subcommand("query", "Print the best assignments of an SQLite library");
  query->add_option("LIBRARY", query_args.library, "SQLite library (library --out LIB.sqlite)")->required();
  query->add_option("--edge", query_args.edges, "a finger on this edge; repeat for more fingers or edges");
  CLI::Option* min_length_option =
      query->add_option("--min-length", min_length, "only assignments whose shortest region is this long");
  double query_quality = 0;
  CLI::Option* query_quality_option =
      query->add_option("--min-quality", query_quality, "only assignments whose regions' worst epsilon is this high");
  query->add_option("--top", query_args.top, "print the K best matches (default 10; 0: all)");
  query->add_flag("--json", query_args.json, "print the matching library lines (JSON Lines)");

  std::string merged;
  std::vector<std::string> shards;
  CLI::App* merge = app.add_subcommand("library-merge", "Merge SQLite library shards of one run");
  merge->add_option("OUT", merged, "the merged SQLite library (must not exist)")->required();
  merge->add_option("SHARD", shards, "SQLite libraries of shards of one run")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "error: " << e.what() << " (see fcregions --help)\n";
    return 2;
  }
  try {
    if (fc->parsed()) return run_fc(problem, positions);
    if (check->parsed())
      return run_check(problem, result, min_quality_option->count() ? std::optional<double>(min_quality) : std::nullopt);
    if (solve->parsed())
      return run_solve(problem, method, out, svg,
                       solve_quality_option->count() ? std::optional<double>(solve_quality) : std::nullopt);
    if (library->parsed()) {
      if (friction->count()) lib.friction = mu;
      if (library_quality_option->count()) lib.min_quality = library_quality;
      return run_library(lib);
    }
    if (subspaces->parsed()) return run_subspaces(problem, json);
    if (tradeoff->parsed()) return run_tradeoff(problem, points, method, out, svg);
    if (query->parsed()) {
      if (min_length_option->count()) query_args.min_length = min_length;
      if (query_quality_option->count()) query_args.min_quality = query_quality;
      return run_query(query_args);
    }
    if (merge->parsed()) return run_library_merge(merged, shards);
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
