#pragma once
// The problems shipped in problems/, for tests that loop over all of them.

#include <string>
#include <vector>

namespace fcregions::test {

// Paths of problems/*.json, sorted.
std::vector<std::string> shipped_problem_files();

}  // namespace fcregions::test
