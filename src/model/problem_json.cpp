#include "model/problem_json.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>

#include "base/number_text.hpp"
#include "base/tolerance.hpp"
#include "model/face.hpp"
#include "model/field_checks.hpp"
#include "model/known_fields.hpp"

namespace fcregions {
namespace {

using nlohmann::json;

double number(const json& j, const std::string& path) {
  if (!j.is_number()) throw InputError(path, "must be a number, got " + std::string(j.type_name()));
  const double x = j.get<double>();
  require_finite(x, path);
  return x;
}

Vec2 point(const json& j, const std::string& path) {
  if (!j.is_array() || j.size() != 2)
    throw InputError(path, "must be a point [x, y]");
  return {number(j[0], index_path(path, 0)), number(j[1], index_path(path, 1))};
}

const json* optional_field(const json& obj, const char* key) {
  auto it = obj.find(key);
  return it == obj.end() || it->is_null() ? nullptr : &*it;
}

const json& required_field(const json& obj, const char* key, const std::string& path) {
  const json* j = optional_field(obj, key);
  if (!j) throw InputError(field_path(path, key), "is required");
  return *j;
}

std::string too_many_vertices(std::size_t n) {
  return "has " + std::to_string(n) + " vertices; at most " + std::to_string(kMaxVertices) + " are accepted";
}

// The vertices, unchecked beyond their type (validate() checks them). A
// closed ring, whose last vertex is the first again, loses that repeated
// vertex (in `notes`, when given, the sentence that says so). Equal means
// exactly equal: the rings of shapely, OpenCV and scikit-image, and an
// SVG path's closepath, repeat the first point by copying it, and a last
// vertex that is the first exactly was always refused (an edge of zero
// length), so no problem that was valid reads differently. A last vertex
// merely close to the first is a short edge of a simple polygon, valid
// as before: dropping it would move edge n-2's end and take edge n-1
// away, which no tolerance makes harmless to a finger placed on them.
std::vector<Vec2> vertices(const json& j, ReadNotes* notes) {
  if (!j.is_array()) throw InputError("polygon", "must be an array of points [x, y]");
  if (j.size() > kMaxVertices + 1)  // before reading them all (one more: a closed ring)
    throw InputError("polygon", too_many_vertices(j.size()));
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < j.size(); ++i) out.push_back(point(j[i], index_path("polygon", i)));
  if (out.size() > 1 && out.back() == out.front()) {
    out.pop_back();
    if (notes)
      notes->closed_ring = "the last vertex (" + std::to_string(out.size()) +
                           ") repeats vertex 0 (a closed ring): it is dropped, leaving " +
                           std::to_string(out.size()) + " vertices";
  }
  if (out.size() > kMaxVertices) throw InputError("polygon", too_many_vertices(out.size()));
  return out;
}


Interval reach(const json& j, const std::string& path) {
  if (!j.is_array() || j.size() != 2) throw InputError(path, "must be an interval [a, b]");
  return {number(j[0], index_path(path, 0)), number(j[1], index_path(path, 1))};
}

// An edge index, at `path`: "fingers[0]" for a plain-integer finger,
// "fingers[0].edge" in an object.
std::size_t edge_index(const json& e, const std::string& path, std::size_t edges) {
  if (!e.is_number_integer()) throw InputError(path, "must be an integer edge index");
  if ((!e.is_number_unsigned() && e.get<long long>() < 0) || e.get<unsigned long long>() >= edges)
    throw InputError(path, out_of_range(e.dump(), edges));  // before the edge is looked up
  return e.get<std::size_t>();
}

Disk workspace(const json& w, const std::string& path) {
  if (!w.is_object()) throw InputError(path, "must be an object {center, radius}");
  check_known_fields(w, path, {"center", "radius", "inner_radius"});
  Disk d{point(required_field(w, "center", path), field_path(path, "center")),
         number(required_field(w, "radius", path), field_path(path, "radius"))};
  if (const json* r = optional_field(w, "inner_radius")) d.inner_radius = number(*r, field_path(path, "inner_radius"));
  return d;
}

// A finger: an object {edge or face, reach, workspace, friction}, or its edge
// alone (`2` is `{"edge": 2}`).
Finger finger(const json& j, const std::string& path, std::size_t edges) {
  Finger f;
  if (j.is_number_integer()) {
    f.edge = edge_index(j, path, edges);
    return f;
  }
  if (!j.is_object()) throw InputError(path, "must be an object {edge, ...} or an edge index");
  check_known_fields(j, path, {"edge", "face", "reach", "workspace", "friction"});
  const json* face = optional_field(j, "face");
  if (face && optional_field(j, "edge"))
    throw InputError(field_path(path, "face"), "and `edge` are both given: a finger is on an edge or on a face");
  if (face) {
    const std::string fpath = field_path(path, "face");
    if (!face->is_array() || face->size() != 2) throw InputError(fpath, "must be a pair of edge indices [first, last]");
    f.edge = edge_index((*face)[0], index_path(fpath, 0), edges);
    const std::size_t last = edge_index((*face)[1], index_path(fpath, 1), edges);
    if (last != f.edge) f.face_last = last;  // a face of one edge is that edge
  } else {
    f.edge = edge_index(required_field(j, "edge", path), field_path(path, "edge"), edges);
  }
  if (const json* r = optional_field(j, "reach")) f.reach = reach(*r, field_path(path, "reach"));
  if (const json* w = optional_field(j, "workspace")) f.workspace = workspace(*w, field_path(path, "workspace"));
  if (const json* mu = optional_field(j, "friction")) f.friction = number(*mu, field_path(path, "friction"));
  return f;
}

std::size_t finger_index(const json& j, const std::string& path) {
  if (!j.is_number_integer() || (!j.is_number_unsigned() && j.get<long long>() < 0))
    throw InputError(path, "must be a finger index (an integer >= 0)");
  return j.get<std::size_t>();
}

DistanceLimit distance_limit(const json& j, const std::string& path) {
  if (!j.is_object()) throw InputError(path, "must be an object {fingers, min, max}");
  check_known_fields(j, path, {"fingers", "min", "max"});
  const std::string fpath = field_path(path, "fingers");
  const json& f = required_field(j, "fingers", path);
  if (!f.is_array() || f.size() != 2) throw InputError(fpath, "must be a pair of finger indices [i, j]");
  DistanceLimit d{finger_index(f[0], index_path(fpath, 0)), finger_index(f[1], index_path(fpath, 1)), {}, {}};
  if (const json* m = optional_field(j, "min")) d.min = number(*m, field_path(path, "min"));
  if (const json* m = optional_field(j, "max")) d.max = number(*m, field_path(path, "max"));
  return d;
}

// ---------------------------------------------------------------------------
// The `hand` block (docs/formats.md): a two-link chain per finger, which
// expands to the finger's workspace annulus, and a fingertip radius, which
// expands to a minimum distance between every pair of fingertips.

double positive(const json& j, const std::string& path) {
  const double x = number(j, path);
  if (!(x > 0)) throw InputError(path, "must be > 0, got " + exact_number(x));
  return x;
}

// The annulus a finger with links l1, l2 from `base` reaches:
// [|l1 - l2|, l1 + l2] about the base.
Disk chain_workspace(const json& j, const std::string& path) {
  if (!j.is_object()) throw InputError(path, "must be an object {base, links} or null");
  check_known_fields(j, path, {"base", "links"});
  const Vec2 base = point(required_field(j, "base", path), field_path(path, "base"));
  const std::string lpath = field_path(path, "links");
  const json& links = required_field(j, "links", path);
  if (!links.is_array() || links.size() != 2)
    throw InputError(lpath, "must be two link lengths [l1, l2] (a one-link finger reaches only a circle, which an "
                            "edge meets in at most two points)");
  const double l1 = positive(links[0], index_path(lpath, 0)), l2 = positive(links[1], index_path(lpath, 1));
  if (!std::isfinite(l1 + l2)) throw InputError(lpath, "l1 + l2 overflows");
  return Disk{base, l1 + l2, std::abs(l1 - l2)};
}

// Sets the workspace of every finger the hand lists (a null entry lists
// none); a finger with a workspace of its own too is bad input.
void expand_chains(const json& chains, std::vector<Finger>& fingers) {
  if (!chains.is_array()) throw InputError("hand.fingers", "must be an array with one entry per finger");
  if (chains.size() != fingers.size())
    throw InputError("hand.fingers", "has " + std::to_string(chains.size()) + " entries; the problem has " +
                                         std::to_string(fingers.size()) + " fingers");
  for (std::size_t i = 0; i < chains.size(); ++i) {
    if (chains[i].is_null()) continue;
    const Disk w = chain_workspace(chains[i], index_path("hand.fingers", i));
    if (fingers[i].workspace)
      throw InputError(index_path("fingers", i) + ".workspace",
                       "is given, and hand.fingers[" + std::to_string(i) + "] gives this finger's workspace too");
    fingers[i].workspace = w;
  }
}

// min 2r between every pair of fingertips of radius r: an explicit limit on
// the pair keeps the larger minimum; a pair without one gets its own.
void expand_fingertips(double r, std::size_t fingers, std::vector<DistanceLimit>& distances) {
  const double min = 2 * r;
  for (std::size_t i = 0; i < fingers; ++i)
    for (std::size_t j = i + 1; j < fingers; ++j) {
      bool listed = false;
      for (std::size_t k = 0; k < distances.size(); ++k) {
        DistanceLimit& d = distances[k];
        if (!((d.i == i && d.j == j) || (d.i == j && d.j == i))) continue;
        listed = true;
        if (d.max && *d.max < min)
          throw InputError("hand.fingertip_radius",
                           "gives fingers " + std::to_string(i) + " and " + std::to_string(j) + " a minimum distance " +
                               exact_number(min) + " above distances[" + std::to_string(k) + "].max " +
                               exact_number(*d.max));
        d.min = std::max(d.min.value_or(0.0), min);
      }
      if (!listed) distances.push_back({i, j, min, std::nullopt});
    }
}

void expand_hand(const json& j, std::vector<Finger>& fingers, std::vector<DistanceLimit>& distances) {
  if (!j.is_object()) throw InputError("hand", "must be an object {fingers, fingertip_radius}");
  check_known_fields(j, "hand", {"fingers", "fingertip_radius"});
  if (const json* chains = optional_field(j, "fingers")) expand_chains(*chains, fingers);
  if (const json* r = optional_field(j, "fingertip_radius"))
    expand_fingertips(positive(*r, "hand.fingertip_radius"), fingers.size(), distances);
}

// A reach that leaves its edge by rounding only (within tol::kClip of the
// edge's length) is cut onto it.
void clip_reach(Finger& f, const Polygon& polygon) {
  if (!f.reach || f.edge >= polygon.size()) return;
  const double length = face_of(polygon, f).length, slack = tol::kClip * length;
  if (f.reach->lo < 0 && f.reach->lo >= -slack) f.reach->lo = 0.0;
  if (f.reach->hi > length && f.reach->hi <= length + slack) f.reach->hi = length;
}

// The fields of a problem file. `note` and `expected` are conventions of
// shipped problems (free text, and the answers tests/test_problem_files.cpp
// checks), `meta` the user's own data: none of them is read here.
const std::vector<std::string> kProblemFields = {"name",         "polygon",     "center_of_mass", "friction",
                                                 "fingers",      "min_gap",     "torque_scale",   "min_quality",
                                                 "distances",    "hand",        "meta",           "note",
                                                 "expected"};

// Only the names of the `expected` block are checked (its values are the
// tests'), so that a misspelt method is not silently left unchecked.
void check_expected(const json& expected) {
  const std::vector<std::string> methods = {"heuristic", "optimize", "lp", "global"};
  std::vector<std::string> known = methods;
  known.insert(known.end(), {"status", "reason_mentions", "independent", "not_independent"});
  check_known_fields(expected, "expected", known);
  for (const std::string& m : methods)
    if (const json* optimum = expected.is_object() ? optional_field(expected, m.c_str()) : nullptr)
      check_known_fields(*optimum, "expected." + m, {"min_length"});
}

}  // namespace

Problem parse_problem(const json& j, const std::string& default_name, ReadNotes* notes) {
  if (!j.is_object()) throw InputError("", "the problem must be a JSON object");
  check_known_fields(j, "", kProblemFields);
  if (const json* e = optional_field(j, "expected")) check_expected(*e);
  std::string name = default_name;
  if (const json* n = optional_field(j, "name")) {
    if (!n->is_string()) throw InputError("name", "must be a string");
    name = n->get<std::string>();
  }
  Polygon poly(vertices(required_field(j, "polygon", ""), notes));  // throws InputError("polygon") when not simple
  Vec2 com = poly.centroid();
  if (const json* c = optional_field(j, "center_of_mass")) com = point(*c, "center_of_mass");
  double mu = 0;
  if (const json* f = optional_field(j, "friction")) mu = number(*f, "friction");
  const json& fs = required_field(j, "fingers", "");
  if (!fs.is_array()) throw InputError("fingers", "must be an array of fingers");
  std::vector<Finger> fingers;
  for (std::size_t i = 0; i < fs.size(); ++i) {
    fingers.push_back(finger(fs[i], index_path("fingers", i), poly.size()));
    clip_reach(fingers.back(), poly);
  }
  double gap = 0;
  if (const json* g = optional_field(j, "min_gap")) gap = number(*g, "min_gap");
  Problem p{std::move(name), std::move(poly), com, mu, std::move(fingers), gap, std::nullopt};
  if (const json* rho = optional_field(j, "torque_scale")) p.torque_scale = number(*rho, "torque_scale");
  if (const json* q = optional_field(j, "min_quality")) p.min_quality = number(*q, "min_quality");
  if (const json* ds = optional_field(j, "distances")) {
    if (!ds->is_array()) throw InputError("distances", "must be an array of distance limits");
    for (std::size_t k = 0; k < ds->size(); ++k)
      p.distances.push_back(distance_limit((*ds)[k], index_path("distances", k)));
  }
  if (const json* h = optional_field(j, "hand")) expand_hand(*h, p.fingers, p.distances);
  if (const json* m = optional_field(j, "meta")) p.meta = m->dump(-1, ' ', false, json::error_handler_t::replace);
  validate(p);
  return p;
}

namespace {

template <class Input>
json parse_json(Input&& in) {
  try {
    return json::parse(std::forward<Input>(in));
  } catch (const json::exception& e) {  // parse errors, and numbers out of a double's range
    throw InputError("", std::string("is not valid JSON: ") + e.what());
  } catch (const std::ios_base::failure&) {  // opened but unreadable: a directory, say
    throw InputError("", "cannot be read");
  }
}

}  // namespace

json read_json_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("", "cannot be read");
  return parse_json(in);
}

json parse_json_text(const std::string& text) { return parse_json(text); }

std::string file_stem(const std::string& path) {
  std::string stem = path.substr(path.find_last_of('/') + 1);
  return stem.substr(0, stem.find_last_of('.'));
}

Problem load_problem(const std::string& path) { return parse_problem(read_json_file(path), file_stem(path)); }

Problem load_problem(const std::string& path, ReadNotes& notes) {
  return parse_problem(read_json_file(path), file_stem(path), &notes);
}

Problem parse_problem_text(const std::string& text, const std::string& default_name) {
  return parse_problem(parse_json_text(text), default_name);
}

json to_json(const Problem& p) {
  json poly = json::array();
  for (const Vec2& v : p.polygon.vertices()) poly.push_back({v.x(), v.y()});
  json fingers = json::array();
  for (const Finger& f : p.fingers) {
    json jf = f.face_last && *f.face_last != f.edge ? json{{"face", {f.edge, *f.face_last}}} : json{{"edge", f.edge}};
    if (f.reach) jf["reach"] = {f.reach->lo, f.reach->hi};
    if (f.workspace)
      jf["workspace"] = {{"center", {f.workspace->center.x(), f.workspace->center.y()}},
                         {"radius", f.workspace->radius}};
    if (f.workspace && f.workspace->inner_radius > 0) jf["workspace"]["inner_radius"] = f.workspace->inner_radius;
    if (f.friction) jf["friction"] = *f.friction;
    fingers.push_back(jf);
  }
  json j = {{"name", p.name},
            {"polygon", poly},
            {"center_of_mass", {p.center_of_mass.x(), p.center_of_mass.y()}},
            {"friction", p.friction},
            {"fingers", fingers},
            {"min_gap", p.min_gap}};
  if (p.torque_scale) j["torque_scale"] = *p.torque_scale;
  if (p.min_quality) j["min_quality"] = *p.min_quality;
  if (p.meta) j["meta"] = json::parse(*p.meta);  // JSON text: validate() checks it
  for (const DistanceLimit& d : p.distances) {
    json jd = {{"fingers", {d.i, d.j}}};
    if (d.min) jd["min"] = *d.min;
    if (d.max) jd["max"] = *d.max;
    j["distances"].push_back(jd);
  }
  return j;
}

std::string problem_text(const Problem& p) {
  return to_json(p).dump(2, ' ', false, json::error_handler_t::replace) + "\n";  // a name need not be UTF-8
}

}  // namespace fcregions
