#pragma once
// fcregions' public API, in one include: problems (problem.hpp, polygon.hpp),
// solving them (solve.hpp) and the results (result.hpp, result_io.hpp), the
// exact force-closure tests and the two certificates of a box (closure.hpp,
// fast_closure.hpp, with the wrench model, wrench.hpp, and the dependent
// sets, dependent_sets.hpp, affine.hpp), the Ferrari-Canny quality of a
// grasp and of a box (quality.hpp), grasp libraries (library.hpp),
// figures (figure.hpp) and the tolerances (tolerance.hpp). docs/formats.md
// has the file formats, docs/theory.md and docs/quality.md the mathematics.

#include "fcregions/closure.hpp"
#include "fcregions/fast_closure.hpp"
#include "fcregions/figure.hpp"
#include "fcregions/library.hpp"
#include "fcregions/problem.hpp"
#include "fcregions/quality.hpp"
#include "fcregions/result.hpp"
#include "fcregions/result_io.hpp"
#include "fcregions/solve.hpp"
#include "fcregions/tolerance.hpp"
