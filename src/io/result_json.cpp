#include "io/result_json.hpp"

#include <array>
#include <cmath>
#include <iterator>

#include "io/method_details_json.hpp"
#include "model/face.hpp"
#include "model/field_checks.hpp"
#include "model/known_fields.hpp"
#include "model/problem_json.hpp"
#include "base/tolerance.hpp"

namespace fcregions {

using nlohmann::json;

namespace {

// A region on an edge: {finger, edge, s, from, to, length}; on a face
// {finger, face, s, from, to, length, pieces}, s and length in the face's
// arc length, each piece {edge, s} in its edge's.
json region_json(const Region& r, const Problem& problem) {
  const Finger& f = problem.fingers[r.finger];
  const Face face = face_of(problem.polygon, f);
  const Vec2 from = face_point(problem.polygon, face, r.s.lo), to = face_point(problem.polygon, face, r.s.hi);
  const bool on_face = f.face_last && *f.face_last != f.edge;
  json j = {{"finger", r.finger}};
  if (on_face)
    j["face"] = {f.edge, *f.face_last};
  else
    j["edge"] = f.edge;
  j["s"] = {r.s.lo, r.s.hi};
  j["from"] = {from.x(), from.y()};
  j["to"] = {to.x(), to.y()};
  j["length"] = r.s.length();
  if (!on_face) return j;
  json pieces = json::array();
  for (const FacePiece& p : face_pieces(face, problem.polygon, r.s))
    pieces.push_back({{"edge", p.edge}, {"s", {p.s.lo, p.s.hi}}});
  j["pieces"] = pieces;
  return j;
}

}  // namespace

json to_json(const Result& result, const Problem& problem) {
  json regions = json::array();
  for (const Region& r : result.regions) regions.push_back(region_json(r, problem));
  json j = {{"problem", result.problem},
            {"method", result.method},
            {"status", to_string(result.status)}};
  if (result.status != Status::found) j["reason"] = result.reason;
  if (result.refusal)
    j["refusal"] = {{"count", result.refusal->count}, {"value", result.refusal->value}, {"limit", result.refusal->limit}};
  j["min_length"] = result.min_length();
  j["regions"] = regions;
  j["certified"] = result.certified;
  if (result.quality) {
    const BoxQuality& q = *result.quality;
    j["quality"] = {{"epsilon", q.epsilon},
                    {"grasp", q.grasp},
                    {"direction", {q.direction[0], q.direction[1], q.direction[2]}},
                    {"torque_scale", q.torque_scale}};
  }
  if (result.bounds)
    j["bounds"] = {{"lower", result.min_length()},
                   {"upper", result.bounds->upper},
                   {"gap", result.bounds->upper - result.min_length()},
                   {"upper_is", to_string(result.bounds->kind)}};
  if (result.threshold)
    j["threshold"] = {{"min_quality", result.threshold->min_quality},
                      {"regions", to_string(result.threshold->made)},
                      {"cuts", result.threshold->cuts}};
  if (result.threshold && result.threshold->nodes > 0) j["threshold"]["nodes"] = result.threshold->nodes;
  if (result.faces) {
    const FaceSearch& f = *result.faces;
    j["faces"] = {{"edge_combinations", f.edge_combinations}, {"solved", f.solved}};
    if (result.status == Status::found) {
      j["faces"]["seed_edges"] = f.seed_edges;
      j["faces"]["seed_min_length"] = f.seed_min_length;
      j["faces"]["piece_combinations"] = f.piece_combinations;
    }
  }
  j["seconds"] = result.seconds;
  const json details = details_json(result.details);
  for (auto it = details.begin(); it != details.end(); ++it) j[it.key()] = it.value();
  return j;
}

namespace {

// n finite numbers at `field` of `j`.
std::vector<double> numbers(const json& j, const std::string& field, std::size_t n) {
  if (!j.is_array() || j.size() != n)
    throw InputError(field, "must be an array of " + std::to_string(n) + " numbers");
  std::vector<double> x;
  for (const json& v : j) {
    if (!v.is_number() || !std::isfinite(v.get<double>())) throw InputError(field, "must hold finite numbers");
    x.push_back(v.get<double>());
  }
  return x;
}

double positive_number(const json& j, const std::string& field, bool zero_allowed) {
  if (!j.is_number() || !std::isfinite(j.get<double>()) || j.get<double>() < 0 || (!zero_allowed && j.get<double>() == 0))
    throw InputError(field, zero_allowed ? "must be a finite number >= 0" : "must be a finite number > 0");
  return j.get<double>();
}

// Member `key` of the object `j` at `path`; throws InputError naming it when absent.
const json& member(const json& j, const std::string& path, const char* key) {
  const auto it = j.find(key);
  if (it == j.end()) throw InputError(field_path(path, key), "is required");
  return *it;
}

// The "quality" object that to_json writes, for a problem with n fingers.
BoxQuality parse_quality(const json& j, std::size_t n) {
  if (!j.is_object()) throw InputError("quality", "must be an object {epsilon, grasp, direction, torque_scale}");
  auto field = [&](const char* key) -> const json& { return member(j, "quality", key); };
  BoxQuality q;
  q.epsilon = positive_number(field("epsilon"), "quality.epsilon", true);
  q.grasp = numbers(field("grasp"), "quality.grasp", n);
  const std::vector<double> u = numbers(field("direction"), "quality.direction", 3);
  q.direction = {u[0], u[1], u[2]};
  q.torque_scale = positive_number(field("torque_scale"), "quality.torque_scale", false);
  return q;
}

// The "bounds" object that to_json writes (lower and gap follow from the
// regions and are not read).
LengthBounds parse_bounds(const json& j) {
  const auto kind = j.is_object() ? j.find("upper_is") : j.end();
  if (kind == j.end() || !kind->is_string() || (*kind != "proven" && *kind != "relaxation"))
    throw InputError("bounds.upper_is", "must be \"proven\" or \"relaxation\"");
  return {*kind == "proven" ? LengthBounds::Kind::proven : LengthBounds::Kind::relaxation,
          positive_number(member(j, "bounds", "upper"), "bounds.upper", true)};
}

// The "threshold" object that to_json writes.
ThresholdRegions parse_threshold(const json& j) {
  if (!j.is_object()) throw InputError("threshold", "must be an object {min_quality, regions, cuts}");
  ThresholdRegions t;
  t.min_quality = positive_number(member(j, "threshold", "min_quality"), "threshold.min_quality", true);
  const auto made = j.find("regions");
  bool known = false;
  for (ThresholdRegions::Made m :
       {ThresholdRegions::Made::shrunk, ThresholdRegions::Made::improved, ThresholdRegions::Made::optimal})
    if (made != j.end() && made->is_string() && *made == to_string(m)) t.made = m, known = true;
  if (!known) throw InputError("threshold.regions", "must be \"shrunk\", \"improved\" or \"optimal\"");
  const auto cuts = j.find("cuts");
  if (cuts == j.end() || !cuts->is_number_unsigned()) throw InputError("threshold.cuts", "must be an integer >= 0");
  t.cuts = cuts->get<std::size_t>();
  if (const auto nodes = j.find("nodes"); nodes != j.end()) {
    if (!nodes->is_number_unsigned()) throw InputError("threshold.nodes", "must be an integer >= 0");
    t.nodes = nodes->get<std::size_t>();
  }
  return t;
}

// The "refusal" object that to_json writes; its reason is the result's.
Refusal parse_refusal(const json& j, const std::string& reason) {
  if (!j.is_object()) throw InputError("refusal", "must be an object {count, value, limit}");
  const auto count = j.find("count");
  if (count == j.end() || !count->is_string()) throw InputError("refusal.count", "must be a string");
  return {count->get<std::string>(), positive_number(member(j, "refusal", "value"), "refusal.value", true),
          positive_number(member(j, "refusal", "limit"), "refusal.limit", true), reason};
}

// The string at `key`, "" when absent.
std::string optional_string(const json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end()) return "";
  if (!it->is_string()) throw InputError(key, "must be a string");
  return it->get<std::string>();
}

// The names the top level of a result of `method` may have: the common
// fields and the method's details, or every method's when it names none
// (so that a misspelt "method" is named, not the details it names).
const std::vector<std::string>& top_level_fields(const json& method) {
  static const auto lists = [] {
    const std::vector<std::string> common = {"problem", "method",    "status",  "reason", "refusal",   "min_length",
                                             "regions", "certified", "quality", "bounds", "threshold", "seconds",
                                             "faces"};
    std::array<std::vector<std::string>, std::size(kAllMethods) + 1> out;
    out.fill(common);
    for (std::size_t k = 0; k < std::size(kAllMethods); ++k)
      for (std::vector<std::string>* list : {&out[k], &out.back()}) {
        const std::vector<std::string>& details = detail_fields(to_string(kAllMethods[k]));
        list->insert(list->end(), details.begin(), details.end());
      }
    return out;
  }();
  for (std::size_t k = 0; k < std::size(kAllMethods); ++k)
    if (method == to_string(kAllMethods[k])) return lists[k];
  return lists.back();
}

}  // namespace

void check_result_fields(const json& j, const std::vector<std::string>& extra) {
  if (!j.is_object()) return;
  const auto method = j.find("method");
  check_known_fields(j, "", top_level_fields(method == j.end() ? json() : *method), extra);
  static const std::vector<std::string> region = {"finger", "edge", "face", "s", "from", "to", "length", "pieces"};
  if (const auto regions = j.find("regions"); regions != j.end() && regions->is_array())
    for (std::size_t k = 0; k < regions->size(); ++k) {
      const json& r = (*regions)[k];
      check_known_fields(r, index_path("regions", k), region);
      if (const auto pieces = r.is_object() ? r.find("pieces") : r.end(); r.is_object() && pieces != r.end() &&
                                                                           pieces->is_array())
        for (std::size_t p = 0; p < pieces->size(); ++p)
          check_known_fields((*pieces)[p], index_path(index_path("regions", k) + ".pieces", p), {"edge", "s"});
    }
  static const std::pair<const char*, std::vector<std::string>> objects[] = {
      {"quality", {"epsilon", "grasp", "direction", "torque_scale"}},
      {"bounds", {"lower", "upper", "gap", "upper_is"}},
      {"threshold", {"min_quality", "regions", "cuts", "nodes"}},
      {"refusal", {"count", "value", "limit"}},
      {"faces", {"edge_combinations", "solved", "seed_edges", "seed_min_length", "piece_combinations"}}};
  for (const auto& [key, names] : objects)
    if (const auto it = j.find(key); it != j.end()) check_known_fields(*it, key, names);
}

Status parse_status(const json& j) {
  const auto status = j.find("status");
  const std::optional<Status> s =
      status != j.end() && status->is_string() ? status_from_string(status->get<std::string>()) : std::nullopt;
  if (!s) throw InputError("status", "must be \"found\", \"none\" or \"refused\"");
  return *s;
}

std::optional<std::string> result_file_text(const std::vector<Result>& results, const Problem& problem) {
  json out = json::array();
  for (const Result& r : results) {
    if (r.failed_certificate()) return std::nullopt;
    out.push_back(to_json(r, problem));
  }
  return (results.size() == 1 ? out[0] : out).dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

namespace {

// A region's `edge` or `face`, when given, must be the finger's own; its
// `pieces` are written from `s`, so they are not read.
void check_region_place(const json& jr, const std::string& path, const Finger& f, std::size_t i) {
  const bool on_face = f.face_last && *f.face_last != f.edge;
  const std::string place = on_face ? "[" + std::to_string(f.edge) + ", " + std::to_string(*f.face_last) + "]"
                                    : std::to_string(f.edge);
  const json expected = on_face ? json{f.edge, *f.face_last} : json(f.edge);
  if (!on_face && jr.contains("pieces"))
    throw InputError(path + ".pieces", "is only for a region on a face; finger " + std::to_string(i) + " is on edge " + place);
  for (const char* key : {"edge", "face"}) {
    const auto it = jr.find(key);
    if (it == jr.end()) continue;
    if ((key == std::string("face")) != on_face || *it != expected)
      throw InputError(path + "." + key, it->dump() + " is not where finger " + std::to_string(i) +
                                             " is in the problem (" + (on_face ? "face " : "edge ") + place + ")");
  }
}

}  // namespace

Result parse_result(const json& j, const Problem& problem) {
  if (!j.is_object()) throw InputError("", "the result must be a JSON object");
  check_result_fields(j, {});
  Result r;
  r.problem = optional_string(j, "problem");
  r.method = optional_string(j, "method");
  if (j.contains("method") && !method_from_string(r.method))
    throw InputError("method", "must be \"heuristic\", \"optimize\", \"lp\" or \"global\"");
  r.status = parse_status(j);
  r.details = parse_details(j);
  if (r.status != Status::found) {
    r.reason = optional_string(j, "reason");
    if (const auto refusal = j.find("refusal"); refusal != j.end()) r.refusal = parse_refusal(*refusal, r.reason);
    return r;
  }
  const auto regions = j.find("regions");
  if (regions == j.end() || !regions->is_array()) throw InputError("regions", "must be an array");
  const std::size_t n = problem.fingers.size();
  if (regions->size() != n)
    throw InputError("regions", "has " + std::to_string(regions->size()) + " entries, the problem has " +
                                    std::to_string(n) + " fingers");
  r.regions.resize(n);
  std::vector<bool> seen(n, false);
  for (std::size_t k = 0; k < n; ++k) {
    const std::string path = "regions[" + std::to_string(k) + "]";
    const json& jr = (*regions)[k];
    if (!jr.is_object()) throw InputError(path, "must be an object");
    const auto finger = jr.find("finger");
    if (finger == jr.end() || !finger->is_number_integer() || finger->get<long long>() < 0 ||
        finger->get<long long>() >= static_cast<long long>(n))
      throw InputError(path + ".finger", "must be a finger index 0 ... " + std::to_string(n - 1));
    const auto i = finger->get<std::size_t>();
    if (seen[i]) throw InputError(path + ".finger", "finger " + std::to_string(i) + " appears twice");
    seen[i] = true;
    const auto s = jr.find("s");
    if (s == jr.end() || !s->is_array() || s->size() != 2 || !(*s)[0].is_number() || !(*s)[1].is_number())
      throw InputError(path + ".s", "must be an interval [s0, s1] of numbers");
    const double lo = (*s)[0].get<double>(), hi = (*s)[1].get<double>();
    const Finger& f = problem.fingers[i];
    const bool on_face = f.face_last && *f.face_last != f.edge;
    const double length = face_of(problem.polygon, f).length;
    const double slack = tol::kClip * length;
    if (!std::isfinite(lo) || !std::isfinite(hi) || lo >= hi || lo < -slack || hi > length + slack)
      throw InputError(path + ".s", std::string("must be an interval [s0 < s1] on the ") + (on_face ? "face" : "edge") +
                                        ", whose length is " + std::to_string(length));
    check_region_place(jr, path, f, i);
    r.regions[i] = Region{i, {std::max(lo, 0.0), std::min(hi, length)}};
  }
  if (const auto q = j.find("quality"); q != j.end()) r.quality = parse_quality(*q, n);
  if (const auto b = j.find("bounds"); b != j.end()) r.bounds = parse_bounds(*b);
  if (const auto t = j.find("threshold"); t != j.end()) r.threshold = parse_threshold(*t);
  return r;
}

namespace {

// One result, or a non-empty array of them; errors in an array are
// prefixed with the entry's index.
std::vector<Result> parse_result_file(const json& j, const Problem& problem) {
  if (!j.is_array()) return {parse_result(j, problem)};
  if (j.empty()) throw InputError("", "is an empty array: there is no result to check");
  std::vector<Result> out;
  for (std::size_t k = 0; k < j.size(); ++k) try {
      out.push_back(parse_result(j[k], problem));
    } catch (const InputError& e) {
      const std::string where = "[" + std::to_string(k) + "]";
      throw InputError(e.field().empty() ? where : where + "." + e.field(),
                       std::string(e.what()).substr(e.field().empty() ? 0 : e.field().size() + 2));
    }
  return out;
}

}  // namespace

std::vector<Result> load_result_file(const std::string& path, const Problem& problem) {
  return parse_result_file(read_json_file(path), problem);
}

std::vector<Result> parse_result_file_text(const std::string& text, const Problem& problem) {
  return parse_result_file(parse_json_text(text), problem);
}

}  // namespace fcregions
