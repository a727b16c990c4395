#pragma once
// A small SVG writer for the report's own charts (the object's numbered
// outline, the histogram, the scatter): elements appended to one text, in
// device units (y down), numbers written short (4 decimals at most).

#include <string>
#include <vector>

#include "fcregions/geometry.hpp"

namespace fcregions::report {

// `s` with &, <, > and " escaped, for HTML or SVG text and attributes.
std::string escape_xml(const std::string& s);
// x with at most `decimals` decimals, trailing zeros dropped ("12.5", "3").
std::string short_number(double x, int decimals = 2);

class SvgWriter {
 public:
  // An <svg> of width x height device units; `label` is its aria-label.
  SvgWriter(double width, double height, const std::string& label);

  // `style` is the element's attributes besides the geometry, as written
  // (e.g. `stroke="#333" fill="none"`).
  void line(const Vec2& a, const Vec2& b, const std::string& style);
  void polygon(const std::vector<Vec2>& points, const std::string& style);
  void circle(const Vec2& c, double r, const std::string& style);
  void rect(double x, double y, double w, double h, const std::string& style);
  // A path of its `d` text, as written.
  void path(const std::string& d, const std::string& style);
  // Text anchored at `at`: anchor is start, middle or end; the baseline is
  // shifted so that `at` is the text's vertical middle.
  void text(const std::string& s, const Vec2& at, const std::string& anchor, const std::string& style = "");

  // The whole <svg> element.
  std::string finish() const { return text_ + "</svg>\n"; }

 private:
  std::string text_;
};

}  // namespace fcregions::report
