#pragma once
// The report's own charts, as inline SVG (svg_writer.hpp): the object with
// its vertices and edges numbered, a histogram, a scatter plot.

#include <optional>
#include <string>
#include <vector>

#include "fcregions/problem.hpp"

namespace fcregions::report {

// The polygon filled, each vertex k labelled vk outside it, each edge k
// labelled ek at its middle with an arrow from its start (s = 0) the way s
// grows, and the centre of mass; fitted to width x height.
std::string object_svg(const Problem& object, double width, double height);

// A histogram of `values` (finite ones) in `bins` equal bins over their
// range, with its axis labelled `axis`; a note instead when there are none.
std::string histogram_svg(const std::vector<double>& values, const std::string& axis, std::size_t bins,
                          double width, double height);

// The points (x[i], y[i]) (finite pairs), one mark per 2-unit cell of the
// plot, so that 10^5 points stay one short path; axes labelled.
std::string scatter_svg(const std::vector<double>& x, const std::vector<double>& y, const std::string& x_axis,
                        const std::string& y_axis, double width, double height);

// A strip plot: for each category (along x) its values (along y) as dots,
// spread sideways in a fixed pattern so that equal values stay apart, and a
// dashed line at y = `reference`.
std::string strip_svg(const std::vector<std::string>& categories, const std::vector<std::vector<double>>& values,
                      const std::string& y_axis, double reference, double width, double height);

}  // namespace fcregions::report
