#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "read_input.hpp"
#include "model/face.hpp"
#include "closure/closure_model.hpp"
#include "pipeline/size_limits.hpp"
#include "quality/quality.hpp"
#include "base/tolerance.hpp"
#include "format.hpp"

namespace fcregions::cli {

namespace {

double parse_position(const std::string& text, const std::string& name, double edge_length) {
  std::size_t used = 0;
  double s = 0;
  try {
    s = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(s)) throw InputError(name, "'" + text + "' is not a number");
  const double slack = tol::kClip * edge_length;
  if (s < -slack || s > edge_length + slack)
    throw InputError(name, text + " is off the edge, whose length is " + format_number(edge_length));
  return std::clamp(s, 0.0, edge_length);
}

// The verdict as one JSON object (docs/formats.md, "fc --json").
nlohmann::json verdict_json(const Problem& problem, const std::vector<double>& s, const ClosureVerdict& v,
                            double epsilon) {
  nlohmann::json j = {{"problem", problem.name}, {"positions", s}, {"closure", to_string(v.closure)},
                      {"epsilon", epsilon}};
  if (v.margin) j["margin"] = *v.margin;
  if (!v.reason.empty()) j["reason"] = v.reason;
  return j;
}

// "FC  margin 0.5  epsilon 0.1", and why not when it is not.
void print_verdict(const ClosureVerdict& v, double epsilon) {
  std::cout << (v.closure == Closure::fc ? "FC" : v.closure == Closure::critical ? "critical (not FC)" : "not FC");
  if (v.margin) std::cout << "  margin " << format_number(*v.margin);
  // The Ferrari-Canny quality (0 unless FC); the verdict above decides.
  std::cout << "  epsilon " << format_number(epsilon);
  if (!v.reason.empty()) std::cout << "  (" << v.reason << ")";
  std::cout << "\n";
}

}  // namespace

int run_fc(const std::string& problem_file, const std::vector<std::string>& positions, bool json) {
  const Problem problem = read_problem(problem_file);
  with_file(problem_file, [&](const std::string&) { require_edges_only(problem, "fc"); return 0; });
  if (auto why = size_limits::closure_refusal(problem))
    throw FileError(problem_file, InputError("fingers", why->reason));
  if (positions.size() != problem.fingers.size())
    throw InputError("S", "got " + std::to_string(positions.size()) + " positions, " + problem_file + " has " +
                              std::to_string(problem.fingers.size()) + " fingers");
  std::vector<double> s;
  for (std::size_t i = 0; i < positions.size(); ++i)
    s.push_back(parse_position(positions[i], "S_" + std::to_string(i),
                               problem.polygon.edge(problem.fingers[i].edge).length));
  std::vector<Interval> point;
  for (double x : s) point.push_back({x, x});
  const GraspModel model = build_grasp_model(problem);
  const ClosureVerdict v = ClosureModel(model).certify(point);
  const double epsilon = grasp_quality(model, torque_scale(problem), s).epsilon;
  if (json)
    std::cout << verdict_json(problem, s, v, epsilon).dump(2) << "\n";
  else
    print_verdict(v, epsilon);
  return v.closure == Closure::fc ? 0 : 1;
}

}  // namespace fcregions::cli
