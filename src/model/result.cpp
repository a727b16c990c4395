#include "fcregions/result.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "base/tolerance.hpp"

namespace fcregions {

std::string to_string(Method m) {
  switch (m) {
    case Method::heuristic: return "heuristic";
    case Method::optimize: return "optimize";
    case Method::lp: return "lp";
    case Method::global: break;
  }
  return "global";
}

std::optional<Method> method_from_string(const std::string& name) {
  for (Method m : kAllMethods)
    if (to_string(m) == name) return m;
  return std::nullopt;
}

std::string to_string(LengthBounds::Kind k) { return k == LengthBounds::Kind::proven ? "proven" : "relaxation"; }

std::string to_string(ThresholdRegions::Made m) {
  switch (m) {
    case ThresholdRegions::Made::shrunk: return "shrunk";
    case ThresholdRegions::Made::improved: return "improved";
    case ThresholdRegions::Made::optimal: break;
  }
  return "optimal";
}

std::string to_string(Status s) {
  switch (s) {
    case Status::found: return "found";
    case Status::none: return "none";
    case Status::refused: break;
  }
  return "refused";
}

std::optional<Status> status_from_string(const std::string& name) {
  for (Status s : {Status::found, Status::none, Status::refused})
    if (to_string(s) == name) return s;
  return std::nullopt;
}

double Result::min_length() const {
  if (regions.empty()) return 0.0;
  double m = std::numeric_limits<double>::infinity();
  for (const Region& r : regions) m = std::min(m, r.s.length());
  return m;
}

std::vector<Interval> box_of(const std::vector<Region>& regions) {
  std::vector<Interval> box;
  for (const Region& r : regions) box.push_back(r.s);
  return box;
}


}  // namespace fcregions
