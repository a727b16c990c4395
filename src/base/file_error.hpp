#pragma once
// Bad input found in a named file: what the front ends (the CLI, the Python
// module) and the library's stores throw, so that the one line printed
// names the file first ("FILE: field: message").

#include <stdexcept>
#include <string>

#include "fcregions/error.hpp"

namespace fcregions {

struct FileError : std::runtime_error {
  FileError(const std::string& file, const InputError& e) : std::runtime_error(file + ": " + e.what()) {}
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

}  // namespace fcregions
