#pragma once
// fcregions' public API, in one include; these are the installed headers,
// and all of them are public (the library's machinery is internal, in the
// module folders under src/, and not installed; docs/architecture.md):
//   error.hpp      the exceptions (every one derives from fcregions::Error)
//   geometry.hpp   the plane's values: Vec2, Interval, simple polygons
//   problem.hpp    problems (load_problem, validate, problem_text) and the
//                  grasp model of their primitive wrenches
//   result.hpp     what solve returns: regions, status, quality, and what
//                  produced them per method (Method, MethodDetails)
//   closure.hpp    exact force-closure test of a grasp, LP certificate of a box
//   solve.hpp      solve(problem, method)
//   library.hpp    grasp libraries over every assignment of fingers to edges
//   tradeoff.hpp   the trade-off curve of min length against quality
//   figure.hpp     figures of results and of trade-off curves (SVG, PNG, PDF)
// docs/formats.md has the file formats, docs/theory.md and docs/quality.md
// the mathematics. No public header includes Eigen, nlohmann-json, GLPK or
// NLopt.

#include "fcregions/closure.hpp"
#include "fcregions/error.hpp"
#include "fcregions/figure.hpp"
#include "fcregions/geometry.hpp"
#include "fcregions/library.hpp"
#include "fcregions/problem.hpp"
#include "fcregions/result.hpp"
#include "fcregions/solve.hpp"
#include "fcregions/tradeoff.hpp"
