#include "app.hpp"

#include <functional>

#include "base/number_text.hpp"
#include "fcregions/library.hpp"
#include "library/library_options.hpp"
#include "validators.hpp"
#include "version.hpp"

namespace fcregions::cli {
namespace {

// An option without a default of its own: `into` stays empty unless the
// command line gives it.
CLI::Option* add_optional(CLI::App& command, const std::string& name, std::optional<double>& into,
                          const std::string& help) {
  return command.add_option_function<double>(
      name, [&into](const double& value) { into = value; }, help);
}

void add_problem(CLI::App& command, std::string& problem_file) {
  command.add_option("PROBLEM", problem_file, "problem JSON file")->required();
}

// --min-quality of solve, check and library: a threshold on epsilon.
void add_min_quality(CLI::App& command, std::optional<double>& into, const std::string& help) {
  add_optional(command, "--min-quality", into, help)->transform(number(0));
}

// --method: one of the methods (and "all" when `with_all`).
// `rule`, when given, checks it instead (library's: library/library_options.hpp).
void add_method(CLI::App& command, std::string& method, bool with_all, const CLI::Validator* rule = nullptr) {
  const std::vector<std::string> names = method_names(with_all);
  std::string listed;
  for (const std::string& name : names) listed += (listed.empty() ? "" : ", ") + name;
  command.add_option("--method", method, listed + " (default global)")->check(rule ? *rule : one_of(names));
}

// --size of a command that draws (figure_args.hpp), `default_size` for the
// help; and --dpi where it writes files (a PNG).
void add_figure_options(CLI::App& command, FigureArgs& into, const std::string& default_size, bool dpi = true) {
  command.add_option("--size", into.size, "the figure's canvas WxH in px (default " + default_size + ")")
      ->transform(canvas_size(kMinFigureSide, kMaxFigureSide));
  if (!dpi) return;
  command
      .add_option("--dpi", into.dpi,
                  "a PNG's pixels per inch, 96 px to the inch: its pixels are WxH x dpi/96 (default 96; SVG and "
                  "PDF are vector and take none)")
      ->transform(number(kMinDpi, kMaxDpi));
}

// Each add_* declares one subcommand and its options.
void add_fc(CLI::App& app, FcArgs& a) {
  CLI::App* fc = app.add_subcommand("fc", "Test one grasp exactly: is it force-closure, its margin and quality");
  add_problem(*fc, a.problem_file);
  fc->add_option("S", a.positions, "arc length of each finger on its edge, in finger order")->required();
  fc->add_flag("--json", a.json, "print the verdict as one JSON object (docs/formats.md)");
}

void add_check(CLI::App& app, CheckArgs& a) {
  CLI::App* check = app.add_subcommand("check", "Certify that a result's regions are independent");
  add_problem(*check, a.problem_file);
  check->add_option("RESULT", a.result_file, "result JSON file")->required();
  add_min_quality(*check, a.min_quality,
                  "also require every grasp's Ferrari-Canny epsilon to be at least this "
                  "(default: the problem's min_quality)");
  check->add_flag("--json", a.json, "print the verdicts as one JSON object (docs/formats.md)");
}

void add_solve(CLI::App& app, SolveArgs& a) {
  CLI::App* solve = app.add_subcommand("solve", "Compute independent regions");
  add_problem(*solve, a.problem_file);
  add_method(*solve, a.method, true);
  solve->add_option("--out", a.out, "write the result JSON here (-: standard output, instead of the summary)")
      ->check(output_path());
  solve->add_option("--svg", a.svg, "draw the regions (Fig. 5 of the paper); .svg, .png or .pdf by extension")
      ->check(figure_path());
  add_figure_options(*solve, a.figure, "960x720");
  add_min_quality(*solve, a.min_quality, "every grasp's Ferrari-Canny epsilon at least this (overrides min_quality)");
  solve->add_flag("--json", a.json, "print the summary as one JSON object (docs/formats.md)");
}

void add_tradeoff(CLI::App& app, TradeoffArgs& a) {
  CLI::App* tradeoff =
      app.add_subcommand("tradeoff", "The longest regions against the quality threshold q, 0 to q_max");
  add_problem(*tradeoff, a.problem_file);
  tradeoff->add_option("--points", a.points, "points K of the curve, q = 0 to q_max (default 9)")
      ->transform(whole_number(2, kMaxTradeoffPoints));
  add_method(*tradeoff, a.method, false);
  tradeoff->add_option("-o,--out", a.out, "write the curve's JSON here and print a table (default -: standard output)")
      ->check(output_path());
  tradeoff->add_option("--svg", a.svg, "draw the curve; .svg, .png or .pdf by extension")->check(figure_path());
  add_figure_options(*tradeoff, a.figure, "960x600");
}

void add_subspaces(CLI::App& app, SubspacesArgs& a) {
  CLI::App* subspaces = app.add_subcommand("subspaces", "List the convex FC-subspaces (paper's Algorithm 1)");
  add_problem(*subspaces, a.problem_file);
  subspaces->add_flag("--json", a.json, "print {\"subspaces\": [...]} instead of a table");
}

void add_faces(CLI::App& app, FacesArgs& a) {
  CLI::App* faces = app.add_subcommand("faces", "List the faces of a polygon: maximal chains of edges that turn little");
  faces->add_option("PROBLEM", a.problem_file, "problem or object JSON file")->required();
  faces->add_option("--max-turn", a.max_turn, "largest turning angle, in degrees, at a vertex inside a face")
      ->required()
      ->transform(number(0, 180));
  faces->add_flag("--json", a.json, "print {\"faces\": [...]} instead of a table");
}

// library's options but --min-quality and --friction, which have no default of their own.
void add_library_options(CLI::App& library, LibraryArgs& lib) {
  library.add_option("--fingers", lib.fingers, "number of fingers N")->required()->transform(whole_number(1));
  // The rules Python's fcregions.library checks too (library/library_options.hpp).
  const CLI::Validator method_rule = checked_by(method_error);
  add_method(library, lib.method, false, &method_rule);
  library
      .add_option("--out", lib.out,
                  "FILE.jsonl (JSON Lines) or LIB.sqlite / LIB.db (SQLite, by extension), resumed when it exists "
                  "(default -: JSON Lines on standard output)")
      ->check(output_path());
  library.add_option("--jobs", lib.jobs, "worker threads (default 0: one per core)")
      ->transform(whole_number(0, kMaxJobs));
  library.add_option("--shard", lib.shard, "take slice I of K (1-based), e.g. 2/3")
      ->check(checked_by(shard_error));
  library.add_option("--top", lib.top, "keep only the K best lines (default 0: all)")->transform(whole_number(0));
  library.add_option("--details", lib.details, "method details in each line: none, summary or full (default)")
      ->check(checked_by(details_error));
}

void add_library(CLI::App& app, LibraryArgs& a) {
  CLI::App* library = app.add_subcommand(
      "library",
      "Solve every assignment of N fingers to the object's edges (or faces), into JSON Lines or SQLite (.sqlite)");
  library->add_option("OBJECT", a.object_file, "object JSON file (a problem file; its fingers are ignored)")
      ->required();
  add_library_options(*library, a);
  add_optional(*library, "--friction", a.friction, "friction mu of every finger (default: the object's)")
      ->transform(number_checked_by(friction_error, "NUMBER in 0.." + format_number(kMaxFriction)));
  add_optional(*library, "--min-quality", a.min_quality,
               "every grasp's Ferrari-Canny epsilon at least this (overrides min_quality)")
      ->transform(number_checked_by(min_quality_error, "NUMBER >= 0"));
  add_optional(*library, "--faces", a.faces,
               "assign fingers to the faces of `faces --max-turn DEG` instead of edges (docs/library.md)")
      ->transform(number_checked_by(max_turn_error, "DEG in 0..180"));
}

void add_query(CLI::App& app, QueryArgs& a) {
  CLI::App* query = app.add_subcommand("query", "Print the best assignments of a library (SQLite or JSON Lines)");
  query->add_option("LIBRARY", a.library, "LIB.sqlite or LIB.db (SQLite), else a JSON Lines library")->required();
  query->add_option("--edge", a.edges,
                    "a finger on this edge (of a library --faces: on the face that holds it); repeat for more fingers "
                    "or edges")
      ->transform(whole_number(0));
  // Lengths and epsilon are >= 0: a negative bound is a typo, not "all".
  add_optional(*query, "--min-length", a.min_length, "only assignments whose shortest region is this long")
      ->transform(number(0));
  add_optional(*query, "--min-quality", a.min_quality, "only assignments whose regions' worst epsilon is this high")
      ->transform(number(0));
  query->add_option("--top", a.top, "print the K best matches (default 10; 0: all)")->transform(whole_number(0));
  query->add_flag("--json", a.json, "print the matching library lines (JSON Lines)");
}

void add_library_merge(CLI::App& app, MergeArgs& a) {
  CLI::App* merge = app.add_subcommand("library-merge", "Merge SQLite library shards of one run");
  merge->add_option("OUT", a.out, "the merged SQLite library (must not exist)")
      ->required()
      ->check(accepted_by([](const std::string& s) { return s != "-" && !s.empty(); },
                          "a file (an SQLite library cannot go to standard output)"));
  merge->add_option("SHARD", a.shards, "SQLite libraries of shards of one run")->required();
}

void add_report(CLI::App& app, ReportArgs& a) {
  CLI::App* report = app.add_subcommand("report", "Write an HTML report of a library (SQLite or JSON Lines)");
  report->add_option("LIBRARY", a.library, "LIB.sqlite or LIB.db (SQLite), else a JSON Lines library")->required();
  report->add_option("--html", a.html, "the report, one self-contained HTML file; - for stdout")
      ->required()
      ->check(accepted_by([](const std::string& s) { return !s.empty(); }, "a file, or - for stdout"));
  report->add_option_function<std::string>(
      "--object", [&a](const std::string& value) { a.object = value; },
      "the object file the library was run on (default: the one an SQLite library records)");
  report->add_option("--top", a.top, "draw the K best lines with regions (default 50)")
      ->transform(whole_number(0, kMaxReportFigures));
  add_figure_options(*report, a.figure, "960x720", false);  // inline SVG
}

void add_compare(CLI::App& app, CompareArgs& a) {
  CLI::App* compare = app.add_subcommand("compare", "Every method on every problem: tables, JSON and an HTML report");
  compare->add_option("PROBLEM", a.problems, "problem JSON files")->required();
  const auto file_or_stdout = accepted_by([](const std::string& s) { return !s.empty(); }, "a file, or - for stdout");
  compare->add_option("--html", a.html, "the HTML report, one self-contained file; - for stdout")->check(file_or_stdout);
  compare->add_option("--json", a.json, "the comparison as JSON; - for stdout")->check(file_or_stdout);
  add_figure_options(*compare, a.figure, "480x360", false);  // inline SVG
}

// The first word that is not an option names the command (the app's own
// options, --help and --version, take no value); when it names none, what
// to say, else "".
std::string unknown_command(const CLI::App& app, int argc, const char* const* argv) {
  const std::vector<const CLI::App*> commands = app.get_subcommands([](const CLI::App*) { return true; });
  std::string names;
  for (const CLI::App* c : commands) names += (names.empty() ? "" : ", ") + c->get_name();
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (!word.empty() && word[0] == '-') continue;
    for (const CLI::App* c : commands)
      if (c->get_name() == word) return "";
    return "'" + word + "' is not a command; the commands are " + names;
  }
  return "";
}

}  // namespace

void declare_app(CLI::App& app, CommandLine& line) {
  app.description("fcregions: force-closure independent regions on planar polygons");
  app.require_subcommand(1);
  app.set_version_flag("--version", version_text(), "print the version and the git commit, and exit");
  add_fc(app, line.fc);
  add_check(app, line.check);
  add_solve(app, line.solve);
  add_tradeoff(app, line.tradeoff);
  add_subspaces(app, line.subspaces);
  add_faces(app, line.faces);
  add_library(app, line.library);
  add_query(app, line.query);
  add_library_merge(app, line.merge);
  add_report(app, line.report);
  add_compare(app, line.compare);
}

void parse_command_line(CLI::App& app, CommandLine& line, int argc, const char* const* argv) {
  if (const std::string unknown = unknown_command(app, argc, argv); !unknown.empty()) throw InputError("", unknown);
  app.parse(argc, argv);
  line.command = app.get_subcommands().front()->get_name();
}

}  // namespace fcregions::cli
