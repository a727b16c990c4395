// The library report's page (library_report.hpp): the object and the
// summary side by side, the library's meta, the table with its filters and
// the figure panel, then the charts; the lines and figures as JSON blobs.
#include "report/library_report.hpp"

#include <nlohmann/json.hpp>

#include "fcregions/figure.hpp"
#include "report/charts.hpp"
#include "report/comparison.hpp"
#include "report/glyph_pool.hpp"
#include "report/html_page.hpp"
#include "report/svg_writer.hpp"

namespace fcregions::report {
namespace {

std::string number_text(const std::optional<double>& x) { return x ? short_number(*x, 6) : "–"; }

std::string row(const std::string& name, const std::string& value) {
  return "<tr><th>" + escape_xml(name) + "</th><td>" + escape_xml(value) + "</td></tr>\n";
}

std::string summary_table(const LibraryData& data, const LibrarySummary& s) {
  const auto count = [](std::uint64_t k) { return std::to_string(k); };
  std::string t = "<table class=\"summary\" id=\"summary\">\n";
  t += row("problem", data.problem.empty() ? data.object.name : data.problem);
  t += row("method", data.method);
  t += row("fingers", count(data.fingers));
  t += row("assignments", count(s.lines) + " of " + count(data.expected) + " expected");
  t += row("with regions", count(s.found) + " (" + count(s.certified) + " certified)");
  t += row("without", count(s.none) + " (" + count(s.pruned) + " pruned)");
  t += row("refused", count(s.refused));
  t += row("best min length", number_text(s.best));
  t += row("median min length", number_text(s.median));
  t += row("quality threshold Q", short_number(data.min_quality, 6));
  if (s.worst_quality) t += row("quality (epsilon)", number_text(s.worst_quality) + " to " + number_text(s.best_quality));
  t += row("solve time", short_number(s.seconds, 3) + " s in all, the slowest line " + short_number(s.slowest, 4) + " s");
  return t + "</table>\n";
}

// The library's own record of its run; the object shown by name, not as its JSON.
std::string meta_table(const LibraryData& data) {
  if (data.meta.empty())
    return "<p class=\"note\">This JSON Lines library keeps no record of its run (its lines say the problem, method "
           "and threshold above).</p>\n";
  std::string t = "<table class=\"summary\" id=\"meta\">\n";
  for (const auto& [key, value] : data.meta)
    t += row(key, key == "object" ? data.object.name + " (" + std::to_string(data.object.polygon.size()) +
                                        " vertices; its JSON below)"
                                  : value);
  t += "</table>\n";
  if (const auto object = data.meta.find("object"); object != data.meta.end())
    t += "<details><summary>the object's JSON</summary><pre>" + escape_xml(object->second) + "</pre></details>\n";
  return t;
}

std::string assignments_section(const LibraryData& data) {
  return "<h2>Assignments</h2>\n<div class=\"filters\">"
         "<label>edges <input id=\"filter-edge\" placeholder=\"e.g. 3, 5\" title=\"a finger on each (repeat for "
         "more fingers on one edge)\"></label>"
         "<label>min length ≥ <input id=\"filter-length\" inputmode=\"decimal\"></label>"
         "<label>quality ≥ <input id=\"filter-quality\" inputmode=\"decimal\"></label>"
         "<span id=\"filter-error\" class=\"warning\"></span></div>\n"
         "<div class=\"row\" style=\"flex-wrap: nowrap\"><div><div class=\"pager\"><button id=\"page-prev\">previous</button>"
         "<button id=\"page-next\">next</button><span id=\"page-info\"></span></div>\n"
         "<table id=\"assignments\"><thead><tr></tr></thead><tbody></tbody></table>\n"
         "<p class=\"note\" style=\"max-width: 60ch\">Click a header to sort by it (again: the other way); click a line to see it. The " +
         std::to_string(data.drawn.size()) +
         " best lines with regions (bold ranks) have figures.</p></div>\n"
         "<div><h3 id=\"figure-title\">no line selected</h3><div id=\"figure\"></div></div></div>\n";
}

std::string charts_section(const LibraryData& data) {
  std::vector<double> lengths, quality_x, quality_y;
  for (const LineSummary& line : data.lines)
    if (line.status == 'f') {
      lengths.push_back(line.min_length);
      if (line.quality) quality_x.push_back(line.min_length), quality_y.push_back(*line.quality);
    }
  std::string s = "<h2>Min lengths</h2>\n<div class=\"row\"><figure id=\"histogram\">" +
                  histogram_svg(lengths, "min length", 40, 560, 320) +
                  "<figcaption>The lines with regions by their shortest region.</figcaption></figure>\n";
  if (!quality_x.empty())
    s += "<figure id=\"scatter\">" + scatter_svg(quality_x, quality_y, "min length", "quality (epsilon)", 560, 320) +
         "<figcaption>Each line with regions: its shortest region and the worst quality over them.</figcaption>"
         "</figure>\n";
  return s + "</div>\n";
}

// Each figure's SVG text as a JSON string of its own script element
// (figure-0, figure-1, ...: the page parses one when its row is clicked),
// its glyphs in `pool`.
std::string figure_scripts(const LibraryData& data, const LibraryReportOptions& options, GlyphPool& pool) {
  std::string out;
  for (std::size_t k = 0; k < data.drawn.size(); ++k) {
    const DrawnLine& line = data.drawn[k];
    const std::string svg = figure_svg(line.problem, line.result, options.figure);
    out += json_script("figure-" + std::to_string(k),
                       nlohmann::json(pool.take(inline_svg(svg, "f" + std::to_string(k) + "-")))
                           .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
  }
  return out;
}

}  // namespace

std::string library_report_html(const LibraryData& data, const LibraryReportOptions& options) {
  const LibrarySummary s = summarise(data);
  std::string body = "<h1>Library: " + escape_xml(data.object.name) + "</h1>\n<p class=\"note\">" +
                     escape_xml(data.path) + ", written by fcregions report</p>\n";
  for (const std::string& warning : data.warnings)
    body += "<p class=\"warning\">warning: " + escape_xml(warning) + "</p>\n";
  body += "<div class=\"row\"><figure id=\"object\">" + object_svg(data.object, 400, 340) +
          "<figcaption style=\"max-width: 400px\">Vertices v<i>k</i>, edges e<i>k</i> (from v<i>k</i> to v<i>k</i>+1); "
          "each arrow starts at s = 0 and points the way s grows.</figcaption></figure>\n<div><h2>Summary</h2>\n" +
          summary_table(data, s) + "<details id=\"record\"><summary>The library's record of its run</summary>\n" +
          meta_table(data) + "</details></div></div>\n";
  body += assignments_section(data) + charts_section(data);
  if (!figures_available()) body += "<p class=\"note\">This fcregions was built without figures: none are drawn.</p>\n";
  GlyphPool pool;
  const std::string figures = figure_scripts(data, options, pool);
  body += pool.defs() + json_script("data", library_blob(data)) + figures;
  return html_page("fcregions library report: " + data.object.name, body, library_script());
}

}  // namespace fcregions::report
