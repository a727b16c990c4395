#include <algorithm>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "read_input.hpp"
#include "closure/closure_model.hpp"
#include "pipeline/size_limits.hpp"
#include "quality/quality.hpp"
#include "io/result_json.hpp"
#include "format.hpp"
#include "constraints/constraints.hpp"
#include "faces/face_certificate.hpp"

namespace fcregions::cli {
namespace {

using nlohmann::json;

// What checking one result says, as the object `check --json` prints for it
// (docs/formats.md, "check --json"): its "verdict" is certified,
// outside_constraints, not_independent, below_quality, nothing_to_certify
// (status none or refused), or bug (the certificates disagree, or the LP
// certificate proved nothing), with what shows it.
json verdict(const std::string& name, json fields) {
  fields["verdict"] = name;
  return fields;
}

// The two certificates of a box within the constraints: the two-corner
// certificate decides; the LP certificate is a second, independent opinion
// (and finds a counter-example inside the open regions). A disagreement
// between them, or an LP that proved nothing, is a bug.
json certify(const GraspModel& model, const ClosureModel& closure, const std::vector<Interval>& box,
             ClosureVerdict& v) {
  v = closure.certify(box);
  const ClosureVerdict lp = certify_box(model, box);
  const std::string corners = v.closure == Closure::not_fc ? "not independent" : "independent";
  if (lp.solver_failed)
    return verdict("bug", {{"reason", lp.reason + "; the two-corner certificate says the regions are " + corners}});
  if ((lp.closure == Closure::not_fc) != (v.closure == Closure::not_fc))
    return verdict("bug", {{"reason", "the two-corner certificate says the regions are " + corners +
                                          ", the LP certificate says the opposite"}});
  if (v.closure == Closure::not_fc)
    return verdict("not_independent", {{"counter_example", lp.counter_example}, {"reason", lp.reason}});
  return nullptr;
}

// A result without regions.
json nothing_to_certify(const Result& result) {
  json j = verdict("nothing_to_certify", {{"status", to_string(result.status)}});
  if (result.status == Status::refused) j["reason"] = result.reason;
  return j;
}

// Certifies one result, and that its worst quality reaches `min_quality`
// when given.
json check_one(const Problem& problem, const GraspModel& model, const ClosureModel& closure, const Result& result,
               std::optional<double> min_quality) {
  if (result.status != Status::found) return nothing_to_certify(result);
  const std::vector<Interval> box = box_of(result.regions);
  if (auto why = constraint_violation(problem, box)) return verdict("outside_constraints", {{"reason", *why}});
  ClosureVerdict v;
  if (json no = certify(model, closure, box, v); !no.is_null()) return no;
  // The worst quality, computed from the regions (not read from the file).
  const BoxQuality q = box_quality(closure, torque_scale(problem), box);
  if (min_quality && !(q.epsilon >= *min_quality))
    return verdict("below_quality", {{"grasp", q.grasp},
                                     {"epsilon", q.epsilon},
                                     {"direction", {q.direction[0], q.direction[1], q.direction[2]}}});
  json j = verdict("certified", {{"closure", to_string(v.closure)}, {"min_length", result.min_length()},
                                 {"quality", q.epsilon}});
  if (v.margin) j["margin"] = *v.margin;
  return j;
}

// The same for a result on faces: every combination of its regions' pieces
// (faces/face_certificate.hpp), with the first that fails and its grasp.
json check_one_on_faces(const Problem& problem, const Result& result, std::optional<double> min_quality) {
  if (result.status != Status::found) return nothing_to_certify(result);
  const FaceCheck c = check_face_regions(problem, box_of(result.regions), FaceCheckLevel::full, min_quality.value_or(0.0));
  if (c.independent) {
    return verdict("certified", {{"closure", c.critical ? "critical" : "fc"}, {"min_length", result.min_length()},
                                 {"quality", c.quality ? c.quality->epsilon : 0.0},
                                 {"piece_combinations", c.combinations}});
  }
  json combination = json::array();
  for (const FacePiece& p : c.combination) combination.push_back({{"edge", p.edge}, {"s", {p.s.lo, p.s.hi}}});
  json j = verdict(c.failure, {{"reason", c.reason}});
  if (!combination.empty()) j["combination"] = combination;
  if (c.failure == "below_quality") {
    j["grasp"] = c.grasp;
    j["epsilon"] = c.below->epsilon;
    j["direction"] = {c.below->direction[0], c.below->direction[1], c.below->direction[2]};
  } else if (c.failure == "not_independent") {
    j["counter_example"] = c.grasp;
  }
  return j;
}

// "on the pieces edge 3 s [0, 0.1], edge 7 s [0.2, 0.3]: " for a result on faces.
std::string combination_text(const json& j) {
  if (!j.contains("combination") || j.at("combination").empty()) return "";
  std::string out = "on the pieces";
  for (const json& p : j.at("combination"))
    out += (out.size() > 13 ? ", edge " : " edge ") + std::to_string(p.at("edge").get<std::size_t>()) + " s [" +
           format_list(p.at("s").get<std::vector<double>>()) + "]";
  return out + " (the grasp in those edges' arc lengths): ";
}

// One line for a checked result, as check has always printed it; a bug's
// goes to stderr.
void print_checked(const json& j, const std::string& label, const std::string& result_file,
                   std::optional<double> min_quality) {
  const std::string verdict = j.at("verdict");
  auto number = [&](const char* key) { return format_number(j.at(key).get<double>()); };
  auto list = [&](const char* key) { return format_list(j.at(key).get<std::vector<double>>()); };
  if (verdict == "bug") {
    std::cerr << "BUG: " << result_file << ": " << label << j.at("reason").get<std::string>() << "\n";
    return;
  }
  std::cout << label;
  if (verdict == "nothing_to_certify") {
    std::cout << "nothing to certify: the result has status " << j.at("status").get<std::string>();
    if (j.contains("reason")) std::cout << " (" << j.at("reason").get<std::string>() << ")";
  } else if (verdict == "outside_constraints") {
    std::cout << "not within the constraints: " << combination_text(j) << j.at("reason").get<std::string>();
  } else if (verdict == "not_independent") {
    std::cout << "not independent: " << combination_text(j) << "the grasp s = " << list("counter_example")
              << " is not FC (" << j.at("reason").get<std::string>() << ")";
  } else if (verdict == "below_quality") {
    std::cout << "below the quality threshold: " << combination_text(j) << "the grasp s = " << list("grasp") << " has epsilon " << number("epsilon")
              << " < " << format_number(*min_quality) << " (direction u = " << list("direction") << ")";
  } else {
    std::cout << "certified: every grasp in the regions is FC";
    if (j.at("closure") == "critical") std::cout << " (the region ends touch critical grasps)";
    std::cout << "  min length " << number("min_length");
    if (j.contains("margin")) std::cout << "  margin " << number("margin");
    if (j.contains("piece_combinations"))
      std::cout << "  (" << j.at("piece_combinations").get<std::size_t>() << " combinations of pieces)";
    std::cout << "  quality " << number("quality");
    if (min_quality) std::cout << " >= " << format_number(*min_quality);
  }
  std::cout << "\n";
}

// 3 when some verdict is a bug; 0 when some result has regions and all that
// have are certified (results without regions have nothing to certify); else 1.
int exit_status(const std::vector<json>& checked) {
  auto any = [&](const char* v) {
    return std::any_of(checked.begin(), checked.end(), [&](const json& j) { return j.at("verdict") == v; });
  };
  if (any("bug")) return 3;
  const bool rejected = any("outside_constraints") || any("not_independent") || any("below_quality");
  return rejected || !any("certified") ? 1 : 0;
}

}  // namespace

int run_check(const std::string& problem_file, const std::string& result_file, std::optional<double> min_quality,
              bool as_json) {
  const Problem problem = read_problem(problem_file);
  // Without --min-quality, the problem's own threshold, when it sets one.
  if (!min_quality && problem.min_quality && *problem.min_quality > 0) min_quality = problem.min_quality;
  if (auto why = size_limits::closure_refusal(problem))
    throw FileError(problem_file, InputError("fingers", why->reason));
  // A result file holds one result, or an array of them (solve --method all).
  const std::vector<Result> results =
      with_file(result_file, [&](const std::string& f) { return load_result_file(f, problem); });
  const GraspModel model = build_grasp_model(problem);  // on faces: of their first edges, unused
  const ClosureModel closure(model);
  std::vector<json> checked;
  for (const Result& r : results) {
    checked.push_back(problem.has_faces() ? check_one_on_faces(problem, r, min_quality)
                                          : check_one(problem, model, closure, r, min_quality));
    if (!r.method.empty()) checked.back()["method"] = r.method;
  }
  if (as_json) {
    json doc = {{"problem", problem.name}, {"results", checked}};
    if (min_quality) doc["min_quality"] = *min_quality;
    std::cout << doc.dump(2) << "\n";
  }
  for (std::size_t k = 0; k < checked.size(); ++k) {
    // A bug's line goes to stderr with --json too; the others are in the document.
    if (as_json && checked[k].at("verdict") != "bug") continue;
    print_checked(checked[k], results.size() > 1 ? results[k].method + ": " : "", result_file, min_quality);
  }
  return exit_status(checked);
}

}  // namespace fcregions::cli
