#pragma once
// The fcregions subcommands. Each returns the process exit status:
// 0 yes / success, 1 a valid question whose answer is no, 2 bad input.
// Bad input is thrown as FileError (or InputError for the command line) and
// turned into one line on stderr by main().

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "fcregions/problem.hpp"

namespace fcregions::cli {

// Bad input found in a named file.
struct FileError : std::runtime_error {
  FileError(const std::string& file, const InputError& e)
      : std::runtime_error(file + ": " + e.what()) {}
};

// Loads a file with `load`, tagging any InputError with the file name.
template <class F>
auto with_file(const std::string& file, F load) {
  try {
    return load(file);
  } catch (const InputError& e) {
    throw FileError(file, e);
  }
}

int run_fc(const std::string& problem_file, const std::vector<std::string>& positions);
int run_check(const std::string& problem_file, const std::string& result_file);
int run_solve(const std::string& problem_file, const std::string& method, const std::string& out_file,
              const std::string& svg_file);
int run_subspaces(const std::string& problem_file, bool json);

struct LibraryArgs {
  std::string object_file;
  std::size_t fingers = 0;
  std::optional<double> friction;
  std::string method = "global";
  std::string out;    // empty: JSON Lines on stdout
  unsigned jobs = 0;  // 0: one per core
  std::string shard = "1/1";
};
int run_library(const LibraryArgs& args);

}  // namespace fcregions::cli
