#pragma once
// Result::details as JSON (internal: io/result_json.cpp, library.cpp, the Python
// module): the fields each method's details add to a result file
// (docs/formats.md "Details of each method"), and their reading back.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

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
// library line) names, read from its fields: none when it has none of the
// method's fields, or names no method. Throws InputError naming the member
// ("subspace.ranges", "bounding_sets[0].role") when one is malformed, has an
// unknown field, or is missing (a counter; or a required member of an
// object, as `choices.Y`). Fields that are not the method's are the
// caller's to check (detail_fields).
MethodDetails parse_details(const nlohmann::json& result);

// The names of the fields the details of `method` add to a result (none for
// a name that is no method's).
const std::vector<std::string>& detail_fields(const std::string& method);

}  // namespace fcregions
