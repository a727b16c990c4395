#include "report/svg_writer.hpp"

#include <cmath>
#include <cstdio>

namespace fcregions::report {

std::string escape_xml(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string short_number(double x, int decimals) {
  if (!std::isfinite(x)) return "0";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, x);
  std::string s = buffer;
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s == "-0" ? "0" : s;
}

namespace {

std::string point(const Vec2& p) { return short_number(p.x()) + "," + short_number(p.y()); }

}  // namespace

SvgWriter::SvgWriter(double width, double height, const std::string& label) {
  const std::string w = short_number(width), h = short_number(height);
  text_ = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + w + "\" height=\"" + h + "\" viewBox=\"0 0 " + w +
          " " + h + "\" role=\"img\" aria-label=\"" + escape_xml(label) + "\" font-family=\"sans-serif\">\n";
}

void SvgWriter::line(const Vec2& a, const Vec2& b, const std::string& style) {
  text_ += "<line x1=\"" + short_number(a.x()) + "\" y1=\"" + short_number(a.y()) + "\" x2=\"" + short_number(b.x()) +
           "\" y2=\"" + short_number(b.y()) + "\" " + style + "/>\n";
}

void SvgWriter::polygon(const std::vector<Vec2>& points, const std::string& style) {
  text_ += "<polygon points=\"";
  for (std::size_t i = 0; i < points.size(); ++i) text_ += (i ? " " : "") + point(points[i]);
  text_ += "\" " + style + "/>\n";
}

void SvgWriter::circle(const Vec2& c, double r, const std::string& style) {
  text_ += "<circle cx=\"" + short_number(c.x()) + "\" cy=\"" + short_number(c.y()) + "\" r=\"" + short_number(r) +
           "\" " + style + "/>\n";
}

void SvgWriter::rect(double x, double y, double w, double h, const std::string& style) {
  text_ += "<rect x=\"" + short_number(x) + "\" y=\"" + short_number(y) + "\" width=\"" + short_number(w) +
           "\" height=\"" + short_number(h) + "\" " + style + "/>\n";
}

void SvgWriter::path(const std::string& d, const std::string& style) {
  text_ += "<path d=\"" + d + "\" " + style + "/>\n";
}

void SvgWriter::text(const std::string& s, const Vec2& at, const std::string& anchor, const std::string& style) {
  text_ += "<text x=\"" + short_number(at.x()) + "\" y=\"" + short_number(at.y()) + "\" text-anchor=\"" + anchor +
           "\" dominant-baseline=\"central\" " + style + ">" + escape_xml(s) + "</text>\n";
}

}  // namespace fcregions::report
