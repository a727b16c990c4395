#include "report/plot_axes.hpp"

#include <algorithm>
#include <cmath>

namespace fcregions::report {
namespace {

// About five round tick values (1, 2 or 5 times a power of ten apart) in `r`.
std::vector<double> ticks(const Range& r) {
  const double raw = (r.hi - r.lo) / 5, decade = std::pow(10.0, std::floor(std::log10(raw)));
  double step = decade;
  for (double m : {2.0, 5.0, 10.0})
    if (step < raw) step = m * decade;
  std::vector<double> values;
  for (double t = std::ceil(r.lo / step) * step; t <= r.hi + 1e-9 * step; t += step) values.push_back(t);
  return values;
}

int decimals_for(const std::vector<double>& values) {
  const double step = values.size() > 1 ? values[1] - values[0] : 1.0;
  return std::clamp(static_cast<int>(-std::floor(std::log10(step))), 0, 8);
}

}  // namespace

Range range_of(const std::vector<double>& values) {
  Range r{INFINITY, -INFINITY};
  for (double v : values)
    if (std::isfinite(v)) r = {std::min(r.lo, v), std::max(r.hi, v)};
  if (!(r.lo <= r.hi)) return {0.0, 1.0};
  if (r.hi - r.lo <= 1e-12 * std::max(1.0, std::abs(r.hi))) return {r.lo - 0.5, r.hi + 0.5};
  return r;
}

PlotFrame::PlotFrame(double width, double height, Range x, Range y)
    : x_(x), y_(y), left_(58), right_(width - 14), top_(12), bottom_(height - 40) {}

void PlotFrame::draw_axes(SvgWriter& svg, const std::string& x_axis, const std::string& y_axis) const {
  const std::string ink = "stroke=\"#333\"", small = "font-size=\"11\" fill=\"#333\"";
  svg.line({left_, bottom_}, {right_, bottom_}, ink);
  svg.line({left_, top_}, {left_, bottom_}, ink);
  const std::vector<double> xs = ticks(x_), ys = ticks(y_);
  for (double t : xs) {
    svg.line({x(t), bottom_}, {x(t), bottom_ + 4}, ink);
    svg.text(short_number(t, decimals_for(xs)), {x(t), bottom_ + 13}, "middle", small);
  }
  for (double t : ys) {
    svg.line({left_ - 4, y(t)}, {left_, y(t)}, ink);
    svg.text(short_number(t, decimals_for(ys)), {left_ - 6, y(t)}, "end", small);
  }
  svg.text(x_axis, {(left_ + right_) / 2, bottom_ + 30}, "middle", "font-size=\"12\" fill=\"#111\"");
  svg.text(y_axis, {14, (top_ + bottom_) / 2}, "middle",
           "font-size=\"12\" fill=\"#111\" transform=\"rotate(-90 14 " + short_number((top_ + bottom_) / 2) + ")\"");
}

}  // namespace fcregions::report
