#pragma once
// The fcregions subcommands. Each returns the process exit status:
// 0 yes / success, 1 a valid question whose answer is no, 2 bad input.
// Bad input is thrown as FileError (or InputError for the command line) and
// turned into one line on stderr by main().

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "base/file_error.hpp"
#include "fcregions/problem.hpp"
#include "figure_args.hpp"

namespace fcregions::cli {

// Upper bounds of options that have no natural one, so that a typo cannot
// start a run that never ends: more points than a figure has pixels across,
// more worker threads than any machine this is run on has cores.
inline constexpr long long kMaxTradeoffPoints = 1000;
inline constexpr unsigned kMaxJobs = 1024;
// Figures in one report (each some tens of kB of SVG).
inline constexpr std::uint64_t kMaxReportFigures = 1000;

// json: the verdict as one JSON object on stdout (docs/formats.md, "fc --json").
int run_fc(const std::string& problem_file, const std::vector<std::string>& positions, bool json);
// min_quality: also require the regions' worst Ferrari-Canny epsilon to reach
// it (default: the problem's min_quality, when above 0). json: the verdicts
// as one JSON object on stdout (docs/formats.md, "check --json").
int run_check(const std::string& problem_file, const std::string& result_file, std::optional<double> min_quality,
              bool json);

struct SolveArgs {
  std::string problem_file;
  std::string method = "global";  // a method's name, or "all"
  std::string out;                // the result file; "-": stdout, instead of the summary; empty: none
  std::string svg;
  FigureArgs figure;                  // --svg's canvas
  std::optional<double> min_quality;  // overrides the problem's min_quality
  bool json = false;                  // the summary as one JSON object (docs/formats.md, "solve --json")
};
int run_solve(const SolveArgs& args);
int run_subspaces(const std::string& problem_file, bool json);
// The faces of the problem's (or object's) polygon whose turning angle at
// every inner vertex is at most max_turn_degrees (model/smooth_faces.hpp);
// json: {"problem", "max_turn", "faces": [{face, edges, length, turn}]}.
int run_faces(const std::string& problem_file, double max_turn_degrees, bool json);
// The trade-off curve (tradeoff.hpp) with `points` >= 2 points: its JSON on
// stdout (out_file empty or "-"), or in out_file with a table on stdout; the
// figure in svg_file. 0 when some point found regions, 1 when none did and
// some answered `none`, 4 when every point was refused.
int run_tradeoff(const std::string& problem_file, long long points, const std::string& method,
                 const std::string& out_file, const std::string& svg_file, const FigureArgs& figure);

struct LibraryArgs {
  std::string object_file;
  std::size_t fingers = 0;
  std::optional<double> friction;
  std::optional<double> min_quality;  // overrides the object's
  std::string method = "global";
  std::string out = "-";  // "-": JSON Lines on stdout
  unsigned jobs = 0;  // 0: one per core
  std::string shard = "1/1";
  std::uint64_t top = 0;          // keep the best `top` lines; 0: all
  std::string details = "full";   // none, summary or full
  std::optional<double> faces;    // --faces DEG: fingers on the faces of `faces --max-turn DEG`, not on edges
};
int run_library(const LibraryArgs& args);

struct QueryArgs {
  std::string library;             // an SQLite library (.sqlite, .db) or a JSON Lines one
  std::vector<std::size_t> edges;  // each one a finger on that edge (repeated: as many fingers)
  std::optional<double> min_length;
  std::optional<double> min_quality;  // a worst epsilon of the regions at least this
  std::uint64_t top = 10;  // 0: every match
  bool json = false;       // the matching lines, as JSON Lines
};
int run_query(const QueryArgs& args);

// An HTML report of a library (docs/formats.md, "Library reports").
struct ReportArgs {
  std::string library;                // an SQLite library (.sqlite, .db) or a JSON Lines one
  std::optional<std::string> object;  // the object file; default: the one the library records
  std::string html;                   // the page; "-": stdout
  std::uint64_t top = 50;             // figures for the `top` best lines with regions
  FigureArgs figure;                  // their canvas (the page scales each to its column)
};
int run_report(const ReportArgs& args);

// Every method on every problem (docs/formats.md, "Comparison reports"): a
// table per problem on stdout (unless a report goes there), the JSON and the
// HTML report where asked.
struct CompareArgs {
  std::vector<std::string> problems;
  std::string html, json;  // "-": stdout; empty: none
  FigureArgs figure;       // the report's figures' canvas
};
int run_compare(const CompareArgs& args);

// Merges SQLite shards of one run into a new library `out`.
int run_library_merge(const std::string& out, const std::vector<std::string>& shards);

}  // namespace fcregions::cli
