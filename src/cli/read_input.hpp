#pragma once
// Problem and object files as the commands read them: bad input tagged with
// the file (with_file), and what reading changed (a closed ring's repeated
// vertex dropped, model/problem_json.hpp) said once on stderr:
//   note: FILE: polygon: the last vertex (4) repeats vertex 0 (a closed ring): ...

#include <iostream>
#include <string>

#include "base/file_error.hpp"
#include "library/library_json.hpp"
#include "model/problem_json.hpp"

namespace fcregions::cli {

namespace detail {
template <class Load>
Problem read_noting(const std::string& file, Load load) {
  ReadNotes notes;
  Problem p = with_file(file, [&](const std::string& f) { return load(f, notes); });
  if (notes.closed_ring) std::cerr << "note: " << file << ": polygon: " << *notes.closed_ring << "\n";
  return p;
}
}  // namespace detail

inline Problem read_problem(const std::string& file) {
  return detail::read_noting(file, [](const std::string& f, ReadNotes& n) { return load_problem(f, n); });
}

inline Problem read_object(const std::string& file) {
  return detail::read_noting(file, [](const std::string& f, ReadNotes& n) { return load_object(f, n); });
}

}  // namespace fcregions::cli
