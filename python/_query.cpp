// fcregions._core.query_lines: fcregions.query, the query of an SQLite
// library (docs/library.md, "Queries"), done by the code the CLI's `query`
// runs (src/library/library_query.cpp).

#include "bindings.hpp"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "base/file_error.hpp"
#include "library/library_query.hpp"
#include "shared.hpp"

namespace py = pybind11;

namespace fcregions::python {
namespace {

// The matching lines (JSON text), best first, and what the query found
// wrong with the library as a whole (the warnings the CLI prints: a
// partial library), one sentence each.
std::pair<std::vector<std::string>, std::vector<std::string>> query_lines(
    const std::filesystem::path& library, const std::vector<std::size_t>& edges, std::optional<double> min_length,
    std::uint64_t top, std::optional<double> min_quality) {
  py::gil_scoped_release release;
  std::vector<std::string> lines;
  QueryAnswer answer;
  try {
    answer = query_library({library.string(), edges, min_length, top, min_quality},
                           [&](const QueryRow& row) { lines.push_back(row.line); });
  } catch (const FileError& e) {
    // The CLI's text: the file, then what is wrong with it (a FileError
    // keeps no field, so the InputError's field is "").
    if (missing_file(library.string())) throw MissingFile{library.string(), e.what()};
    throw InputError("", e.what());
  }
  return {lines, answer.warnings};
}

}  // namespace

void bind_query(py::module_& m) {
  m.def("query_lines", &query_lines, py::arg("library"), py::arg("edges"), py::arg("min_length"), py::arg("top"),
        py::arg("min_quality") = py::none(),
        "The lines of an SQLite or JSON Lines library that match, as JSON text, best\n"
        "first, and the library's partial-library warnings (see fcregions.query).\n"
        "Releases the GIL while it reads.");
}

}  // namespace fcregions::python
