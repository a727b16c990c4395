// The query of an SQLite library: its `top` + 1 best matching rows by the
// rank index, and what its meta says of its shards.

#include <limits>
#include <nlohmann/json.hpp>

#include "library/library_json.hpp"
#include "library/library_options.hpp"
#include "library/library_query_readers.hpp"
#include "model/face.hpp"
#include "library/library_sqlite.hpp"

namespace fcregions {
namespace {

using nlohmann::json;

// What a library's assignments are: `fingers` fingers on `edge_count`
// edges, or (library --faces) on the faces that `face_of` names by their
// first edge, for each edge.
struct Shape {
  std::size_t edge_count = 0;
  std::size_t fingers = 0;
  std::size_t faces = 0;                // 0: on edges
  std::vector<std::size_t> face_of;     // with faces: the first edge of the face of each edge
  std::size_t places() const { return faces > 0 ? faces : edge_count; }
};

// The faces of a run of library --faces: every edge's face, by its first edge.
void find_faces(Shape& shape, const json& object, const std::string& max_turn, const std::string& path) {
  const json deg = json::parse(max_turn, nullptr, false);
  if (!deg.is_number() || !max_turn_error(deg.get<double>()).empty())
    throw FileError(path, InputError("meta.max_turn", "is not a number from 0 to 180"));
  const Problem p = [&] {
    try {
      return parse_object(object, "object");
    } catch (const InputError& e) {
      throw FileError(path, InputError("meta.object", e.what()));
    }
  }();
  const std::vector<Finger> faces = library_faces(p.polygon, deg.get<double>());
  shape.faces = faces.size();
  shape.face_of.assign(shape.edge_count, 0);
  for (const Finger& f : faces)
    for (std::size_t e : face_of(p.polygon, f).edges) shape.face_of[e] = f.edge;
}

// The shape of the run the library's meta records.
Shape shape_of(const Meta& meta, const std::string& path) {
  const json object = json::parse(meta.at("object"), nullptr, false);
  const std::size_t fingers = std::stoul(meta.at("fingers"));
  if (!object.is_object() || !object.contains("polygon") || !object["polygon"].is_array() ||
      object["polygon"].empty() || fingers == 0)
    throw FileError(path, InputError("meta.object", "is not an object with a polygon"));
  Shape shape{object["polygon"].size(), fingers, 0, {}};
  if (const auto turn = meta.find("max_turn"); turn != meta.end()) find_faces(shape, object, turn->second, path);
  return shape;
}

// Rows of assignment indices [0, total) that shard `index` (0-based) of `count` takes.
std::uint64_t shard_rows(std::uint64_t total, std::uint64_t index, std::uint64_t count) {
  return index < total ? (total - index + count - 1) / count : 0;
}

// Missing shards, then missing rows: a count of the whole table (by its
// smallest index; 0.13 s for 4.4 million rows), not of the matches.
std::vector<std::string> partial(Database& db, const Meta& meta, const Shape& shape) {
  std::vector<std::string> warnings;
  const std::uint64_t count = std::stoull(meta.at("shard_count"));
  const std::vector<std::uint64_t> shards = json::parse(meta.at("shards")).get<std::vector<std::uint64_t>>();
  if (shards.size() < count)
    warnings.push_back("holds shards " + meta.at("shards") + " of " + std::to_string(count) +
                       ": a partial library (library-merge joins the shards of a run)");
  const std::uint64_t total = assignment_count(shape.places(), shape.fingers);
  std::uint64_t expected = 0;
  for (std::uint64_t shard : shards) expected += shard_rows(total, shard - 1, count);
  Statement rows(db, "SELECT count(*) FROM assignments");
  rows.step();
  const std::string lines = missing_lines(static_cast<std::uint64_t>(rows.integer(0)), expected,
                                          count > 1 ? "its shards" : "its run", "an interrupted run, or library --top");
  if (!lines.empty()) warnings.push_back(lines);
  return warnings;
}

// " WHERE ...": the query's conditions, bound by bind() in the same order.
std::string where(const LibraryQuery& query, std::size_t edges) {
  std::string sql = " WHERE 1";
  if (query.min_length) sql += " AND min_length >= ?1";
  // Lines without regions have no quality: NULL, which no bound passes.
  if (query.min_quality) sql += " AND json_extract(line, '$.quality.epsilon') >= ?2";
  for (std::size_t k = 0; k < edges; ++k)
    sql += " AND id IN (SELECT id FROM assignment_edges WHERE edge = ?" + std::to_string(3 + 2 * k) +
           " AND fingers >= ?" + std::to_string(4 + 2 * k) + ")";
  return sql;
}

void bind(Statement& s, const LibraryQuery& query, const std::map<std::size_t, std::size_t>& on) {
  if (query.min_length) s.bind(1, *query.min_length);
  if (query.min_quality) s.bind(2, *query.min_quality);
  int i = 3;
  for (const auto& [edge, count] : on) {
    s.bind(i++, static_cast<std::int64_t>(edge));
    s.bind(i++, static_cast<std::int64_t>(count));
  }
}

}  // namespace

QueryAnswer query_sqlite(const LibraryQuery& query, const OnRow& on_row) {
  Database db(query.library, SQLITE_OPEN_READONLY);
  const Meta meta = read_meta(db);
  if (meta.empty()) throw FileError(query.library, InputError("", "is not an SQLite library (no meta table)"));
  const Shape shape = shape_of(meta, query.library);
  check_edges(query, shape.fingers, shape.edge_count,
              "the library's object, which has " + std::to_string(shape.edge_count) + " (0 to " +
                  std::to_string(shape.edge_count - 1) + ")");
  QueryAnswer answer;
  answer.warnings = partial(db, meta, shape);

  // On faces, each edge asks for a finger on its face (by the face's first edge).
  const std::map<std::size_t, std::size_t> on =
      *fingers_on_places(fingers_on(query), [&](std::size_t e) -> std::optional<std::size_t> {
        return shape.faces > 0 ? shape.face_of[e] : e;
      });
  // One row past the top says whether more match, without counting them.
  const bool limited = query.top > 0 && query.top < std::numeric_limits<std::int64_t>::max();
  // The regions from the line: a library being written has no `regions` column yet (library_sqlite.hpp).
  std::string sql =
      "SELECT line, edges, status, min_length, json_extract(line, '$.regions'), pruned, "
      "json_extract(line, '$.quality.epsilon'), "
      "json_type(line, '$.quality.epsilon') IS NOT NULL FROM assignments" +
      where(query, on.size()) + " ORDER BY " + kRankOrder;
  if (limited) sql += " LIMIT " + std::to_string(query.top + 1);
  Statement rows(db, sql);
  bind(rows, query, on);
  while (rows.step()) {
    if (limited && answer.rows == query.top) {
      answer.more = true;
      break;
    }
    std::optional<double> quality;
    if (rows.integer(7) != 0) quality = rows.real(6);
    on_row({rows.text(0), rows.text(1), rows.text(2), rows.real(3), rows.text(4), rows.integer(5) != 0, quality});
    ++answer.rows;
  }
  return answer;
}

}  // namespace fcregions
