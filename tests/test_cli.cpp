// The fcregions command: exit statuses, one-line errors, nothing written on
// bad input (SPEC.md "Command line").

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace {

struct Run {
  int status = -1;
  std::string out, err;
};

fs::path scratch() {
  const fs::path dir = fs::temp_directory_path() / ("fcregions-cli-test-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = scratch() / name;
  std::ofstream(p) << text;
  return p;
}

Run run(const std::string& args) {
  const fs::path dir = scratch();
  const std::string cmd = std::string(FCREGIONS_CLI) + " " + args + " >" + (dir / "stdout").string() + " 2>" +
                          (dir / "stderr").string() + " </dev/null";
  const int raw = std::system(cmd.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(dir / "stdout"), slurp(dir / "stderr")};
}

std::string problem_path(const std::string& name) {
  return (fs::path(FCREGIONS_SOURCE_DIR) / "problems" / name).string();
}

std::size_t lines(const std::string& s) { return std::count(s.begin(), s.end(), '\n'); }

const char* kSquare = R"({"polygon": [[-1,-1],[1,-1],[1,1],[-1,1]], "fingers": [{"edge": 1}, {"edge": 7}]})";

}  // namespace

TEST_CASE("bad input gives exit status 2 and one line naming the file and the field") {
  const fs::path bad = write("bad-edge.json", kSquare);
  const fs::path out = scratch() / "never-written.json";
  fs::remove(out);
  for (const std::string& cmd : {"fc " + bad.string() + " 1 1", "check " + bad.string() + " " + bad.string(),
                                 "solve " + bad.string() + " --out " + out.string()}) {
    INFO(cmd);
    const Run r = run(cmd);
    CHECK(r.status == 2);
    CHECK(lines(r.err) == 1);
    CHECK(r.err == "error: " + bad.string() + ": fingers[1].edge: 7 is out of range (the polygon has 4 edges)\n");
    CHECK(r.out.empty());
  }
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("unreadable files, invalid JSON and bad arguments are bad input too") {
  const fs::path garbage = write("garbage.json", "{\"polygon\": [[0,0],");
  const std::string pinwheel = problem_path("square-pinwheel.json");
  for (const std::string& cmd : std::vector<std::string>
       {"fc " + garbage.string() + " 1", "fc /nonexistent/problem.json 1", "fc " + pinwheel + " 1 1 1",
        "fc " + pinwheel + " 1 1 1 x", "fc " + pinwheel + " 1 1 1 2.5", std::string("frobnicate"), std::string(),
        "solve " + pinwheel + " --method fastest", "check " + pinwheel + " " + garbage.string()}) {
    INFO(cmd);
    const Run r = run(cmd);
    CHECK(r.status == 2);
    CHECK(lines(r.err) == 1);
    CHECK(r.err.rfind("error: ", 0) == 0);
  }
}

TEST_CASE("fc answers 0 for a force-closure grasp and 1 otherwise") {
  const std::string pinwheel = problem_path("square-pinwheel.json");
  const Run yes = run("fc " + pinwheel + " 1.5 1.5 0.5 0.5");
  CHECK(yes.status == 0);
  CHECK(yes.out.rfind("FC", 0) == 0);
  const Run critical = run("fc " + pinwheel + " 0.5 1.5 0.5 0.5");
  CHECK(critical.status == 1);
  CHECK_THAT(critical.out, Catch::Contains("critical"));
  const Run no = run("fc " + pinwheel + " 0.2 1.5 0.5 0.5");
  CHECK(no.status == 1);
  CHECK(no.out.rfind("not FC", 0) == 0);
}

TEST_CASE("check certifies independent regions and prints a counter-example for others") {
  const std::string pinwheel = problem_path("square-pinwheel.json");
  const fs::path good = write("good.json", R"({"status": "found", "regions": [
      {"finger": 0, "s": [1, 2]}, {"finger": 1, "s": [1, 2]}, {"finger": 2, "s": [0, 1]}, {"finger": 3, "s": [0, 1]}]})");
  const fs::path bad = write("bad.json", R"({"status": "found", "regions": [
      {"finger": 0, "s": [0.5, 2]}, {"finger": 1, "s": [1, 2]}, {"finger": 2, "s": [0, 1]}, {"finger": 3, "s": [0, 1]}]})");
  const fs::path misfit = write("misfit.json", R"({"status": "found", "regions": [
      {"finger": 0, "s": [1, 2]}, {"finger": 0, "s": [1, 2]}, {"finger": 2, "s": [0, 1]}, {"finger": 3, "s": [0, 1]}]})");
  const Run ok = run("check " + pinwheel + " " + good.string());
  CHECK(ok.status == 0);
  CHECK_THAT(ok.out, Catch::StartsWith("certified"));
  const Run no = run("check " + pinwheel + " " + bad.string());
  CHECK(no.status == 1);
  CHECK_THAT(no.out, Catch::Contains("not independent") && Catch::Contains("s = "));
  const Run wrong = run("check " + pinwheel + " " + misfit.string());
  CHECK(wrong.status == 2);
  CHECK(wrong.err == "error: " + misfit.string() + ": regions[1].finger: finger 0 appears twice\n");
}
