#pragma once
// What a solver returns: one region per finger, plus what produced it.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fcregions/problem.hpp"

namespace fcregions {

struct Region {
  std::size_t finger = 0;
  Interval s;  // arc-length interval on the finger's edge
};

enum class Status { found, none };
std::string to_string(Status s);

struct Result {
  std::string problem;
  std::string method;
  Status status = Status::none;
  std::string reason;           // why `none`
  std::vector<Region> regions;  // one per finger, in finger order, when found
  double seconds = 0.0;
  bool certified = false;
  nlohmann::json details = nlohmann::json::object();  // method-specific extras

  double min_length() const;
};

// The box of contact positions that the regions span, in finger order.
std::vector<Interval> box_of(const std::vector<Region>& regions);

// Why `box` breaks the problem's kinematic constraints (outside a finger's
// allowed interval, or two fingers on one edge overlapping or closer than
// min_gap), or nothing when it keeps them. Lengths are compared with
// tol::kConstraint * L of slack.
std::optional<std::string> constraint_violation(const Problem& problem, const std::vector<Interval>& box);

}  // namespace fcregions
