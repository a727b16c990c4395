#pragma once
// Running the fcregions command from a test: its exit status and output.

#include <filesystem>
#include <string>

namespace fcregions::test {

struct CliRun {
  int status = -1;
  std::string out, err;
};

// `fcregions ARGS` with no standard input (so stderr is not a terminal).
CliRun run_cli(const std::string& args);

// A fresh, empty directory for this test process, under the temp directory.
std::filesystem::path scratch_dir(const std::string& name);

std::string slurp(const std::filesystem::path& path);

// problems/NAME in the source tree.
std::string shipped_problem(const std::string& name);

}  // namespace fcregions::test
