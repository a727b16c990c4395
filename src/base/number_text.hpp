#pragma once
// Numbers in messages and human-readable output: `digits` significant digits
// in the shortest of fixed and scientific notation (printf's %g), so 1.5
// reads "1.5" and 1e-300 reads "1e-300". 17 digits give back the double.

#include <sstream>
#include <string>

namespace fcregions {

inline std::string format_number(double x, int digits = 6) {
  std::ostringstream os;
  os.precision(digits);
  os << x;
  return os.str();
}

// Every digit of the double (17 give it back): numbers in error messages.
inline std::string exact_number(double x) { return format_number(x, 17); }

}  // namespace fcregions
