// fcregions.compare's core: every method on every problem, as `fcregions
// compare` runs them (src/report/comparison.hpp), its JSON and HTML texts
// made by the same code as the CLI's.

#include "bindings.hpp"

#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <vector>

#include "report/comparison.hpp"
#include "shared.hpp"

namespace py = pybind11;

namespace fcregions::python {
namespace {

struct CompareTexts {
  std::string json;
  std::optional<std::string> html;  // when asked for
  std::vector<std::string> uncertified;  // "problem: method" of each result that failed its certificate
};

// files[k] is the path problems[k] was read from ("" for one built in code).
CompareTexts compare_texts(const std::vector<ProblemPtr>& problems, const std::vector<std::string>& files, bool html) {
  if (files.size() != problems.size()) throw InputError("files", "one per problem");
  for (const ProblemPtr& p : problems) require_fingers(*p);
  std::vector<report::ProblemComparison> comparisons;
  {
    py::gil_scoped_release release;
    free_glpk_at_thread_exit();
    for (std::size_t k = 0; k < problems.size(); ++k) comparisons.push_back(report::compare_problem(*problems[k], files[k]));
  }
  CompareTexts texts;
  for (const report::ProblemComparison& c : comparisons)
    for (const Result& r : c.results)
      if (r.failed_certificate()) texts.uncertified.push_back(c.problem.name + ": " + r.method);
  if (!texts.uncertified.empty()) return texts;  // nothing uncertified is written, as the CLI's exit 3
  texts.json = report::comparison_json(comparisons);
  if (html) texts.html = report::comparison_html(comparisons);
  return texts;
}

}  // namespace

void bind_compare(py::module_& m) {
  m.def(
      "compare_texts",
      [](const std::vector<ProblemPtr>& problems, const std::vector<std::string>& files, bool html) {
        CompareTexts t = compare_texts(problems, files, html);
        return py::make_tuple(t.json, t.html ? py::object(py::str(*t.html)) : py::object(py::none()), t.uncertified);
      },
      py::arg("problems"), py::arg("files"), py::arg("html"),
      "(json, html or None, uncertified): fcregions compare's --json and --html texts");
}

}  // namespace fcregions::python
