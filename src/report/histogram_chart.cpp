// A histogram of values (charts.hpp).
#include <algorithm>
#include <cmath>

#include "report/charts.hpp"
#include "report/plot_axes.hpp"

namespace fcregions::report {

std::string histogram_svg(const std::vector<double>& values, const std::string& axis, std::size_t bins,
                          double width, double height) {
  SvgWriter svg(width, height, "histogram of " + axis);
  std::vector<double> finite;
  for (double v : values)
    if (std::isfinite(v)) finite.push_back(v);
  if (finite.empty() || bins == 0) {
    svg.text("no lines with regions", {width / 2, height / 2}, "middle", "font-size=\"13\" fill=\"#555\"");
    return svg.finish();
  }
  const Range x = range_of(finite);
  std::vector<std::size_t> count(bins, 0);
  for (double v : finite) {
    const auto b = static_cast<std::size_t>((v - x.lo) / (x.hi - x.lo) * static_cast<double>(bins));
    ++count[std::min(b, bins - 1)];
  }
  const double most = static_cast<double>(*std::max_element(count.begin(), count.end()));
  const PlotFrame frame(width, height, x, {0.0, most});
  const double bin = (x.hi - x.lo) / static_cast<double>(bins);
  for (std::size_t b = 0; b < bins; ++b) {
    if (count[b] == 0) continue;
    const double x0 = frame.x(x.lo + static_cast<double>(b) * bin), x1 = frame.x(x.lo + static_cast<double>(b + 1) * bin);
    const double top = frame.y(static_cast<double>(count[b]));
    svg.rect(x0, top, std::max(x1 - x0 - 1, 0.5), frame.bottom() - top, "fill=\"#4e79a7\"");
  }
  frame.draw_axes(svg, axis, "lines");
  return svg.finish();
}

}  // namespace fcregions::report
