#pragma once
// The parts of fcregions._core, each bound by its own function into the
// module (PYBIND11_MODULE in _core.cpp calls them in this order: a type is
// bound before the functions that take or return it, so that their
// signatures name it).

#include <pybind11/pybind11.h>

namespace fcregions::python {

// fcregions.InputError, and the translation of the library's InputError to it.
void bind_errors(pybind11::module_& m);
// fcregions.Problem: problems and objects, their geometry and file format.
void bind_problems(pybind11::module_& m);
// fcregions.Result, solve() and the result file's text.
void bind_solve(pybind11::module_& m);
// The trade-off curve as the tradeoff file's text.
void bind_tradeoff(pybind11::module_& m);
// The exact test of grasps, one or many.
void bind_fc(pybind11::module_& m);
// Libraries: their runs, their ranked lines, the objects they are run on.
void bind_libraries(pybind11::module_& m);
// The query of an SQLite library (_query.cpp).
void bind_query(pybind11::module_& m);
// Every method on every problem, as `fcregions compare` (bind_compare.cpp).
void bind_compare(pybind11::module_& m);

}  // namespace fcregions::python
