#pragma once
// Every method on every problem (`fcregions compare`, docs/formats.md
// "Comparison reports"): the results as solve --method all gives them, and
// the ratio of each of the paper's methods' min length to global's.

#include <optional>
#include <string>
#include <vector>

#include "fcregions/figure.hpp"
#include "fcregions/problem.hpp"
#include "fcregions/result.hpp"

namespace fcregions::report {

struct ProblemComparison {
  std::string file;
  Problem problem;
  std::vector<Result> results;  // kAllMethods' order: heuristic, optimize, lp, global
};

// Solves `problem` (loaded from `file`, or "" for one built in code) with
// every method, in order (Python's fcregions.compare).
ProblemComparison compare_problem(const Problem& problem, const std::string& file);
// Loads each problem file and solves it with every method, in order.
// Throws FileError naming the file for bad input.
std::vector<ProblemComparison> compare_problems(const std::vector<std::string>& files);

// The min length of `result` over global's, when both found regions and
// global's is above 0; nothing otherwise.
std::optional<double> ratio_to_global(const Result& result, const Result& global);
// The problem's global result (the last).
const Result& global_of(const ProblemComparison& c);

// As JSON text (docs/formats.md, "Comparison reports"): {"problems": [{"problem",
// "file", "results": [{method, status, min_length, seconds, certified}],
// "ratio_to_global": {method: ratio or null}}]}.
std::string comparison_json(const std::vector<ProblemComparison>& comparisons);

// The HTML page: the table, the strip plot of the ratios, each problem's
// best paper method's figure beside global's, each on a canvas of `figure`
// (compare --size).
std::string comparison_html(const std::vector<ProblemComparison>& comparisons,
                            const FigureOptions& figure = {480, 360, kReferenceDpi});

// An SVG text made fit to sit inline beside others: its XML declaration
// dropped and every id (and each reference to one) prefixed with `prefix`,
// since ids are the document's, not the SVG's (cairo names its glyphs and
// clips alike in every figure).
std::string inline_svg(const std::string& svg, const std::string& prefix);

}  // namespace fcregions::report
