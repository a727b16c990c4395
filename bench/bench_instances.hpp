#pragma once
// The benchmark instances: problems/bench/<family>-N<fingers>.json, written
// by bench/make_instances.py (which says what each family is and why force
// closure binds on it), plus the two files that are not binding instances:
// the easy one (whole edges independent) and the library's object.
//
// Benchmark names are WHAT/<family>/N=<fingers>, which bench_report.py
// reads back into tables.

#include <algorithm>
#include <filesystem>
#include <regex>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "fcregions/problem.hpp"
#include "fcregions/result.hpp"

namespace fcregions::bench {

struct Instance {
  std::string family;  // e.g. "alternate-mu0.1"
  std::size_t fingers = 0;
  Problem problem;
  // "<family>/N=<fingers>", the tail of every benchmark name on it.
  std::string tag() const { return family + "/N=" + std::to_string(fingers); }
};

inline std::string bench_problem_path(const std::string& name) {
  return std::string(FCREGIONS_SOURCE_DIR) + "/problems/bench/" + name + ".json";
}

// Every binding instance, by family and then by N.
inline std::vector<Instance> binding_instances() {
  namespace fs = std::filesystem;
  const std::regex name(R"(((alternate|nearregular|star)-mu[0-9.]+)-N([0-9]+))");
  std::vector<Instance> out;
  for (const auto& e : fs::directory_iterator(fs::path(FCREGIONS_SOURCE_DIR) / "problems" / "bench")) {
    std::smatch m;
    const std::string stem = e.path().stem().string();
    if (e.path().extension() != ".json" || !std::regex_match(stem, m, name)) continue;
    out.push_back({m[1], std::stoul(m[3]), load_problem(e.path().string())});
  }
  std::sort(out.begin(), out.end(), [](const Instance& a, const Instance& b) {
    return std::tie(a.family, a.fingers) < std::tie(b.family, b.fingers);
  });
  if (out.empty()) throw std::runtime_error("no instances in problems/bench/: run bench/make_instances.py");
  return out;
}

// Binding instances with N in `sizes` only.
inline std::vector<Instance> binding_instances(const std::vector<std::size_t>& sizes) {
  std::vector<Instance> out;
  for (Instance& i : binding_instances())
    if (std::find(sizes.begin(), sizes.end(), i.fingers) != sizes.end()) out.push_back(std::move(i));
  return out;
}

// How much shorter than the allowed intervals the optimum must be for an
// instance to count as binding (issue 14): below 0.9 of every one.
inline constexpr double kBindingFraction = 0.9;

// Throws unless `optimum` (global's certified result on the instance) is
// found and binds: its min length below kBindingFraction times every
// finger's allowed interval. A benchmark of an instance where nothing binds
// would measure nothing to solve.
inline void require_binding(const Instance& instance, const Result& optimum) {
  if (optimum.status != Status::found || !optimum.certified)
    throw std::runtime_error(instance.tag() + ": global found no certified regions");
  for (std::size_t i = 0; i < instance.problem.fingers.size(); ++i)
    if (!(optimum.min_length() < kBindingFraction * instance.problem.allowed(i)->length()))
      throw std::runtime_error(instance.tag() + ": does not bind (optimum " + std::to_string(optimum.min_length()) +
                               ", finger " + std::to_string(i) + "'s allowed interval " +
                               std::to_string(instance.problem.allowed(i)->length()) + ")");
}

}  // namespace fcregions::bench
