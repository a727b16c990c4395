#include "support/shipped_problems.hpp"
#include "support/run_cli.hpp"

#include <algorithm>
#include <filesystem>

#include "support/random_problems.hpp"

namespace fcregions::test {

std::vector<std::string> shipped_problem_files() {
  namespace fs = std::filesystem;
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(fs::path(source_dir()) / "problems"))
    if (entry.path().extension() == ".json") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<std::string> shipped_problem_share() {
  std::vector<std::string> files = shipped_problem_files();
  if (case_scale >= 1.0 || files.empty()) return files;
  const std::size_t count = std::max<std::size_t>(1, static_cast<std::size_t>(files.size() * case_scale));
  std::vector<std::string> share;
  for (std::size_t k = 0; k < count; ++k) share.push_back(files[k * files.size() / count]);
  return share;
}

}  // namespace fcregions::test
