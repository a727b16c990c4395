// fcregions.Problem: a polygon, its centre of mass, friction and fingers,
// read and validated by the library's own loader, and its geometry as numpy
// arrays.

#include "bindings.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "fcregions/geometry.hpp"
#include "fcregions/problem.hpp"
#include "model/problem_json.hpp"
#include "shared.hpp"

namespace py = pybind11;
using nlohmann::json;

namespace fcregions::python {
namespace {

using ProblemClass = py::class_<Problem, ProblemPtr>;

// The constructor and the readers of the file format, and the writers of it.
void add_file_format(ProblemClass& problem) {
  problem
      .def(py::init([](py::handle vertices, py::handle fingers, double friction, double min_gap,
                       py::handle center_of_mass, const std::string& name, py::handle distances, py::handle hand,
                       py::handle min_quality, py::handle torque_scale, py::handle meta) {
             json j = {
                 {"name", name}, {"polygon", to_json_value(vertices)}, {"friction", friction}, {"min_gap", min_gap}};
             const std::pair<const char*, py::handle> optional[] = {
                 {"center_of_mass", center_of_mass}, {"distances", distances},       {"hand", hand},
                 {"min_quality", min_quality},       {"torque_scale", torque_scale}, {"meta", meta}};
             for (const auto& [key, value] : optional)
               if (!value.is_none()) j[key] = to_json_value(value);
             // Fingers as in a file (edge indices or objects), from any iterable; none makes an object.
             const auto listed = [&] { return py::list(py::reinterpret_borrow<py::object>(fingers)); };
             j["fingers"] = fingers.is_none() ? json::array() : to_json_value(listed());
             const bool object = j["fingers"].is_array() && j["fingers"].empty();
             return std::make_shared<Problem>(parse(j, name, object ? Kind::object : Kind::problem));
           }),
           py::arg("vertices"), py::kw_only(), py::arg("fingers") = py::none(), py::arg("friction") = 0.0,
           py::arg("min_gap") = 0.0, py::arg("center_of_mass") = py::none(), py::arg("name") = "problem",
           py::arg("distances") = py::none(), py::arg("hand") = py::none(), py::arg("min_quality") = py::none(),
           py::arg("torque_scale") = py::none(), py::arg("meta") = py::none())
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
          "The problem in the file format, as a dict (a new one at each call).");
}

// What a problem holds, as numbers, lists and numpy arrays.
void add_properties(ProblemClass& problem) {
  problem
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
          "meta", [](const Problem& p) { return p.meta ? loads(json::parse(*p.meta)) : py::object(py::none()); },
          "The problem file's `meta`, the user's own data (any JSON value), carried\n"
          "through untouched; None when there is none.")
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
                             "of every length tolerance.");
}

}  // namespace

void bind_problems(py::module_& m) {
  ProblemClass problem(m, "Problem", R"(A polygon, its centre of mass, friction and fingers, validated.

Problem(vertices, *, fingers=None, friction=0.0, min_gap=0.0,
        center_of_mass=None, name="problem", distances=None, hand=None,
        min_quality=None, torque_scale=None, meta=None)

vertices is an (n, 2) array of the polygon's vertices (either orientation;
edge k runs from vertex k to k + 1). fingers lists one entry per finger,
as in a problem file: an edge index, or a dict with "edge" and optional
"reach" [a, b], "workspace" {"center": [x, y], "radius": r,
"inner_radius": r0} and "friction". Without fingers the problem is an
object for library(). center_of_mass defaults to the area centroid.
distances, hand, min_quality, torque_scale and meta are the problem file's
fields of those names (a list of {"fingers": [i, j], "min": d, "max": D};
{"fingers": [...], "fingertip_radius": r}; numbers; any JSON value, the
user's own, carried through untouched). Problems are immutable; bad input
raises InputError (a ValueError) naming the field, an unknown field
included, and an unknown keyword argument raises TypeError, the nearest
name suggested in both.)");
  add_file_format(problem);
  add_properties(problem);
  problem
      .def(
          "__len__", [](const Problem& p) { return p.fingers.size(); }, "The number of fingers.")
      .def("__repr__",
           [](const Problem& p) {
             return "<fcregions.Problem '" + p.name + "': " + std::to_string(p.polygon.size()) + " vertices, " +
                    std::to_string(p.fingers.size()) + " fingers>";
           })
      // Values: equal when their files are, pickled (and copied) as their JSON.
      .def("__eq__",
           [](const Problem& p, const py::object& other) -> py::object {
             if (!py::isinstance<Problem>(other)) return py::reinterpret_borrow<py::object>(Py_NotImplemented);
             return py::bool_(dump(to_json(p)) == dump(to_json(other.cast<const Problem&>())));
           })
      .def("__hash__", [](const Problem& p) { return py::hash(py::str(dump(to_json(p)))); })
      .def(py::pickle([](const Problem& p) { return dump(to_json(p)); }, &problem_from_text));
}

}  // namespace fcregions::python
