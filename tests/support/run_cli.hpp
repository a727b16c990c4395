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

// The source tree and this build's fcregions binary. Only tests/support is
// compiled with their paths (FCREGIONS_SOURCE_DIR, FCREGIONS_CLI): the test
// files do not depend on where the checkout lies, so a compiler cache
// reuses them across clones (CI builds each in a fresh one).
std::string source_dir();
std::string cli_path();

// problems/NAME in the source tree.
std::string shipped_problem(const std::string& name);

}  // namespace fcregions::test
