#include "shared.hpp"

#include <glpk.h>

#include <string>
#include <system_error>

#include "library/library_json.hpp"
#include "model/problem_json.hpp"

namespace py = pybind11;
using nlohmann::json;

namespace fcregions::python {
namespace {

template <class F>
auto with_file(const std::filesystem::path& file, F load) {
  try {
    return load(file.string());
  } catch (const InputError& e) {
    throw FileInputError{file.string(), e};
  }
}

// Frees GLPK's environment of its thread: C++ runs a thread_local's
// destructor when its thread exits.
struct GlpkEnvironment {
  GlpkEnvironment() = default;
  GlpkEnvironment(const GlpkEnvironment&) = delete;
  GlpkEnvironment& operator=(const GlpkEnvironment&) = delete;
  ~GlpkEnvironment() { glp_free_env(); }
};

}  // namespace

json to_json_value(py::handle h) {
  if (h.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(h)) return h.cast<bool>();
  if (py::isinstance<py::int_>(h)) {
    // As a JSON parser reads the number's text: unsigned when not negative (what
    // the readers of counts and indices check for), a double beyond 64 bits.
    try {
      const long long value = h.cast<long long>();
      if (value < 0) return value;
      return static_cast<unsigned long long>(value);
    } catch (const py::cast_error&) {
    }
    try {
      return h.cast<unsigned long long>();
    } catch (const py::cast_error&) {
      return h.cast<double>();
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

std::string dump(const json& j, int indent) { return j.dump(indent, ' ', false, json::error_handler_t::replace); }

py::object loads(const json& j) {
  // Never freed: a static py::object would be released after the interpreter.
  static const py::object* const json_loads = new py::object(py::module_::import("json").attr("loads"));
  return (*json_loads)(dump(j));
}

Problem parse(const json& j, const std::string& name, Kind kind, const std::string& file) {
  ReadNotes notes;
  Problem p = kind == Kind::problem ? parse_problem(j, name, &notes) : parse_object(j, name, &notes);
  if (notes.closed_ring) warn_closed_ring((file.empty() ? "" : file + ": ") + "polygon: " + *notes.closed_ring);
  return p;
}

ProblemPtr load(const std::filesystem::path& path, Kind kind) {
  return std::make_shared<Problem>(with_file(
      path, [&](const std::string& file) { return parse(read_json_file(file), path.stem().string(), kind, file); }));
}

ProblemPtr problem_from_text(const std::string& text) {
  const json j = parse_json_text(text);
  const auto fingers = j.find("fingers");
  const bool object = fingers == j.end() || (fingers->is_array() && fingers->empty());
  return std::make_shared<Problem>(parse(j, j.value("name", "problem"), object ? Kind::object : Kind::problem));
}

bool missing_file(const std::string& file) {
  std::error_code error;
  return std::filesystem::status(file, error).type() == std::filesystem::file_type::not_found;
}

void require_fingers(const Problem& p) {
  if (p.fingers.empty()) throw InputError("fingers", "must list at least one finger");
}

void free_glpk_at_thread_exit() { thread_local const GlpkEnvironment environment; }

}  // namespace fcregions::python
