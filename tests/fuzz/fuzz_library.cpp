// libFuzzer target: any bytes as a JSON Lines library file of a run of
// `library problems/regular-12gon.json` (`--fingers 2 --method heuristic`,
// or the first line's; run_of), read by the query (query_library) and by
// the resume of that run without and with --top 3, each finished (the JSON
// Lines store: library_jsonl.cpp, library_meta.cpp).
// A line "#finished" splits the input: the bytes after it are the file's
// finished record (FILE.finished), so that the record's reader is fuzzed too.
//
// Bad input must end in the error the readers document (FileError, or
// InputError for a query no line can answer), with a message, and a refused
// resume leaves the file and its record as they were. A file that resumes
// must, once finished, hold each assignment at most once, in rank order,
// exactly the ones marked done, and resume again to the same assignments
// and counts, and be left alone by finishing again. The query must hand
// over every line of the file, best first. Anything else is a find.

#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "base/file_error.hpp"
#include "library/library_json.hpp"
#include "library/library_meta.hpp"
#include "library/library_query.hpp"
#include "library/library_store.hpp"
#include "fcregions/result.hpp"

namespace {

namespace fs = std::filesystem;
using fcregions::FileError;
using fcregions::InputError;
using fcregions::LibraryRun;
using nlohmann::json;

void require(bool ok) {
  if (!ok) __builtin_trap();
}

// The run's object, and a folder of this process's own for the file: on
// tmpfs when there is one, since every rewrite of the file is fsync'ed.
// Removed at exit (not after a crash: libFuzzer ends those at once).
struct Fixture {
  fcregions::Problem object;
  std::string dir, file, record;
  ~Fixture() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

const Fixture& fixture() {
  static const Fixture f = [] {
    const fs::path base = fs::is_directory("/dev/shm") ? fs::path("/dev/shm") : fs::temp_directory_path();
    const fs::path dir = base / ("fcregions-fuzz-library-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const std::string file = (dir / "lib.jsonl").string();
    return Fixture{fcregions::load_object(FCREGIONS_SOURCE_DIR "/problems/regular-12gon.json"), dir.string(), file,
                   fcregions::finished_record_path(file)};
  }();
  return f;
}

// A string member of `line`, when it has one.
std::optional<std::string> text_of(const json& line, const char* key) {
  const auto it = line.find(key);
  return it != line.end() && it->is_string() ? std::optional<std::string>(it->get<std::string>()) : std::nullopt;
}

// The run on the 12-gon whose library the file would be: its first line's
// number of fingers (1 to 3, else 2), method (else heuristic) and details
// (else full), so that a seed of any such run is read as its run reads it;
// the object's friction and min_quality. Every later line that differs is
// of another run, as is any line for another object or friction.
LibraryRun run_of(const std::string& text, std::uint64_t top) {
  const fcregions::Problem& object = fixture().object;
  LibraryRun run{object, 2, "heuristic", object.friction, object.min_quality.value_or(0.0),
                 fcregions::Details::full, fcregions::Shard{}, 0, top, {}, std::nullopt};
  const json first = json::parse(text.substr(0, text.find('\n')), nullptr, false);
  if (first.is_object()) {
    if (const auto edges = first.find("edges"); edges != first.end() && edges->is_array() && !edges->empty() &&
                                                edges->size() <= 3)
      run.fingers = edges->size();
    if (const auto method = text_of(first, "method"); method && fcregions::method_from_string(*method))
      run.method = *method;
    if (const auto details = fcregions::details_from_string(text_of(first, "details").value_or("full")))
      run.details = *details;
  }
  run.assignments = fcregions::assignment_count(object.polygon.size(), run.fingers);
  return run;
}

// A file's bytes, or nothing when there is no file.
std::optional<std::string> slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Writes `bytes` as the file at `path`, or removes it when there are none.
void put(const std::string& path, const std::optional<std::string>& bytes) {
  fs::remove(path);
  if (bytes) std::ofstream(path, std::ios::binary) << *bytes;
}

// The lines a reader takes: those ended by a newline, but the empty ones.
std::vector<std::string> complete_lines(const std::string& text) {
  std::vector<std::string> lines;
  for (std::size_t at = 0, end; (end = text.find('\n', at)) != std::string::npos; at = end + 1)
    if (end > at) lines.push_back(text.substr(at, end - at));
  return lines;
}

fcregions::LineKey key_of(const std::string& line) {
  return fcregions::line_key(fcregions::rank_key(json::parse(line)), fixture().object.polygon.size());
}

// A query row's rank: its edges need not be an assignment of the run.
fcregions::RankKey rank_of(const std::string& line) { return fcregions::rank_key(json::parse(line)); }

// A query of the file as it is: its lines, best first, `top` of them.
void check_query(const std::string& text, std::vector<std::size_t> edges, std::uint64_t top) {
  fcregions::LibraryQuery query;
  query.library = fixture().file;
  query.edges = std::move(edges);
  query.top = top;
  std::vector<std::string> rows;
  fcregions::QueryAnswer answer;
  try {
    answer = fcregions::query_library(query, [&](const fcregions::QueryRow& row) { rows.push_back(row.line); });
  } catch (const FileError& e) {
    require(std::string(e.what()).rfind(query.library + ": ", 0) == 0);
    return;
  } catch (const InputError& e) {  // an edge or a count of fingers no line has
    require(std::string(e.what()).rfind("edges: ", 0) == 0);
    return;
  }
  const std::vector<std::string> lines = complete_lines(text);
  require(answer.rows == rows.size() && (top == 0 || rows.size() <= top) && (!answer.more || rows.size() == top));
  if (query.edges.empty() && top == 0) require(rows.size() == lines.size());
  // It warns of an assignment there more than once only when one is.
  std::vector<std::vector<std::size_t>> held;
  for (const std::string& line : lines) held.push_back(rank_of(line).edges);
  std::sort(held.begin(), held.end());
  const bool repeated = std::adjacent_find(held.begin(), held.end()) != held.end();
  for (const std::string& warning : answer.warnings)
    require(repeated || warning.find("more than once") == std::string::npos);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    require(std::find(lines.begin(), lines.end(), rows[k]) != lines.end());
    const std::vector<std::size_t> row_edges = rank_of(rows[k]).edges;
    for (std::size_t e : query.edges) require(std::find(row_edges.begin(), row_edges.end(), e) != row_edges.end());
    // Rank order, ties (a repeated assignment) allowed: the query reads any file.
    if (k > 0) require(!fcregions::ranks_before(rank_of(rows[k]), rank_of(rows[k - 1])));
  }
}

// What a resume found: the assignments done and the counts of the lines.
struct Resume {
  std::vector<bool> done;
  fcregions::Tally tally;
};

bool operator==(const fcregions::Tally& a, const fcregions::Tally& b) {
  return a.lines == b.lines && a.pruned == b.pruned && a.found == b.found && a.refused == b.refused;
}

// Resumes `run` on the file and finishes it; nothing when the file is
// refused, which must leave it and its record as they were.
std::optional<Resume> resume_and_finish(const LibraryRun& run) {
  const Fixture& f = fixture();
  const std::optional<std::string> before = slurp(f.file), record = slurp(f.record);
  const std::unique_ptr<fcregions::LibraryStore> store = fcregions::jsonl_store(f.file, run);
  fcregions::Resumed r;
  try {
    r = store->resume();
  } catch (const FileError& e) {
    const std::string what = e.what();
    require(what.rfind(f.file, 0) == 0 && what.size() > f.file.size() + 2);
    require(slurp(f.file) == before && slurp(f.record) == record);
    return std::nullopt;
  }
  store->finish();
  return Resume{r.done, r.tally};
}

// The file a finished run left: each assignment at most once, in rank order,
// no empty line, `top` lines at most; and the assignments it holds.
std::vector<bool> check_finished(const LibraryRun& run) {
  const std::optional<std::string> text = slurp(fixture().file);
  require(text && (text->empty() || (text->back() == '\n' && text->front() != '\n')));
  require(text->find("\n\n") == std::string::npos);
  const std::vector<std::string> lines = complete_lines(*text);
  require(run.top == 0 || lines.size() <= run.top);
  std::vector<bool> held(run.assignments, false);
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const fcregions::LineKey key = key_of(lines[k]);
    require(key.index < run.assignments && !held[key.index]);
    held[key.index] = true;
    if (k > 0) require(fcregions::ranks_before(key_of(lines[k - 1]), key));
  }
  return held;
}

// A run over the file: resume and finish, then the finished file resumed
// again, to what the run left, and finished again, which changes nothing.
void check_run(const std::string& text, std::uint64_t top) {
  const LibraryRun run = run_of(text, top);
  const std::optional<Resume> first = resume_and_finish(run);
  if (!first) return;
  const std::vector<bool> held = check_finished(run), every(run.assignments, true);
  const std::optional<std::string> finished = slurp(fixture().file);
  const std::optional<Resume> again = resume_and_finish(run);
  require(again && again->tally == first->tally);
  if (again->done == every) {
    // A finished run's record: written by a run that dropped lines, or
    // already there (the input's) and still describing the file.
    require((top > 0 && first->tally.lines > top) || first->done == every);
  } else {
    // The file's lines are what is done, the ones the first resume kept.
    require(!(top > 0 && first->tally.lines > top));
    require(again->done == held && first->done == held);
    require(static_cast<std::uint64_t>(std::count(held.begin(), held.end(), true)) == first->tally.lines);
  }
  require(slurp(fixture().file) == finished);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::string mark = "#finished\n";
  const std::size_t split = input.rfind(mark, 0) == 0 ? 0 : input.find("\n" + mark);
  std::string text = input;
  std::optional<std::string> record;
  if (split != std::string::npos) {
    text = input.substr(0, split == 0 ? 0 : split + 1);
    record = input.substr(text.size() + mark.size());
  }
  const Fixture& f = fixture();
  put(f.file, text);
  put(f.record, record);
  check_query(text, {}, 0);
  check_query(text, {3}, 2);
  check_run(text, 0);
  put(f.file, text);
  put(f.record, record);
  check_run(text, 3);
  return 0;
}
