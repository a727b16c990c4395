#include "version.hpp"

// Defined for this file only (CMakeLists.txt), so that a new commit
// recompiles nothing else.
#ifndef FCREGIONS_VERSION
#error "FCREGIONS_VERSION is set by CMakeLists.txt"
#endif
#ifndef FCREGIONS_GIT_COMMIT
#error "FCREGIONS_GIT_COMMIT is set by CMakeLists.txt"
#endif

namespace fcregions::cli {

std::string version_text() {
  return std::string("fcregions ") + FCREGIONS_VERSION + " (commit " + FCREGIONS_GIT_COMMIT + ")";
}

}  // namespace fcregions::cli
