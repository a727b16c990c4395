#pragma once
// Result::details as JSON (internal: io/result_json.cpp, library.cpp, the Python
// module): the fields each method's details add to a result file
// (docs/formats.md "Details of each method"), and their reading back.

#include <nlohmann/json.hpp>

#include "fcregions/result.hpp"

namespace fcregions {

// The details' fields as one JSON object; {} for none.
nlohmann::json details_json(const MethodDetails& details);
nlohmann::json details_json(const SubspaceSummary& subspace);

// The details without their constructions (every optional field but lp's
// lp_failure): a method's counters, all it reports without regions; none
// for global, which reports nothing then.
MethodDetails counters_only(const MethodDetails& details);

// The details of the method that `result` (a result file's object, or a
// library line) names, read from its fields. A field that is missing or
// malformed is left out; without the method's counters (or, for global, any
// of its fields) or for an unknown method, the details are none.
MethodDetails parse_details(const nlohmann::json& result);

}  // namespace fcregions
