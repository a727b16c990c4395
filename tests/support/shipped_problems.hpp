#pragma once
// The problems shipped in problems/, for tests that loop over all of them.

#include <string>
#include <vector>

namespace fcregions::test {

// Paths of problems/*.json, sorted.
std::vector<std::string> shipped_problem_files();
// All of them at a case scale of 1 or more (random_problems.hpp); below,
// an evenly spread share of that size (at least one), the same ones every
// run: for loops that solve every problem with a costly method, which CI's
// sanitizer stage runs at a quarter of the cases.
std::vector<std::string> shipped_problem_share();

}  // namespace fcregions::test
