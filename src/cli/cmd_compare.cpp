// fcregions compare: every method on every problem (docs/formats.md,
// "Comparison reports"): a table per problem on stdout, and the JSON and
// HTML reports.

#include <iostream>

#include "commands.hpp"
#include "method_table.hpp"
#include "report/comparison.hpp"
#include "write_whole.hpp"

namespace fcregions::cli {

int run_compare(const CompareArgs& args) {
  if (!args.html.empty()) check_output(args.html);
  if (!args.json.empty()) check_output(args.json);
  if (args.html == "-" && args.json == "-")
    throw InputError("--json", "cannot share standard output with --html -; give one of them a file");
  const FigureOptions figure = figure_options(args.figure, "", {480, 360, kReferenceDpi});  // inline SVG: no PNG
  const std::vector<report::ProblemComparison> comparisons = report::compare_problems(args.problems);
  bool failed = false;
  for (const report::ProblemComparison& c : comparisons)
    for (const Result& r : c.results)
      if (r.failed_certificate()) {
        std::cerr << "BUG: the " << r.method << " result failed its certificate; please report it with " << c.file
                  << "\n";
        failed = true;
      }
  if (failed) return 3;  // nothing uncertified is written
  if (args.html != "-" && args.json != "-")
    for (const report::ProblemComparison& c : comparisons) {
      std::vector<std::optional<double>> ratios;
      for (const Result& r : c.results)
        ratios.push_back(&r == &report::global_of(c) ? std::nullopt : report::ratio_to_global(r, report::global_of(c)));
      std::cout << c.problem.name << " (" << c.file << ")\n";
      print_method_table(c.results, &ratios);
    }
  if (!args.json.empty()) write_output(args.json, report::comparison_json(comparisons));
  if (!args.html.empty()) write_output(args.html, report::comparison_html(comparisons, figure));
  return 0;
}

}  // namespace fcregions::cli
