// fcregions library: options, resume and progress around solve_each, with
// the lines kept by a LibraryStore (docs/library.md).

#include <chrono>
#include <iostream>
#include <mutex>

#include "commands.hpp"
#include "read_input.hpp"
#include "fcregions/library.hpp"
#include "library/library_json.hpp"
#include "library/library_meta.hpp"
#include "library/library_options.hpp"
#include "format.hpp"
#include "library/library_store.hpp"
#include "progress.hpp"

namespace fcregions::cli {
namespace {

using nlohmann::json;

struct Options {
  LibraryOptions library;
  Shard shard;
  Details details = Details::full;
};

// The options, checked by the parser one by one (main.cpp); here what
// depends on the object: the number of assignments (library_options.hpp).
Options parse_options(const LibraryArgs& args, const Problem& object) {
  Options o;
  if (args.faces) {
    o.library.faces = library_faces(object.polygon, *args.faces);
    o.library.max_turn = args.faces;
  }
  const std::size_t places = place_count(object, o.library);
  if (const std::string error = fingers_error(args.fingers, places, args.faces ? "faces" : "edges"); !error.empty())
    throw InputError("--fingers", error);
  o.library.method = method_from_string(args.method).value();
  o.library.friction = args.friction;
  o.library.jobs = args.jobs;
  o.shard = shard_from_string(args.shard).value();
  o.details = details_from_string(args.details).value();
  return o;
}

}  // namespace

int run_library(const LibraryArgs& args) {
  Problem object = read_object(args.object_file);
  // Only a q that differs from the object's changes it: the SQLite meta
  // records the object, and `--min-quality 0` is the same run as none.
  if (args.min_quality && *args.min_quality != object.min_quality.value_or(0.0)) object.min_quality = args.min_quality;
  const Options options = parse_options(args, object);
  const auto start = std::chrono::steady_clock::now();
  const std::size_t n = place_count(object, options.library);  // edges, or faces
  const LibraryRun run{object,
                       args.fingers,
                       args.method,
                       options.library.friction.value_or(object.friction),
                       object.min_quality.value_or(0.0),
                       options.details,
                       options.shard,
                       assignment_count(n, args.fingers),
                       args.top,
                       options.library.faces,
                       options.library.max_turn};
  // "-": JSON Lines on stdout, which the store writes at the end (its empty path).
  const std::unique_ptr<LibraryStore> store = is_sqlite_path(args.out) ? sqlite_store(args.out, run)
                                              : jsonl_store(args.out == "-" ? "" : args.out, run);
  const Resumed resumed = store->resume();
  std::vector<std::uint64_t> todo;  // assignment indices; 8 bytes each, not the edge lists
  std::uint64_t mine = 0;
  for (std::uint64_t a = options.shard.index; a < run.assignments; a += options.shard.count, ++mine)
    if (!resumed.done[a]) todo.push_back(a);

  Tally tally = resumed.tally;
  std::vector<std::string> uncertified;  // fresh results that failed their certificate: never written
  std::mutex mutex;                      // guards the store, the tally, the progress and uncertified
  {
    Progress progress(todo.size());
    solve_each(
        object, todo.size(), [&](std::size_t k) { return assignment_at(todo[k], n, args.fingers); }, options.library,
        [&](std::size_t k, LibraryEntry&& entry) {
          // The line is made on the worker, outside the lock: of what a
          // worker does for an assignment, only the store's part is serial.
          const bool failed = entry.result.failed_certificate();
          const json line = failed ? json() : to_json(entry, object, options.details);
          const std::string text = failed ? assignment_text(run, todo[k]) : line.dump();
          const std::lock_guard<std::mutex> lock(mutex);
          progress.step();
          if (failed) {
            uncertified.push_back(text);
            return;
          }
          store->add(todo[k], line, text);
          tally.add(entry.pruned, to_string(entry.result.status));
        });
  }
  store->finish();

  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cerr << "library: " << mine << " assignments";
  if (args.faces) std::cerr << " on " << n << " faces (--faces " << format_number(*args.faces) << ")";
  if (options.shard.count > 1) std::cerr << " (shard " << to_string(options.shard) << " of " << run.assignments << ")";
  std::cerr << ", " << tally.pruned << " pruned, " << tally.found << " with regions, "
            << tally.lines - tally.pruned - tally.found - tally.refused << " without";
  if (tally.refused > 0) std::cerr << ", " << tally.refused << " refused";
  std::cerr << "; " << resumed.tally.lines << " resumed, " << todo.size() << " solved in "
            << format_number(seconds, 3) << " s (" << args.method << ")";
  if (args.top > 0 && args.top < tally.lines) std::cerr << "; kept the " << args.top << " best";
  std::cerr << "\n";
  auto listed = [](const std::vector<std::string>& items) {
    std::string text;
    for (const std::string& item : items) text += (text.empty() ? "" : ", ") + item;
    return text;
  };
  if (!resumed.uncertified.empty())
    std::cerr << "BUG: " << args.out << ": lines whose regions failed their certificate were dropped and solved "
              << "again (" << listed(resumed.uncertified) << "); please report it with " << args.object_file << "\n";
  if (!uncertified.empty())
    std::cerr << "BUG: " << args.method << " results failed their certificate and were not written (edges "
              << listed(uncertified) << "); please report it with " << args.object_file << "\n";
  if (!resumed.uncertified.empty() || !uncertified.empty()) return 3;
  if (tally.found > 0) return 0;
  return tally.lines > 0 && tally.refused == tally.lines ? 4 : 1;
}

}  // namespace fcregions::cli
