#pragma once
// Running the fcregions command from a test: its exit status and output.

#include <filesystem>
#include <string>
#include <vector>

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

// The lines of `text`, the last one too when no newline ends it (a torn
// line of a library file).
std::vector<std::string> lines_of(const std::string& text);
// Only the lines a newline ends (a torn last line left out).
std::vector<std::string> complete_lines_of(const std::string& text);

// problems/NAME in the source tree.
std::string shipped_problem(const std::string& name);

}  // namespace fcregions::test
