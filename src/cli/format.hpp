#pragma once
// Number formatting shared by the commands' human-readable output.

#include <sstream>
#include <string>
#include <vector>

namespace fcregions::cli {

inline std::string format_number(double x, int digits = 6) {
  std::ostringstream os;
  os.precision(digits);
  os << x;
  return os.str();
}

inline std::string format_list(const std::vector<double>& xs) {
  std::string out;
  for (double x : xs) out += (out.empty() ? "" : " ") + format_number(x, 10);
  return out;
}

}  // namespace fcregions::cli
