#pragma once
// The frame of the report's plots (histogram_chart.cpp, scatter_chart.cpp):
// a data range mapped onto the canvas less margins, axes with ticks at
// round values, and their labels.

#include <string>
#include <vector>

#include "report/svg_writer.hpp"

namespace fcregions::report {

struct Range {
  double lo = 0.0, hi = 1.0;
};
// The finite values' range, widened to a unit one around a single value
// (or [0, 1] when there are none).
Range range_of(const std::vector<double>& values);

class PlotFrame {
 public:
  PlotFrame(double width, double height, Range x, Range y);
  double x(double value) const { return left_ + (value - x_.lo) / (x_.hi - x_.lo) * (right_ - left_); }
  double y(double value) const { return bottom_ - (value - y_.lo) / (y_.hi - y_.lo) * (bottom_ - top_); }
  double left() const { return left_; }
  double right() const { return right_; }
  double top() const { return top_; }
  double bottom() const { return bottom_; }
  // The two axes, their ticks at round values, and their labels.
  void draw_axes(SvgWriter& svg, const std::string& x_axis, const std::string& y_axis) const;

 private:
  Range x_, y_;
  double left_, right_, top_, bottom_;
};

}  // namespace fcregions::report
