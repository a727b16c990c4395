#pragma once
// Number formatting and column alignment shared by the commands'
// human-readable output.

#include <string>
#include <vector>

#include "base/number_text.hpp"

namespace fcregions::cli {

inline std::string format_list(const std::vector<double>& xs) {
  std::string out;
  for (double x : xs) out += (out.empty() ? "" : " ") + format_number(x, 10);
  return out;
}

// `text` in a column `width` wide: left-aligned (padded on the right) or
// right-aligned (padded on the left, as numbers are); never cut.
inline std::string align_left(const std::string& text, std::size_t width) {
  return text + std::string(text.size() < width ? width - text.size() : 0, ' ');
}
inline std::string align_right(const std::string& text, std::size_t width) {
  return std::string(text.size() < width ? width - text.size() : 0, ' ') + text;
}

}  // namespace fcregions::cli
