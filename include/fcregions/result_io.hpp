#pragma once
// Result files (README.md "Formats").

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "fcregions/problem.hpp"
#include "fcregions/result.hpp"

namespace fcregions {

// The result as JSON: `status` and, unless found, `reason`; a refused result
// adds `refusal` {count, value, limit} (limits.hpp).
nlohmann::json to_json(const Result& result, const Problem& problem);

// The text of a result file, as `solve --out` writes it: one result, or the
// array of several; nothing when any result failed its certificate (nothing
// uncertified is written).
std::optional<std::string> result_file_text(const std::vector<Result>& results, const Problem& problem);

// A result's (or library line's) `status`. Throws InputError naming the field
// when it is not one.
Status parse_status(const nlohmann::json& j);

// Reads the regions of a result file written for `problem`. Throws
// InputError naming the field when they do not fit the problem (wrong
// finger indices, a finger missing or repeated, an interval that is not an
// interval on the finger's edge).
Result parse_result(const nlohmann::json& j, const Problem& problem);

}  // namespace fcregions
