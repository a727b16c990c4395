#include "fcregions/problem.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "base/number_text.hpp"
#include "geometry/kinematics.hpp"
#include "model/face.hpp"
#include "model/field_checks.hpp"

namespace fcregions {
namespace {

// The value checks of validate(), each naming its field. validate() runs on
// every solve(), so a field's path is a function that makes it, called only
// for the value that fails (made for every vertex's coordinates and every
// finger, the paths were 3 us of a 25 us solve at 12 fingers).
template <class Path>
void require_finite_at(double x, const Path& path) {
  if (!std::isfinite(x)) require_finite(x, path());
}

template <class Path>
void require_finite_at(const Vec2& v, const Path& path) {
  if (!std::isfinite(v.x()) || !std::isfinite(v.y())) require_finite(v, path());
}

template <class Path>
void require_non_negative(double x, const Path& path) {
  require_finite_at(x, path);
  if (x < 0) throw InputError(path(), "must be >= 0, got " + exact_number(x));
}

template <class Path>
void require_friction(double mu, const Path& path) {
  require_non_negative(mu, path);
  if (mu > kMaxFriction)
    throw InputError(path(), "is " + exact_number(mu) + "; at most " + exact_number(kMaxFriction) +
                                 " is accepted (physical coefficients are below about 10, and above the maximum "
                                 "the friction cones are too close to half-planes for accurate lengths)");
}

// The path of a field, as a Path: `path` and then `field`.
template <class Path>
auto then(const Path& path, const char* field) {
  return [&path, field] { return path() + field; };
}

inline auto named(const char* field) {
  return [field] { return std::string(field); };
}

template <class Path>
void validate_distance(const DistanceLimit& d, std::size_t fingers, const Path& path) {
  if (d.i >= fingers || d.j >= fingers) {
    const bool first = d.i >= fingers;
    throw InputError(index_path(path() + ".fingers", first ? 0 : 1),
                     std::to_string(first ? d.i : d.j) + " is out of range (the problem has " +
                         std::to_string(fingers) + " fingers)");
  }
  if (d.i == d.j) throw InputError(path() + ".fingers", "must name two different fingers");
  if (!d.min && !d.max) throw InputError(path(), "needs a min or a max");
  if (d.min) require_non_negative(*d.min, then(path, ".min"));
  if (d.max) require_non_negative(*d.max, then(path, ".max"));
  if (d.min && d.max && *d.min > *d.max)
    throw InputError(path(), "min " + exact_number(*d.min) + " exceeds max " + exact_number(*d.max));
}

// A finger's edge, or its face [first, last]: indices in range, a chain that
// does not fold back; and its reach within the edge or face.
template <class Path>
void validate_place(const Finger& f, const Polygon& polygon, const Path& path) {
  const std::size_t n = polygon.size();
  if (f.face_last) {
    if (f.edge >= n) throw InputError(path() + ".face[0]", out_of_range(std::to_string(f.edge), n));
    if (*f.face_last >= n) throw InputError(path() + ".face[1]", out_of_range(std::to_string(*f.face_last), n));
    if (std::optional<std::string> why = face_shape_error(polygon, f.edge, *f.face_last))
      throw InputError(path() + ".face",
                       "[" + std::to_string(f.edge) + ", " + std::to_string(*f.face_last) + "] " + *why);
  } else if (f.edge >= n) {
    throw InputError(path() + ".edge", out_of_range(std::to_string(f.edge), n));
  }
  if (!f.reach) return;
  const double a = f.reach->lo, b = f.reach->hi, length = face_of(polygon, f).length;
  require_finite_at(a, then(path, ".reach[0]"));
  require_finite_at(b, then(path, ".reach[1]"));
  const char* place = f.face_last ? "face" : "edge";
  if (a < 0 || b > length)
    throw InputError(path() + ".reach", "[" + exact_number(a) + ", " + exact_number(b) + "] leaves the " + place +
                                            ", whose length is " + exact_number(length));
  if (!(a < b))
    throw InputError(path() + ".reach", "[" + exact_number(a) + ", " + exact_number(b) + "] is empty (need a < b)");
}

}  // namespace

bool Problem::has_faces() const {
  return std::any_of(fingers.begin(), fingers.end(), [](const Finger& f) { return f.face_last && *f.face_last != f.edge; });
}

std::optional<Interval> Problem::allowed(std::size_t i) const {
  const Finger& f = fingers[i];
  const Edge& e = polygon.edge(f.edge);
  Interval iv = f.reach.value_or(Interval{0.0, e.length});
  if (f.workspace) {
    const std::optional<Interval> chord = kinematics::disk_chord(e, f.workspace->center, f.workspace->radius);
    if (!chord) return std::nullopt;
    iv.lo = std::max(iv.lo, chord->lo);
    iv.hi = std::min(iv.hi, chord->hi);
  }
  if (iv.lo > iv.hi) return std::nullopt;
  return iv;
}

std::vector<Interval> Problem::allowed_pieces(std::size_t i) const {
  const Finger& f = fingers[i];
  const Edge& e = polygon.edge(f.edge);
  const Interval within = f.reach.value_or(Interval{0.0, e.length});
  if (!f.workspace) return {within};
  const Disk& w = *f.workspace;
  return kinematics::annulus_pieces(e, kinematics::Annulus{w.center, w.inner_radius, w.radius}, within);
}

double Problem::length_scale() const {
  double r = 0;
  for (const Vec2& v : polygon.vertices()) r = std::max(r, (v - center_of_mass).norm());
  return r;
}

void validate(const Problem& p) {
  const std::vector<Vec2>& vertices = p.polygon.vertices();
  if (vertices.size() > kMaxVertices)
    throw InputError("polygon", "has " + std::to_string(vertices.size()) + " vertices; at most " +
                                    std::to_string(kMaxVertices) + " are accepted");
  // Simple by construction: Polygon's constructor refuses anything else.
  for (std::size_t i = 0; i < vertices.size(); ++i)
    require_finite_at(vertices[i], [i] { return index_path("polygon", i); });
  require_finite_at(p.center_of_mass, named("center_of_mass"));
  require_friction(p.friction, named("friction"));
  for (const Vec2& v : vertices)
    if (!std::isfinite((v - p.center_of_mass).norm()))
      throw InputError("center_of_mass", "is too far from the polygon: distances overflow");
  if (p.fingers.empty()) throw InputError("fingers", "must list at least one finger");
  for (std::size_t i = 0; i < p.fingers.size(); ++i) {
    const Finger& f = p.fingers[i];
    const auto path = [i] { return index_path("fingers", i); };
    validate_place(f, p.polygon, path);
    if (f.workspace) {
      require_finite_at(f.workspace->center, then(path, ".workspace.center"));
      require_non_negative(f.workspace->radius, then(path, ".workspace.radius"));
      require_non_negative(f.workspace->inner_radius, then(path, ".workspace.inner_radius"));
      if (f.workspace->inner_radius > f.workspace->radius)
        throw InputError(path() + ".workspace.inner_radius", exact_number(f.workspace->inner_radius) +
                                                                 " exceeds the radius " +
                                                                 exact_number(f.workspace->radius));
    }
    if (f.friction) require_friction(*f.friction, then(path, ".friction"));
  }
  require_non_negative(p.min_gap, named("min_gap"));
  for (std::size_t k = 0; k < p.distances.size(); ++k)
    validate_distance(p.distances[k], p.fingers.size(), [k] { return index_path("distances", k); });
  if (p.torque_scale) {
    require_finite_at(*p.torque_scale, named("torque_scale"));
    if (!(*p.torque_scale > 0)) throw InputError("torque_scale", "must be > 0, got " + exact_number(*p.torque_scale));
  }
  if (p.min_quality) require_non_negative(*p.min_quality, named("min_quality"));
  if (p.meta && !nlohmann::json::accept(*p.meta)) throw InputError("meta", "must be JSON text");
}

}  // namespace fcregions
