// The query of a JSON Lines library: one scan of the file, keeping a
// compact key per matching line (its rank and its place in the file), then
// the best lines read back in rank order. A finished library is ranked
// already, an interrupted one not: the keys rank either.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <nlohmann/json.hpp>

#include "base/file_error.hpp"
#include "library/library_json.hpp"
#include "library/library_query_readers.hpp"

namespace fcregions {
namespace {

using nlohmann::json;

// A matching line: how it ranks (found, min_length, then its edges, kept in
// Scan::edges_ from edges_at), and where it is in the file.
struct Match {
  bool found = false;
  double min_length = 0.0;
  std::uint64_t edges_at = 0;
  std::uint64_t offset = 0, length = 0;  // its bytes, without the newline
};

std::optional<double> quality_of(const json& line) {
  const auto q = line.find("quality");
  if (q == line.end() || !q->is_object() || !q->contains("epsilon") || !(*q)["epsilon"].is_number())
    return std::nullopt;
  return (*q)["epsilon"].get<double>();
}

// What identifies the run a line belongs to: lines of two runs are not one library.
std::string run_of(const json& line, std::size_t fingers) {
  return json{line.value("problem", ""),     line.value("method", ""), line.value("friction", json()),
              line.value("details", "full"), line_min_quality(line),   fingers,
              line.value("max_turn", json())}
      .dump();
}

class Scan {
 public:
  explicit Scan(const LibraryQuery& query) : query_(query), on_(fingers_on(query)) {}

  // Takes line `number` of the file, at `offset`; throws FileError for one
  // that is not a line of the run of the first.
  void take(const std::string& text, std::uint64_t offset, std::uint64_t number) {
    const std::string where = "line " + std::to_string(number);
    const json line = json::parse(text, nullptr, false);
    if (line.is_discarded()) throw FileError(query_.library, InputError(where, "is not JSON"));
    RankKey key;
    try {
      check_line_fields(line);  // a misspelt field is an error here as when the library resumes
      key = rank_key(line);
    } catch (const InputError& e) {
      throw FileError(query_.library, InputError(where, e.what()));
    }
    const std::string run = run_of(line, key.edges.size());
    if (lines_ == 0) {
      run_ = run;
      fingers_ = key.edges.size();
      first_ = number;
    } else if (run != run_) {
      throw FileError(query_.library, InputError(where, "is of another run than line " + std::to_string(first_) +
                                                            " (its problem, method, friction, details, "
                                                            "min_quality, number of fingers or --faces differ)"));
    }
    ++lines_;
    edge_count_ = std::max(edge_count_, key.edges.back() + 1);
    if (line.contains("assigned_faces"))
      for (const FaceSpan& f : line_places(line)) faces_.insert({f.first, f.last});
    if (matches(line, key)) {
      matches_.push_back({key.found, key.min_length, edges_.size(), offset, text.size()});
      edges_.insert(edges_.end(), key.edges.begin(), key.edges.end());
    }
  }

  // The matches, best first, at most `top` of them (0: all); `more` when
  // more matched.
  std::vector<Match> best(std::uint64_t top, bool& more) {
    auto by_rank = [this](const Match& a, const Match& b) {
      if (a.found != b.found) return a.found;
      if (a.min_length != b.min_length) return a.min_length > b.min_length;
      const auto ea = edges_.begin() + static_cast<std::ptrdiff_t>(a.edges_at);
      const auto eb = edges_.begin() + static_cast<std::ptrdiff_t>(b.edges_at);
      return std::lexicographical_compare(ea, ea + static_cast<std::ptrdiff_t>(fingers_), eb,
                                          eb + static_cast<std::ptrdiff_t>(fingers_));
    };
    more = top > 0 && matches_.size() > top;
    const auto keep = static_cast<std::ptrdiff_t>(more ? top : matches_.size());
    std::partial_sort(matches_.begin(), matches_.begin() + keep, matches_.end(), by_rank);
    matches_.resize(static_cast<std::size_t>(keep));
    return matches_;
  }

  std::uint64_t lines() const { return lines_; }
  // The faces the lines of a library of `library --faces` use; none on edges.
  const std::set<std::pair<std::size_t, std::size_t>>& faces() const { return faces_; }
  std::size_t fingers() const { return fingers_; }
  std::size_t edge_count() const { return edge_count_; }

 private:
  bool matches(const json& line, const RankKey& key) const {
    if (query_.min_length && !(key.min_length >= *query_.min_length)) return false;
    if (query_.min_quality) {
      const std::optional<double> q = quality_of(line);
      if (!q || !(*q >= *query_.min_quality)) return false;  // lines without regions have no quality
    }
    if (on_.empty()) return true;
    const std::vector<FaceSpan> places = line_places(line);  // [e, e] for each edge of a line on edges
    const auto want = fingers_on_places(on_, [&](std::size_t e) -> std::optional<std::size_t> {
      for (const FaceSpan& p : places)
        if (holds(p, e)) return p.first;
      return std::nullopt;
    });
    if (!want) return false;
    for (const auto& [first, count] : *want)
      if (static_cast<std::size_t>(std::count(key.edges.begin(), key.edges.end(), first)) < count) return false;
    return true;
  }

  const LibraryQuery& query_;
  std::map<std::size_t, std::size_t> on_;
  std::vector<Match> matches_;
  std::vector<std::size_t> edges_;  // each match's edges, one after the other
  std::string run_;
  std::uint64_t lines_ = 0, first_ = 0;
  std::size_t fingers_ = 0, edge_count_ = 0;
  std::set<std::pair<std::size_t, std::size_t>> faces_;
};

QueryRow row_of(std::string text) {
  const json line = json::parse(text);
  QueryRow row{std::move(text),
               line.at(assignment_field(line)).dump(),
               line.at("status").get<std::string>(),
               line.at("min_length").get<double>(),
               line.value("regions", json::array()).dump(),
               line.value("pruned", false),
               quality_of(line)};
  return row;
}

// The warnings of a scan: no lines, missing (or repeated) lines, a torn last line.
std::vector<std::string> partial(const Scan& scan, bool torn) {
  std::vector<std::string> warnings;
  if (scan.lines() == 0) warnings.push_back("holds no lines");
  if (scan.lines() > 0) {
    const bool on_faces = !scan.faces().empty();
    const std::size_t places = on_faces ? scan.faces().size() : scan.edge_count();
    const std::string of = std::to_string(scan.fingers()) + " fingers on " + std::to_string(places) +
                           (on_faces ? " faces" : " edges") + " (as many as its lines use)";
    const std::string lines = missing_lines(scan.lines(), assignment_count(places, scan.fingers()), of,
                                            "an interrupted run, a shard, or library --top");
    if (!lines.empty()) warnings.push_back(lines);
  }
  if (torn) warnings.push_back("its last line is cut short (an interrupted run) and is left out");
  return warnings;
}

// check_edges for a library of `library --faces`, which names no object: an
// edge is one of its lines' faces'.
void check_face_edges(const LibraryQuery& query, std::size_t fingers,
                      const std::set<std::pair<std::size_t, std::size_t>>& faces) {
  check_edges(query, fingers, std::numeric_limits<std::size_t>::max(), "");
  for (std::size_t e : query.edges)
    if (std::none_of(faces.begin(), faces.end(), [e](const auto& f) { return holds({f.first, f.second}, e); }))
      throw InputError(query.edges_field, std::to_string(e) + " is on none of the faces the library's lines use (" +
                                              json(faces).dump() + ")");
}

}  // namespace

QueryAnswer query_jsonl(const LibraryQuery& query, const OnRow& on_row) {
  std::ifstream in(query.library, std::ios::binary);
  if (!in || std::filesystem::is_directory(query.library))
    throw FileError(query.library, InputError("", "cannot be read"));
  Scan scan(query);
  bool torn = false;
  std::string text;
  for (std::uint64_t offset = 0, number = 1; std::getline(in, text); offset += text.size() + 1, ++number) {
    if (in.eof()) {  // no newline: a write cut short by an interruption
      torn = true;
      break;
    }
    if (!text.empty()) scan.take(text, offset, number);
  }
  if (in.bad()) throw FileError(query.library, InputError("", "cannot be read"));
  if (!scan.faces().empty())
    check_face_edges(query, scan.fingers(), scan.faces());
  else if (scan.lines() > 0)
    check_edges(query, scan.fingers(), scan.edge_count(),
                "the library's assignments, whose lines use edges 0 to " + std::to_string(scan.edge_count() - 1));
  QueryAnswer answer;
  answer.warnings = partial(scan, torn);
  in.clear();
  for (const Match& m : scan.best(query.top, answer.more)) {
    text.resize(m.length);
    in.seekg(static_cast<std::streamoff>(m.offset));
    if (!in.read(text.data(), static_cast<std::streamsize>(m.length)))
      throw FileError(query.library, InputError("", "cannot be read"));
    on_row(row_of(text));
    ++answer.rows;
  }
  return answer;
}

}  // namespace fcregions
