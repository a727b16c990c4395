#pragma once
// Writing a command's output: "-" is standard output, in one write; a file
// is written whole through a unique temporary renamed into place
// (base/replace_file.hpp), so a failure leaves no half-written file behind.

#include <iostream>
#include <string>

#include "base/file_error.hpp"
#include "base/replace_file.hpp"

namespace fcregions::cli {

// Refuses, before any work, an output that is not "-" and could not be
// replaced (a device, a FIFO, a folder): FileError naming it.
inline void check_output(const std::string& path) {
  if (path != "-") check_replaceable(path);
}

// Writes `text` to standard output ("-") or whole to the file; throws
// FileError naming `path` when it cannot.
inline void write_output(const std::string& path, const std::string& text) {
  if (path != "-") return write_whole(path, text);
  if (!(std::cout << text << std::flush)) throw FileError(path, InputError("", "standard output cannot be written"));
}

}  // namespace fcregions::cli
