// fcregions: the command line (README.md "Commands"). A thin layer over
// the library: parse arguments (app.cpp), call, print, choose the exit
// status. Every option's value is checked by the parser (validators.hpp),
// so a value out of range is a usage error naming the option, before
// anything runs.

#include <CLI/CLI.hpp>
#include <iostream>

#include "app.hpp"
#include "commands.hpp"

namespace fcregions::cli {
namespace {

// The subcommand the command line named, with its arguments.
int run(const CommandLine& c) {
  if (c.command == "fc") return run_fc(c.fc.problem_file, c.fc.positions, c.fc.json);
  if (c.command == "check")
    return run_check(c.check.problem_file, c.check.result_file, c.check.min_quality, c.check.json);
  if (c.command == "solve") return run_solve(c.solve);
  if (c.command == "tradeoff") {
    const TradeoffArgs& t = c.tradeoff;
    return run_tradeoff(t.problem_file, t.points, t.method, t.out, t.svg, t.figure);
  }
  if (c.command == "subspaces") return run_subspaces(c.subspaces.problem_file, c.subspaces.json);
  if (c.command == "faces") return run_faces(c.faces.problem_file, c.faces.max_turn, c.faces.json);
  if (c.command == "library") return run_library(c.library);
  if (c.command == "query") return run_query(c.query);
  if (c.command == "report") return run_report(c.report);
  if (c.command == "compare") return run_compare(c.compare);
  if (c.command == "library-merge") return run_library_merge(c.merge.out, c.merge.shards);
  throw std::logic_error("no command '" + c.command + "'");
}

// Runs the subcommand; bad input is one line on stderr and exit status 2,
// anything else thrown a bug (3).
int dispatch(const CommandLine& c) {
  try {
    return run(c);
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
}

}  // namespace
}  // namespace fcregions::cli

int main(int argc, char** argv) {
  using namespace fcregions::cli;
  CLI::App app;
  CommandLine line;
  declare_app(app, line);
  try {
    parse_command_line(app, line, argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version
    return app.exit(e);
  } catch (const CLI::ValidationError& e) {  // already names the option and its rule
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const CLI::ParseError& e) {
    std::cerr << "error: " << e.what() << " (see fcregions --help)\n";
    return 2;
  } catch (const fcregions::InputError& e) {  // a first word that names no command
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  return dispatch(line);
}
