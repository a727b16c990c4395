#pragma once
// `fcregions --version`: the project's version and the git commit it was
// built from, as CMake found them at configure time (cmake/GitCommit.cmake;
// "unknown" outside a git checkout, as in a build from a tarball).

#include <string>

namespace fcregions::cli {

// "fcregions 0.1.0 (commit 9dd516a1b2c3)".
std::string version_text();

}  // namespace fcregions::cli
