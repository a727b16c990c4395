#pragma once
// Results as JSON values (internal: the public API reads and writes result
// files and their text, result_io.hpp). The CLI, the Python module and the
// tests use these directly.

#include <nlohmann/json.hpp>

#include "fcregions/problem.hpp"
#include "fcregions/result.hpp"

namespace fcregions {

// The result as JSON: `status` and, unless found, `reason`; a refused result
// adds `refusal` {count, value, limit} (limits.hpp).
nlohmann::json to_json(const Result& result, const Problem& problem);

// A result's (or library line's) `status`. Throws InputError naming the field
// when it is not one.
Status parse_status(const nlohmann::json& j);

// Reads one result written for `problem`: its regions, and its method's
// details as far as they are well formed (method_details_io.hpp; what is
// missing or malformed is left out, never made up). Throws InputError naming
// the field when the regions do not fit the problem (wrong finger indices, a
// finger missing or repeated, an interval that is not an interval on the
// finger's edge).
Result parse_result(const nlohmann::json& j, const Problem& problem);

}  // namespace fcregions
