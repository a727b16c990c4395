// The exact test of grasps (fcregions.fc and fc_many): what `fcregions fc`
// tests, one grasp or an (M, N) array of them.

#include "bindings.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "base/number_text.hpp"
#include "base/tolerance.hpp"
#include "closure/closure_model.hpp"
#include "fcregions/closure.hpp"
#include "fcregions/geometry.hpp"
#include "fcregions/problem.hpp"
#include "fcregions/result.hpp"
#include "pipeline/size_limits.hpp"
#include "shared.hpp"

namespace py = pybind11;

namespace fcregions::python {
namespace {

// What `fcregions fc` tests: the fast exact test, for problems within its
// size limit (the dependent sets it holds).
ClosureModel closure_of(const Problem& problem) {
  require_fingers(problem);
  if (const std::optional<Refusal> why = size_limits::closure_refusal(problem)) throw InputError("fingers", why->reason);
  return ClosureModel(build_grasp_model(problem));
}

// The CLI's check of a position on finger i's edge: within tol::kClip of
// the edge's length it is clipped onto it. `name` names the grasp (its row).
double position(const Problem& problem, std::size_t finger, double s, const std::function<std::string()>& name) {
  const double length = problem.polygon.edge(problem.fingers[finger].edge).length;
  const double slack = tol::kClip * length;
  if (std::isfinite(s) && s >= -slack && s <= length + slack) return std::clamp(s, 0.0, length);
  const std::string field = name() + "[" + std::to_string(finger) + "]";
  if (!std::isfinite(s)) throw InputError(field, exact_number(s) + " is not a number");
  throw InputError(field, exact_number(s) + " is off the edge, whose length is " + exact_number(length));
}

// Verdict (0 not FC, 1 critical, 2 FC) and margin (NaN when the forces do
// not span the plane) of the grasp s[0 .. N-1].
std::pair<std::int8_t, double> test_row(const Problem& problem, const ClosureModel& closure, const double* s,
                                        const std::function<std::string()>& name) {
  std::vector<Interval> point;
  for (std::size_t i = 0; i < problem.fingers.size(); ++i) {
    const double x = position(problem, i, s[i], name);
    point.push_back({x, x});
  }
  const ClosureVerdict v = closure.certify(point);
  const std::int8_t code = v.closure == Closure::fc ? 2 : v.closure == Closure::critical ? 1 : 0;
  return {code, v.margin.value_or(std::nan(""))};
}

using Positions = py::array_t<double, py::array::c_style | py::array::forcecast>;

std::string shape_of(const Positions& a) {
  std::string text = "(";
  for (py::ssize_t k = 0; k < a.ndim(); ++k) text += (k ? ", " : "") + std::to_string(a.shape(k));
  return text + (a.ndim() == 1 ? ",)" : ")");
}

std::pair<std::int8_t, double> fc_one(const ProblemPtr& problem, const Positions& s) {
  const std::size_t n = problem->fingers.size();
  if (s.ndim() != 1 || static_cast<std::size_t>(s.shape(0)) != n)
    throw InputError("s", "must hold one arc length per finger (" + std::to_string(n) + "), got shape " + shape_of(s));
  py::gil_scoped_release release;
  return test_row(*problem, closure_of(*problem), s.data(), [] { return std::string("s"); });
}

std::pair<py::array_t<std::int8_t>, py::array_t<double>> fc_many(const ProblemPtr& problem, const Positions& S) {
  const std::size_t n = problem->fingers.size();
  if (S.ndim() != 2 || static_cast<std::size_t>(S.shape(1)) != n)
    throw InputError("S",
                     "must be an (M, N) array with N = " + std::to_string(n) + " fingers, got shape " + shape_of(S));
  const py::ssize_t rows = S.shape(0);
  py::array_t<std::int8_t> verdicts(rows);
  py::array_t<double> margins(rows);
  std::int8_t* verdict = verdicts.mutable_data();
  double* margin = margins.mutable_data();
  {
    py::gil_scoped_release release;
    const ClosureModel closure = closure_of(*problem);
    for (py::ssize_t r = 0; r < rows; ++r)
      std::tie(verdict[r], margin[r]) = test_row(*problem, closure, S.data() + r * static_cast<py::ssize_t>(n),
                                                 [r] { return "S[" + std::to_string(r) + "]"; });
  }
  return {verdicts, margins};
}

}  // namespace

void bind_fc(py::module_& m) {
  m.def("fc", &fc_one, py::arg("problem"), py::arg("s"));
  m.def("fc_many", &fc_many, py::arg("problem"), py::arg("S"));
}

}  // namespace fcregions::python
