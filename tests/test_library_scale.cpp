// Libraries at scale (docs/library.md): assignment indices, streamed and
// ranked lines equal to the in-memory ranking, --top, --details, SQLite
// libraries (query, merge, resume) and runs killed at random moments.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <thread>

#include "fcregions/library.hpp"
#include "library/library_json.hpp"
#include "io/result_json.hpp"
#include "support/run_cli.hpp"

using namespace fcregions;
using fcregions::test::run_cli;
using fcregions::test::shipped_problem;
using fcregions::test::slurp;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const std::string k12gon = shipped_problem("regular-12gon.json");

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t begin = 0;
  for (std::size_t end; (end = text.find('\n', begin)) != std::string::npos; begin = end + 1)
    lines.push_back(text.substr(begin, end - begin));
  return lines;
}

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
std::vector<std::string> without_seconds(const std::string& text) { return without_seconds(lines_of(text)); }

// The heuristic builds the 12-gon library of four fingers in about a second.
std::string library_command(const std::string& extra) {
  return "library " + k12gon + " --fingers 4 --method heuristic " + extra;
}

// Every line of the SQLite library, ranked, as `query` prints them.
std::string sqlite_lines(const fs::path& db) {
  const test::CliRun q = run_cli("query " + db.string() + " --top 0 --json");
  INFO(q.err);
  CHECK(q.status == 0);
  return q.out;
}

// Starts `fcregions ARGS` (output discarded) and returns its process id.
pid_t spawn_cli(const std::string& args) {
  const std::string command = "exec " + std::string(FCREGIONS_CLI) + " " + args + " >/dev/null 2>&1 </dev/null";
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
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
         solve_library(object, edge_assignments(12, 3), LibraryOptions{*method_from_string(method), std::nullopt, 1}))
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
      slurp(fs::path(FCREGIONS_SOURCE_DIR) / "tests" / "fixtures" / "library-regular-12gon-2-global.jsonl");
  REQUIRE(lines_of(fixture).size() == 78);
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

TEST_CASE("library --top K keeps the K best lines, and --details summary and none drop the method's constructions") {
  const fs::path dir = test::scratch_dir("library-top");
  const std::string full_file = (dir / "full.jsonl").string();
  REQUIRE(run_cli(library_command("--out " + full_file)).status == 0);
  const std::vector<std::string> full = lines_of(slurp(full_file));
  REQUIRE(full.size() == 1365);

  SECTION("--top") {
    for (const std::uint64_t top : {1u, 17u, 1365u, 5000u}) {
      INFO("top " << top);
      const std::vector<std::string> best(full.begin(), full.begin() + std::min<std::size_t>(top, full.size()));
      const test::CliRun jsonl = run_cli(library_command("--top " + std::to_string(top)));
      CHECK(jsonl.status == 0);
      CHECK(without_seconds(jsonl.out) == without_seconds(best));
      const fs::path db = dir / ("top" + std::to_string(top) + ".sqlite");
      CHECK(run_cli(library_command("--top " + std::to_string(top) + " --out " + db.string())).status == 0);
      CHECK(without_seconds(sqlite_lines(db)) == without_seconds(best));
    }
  }

  SECTION("--details") {
    // The fields every line has whatever its details (docs/formats.md).
    const std::set<std::string> core{"problem", "method",  "status", "reason", "refusal", "min_length",
                                     "regions", "certified", "seconds", "edges", "friction", "pruned"};
    for (const char* details : {"summary", "none"}) {
      INFO(details);
      const test::CliRun run = run_cli(library_command("--details " + std::string(details)));
      CHECK(run.status == 0);
      std::vector<std::string> expected;
      for (const std::string& line : full) {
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
      CHECK(run.out.size() < slurp(full_file).size());
    }
    // A file of one level is another run's for the others.
    const std::string none_file = (dir / "none.jsonl").string();
    REQUIRE(run_cli(library_command("--details none --out " + none_file)).status == 0);
    const std::string before = slurp(none_file);
    for (const char* details : {"summary", "full"}) {
      const test::CliRun refused = run_cli(library_command("--details " + std::string(details) + " --out " + none_file));
      CHECK(refused.status == 2);
      CHECK_THAT(refused.err, Catch::Contains("line 1: was written for another run"));
      CHECK(slurp(none_file) == before);
    }
  }
}

TEST_CASE("an SQLite library holds the JSON Lines library, query answers equal a scan of it, and shards merge") {
  static const fs::path dir = test::scratch_dir("library-sqlite");
  static const std::string jsonl = (dir / "lib.jsonl").string();
  static const fs::path db = dir / "lib.sqlite";
  static const bool built = run_cli(library_command("--out " + jsonl)).status == 0 &&
                            run_cli(library_command("--jobs 2 --out " + db.string())).status == 0;
  REQUIRE(built);
  const std::vector<std::string> lines = lines_of(slurp(jsonl));
  REQUIRE(lines.size() == 1365);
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

  SECTION("query answers equal a full scan of the JSON Lines file, on random queries") {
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
      for (const std::string& line : lines) {
        const json j = json::parse(line);
        const std::vector<std::size_t> have = j["edges"].get<std::vector<std::size_t>>();
        const std::multiset<std::size_t> held(have.begin(), have.end());
        bool match = !min_length || j["min_length"].get<double>() >= *min_length;
        for (std::size_t e : edges) match = match && held.count(e) >= edges.count(e);
        if (match && (top == 0 || expected.size() < top)) expected.push_back(line);
      }
      const test::CliRun q = run_cli("query " + db.string() + args + " --json");
      CHECK(q.status == (std::any_of(expected.begin(), expected.end(),
                                     [](const std::string& l) { return json::parse(l)["status"] == "found"; })
                             ? 0
                             : 1));
      CHECK(without_seconds(q.out) == without_seconds(expected));
      // The table has its header and a row per match.
      const test::CliRun table = run_cli("query " + db.string() + args);
      CHECK(lines_of(table.out).size() == expected.size() + 1);
    }
  }

  SECTION("sharded libraries merged equal the unsharded one; shards of another run are refused") {
    std::vector<std::string> shards;
    for (int i = 1; i <= 3; ++i) {
      shards.push_back((dir / ("shard" + std::to_string(i) + ".sqlite")).string());
      REQUIRE(run_cli(library_command("--shard " + std::to_string(i) + "/3 --out " + shards.back())).status == 0);
    }
    const fs::path merged = dir / "merged.sqlite";
    const test::CliRun merge = run_cli("library-merge " + merged.string() + " " + shards[0] + " " + shards[1] + " " +
                                       shards[2]);
    INFO(merge.err);
    REQUIRE(merge.status == 0);
    CHECK(without_seconds(sqlite_lines(merged)) == without_seconds(lines));
    // Complete, it is the unsharded run's library: resumed, nothing is solved.
    const test::CliRun resumed = run_cli(library_command("--out " + merged.string()));
    CHECK(resumed.status == 0);
    CHECK_THAT(resumed.err, Catch::Contains("1365 resumed, 0 solved"));

    const std::string other = (dir / "other.sqlite").string();
    REQUIRE(run_cli(library_command("--friction 0.5 --shard 3/3 --out " + other)).status <= 1);
    for (const std::string& args : {shards[0] + " " + shards[1] + " " + other, shards[0] + " " + shards[0],
                                    shards[0] + " " + db.string()}) {
      INFO(args);
      const fs::path out = dir / "refused.sqlite";
      const test::CliRun refused = run_cli("library-merge " + out.string() + " " + args);
      CHECK(refused.status == 2);
      CHECK(std::count(refused.err.begin(), refused.err.end(), '\n') == 1);
      CHECK_FALSE(fs::exists(out));
    }
    CHECK(run_cli("library-merge " + merged.string() + " " + shards[0]).status == 2);  // OUT exists
  }
}

TEST_CASE("a library run killed at ten random moments and resumed equals an uninterrupted run") {
  const fs::path dir = test::scratch_dir("library-kill");
  const std::string reference = (dir / "reference.jsonl").string();
  REQUIRE(run_cli(library_command("--jobs 1 --out " + reference)).status == 0);
  const std::vector<std::string> expected = without_seconds(slurp(reference));
  std::mt19937 random(16);
  for (const char* name : {"killed.jsonl", "killed.sqlite"}) {
    const fs::path out = dir / name;
    INFO(out);
    int killed = 0;
    for (int k = 0; k < 10; ++k) {
      const pid_t pid = spawn_cli(library_command("--jobs 1 --out " + out.string()));
      REQUIRE(pid > 0);
      std::this_thread::sleep_for(std::chrono::milliseconds(20 + random() % 300));
      ::kill(pid, SIGKILL);
      int status = 0;
      ::waitpid(pid, &status, 0);
      killed += WIFSIGNALED(status);
    }
    CHECK(killed > 0);  // most runs die before they end
    const test::CliRun last = run_cli(library_command("--jobs 1 --out " + out.string()));
    INFO(last.err);
    CHECK(last.status == 0);
    const std::string text = fs::path(name).extension() == ".sqlite" ? sqlite_lines(out) : slurp(out);
    CHECK(without_seconds(text) == expected);
  }
}
