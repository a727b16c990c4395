// A strip plot (charts.hpp).
#include <algorithm>
#include <cmath>

#include "report/charts.hpp"
#include "report/plot_axes.hpp"

namespace fcregions::report {

std::string strip_svg(const std::vector<std::string>& categories, const std::vector<std::vector<double>>& values,
                      const std::string& y_axis, double reference, double width, double height) {
  SvgWriter svg(width, height, y_axis + " by " + (categories.empty() ? std::string("category") : categories.front()));
  std::vector<double> all{0.0, reference};
  for (const auto& v : values) all.insert(all.end(), v.begin(), v.end());
  Range y = range_of(all);
  y.hi += 0.05 * (y.hi - y.lo);
  const double n = static_cast<double>(std::max<std::size_t>(categories.size(), 1));
  // Categories at 0.5, 1.5, ... on an x range of [0, n]; the x axis has no numbers.
  const PlotFrame frame(width, height, {0.0, n}, y);
  svg.line({frame.left(), frame.y(reference)}, {frame.right(), frame.y(reference)},
           "stroke=\"#999\" stroke-dasharray=\"4 3\"");
  frame.draw_axes(svg, "", y_axis);
  svg.rect(frame.left() - 12, frame.bottom() + 1, frame.right() - frame.left() + 24, 22, "fill=\"#fff\"");  // over the x ticks
  for (std::size_t c = 0; c < categories.size(); ++c) {
    const double centre = frame.x(static_cast<double>(c) + 0.5);
    svg.text(categories[c], {centre, frame.bottom() + 13}, "middle", "font-size=\"12\" fill=\"#111\"");
    const std::vector<double>& v = c < values.size() ? values[c] : std::vector<double>{};
    for (std::size_t k = 0; k < v.size(); ++k) {
      const double offset = (static_cast<double>(k % 7) - 3) * 5;  // seven columns of dots, 5 px apart
      svg.circle({centre + offset, frame.y(v[k])}, 3.5, "fill=\"#4e79a7\" fill-opacity=\"0.75\"");
    }
  }
  return svg.finish();
}

}  // namespace fcregions::report
