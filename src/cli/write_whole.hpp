#pragma once
// Writing an output file whole: a temporary file renamed into place, so a
// failure leaves no half-written file behind.

#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

namespace fcregions::cli {

// Writes `text` to `path` through `path.tmp`; false (and nothing left
// behind) when it cannot be written. "-" is standard output, in one write.
inline bool write_whole(const std::string& path, const std::string& text) {
  if (path == "-") return static_cast<bool>(std::cout << text << std::flush);
  const std::string temporary = path + ".tmp";
  std::ofstream f(temporary);
  f << text;
  f.close();
  if (!f || std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    return false;
  }
  return true;
}

}  // namespace fcregions::cli
