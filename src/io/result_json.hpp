#pragma once
// Result files (docs/formats.md, "Result files") and results as JSON values.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "fcregions/problem.hpp"
#include "fcregions/result.hpp"

namespace fcregions {

// The result as JSON: `status` and, unless found, `reason`; a refused result
// adds `refusal` {count, value, limit} (pipeline/size_limits.hpp).
nlohmann::json to_json(const Result& result, const Problem& problem);

// A result's (or library line's) `status`. Throws InputError naming the field
// when it is not one.
Status parse_status(const nlohmann::json& j);

// Throws InputError naming the field (docs/formats.md) for the first field of
// the result `j` that no result has: at its top level (the common fields,
// its method's details and `extra`, a library line's own fields), in its
// regions, quality, bounds, threshold and refusal. The details' own objects
// are parse_details's to check.
void check_result_fields(const nlohmann::json& j, const std::vector<std::string>& extra);

// Reads one result written for `problem`: its regions, quality, bounds,
// threshold, refusal and its method's details (method_details_json.hpp).
// Throws InputError naming the field for an unknown field, a malformed one
// (a member of the details too), and when the regions do not fit the problem
// (wrong finger indices, a finger missing or repeated, an interval that is
// not an interval on the finger's edge).
Result parse_result(const nlohmann::json& j, const Problem& problem);

// The text of a result file, as `solve --out` writes it: one result, or the
// array of several; nothing when any result failed its certificate (nothing
// uncertified is written).
std::optional<std::string> result_file_text(const std::vector<Result>& results, const Problem& problem);

// The results of a result file written for `problem`, as `check` reads it:
// one result, or a non-empty array of them, each read by parse_result.
// Throws InputError naming the field as parse_result does ("[1].regions[0].s"
// in an array), and with an empty field for a file that cannot be read or is
// not JSON.
std::vector<Result> load_result_file(const std::string& path, const Problem& problem);
// The same from the file's text.
std::vector<Result> parse_result_file_text(const std::string& text, const Problem& problem);

}  // namespace fcregions
