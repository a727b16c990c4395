// write_figure and write_tradeoff_figure in a build without figures (FCREGIONS_FIGURES=OFF, no cairo).

#include "fcregions/figure.hpp"
#include "fcregions/tradeoff.hpp"

namespace fcregions {

bool figures_available() { return false; }

void write_figure(const Problem&, const Result&, const std::string& path, const FigureOptions&) {
  throw OutputError(path + ": this fcregions was built without figures (FCREGIONS_FIGURES=OFF; they need cairo)");
}

std::string figure_svg(const Problem&, const Result&, const FigureOptions&) {
  throw OutputError("this fcregions was built without figures (FCREGIONS_FIGURES=OFF; they need cairo)");
}

void write_tradeoff_figure(const Tradeoff&, const std::string& path, const FigureOptions&) {
  throw OutputError(path + ": this fcregions was built without figures (FCREGIONS_FIGURES=OFF; they need cairo)");
}

}  // namespace fcregions
