// The library's two stores alone, without the solving (docs/library.md,
// "SQLite libraries"): the lines of a JSON Lines library replayed into a
// fresh JSON Lines file and into a fresh SQLite library as a run writes them
// (resume, every line added in the order of the assignments, finish), one
// store after the other, REPEATS times; the medians of wall and CPU time,
// and SQLite's against JSON Lines'.
// bench/bench_library_formats.sh runs it after the whole runs.
//
//   bench_library_stores OBJECT.json LIBRARY.jsonl [REPEATS]
//
// LIBRARY.jsonl: written by `fcregions library OBJECT.json --fingers N
// --out LIBRARY.jsonl` (any method and friction; --details full). The
// scratch libraries go beside it and are removed.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "fcregions/library.hpp"
#include "library/library_json.hpp"
#include "library/library_store.hpp"

using namespace fcregions;
using nlohmann::json;

namespace {

struct Times {
  double wall = 0, cpu = 0;
  double finish_wall = 0;  // of which the end: finish() and closing the store
};

// The run that wrote the library's first line.
LibraryRun run_of(const std::string& object_file, const std::string& library_file) {
  std::ifstream in(library_file);
  std::string first;
  if (!std::getline(in, first)) throw std::runtime_error(library_file + ": no lines");
  const json line = json::parse(first);
  const Problem object = load_object(object_file);
  const std::size_t fingers = line.at("edges").size();
  const LibraryRun run{object,
                       fingers,
                       line.at("method").get<std::string>(),
                       line.at("friction").get<double>(),
                       line_min_quality(line),
                       Details::full,
                       Shard{},
                       assignment_count(object.polygon.size(), fingers),
                       0,
                       {},
                       std::nullopt};
  return run;
}

// Where each line of a library file is, in the order a run writes them:
// by assignment index (a run takes its assignments in that order, and a
// library file is ranked).
struct LineAt {
  std::uint64_t index = 0, offset = 0, length = 0;
};
std::vector<LineAt> in_run_order(const std::string& library_file, std::size_t edge_count) {
  std::vector<LineAt> at;
  std::ifstream in(library_file, std::ios::binary);
  std::uint64_t offset = 0;
  for (std::string text; std::getline(in, text); offset += text.size() + 1) {
    const Assignment edges = json::parse(text).at("edges").get<Assignment>();
    at.push_back({assignment_index(edges, edge_count), offset, text.size()});
  }
  std::sort(at.begin(), at.end(), [](const LineAt& a, const LineAt& b) { return a.index < b.index; });
  return at;
}

// The lines `at` of `library_file` written to a store `make` opens, as a
// run writes them; the time of the store's work only, from opening to
// closing. Lines are read and parsed in chunks outside the clocks, which
// are read once a chunk.
Times replay(const std::function<std::unique_ptr<LibraryStore>()>& make, const std::vector<LineAt>& at,
             const std::string& library_file) {
  Times t;
  auto timed = [&](auto&& work) {
    const auto wall = std::chrono::steady_clock::now();
    const std::clock_t cpu = std::clock();
    work();
    t.cpu += static_cast<double>(std::clock() - cpu) / CLOCKS_PER_SEC;
    t.wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count();
  };
  std::unique_ptr<LibraryStore> store;
  timed([&] {
    store = make();
    store->resume();
  });
  constexpr std::size_t kChunk = 4096;
  std::ifstream in(library_file, std::ios::binary);
  std::vector<std::string> texts(kChunk);
  std::vector<json> lines(kChunk);
  for (std::size_t begin = 0; begin < at.size(); begin += kChunk) {
    const std::size_t count = std::min(kChunk, at.size() - begin);
    for (std::size_t k = 0; k < count; ++k) {
      texts[k].resize(at[begin + k].length);
      in.seekg(static_cast<std::streamoff>(at[begin + k].offset));
      in.read(texts[k].data(), static_cast<std::streamsize>(texts[k].size()));
      lines[k] = json::parse(texts[k]);
    }
    timed([&] {
      for (std::size_t k = 0; k < count; ++k) store->add(at[begin + k].index, lines[k], texts[k]);
    });
  }
  const double before = t.wall;
  timed([&] {
    store->finish();
    store.reset();
  });
  t.finish_wall = t.wall - before;
  return t;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void remove_library(const std::filesystem::path& path) {
  for (const char* tail : {"", "-wal", "-shm", ".finished"}) std::filesystem::remove(path.string() + tail);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3 || argc > 4) {
    std::fprintf(stderr, "usage: %s OBJECT.json LIBRARY.jsonl [REPEATS]\n", argv[0]);
    return 2;
  }
  try {
    const std::string library_file = argv[2];
    const int repeats = argc == 4 ? std::stoi(argv[3]) : 3;
    const LibraryRun run = run_of(argv[1], library_file);
    const std::vector<LineAt> at = in_run_order(library_file, run.object.polygon.size());
    const std::filesystem::path dir = std::filesystem::path(library_file).parent_path();
    const std::filesystem::path jsonl = dir / "bench-replay.jsonl", sqlite = dir / "bench-replay.sqlite";
    std::vector<double> wall[2], cpu[2];
    for (int r = 0; r < repeats; ++r)
      for (int k = 0; k < 2; ++k) {
        const std::filesystem::path& out = k == 0 ? jsonl : sqlite;
        remove_library(out);
        const Times t = replay(
            [&] { return k == 0 ? jsonl_store(out.string(), run) : sqlite_store(out.string(), run); }, at,
            library_file);
        wall[k].push_back(t.wall);
        cpu[k].push_back(t.cpu);
        std::printf("stores: %-10s wall %7.2f s (the end %.2f s)  cpu %7.2f s  %6.0f MB\n",
                    k == 0 ? "JSON Lines" : "SQLite", t.wall, t.finish_wall, t.cpu,
                    static_cast<double>(std::filesystem::file_size(out)) / 1e6);
        std::fflush(stdout);
        remove_library(out);
      }
    std::printf("stores: SQLite / JSON Lines, medians of %d: wall %.2fx, cpu %.2fx\n", repeats,
                median(wall[1]) / median(wall[0]), median(cpu[1]) / median(cpu[0]));
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", argv[0], e.what());
    return 1;
  }
}
