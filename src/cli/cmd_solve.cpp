#include <cmath>
#include <iostream>
#include <optional>

#include "commands.hpp"
#include "fcregions/figure.hpp"
#include "io/result_json.hpp"
#include "fcregions/solve.hpp"
#include "format.hpp"
#include "base/replace_file.hpp"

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
  for (const Region& g : r.regions)
    std::cout << "  finger " << g.finger << "  edge " << problem.fingers[g.finger].edge << "  s ["
              << format_number(g.s.lo) << ", " << format_number(g.s.hi) << "]  length "
              << format_number(g.s.length()) << "\n";
}

void print_comparison(const std::vector<Result>& results) {
  std::cout << "method       status  min length     ms  certified\n";
  for (const Result& r : results) {
    std::string name = r.method;
    name.resize(11, ' ');
    std::string status = to_string(r.status);
    if (status.size() < 6) status.resize(6, ' ');
    const std::string length = r.status == Status::refused ? "-" : format_number(r.min_length(), 8);
    std::cout << name << "  " << status << "  " << length << "  " << format_number(r.seconds * 1e3, 3) << "  "
              << (r.status != Status::found ? "-" : r.certified ? "yes" : "NO") << "\n";
  }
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

int run_solve(const std::string& problem_file, const std::string& method_name, const std::string& out_file,
              const std::string& svg_file, std::optional<double> min_quality) {
  if (min_quality && !(std::isfinite(*min_quality) && *min_quality >= 0))
    throw InputError("--min-quality", "must be a finite number >= 0");
  Problem problem = with_file(problem_file, load_problem);
  if (min_quality) problem.min_quality = min_quality;
  if (!svg_file.empty() && !figure_format(svg_file))
    throw InputError("--svg", "'" + svg_file + "' does not end in .svg, .png or .pdf");
  if (!svg_file.empty() && !figures_available())
    throw InputError("--svg", "this fcregions was built without figures (FCREGIONS_FIGURES=OFF; they need cairo)");
  if (!out_file.empty()) check_replaceable(out_file);  // refused before solving: --out /dev/stdout
  std::vector<Method> methods;
  if (method_name == "all") {
    methods.assign(std::begin(kAllMethods), std::end(kAllMethods));
  } else if (auto m = method_from_string(method_name)) {
    methods.push_back(*m);
  } else {
    throw InputError("--method", "'" + method_name + "' is not one of heuristic, optimize, lp, global, all");
  }
  std::vector<Result> results;
  for (Method m : methods)
    results.push_back(with_file(problem_file, [&](const std::string&) { return solve(problem, m); }));
  for (const Result& r : results) print_summary(r, problem);
  if (results.size() > 1) print_comparison(results);
  // Nothing uncertified is written: not the result file, not the figure.
  const std::optional<std::string> text = result_file_text(results, problem);
  if (!text) {
    for (const Result& r : results)
      if (r.failed_certificate())
        std::cerr << "BUG: the " << r.method << " result failed its certificate; please report it with "
                  << problem_file << "\n";
    return 3;
  }
  if (!svg_file.empty()) {
    // With several methods, the figure shows the best result (the first on ties).
    const Result* best = &results.front();
    for (const Result& r : results)
      if (r.min_length() > best->min_length()) best = &r;
    try {
      write_figure(problem, *best, svg_file);
    } catch (const std::runtime_error& e) {
      std::cerr << "error: " << e.what() << "\n";
      return 2;
    }
  }
  // Written last and whole (base/replace_file.hpp): a failure is one line,
  // exit 2, and leaves no half-written result behind.
  if (!out_file.empty()) write_whole(out_file, *text);
  return exit_status(results);
}

}  // namespace fcregions::cli
