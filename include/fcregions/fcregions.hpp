#pragma once
// fcregions' public API, in one include; these are the installed headers,
// and all of them are public (the library's machinery is internal, under
// src/fcregions/, and not installed):
//   problem.hpp     problems: load_problem, validate, problem_text
//   polygon.hpp     simple polygons (with vec2.hpp, the plane's points)
//   solve.hpp       solve(problem, method) and the methods
//   result.hpp      what solve returns: regions, status, quality
//   method_details.hpp  what produced the regions, per method (Result::details)
//   result_io.hpp   result files: write their text, read them back
//   closure.hpp     exact force-closure test of a grasp, LP certificate of a box
//   fast_closure.hpp  the fast exact test and the two-corner certificate
//   wrench.hpp      the grasp model both tests take
//   quality.hpp     Ferrari-Canny quality of a grasp and of a box
//   library.hpp     grasp libraries over every assignment of fingers to edges
//   figure.hpp      figures of results (SVG, PNG, PDF)
//   tolerance.hpp   the tolerances every test uses
//   error.hpp       the exceptions (every one derives from fcregions::Error)
// docs/formats.md has the file formats, docs/theory.md and docs/quality.md
// the mathematics. No public header includes Eigen, nlohmann-json, GLPK or
// NLopt.

#include "fcregions/closure.hpp"
#include "fcregions/error.hpp"
#include "fcregions/fast_closure.hpp"
#include "fcregions/figure.hpp"
#include "fcregions/library.hpp"
#include "fcregions/method_details.hpp"
#include "fcregions/polygon.hpp"
#include "fcregions/problem.hpp"
#include "fcregions/quality.hpp"
#include "fcregions/result.hpp"
#include "fcregions/result_io.hpp"
#include "fcregions/solve.hpp"
#include "fcregions/tolerance.hpp"
#include "fcregions/tradeoff.hpp"
#include "fcregions/vec2.hpp"
#include "fcregions/wrench.hpp"
