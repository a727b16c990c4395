#pragma once
// Problems as JSON values (internal: the public API reads and writes files
// and their text, problem.hpp). The CLI, the Python module and the tests
// use these directly.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "fcregions/problem.hpp"

namespace fcregions {

// What reading a valid problem changed of it, for the front ends to say
// once (the CLI on stderr, Python as a fcregions.ClosedRingWarning).
struct ReadNotes {
  // A closed ring's repeated last vertex was dropped: why, in words
  // (the field is "polygon").
  std::optional<std::string> closed_ring;
};

// Reads and validates a problem. `default_name` is used when the value has
// no "name". Throws InputError naming the field (see load_problem). What it
// changed goes to `notes`, when given.
Problem parse_problem(const nlohmann::json& j, const std::string& default_name, ReadNotes* notes = nullptr);
// load_problem, with what it changed in `notes`.
Problem load_problem(const std::string& path, ReadNotes& notes);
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
