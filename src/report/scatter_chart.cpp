// A scatter plot of many points as one path (charts.hpp).
#include <cmath>
#include <set>
#include <utility>

#include "report/charts.hpp"
#include "report/plot_axes.hpp"

namespace fcregions::report {

std::string scatter_svg(const std::vector<double>& x, const std::vector<double>& y, const std::string& x_axis,
                        const std::string& y_axis, double width, double height) {
  SvgWriter svg(width, height, y_axis + " against " + x_axis);
  std::vector<double> xs, ys;
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i)
    if (std::isfinite(x[i]) && std::isfinite(y[i])) {
      xs.push_back(x[i]);
      ys.push_back(y[i]);
    }
  const PlotFrame frame(width, height, range_of(xs), range_of(ys));
  // One 2 x 2 mark per cell of the plot that holds a point, however many do.
  constexpr double kCell = 2.0;
  std::set<std::pair<long, long>> cells;
  for (std::size_t i = 0; i < xs.size(); ++i)
    cells.insert({std::lround(frame.x(xs[i]) / kCell), std::lround(frame.y(ys[i]) / kCell)});
  std::string d;
  for (const auto& [cx, cy] : cells)
    d += "M" + short_number(static_cast<double>(cx) * kCell - 1) + " " +
         short_number(static_cast<double>(cy) * kCell - 1) + "h3v3h-3z";
  if (!d.empty()) svg.path(d, "fill=\"#e15759\"");
  frame.draw_axes(svg, x_axis, y_axis);
  return svg.finish();
}

}  // namespace fcregions::report
