#include <cmath>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "read_input.hpp"
#include "model/face.hpp"
#include "model/dependent_sets.hpp"
#include "pipeline/size_limits.hpp"
#include "subspaces/subspaces.hpp"
#include "base/tolerance.hpp"
#include "format.hpp"

namespace fcregions::cli {

namespace {

// "0.5 - 1 s0 + 0.25 s2": the non-zero terms of an affine form in the arc lengths.
std::string format_affine(const AffineForm& f) {
  std::string out = format_number(f.constant);
  for (std::size_t i = 0; i < f.coef.size(); ++i) {
    if (f.coef[i] == 0) continue;
    out += (f.coef[i] < 0 ? " - " : " + ") + format_number(std::abs(f.coef[i])) + " s" + std::to_string(i);
  }
  return out;
}

std::string pattern(int sign) { return sign > 0 ? "sigma > 0, epsilon < 0" : "sigma < 0, epsilon > 0"; }

nlohmann::json affine_json(const AffineForm& f) { return {{"constant", f.constant}, {"coef", f.coef}}; }

nlohmann::json subspace_json(const Subspace& s, const GraspModel& model, double max_margin) {
  nlohmann::json forces = nlohmann::json::array(), ranges = nlohmann::json::array();
  for (std::size_t r = 0; r < 4; ++r) {
    forces.push_back(label(model.primitives[s.forces[r]]));
    ranges.push_back(to_string(s.ranges[r]));
  }
  return {{"forces", forces},
          {"primitives", s.forces},
          {"ranges", ranges},
          {"infinite_toward", s.infinite_toward},
          {"sign", s.sign},
          {"pattern", pattern(s.sign)},
          {"beta_i", {s.beta_i.jk, s.beta_i.kj}},
          {"beta_j", {s.beta_j.jk, s.beta_j.kj}},
          {"sigma", affine_json(s.sigma)},
          {"epsilon", affine_json(s.epsilon)},
          {"max_margin", max_margin}};
}

void print_table(const std::vector<Subspace>& shown, const std::vector<double>& margins, const GraspModel& model) {
  std::cout << std::left << std::setw(5) << "#" << std::setw(18) << "h  k  i  j" << std::setw(10) << "ranges"
            << std::setw(25) << "signs" << std::setw(12) << "max margin" << "sigma | epsilon\n";
  for (std::size_t n = 0; n < shown.size(); ++n) {
    const Subspace& s = shown[n];
    std::string forces, ranges;
    for (std::size_t r = 0; r < 4; ++r) {
      std::string l = label(model.primitives[s.forces[r]]);
      forces += l + std::string(l.size() < 4 ? 4 - l.size() : 1, ' ');
      ranges += std::string(s.ranges[r] == RangeType::limited ? "L" : "I") + " ";
    }
    std::cout << std::setw(5) << n << std::setw(18) << forces << std::setw(10) << ranges << std::setw(25)
              << pattern(s.sign) << std::setw(12) << format_number(margins[n], 4) << format_affine(s.sigma)
              << " | " << format_affine(s.epsilon) << "\n";
  }
  std::cout << "(L Limited, I Infinite directional range; margins over the fingers' allowed intervals)\n";
}

}  // namespace

int run_subspaces(const std::string& problem_file, bool json) {
  const Problem problem = read_problem(problem_file);
  with_file(problem_file, [&](const std::string&) { require_edges_only(problem, "subspaces"); return 0; });
  // Listing the subspaces costs what the paper's methods cost to visit them.
  if (auto why = size_limits::refusal(problem, Method::lp))
    throw FileError(problem_file, InputError("fingers", why->reason));
  const GraspModel model = build_grasp_model(problem);
  std::vector<Interval> box;
  std::string unreachable;
  for (std::size_t i = 0; i < problem.fingers.size(); ++i) {
    if (auto iv = problem.allowed(i)) box.push_back(*iv);
    else unreachable = "finger " + std::to_string(i) + " cannot reach its edge";
  }
  // A subspace of the force directions counts only where it meets the box of
  // allowed contact positions (the paper's real ranges).
  std::vector<Subspace> shown;
  std::vector<double> margins;
  std::size_t directional = 0;
  if (unreachable.empty()) {
    for_each_fc_subspace(model, [&](const Subspace& s) {
      ++directional;
      const double m = s.max_margin(box);
      if (m <= tol::kMargin * model.length_scale) return;
      shown.push_back(s);
      margins.push_back(m);
    });
  }
  if (json) {
    nlohmann::json list = nlohmann::json::array();
    for (std::size_t n = 0; n < shown.size(); ++n) list.push_back(subspace_json(shown[n], model, margins[n]));
    std::cout << nlohmann::json{{"subspaces", list}}.dump(2) << "\n";
  } else {
    std::cout << problem.name << ": " << model.primitives.size() << " primitive forces, " << shown.size()
              << " convex FC-subspaces";
    if (directional > shown.size())
      std::cout << " (" << directional - shown.size() << " more of the force directions miss the allowed contacts)";
    std::cout << "\n";
    if (!unreachable.empty()) std::cout << "no FC grasp: " << unreachable << "\n";
    else if (shown.empty()) std::cout << "no FC grasp: no four primitive forces make one within the allowed contacts\n";
    else print_table(shown, margins, model);
  }
  return shown.empty() ? 1 : 0;
}

}  // namespace fcregions::cli
