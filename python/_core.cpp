// fcregions._core: the C++ library seen from Python (pybind11). Every call
// into the library is in this file; fcregions/__init__.py adds what is plain
// Python (paths, method "all", the enum of verdicts, plots).
//
// JSON crosses the boundary as text: the library dumps it exactly as the CLI
// writes its files, and Python reads it with json.loads, so a Result's
// to_dict() equals the CLI's result file and a library line equals the CLI's
// line. The other way, Python objects (dicts, lists, numpy arrays) are
// converted to nlohmann::json and validated by the library's own loader, so
// bad input gets the CLI's message, field path included.
//
// Everything that solves or tests grasps releases the GIL.

#include <glpk.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "closure/closure_model.hpp"
#include "fcregions/library.hpp"
#include "library/library_json.hpp"
#include "fcregions/tradeoff.hpp"
#include "pipeline/size_limits.hpp"
#include "io/method_details_json.hpp"
#include "base/number_text.hpp"
#include "fcregions/problem.hpp"
#include "model/problem_json.hpp"
#include "io/result_json.hpp"
#include "fcregions/solve.hpp"
#include "base/tolerance.hpp"

namespace py = pybind11;
using nlohmann::json;

namespace fcregions {
namespace {

// Problems are immutable from Python (no setters), so one is shared by the
// results that answer it and by threads that solve it.
using ProblemPtr = std::shared_ptr<Problem>;

// --- errors ---------------------------------------------------------------

// Bad input found in a named file: "FILE: FIELD: message", as the CLI prints it.
struct FileInputError {
  std::string file;
  InputError error;
};

// fcregions.InputError, a ValueError with the field path in `field`.
py::handle input_error_type;

void raise_input_error(const std::string& message, const std::string& field) {
  py::object error = input_error_type(message);
  error.attr("field") = field;
  PyErr_SetObject(input_error_type.ptr(), error.ptr());
}

template <class F>
auto with_file(const std::filesystem::path& file, F load) {
  try {
    return load(file.string());
  } catch (const InputError& e) {
    throw FileInputError{file.string(), e};
  }
}

// --- GLPK's per-thread environment ------------------------------------------

// GLPK keeps its environment in thread-local storage, and a thread that used
// it must free it before it ends (library.hpp, "Threads"). Python threads end
// without telling anyone, so every thread that solves holds one of these: C++
// runs a thread_local's destructor when its thread exits.
struct GlpkEnvironment {
  GlpkEnvironment() = default;
  GlpkEnvironment(const GlpkEnvironment&) = delete;
  GlpkEnvironment& operator=(const GlpkEnvironment&) = delete;
  ~GlpkEnvironment() { glp_free_env(); }
};
void free_glpk_at_thread_exit() { thread_local const GlpkEnvironment environment; }

// --- Python objects to JSON ---------------------------------------------------

json to_json_value(py::handle h) {
  if (h.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(h)) return h.cast<bool>();
  if (py::isinstance<py::int_>(h)) {
    try {
      return h.cast<long long>();
    } catch (const py::cast_error&) {
      return h.cast<double>();  // beyond 64 bits: a number, as a JSON parser would read it
    }
  }
  if (py::isinstance<py::float_>(h)) return h.cast<double>();
  if (py::isinstance<py::str>(h)) return h.cast<std::string>();
  if (py::isinstance<py::dict>(h)) {
    json object = json::object();
    for (const auto& item : h.cast<py::dict>()) {
      if (!py::isinstance<py::str>(item.first))
        throw py::type_error("JSON object keys must be strings, got " + std::string(py::repr(item.first)));
      object[item.first.cast<std::string>()] = to_json_value(item.second);
    }
    return object;
  }
  if (py::isinstance<py::list>(h) || py::isinstance<py::tuple>(h)) {
    json array = json::array();
    for (py::handle x : h) array.push_back(to_json_value(x));
    return array;
  }
  if (py::hasattr(h, "tolist")) return to_json_value(h.attr("tolist")());  // numpy arrays and scalars
  throw py::type_error("cannot be read as JSON: " + std::string(py::repr(h)));
}

// The text of a JSON value, as the CLI writes it (invalid UTF-8 replaced).
std::string dump(const json& j, int indent = -1) { return j.dump(indent, ' ', false, json::error_handler_t::replace); }

py::object loads(const json& j) {
  // Never freed: a static py::object would be released after the interpreter.
  static const py::object* const json_loads = new py::object(py::module_::import("json").attr("loads"));
  return (*json_loads)(dump(j));
}

// --- problems -----------------------------------------------------------------

// A problem, or an object (a problem whose fingers are ignored, library.hpp).
enum class Kind { problem, object };

Problem parse(const json& j, const std::string& name, Kind kind) {
  return kind == Kind::problem ? parse_problem(j, name) : parse_object(j, name);
}

ProblemPtr load(const std::filesystem::path& path, Kind kind) {
  return std::make_shared<Problem>(with_file(
      path, [&](const std::string& file) { return parse(read_json_file(file), path.stem().string(), kind); }));
}

void require_fingers(const Problem& p) {
  if (p.fingers.empty()) throw InputError("fingers", "must list at least one finger");
}

template <class T>
py::array_t<T> vector_array(const std::vector<T>& values) {
  py::array_t<T> a(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), a.mutable_data());
  return a;
}

// An (n, 2) array whose row k is row(k).
template <class Row>
py::array_t<double> rows_array(std::size_t n, Row row) {
  py::array_t<double> a({static_cast<py::ssize_t>(n), py::ssize_t{2}});
  auto out = a.mutable_unchecked<2>();
  for (std::size_t k = 0; k < n; ++k) std::tie(out(k, 0), out(k, 1)) = row(k);
  return a;
}

// --- results ------------------------------------------------------------------

// A result with the problem it answers (its file names edges and points).
struct PyResult {
  Result result;
  ProblemPtr problem;
};

// A method of solve() (the Python solve() runs "all" itself).
Method method_named(const std::string& name) {
  const std::optional<Method> method = method_from_string(name);
  if (!method) throw InputError("method", "'" + name + "' is not one of heuristic, optimize, lp, global, all");
  return *method;
}

// min_quality, when given, overrides the problem's (solve --min-quality).
PyResult solve_problem(const ProblemPtr& problem, const std::string& method_name, std::optional<double> min_quality) {
  const Method method = method_named(method_name);
  require_fingers(*problem);
  Problem p = *problem;
  if (min_quality) p.min_quality = min_quality;
  py::gil_scoped_release release;
  free_glpk_at_thread_exit();
  return PyResult{solve(p, method), problem};
}

// The trade-off curve as the tradeoff file's text (`fcregions tradeoff -o`).
std::string tradeoff_file_text(const ProblemPtr& problem, const std::string& method_name, long long points) {
  if (points < 2) throw InputError("points", "must be at least 2 (q = 0 and q_max), got " + std::to_string(points));
  const std::optional<Method> method = method_from_string(method_name);
  if (!method) throw InputError("method", "'" + method_name + "' is not one of heuristic, optimize, lp, global");
  require_fingers(*problem);
  std::optional<std::string> text;
  {
    py::gil_scoped_release release;
    free_glpk_at_thread_exit();
    text = tradeoff_text(tradeoff_curve(*problem, *method, static_cast<std::size_t>(points)), *problem);
  }
  if (!text) throw std::runtime_error("a result of the curve failed its certificate (a bug; please report it)");
  return *text;
}

// A Result property: the result file's field `name`, None when the file
// has none (to_json writes each optional field exactly when it is set).
auto file_field(const char* name) {
  return [name](const PyResult& r) -> py::object {
    const json j = to_json(r.result, *r.problem);
    const auto it = j.find(name);
    return it == j.end() ? py::none() : loads(*it);
  };
}

// For bench/bench_python.py: the wall time of each of `repeats` solve()
// calls made from C++, the baseline of the same call made from Python.
std::vector<double> time_solve(const ProblemPtr& problem, const std::string& method_name, std::size_t repeats) {
  const Method method = method_named(method_name);
  require_fingers(*problem);
  py::gil_scoped_release release;
  free_glpk_at_thread_exit();
  std::vector<double> seconds;
  for (std::size_t k = 0; k < repeats; ++k) {
    const auto start = std::chrono::steady_clock::now();
    solve(*problem, method);
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  return seconds;
}

// The text `solve --out` writes for results of one problem, or None when
// one of them failed its certificate (then nothing is written).
std::optional<std::string> result_file(const std::vector<const PyResult*>& results) {
  std::vector<Result> plain;
  for (const PyResult* r : results) plain.push_back(r->result);
  return result_file_text(plain, *results.at(0)->problem);
}

// --- exact test of grasps -----------------------------------------------------

// What `fcregions fc` tests: the fast exact test, for problems within its
// size limit (the dependent sets it holds).
ClosureModel closure_of(const Problem& problem) {
  require_fingers(problem);
  if (const std::optional<Refusal> why = size_limits::closure_refusal(problem)) throw InputError("fingers", why->reason);
  return ClosureModel(build_grasp_model(problem));
}

// The CLI's check of a position on finger i's edge: within tol::kClip of
// the edge's length it is clipped onto it. `name` names the grasp (its row).
double position(const Problem& problem, std::size_t finger, double s, const std::function<std::string()>& name) {
  const double length = problem.polygon.edge(problem.fingers[finger].edge).length;
  const double slack = tol::kClip * length;
  if (std::isfinite(s) && s >= -slack && s <= length + slack) return std::clamp(s, 0.0, length);
  const std::string field = name() + "[" + std::to_string(finger) + "]";
  if (!std::isfinite(s)) throw InputError(field, exact_number(s) + " is not a number");
  throw InputError(field, exact_number(s) + " is off the edge, whose length is " + exact_number(length));
}

// Verdict (0 not FC, 1 critical, 2 FC) and margin (NaN when the forces do
// not span the plane) of the grasp s[0 .. N-1].
std::pair<std::int8_t, double> test_row(const Problem& problem, const ClosureModel& closure, const double* s,
                                        const std::function<std::string()>& name) {
  std::vector<Interval> point;
  for (std::size_t i = 0; i < problem.fingers.size(); ++i) {
    const double x = position(problem, i, s[i], name);
    point.push_back({x, x});
  }
  const ClosureVerdict v = closure.certify(point);
  const std::int8_t code = v.closure == Closure::fc ? 2 : v.closure == Closure::critical ? 1 : 0;
  return {code, v.margin.value_or(std::nan(""))};
}

using Positions = py::array_t<double, py::array::c_style | py::array::forcecast>;

std::string shape_of(const Positions& a) {
  std::string text = "(";
  for (py::ssize_t k = 0; k < a.ndim(); ++k) text += (k ? ", " : "") + std::to_string(a.shape(k));
  return text + (a.ndim() == 1 ? ",)" : ")");
}

std::pair<std::int8_t, double> fc_one(const ProblemPtr& problem, const Positions& s) {
  const std::size_t n = problem->fingers.size();
  if (s.ndim() != 1 || static_cast<std::size_t>(s.shape(0)) != n)
    throw InputError("s", "must hold one arc length per finger (" + std::to_string(n) + "), got shape " + shape_of(s));
  py::gil_scoped_release release;
  return test_row(*problem, closure_of(*problem), s.data(), [] { return std::string("s"); });
}

std::pair<py::array_t<std::int8_t>, py::array_t<double>> fc_many(const ProblemPtr& problem, const Positions& S) {
  const std::size_t n = problem->fingers.size();
  if (S.ndim() != 2 || static_cast<std::size_t>(S.shape(1)) != n)
    throw InputError("S",
                     "must be an (M, N) array with N = " + std::to_string(n) + " fingers, got shape " + shape_of(S));
  const py::ssize_t rows = S.shape(0);
  py::array_t<std::int8_t> verdicts(rows);
  py::array_t<double> margins(rows);
  std::int8_t* verdict = verdicts.mutable_data();
  double* margin = margins.mutable_data();
  {
    py::gil_scoped_release release;
    const ClosureModel closure = closure_of(*problem);
    for (py::ssize_t r = 0; r < rows; ++r)
      std::tie(verdict[r], margin[r]) = test_row(*problem, closure, S.data() + r * static_cast<py::ssize_t>(n),
                                                 [r] { return "S[" + std::to_string(r) + "]"; });
  }
  return {verdicts, margins};
}

// --- libraries ----------------------------------------------------------------

// Enumerating more assignments would take more memory than a library run
// should; the same limit as the CLI's `library` (src/cli/cmd_library.cpp).
constexpr std::uint64_t kMaxAssignments = 10'000'000;

// The options of a library run, checked as the CLI checks its own.
struct LibraryRun {
  LibraryOptions options;
  Shard shard;
};

LibraryRun library_run(const Problem& object, std::size_t fingers, std::optional<double> friction,
                       const std::string& method, unsigned jobs, const std::string& shard) {
  if (fingers < 1) throw InputError("fingers", "must be at least 1");
  if (assignment_count(object.polygon.size(), fingers) > kMaxAssignments)
    throw InputError("fingers", std::to_string(fingers) + " fingers on " + std::to_string(object.polygon.size()) +
                                    " edges make more than " + std::to_string(kMaxAssignments) + " assignments");
  LibraryRun run;
  const std::optional<Method> m = method_from_string(method);
  if (!m) throw InputError("method", "'" + method + "' is not one of heuristic, optimize, lp, global");
  run.options.method = *m;
  if (friction && (!std::isfinite(*friction) || *friction < 0 || *friction > kMaxFriction))
    throw InputError("friction", "must be a number from 0 to " + std::to_string(static_cast<int>(kMaxFriction)) +
                                     " (the largest friction a problem accepts)");
  run.options.friction = friction;
  run.options.jobs = jobs;
  const std::optional<Shard> s = shard_from_string(shard);
  if (!s) throw InputError("shard", "'" + shard + "' is not I/K with 1 <= I <= K");
  run.shard = *s;
  return run;
}

// The ranked lines of the library of `object` (one JSON text each), as
// `fcregions library` writes them, and the assignments whose regions failed
// their certificate (a bug; the CLI writes no line for them either).
using LibraryLines = std::pair<std::vector<std::string>, std::vector<Assignment>>;

// min_quality, when given, overrides the object's (library --min-quality).
LibraryLines library_lines(const ProblemPtr& object_ptr, std::size_t fingers, std::optional<double> friction,
                           const std::string& method, unsigned jobs, const std::string& shard,
                           const std::string& details_name, std::optional<double> min_quality) {
  const std::optional<Details> details = details_from_string(details_name);
  if (!details) throw InputError("details", "'" + details_name + "' is not one of none, summary, full");
  if (min_quality && !(std::isfinite(*min_quality) && *min_quality >= 0))
    throw InputError("min_quality", "must be a finite number >= 0");
  Problem object = *object_ptr;
  if (min_quality) object.min_quality = min_quality;
  const LibraryRun run = library_run(object, fingers, friction, method, jobs, shard);
  py::gil_scoped_release release;
  free_glpk_at_thread_exit();  // when the work runs on this thread (one job)
  const std::vector<Assignment> mine = shard_of(edge_assignments(object.polygon.size(), fingers), run.shard);
  std::vector<std::string> lines;
  std::vector<Assignment> uncertified;
  for (const LibraryEntry& entry : solve_library(object, mine, run.options)) {
    if (entry.result.failed_certificate())
      uncertified.push_back(entry.edges);
    else
      lines.push_back(dump(to_json(entry, object, *details)));
  }
  return {lines, uncertified};
}

// Library lines from several runs (shards, chunks) in the library's rank order.
std::vector<std::string> rank_lines(std::vector<std::string> lines) {
  std::vector<std::pair<RankKey, std::size_t>> keys;
  for (std::size_t k = 0; k < lines.size(); ++k) keys.emplace_back(rank_key(parse_json_text(lines[k])), k);
  std::sort(keys.begin(), keys.end(), [](const auto& a, const auto& b) { return ranks_before(a.first, b.first); });
  std::vector<std::string> ranked;
  for (const auto& key : keys) ranked.push_back(std::move(lines[key.second]));
  return ranked;
}

}  // namespace
void bind_query(py::module_& m);  // python/_query.cpp
}  // namespace fcregions

PYBIND11_MODULE(_core, m) {
  using namespace fcregions;
  m.doc() = "The fcregions C++ library (use the fcregions package, not this module).";
  m.attr("__version__") = FCREGIONS_VERSION;
  std::vector<std::string> methods;
  for (Method method : kAllMethods) methods.push_back(to_string(method));
  m.attr("METHODS") = methods;

  // Never freed, as every Python object a module keeps for its lifetime (see loads()).
  auto* input_error = new py::exception<InputError>(m, "InputError", PyExc_ValueError);
  input_error->doc() =
      "Bad input (a ValueError). str(error) is the text the CLI prints after\n"
      "'error: ': the file, when read from one, the field path, what is wrong.\n"
      "error.field is the JSON path of the offending value, e.g. 'fingers[2].edge'.";
  input_error_type = *input_error;
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const FileInputError& e) {
      raise_input_error(e.file + ": " + e.error.what(), e.error.field());
    } catch (const InputError& e) {
      raise_input_error(e.what(), e.field());
    }
  });

  py::class_<Problem, std::shared_ptr<Problem>>(m, "Problem",
                                                R"(A polygon, its centre of mass, friction and fingers, validated.

Problem(vertices, *, fingers=None, friction=0.0, min_gap=0.0,
        center_of_mass=None, name="problem", distances=None, hand=None,
        min_quality=None, torque_scale=None)

vertices is an (n, 2) array of the polygon's vertices (either orientation;
edge k runs from vertex k to k + 1). fingers lists one entry per finger:
an edge index, or a dict with "edge" and optional "reach" [a, b],
"workspace" {"center": [x, y], "radius": r, "inner_radius": r0} and
"friction". Without fingers the problem is an object for library().
center_of_mass defaults to the area centroid. distances, hand,
min_quality and torque_scale are the problem file's fields of those names
(a list of {"fingers": [i, j], "min": d, "max": D}; {"fingers": [...],
"fingertip_radius": r}; numbers). Problems are immutable; bad input raises
InputError (a ValueError) naming the field.)")
      .def(py::init([](py::handle vertices, py::handle fingers, double friction, double min_gap,
                       py::handle center_of_mass, const std::string& name, py::handle distances, py::handle hand,
                       py::handle min_quality, py::handle torque_scale) {
             json j = {
                 {"name", name}, {"polygon", to_json_value(vertices)}, {"friction", friction}, {"min_gap", min_gap}};
             if (!center_of_mass.is_none()) j["center_of_mass"] = to_json_value(center_of_mass);
             const std::pair<const char*, py::handle> optional[] = {
                 {"distances", distances}, {"hand", hand}, {"min_quality", min_quality}, {"torque_scale", torque_scale}};
             for (const auto& [key, value] : optional)
               if (!value.is_none()) j[key] = to_json_value(value);
             json fs = json::array();
             if (!fingers.is_none())
               for (py::handle f : fingers)
                 fs.push_back(py::isinstance<py::dict>(f) ? to_json_value(f) : json{{"edge", to_json_value(f)}});
             j["fingers"] = fs;
             return std::make_shared<Problem>(parse(j, name, fs.empty() ? Kind::object : Kind::problem));
           }),
           py::arg("vertices"), py::kw_only(), py::arg("fingers") = py::none(), py::arg("friction") = 0.0,
           py::arg("min_gap") = 0.0, py::arg("center_of_mass") = py::none(), py::arg("name") = "problem",
           py::arg("distances") = py::none(), py::arg("hand") = py::none(), py::arg("min_quality") = py::none(),
           py::arg("torque_scale") = py::none())
      .def_static(
          "load", [](const std::filesystem::path& path) { return load(path, Kind::problem); }, py::arg("path"),
          "Reads a problem file, as `fcregions solve` does; errors name the file,\n"
          "then the field.")
      .def_static(
          "from_json",
          [](const std::string& text, const std::string& name) {
            return std::make_shared<Problem>(parse(parse_json_text(text), name, Kind::problem));
          },
          py::arg("text"), py::arg("name") = "problem",
          "Reads a problem from JSON text; `name` is used when it has none.")
      .def_static(
          "from_dict",
          [](py::handle d, const std::string& name) {
            return std::make_shared<Problem>(parse(to_json_value(d), name, Kind::problem));
          },
          py::arg("d"), py::arg("name") = "problem",
          "Reads a problem from a dict in the problem file format (lists or numpy\n"
          "arrays for points); `name` is used when it has none.")
      .def(
          "to_json", [](const Problem& p, std::optional<int> indent) { return dump(to_json(p), indent.value_or(-1)); },
          py::arg("indent") = py::none(), "The problem in the file format, as JSON text.")
      .def(
          "to_dict", [](const Problem& p) { return loads(to_json(p)); },
          "The problem in the file format, as a dict (a new one at each call).")
      .def_property_readonly("name", [](const Problem& p) { return p.name; })
      .def_property_readonly(
          "vertices",
          [](const Problem& p) {
            return rows_array(p.polygon.size(), [&](std::size_t k) {
              return std::pair(p.polygon.vertices()[k].x(), p.polygon.vertices()[k].y());
            });
          },
          "(n, 2) array of the polygon's vertices.")
      .def_property_readonly(
          "edge_lengths",
          [](const Problem& p) {
            std::vector<double> lengths;
            for (const Edge& e : p.polygon.edges()) lengths.push_back(e.length);
            return vector_array(lengths);
          },
          "(n,) array: the length of edge k (arc lengths on it run from 0 to it).")
      .def_property_readonly("center_of_mass",
                             [](const Problem& p) {
                               return vector_array(std::vector<double>{p.center_of_mass.x(), p.center_of_mass.y()});
                             })
      .def_property_readonly(
          "friction", [](const Problem& p) { return p.friction; },
          "The friction coefficient of fingers without their own.")
      .def_property_readonly("min_gap", [](const Problem& p) { return p.min_gap; })
      .def_property_readonly(
          "min_quality", [](const Problem& p) { return p.min_quality; },
          "The quality threshold of every grasp in the regions (docs/quality.md section 7), or None.")
      .def_property_readonly(
          "torque_scale", [](const Problem& p) { return p.torque_scale; },
          "The torque scale of the grasp quality (docs/quality.md), or None for the default, L.")
      .def_property_readonly(
          "distances",
          [](const Problem& p) {
            const json j = to_json(p);
            return j.contains("distances") ? loads(j.at("distances")) : py::list();
          },
          "The limits on the distance between two fingertips, as in the problem file: a list of\n"
          "{\"fingers\": [i, j], \"min\": d, \"max\": D} (either bound may be absent), a hand's\n"
          "fingertip radius expanded into them.")
      .def_property_readonly(
          "finger_edges",
          [](const Problem& p) {
            std::vector<std::int64_t> edges;
            for (const Finger& f : p.fingers) edges.push_back(static_cast<std::int64_t>(f.edge));
            return vector_array(edges);
          },
          "(N,) array: the edge of finger i.")
      .def_property_readonly("length_scale", &Problem::length_scale,
                             "L, the largest distance from the centre of mass to a vertex: the scale\n"
                             "of every length tolerance.")
      .def(
          "__len__", [](const Problem& p) { return p.fingers.size(); }, "The number of fingers.")
      .def("__repr__",
           [](const Problem& p) {
             return "<fcregions.Problem '" + p.name + "': " + std::to_string(p.polygon.size()) + " vertices, " +
                    std::to_string(p.fingers.size()) + " fingers>";
           })
      .def(py::pickle([](const Problem& p) { return dump(to_json(p)); },
                      [](const std::string& text) {
                        const json j = parse_json_text(text);
                        return std::make_shared<Problem>(
                            parse(j, j.value("name", "problem"), j["fingers"].empty() ? Kind::object : Kind::problem));
                      }));

  py::class_<PyResult>(m, "Result", R"(What solve() returns: one region per finger, and what produced it.

Its to_dict() is the CLI's result file (solve --out), to_json() its text.)")
      .def_property_readonly(
          "problem", [](const PyResult& r) { return r.result.problem; }, "The problem's name, as in the result file.")
      .def_property_readonly("method", [](const PyResult& r) { return r.result.method; })
      .def_property_readonly(
          "status", [](const PyResult& r) { return to_string(r.result.status); }, "'found', 'none' or 'refused'.")
      .def_property_readonly(
          "reason", [](const PyResult& r) { return r.result.reason; },
          "Why the status is 'none' or 'refused' (empty when found).")
      .def_property_readonly(
          "refusal",
          file_field("refusal"),
          "When the status is 'refused' (the problem is too large for the method,\n"
          "which did not run): {'count': ..., 'value': ..., 'limit': ...}, as in the\n"
          "result file; None otherwise.")
      .def_property_readonly(
          "quality",
          file_field("quality"),
          "When found: the worst Ferrari-Canny epsilon over the regions, the corner\n"
          "grasp and direction attaining it and the torque scale, {'epsilon': ...,\n"
          "'grasp': [...], 'direction': [...], 'torque_scale': ...} as in the result\n"
          "file (docs/quality.md); None otherwise.")
      .def_property_readonly(
          "bounds",
          file_field("bounds"),
          "For global and lp, when found on a problem with distance limits: the\n"
          "min length is a certified lower bound, {'lower': ..., 'upper': ...,\n"
          "'gap': ..., 'upper_is': 'proven' | 'relaxation'} as in the result file\n"
          "(docs/kinematics.md section 7); for global, when found with min_quality > 0,\n"
          "the proven bound of docs/quality.md section 7; None otherwise.")
      .def_property_readonly(
          "threshold",
          file_field("threshold"),
          "When found with min_quality > 0: {'min_quality': ..., 'regions': 'shrunk' |\n"
          "'improved' | 'optimal', 'cuts': ...} as in the result file\n"
          "(docs/quality.md section 7); None otherwise.")
      .def_property_readonly(
          "min_length", [](const PyResult& r) { return r.result.min_length(); },
          "The length of the shortest region (0 when none).")
      .def_property_readonly(
          "regions",
          [](const PyResult& r) {
            const std::vector<Region>& regions = r.result.regions;
            return rows_array(regions.size(),
                              [&](std::size_t k) { return std::pair(regions[k].s.lo, regions[k].s.hi); });
          },
          "(N, 2) array: row i is finger i's region [lo, hi] of arc length on its\n"
          "edge; (0, 2) when none.")
      .def_property_readonly(
          "edges",
          [](const PyResult& r) {
            std::vector<std::int64_t> edges;
            for (const Region& g : r.result.regions)
              edges.push_back(static_cast<std::int64_t>(r.problem->fingers[g.finger].edge));
            return vector_array(edges);
          },
          "(N,) array: the edge of each region.")
      .def_property_readonly(
          "certified", [](const PyResult& r) { return r.result.certified; },
          "Both exact certificates passed. A found result that is not certified is\n"
          "a bug (the CLI exits 3): please report it with the problem.")
      .def_property_readonly("seconds", [](const PyResult& r) { return r.result.seconds; })
      .def_property_readonly(
          "details", [](const PyResult& r) { return loads(details_json(r.result.details)); },
          "What the method reports about how it found the regions (subspace,\n"
          "choices, bounding sets, solver codes), as in the result file.")
      .def(
          "to_dict", [](const PyResult& r) { return loads(to_json(r.result, *r.problem)); },
          "The result file as a dict (a new one at each call).")
      .def(
          "to_json",
          [](const PyResult& r, std::optional<int> indent) {
            return dump(to_json(r.result, *r.problem), indent.value_or(-1));
          },
          py::arg("indent") = py::none(), "The result file as JSON text (solve --out writes indent=2).")
      .def("__repr__", [](const PyResult& r) {
        return "<fcregions.Result " + r.result.problem + " " + r.result.method + ": " + to_string(r.result.status) +
               (r.result.status == Status::found ? ", min length " + exact_number(r.result.min_length()) : "") + ">";
      });

  m.def("solve", &solve_problem, py::arg("problem"), py::arg("method"), py::arg("min_quality") = py::none());
  m.def("result_file_text", &result_file, py::arg("results"));
  m.def("tradeoff_text", &tradeoff_file_text, py::arg("problem"), py::arg("method"), py::arg("points"));
  m.def("_time_solve", &time_solve, py::arg("problem"), py::arg("method"), py::arg("repeats"));
  m.def("fc", &fc_one, py::arg("problem"), py::arg("s"));
  m.def("fc_many", &fc_many, py::arg("problem"), py::arg("S"));
  m.def("assignment_count", &assignment_count, py::arg("edge_count"), py::arg("fingers"));
  m.def("library_lines", &library_lines, py::arg("object"), py::arg("fingers"), py::arg("friction"), py::arg("method"),
        py::arg("jobs"), py::arg("shard"), py::arg("details") = "full", py::arg("min_quality") = py::none());
  m.def("rank_lines", &rank_lines, py::arg("lines"));
  m.def(
      "check_library_options",
      [](const ProblemPtr& object, std::size_t fingers, std::optional<double> friction, const std::string& method) {
        library_run(*object, fingers, friction, method, 1, "1/1");
      },
      py::arg("object"), py::arg("fingers"), py::arg("friction"), py::arg("method"));
  m.def(
      "load_object", [](const std::filesystem::path& path) { return load(path, Kind::object); }, py::arg("path"));
  m.def(
      "object_from_dict",
      [](py::handle d, const std::string& name) {
        return std::make_shared<Problem>(parse(to_json_value(d), name, Kind::object));
      },
      py::arg("d"), py::arg("name") = "object");
  bind_query(m);
}
