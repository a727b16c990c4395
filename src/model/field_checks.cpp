#include "model/field_checks.hpp"

#include <cmath>

#include "base/number_text.hpp"

namespace fcregions {

std::string index_path(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

void require_finite(double x, const std::string& path) {
  if (!std::isfinite(x)) throw InputError(path, "must be finite, got " + exact_number(x));
}

void require_finite(const Vec2& v, const std::string& path) {
  require_finite(v.x(), index_path(path, 0));
  require_finite(v.y(), index_path(path, 1));
}

std::string out_of_range(const std::string& edge, std::size_t edges) {
  return edge + " is out of range (the polygon has " + std::to_string(edges) + " edges)";
}

}  // namespace fcregions
