#pragma once
// The HTML report of a library (docs/formats.md, "Library reports"): one
// self-contained page with the object, the run's summary, the table of
// assignments (sorted, filtered and paged by its script, from the lines as
// one JSON blob), a figure per drawn line, a histogram of min lengths and,
// with quality, the length-quality scatter.

#include <string>

#include "fcregions/figure.hpp"
#include "report/library_data.hpp"

namespace fcregions::report {

struct LibraryReportOptions {
  FigureOptions figure;  // each drawn line's, as solve --svg draws it (the page scales it to its column)
};

std::string library_report_html(const LibraryData& data, const LibraryReportOptions& options = {});

// The lines as the page's script reads them, one JSON object of columns
// (so that 10^5 lines stay a few MB): "fingers"; "edges", every line's
// edges one after the other; "status", one letter a line (f found, n none,
// p pruned, r refused); "length", "quality" (null without) and "us" (the
// line's solve time in whole microseconds) a number a line; "regions", the lo and hi of each finger's region of each
// line with regions, one after the other; "figures", the rank (0-based) of
// each drawn line, whose figure is the JSON string of the page's
// <script type="application/json" id="figure-K"> (K its place in "figures").
std::string library_blob(const LibraryData& data);

// The numbers the summary shows, over the lines held.
struct LibrarySummary {
  std::uint64_t lines = 0, found = 0, certified = 0, none = 0, pruned = 0, refused = 0;
  std::optional<double> best, median;  // min length over the lines with regions (median: of the middle two, their mean)
  std::optional<double> worst_quality, best_quality;  // epsilon over the lines with a quality
  double seconds = 0.0, slowest = 0.0;                // the lines' solve times: their sum, their largest
};
LibrarySummary summarise(const LibraryData& data);

// The page's script (library_script.cpp).
const char* library_script();

}  // namespace fcregions::report
