// A misspelt field is an error, never a field silently ignored (issue 26):
// every key at every depth of a complete example of each file format
// (tests/fixtures/every-field/, every optional field present), misspelt
// once by each of four one-letter edits, is refused by the format's reader
// with a message naming the misspelt field's path and suggesting the right
// name; and the command says so in one line naming the file, exit 2,
// nothing written.

#include <sqlite3.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>

#include "base/nearest_name.hpp"
#include "io/result_json.hpp"
#include "library/library_json.hpp"
#include "model/problem_json.hpp"
#include "support/run_cli.hpp"

using namespace fcregions;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

const fs::path kFixtures = fs::path(test::source_dir()) / "tests" / "fixtures" / "every-field";

std::string fixture(const std::string& name) { return (kFixtures / name).string(); }

// A key of a document: the object holding it, and the paths the readers
// name that object and the key by ("fingers[0]", "fingers[0].reach").
struct Key {
  json::json_pointer object;
  std::string parent, name;
};

std::string member_path(const std::string& parent, const std::string& name) {
  return parent.empty() ? name : parent + "." + name;
}

// Every key at every depth of `j`, but not inside the values at the paths
// in `opaque` (the user's own `meta`; an object file's ignored fingers).
void collect_keys(const json& j, const json::json_pointer& at, const std::string& path,
                  const std::vector<std::string>& opaque, std::vector<Key>& out) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      out.push_back({at, path, it.key()});
      const std::string inner = member_path(path, it.key());
      if (std::find(opaque.begin(), opaque.end(), inner) == opaque.end())
        collect_keys(it.value(), at / it.key(), inner, opaque, out);
    }
  } else if (j.is_array()) {
    for (std::size_t k = 0; k < j.size(); ++k)
      collect_keys(j[k], at / k, path + "[" + std::to_string(k) + "]", opaque, out);
  }
}

// One-letter misspellings of a name: the first two different neighbours
// swapped, the middle letter dropped (names of two letters or more),
// replaced, and a letter added before it.
std::vector<std::string> misspellings(const std::string& name) {
  std::vector<std::string> out;
  for (std::size_t k = 0; k + 1 < name.size(); ++k)
    if (name[k] != name[k + 1]) {
      std::string swapped = name;
      std::swap(swapped[k], swapped[k + 1]);
      out.push_back(swapped);
      break;
    }
  const std::size_t mid = name.size() / 2;
  if (name.size() > 1) out.push_back(name.substr(0, mid) + name.substr(mid + 1));
  std::string replaced = name;
  replaced[mid] = replaced[mid] == 'q' ? 'z' : 'q';
  out.push_back(replaced);
  out.push_back(name.substr(0, mid) + "x" + name.substr(mid));
  return out;
}

// Misspells every key of `doc` (but inside `opaque`) by each misspelling
// that is not a key of its object already, and checks that `read` refuses
// each copy with InputError at the misspelt path: "PATH: unknown field (did
// you mean ...?)", the right name among the suggestions. Returns how many
// copies it checked.
int check_misspellings(const json& doc, const std::vector<std::string>& opaque,
                       const std::function<void(const json&)>& read) {
  REQUIRE_NOTHROW(read(doc));
  std::vector<Key> keys;
  collect_keys(doc, json::json_pointer(), "", opaque, keys);
  int checked = 0;
  for (const Key& key : keys)
    for (const std::string& typo : misspellings(key.name)) {
      json copy = doc;
      json& object = copy[key.object];
      if (object.contains(typo)) continue;  // another field's name: not a misspelling
      object[typo] = object[key.name];
      object.erase(key.name);
      const std::string path = member_path(key.parent, typo);
      CAPTURE(member_path(key.parent, key.name), typo);
      std::string field, message = "accepted";
      try {
        read(copy);
      } catch (const InputError& e) {
        field = e.field();
        message = e.what();
      }
      CHECK(field == path);
      CHECK_THAT(message, Catch::StartsWith(path + ": unknown field (did you mean \"") &&
                              Catch::Contains("\"" + key.name + "\"") && Catch::EndsWith("?)"));
      ++checked;
    }
  return checked;
}

std::vector<json> lines_of(const std::string& path) {
  std::vector<json> lines;
  std::istringstream in(test::slurp(path));
  for (std::string row; std::getline(in, row);) lines.push_back(json::parse(row));
  return lines;
}

}  // namespace

TEST_CASE("the suggestion is the nearest known name, within two edits (one for names of up to three letters)",
          "[typos]") {
  const std::vector<std::string> names = {"friction", "fingers", "min", "max", "s", "to"};
  CHECK(edit_distance("frcition", "friction") == 1);  // a swap of neighbours is one edit
  CHECK(edit_distance("frictn", "friction") == 2);
  CHECK(edit_distance("fraction", "friction") == 1);
  CHECK(nearest_names("frcition", names) == std::vector<std::string>{"friction"});
  CHECK(nearest_names("mix", names) == std::vector<std::string>{"min", "max"});
  CHECK(nearest_names("t", names) == std::vector<std::string>{"s", "to"});
  CHECK(nearest_names("ab", names).empty());      // two edits from "s", a one-letter name
  CHECK(nearest_names("fricton_x", names).empty());  // three edits
  CHECK(unknown_name_message("frcition", names) == "unknown field (did you mean \"friction\"?)");
  CHECK(unknown_name_message("mix", names, "keyword argument") ==
        "unknown keyword argument (did you mean \"min\" or \"max\"?)");
  CHECK(unknown_name_message("t", {"s", "to", "t1"}) == "unknown field (did you mean \"s\", \"to\" or \"t1\"?)");
  CHECK(unknown_name_message("colour", names) == "unknown field");
}

TEST_CASE("every field of a problem file, misspelt by one letter, is refused naming it and suggesting it", "[typos]") {
  const json doc = read_json_file(fixture("problem.json"));
  int checked = check_misspellings(doc, {"meta"}, [](const json& j) { parse_problem(j, "every-field"); });
  checked += check_misspellings(read_json_file(fixture("faces.json")), {},
                                [](const json& j) { parse_problem(j, "every-field-faces"); });
  CHECK(checked > 150);
}

TEST_CASE("every field of an object file, misspelt by one letter, is refused naming it and suggesting it",
          "[typos]") {
  const json doc = read_json_file(fixture("object.json"));
  const int checked = check_misspellings(doc, {"meta", "fingers"}, [](const json& j) { parse_object(j, "object"); });
  CHECK(checked > 50);
}

TEST_CASE("every field of a result file, misspelt by one letter, is refused naming it and suggesting it", "[typos]") {
  const Problem problem = load_problem(fixture("problem.json"));
  const json results = read_json_file(fixture("result.json"));
  REQUIRE(results.size() == 4);
  int checked = check_misspellings(results, {}, [&](const json& j) { parse_result_file_text(j.dump(), problem); });
  const Problem eight = load_problem(test::source_dir() + "/tests/schema/eight-fingers-one-edge.json");
  checked += check_misspellings(read_json_file(fixture("refused.json")), {},
                                [&](const json& j) { parse_result_file_text(j.dump(), eight); });
  const Problem faces = load_problem(fixture("faces.json"));
  checked += check_misspellings(read_json_file(fixture("faces-result.json")), {},
                                [&](const json& j) { parse_result_file_text(j.dump(), faces); });
  CHECK(checked > 600);
}

TEST_CASE("every field of a library line, misspelt by one letter, is refused naming it and suggesting it",
          "[typos]") {
  int checked = 0;
  for (const json& line : lines_of(fixture("library.jsonl"))) {
    CAPTURE(line.dump());
    checked += check_misspellings(line, {}, [](const json& j) { check_line_fields(j); });
  }
  CHECK(checked > 300);
}

TEST_CASE("every key of an SQLite library's meta, misspelt by one letter, is refused by library and query",
          "[typos][library]") {
  const fs::path dir = test::scratch_dir("typos-sqlite");
  const std::string db = (dir / "lib.sqlite").string();
  const std::string library = "library " + test::shipped_problem("regular-12gon.json") +
                              " --fingers 2 --method heuristic --out " + db;
  REQUIRE(test::run_cli(library).status == 0);
  sqlite3* handle = nullptr;
  REQUIRE(sqlite3_open(db.c_str(), &handle) == SQLITE_OK);
  auto exec = [&](const std::string& sql) {
    REQUIRE(sqlite3_exec(handle, sql.c_str(), nullptr, nullptr, nullptr) == SQLITE_OK);
  };
  std::vector<std::string> keys;
  sqlite3_exec(
      handle, "SELECT key FROM meta",
      [](void* out, int, char** row, char**) {
        static_cast<std::vector<std::string>*>(out)->push_back(row[0]);
        return 0;
      },
      &keys, nullptr);
  CHECK(keys.size() == 10);  // the run's nine and the finished run's record
  for (const std::string& key : keys)
    for (const std::string& typo : misspellings(key)) {
      CAPTURE(key, typo);
      exec("UPDATE meta SET key = '" + typo + "' WHERE key = '" + key + "'");
      const std::string expected = "error: " + db + ": meta." + typo + ": unknown field (did you mean \"";
      for (const std::string& command : {library, "query " + db}) {
        const test::CliRun run = test::run_cli(command);
        CHECK(run.status == 2);
        CHECK_THAT(run.err, Catch::StartsWith(expected) && Catch::Contains("\"" + key + "\"") &&
                                Catch::EndsWith("?)\n"));
      }
      exec("UPDATE meta SET key = '" + key + "' WHERE key = '" + typo + "'");
    }
  sqlite3_close(handle);
  CHECK(test::run_cli("query " + db).status == 0);  // restored
}

namespace {

const fs::path& typo_dir() {
  static const fs::path d = test::scratch_dir("typos-cli");
  return d;
}

std::string write_json(const std::string& name, const json& j) {
  const std::string path = (typo_dir() / name).string();
  std::ofstream(path) << j.dump(2) << "\n";
  return path;
}

// The problem fixture with fingers[1].friction misspelt "frcition".
std::string misspelt_problem() {
  static const std::string path = [] {
    json problem = read_json_file(fixture("problem.json"));
    problem["fingers"][1]["frcition"] = problem["fingers"][1]["friction"];
    problem["fingers"][1].erase("friction");
    return write_json("problem.json", problem);
  }();
  return path;
}

// The 12-gon's object file with friction misspelt "frcition".
std::string misspelt_object() {
  static const std::string path = [] {
    json object = read_json_file(test::shipped_problem("regular-12gon.json"));
    object["frcition"] = object.value("friction", 0.5);
    object.erase("friction");
    return write_json("object.json", object);
  }();
  return path;
}

const std::string kObjectFrcition = ": frcition: unknown field (did you mean \"friction\"?)\n";
const std::string kFrcition = ": fingers[1].frcition: unknown field (did you mean \"friction\"?)\n";

// `command` exits 2 with exactly `message` on stderr.
void check_one_line(const std::string& command, const std::string& message) {
  INFO("fcregions " << command);
  const test::CliRun run = test::run_cli(command);
  CHECK(run.status == 2);
  CHECK(run.err == message);
}

std::string library_command(const std::string& lib) {
  return "library " + test::shipped_problem("regular-12gon.json") + " --fingers 2 --method heuristic --out " + lib;
}

// A JSON Lines library of the 12-gon whose first line's min_length is
// misspelt "min_lenght".
std::string misspelt_library(const std::string& name) {
  const std::string lib = (typo_dir() / name).string();
  REQUIRE(test::run_cli(library_command(lib)).status == 0);
  std::string text = test::slurp(lib);
  const std::size_t at = text.find("\"min_length\"");
  REQUIRE(at != std::string::npos);
  text.replace(at, 12, "\"min_lenght\"");
  std::ofstream(lib) << text;
  return lib;
}

}  // namespace

TEST_CASE("solve refuses a misspelt field in one line naming the file and the field, exit 2, nothing written",
          "[typos][cli]") {
  const std::string out = (typo_dir() / "result.json").string();
  check_one_line("solve " + misspelt_problem() + " --out " + out, "error: " + misspelt_problem() + kFrcition);
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("check refuses a misspelt field of a result file in one line naming the file and the field", "[typos][cli]") {
  json result = read_json_file(fixture("result.json"));
  result[3]["bounding_sets"][1]["torqeu"] = result[3]["bounding_sets"][1]["torque"];
  result[3]["bounding_sets"][1].erase("torque");
  const std::string bad_result = write_json("bad-result.json", result);
  check_one_line("check " + fixture("problem.json") + " " + bad_result,
                 "error: " + bad_result + ": [3].bounding_sets[1].torqeu: unknown field (did you mean \"torque\"?)\n");
  check_one_line("check " + misspelt_problem() + " " + fixture("result.json"), "error: " + misspelt_problem() + kFrcition);
}

TEST_CASE("fc, subspaces and tradeoff refuse a misspelt field of a problem in one line", "[typos][cli]") {
  check_one_line("fc " + misspelt_problem() + " 0.1 0.1 0.1", "error: " + misspelt_problem() + kFrcition);
  check_one_line("subspaces " + misspelt_problem(), "error: " + misspelt_problem() + kFrcition);
  check_one_line("tradeoff " + misspelt_problem() + " --points 2", "error: " + misspelt_problem() + kFrcition);
}

TEST_CASE("compare refuses a misspelt field of a problem in one line, and writes nothing", "[typos][cli]") {
  const std::string out = (typo_dir() / "compare.json").string();
  check_one_line("compare " + test::shipped_problem("square-pinwheel.json") + " " + misspelt_problem() + " --json " + out,
                 "error: " + misspelt_problem() + kFrcition);
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("library refuses a misspelt field of its object file in one line, and writes nothing", "[typos][cli]") {
  const std::string lib = (typo_dir() / "never.jsonl").string();
  check_one_line("library " + misspelt_object() + " --fingers 2 --out " + lib,
                 "error: " + misspelt_object() + kObjectFrcition);
  CHECK_FALSE(fs::exists(lib));
}

TEST_CASE("faces refuses a misspelt field of its object file in one line", "[typos][cli]") {
  check_one_line("faces " + misspelt_object() + " --max-turn 10", "error: " + misspelt_object() + kObjectFrcition);
}

TEST_CASE("library leaves a library file with a misspelt field in a line as it was, in one line naming it",
          "[typos][cli]") {
  const std::string lib = misspelt_library("resumed.jsonl"), text = test::slurp(lib);
  check_one_line(library_command(lib), "error: " + lib + ": line 1.min_lenght: unknown field (did you mean \"min_length\"?)\n");
  CHECK(test::slurp(lib) == text);
}

TEST_CASE("query and report refuse a JSON Lines library with a misspelt field in a line, in one line naming it",
          "[typos][cli]") {
  const std::string lib = misspelt_library("read.jsonl"), html = (typo_dir() / "report.html").string();
  const std::string message = "error: " + lib + ": line 1: min_lenght: unknown field (did you mean \"min_length\"?)\n";
  check_one_line("query " + lib, message);
  check_one_line("report " + lib + " --html " + html, message);
  CHECK_FALSE(fs::exists(html));
}
