#include "library/library_json.hpp"

#include <algorithm>

#include "io/method_details_json.hpp"
#include "io/result_json.hpp"
#include "model/problem_json.hpp"

namespace fcregions {

using nlohmann::json;

Problem parse_object(json j, const std::string& default_name, ReadNotes* notes) {
  if (!j.is_object()) throw InputError("", "the object must be a JSON object");
  // The loader wants at least one valid finger; the object's own are ignored.
  j["fingers"] = json::array({{{"edge", 0}}});
  Problem object = parse_problem(j, default_name, notes);
  object.fingers.clear();
  return object;
}

Problem load_object(const std::string& path) { return parse_object(read_json_file(path), file_stem(path)); }

Problem load_object(const std::string& path, ReadNotes& notes) {
  return parse_object(read_json_file(path), file_stem(path), &notes);
}

namespace {

// Whether a detail is a counter, kept by Details::summary: a number, string
// or boolean, or an object whose members all are.
bool is_counter(const json& value) {
  auto scalar = [](const json& v) { return v.is_number() || v.is_string() || v.is_boolean(); };
  return scalar(value) || (value.is_object() && std::all_of(value.begin(), value.end(), scalar));
}

}  // namespace

json to_json(const LibraryEntry& entry, const Problem& object, Details details) {
  Problem solved = assignment_problem(object, entry.edges, std::nullopt);
  if (!entry.faces.empty()) solved.fingers = entry.faces;
  json line = to_json(entry.result, solved);
  const json method_details = details_json(entry.result.details);
  if (details != Details::full) {
    for (auto it = method_details.begin(); it != method_details.end(); ++it)
      if (details == Details::none || !is_counter(it.value())) line.erase(it.key());
    // The quality's numbers stay, its arrays (the worst grasp, its direction) go.
    if (const auto quality = line.find("quality"); quality != line.end())
      *quality = {{"epsilon", quality->at("epsilon")}, {"torque_scale", quality->at("torque_scale")}};
    line["details"] = to_string(details);
  }
  if (const double q = object.min_quality.value_or(0.0); q > 0) line["min_quality"] = q;
  if (entry.faces.empty()) {
    line["edges"] = entry.edges;
  } else {
    json faces = json::array();
    for (const Finger& f : entry.faces) faces.push_back({f.edge, f.face_last.value_or(f.edge)});
    line["assigned_faces"] = faces;
    line["max_turn"] = entry.max_turn.value_or(0.0);
  }
  line["friction"] = entry.friction;
  line["pruned"] = entry.pruned;
  return line;
}

std::optional<std::string> library_line_text(const LibraryEntry& entry, const Problem& object, Details details) {
  if (entry.result.failed_certificate()) return std::nullopt;
  return to_json(entry, object, details).dump(-1, ' ', false, json::error_handler_t::replace);
}

double line_min_quality(const json& line) {
  if (const auto q = line.find("min_quality"); q != line.end() && q->is_number()) return q->get<double>();
  // Lines written before lines recorded it: a found line's threshold says it.
  if (const auto t = line.find("threshold"); t != line.end() && t->is_object() && t->contains("min_quality") &&
                                             t->at("min_quality").is_number())
    return t->at("min_quality").get<double>();
  return 0.0;
}

bool failed_certificate(const json& line) {
  const auto status = line.find("status"), certified = line.find("certified");
  return status != line.end() && *status == "found" && (certified == line.end() || *certified != true);
}

void check_line_fields(const json& line) {
  static const std::vector<std::string> line_fields = {"edges",   "assigned_faces", "max_turn",   "friction",
                                                       "pruned",  "details",        "min_quality"};
  check_result_fields(line, line_fields);
  parse_details(line);
}

namespace {

// The members the readers take beside the rank key (the run a line belongs
// to, the counts of a summary) have the types to_json gives them, when a
// line has them at all: else reading them would throw json's type_error,
// which no caller expects of a file.
void check_member_types(const json& line) {
  for (const char* key : {"problem", "method", "details"})
    if (const auto it = line.find(key); it != line.end() && !it->is_string()) throw InputError(key, "must be a string");
  if (const auto it = line.find("pruned"); it != line.end() && !it->is_boolean())
    throw InputError("pruned", "must be true or false");
  if (const auto quality = line.find("quality"); quality != line.end() && quality->is_object())
    if (const auto it = quality->find("torque_scale"); it != quality->end() && !it->is_number())
      throw InputError("quality.torque_scale", "must be a number");
}

}  // namespace

namespace {

// An edge index as a line holds it: no object has more edges than vertices,
// and the query counts edges as the largest index + 1, which must not wrap around.
std::size_t edge_index(const json& e, const char* field, const std::string& what) {
  if (!e.is_number_unsigned()) throw InputError(field, what);
  if (e.get<std::uint64_t>() >= kMaxVertices)
    throw InputError(field, e.dump() + " is not an edge index: an object has at most " + std::to_string(kMaxVertices) +
                                " edges");
  return e.get<std::size_t>();
}

// The first edges of a line's `assigned_faces`, each checked to be a face [first, last].
std::vector<std::size_t> face_firsts(const json& line) {
  const std::string what = "must be a non-empty array of faces [first, last]";
  const json& faces = line.at("assigned_faces");
  if (!faces.is_array() || faces.empty()) throw InputError("assigned_faces", what);
  std::vector<std::size_t> firsts;
  for (const json& f : faces) {
    if (!f.is_array() || f.size() != 2) throw InputError("assigned_faces", what);
    firsts.push_back(edge_index(f[0], "assigned_faces", what));
    edge_index(f[1], "assigned_faces", what);
  }
  const auto turn = line.find("max_turn");
  if (turn == line.end() || !turn->is_number() || !(*turn >= 0.0 && *turn <= 180.0))
    throw InputError("max_turn", "must be a number from 0 to 180 on a line with assigned_faces");
  return firsts;
}

}  // namespace

const char* assignment_field(const json& line) { return line.contains("assigned_faces") ? "assigned_faces" : "edges"; }

RankKey rank_key(const json& line) {
  if (!line.is_object()) throw InputError("", "must be a JSON object");
  check_member_types(line);
  const Status status = parse_status(line);
  const auto min_length = line.find("min_length");
  if (min_length == line.end() || !min_length->is_number()) throw InputError("min_length", "must be a number");
  RankKey key{status == Status::found && !failed_certificate(line), min_length->get<double>(), {}};
  const bool on_faces = line.contains("assigned_faces");
  if (on_faces && line.contains("edges"))
    throw InputError("edges", "a line has either edges or (library --faces) assigned_faces, not both");
  if (on_faces) {
    key.edges = face_firsts(line);
  } else {
    const auto edges = line.find("edges");
    const std::string what = "must be a non-empty array of edge indices";
    if (edges == line.end() || !edges->is_array() || edges->empty()) throw InputError("edges", what);
    for (const json& e : *edges) key.edges.push_back(edge_index(e, "edges", what));
  }
  if (!std::is_sorted(key.edges.begin(), key.edges.end())) throw InputError(assignment_field(line), "must be sorted");
  return key;
}

std::vector<FaceSpan> line_places(const json& line) {
  std::vector<FaceSpan> places;
  if (const auto faces = line.find("assigned_faces"); faces != line.end())
    for (const json& f : *faces) places.push_back({f[0].get<std::size_t>(), f[1].get<std::size_t>()});
  else
    for (const json& e : line.at("edges")) places.push_back({e.get<std::size_t>(), e.get<std::size_t>()});
  return places;
}

}  // namespace fcregions
