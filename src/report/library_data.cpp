#include "report/library_data.hpp"

#include <nlohmann/json.hpp>

#include "base/file_error.hpp"
#include "fcregions/library.hpp"
#include "io/result_json.hpp"
#include "library/library_json.hpp"
#include "library/library_query.hpp"
#include "library/library_sqlite.hpp"

namespace fcregions::report {
namespace {

using nlohmann::json;

// What the library itself says of its run: an SQLite library's meta, a
// JSON Lines file's finished record (empty when it has none).
Meta meta_of(const std::string& library) {
  if (is_sqlite_path(library)) {
    Database db(library, SQLITE_OPEN_READONLY);
    return read_meta(db);
  }
  const std::optional<FinishedRecord> record = read_finished_record(library);
  return record ? record->meta : Meta{};
}

Problem object_of(const std::string& library, const Meta& meta, const std::optional<std::string>& object_file) {
  if (object_file) {
    try {
      return load_object(*object_file);
    } catch (const FileError&) {
      throw;
    } catch (const InputError& e) {
      throw FileError(*object_file, e);
    }
  }
  const auto object = meta.find("object");
  if (object == meta.end())
    throw FileError(library, InputError("", "a JSON Lines library does not hold its object; give it with --object "
                                            "OBJECT.json (the file the library was run on)"));
  const json j = json::parse(object->second, nullptr, false);
  try {
    return parse_object(j, "object");
  } catch (const InputError& e) {
    throw FileError(library, InputError("meta.object", e.what()));
  }
}

char status_letter(const QueryRow& row) {
  if (row.status == "found") return 'f';
  if (row.status == "refused") return 'r';
  return row.pruned ? 'p' : 'n';
}

LineSummary summary_of(const QueryRow& row, const json& line) {
  LineSummary s;
  s.edges = line.at("edges").get<std::vector<std::size_t>>();
  s.status = status_letter(row);
  s.certified = line.value("certified", false);
  s.min_length = row.min_length;
  s.quality = row.quality;
  if (const auto seconds = line.find("seconds"); seconds != line.end() && seconds->is_number())
    s.seconds = seconds->get<double>();
  for (const json& r : line.value("regions", json::array()))
    s.regions.push_back({r.at("s")[0].get<double>(), r.at("s")[1].get<double>()});
  return s;
}

// The line as the result a figure draws, for the problem its assignment
// was solved as: the line's own fields dropped (and with details other
// than full, the method's, of which it keeps only some).
Result result_of(json line, const Problem& problem) {
  const bool full = line.value("details", "full") == "full";
  for (const char* key : {"edges", "friction", "pruned", "min_quality", "details"}) line.erase(key);
  if (!full) {
    json kept;
    for (const char* key : {"problem", "status", "regions", "min_length", "certified", "seconds"})
      if (line.contains(key)) kept[key] = line[key];
    line = kept;
  }
  Result result = parse_result(line, problem);
  result.certified = line.value("certified", false);
  return result;
}

// The object must be the lines': their problem's name, and an edge for each
// edge they name.
void check_object(const LibraryData& data) {
  if (data.lines.empty()) return;
  if (data.problem != data.object.name)
    throw FileError(data.path, InputError("line 1.problem", "is '" + data.problem + "', the object's name is '" +
                                                                data.object.name + "': the lines are of another object"));
  for (std::size_t rank = 0; rank < data.lines.size(); ++rank)
    for (std::size_t e : data.lines[rank].edges)
      if (e >= data.object.polygon.size())
        throw FileError(data.path, InputError("line of rank " + std::to_string(rank + 1) + ".edges",
                                              "names edge " + std::to_string(e) + ", the object has " +
                                                  std::to_string(data.object.polygon.size())));
}

std::optional<double> friction_of(const json& line) {
  const auto f = line.find("friction");
  return f != line.end() && f->is_number() ? std::optional<double>(f->get<double>()) : std::nullopt;
}

// The lines, and the `top` best lines with regions as their text, before the object is known.
struct Read {
  std::string problem, method;
  double min_quality = 0.0;
  std::vector<LineSummary> lines;
  std::vector<std::string> best;
  std::vector<std::string> warnings;
};

Read read_lines(const std::string& library, std::size_t top) {
  Read read;
  LibraryQuery query;
  query.library = library;
  query.top = 0;
  const QueryAnswer answer = query_library(query, [&](const QueryRow& row) {
    const json line = json::parse(row.line);
    if (line.contains("assigned_faces"))  // its table and figures name edges
      throw FileError(library, InputError("assigned_faces", "is a line of library --faces, which report does not "
                                                            "take yet (query reads it)"));
    if (read.lines.empty()) {
      read.problem = line.value("problem", "");
      read.method = line.value("method", "");
      read.min_quality = line_min_quality(line);
    }
    read.lines.push_back(summary_of(row, line));
    if (row.status == "found" && read.best.size() < top) read.best.push_back(row.line);
  });
  read.warnings = answer.warnings;
  return read;
}

}  // namespace

LibraryData read_library_data(const std::string& library, const std::optional<std::string>& object_file,
                              std::size_t top) {
  Read read = read_lines(library, top);
  Meta meta = meta_of(library);
  // Every member named (-Wmissing-field-initializers); the rest are set below.
  LibraryData data{library, object_of(library, meta, object_file), read.problem, read.method, read.min_quality,
                   0, 0, {}, {}, {}, {}};
  data.meta = std::move(meta);
  data.lines = std::move(read.lines);
  data.warnings = std::move(read.warnings);
  data.fingers = data.lines.empty() ? 0 : data.lines.front().edges.size();
  data.expected = data.fingers ? assignment_count(data.object.polygon.size(), data.fingers) : 0;
  const std::vector<std::string>& best = read.best;
  check_object(data);
  for (std::size_t rank = 0, k = 0; rank < data.lines.size() && k < best.size(); ++rank) {
    if (data.lines[rank].status != 'f') continue;
    const json line = json::parse(best[k++]);
    Problem problem = assignment_problem(data.object, data.lines[rank].edges, friction_of(line));
    try {
      Result result = result_of(line, problem);
      data.drawn.push_back({rank, std::move(problem), std::move(result)});
    } catch (const InputError& e) {
      throw FileError(library, InputError("line of rank " + std::to_string(rank + 1), e.what()));
    }
  }
  return data;
}

}  // namespace fcregions::report
