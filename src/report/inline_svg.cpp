// An SVG text made fit to sit inline beside others (comparison.hpp).
#include <regex>

#include "report/comparison.hpp"

namespace fcregions::report {

std::string inline_svg(const std::string& svg, const std::string& prefix) {
  std::string s = svg;
  if (s.rfind("<?xml", 0) == 0) s.erase(0, s.find("<svg"));
  // id="X", href="#X" (xlink:href too) and url(#X): every way SVG names an id.
  static const std::regex id(R"re(\bid="([^"]*)")re"), href(R"re(href="#([^"]*)")re"), url(R"re(url\(#([^)]*)\))re");
  s = std::regex_replace(s, id, "id=\"" + prefix + "$1\"");
  s = std::regex_replace(s, href, "href=\"#" + prefix + "$1\"");
  return std::regex_replace(s, url, "url(#" + prefix + "$1)");
}

}  // namespace fcregions::report
