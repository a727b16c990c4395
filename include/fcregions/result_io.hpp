#pragma once
// Result files (SPEC.md "Result file").

#include <nlohmann/json.hpp>

#include "fcregions/problem.hpp"
#include "fcregions/result.hpp"

namespace fcregions {

nlohmann::json to_json(const Result& result, const Problem& problem);

// Reads the regions of a result file written for `problem`. Throws
// InputError naming the field when they do not fit the problem (wrong
// finger indices, a finger missing or repeated, an interval that is not an
// interval on the finger's edge).
Result parse_result(const nlohmann::json& j, const Problem& problem);

}  // namespace fcregions
