#include "figure_paint.hpp"

#include <cmath>
#include <sstream>

namespace fcregions::figure {

double round_down_nicely(double x) {
  const double decade = std::pow(10.0, std::floor(std::log10(x)));
  for (double m : {5.0, 2.0})
    if (m * decade <= x) return m * decade;
  return decade;
}

std::vector<std::string> wrap(const Painter& p, const std::string& s, double size, double width) {
  std::vector<std::string> lines;
  std::istringstream words(s);
  std::string word, line;
  while (words >> word) {
    const std::string longer = line.empty() ? word : line + " " + word;
    if (!line.empty() && p.text_width(longer, size) > width) {
      lines.push_back(line);
      line = word;
    } else {
      line = longer;
    }
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

}  // namespace fcregions::figure
