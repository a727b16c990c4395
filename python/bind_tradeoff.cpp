// The trade-off curve (docs/quality.md): fcregions.tradeoff() reads the
// text of the tradeoff file, as `fcregions tradeoff -o` writes it.

#include "bindings.hpp"

#include <pybind11/stl.h>

#include <optional>
#include <stdexcept>
#include <string>

#include "fcregions/result.hpp"
#include "fcregions/tradeoff.hpp"
#include "shared.hpp"

namespace py = pybind11;

namespace fcregions::python {
namespace {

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

}  // namespace

void bind_tradeoff(py::module_& m) {
  m.def("tradeoff_text", &tradeoff_file_text, py::arg("problem"), py::arg("method"), py::arg("points"));
}

}  // namespace fcregions::python
