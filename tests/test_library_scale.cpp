// Libraries at scale (docs/library.md): assignment indices, streamed and
// ranked lines equal to the in-memory ranking, --top, --details, SQLite
// libraries (query, merge, resume), runs killed at random moments, and two
// runs writing one library at once.
//
// The libraries the tests compare against are built once per test process
// (baseline()); a test that does not depend on the library's size uses the
// hexagon's (126 assignments), and the kill test and the SQLite library's
// queries the 12-gon's (1365).

#include <signal.h>
#include <sqlite3.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <thread>

#include "fcregions/library.hpp"
#include "library/library_json.hpp"
#include "library/sqlite_row_writer.hpp"
#include "io/result_json.hpp"
#include "support/random_problems.hpp"
#include "support/run_cli.hpp"

using namespace fcregions;
using fcregions::test::run_cli;
using fcregions::test::shipped_problem;
using fcregions::test::slurp;
using fcregions::test::complete_lines_of;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const std::string k12gon = shipped_problem("regular-12gon.json");
const std::string kHexagon = shipped_problem("global-hexagon-alternate-edges.json");

// The lines with "seconds" (wall time, the one field that may differ) removed.
std::vector<std::string> without_seconds(const std::vector<std::string>& lines) {
  std::vector<std::string> out;
  for (const std::string& line : lines) {
    json j = json::parse(line);
    j.erase("seconds");
    out.push_back(j.dump());
  }
  return out;
}
std::vector<std::string> without_seconds(const std::string& text) { return without_seconds(complete_lines_of(text)); }

// The heuristic builds the 12-gon library of four fingers in about a second,
// the hexagon's in a tenth of one.
std::string library_command(const std::string& object, const std::string& extra) {
  return "library " + object + " --fingers 4 --method heuristic " + extra;
}
std::string library_command(const std::string& extra) { return library_command(k12gon, extra); }

// An uninterrupted run's library of `object` (library_command, one thread),
// built once per test process.
struct Baseline {
  std::string file;
  std::vector<std::string> lines;
  double seconds = 0;  // the run's wall time
};
const Baseline& baseline(const std::string& object) {
  static std::map<std::string, Baseline> built;
  if (const auto it = built.find(object); it != built.end()) return it->second;
  static const fs::path dir = test::scratch_dir("library-baselines");
  Baseline b;
  b.file = (dir / (fs::path(object).stem().string() + ".jsonl")).string();
  const auto start = std::chrono::steady_clock::now();
  const test::CliRun run = run_cli(library_command(object, "--jobs 1 --out " + b.file));
  b.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  INFO(run.err);
  REQUIRE(run.status == 0);
  b.lines = complete_lines_of(slurp(b.file));
  return built.emplace(object, b).first->second;
}

// The first `k` lines.
std::vector<std::string> first(const std::vector<std::string>& lines, std::size_t k) {
  return {lines.begin(), lines.begin() + static_cast<std::ptrdiff_t>(std::min(k, lines.size()))};
}

// Every line of the SQLite library, ranked, as `query` prints them.
std::string sqlite_lines(const fs::path& db) {
  const test::CliRun q = run_cli("query " + db.string() + " --top 0 --json");
  INFO(q.err);
  CHECK(q.status == 0);
  return q.out;
}

// The lines of a library of either kind, ranked.
std::string library_lines(const fs::path& out) {
  return out.extension() == ".sqlite" ? sqlite_lines(out) : slurp(out);
}

// The rows an SQL query of an SQLite file answers, each column as text.
std::vector<std::vector<std::string>> sql_rows(const fs::path& db, const std::string& query) {
  sqlite3* handle = nullptr;
  REQUIRE(sqlite3_open_v2(db.c_str(), &handle, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) == SQLITE_OK);
  std::vector<std::vector<std::string>> rows;
  auto collect = [](void* into, int columns, char** values, char**) {
    auto& out = *static_cast<std::vector<std::vector<std::string>>*>(into);
    out.emplace_back();
    for (int c = 0; c < columns; ++c) out.back().push_back(values[c] ? values[c] : "NULL");
    return 0;
  };
  char* error = nullptr;
  const int rc = sqlite3_exec(handle, query.c_str(), collect, &rows, &error);
  INFO(query << ": " << (error ? error : ""));
  sqlite3_free(error);
  sqlite3_close(handle);
  REQUIRE(rc == SQLITE_OK);
  return rows;
}

// The summary's counts: "library: 126 assignments, 60 pruned, 66 with regions, 0 without".
std::string counts_of(const std::string& err) { return err.substr(0, err.find(';')); }

// The files of `dir` whose names end in ".tmp" (a replacement's temporaries).
std::vector<std::string> temporaries_in(const fs::path& dir) {
  std::vector<std::string> found;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().extension() == ".tmp") found.push_back(entry.path().filename().string());
  return found;
}

ino_t inode_of(const fs::path& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 ? st.st_ino : 0;
}

// Starts `fcregions ARGS` (output discarded) and returns its process id.
pid_t spawn_cli(const std::string& args) {
  const std::string command = "exec " + test::cli_path() + " " + args + " >/dev/null 2>&1 </dev/null";
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

// Starts `fcregions ARGS` and stops it (SIGSTOP) as soon as `file` has
// bytes in it: a run caught in the middle of writing it. Returns its
// process id, or -1 when the run ended before it could be stopped.
pid_t stopped_while_writing(const std::string& args, const fs::path& file) {
  const pid_t pid = spawn_cli(args);
  std::error_code ec;
  while (!(fs::exists(file, ec) && fs::file_size(file, ec) > 0)) {
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) return -1;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  ::kill(pid, SIGSTOP);
  int status = 0;
  ::waitpid(pid, &status, WUNTRACED);
  return WIFSTOPPED(status) ? pid : -1;
}

}  // namespace

TEST_CASE("assignment_index is the position in the lexicographic order, and assignment_at its inverse") {
  for (std::size_t n = 1; n <= 7; ++n)
    for (std::size_t fingers = 1; fingers <= 5; ++fingers) {
      INFO(n << " edges, " << fingers << " fingers");
      const std::vector<Assignment> all = edge_assignments(n, fingers);
      for (std::size_t k = 0; k < all.size(); ++k) {
        CHECK(assignment_index(all[k], n) == k);
        CHECK(assignment_at(k, n, fingers) == all[k]);
      }
    }
  // The 100-gon with four fingers, without enumerating its 4 421 275
  // assignments: the last is [99, 99, 99, 99], and the successor of each
  // sampled list (raise the last entry that can rise, level the rest with it)
  // has the next index.
  const std::size_t n = 100, fingers = 4;
  CHECK(assignment_index({99, 99, 99, 99}, n) == assignment_count(n, fingers) - 1);
  std::mt19937_64 random(16);
  for (int trial = 0; trial < 1000; ++trial) {
    const std::uint64_t k = random() % (assignment_count(n, fingers) - 1);
    Assignment a = assignment_at(k, n, fingers);
    INFO(json(a).dump());
    CHECK(std::is_sorted(a.begin(), a.end()));
    CHECK(assignment_index(a, n) == k);
    std::size_t i = fingers;
    while (a[i - 1] == n - 1) --i;
    std::fill(a.begin() + static_cast<std::ptrdiff_t>(i - 1), a.end(), a[i - 1] + 1);
    CHECK(assignment_at(k + 1, n, fingers) == a);
  }
}

TEST_CASE("the streamed library file is the in-memory ranking of solve_library, byte for byte but seconds") {
  const Problem object = load_object(k12gon);
  const fs::path dir = test::scratch_dir("library-stream");
  for (const char* method : {"heuristic", "global"}) {
    INFO(method);
    std::vector<std::string> expected;
    for (const LibraryEntry& e :
         solve_library(object, edge_assignments(12, 3), LibraryOptions{*method_from_string(method), std::nullopt, 1, {}, std::nullopt}))
      expected.push_back(to_json(e, object).dump());
    const std::string file = (dir / (std::string(method) + ".jsonl")).string();
    const test::CliRun run = run_cli("library " + k12gon + " --fingers 3 --jobs 2 --method " + method + " --out " + file);
    REQUIRE(run.status == 0);
    CHECK(without_seconds(slurp(file)) == without_seconds(expected));
    // On stdout, through a temporary file, the same lines.
    const test::CliRun out = run_cli("library " + k12gon + " --fingers 3 --method " + method);
    CHECK(without_seconds(out.out) == without_seconds(expected));
  }
}

TEST_CASE("the library file equals the one the previous, in-memory implementation wrote") {
  // tests/fixtures/library-regular-12gon-2-global.jsonl was written by
  // `fcregions library problems/regular-12gon.json --fingers 2 --method
  // global` built at commit a70d1ea, which held every line until it ranked
  // them; rewritten when the dependent-set rows changed in their last digits
  // (accurate cross products, cone rows): the same 78 lines, min lengths
  // within 1.2e-15 relative, six ties between symmetric assignments ranked
  // in another order. Lines carry `quality` since (issue 11), which the
  // fixture predates: it is compared without it.
  const std::string fixture =
      slurp(fs::path(test::source_dir()) / "tests" / "fixtures" / "library-regular-12gon-2-global.jsonl");
  REQUIRE(complete_lines_of(fixture).size() == 78);
  const test::CliRun run = run_cli("library " + k12gon + " --fingers 2 --method global");
  REQUIRE(run.status == 0);
  std::vector<std::string> without_quality;
  for (const std::string& line : without_seconds(run.out)) {
    json j = json::parse(line);
    CHECK((j["status"] == "found") == j.contains("quality"));
    j.erase("quality");
    without_quality.push_back(j.dump());
  }
  CHECK(without_quality == without_seconds(fixture));
}


TEST_CASE("library --top K keeps the K best lines, on stdout, in a JSON Lines file and in an SQLite library") {
  const Baseline& all = baseline(kHexagon);
  REQUIRE(all.lines.size() == 126);
  const fs::path dir = test::scratch_dir("library-top");
  for (const std::uint64_t top : {1u, 17u, 126u, 5000u}) {
    INFO("top " << top);
    const std::string flag = "--top " + std::to_string(top);
    const std::vector<std::string> best = without_seconds(first(all.lines, top));
    const test::CliRun out = run_cli(library_command(kHexagon, flag));
    CHECK(out.status == 0);
    CHECK(without_seconds(out.out) == best);
    for (const char* ext : {".jsonl", ".sqlite"}) {
      const fs::path file = dir / ("top" + std::to_string(top) + ext);
      CHECK(run_cli(library_command(kHexagon, flag + " --out " + file.string())).status == 0);
      CHECK(without_seconds(library_lines(file)) == best);
    }
  }
}

TEST_CASE("a finished run solves nothing again, with or without --top, and a run that wants more than a --top run kept "
          "solves what it dropped") {
  const Baseline& all = baseline(kHexagon);
  const fs::path dir = test::scratch_dir("library-finished");
  for (const char* ext : {".jsonl", ".sqlite"}) {
    const fs::path out = dir / (std::string("lib") + ext);
    const fs::path record = out.string() + ".finished";  // a JSON Lines file's, beside it
    INFO(out);
    auto run = [&](const std::string& flags, const std::string& resumed_solved, std::size_t lines) {
      const test::CliRun r = run_cli(library_command(kHexagon, flags + " --out " + out.string()));
      INFO(flags << ": " << r.err);
      CHECK(r.status == 0);
      // The counts are the whole run's, however many lines it kept.
      CHECK(counts_of(r.err) == "library: 126 assignments, 60 pruned, 66 with regions, 0 without");
      CHECK_THAT(r.err, Catch::Contains("; " + resumed_solved + " solved in "));
      CHECK(without_seconds(library_lines(out)) == without_seconds(first(all.lines, lines)));
      CHECK(temporaries_in(dir).empty());
    };
    run("--top 17", "0 resumed, 126", 17);
    CHECK(fs::exists(record) == (std::string(ext) == ".jsonl"));
    const std::string bytes = slurp(out);
    const ino_t inode = inode_of(out);
    run("--top 17", "126 resumed, 0", 17);
    CHECK(slurp(out) == bytes);      // nothing written
    CHECK(inode_of(out) == inode);   // nor replaced
    run("--top 5", "126 resumed, 0", 5);  // the 5 best are among the 17 best
    run("--top 17", "5 resumed, 121", 17);
    run("", "17 resumed, 109", 126);
    CHECK_FALSE(fs::exists(record));
    const std::string whole = slurp(out);
    const ino_t whole_inode = inode_of(out);
    run("", "126 resumed, 0", 126);
    CHECK(slurp(out) == whole);
    CHECK(inode_of(out) == whole_inode);
  }
}

TEST_CASE("library --details summary and none drop the method's constructions, and a file of one level is another run's "
          "for the others") {
  const Baseline& all = baseline(kHexagon);
  const fs::path dir = test::scratch_dir("library-details");
  // The fields every line has whatever its details (docs/formats.md).
  const std::set<std::string> core{"problem", "method",  "status", "reason", "refusal", "min_length",
                                   "regions", "certified", "seconds", "edges", "friction", "pruned"};
  for (const char* details : {"summary", "none"}) {
    INFO(details);
    const test::CliRun run = run_cli(library_command(kHexagon, "--details " + std::string(details)));
    CHECK(run.status == 0);
    std::vector<std::string> expected;
    for (const std::string& line : all.lines) {
      json j = json::parse(line);
      for (auto it = j.begin(); it != j.end();) {
        const bool counter = it->is_number() || it->is_string() || it->is_boolean() ||
                             (it->is_object() && std::all_of(it->begin(), it->end(), [](const json& v) {
                                return v.is_number() || v.is_string() || v.is_boolean();
                              }));
        const bool kept = core.count(it.key()) || (std::string(details) == "summary" && counter);
        it = kept ? std::next(it) : j.erase(it);
      }
      // The quality keeps its numbers, not its arrays (the worst grasp, the direction).
      if (json::parse(line).contains("quality")) {
        const json q = json::parse(line)["quality"];
        j["quality"] = {{"epsilon", q["epsilon"]}, {"torque_scale", q["torque_scale"]}};
      }
      j["details"] = details;
      expected.push_back(j.dump());
    }
    CHECK(without_seconds(run.out) == without_seconds(expected));
    CHECK(run.out.size() < slurp(all.file).size());
  }
  const std::string none_file = (dir / "none.jsonl").string();
  REQUIRE(run_cli(library_command(kHexagon, "--details none --out " + none_file)).status == 0);
  const std::string before = slurp(none_file);
  for (const char* details : {"summary", "full"}) {
    const test::CliRun refused =
        run_cli(library_command(kHexagon, "--details " + std::string(details) + " --out " + none_file));
    CHECK(refused.status == 2);
    CHECK_THAT(refused.err, Catch::Contains("line 1: was written for another run"));
    CHECK(slurp(none_file) == before);
  }
}

TEST_CASE("an SQLite library holds the JSON Lines library, query answers equal a scan of it") {
  const Baseline& all = baseline(k12gon);
  const std::vector<std::string>& lines = all.lines;
  REQUIRE(lines.size() == 1365);
  static const fs::path dir = test::scratch_dir("library-sqlite");
  static const fs::path db = dir / "lib.sqlite";
  static const bool built = run_cli(library_command("--jobs 2 --out " + db.string())).status == 0;
  REQUIRE(built);
  CHECK(without_seconds(sqlite_lines(db)) == without_seconds(lines));

  SECTION("resumed, nothing is solved again; another run's library is refused and left alone") {
    const test::CliRun again = run_cli(library_command("--out " + db.string()));
    CHECK(again.status == 0);
    CHECK_THAT(again.err, Catch::Contains("1365 resumed, 0 solved"));
    const std::string before = slurp(db);
    for (const std::string& flags : {std::string("--friction 0.5"), std::string("--shard 1/2"),
                                     std::string("--details none")}) {
      INFO(flags);
      const test::CliRun other = run_cli(library_command(flags + " --out " + db.string()));
      CHECK(other.status == 2);
      CHECK_THAT(other.err, Catch::StartsWith("error: " + db.string() + ": meta."));
      CHECK(slurp(db) == before);
    }
    // A JSON Lines file named .sqlite is not a library, for any command.
    const std::string text_file = (dir / "text.sqlite").string();
    std::ofstream(text_file) << lines[0] << "\n";
    for (const std::string& command : {library_command("--out " + text_file), "query " + text_file,
                                       "library-merge " + (dir / "m.sqlite").string() + " " + text_file}) {
      INFO(command);
      const test::CliRun text = run_cli(command);
      CHECK(text.status == 2);
      CHECK_THAT(text.err, Catch::StartsWith("error: " + text_file + ": "));
      CHECK(slurp(text_file) == lines[0] + "\n");
    }
    CHECK_FALSE(fs::exists(dir / "m.sqlite"));
  }

  SECTION("its regions column is the line's regions, its rank and edge indices are built, its meta says finished") {
    for (const auto& row : sql_rows(db, "SELECT line, regions FROM assignments"))
      CHECK(json::parse(row[1]) == json::parse(row[0])["regions"]);
    const auto indices = sql_rows(db, "SELECT name FROM sqlite_master WHERE type = 'index' AND sql IS NOT NULL "
                                      "ORDER BY name");
    CHECK(indices == std::vector<std::vector<std::string>>{{"assignment_edges_edge"}, {"assignments_rank"}});
    const auto finished = sql_rows(db, "SELECT value FROM meta WHERE key = 'finished'");
    REQUIRE(finished.size() == 1);
    CHECK(json::parse(finished[0][0]) ==
          json{{"top", 0}, {"lines", 1365}, {"pruned", 420}, {"found", 945}, {"refused", 0}});
  }

  SECTION("query answers equal a full scan of the JSON Lines file, on random queries") {
    // What a scan needs of each line, read once.
    struct Scanned {
      std::multiset<std::size_t> edges;
      double min_length;
      bool found;
      std::string text;  // without seconds
    };
    std::vector<Scanned> scan;
    for (const std::string& line : lines) {
      const json j = json::parse(line);
      const std::vector<std::size_t> have = j["edges"].get<std::vector<std::size_t>>();
      scan.push_back({{have.begin(), have.end()}, j["min_length"].get<double>(), j["status"] == "found",
                      without_seconds(std::vector<std::string>{line})[0]});
    }
    std::mt19937 random(16);
    for (int trial = 0; trial < 40; ++trial) {
      std::multiset<std::size_t> edges;  // up to three, repeats allowed
      for (std::size_t k = random() % 4; k > 0; --k) edges.insert(random() % 12);
      std::string args;
      for (std::size_t e : edges) args += " --edge " + std::to_string(e);
      std::optional<double> min_length;
      if (random() % 2) {
        min_length = std::uniform_real_distribution<double>(0.0, 0.06)(random);
        args += " --min-length " + json(*min_length).dump();
      }
      const std::uint64_t top = std::vector<std::uint64_t>{0, 1, 5, 50}[random() % 4];
      args += " --top " + std::to_string(top);
      INFO("query" << args);
      std::vector<std::string> expected;
      bool found = false;
      for (const Scanned& line : scan) {
        bool match = !min_length || line.min_length >= *min_length;
        for (std::size_t e : edges) match = match && line.edges.count(e) >= edges.count(e);
        if (!match || (top > 0 && expected.size() == top)) continue;
        expected.push_back(line.text);
        found = found || line.found;
      }
      const test::CliRun q = run_cli("query " + db.string() + args + " --json");
      CHECK(q.status == (found ? 0 : 1));
      CHECK(without_seconds(q.out) == expected);
      // The table has its header and a row per match (asked of every fourth
      // query: its rows are the JSON's).
      if (trial % 4 == 0) CHECK(complete_lines_of(run_cli("query " + db.string() + args).out).size() == expected.size() + 1);
    }
  }
}

TEST_CASE("sharded SQLite libraries merged equal the unsharded one, and shards of another run are refused") {
  const Baseline& all = baseline(kHexagon);
  const fs::path dir = test::scratch_dir("library-merge");
  std::vector<std::string> shards;
  for (int i = 1; i <= 3; ++i) {
    shards.push_back((dir / ("shard" + std::to_string(i) + ".sqlite")).string());
    REQUIRE(run_cli(library_command(kHexagon, "--shard " + std::to_string(i) + "/3 --out " + shards.back())).status ==
            0);
  }
  const fs::path merged = dir / "merged.sqlite";
  const test::CliRun merge =
      run_cli("library-merge " + merged.string() + " " + shards[0] + " " + shards[1] + " " + shards[2]);
  INFO(merge.err);
  REQUIRE(merge.status == 0);
  CHECK(without_seconds(sqlite_lines(merged)) == without_seconds(all.lines));
  CHECK(temporaries_in(dir).empty());
  // Complete, it is the unsharded run's library: resumed, nothing is solved.
  const test::CliRun resumed = run_cli(library_command(kHexagon, "--out " + merged.string()));
  CHECK(resumed.status == 0);
  CHECK_THAT(resumed.err, Catch::Contains("126 resumed, 0 solved"));

  const std::string other = (dir / "other.sqlite").string();
  REQUIRE(run_cli(library_command(kHexagon, "--friction 0.5 --shard 3/3 --out " + other)).status <= 1);
  for (const std::string& args :
       {shards[0] + " " + shards[1] + " " + other, shards[0] + " " + shards[0], shards[0] + " " + merged.string()}) {
    INFO(args);
    const fs::path out = dir / "refused.sqlite";
    const test::CliRun refused = run_cli("library-merge " + out.string() + " " + args);
    CHECK(refused.status == 2);
    CHECK(std::count(refused.err.begin(), refused.err.end(), '\n') == 1);
    CHECK_FALSE(fs::exists(out));
  }
  CHECK(run_cli("library-merge " + merged.string() + " " + shards[0]).status == 2);  // OUT exists
  CHECK(temporaries_in(dir).empty());
}

TEST_CASE("a killed merge leaves nothing that the next merge does not remove, and that merge succeeds") {
  const Baseline& all = baseline(kHexagon);
  const fs::path dir = test::scratch_dir("library-merge-killed");
  std::string shards;
  for (int i = 1; i <= 3; ++i) {
    const std::string shard = (dir / ("shard" + std::to_string(i) + ".sqlite")).string();
    REQUIRE(run_cli(library_command(kHexagon, "--shard " + std::to_string(i) + "/3 --out " + shard)).status == 0);
    shards += " " + shard;
  }
  const fs::path merged = dir / "merged.sqlite";
  const std::string merge = "library-merge " + merged.string() + shards;
  // Merges killed at random moments of their run (a merge takes some
  // milliseconds: some die while they write), each one's leftovers there
  // when the next starts.
  std::mt19937 random(26);
  std::uniform_int_distribution<int> moment(0, 20000);  // microseconds
  for (int k = 0; k < 10; ++k) {
    const pid_t pid = spawn_cli(merge);
    REQUIRE(pid > 0);
    std::this_thread::sleep_for(std::chrono::microseconds(moment(random)));
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    if (!WIFSIGNALED(status)) fs::remove(merged);  // it ended first: merge again
  }
  // What a merge killed while it writes leaves, for certain: a temporary
  // holding part of a library, its journal, and (the merge's lock) an
  // empty OUT; without and with that OUT.
  for (const bool empty_out : {false, true}) {
    INFO("an empty OUT there: " << empty_out);
    fs::remove(merged);
    if (empty_out) std::ofstream(merged.string()).flush();
    fs::copy_file(dir / "shard1.sqlite", merged.string() + ".Kil1ed.tmp", fs::copy_options::overwrite_existing);
    std::ofstream(merged.string() + ".Kil1ed.tmp-journal") << "journal";
    const test::CliRun last = run_cli(merge);
    INFO(last.err);
    REQUIRE(last.status == 0);
    CHECK(without_seconds(sqlite_lines(merged)) == without_seconds(all.lines));
    std::vector<std::string> left;
    for (const auto& entry : fs::directory_iterator(dir))
      if (entry.path().filename().string().rfind("merged.sqlite.", 0) == 0) left.push_back(entry.path().string());
    CHECK(left.empty());
  }
}

TEST_CASE("a merge into a library that a run is writing is refused in one line, and the run ends as if alone") {
  const Baseline& alone = baseline(kHexagon);
  const fs::path dir = test::scratch_dir("library-merge-lock");
  const std::string shard = (dir / "shard.sqlite").string();
  REQUIRE(run_cli(library_command(kHexagon, "--shard 1/2 --out " + shard)).status == 0);
  const fs::path out = dir / "lib.sqlite";
  const std::string command = library_command(kHexagon, "--jobs 1 --out " + out.string());
  pid_t run = -1;
  for (int attempt = 0; attempt < 5 && run < 0; ++attempt) {  // a run may end before it is caught
    fs::remove(out);
    run = stopped_while_writing(command, out);
  }
  REQUIRE(run > 0);
  const std::string before = slurp(out);
  const test::CliRun merge = run_cli("library-merge " + out.string() + " " + shard);
  CHECK(merge.status == 2);
  CHECK(merge.err == "error: " + out.string() +
                         ": is being written by another run, which holds its lock; wait for it to end, or merge into "
                         "another file\n");
  CHECK(slurp(out) == before);
  ::kill(run, SIGCONT);
  int status = 0;
  ::waitpid(run, &status, 0);
  CHECK((WIFEXITED(status) && WEXITSTATUS(status) == 0));
  CHECK(without_seconds(library_lines(out)) == without_seconds(alone.lines));
  CHECK(temporaries_in(dir).empty());
}

TEST_CASE("an SQLite library of the earlier schema (regions stored, edges keyed by edge) resumes and finishes") {
  const Baseline& all = baseline(kHexagon);
  const fs::path dir = test::scratch_dir("library-old-schema");
  const fs::path now = dir / "now.sqlite", old = dir / "old.sqlite";
  REQUIRE(run_cli(library_command(kHexagon, "--out " + now.string())).status == 0);
  // The schema of the builds before the regions were generated from the
  // line; half the rows, and a meta without `finished`.
  sql_rows(old, R"(
CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL) WITHOUT ROWID;
CREATE TABLE assignments (id INTEGER PRIMARY KEY, edges TEXT NOT NULL, status TEXT NOT NULL, found INTEGER NOT NULL,
  certified INTEGER NOT NULL, pruned INTEGER NOT NULL, min_length REAL NOT NULL, method TEXT NOT NULL,
  friction REAL NOT NULL, regions TEXT NOT NULL, line TEXT NOT NULL);
CREATE INDEX assignments_rank ON assignments (found DESC, min_length DESC, id);
CREATE INDEX assignments_status ON assignments (status);
CREATE INDEX assignments_run ON assignments (method, friction);
CREATE TABLE assignment_edges (edge INTEGER NOT NULL, id INTEGER NOT NULL, fingers INTEGER NOT NULL,
  PRIMARY KEY (edge, id)) WITHOUT ROWID;
CREATE INDEX assignment_edges_id ON assignment_edges (id);
ATTACH DATABASE ')" + now.string() + R"(' AS now;
INSERT INTO meta SELECT key, value FROM now.meta WHERE key != 'finished';
INSERT INTO assignments SELECT id, edges, status, found, certified, pruned, min_length, method, friction, regions, line
  FROM now.assignments WHERE id % 2 = 0;
INSERT INTO assignment_edges SELECT edge, id, fingers FROM now.assignment_edges WHERE id % 2 = 0;)");
  const test::CliRun resumed = run_cli(library_command(kHexagon, "--out " + old.string()));
  INFO(resumed.err);
  CHECK(resumed.status == 0);
  CHECK_THAT(resumed.err, Catch::Contains("63 resumed, 63 solved"));
  CHECK(without_seconds(sqlite_lines(old)) == without_seconds(all.lines));
  for (const auto& row : sql_rows(old, "SELECT line, regions FROM assignments"))
    CHECK(json::parse(row[1]) == json::parse(row[0])["regions"]);
  CHECK(sql_rows(old, "SELECT count(*) FROM assignment_edges")[0][0] ==
        sql_rows(now, "SELECT count(*) FROM assignment_edges")[0][0]);
}

TEST_CASE("a library run killed at twenty random moments and resumed equals an uninterrupted run") {
  // The 12-gon's 1365 assignments; the hexagon's 126 when the cases are
  // scaled down, as under the sanitizers, where every run costs ten times as much.
  const bool small = test::case_scale < 1;
  const std::string object = small ? kHexagon : k12gon;
  const std::size_t assignments = small ? 126 : 1365;
  const Baseline& reference = baseline(object);
  const std::vector<std::string> expected = without_seconds(reference.lines);
  const fs::path dir = test::scratch_dir("library-kill");
  std::mt19937 random(16);
  // Each run is killed within a tenth of an uninterrupted run's time, and
  // resumed: twenty kills take about one run's work, at every stage of it.
  std::uniform_real_distribution<double> moment(0.0, reference.seconds / 10);
  for (const char* name : {"killed.jsonl", "killed.sqlite"}) {
    const fs::path out = dir / name;
    INFO(out);
    int killed = 0;
    for (int k = 0; k < 20; ++k) {
      const pid_t pid = spawn_cli(library_command(object, "--jobs 2 --out " + out.string()));
      REQUIRE(pid > 0);
      std::this_thread::sleep_for(std::chrono::duration<double>(moment(random)));
      ::kill(pid, SIGKILL);
      int status = 0;
      ::waitpid(pid, &status, 0);
      killed += WIFSIGNALED(status);
    }
    CHECK(killed >= 10);  // most runs die before they end
    const test::CliRun last = run_cli(library_command(object, "--jobs 2 --out " + out.string()));
    INFO(last.err);
    CHECK(last.status == 0);
    const std::string text = library_lines(out);
    // Every assignment once, and the lines the uninterrupted run's.
    std::set<std::string> edges;
    for (const std::string& line : complete_lines_of(text)) edges.insert(json::parse(line).at("edges").dump());
    CHECK(edges.size() == assignments);
    CHECK(without_seconds(text) == expected);
    CHECK(temporaries_in(dir).empty());
  }
}

TEST_CASE("a second run writing a library that a run is writing is refused in one line, and the first ends as if "
          "alone") {
  const Baseline& alone = baseline(kHexagon);
  const fs::path dir = test::scratch_dir("library-lock");
  for (const char* name : {"lib.jsonl", "lib.sqlite"}) {
    const fs::path out = dir / name;
    INFO(out);
    const std::string command = library_command(kHexagon, "--jobs 1 --out " + out.string());
    pid_t first = -1;
    for (int attempt = 0; attempt < 5 && first < 0; ++attempt) {  // a run may end before it is caught
      fs::remove(out);
      first = stopped_while_writing(command, out);
    }
    REQUIRE(first > 0);
    const std::string before = slurp(out);
    const test::CliRun second = run_cli(command);
    CHECK(second.status == 2);
    CHECK(second.err == "error: " + out.string() +
                            ": is being written by another run, which holds its lock; wait for it to end, or use "
                            "another --out\n");
    CHECK(slurp(out) == before);
    ::kill(first, SIGCONT);
    int status = 0;
    ::waitpid(first, &status, 0);
    CHECK((WIFEXITED(status) && WEXITSTATUS(status) == 0));
    CHECK(without_seconds(library_lines(out)) == without_seconds(alone.lines));
    // Once it has ended, the library is anyone's.
    const test::CliRun after = run_cli(command);
    CHECK(after.status == 0);
    CHECK_THAT(after.err, Catch::Contains("126 resumed, 0 solved"));
  }
}

TEST_CASE("the SQLite row writer's buffer sorts its rows by id, each with its own texts and rows of assignment_edges") {
  // Rows handed over out of order, as two workers finish them: row id k has
  // the texts "e<k>", "s<k>", "l<k>" and k % 3 + 1 rows of assignment_edges
  // (edge 10 k + j, j + 1 fingers).
  const std::vector<std::int64_t> ids = {7, 2, 9, 3, 0, 8};
  RowBuffer buffer;
  std::vector<std::string> texts;  // the views' storage, for each row
  texts.reserve(3 * ids.size());
  for (std::int64_t id : ids) {
    LibraryRow row;
    row.id = id;
    const std::string k = std::to_string(id);
    texts.push_back("e" + k);
    row.edges = texts.back();
    texts.push_back("s" + k);
    row.status = texts.back();
    texts.push_back("l" + k);
    row.line = texts.back();
    row.min_length = 0.5 * static_cast<double>(id);
    for (std::int64_t j = 0; j <= id % 3; ++j) row.on_edge.emplace_back(10 * id + j, j + 1);
    buffer.add(row);
  }
  std::vector<RowBuffer::EdgeRow> spare;
  buffer.sort_by_id(spare);
  std::vector<std::int64_t> sorted = ids;
  std::sort(sorted.begin(), sorted.end());
  REQUIRE(buffer.rows.size() == sorted.size());
  std::size_t next_edge = 0;  // each row's rows of assignment_edges follow the previous row's
  for (std::size_t r = 0; r < sorted.size(); ++r) {
    const RowBuffer::Row& row = buffer.rows[r];
    const std::int64_t id = sorted[r];
    const std::string k = std::to_string(id);
    CHECK(row.id == id);
    CHECK(row.min_length == 0.5 * static_cast<double>(id));
    CHECK(buffer.view(row.edges, row.status) == "e" + k);
    CHECK(buffer.view(row.status, row.line) == "s" + k);
    CHECK(buffer.view(row.line, row.regions) == "l" + k);
    CHECK(row.on_edge_begin == next_edge);
    REQUIRE(row.on_edge_end - row.on_edge_begin == static_cast<std::size_t>(id % 3 + 1));
    for (std::size_t e = row.on_edge_begin; e < row.on_edge_end; ++e) {
      const auto j = static_cast<std::int64_t>(e - row.on_edge_begin);
      CHECK(buffer.on_edge[e].id == id);
      CHECK(buffer.on_edge[e].edge == 10 * id + j);
      CHECK(buffer.on_edge[e].fingers == j + 1);
    }
    next_edge = row.on_edge_end;
  }
  CHECK(next_edge == buffer.on_edge.size());
}
