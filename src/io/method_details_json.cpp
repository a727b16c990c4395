#include "io/method_details_json.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>

#include "model/field_checks.hpp"
#include "model/known_fields.hpp"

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
// Reading: read(j, x, path) stores `j`, the value at `path` of the result, in
// x, and throws InputError naming the path when it is not a well-formed
// value of x's type; get() reads a member, required unless std::optional.
// An object with a member it does not know is malformed too.

[[noreturn]] void malformed(const std::string& path, const std::string& what) {
  throw InputError(path, "must be " + what);
}

void read(const json& j, double& x, const std::string& path) {
  if (!j.is_number() || !std::isfinite(j.get<double>())) malformed(path, "a finite number");
  x = j.get<double>();
}
void read(const json& j, std::size_t& n, const std::string& path) {
  if (!j.is_number_unsigned()) malformed(path, "an integer >= 0");
  n = j.get<std::size_t>();
}
void read(const json& j, int& n, const std::string& path) {
  if (!j.is_number_integer() || j.get<long long>() < std::numeric_limits<int>::min() ||
      j.get<long long>() > std::numeric_limits<int>::max())
    malformed(path, "an integer");
  n = j.get<int>();
}
void read(const json& j, bool& b, const std::string& path) {
  if (!j.is_boolean()) malformed(path, "true or false");
  b = j.get<bool>();
}
void read(const json& j, std::string& s, const std::string& path) {
  if (!j.is_string()) malformed(path, "a string");
  s = j.get<std::string>();
}
void read(const json& j, BoundingRole& role, const std::string& path) {
  if (j != "ccw" && j != "cw") malformed(path, "\"ccw\" or \"cw\"");
  role = j == "ccw" ? BoundingRole::ccw : BoundingRole::cw;
}
void read(const json& j, Vec2& p, const std::string& path);
void read(const json& j, NloptSummary& n, const std::string& path);
template <class T, std::size_t N>
void read(const json& j, std::array<T, N>& out, const std::string& path);
template <class T>
void read(const json& j, std::vector<T>& out, const std::string& path);
template <class T>
std::enable_if_t<HasFields<T>::value> read(const json& j, T& out, const std::string& path);

template <class T>
void get(const json& j, const char* key, T& out, const std::string& path) {
  const auto it = j.find(key);
  if (it == j.end()) throw InputError(field_path(path, key), "is required");
  read(*it, out, field_path(path, key));
}
template <class T>
void get(const json& j, const char* key, std::optional<T>& out, const std::string& path) {
  const auto it = j.find(key);
  if (it == j.end()) return;  // an optional member may be absent
  T value;
  read(*it, value, field_path(path, key));
  out = std::move(value);
}

// The JSON names of T's fields, in their order (listed once: read for every line of a library).
template <class T>
const std::vector<std::string>& field_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    const T value{};
    fields(value, [&](const char* key, const auto&) { out.push_back(key); });
    return out;
  }();
  return names;
}

template <class T>
std::enable_if_t<HasFields<T>::value> read(const json& j, T& out, const std::string& path) {
  if (!j.is_object()) malformed(path, "an object");
  check_known_fields(j, path, field_names<T>());
  fields(out, [&](const char* key, auto& member) { get(j, key, member, path); });
}

template <class T, std::size_t N>
void read(const json& j, std::array<T, N>& out, const std::string& path) {
  if (!j.is_array() || j.size() != N) malformed(path, "an array of " + std::to_string(N));
  for (std::size_t k = 0; k < N; ++k) read(j[k], out[k], index_path(path, k));
}
template <class T>
void read(const json& j, std::vector<T>& out, const std::string& path) {
  if (!j.is_array()) malformed(path, "an array");
  out.resize(j.size());
  for (std::size_t k = 0; k < out.size(); ++k) read(j[k], out[k], index_path(path, k));
}

void read(const json& j, Vec2& p, const std::string& path) {
  if (!j.is_array() || j.size() != 2) malformed(path, "a point [x, y]");
  std::array<double, 2> xy;
  read(j, xy, path);
  p = Vec2(xy[0], xy[1]);
}

void read(const json& j, NloptSummary& n, const std::string& path) {
  if (j == json{{"start", "global stage"}}) {
    n.local_run.reset();
    return;
  }
  NloptRun r;
  read(j, r, path);
  n.local_run = std::move(r);
}

// The details of a method, read from the result's own fields: none when it
// has none of them (answered before the method ran, refused, or a result
// written by hand).
template <class D>
MethodDetails read_method(const json& result) {
  const std::vector<std::string>& names = field_names<D>();
  if (std::none_of(names.begin(), names.end(), [&](const std::string& key) { return result.contains(key); }))
    return {};
  D d;
  fields(d, [&](const char* key, auto& member) { get(result, key, member, ""); });
  return d;
}

template <class D>
struct Tag {
  using type = D;
};

// f(Tag<D>{}) for the details type D of the method named `method`;
// `otherwise` for a name that is no method's.
template <class R, class F>
R for_method(const std::string& method, R otherwise, F&& f) {
  if (method == "heuristic") return f(Tag<HeuristicDetails>{});
  if (method == "optimize") return f(Tag<OptimizeDetails>{});
  if (method == "lp") return f(Tag<LpDetails>{});
  if (method == "global") return f(Tag<GlobalDetails>{});
  return otherwise;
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
  const auto method = result.is_object() ? result.find("method") : result.end();
  if (method == result.end() || !method->is_string()) return {};
  return for_method(method->get<std::string>(), MethodDetails{},
                    [&](auto tag) -> MethodDetails { return read_method<typename decltype(tag)::type>(result); });
}

const std::vector<std::string>& detail_fields(const std::string& method) {
  static const std::vector<std::string> none;
  return for_method<const std::vector<std::string>&>(method, none, [](auto tag) -> const std::vector<std::string>& {
    return field_names<typename decltype(tag)::type>();
  });
}

}  // namespace fcregions
