#include "support/shipped_problems.hpp"

#include <algorithm>
#include <filesystem>

namespace fcregions::test {

std::vector<std::string> shipped_problem_files() {
  namespace fs = std::filesystem;
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(fs::path(FCREGIONS_SOURCE_DIR) / "problems"))
    if (entry.path().extension() == ".json") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace fcregions::test
