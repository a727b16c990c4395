// An SVG text made fit to sit inline beside others (comparison.hpp).
#include "report/comparison.hpp"

namespace fcregions::report {
namespace {

// `s` with `prefix` inserted after every occurrence of `mark`.
std::string insert_after(const std::string& s, const std::string& mark, const std::string& prefix) {
  std::string out;
  out.reserve(s.size() + s.size() / 50);
  std::size_t at = 0;
  for (std::size_t found; (found = s.find(mark, at)) != std::string::npos; at = found + mark.size())
    out.append(s, at, found + mark.size() - at).append(prefix);
  return out.append(s, at, std::string::npos);
}

}  // namespace

std::string inline_svg(const std::string& svg, const std::string& prefix) {
  std::string s = svg;
  if (s.rfind("<?xml", 0) == 0) s.erase(0, s.find("<svg"));
  // id="X", href="#X" (xlink:href too) and url(#X): every way SVG names an id.
  for (const char* mark : {" id=\"", "href=\"#", "url(#"}) s = insert_after(s, mark, prefix);
  return s;
}

}  // namespace fcregions::report
