// Files replaced whole (base/replace_file.hpp): a temporary of a name of its
// own in the same folder, flushed and renamed; only a regular file, or
// nothing, is replaced; every output file of the CLI goes through it.

#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <set>

#include "base/replace_file.hpp"
#include "support/run_cli.hpp"

using namespace fcregions;
using fcregions::test::run_cli;
using fcregions::test::shipped_problem;
using fcregions::test::slurp;
namespace fs = std::filesystem;

namespace {

std::set<std::string> names_in(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.insert(entry.path().filename().string());
  return names;
}

// The permissions a new file gets: 0666 less the umask.
mode_t new_file_mode() {
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return 0666 & ~mask;
}

}  // namespace

TEST_CASE("a replaced file holds the new text whole, with a new file's mode, and no temporary is left") {
  const fs::path dir = test::scratch_dir("replace-whole");
  const std::string path = (dir / "out.json").string();
  for (const char* text : {"first\n", "second, longer\n", ""}) {
    INFO(text);
    write_whole(path, text);
    CHECK(slurp(path) == text);
    struct stat st {};
    REQUIRE(::stat(path.c_str(), &st) == 0);
    CHECK((st.st_mode & 0777) == new_file_mode());
    CHECK(names_in(dir) == std::set<std::string>{"out.json"});
  }
}

TEST_CASE("two replacements of one file write temporaries of their own beside it, and the last committed is the file") {
  const fs::path dir = test::scratch_dir("replace-two");
  const std::string path = (dir / "out.json").string();
  Replacement a(path), b(path);
  CHECK(a.temporary() != b.temporary());
  CHECK(fs::path(a.temporary()).parent_path() == dir);
  CHECK(names_in(dir).size() == 2);
  a.write("from a\n");
  b.write("from b\n");
  b.commit();
  CHECK(slurp(path) == "from b\n");
  a.commit();
  CHECK(slurp(path) == "from a\n");
  CHECK(names_in(dir) == std::set<std::string>{"out.json"});
}

TEST_CASE("a replacement that is not committed leaves the file as it was, and no temporary") {
  const fs::path dir = test::scratch_dir("replace-abandoned");
  const std::string path = (dir / "out.json").string();
  write_whole(path, "kept\n");
  {
    Replacement r(path);
    r.write("lost\n");
  }
  CHECK(slurp(path) == "kept\n");
  CHECK(names_in(dir) == std::set<std::string>{"out.json"});
}

TEST_CASE("a symbolic link, a FIFO or a folder is not replaced: one line naming it, exit 2, before anything is done") {
  const fs::path dir = test::scratch_dir("replace-refused");
  const fs::path target = dir / "target.json", link = dir / "link.json", device = dir / "stdout", fifo = dir / "fifo",
                 folder = dir / "folder";
  std::ofstream(target) << "target\n";
  fs::create_symlink(target, link);
  fs::create_symlink("/dev/null", device);  // as /dev/stdout is a link to the terminal or pipe
  REQUIRE(::mkfifo(fifo.c_str(), 0644) == 0);
  fs::create_directory(folder);
  const std::set<std::string> before = names_in(dir);
  const std::string problem = shipped_problem("fig5a-quadrilateral.json");
  for (const auto& [path, kind] : {std::pair{link, "a symbolic link"}, std::pair{device, "a symbolic link"},
                                   std::pair{fifo, "a FIFO"}, std::pair{folder, "a folder"}}) {
    INFO(path);
    const std::string refusal = path.string() + ": is not a regular file (it is " + kind + "); it is not replaced";
    CHECK_THROWS_WITH(write_whole(path.string(), "x\n"), refusal);
    for (const std::string& command :
         {"solve " + problem + " --out ", "tradeoff " + problem + " --points 2 --out ",
          "library " + problem + " --fingers 2 --method heuristic --out "}) {
      INFO(command);
      const test::CliRun run = run_cli(command + path.string());
      CHECK(run.status == 2);
      CHECK(run.err == "error: " + refusal + "\n");
      CHECK(run.out.empty());  // refused before solving
    }
  }
  CHECK(names_in(dir) == before);
  CHECK(fs::is_symlink(link));
  CHECK(fs::read_symlink(device) == "/dev/null");
  CHECK(slurp(target) == "target\n");
}

TEST_CASE("an output that cannot be written is one line naming it, exit 2") {
  const fs::path dir = test::scratch_dir("replace-missing");
  const std::string path = (dir / "missing" / "out.json").string();
  CHECK_THROWS_WITH(write_whole(path, "x\n"), path + ": cannot be written: No such file or directory");
  const test::CliRun run = run_cli("solve " + shipped_problem("fig5a-quadrilateral.json") + " --out " + path);
  CHECK(run.status == 2);
  CHECK_THAT(run.err, Catch::EndsWith("error: " + path + ": cannot be written: No such file or directory\n"));
  CHECK(names_in(dir).empty());
}

TEST_CASE("remove_stale_temporaries removes the temporaries of that file a killed writer left, and nothing else") {
  const fs::path dir = test::scratch_dir("replace-stale");
  const std::set<std::string> kept{"lib.jsonl",          "lib.jsonl.tmp",         "lib.jsonl.AbC12.tmp",
                                    "lib.jsonl.AbC12-.tmp", "lib.jsonl.AbC1234.tmp", "other.jsonl.AbC123.tmp",
                                    "lib.jsonl.AbC123.txt"};
  for (const std::string& name : kept) std::ofstream(dir / name) << "x\n";
  fs::create_directory(dir / "lib.jsonl.Zz9Zz9.tmp");  // a folder is nobody's temporary
  for (const char* name : {"lib.jsonl.AbC123.tmp", "lib.jsonl.000000.tmp"}) std::ofstream(dir / name) << "x\n";
  remove_stale_temporaries((dir / "lib.jsonl").string());
  std::set<std::string> expected = kept;
  expected.insert("lib.jsonl.Zz9Zz9.tmp");
  CHECK(names_in(dir) == expected);
}
