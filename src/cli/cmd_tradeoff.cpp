#include <iostream>

#include "commands.hpp"
#include "read_input.hpp"
#include "model/face.hpp"
#include "fcregions/figure.hpp"
#include "fcregions/tradeoff.hpp"
#include "format.hpp"
#include "write_whole.hpp"

namespace fcregions::cli {
namespace {

// One line per point: q, status, the raw bounds, the envelopes, what binds.
void print_table(const Tradeoff& curve) {
  std::cout << curve.problem << "  " << curve.method << ": q_max " << format_number(curve.q_max.epsilon)
            << " (best grasp found, " << curve.q_max.sampled << " sampled, " << curve.q_max.searches
            << " searches; proven at most " << format_number(curve.q_max.upper) << ")\n";
  std::cout << "         q  status       lower       upper  lower env.  upper env.  binds\n";
  for (const TradeoffPoint& p : curve.points) {
    auto cell = [](const std::optional<double>& x) { return align_right(x ? format_number(*x, 6) : "-", 10); };
    std::cout << cell(p.q) << "  " << align_left(to_string(p.result.status), 7) << "  " << cell(p.lower) << "  "
              << cell(p.upper) << "  " << cell(p.lower_envelope) << "  " << cell(p.upper_envelope) << "  "
              << (p.knee ? "knee: " : "") << (p.binds ? p.binds->label : p.result.reason) << "\n";
  }
}

}  // namespace

int run_tradeoff(const std::string& problem_file, long long points, const std::string& method_name,
                 const std::string& out_file, const std::string& svg_file, const FigureArgs& figure_args) {
  const Method method = method_from_string(method_name).value();  // --points and --method: checked by the parser
  const std::string out = out_file.empty() ? "-" : out_file;
  check_output(out);  // refused before solving: --out /dev/stdout
  const FigureOptions figure = figure_options(figure_args, svg_file, {960, 600, kReferenceDpi});
  const Problem problem = read_problem(problem_file);
  with_file(problem_file, [&](const std::string&) { require_edges_only(problem, "tradeoff"); return 0; });
  const Tradeoff curve = with_file(problem_file, [&](const std::string&) {
    return tradeoff_curve(problem, method, static_cast<std::size_t>(points));
  });
  const std::optional<std::string> text = tradeoff_text(curve, problem);
  if (!text) {
    std::cerr << "BUG: a result of the curve failed its certificate; please report it with " << problem_file << "\n";
    return 3;
  }
  if (!svg_file.empty()) {
    try {
      write_tradeoff_figure(curve, svg_file, figure);
    } catch (const std::runtime_error& e) {
      std::cerr << "error: " << e.what() << "\n";
      return 2;
    }
  }
  write_output(out, *text);  // whole, or one line and exit 2
  if (out != "-") print_table(curve);
  bool answered = false;
  for (const TradeoffPoint& p : curve.points) {
    if (p.result.status == Status::found) return 0;
    answered = answered || p.result.status == Status::none;
  }
  return answered ? 1 : 4;
}

}  // namespace fcregions::cli
