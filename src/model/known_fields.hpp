#pragma once
// Unknown fields are bad input (docs/formats.md): every reader of a file
// checks each JSON object it reads against the names it knows, so that a
// misspelt field is an error naming it, never a field silently ignored.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace fcregions {

// The path of member `key` of the value at `path`: "fingers[0].reach", or
// "reach" at the top ("").
std::string field_path(const std::string& path, const std::string& key);

// Throws InputError(field_path(path, key), "unknown field (did you mean
// ...?)") for the first member of `object` (in key order) whose key is
// among neither `known` nor `more`; does nothing when `object` is not an
// object (its reader says what it must be).
void check_known_fields(const nlohmann::json& object, const std::string& path, const std::vector<std::string>& known,
                        const std::vector<std::string>& more = {});

}  // namespace fcregions
