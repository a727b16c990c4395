// fcregions.Result and solve(): a problem solved by one method, the result
// as the CLI's result file, and the file's text for the results of one
// problem.

#include "bindings.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "base/number_text.hpp"
#include "fcregions/geometry.hpp"
#include "fcregions/result.hpp"
#include "fcregions/solve.hpp"
#include "io/method_details_json.hpp"
#include "io/result_json.hpp"
#include "model/face.hpp"
#include "model/problem_json.hpp"
#include "shared.hpp"

namespace py = pybind11;
using nlohmann::json;

namespace fcregions::python {
namespace {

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

// A result read back from its file's JSON for `problem` by the library's
// reader (what `check` reads); `certified` and `seconds`, which the reader
// leaves to whoever recomputes them, as recorded, and the regions' ends as
// written: the reader clips an end that is off its edge by at most the
// clipping tolerance onto it, and a solve can end a region an ulp past its
// edge, which a copy must keep.
PyResult result_from_json(const json& j, const ProblemPtr& problem) {
  require_fingers(*problem);
  Result r = parse_result(j, *problem);
  if (r.status == Status::found)
    for (const json& region : j.at("regions")) {
      const json& s = region.at("s");
      r.regions.at(region.at("finger").get<std::size_t>()).s = {s[0].get<double>(), s[1].get<double>()};
    }
  if (const auto certified = j.find("certified"); certified != j.end()) {
    if (!certified->is_boolean()) throw InputError("certified", "must be true or false");
    r.certified = certified->get<bool>();
  }
  if (const auto seconds = j.find("seconds"); seconds != j.end()) {
    if (!seconds->is_number()) throw InputError("seconds", "must be a number");
    r.seconds = seconds->get<double>();
  }
  return PyResult{std::move(r), problem};
}

// The result's own text and its problem's: what makes two results equal, and
// what a result pickles as.
std::pair<std::string, std::string> texts(const PyResult& r) {
  return {dump(to_json(r.result, *r.problem)), dump(to_json(*r.problem))};
}

std::string describe(const PyResult& r) {
  const Result& result = r.result;
  std::string text = "<fcregions.Result '" + result.problem + "' " + result.method + ": " + to_string(result.status);
  if (result.status == Status::found) {
    text += ", min length " + exact_number(result.min_length()) + ", " + std::to_string(result.regions.size()) +
            " regions" + (result.certified ? "" : ", NOT CERTIFIED");
  } else if (!result.reason.empty()) {
    text += " (" + result.reason + ")";
  }
  return text + ">";
}

using ResultClass = py::class_<PyResult>;

// What was found, or why nothing was: the result file's fields around the regions.
void add_outcome(ResultClass& result) {
  result
      .def_property_readonly(
          "problem", [](const PyResult& r) { return r.result.problem; }, "The problem's name, as in the result file.")
      .def_property_readonly(
          "solved", [](const PyResult& r) { return r.problem; },
          "The Problem this result answers (for a library line: the object with a\n"
          "finger on each of the line's edges, see line_result).")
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
          "The length of the shortest region (0 when none).");
}

// The regions, their certificates and how they were found.
void add_regions(ResultClass& result) {
  result
      .def_property_readonly(
          "regions",
          [](const PyResult& r) {
            const std::vector<Region>& regions = r.result.regions;
            return rows_array(regions.size(),
                              [&](std::size_t k) { return std::pair(regions[k].s.lo, regions[k].s.hi); });
          },
          "(N, 2) array: row i is finger i's region [lo, hi] of arc length on its\n"
          "edge (on a face, from the face's first vertex); (0, 2) when none.")
      .def_property_readonly(
          "edges",
          [](const PyResult& r) {
            std::vector<std::int64_t> edges;
            for (const Region& g : r.result.regions)
              edges.push_back(static_cast<std::int64_t>(r.problem->fingers[g.finger].edge));
            return vector_array(edges);
          },
          "(N,) array: the edge of each region (on a face, the face's first edge).")
      .def_property_readonly(
          "endpoints",
          [](const PyResult& r) {
            const auto n = static_cast<py::ssize_t>(r.result.regions.size());
            py::array_t<double> a({n, py::ssize_t{2}, py::ssize_t{2}});
            auto out = a.mutable_unchecked<3>();
            for (py::ssize_t k = 0; k < n; ++k) {
              const Region& g = r.result.regions[static_cast<std::size_t>(k)];
              // On a face, s is the face's arc length (an edge is a face of one edge).
              const Polygon& polygon = r.problem->polygon;
              const Face face = face_of(polygon, r.problem->fingers[g.finger]);
              const Vec2 ends[] = {face_point(polygon, face, g.s.lo), face_point(polygon, face, g.s.hi)};
              for (py::ssize_t end = 0; end < 2; ++end) {
                out(k, end, 0) = ends[end].x();
                out(k, end, 1) = ends[end].y();
              }
            }
            return a;
          },
          "(N, 2, 2) array: endpoints[i] is finger i's region as its two end points\n"
          "[[x, y] at lo, [x, y] at hi], the result file's `from` and `to`; (0, 2, 2)\n"
          "when none.")
      .def_property_readonly(
          "certified", [](const PyResult& r) { return r.result.certified; },
          "Both exact certificates passed. A found result that is not certified is\n"
          "a bug (the CLI exits 3): please report it with the problem.")
      .def_property_readonly("seconds", [](const PyResult& r) { return r.result.seconds; })
      .def_property_readonly(
          "details", [](const PyResult& r) { return loads(details_json(r.result.details)); },
          "What the method reports about how it found the regions (subspace,\n"
          "choices, bounding sets, solver codes), as in the result file.");
}

// found or not, equality, hashing, pickling and copying.
void add_value(ResultClass& result) {
  const auto found = [](const PyResult& r) { return r.result.status == Status::found; };
  result
      .def_property_readonly("success", found, "Whether regions were found (status 'found').")
      .def("__bool__", found, "True when regions were found (status 'found').")
      .def_static(
          "from_dict",
          [](py::handle d, const ProblemPtr& problem) { return result_from_json(to_json_value(d), problem); },
          py::arg("d"), py::arg("problem"),
          "The result of a result file's dict (to_dict(), or json.load of a file\n"
          "written by solve --out for one method) for `problem`, read by the library's\n"
          "reader (as `fcregions check` reads it): Result.from_dict(r.to_dict(),\n"
          "problem) == r. `certified` and `seconds` are taken as recorded (check\n"
          "the regions with fc_many or the CLI's check). Raises InputError naming\n"
          "the field for a dict that is not such a result of this problem.")
      .def("__eq__",
           [](const PyResult& r, const py::object& other) -> py::object {
             if (!py::isinstance<PyResult>(other)) return py::reinterpret_borrow<py::object>(Py_NotImplemented);
             return py::bool_(texts(r) == texts(other.cast<const PyResult&>()));
           })
      .def("__hash__", [](const PyResult& r) { return py::hash(py::str(texts(r).first)); })
      .def(py::pickle([](const PyResult& r) { return py::make_tuple(texts(r).second, texts(r).first); },
                      [](const py::tuple& state) {
                        return result_from_json(parse_json_text(state[1].cast<std::string>()),
                                                problem_from_text(state[0].cast<std::string>()));
                      }));
}

void bind_result(py::module_& m) {
  ResultClass result(m, "Result", R"(What solve() returns: one region per finger, and what produced it.

Its to_dict() is the CLI's result file (solve --out), to_json() its text.)");
  add_outcome(result);
  add_regions(result);
  add_value(result);
  result
      .def(
          "to_dict", [](const PyResult& r) { return loads(to_json(r.result, *r.problem)); },
          "The result file as a dict (a new one at each call).")
      .def(
          "to_json",
          [](const PyResult& r, std::optional<int> indent) {
            return dump(to_json(r.result, *r.problem), indent.value_or(-1));
          },
          py::arg("indent") = py::none(), "The result file as JSON text (solve --out writes indent=2).")
      .def("__repr__", &describe);
}

}  // namespace

void bind_solve(py::module_& m) {
  bind_result(m);
  m.def("solve", &solve_problem, py::arg("problem"), py::arg("method"), py::arg("min_quality") = py::none());
  m.def("result_file_text", &result_file, py::arg("results"));
  m.def("_time_solve", &time_solve, py::arg("problem"), py::arg("method"), py::arg("repeats"));
}

}  // namespace fcregions::python
