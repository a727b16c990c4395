// fcregions.InputError: bad input, a ValueError with the field path in
// `field`, raised for every InputError (and FileInputError) thrown below;
// and the words of an unknown name, which the package's refusal of unknown
// keyword arguments shares with the files' of unknown fields.

#include "bindings.hpp"

#include <exception>
#include <string>

#include <pybind11/stl.h>

#include <vector>

#include "base/nearest_name.hpp"
#include "fcregions/error.hpp"
#include "shared.hpp"

namespace py = pybind11;

namespace fcregions::python {
namespace {

// fcregions.InputError.
py::handle input_error_type;

void raise_input_error(const std::string& message, const std::string& field) {
  py::object error = input_error_type(message);
  error.attr("field") = field;
  PyErr_SetObject(input_error_type.ptr(), error.ptr());
}

}  // namespace

void bind_errors(py::module_& m) {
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
  m.def("unknown_name_message", &unknown_name_message, py::arg("word"), py::arg("names"), py::arg("what"),
        "'unknown WHAT', with ' (did you mean \"x\"?)' when some of the names is near the word.");
}

}  // namespace fcregions::python
