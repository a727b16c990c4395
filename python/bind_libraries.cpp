// Libraries (docs/library.md): the ranked lines of an object's library as
// `fcregions library` writes them, the check of its options, and the
// objects a library is run on.

#include "bindings.hpp"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "fcregions/library.hpp"
#include "fcregions/problem.hpp"
#include "fcregions/result.hpp"
#include "library/library_json.hpp"
#include "library/library_options.hpp"
#include "model/problem_json.hpp"
#include "shared.hpp"

namespace py = pybind11;

namespace fcregions::python {
namespace {

// A rule of library/library_options.hpp, the CLI's own: its message, after the argument's name.
void check(const std::string& field, const std::string& error) {
  if (!error.empty()) throw InputError(field, error);
}

// The options of a library run, checked as the CLI checks its own.
struct LibraryRun {
  LibraryOptions options;
  Shard shard;
};

// faces: library --faces DEG (the argument `faces`).
LibraryRun library_run(const Problem& object, std::size_t fingers, std::optional<double> friction,
                       const std::string& method, unsigned jobs, const std::string& shard,
                       std::optional<double> faces = std::nullopt) {
  LibraryRun run;
  if (faces) {
    check("faces", max_turn_error(*faces));
    run.options.faces = library_faces(object.polygon, *faces);
    run.options.max_turn = faces;
  }
  check("fingers", fingers_error(fingers, place_count(object, run.options), faces ? "faces" : "edges"));
  check("method", method_error(method));
  if (friction) check("friction", friction_error(*friction));
  check("shard", shard_error(shard));
  run.options.method = *method_from_string(method);
  run.options.friction = friction;
  run.options.jobs = jobs;
  run.shard = *shard_from_string(shard);
  return run;
}

// The ranked lines of the library of `object` (one JSON text each), as
// `fcregions library` writes them, and the assignments whose regions failed
// their certificate (a bug; the CLI writes no line for them either; with
// faces, their face numbers).
using LibraryLines = std::pair<std::vector<std::string>, std::vector<Assignment>>;

// min_quality, when given, overrides the object's (library --min-quality).
LibraryLines library_lines(const ProblemPtr& object_ptr, std::size_t fingers, std::optional<double> friction,
                           const std::string& method, unsigned jobs, const std::string& shard,
                           const std::string& details_name, std::optional<double> min_quality,
                           std::optional<double> faces) {
  check("details", details_error(details_name));
  if (min_quality) check("min_quality", min_quality_error(*min_quality));
  const std::optional<Details> details = details_from_string(details_name);
  Problem object = *object_ptr;
  if (min_quality) object.min_quality = min_quality;
  const LibraryRun run = library_run(object, fingers, friction, method, jobs, shard, faces);
  py::gil_scoped_release release;
  free_glpk_at_thread_exit();  // when the work runs on this thread (one job)
  const std::vector<Assignment> mine = shard_of(edge_assignments(place_count(object, run.options), fingers), run.shard);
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

void bind_libraries(py::module_& m) {
  m.def("assignment_count", &assignment_count, py::arg("edge_count"), py::arg("fingers"));
  m.def("library_lines", &library_lines, py::arg("object"), py::arg("fingers"), py::arg("friction"), py::arg("method"),
        py::arg("jobs"), py::arg("shard"), py::arg("details") = "full", py::arg("min_quality") = py::none(),
        py::arg("faces") = py::none());
  m.def("rank_lines", &rank_lines, py::arg("lines"));
  m.def(
      "check_library_options",
      [](const ProblemPtr& object, std::size_t fingers, std::optional<double> friction, const std::string& method,
         std::optional<double> faces) { library_run(*object, fingers, friction, method, 1, "1/1", faces); },
      py::arg("object"), py::arg("fingers"), py::arg("friction"), py::arg("method"), py::arg("faces") = py::none());
  m.def(
      "load_object", [](const std::filesystem::path& path) { return load(path, Kind::object); }, py::arg("path"));
  m.def(
      "object_from_dict",
      [](py::handle d, const std::string& name) {
        return std::make_shared<Problem>(parse(to_json_value(d), name, Kind::object));
      },
      py::arg("d"), py::arg("name") = "object");
}

}  // namespace fcregions::python
