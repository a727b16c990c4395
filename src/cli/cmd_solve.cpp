#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "commands.hpp"
#include "read_input.hpp"
#include "fcregions/figure.hpp"
#include "io/result_json.hpp"
#include "fcregions/solve.hpp"
#include "format.hpp"
#include "method_table.hpp"
#include "write_whole.hpp"

namespace fcregions::cli {
namespace {

void print_summary(const Result& r, const Problem& problem) {
  std::cout << r.problem << "  " << r.method << ": " << to_string(r.status);
  if (r.status == Status::found)
    std::cout << "  min length " << format_number(r.min_length()) << (r.certified ? "  certified" : "  NOT CERTIFIED");
  std::cout << "  (" << format_number(r.seconds * 1e3, 3) << " ms)\n";
  if (r.status != Status::found) std::cout << "  " << r.reason << "\n";
  if (r.threshold) {
    std::cout << "  every grasp has quality >= " << format_number(r.threshold->min_quality) << " (regions "
              << to_string(r.threshold->made) << ")";
    if (r.bounds)
      std::cout << "; proven upper bound " << format_number(r.bounds->upper) << ", gap "
                << format_number(r.bounds->upper - r.min_length());
    std::cout << "\n";
  } else if (r.bounds)
    std::cout << "  a lower bound under the distance limits; "
              << (r.bounds->kind == LengthBounds::Kind::proven ? "proven upper bound " : "relaxation bound (distance limits dropped) ")
              << format_number(r.bounds->upper) << ", gap " << format_number(r.bounds->upper - r.min_length()) << "\n";
  for (const Region& g : r.regions) {
    const Finger& f = problem.fingers[g.finger];
    std::cout << "  finger " << g.finger;
    if (f.face_last && *f.face_last != f.edge)
      std::cout << "  face [" << f.edge << ", " << *f.face_last << "]";
    else
      std::cout << "  edge " << f.edge;
    std::cout << "  s [" << format_number(g.s.lo) << ", " << format_number(g.s.hi) << "]  length "
              << format_number(g.s.length()) << "\n";
  }
}

// One result of the summary as JSON (docs/formats.md, "solve --json"): the
// result file's fields but the problem's name and the method's details.
nlohmann::json summary_json(const Result& r, const Problem& problem) {
  static const char* const kFields[] = {"bounds",  "certified", "method",  "min_length", "quality", "reason",
                                        "refusal", "regions",   "seconds", "status",     "threshold", "faces"};
  const nlohmann::json whole = to_json(r, problem);
  nlohmann::json j = nlohmann::json::object();
  for (const char* field : kFields)
    if (whole.contains(field)) j[field] = whole[field];
  return j;
}

// The summary on stdout: a block per result (and the table for several),
// or one JSON object.
void print_results(const std::vector<Result>& results, const Problem& problem, bool as_json) {
  if (!as_json) {
    for (const Result& r : results) print_summary(r, problem);
    if (results.size() > 1) print_method_table(results);
    return;
  }
  nlohmann::json list = nlohmann::json::array();
  for (const Result& r : results) list.push_back(summary_json(r, problem));
  std::cout << nlohmann::json{{"problem", problem.name}, {"results", list}}.dump(2) << "\n";
}

// 0 when some method found (certified) regions, 1 when none did and some
// answered `none`, 4 when every method refused the problem as too large.
int exit_status(const std::vector<Result>& results) {
  bool answered = false;
  for (const Result& r : results) {
    if (r.status == Status::found) return 0;
    answered = answered || r.status == Status::none;
  }
  return answered ? 1 : 4;
}

}  // namespace

int run_solve(const SolveArgs& args) {
  // Standard output holds one document: the result file or the summary.
  if (args.out == "-" && args.json)
    throw InputError("--json", "cannot share standard output with --out - (the result file); give --out a file");
  Problem problem = read_problem(args.problem_file);
  if (args.min_quality) problem.min_quality = args.min_quality;
  if (!args.out.empty()) check_output(args.out);  // refused before solving: --out /dev/stdout
  const FigureOptions figure = figure_options(args.figure, args.svg, {});
  std::vector<Method> methods;
  if (args.method == "all")
    methods.assign(std::begin(kAllMethods), std::end(kAllMethods));
  else
    methods.push_back(method_from_string(args.method).value());  // checked by the parser
  std::vector<Result> results;
  for (Method m : methods)
    results.push_back(with_file(args.problem_file, [&](const std::string&) { return solve(problem, m); }));
  // Nothing uncertified is written: not the result file, not the figure,
  // not the JSON summary (the text summary says NOT CERTIFIED).
  const std::optional<std::string> text = result_file_text(results, problem);
  if (args.out != "-" && (text || !args.json)) print_results(results, problem, args.json);
  if (!text) {
    for (const Result& r : results)
      if (r.failed_certificate())
        std::cerr << "BUG: the " << r.method << " result failed its certificate; please report it with "
                  << args.problem_file << "\n";
    return 3;
  }
  if (!args.svg.empty()) {
    // With several methods, the figure shows the best result (the first on ties).
    const Result* best = &results.front();
    for (const Result& r : results)
      if (r.min_length() > best->min_length()) best = &r;
    try {
      write_figure(problem, *best, args.svg, figure);
    } catch (const std::runtime_error& e) {
      std::cerr << "error: " << e.what() << "\n";
      return 2;
    }
  }
  // Written last and whole: a failure is one line, exit 2, and leaves no
  // half-written result behind.
  if (!args.out.empty()) write_output(args.out, *text);
  return exit_status(results);
}

}  // namespace fcregions::cli
