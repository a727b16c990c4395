// The comparison's HTML page (comparison.hpp).
#include "fcregions/figure.hpp"
#include "report/charts.hpp"
#include "report/comparison.hpp"
#include "report/glyph_pool.hpp"
#include "report/html_page.hpp"
#include "report/svg_writer.hpp"

namespace fcregions::report {
namespace {

std::string cell(const std::string& text, bool number = false) {
  return std::string(number ? "<td class=\"n\">" : "<td>") + escape_xml(text) + "</td>";
}

std::string table(const std::vector<ProblemComparison>& comparisons) {
  std::string t = "<table id=\"comparison\"><thead><tr><th>problem</th><th>method</th><th>status</th>"
                  "<th class=\"n\">min length</th><th class=\"n\">ms</th><th>certified</th>"
                  "<th class=\"n\">ratio to global</th></tr></thead><tbody>\n";
  for (const ProblemComparison& c : comparisons)
    for (const Result& r : c.results) {
      const std::optional<double> ratio = ratio_to_global(r, global_of(c));
      t += "<tr>" + cell(&r == &c.results.front() ? c.problem.name : "") + cell(r.method) + cell(to_string(r.status)) +
           cell(r.status == Status::refused ? "–" : short_number(r.min_length(), 8), true) +
           cell(short_number(r.seconds * 1e3, 3), true) +
           cell(r.status != Status::found ? "–" : r.certified ? "yes" : "NO") +
           cell(&r == &global_of(c) ? "" : ratio ? short_number(*ratio, 4) : "–", true) + "</tr>\n";
    }
  return t + "</tbody></table>\n";
}

std::string strip(const std::vector<ProblemComparison>& comparisons) {
  std::vector<std::string> methods;
  std::vector<std::vector<double>> ratios;
  for (Method m : kAllMethods)
    if (m != Method::global) methods.push_back(to_string(m));
  ratios.resize(methods.size());
  for (const ProblemComparison& c : comparisons)
    for (std::size_t k = 0; k < methods.size(); ++k)
      if (const auto ratio = ratio_to_global(c.results[k], global_of(c))) ratios[k].push_back(*ratio);
  return strip_svg(methods, ratios, "min length / global's", 1.0, 520, 320);
}

// The longest of the paper's methods (the first on ties), or nothing when none found regions.
const Result* best_paper_result(const ProblemComparison& c) {
  const Result* best = nullptr;
  for (const Result& r : c.results)
    if (&r != &global_of(c) && r.status == Status::found && (!best || r.min_length() > best->min_length())) best = &r;
  return best;
}

std::string figure_of(const ProblemComparison& c, const Result* r, const std::string& id, const FigureOptions& figure,
                      GlyphPool& pool) {
  if (!r || r->status != Status::found || !figures_available())
    return "<figure><p class=\"note\">no regions to draw</p></figure>";
  return "<figure>" + pool.take(inline_svg(figure_svg(c.problem, *r, figure), id + "-")) + "<figcaption>" +
         escape_xml(r->method) + ": min length " + short_number(r->min_length(), 6) + "</figcaption></figure>";
}

std::string figures(const std::vector<ProblemComparison>& comparisons, const FigureOptions& figure) {
  GlyphPool pool;
  std::string s;
  for (std::size_t k = 0; k < comparisons.size(); ++k) {
    const ProblemComparison& c = comparisons[k];
    s += "<h3>" + escape_xml(c.problem.name) + " <span class=\"note\">" + escape_xml(c.file) +
         "</span></h3>\n<div class=\"row\">" + figure_of(c, best_paper_result(c), "p" + std::to_string(k) + "a", figure, pool) +
         figure_of(c, &global_of(c), "p" + std::to_string(k) + "g", figure, pool) + "</div>\n";
  }
  return pool.defs() + s;
}

}  // namespace

std::string comparison_html(const std::vector<ProblemComparison>& comparisons, const FigureOptions& figure) {
  std::string body = "<h1>Methods compared on " + std::to_string(comparisons.size()) +
                     " problems</h1>\n<p class=\"note\">written by fcregions compare: every method on every problem, "
                     "as solve --method all gives them.</p>\n<h2>Results</h2>\n" +
                     table(comparisons) +
                     "<h2>The paper's methods against global</h2>\n<figure id=\"ratios\">" + strip(comparisons) +
                     "<figcaption>Each dot a problem: a method's min length over global's (the longest regions "
                     "over the whole FC-space), where both found regions.</figcaption></figure>\n"
                     "<h2>The best single subspace against the whole FC-space</h2>\n<p class=\"note\">Left: the "
                     "longest of heuristic, optimize and lp (each within one convex FC-subspace); right: "
                     "global.</p>\n" +
                     figures(comparisons, figure);
  return html_page("fcregions method comparison", body, "document.body.dataset.ready = String(performance.now());\n");
}

}  // namespace fcregions::report
