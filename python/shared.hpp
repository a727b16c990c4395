#pragma once
// What the binding files (bind_*.cpp) share: problems and results as
// Python holds them, Python values as JSON and JSON as Python values, numpy
// arrays of vectors and rows, problems read from JSON, and GLPK's
// per-thread environment.
//
// JSON crosses the boundary as text: the library dumps it exactly as the CLI
// writes its files, and Python reads it with json.loads, so a Result's
// to_dict() equals the CLI's result file and a library line equals the CLI's
// line. The other way, Python objects (dicts, lists, numpy arrays) are
// converted to nlohmann::json and validated by the library's own loader, so
// bad input gets the CLI's message, field path included.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <algorithm>
#include <cstddef>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <tuple>
#include <vector>

#include "fcregions/error.hpp"
#include "fcregions/problem.hpp"
#include "fcregions/result.hpp"

namespace fcregions::python {

// Problems are immutable from Python (no setters), so one is shared by the
// results that answer it and by threads that solve it.
using ProblemPtr = std::shared_ptr<Problem>;

// A result with the problem it answers (its file names edges and points).
struct PyResult {
  Result result;
  ProblemPtr problem;
};

// Bad input found in a named file: "FILE: FIELD: message", as the CLI prints
// it (bind_errors.cpp raises it as an InputError with the field).
struct FileInputError {
  std::string file;
  InputError error;
};

// A file that is not there (its reader's message, the file first), where
// the reader throws no FileInputError: raised as FileNotFoundInputError.
// (A FileInputError with no field for a file that is not there is raised
// as one too.)
struct MissingFile {
  std::string file;
  std::string message;
};

// Nothing is at `file`, or it is a symbolic link to nothing (as open() says ENOENT).
bool missing_file(const std::string& file);

// --- Python objects to JSON and back ---------------------------------------------

// A Python value (None, bool, int, float, str, dict, list, tuple, numpy
// array or scalar) as JSON; throws TypeError for anything else.
nlohmann::json to_json_value(pybind11::handle h);

// The text of a JSON value, as the CLI writes it (invalid UTF-8 replaced).
std::string dump(const nlohmann::json& j, int indent = -1);

// A JSON value as Python's json.loads reads its text (a new object at each call).
pybind11::object loads(const nlohmann::json& j);

template <class T>
pybind11::array_t<T> vector_array(const std::vector<T>& values) {
  pybind11::array_t<T> a(static_cast<pybind11::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), a.mutable_data());
  return a;
}

// An (n, 2) array whose row k is row(k).
template <class Row>
pybind11::array_t<double> rows_array(std::size_t n, Row row) {
  pybind11::array_t<double> a({static_cast<pybind11::ssize_t>(n), pybind11::ssize_t{2}});
  auto out = a.mutable_unchecked<2>();
  for (std::size_t k = 0; k < n; ++k) std::tie(out(k, 0), out(k, 1)) = row(k);
  return a;
}

// --- problems -----------------------------------------------------------------

// A problem, or an object (a problem whose fingers are ignored, library.hpp).
enum class Kind { problem, object };

// Reads a problem or object. What reading changed (a closed ring's
// repeated vertex dropped) is said once as a fcregions.ClosedRingWarning,
// its text "FILE: polygon: ..." (`file` empty: "polygon: ...").
Problem parse(const nlohmann::json& j, const std::string& name, Kind kind, const std::string& file = "");

// Issues a fcregions.ClosedRingWarning (bind_errors.cpp) with this text;
// throws error_already_set when warnings are errors.
void warn_closed_ring(const std::string& message);

// Reads a problem or object file; an InputError becomes a FileInputError
// naming the file.
ProblemPtr load(const std::filesystem::path& path, Kind kind);

// A problem, or an object when it has no fingers, from the text of its JSON
// (what to_json writes: how problems and results pickle).
ProblemPtr problem_from_text(const std::string& text);

// Throws InputError unless the problem has fingers (an object has none).
void require_fingers(const Problem& p);

// --- GLPK's per-thread environment ------------------------------------------

// GLPK keeps its environment in thread-local storage, and a thread that used
// it must free it before it ends (library.hpp, "Threads"). Python threads end
// without telling anyone, so every thread that solves calls this first: it
// frees the environment when the thread exits.
void free_glpk_at_thread_exit();

}  // namespace fcregions::python
