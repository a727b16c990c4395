#include "library/library_meta.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "base/replace_file.hpp"
#include "model/problem_json.hpp"

namespace fcregions {
namespace {

using nlohmann::json;

json finished_json(const Finished& f) {
  return {{"top", f.top},
          {"lines", f.tally.lines},
          {"pruned", f.tally.pruned},
          {"found", f.tally.found},
          {"refused", f.tally.refused}};
}

std::optional<Finished> finished_from(const json& j) {
  const char* keys[] = {"top", "lines", "pruned", "found", "refused"};
  if (!j.is_object() || j.size() != std::size(keys)) return std::nullopt;
  for (const char* key : keys)
    if (!j.contains(key) || !j[key].is_number_unsigned()) return std::nullopt;
  Finished f;
  f.top = j["top"];
  f.tally.lines = j["lines"];
  f.tally.pruned = j["pruned"];
  f.tally.found = j["found"];
  f.tally.refused = j["refused"];
  return f;
}

}  // namespace

Meta run_meta(const LibraryRun& run) {
  Meta meta = {{"format", kLibraryFormat},
          {"object", to_json(run.object).dump()},
          {"fingers", std::to_string(run.fingers)},
          {"method", run.method},
          {"friction", json(run.friction).dump()},
          {"min_quality", json(run.min_quality).dump()},
          {"details", to_string(run.details)},
          {"shard_count", std::to_string(run.shard.count)},
          {"shards", json::array({run.shard.index + 1}).dump()}};
  // Only a run on faces has it: libraries on edges keep the meta they had.
  if (run.max_turn) meta["max_turn"] = json(*run.max_turn).dump();
  return meta;
}

std::optional<Assignment> run_assignment(const LibraryRun& run, const std::vector<FaceSpan>& places, bool on_faces) {
  if (on_faces != !run.faces.empty()) return std::nullopt;
  Assignment assignment;
  for (const FaceSpan& p : places) {
    if (!on_faces) {
      if (p.first >= run.places()) return std::nullopt;
      assignment.push_back(p.first);
      continue;
    }
    // The faces are in order of their first edge.
    const auto face = std::lower_bound(run.faces.begin(), run.faces.end(), p.first,
                                       [](const Finger& f, std::size_t first) { return f.edge < first; });
    if (face == run.faces.end() || face->edge != p.first || face->face_last.value_or(face->edge) != p.last)
      return std::nullopt;
    assignment.push_back(static_cast<std::size_t>(face - run.faces.begin()));
  }
  return assignment;
}

std::string assignment_text(const LibraryRun& run, std::uint64_t index) {
  const Assignment a = assignment_at(index, run.places(), run.fingers);
  if (run.faces.empty()) return json(a).dump();
  json faces = json::array();
  for (std::size_t k : a) faces.push_back({run.faces[k].edge, run.faces[k].face_last.value_or(run.faces[k].edge)});
  return faces.dump();
}

std::string differing_key(const Meta& a, const Meta& b, const std::string& ignored) {
  for (const auto& [key, value] : b)
    if (key != ignored && (a.count(key) == 0 || a.at(key) != value)) return key;
  for (const auto& [key, value] : a)
    if (key != ignored && b.count(key) == 0) return key;
  return "";
}

std::string finished_text(const Finished& finished) { return finished_json(finished).dump(); }

std::optional<Finished> parse_finished(const std::string& text) {
  return finished_from(json::parse(text, nullptr, false));
}

std::string finished_record_path(const std::string& file) { return file + ".finished"; }

void write_finished_record(const std::string& file, const FinishedRecord& record) {
  const json j = {{"meta", record.meta}, {"finished", finished_json(record.finished)}, {"bytes", record.bytes}};
  write_whole(finished_record_path(file), j.dump() + "\n");
}

std::optional<FinishedRecord> read_finished_record(const std::string& file) {
  std::ifstream in(finished_record_path(file), std::ios::binary);
  if (!in) return std::nullopt;
  std::stringstream text;
  text << in.rdbuf();
  const json j = json::parse(text.str(), nullptr, false);
  if (!j.is_object() || j.size() != 3 || !j.contains("meta") || !j["meta"].is_object() || !j.contains("bytes") ||
      !j["bytes"].is_number_unsigned() || !j.contains("finished"))
    return std::nullopt;
  const std::optional<Finished> finished = finished_from(j["finished"]);
  if (!finished) return std::nullopt;
  FinishedRecord record{{}, *finished, j["bytes"]};
  for (const auto& [key, value] : j["meta"].items()) {
    if (!value.is_string()) return std::nullopt;
    record.meta[key] = value;
  }
  return record;
}

}  // namespace fcregions
