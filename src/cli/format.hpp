#pragma once
// Number formatting shared by the commands' human-readable output.

#include <string>
#include <vector>

#include "base/number_text.hpp"

namespace fcregions::cli {

inline std::string format_list(const std::vector<double>& xs) {
  std::string out;
  for (double x : xs) out += (out.empty() ? "" : " ") + format_number(x, 10);
  return out;
}

}  // namespace fcregions::cli
