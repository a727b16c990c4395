// fcregions._core: the C++ library seen from Python (pybind11). Every call
// into the library is in this module, bound part by part by the functions of
// bindings.hpp (the bind_*.cpp files, _query.cpp), with what they share in
// shared.hpp (how JSON crosses the boundary); fcregions/__init__.py adds
// what is plain Python (paths, method "all", the enum of verdicts, plots).
//
// Everything that solves or tests grasps releases the GIL.

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "bindings.hpp"
#include "fcregions/result.hpp"

PYBIND11_MODULE(_core, m) {
  using namespace fcregions;
  m.doc() = "The fcregions C++ library (use the fcregions package, not this module).";
  m.attr("__version__") = FCREGIONS_VERSION;
  std::vector<std::string> methods;
  for (Method method : kAllMethods) methods.push_back(to_string(method));
  m.attr("METHODS") = methods;

  // Types before the functions that take or return them (bindings.hpp).
  python::bind_errors(m);
  python::bind_problems(m);
  python::bind_solve(m);
  python::bind_tradeoff(m);
  python::bind_fc(m);
  python::bind_libraries(m);
  python::bind_query(m);
  python::bind_compare(m);
}
