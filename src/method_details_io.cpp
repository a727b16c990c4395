#include "fcregions/method_details_io.hpp"

#include <cmath>
#include <limits>

namespace fcregions {
namespace {

using nlohmann::json;

// ---------------------------------------------------------------------------
// Writing: one `write` per type, `put` for a field that may be absent.

json write(const Vec2& p) { return {p.x(), p.y()}; }
json write(const std::vector<Vec2>& polygon) {
  json j = json::array();
  for (const Vec2& p : polygon) j.push_back(write(p));
  return j;
}
json write(const std::array<Vec2, 2>& line) { return {write(line[0]), write(line[1])}; }
json write(const Algorithm2Choices& c);
json write(const SubspaceSummary& s) { return details_json(s); }
json write(const NloptSummary& n) {
  if (!n.local_run) return {{"start", "global stage"}};
  const NloptRun& r = *n.local_run;
  return {{"algorithm", r.algorithm}, {"result", r.result}, {"evaluations", r.evaluations}, {"start", r.start}};
}
json write(const GlpkCodes& g) { return {{"simplex", g.simplex}, {"status", g.status}}; }
json write(const BoundingSet& b);
json write(const std::vector<BoundingSet>& sets) {
  json j = json::array();
  for (const BoundingSet& b : sets) j.push_back(write(b));
  return j;
}
json write(const GlobalSearch& s) {
  return {{"sets", s.sets},
          {"pairs", s.pairs},
          {"pairs_solved", s.pairs_solved},
          {"simplex_solves", s.simplex_solves},
          {"edge_orders", s.edge_orders}};
}
// Numbers, strings, flags and arrays of them.
template <class T>
json write(const T& value) {
  return json(value);
}

template <class T>
void put(json& j, const char* key, const std::optional<T>& value) {
  if (value) j[key] = write(*value);
}

json write(const Algorithm2Choices& c) {
  json step1 = json::array();
  for (const Step1Choice& s : c.step1) step1.push_back({{"finger", s.finger}, {"s", s.s}});
  json j = {{"step1", step1}, {"Y", write(c.y)}};
  put(j, "X", c.x);
  put(j, "step4_region", c.step4_region);
  put(j, "Y_on_edge_of_finger", c.y_on_edge_of_finger);
  return j;
}

json write(const BoundingSet& b) {
  json j = {{"role", b.role == BoundingRole::ccw ? "ccw" : "cw"},
            {"forces", b.forces},
            {"grasp", b.grasp},
            {"torque", b.torque}};
  put(j, "line", b.line);
  put(j, "point", b.point);
  return j;
}

json write_method(const std::monostate&) { return json::object(); }
json write_method(const HeuristicDetails& d) {
  json j = {{"subspaces", d.subspaces}, {"lps_solved", d.lps_solved}};
  put(j, "subspace", d.subspace);
  put(j, "subspace_min_length", d.subspace_min_length);
  put(j, "choices", d.choices);
  put(j, "alternative", d.alternative);
  put(j, "from_lp_box", d.from_lp_box);
  return j;
}
json write_method(const OptimizeDetails& d) {
  json j = {{"subspaces", d.subspaces},
            {"subspaces_and_orders", d.subspaces_and_orders},
            {"explored", d.explored},
            {"local_runs", d.local_runs},
            {"evaluations", d.evaluations}};
  put(j, "subspace", d.subspace);
  put(j, "subspace_min_length", d.subspace_min_length);
  put(j, "choices", d.choices);
  put(j, "nlopt", d.nlopt);
  return j;
}
json write_method(const LpDetails& d) {
  json j = {{"subspaces", d.subspaces}, {"lps_solved", d.lps_solved}, {"lp_failures", d.lp_failures}};
  put(j, "lp_failure", d.lp_failure);
  put(j, "subspace", d.subspace);
  put(j, "subspace_min_length", d.subspace_min_length);
  put(j, "order", d.order);
  put(j, "glpk", d.glpk);
  return j;
}
json write_method(const GlobalDetails& d) {
  json j = json::object();
  put(j, "bounding_sets", d.bounding_sets);
  put(j, "search", d.search);
  return j;
}

// ---------------------------------------------------------------------------
// Reading: one `read` per type, true when `j` is a well-formed value of it;
// `get` for a field (a required one: false when it is missing or malformed;
// an optional one: left out then).

bool read(const json& j, double& x) {
  if (!j.is_number() || !std::isfinite(j.get<double>())) return false;
  x = j.get<double>();
  return true;
}
bool read(const json& j, std::size_t& n) {
  if (!j.is_number_unsigned()) return false;
  n = j.get<std::size_t>();
  return true;
}
bool read(const json& j, int& n) {
  if (!j.is_number_integer() || j.get<long long>() < std::numeric_limits<int>::min() ||
      j.get<long long>() > std::numeric_limits<int>::max())
    return false;
  n = j.get<int>();
  return true;
}
bool read(const json& j, bool& b) {
  if (!j.is_boolean()) return false;
  b = j.get<bool>();
  return true;
}
bool read(const json& j, std::string& s) {
  if (!j.is_string()) return false;
  s = j.get<std::string>();
  return true;
}
bool read(const json& j, Vec2& p);
bool read(const json& j, BoundingRole& role);
bool read(const json& j, SubspaceSummary& s);
bool read(const json& j, Step1Choice& c);
bool read(const json& j, Algorithm2Choices& c);
bool read(const json& j, NloptSummary& n);
bool read(const json& j, GlpkCodes& g);
bool read(const json& j, BoundingSet& b);
bool read(const json& j, GlobalSearch& s);

template <class T>
bool read(const json& j, std::vector<T>& out) {
  if (!j.is_array()) return false;
  std::vector<T> v(j.size());
  for (std::size_t k = 0; k < v.size(); ++k)
    if (!read(j[k], v[k])) return false;
  out = std::move(v);
  return true;
}
template <class T, std::size_t N>
bool read(const json& j, std::array<T, N>& out) {
  if (!j.is_array() || j.size() != N) return false;
  std::array<T, N> a;
  for (std::size_t k = 0; k < N; ++k)
    if (!read(j[k], a[k])) return false;
  out = std::move(a);
  return true;
}

template <class T>
bool get(const json& j, const char* key, T& out) {
  const auto it = j.find(key);
  return it != j.end() && read(*it, out);
}
template <class T>
void get(const json& j, const char* key, std::optional<T>& out) {
  T value;
  if (get(j, key, value)) out = std::move(value);
}

bool read(const json& j, Vec2& p) {
  std::array<double, 2> xy;
  if (!read(j, xy)) return false;
  p = Vec2(xy[0], xy[1]);
  return true;
}

bool read(const json& j, BoundingRole& role) {
  if (j == "ccw" || j == "cw") role = j == "ccw" ? BoundingRole::ccw : BoundingRole::cw;
  return j == "ccw" || j == "cw";
}

bool read(const json& j, SubspaceSummary& s) {
  return j.is_object() && get(j, "forces", s.forces) && get(j, "ranges", s.ranges) && get(j, "sign", s.sign) &&
         get(j, "condition", s.condition) && get(j, "fig5", s.fig5);
}

bool read(const json& j, Step1Choice& c) { return j.is_object() && get(j, "finger", c.finger) && get(j, "s", c.s); }

bool read(const json& j, Algorithm2Choices& c) {
  if (!j.is_object() || !get(j, "step1", c.step1) || !get(j, "Y", c.y)) return false;
  get(j, "X", c.x);
  get(j, "step4_region", c.step4_region);
  get(j, "Y_on_edge_of_finger", c.y_on_edge_of_finger);
  return true;
}

bool read(const json& j, NloptSummary& n) {
  if (!j.is_object()) return false;
  if (const auto start = j.find("start"); start != j.end() && *start == "global stage" && j.size() == 1) {
    n.local_run.reset();
    return true;
  }
  NloptRun r;
  if (!get(j, "algorithm", r.algorithm) || !get(j, "result", r.result) || !get(j, "evaluations", r.evaluations) ||
      !get(j, "start", r.start))
    return false;
  n.local_run = std::move(r);
  return true;
}

bool read(const json& j, GlpkCodes& g) {
  return j.is_object() && get(j, "simplex", g.simplex) && get(j, "status", g.status);
}

bool read(const json& j, BoundingSet& b) {
  if (!j.is_object() || !get(j, "role", b.role) || !get(j, "forces", b.forces) || !get(j, "grasp", b.grasp) ||
      !get(j, "torque", b.torque))
    return false;
  get(j, "line", b.line);
  get(j, "point", b.point);
  return true;
}

bool read(const json& j, GlobalSearch& s) {
  return j.is_object() && get(j, "sets", s.sets) && get(j, "pairs", s.pairs) &&
         get(j, "pairs_solved", s.pairs_solved) && get(j, "simplex_solves", s.simplex_solves) &&
         get(j, "edge_orders", s.edge_orders);
}

MethodDetails read_heuristic(const json& j) {
  HeuristicDetails d;
  if (!get(j, "subspaces", d.subspaces) || !get(j, "lps_solved", d.lps_solved)) return {};
  get(j, "subspace", d.subspace);
  get(j, "subspace_min_length", d.subspace_min_length);
  get(j, "choices", d.choices);
  get(j, "alternative", d.alternative);
  get(j, "from_lp_box", d.from_lp_box);
  return d;
}

MethodDetails read_optimize(const json& j) {
  OptimizeDetails d;
  if (!get(j, "subspaces", d.subspaces) || !get(j, "subspaces_and_orders", d.subspaces_and_orders) ||
      !get(j, "explored", d.explored) || !get(j, "local_runs", d.local_runs) || !get(j, "evaluations", d.evaluations))
    return {};
  get(j, "subspace", d.subspace);
  get(j, "subspace_min_length", d.subspace_min_length);
  get(j, "choices", d.choices);
  get(j, "nlopt", d.nlopt);
  return d;
}

MethodDetails read_lp(const json& j) {
  LpDetails d;
  if (!get(j, "subspaces", d.subspaces) || !get(j, "lps_solved", d.lps_solved) ||
      !get(j, "lp_failures", d.lp_failures))
    return {};
  get(j, "lp_failure", d.lp_failure);
  get(j, "subspace", d.subspace);
  get(j, "subspace_min_length", d.subspace_min_length);
  get(j, "order", d.order);
  get(j, "glpk", d.glpk);
  return d;
}

MethodDetails read_global(const json& j) {
  GlobalDetails d;
  get(j, "bounding_sets", d.bounding_sets);
  get(j, "search", d.search);
  if (!d.bounding_sets && !d.search) return {};
  return d;
}

}  // namespace

json details_json(const MethodDetails& details) {
  return std::visit([](const auto& d) { return write_method(d); }, details);
}

json details_json(const SubspaceSummary& s) {
  return {{"forces", s.forces}, {"ranges", s.ranges}, {"sign", s.sign}, {"condition", s.condition}, {"fig5", s.fig5}};
}

MethodDetails parse_details(const json& result) {
  std::string method;
  if (!result.is_object() || !get(result, "method", method)) return {};
  if (method == "heuristic") return read_heuristic(result);
  if (method == "optimize") return read_optimize(result);
  if (method == "lp") return read_lp(result);
  if (method == "global") return read_global(result);
  return {};
}

}  // namespace fcregions
