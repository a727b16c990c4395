#include "library/library_options.hpp"

#include <cmath>

#include "fcregions/library.hpp"
#include "fcregions/problem.hpp"
#include "fcregions/result.hpp"

namespace fcregions {

std::string fingers_error(std::size_t fingers, std::size_t edge_count, const std::string& places) {
  if (fingers < 1) return "must be at least 1";
  if (assignment_count(edge_count, fingers) > kMaxLibraryAssignments)
    return std::to_string(fingers) + " fingers on " + std::to_string(edge_count) + " " + places + " make more than " +
           std::to_string(kMaxLibraryAssignments) + " assignments";
  return "";
}

std::string max_turn_error(double degrees) {
  return std::isfinite(degrees) && degrees >= 0 && degrees <= 180
             ? ""
             : "must be a number from 0 to 180 (degrees of turning at a vertex inside a face)";
}

std::string method_error(const std::string& name) {
  if (method_from_string(name)) return "";
  std::string listed;
  for (Method m : kAllMethods) listed += (listed.empty() ? "" : ", ") + to_string(m);
  return "'" + name + "' is not one of " + listed;
}

std::string friction_error(double friction) {
  if (std::isfinite(friction) && friction >= 0 && friction <= kMaxFriction) return "";
  return "must be a number from 0 to " + std::to_string(static_cast<int>(kMaxFriction)) +
         " (the largest friction a problem accepts)";
}

std::string shard_error(const std::string& text) {
  return shard_from_string(text) ? "" : "'" + text + "' is not I/K with 1 <= I <= K";
}

std::string details_error(const std::string& name) {
  return details_from_string(name) ? "" : "'" + name + "' is not one of none, summary, full";
}

std::string min_quality_error(double min_quality) {
  return std::isfinite(min_quality) && min_quality >= 0 ? "" : "must be a finite number >= 0";
}

}  // namespace fcregions
