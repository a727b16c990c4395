// fcregions library: files, resume and progress around solve_library
// (docs/library.md).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>

#include "commands.hpp"
#include "fcregions/library.hpp"
#include "format.hpp"
#include "progress.hpp"

namespace fcregions::cli {
namespace {

using nlohmann::json;

// Enumerating more than this many assignments would take more memory than
// a library run should; --shard does not help, since every shard enumerates
// them all.
constexpr std::uint64_t kMaxAssignments = 10'000'000;

struct Options {
  LibraryOptions library;
  Shard shard;
};

Options parse_options(const LibraryArgs& args, const Problem& object) {
  Options o;
  if (args.fingers < 1) throw InputError("--fingers", "must be at least 1");
  const std::uint64_t count = assignment_count(object.polygon.size(), args.fingers);
  if (count > kMaxAssignments)
    throw InputError("--fingers", std::to_string(args.fingers) + " fingers on " +
                                      std::to_string(object.polygon.size()) + " edges make more than " +
                                      std::to_string(kMaxAssignments) + " assignments");
  const auto method = method_from_string(args.method);
  if (!method) throw InputError("--method", "'" + args.method + "' is not one of heuristic, optimize, lp, global");
  o.library.method = *method;
  if (args.friction && (!std::isfinite(*args.friction) || *args.friction < 0 || *args.friction > kMaxFriction))
    throw InputError("--friction", "must be a number from 0 to " + std::to_string(static_cast<int>(kMaxFriction)) +
                                       " (the largest friction a problem accepts)");
  o.library.friction = args.friction;
  o.library.jobs = args.jobs;
  const auto shard = shard_from_string(args.shard);
  if (!shard) throw InputError("--shard", "'" + args.shard + "' is not I/K with 1 <= I <= K");
  o.shard = *shard;
  return o;
}

// The lines already in `path` that belong to this run, checked one by one.
// A last line without its newline was cut short by an interruption and is
// dropped (`torn`); so is a line whose regions failed their certificate
// (`uncertified`, their line numbers), whose assignment is solved again;
// anything else that does not fit is bad input.
struct Existing {
  std::vector<json> lines;
  std::set<Assignment> done;
  bool torn = false;
  std::vector<std::string> uncertified;
};

Existing read_existing(const std::string& path, const std::set<Assignment>& wanted, const std::string& method,
                       double friction, const std::string& problem) {
  Existing e;
  std::ifstream in(path);
  if (!in) return e;
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::size_t begin = 0, number = 0;
  while (begin < text.size()) {
    const std::size_t end = text.find('\n', begin);
    const std::string row = text.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
    begin = end == std::string::npos ? text.size() : end + 1;
    ++number;
    if (row.empty()) continue;
    const std::string where = "line " + std::to_string(number);
    json line = json::parse(row, nullptr, false);
    if (line.is_discarded()) {
      if (end == std::string::npos) {
        e.torn = true;
        break;
      }
      throw InputError(where, "is not JSON");
    }
    RankKey key;
    try {
      key = rank_key(line);
    } catch (const InputError& error) {
      // what() is "FIELD: message"; re-root FIELD at the line.
      const std::string what = error.what();
      const std::string message = error.field().empty() ? what : what.substr(error.field().size() + 2);
      throw InputError(error.field().empty() ? where : where + "." + error.field(), message);
    }
    if (line.value("method", "") != method || line.value("problem", "") != problem ||
        !line.contains("friction") || line["friction"] != friction)
      throw InputError(where, "was written for another run (its problem, method or friction differ); "
                              "use another --out");
    if (!wanted.count(key.edges))
      throw InputError(where + ".edges",
                       json(key.edges).dump() + " is not an assignment of this run (check --fingers and --shard)");
    if (!e.done.insert(key.edges).second) throw InputError(where + ".edges", json(key.edges).dump() + " appears twice");
    if (failed_certificate(line)) {
      e.done.erase(key.edges);
      e.uncertified.push_back(where + " " + json(key.edges).dump());
      continue;
    }
    e.lines.push_back(std::move(line));
  }
  return e;
}

void sort_ranked(std::vector<json>& lines) {
  std::sort(lines.begin(), lines.end(),
            [](const json& a, const json& b) { return ranks_before(rank_key(a), rank_key(b)); });
}

std::string jsonl(const std::vector<json>& lines) {
  std::string text;
  for (const json& line : lines) text += line.dump() + "\n";
  return text;
}

// Replaces `path` by `text` in one step: readers see the old file or the new.
void write_atomically(const std::string& path, const std::string& text) {
  const std::string temp = path + ".tmp";
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw FileError(temp, InputError("", "cannot be written"));
  }
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) throw FileError(path, InputError("", "cannot be replaced: " + ec.message()));
}

// Appends whole lines, each flushed before the next: after an interruption
// the file holds every completed line, and at most one torn last line.
class Appender {
 public:
  explicit Appender(const std::string& path) : path_(path), file_(std::fopen(path.c_str(), "ab")) {
    if (!file_) throw FileError(path, InputError("", "cannot be written"));
  }
  ~Appender() { std::fclose(file_); }
  Appender(const Appender&) = delete;
  Appender& operator=(const Appender&) = delete;
  void append(const json& line) {
    const std::string text = line.dump() + "\n";
    if (std::fwrite(text.data(), 1, text.size(), file_) != text.size() || std::fflush(file_) != 0)
      throw FileError(path_, InputError("", "cannot be written"));
  }

 private:
  std::string path_;
  std::FILE* file_;
};

}  // namespace

int run_library(const LibraryArgs& args) {
  const Problem object = with_file(args.object_file, load_object);
  const Options options = parse_options(args, object);
  const auto start = std::chrono::steady_clock::now();
  const std::vector<Assignment> all = edge_assignments(object.polygon.size(), args.fingers);
  const std::vector<Assignment> mine = shard_of(all, options.shard);
  const double friction = options.library.friction.value_or(object.friction);

  Existing existing;
  if (!args.out.empty()) {
    existing = with_file(args.out, [&](const std::string& path) {
      return read_existing(path, std::set<Assignment>(mine.begin(), mine.end()), args.method, friction, object.name);
    });
    // Dropped lines leave the file before new ones are appended to it.
    if (existing.torn || !existing.uncertified.empty()) write_atomically(args.out, jsonl(existing.lines));
  }
  std::vector<Assignment> todo;
  for (const Assignment& a : mine)
    if (!existing.done.count(a)) todo.push_back(a);

  std::vector<json> lines = existing.lines;
  std::vector<std::string> uncertified;  // fresh results that failed their certificate: never written
  {
    std::optional<Appender> appender;
    if (!args.out.empty()) appender.emplace(args.out);
    Progress progress(todo.size());
    solve_library(object, todo, options.library, [&](const LibraryEntry& entry) {
      progress.step();
      if (entry.result.failed_certificate()) {
        uncertified.push_back(json(entry.edges).dump());
        return;
      }
      lines.push_back(to_json(entry, object));
      if (appender) appender->append(lines.back());
    });
  }
  sort_ranked(lines);
  if (args.out.empty())
    std::cout << jsonl(lines);
  else
    write_atomically(args.out, jsonl(lines));

  std::size_t pruned = 0, found = 0, refused = 0;
  for (const json& line : lines) {
    pruned += line.value("pruned", false);
    found += line.value("status", "") == "found";
    refused += line.value("status", "") == "refused";
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cerr << "library: " << mine.size() << " assignments";
  if (options.shard.count > 1) std::cerr << " (shard " << to_string(options.shard) << " of " << all.size() << ")";
  std::cerr << ", " << pruned << " pruned, " << found << " with regions, " << lines.size() - pruned - found - refused
            << " without";
  if (refused > 0) std::cerr << ", " << refused << " refused";
  std::cerr << "; " << existing.lines.size() << " resumed, " << todo.size() << " solved in "
            << format_number(seconds, 3) << " s (" << args.method << ")\n";
  auto listed = [](const std::vector<std::string>& items) {
    std::string text;
    for (const std::string& item : items) text += (text.empty() ? "" : ", ") + item;
    return text;
  };
  if (!existing.uncertified.empty())
    std::cerr << "BUG: " << args.out << ": lines whose regions failed their certificate were dropped and solved "
              << "again (" << listed(existing.uncertified) << "); please report it with " << args.object_file << "\n";
  if (!uncertified.empty())
    std::cerr << "BUG: " << args.method << " results failed their certificate and were not written (edges "
              << listed(uncertified) << "); please report it with " << args.object_file << "\n";
  if (!existing.uncertified.empty() || !uncertified.empty()) return 3;
  if (found > 0) return 0;
  return !lines.empty() && refused == lines.size() ? 4 : 1;
}

}  // namespace fcregions::cli
