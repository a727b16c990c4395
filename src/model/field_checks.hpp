#pragma once
// The checks shared by validate() (problem.cpp) and the JSON reader
// (problem_json.cpp): a field's path as InputError names it, and the
// messages both give for the same fault.

#include <cstddef>
#include <string>

#include "fcregions/problem.hpp"

namespace fcregions {

// The path of element i of the field at `path`: "polygon[3]".
std::string index_path(const std::string& path, std::size_t i);

// Throws InputError(path) when x (each coordinate of v, named path[0] and
// path[1]) is not finite.
void require_finite(double x, const std::string& path);
void require_finite(const Vec2& v, const std::string& path);

// The message for an edge index that the polygon does not have.
std::string out_of_range(const std::string& edge, std::size_t edges);

}  // namespace fcregions
