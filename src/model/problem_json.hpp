#pragma once
// Problems as JSON values (internal: the public API reads and writes files
// and their text, problem.hpp). The CLI, the Python module and the tests
// use these directly.

#include <nlohmann/json.hpp>
#include <string>

#include "fcregions/problem.hpp"

namespace fcregions {

// Reads and validates a problem. `default_name` is used when the value has
// no "name". Throws InputError naming the field (see load_problem).
Problem parse_problem(const nlohmann::json& j, const std::string& default_name);
// Reads a whole JSON file; throws InputError (empty field) when it cannot.
nlohmann::json read_json_file(const std::string& path);
// Parses JSON text; throws InputError (empty field) when it is not JSON, with
// read_json_file's message.
nlohmann::json parse_json_text(const std::string& text);

// The file's name without directory and extension: a problem's name when
// its file has none.
std::string file_stem(const std::string& path);

// The problem as JSON, in the format parse_problem reads.
nlohmann::json to_json(const Problem& p);

}  // namespace fcregions
