#pragma once
// Objects and library lines as JSON values (internal: the public API reads
// object files and writes line text, library.hpp). The CLI, the Python
// module and the tests use these directly.

#include <nlohmann/json.hpp>
#include <string>

#include "fcregions/library.hpp"
#include "model/problem_json.hpp"
#include "model/smooth_faces.hpp"

namespace fcregions {

// An object from its JSON value (see load_object).
// What it changed goes to `notes`, when given (model/problem_json.hpp).
Problem parse_object(nlohmann::json j, const std::string& default_name, ReadNotes* notes = nullptr);
// load_object, with what it changed in `notes`.
Problem load_object(const std::string& path, ReadNotes& notes);

// A library line as JSON (see library_line_text), written whatever the
// entry's certificate says: callers skip failed ones first.
nlohmann::json to_json(const LibraryEntry& entry, const Problem& object, Details details = Details::full);

// The min_quality a line was solved with: its `min_quality`, else (a line
// written before lines recorded it) its threshold's, else 0.
double line_min_quality(const nlohmann::json& line);

// Whether a line says `found` without `"certified": true`.
bool failed_certificate(const nlohmann::json& line);

// Throws InputError naming the field for a field of the line that no
// library line has (a result's, at every depth, and the line's own: edges,
// friction, pruned, details, min_quality), or a malformed method detail.
void check_line_fields(const nlohmann::json& line);

// The rank key of a line written by to_json; throws InputError naming the
// field when it is not one (an edge index no object has, kMaxVertices or
// more, included), or when a member the readers take (problem, method,
// details, pruned, quality.torque_scale) has another type than to_json
// writes.
// A line of library --faces has, for `edges`, `assigned_faces` (each
// finger's face [first, last], sorted by first edge: the key's `edges` are
// the first edges) and `max_turn`.
RankKey rank_key(const nlohmann::json& line);

// The name of the member that holds a line's assignment: "edges", or
// "assigned_faces" on a line of library --faces.
const char* assignment_field(const nlohmann::json& line);

// The faces of a line's assignment, one per finger, in its order: [e, e]
// for each of its `edges`, or its `assigned_faces`. For a line that
// rank_key accepts.
std::vector<FaceSpan> line_places(const nlohmann::json& line);

}  // namespace fcregions
