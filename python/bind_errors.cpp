// fcregions.ClosedRingWarning: a closed ring's repeated vertex dropped;
// fcregions.InputError: bad input, a ValueError with the field path in
// `field`, raised for every InputError (and FileInputError) thrown below;
// fcregions.FileNotFoundInputError, an InputError and a FileNotFoundError,
// for a file that is not there;
// and the words of an unknown name, which the package's refusal of unknown
// keyword arguments shares with the files' of unknown fields.

#include "bindings.hpp"

#include <cerrno>
#include <cstring>
#include <exception>
#include <string>

#include <pybind11/eval.h>
#include <pybind11/stl.h>

#include <vector>

#include "base/nearest_name.hpp"
#include "fcregions/error.hpp"
#include "shared.hpp"

namespace py = pybind11;

namespace fcregions::python {
namespace {

// fcregions.InputError and fcregions.FileNotFoundInputError.
py::handle input_error_type;
py::handle file_not_found_type;
// fcregions.ClosedRingWarning.
py::handle closed_ring_warning_type;

void raise_input_error(const std::string& message, const std::string& field) {
  py::object error = input_error_type(message);
  error.attr("field") = field;
  PyErr_SetObject(input_error_type.ptr(), error.ptr());
}

// A file that is not there, in the CLI's words: an InputError and a
// FileNotFoundError, with the file's name and ENOENT as OSError has them.
void raise_file_not_found(const std::string& message, const std::string& file) {
  py::object error = file_not_found_type(message);
  error.attr("field") = "";
  error.attr("errno") = ENOENT;
  error.attr("strerror") = std::strerror(ENOENT);
  error.attr("filename") = file;
  PyErr_SetObject(file_not_found_type.ptr(), error.ptr());
}

// Both at once (what an OSError is and what an InputError is), its text the
// CLI's, not OSError's "[Errno 2] ...".
py::object file_not_found_class(py::handle input_error) {
  py::dict scope;
  scope["__builtins__"] = py::module_::import("builtins");
  scope["__name__"] = "fcregions";
  scope["InputError"] = input_error;
  py::exec(R"(
class FileNotFoundInputError(InputError, FileNotFoundError):
    """A file that is not there: an InputError (its text the CLI's, its field
    empty) and a FileNotFoundError (errno ENOENT, filename the file's)."""

    def __str__(self):
        return str(self.args[0]) if self.args else ""
)",
           scope);
  return scope["FileNotFoundInputError"];
}

}  // namespace

void warn_closed_ring(const std::string& message) {
  if (PyErr_WarnEx(closed_ring_warning_type.ptr(), message.c_str(), 1) != 0) throw py::error_already_set();
}

void bind_errors(py::module_& m) {
  // Never freed, as every Python object a module keeps for its lifetime (see loads()).
  auto* input_error = new py::exception<InputError>(m, "InputError", PyExc_ValueError);
  input_error->doc() =
      "Bad input (a ValueError). str(error) is the text the CLI prints after\n"
      "'error: ': the file, when read from one, the field path, what is wrong.\n"
      "error.field is the JSON path of the offending value, e.g. 'fingers[2].edge'.";
  input_error_type = *input_error;
  // Kept for the module's lifetime, as InputError is.
  file_not_found_type = file_not_found_class(*input_error).release();
  m.attr("FileNotFoundInputError") = file_not_found_type;
  // Kept for the module's lifetime, as InputError is.
  closed_ring_warning_type = PyErr_NewExceptionWithDoc(
      "fcregions.ClosedRingWarning",
      "A polygon given as a closed ring (its last vertex the first again, as\n"
      "shapely's exterior.coords and OpenCV's and scikit-image's contours\n"
      "are): the repeated vertex was dropped, nothing else changed. The\n"
      "message is the CLI's note without its 'note: '.",
      PyExc_UserWarning, nullptr);
  if (!closed_ring_warning_type) throw py::error_already_set();
  m.attr("ClosedRingWarning") = closed_ring_warning_type;
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const FileInputError& e) {
      if (std::string(e.error.field()).empty() && missing_file(e.file))
        raise_file_not_found(e.file + ": " + e.error.what(), e.file);
      else
        raise_input_error(e.file + ": " + e.error.what(), e.error.field());
    } catch (const MissingFile& e) {
      raise_file_not_found(e.message, e.file);
    } catch (const InputError& e) {
      raise_input_error(e.what(), e.field());
    }
  });
  m.def("unknown_name_message", &unknown_name_message, py::arg("word"), py::arg("names"), py::arg("what"),
        "'unknown WHAT', with ' (did you mean \"x\"?)' when some of the names is near the word.");
}

}  // namespace fcregions::python
