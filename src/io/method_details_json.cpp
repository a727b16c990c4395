#include "io/method_details_json.hpp"

#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>

namespace fcregions {
namespace {

using nlohmann::json;

// ---------------------------------------------------------------------------
// The fields of each type, by their JSON names (docs/formats.md), listed once
// for writing and reading: fields(s, f) calls f(name, member) for each. A
// std::optional member is written when present and read when well formed; a
// value without one of its other members is malformed.

template <class S, class T>
using If = std::enable_if_t<std::is_same_v<std::remove_const_t<S>, T>>;

template <class S, class F>
If<S, SubspaceSummary> fields(S& s, F&& f) {
  f("forces", s.forces);
  f("ranges", s.ranges);
  f("sign", s.sign);
  f("condition", s.condition);
  f("fig5", s.fig5);
}
template <class S, class F>
If<S, Step1Choice> fields(S& s, F&& f) {
  f("finger", s.finger);
  f("s", s.s);
}
template <class S, class F>
If<S, Algorithm2Choices> fields(S& c, F&& f) {
  f("step1", c.step1);
  f("X", c.x);
  f("step4_region", c.step4_region);
  f("Y", c.y);
  f("Y_on_edge_of_finger", c.y_on_edge_of_finger);
}
template <class S, class F>
If<S, HeuristicDetails> fields(S& d, F&& f) {
  f("subspaces", d.subspaces);
  f("lps_solved", d.lps_solved);
  f("subspace", d.subspace);
  f("subspace_min_length", d.subspace_min_length);
  f("choices", d.choices);
  f("alternative", d.alternative);
  f("from_lp_box", d.from_lp_box);
}
template <class S, class F>
If<S, NloptRun> fields(S& r, F&& f) {
  f("algorithm", r.algorithm);
  f("result", r.result);
  f("evaluations", r.evaluations);
  f("start", r.start);
}
template <class S, class F>
If<S, OptimizeDetails> fields(S& d, F&& f) {
  f("subspaces", d.subspaces);
  f("subspaces_and_orders", d.subspaces_and_orders);
  f("explored", d.explored);
  f("local_runs", d.local_runs);
  f("evaluations", d.evaluations);
  f("subspace", d.subspace);
  f("subspace_min_length", d.subspace_min_length);
  f("choices", d.choices);
  f("nlopt", d.nlopt);
  f("nlopt_min_length", d.nlopt_min_length);
}
template <class S, class F>
If<S, GlpkCodes> fields(S& g, F&& f) {
  f("simplex", g.simplex);
  f("status", g.status);
}
template <class S, class F>
If<S, LpDetails> fields(S& d, F&& f) {
  f("subspaces", d.subspaces);
  f("lps_solved", d.lps_solved);
  f("lp_failures", d.lp_failures);
  f("lp_failure", d.lp_failure);
  f("subspace", d.subspace);
  f("subspace_min_length", d.subspace_min_length);
  f("order", d.order);
  f("glpk", d.glpk);
}
template <class S, class F>
If<S, BoundingSet> fields(S& b, F&& f) {
  f("role", b.role);
  f("forces", b.forces);
  f("grasp", b.grasp);
  f("torque", b.torque);
  f("line", b.line);
  f("point", b.point);
}
template <class S, class F>
If<S, GlobalSearch> fields(S& s, F&& f) {
  f("sets", s.sets);
  f("pairs", s.pairs);
  f("pairs_solved", s.pairs_solved);
  f("simplex_solves", s.simplex_solves);
  f("edge_orders", s.edge_orders);
}
template <class S, class F>
If<S, GlobalDetails> fields(S& d, F&& f) {
  f("bounding_sets", d.bounding_sets);
  f("search", d.search);
}

// Whether T's fields are listed above.
struct AnyField {
  template <class T>
  void operator()(const char*, const T&) const {}
};
template <class T, class = void>
struct HasFields : std::false_type {};
template <class T>
struct HasFields<T, std::void_t<decltype(fields(std::declval<const T&>(), AnyField{}))>> : std::true_type {};

// ---------------------------------------------------------------------------
// Writing.

json write(const Vec2& p) { return {p.x(), p.y()}; }
json write(BoundingRole role) { return role == BoundingRole::ccw ? "ccw" : "cw"; }
json write(const NloptSummary& n);
template <class T, std::size_t N>
json write(const std::array<T, N>& a);
template <class T>
json write(const std::vector<T>& v);
template <class T>
json write(const T& value);

template <class T>
void put(json& j, const char* key, const T& value) {
  j[key] = write(value);
}
template <class T>
void put(json& j, const char* key, const std::optional<T>& value) {
  if (value) j[key] = write(*value);
}

template <class T>
json write(const T& value) {
  if constexpr (HasFields<T>::value) {
    json j = json::object();
    fields(value, [&](const char* key, const auto& member) { put(j, key, member); });
    return j;
  } else {
    return json(value);  // numbers and strings
  }
}

template <class T, std::size_t N>
json write(const std::array<T, N>& a) {
  json j = json::array();
  for (const T& x : a) j.push_back(write(x));
  return j;
}
template <class T>
json write(const std::vector<T>& v) {
  json j = json::array();
  for (const T& x : v) j.push_back(write(x));
  return j;
}

json write(const NloptSummary& n) {
  return n.local_run ? write(*n.local_run) : json{{"start", "global stage"}};
}

// ---------------------------------------------------------------------------
// Reading: read(j, x) is true when `j` is a well-formed value of x's type,
// then stored in x; get() reads a field.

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
bool read(const json& j, BoundingRole& role) {
  if (j != "ccw" && j != "cw") return false;
  role = j == "ccw" ? BoundingRole::ccw : BoundingRole::cw;
  return true;
}
bool read(const json& j, Vec2& p);
bool read(const json& j, NloptSummary& n);
template <class T, std::size_t N>
bool read(const json& j, std::array<T, N>& out);
template <class T>
bool read(const json& j, std::vector<T>& out);
template <class T>
std::enable_if_t<HasFields<T>::value, bool> read(const json& j, T& out);

template <class T>
bool get(const json& j, const char* key, T& out) {
  const auto it = j.find(key);
  return it != j.end() && read(*it, out);
}
template <class T>
bool get(const json& j, const char* key, std::optional<T>& out) {
  T value;
  if (get(j, key, value)) out = std::move(value);
  return true;  // an optional field is never missing
}

template <class T>
std::enable_if_t<HasFields<T>::value, bool> read(const json& j, T& out) {
  if (!j.is_object()) return false;
  T value;
  bool ok = true;
  fields(value, [&](const char* key, auto& member) { ok = ok && get(j, key, member); });
  if (ok) out = std::move(value);
  return ok;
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
bool read(const json& j, std::vector<T>& out) {
  if (!j.is_array()) return false;
  std::vector<T> v(j.size());
  for (std::size_t k = 0; k < v.size(); ++k)
    if (!read(j[k], v[k])) return false;
  out = std::move(v);
  return true;
}

bool read(const json& j, Vec2& p) {
  std::array<double, 2> xy;
  if (!read(j, xy)) return false;
  p = Vec2(xy[0], xy[1]);
  return true;
}

bool read(const json& j, NloptSummary& n) {
  if (j == json{{"start", "global stage"}}) {
    n.local_run.reset();
    return true;
  }
  NloptRun r;
  if (!read(j, r)) return false;
  n.local_run = std::move(r);
  return true;
}

// The details of a method whose counters (the fields that are not optional)
// are well formed.
template <class D>
MethodDetails read_method(const json& j) {
  D d;
  if (!read(j, d)) return {};
  return d;
}

template <class T>
struct IsOptional : std::false_type {};
template <class T>
struct IsOptional<std::optional<T>> : std::true_type {};

}  // namespace

MethodDetails counters_only(const MethodDetails& all) {
  if (std::holds_alternative<GlobalDetails>(all)) return {};
  MethodDetails details = all;
  std::visit(
      [](auto& d) {
        if constexpr (!std::is_same_v<std::decay_t<decltype(d)>, std::monostate>)
          fields(d, [](const char*, auto& member) {
            if constexpr (IsOptional<std::decay_t<decltype(member)>>::value) member.reset();
          });
      },
      details);
  // lp's failure message explains its lp_failures counter: not a construction.
  if (auto* lp = std::get_if<LpDetails>(&details)) lp->lp_failure = std::get<LpDetails>(all).lp_failure;
  return details;
}

json details_json(const MethodDetails& details) {
  return std::visit(
      [](const auto& d) -> json {
        if constexpr (std::is_same_v<std::decay_t<decltype(d)>, std::monostate>)
          return json::object();
        else
          return write(d);
      },
      details);
}

json details_json(const SubspaceSummary& subspace) { return write(subspace); }

MethodDetails parse_details(const json& result) {
  std::string method;
  if (!result.is_object() || !get(result, "method", method)) return {};
  if (method == "heuristic") return read_method<HeuristicDetails>(result);
  if (method == "optimize") return read_method<OptimizeDetails>(result);
  if (method == "lp") return read_method<LpDetails>(result);
  if (method == "global") {
    const MethodDetails d = read_method<GlobalDetails>(result);
    const GlobalDetails& g = std::get<GlobalDetails>(d);
    return g.bounding_sets || g.search ? d : MethodDetails{};
  }
  return {};
}

}  // namespace fcregions
