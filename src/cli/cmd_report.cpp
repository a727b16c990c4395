// fcregions report: a library's HTML report (docs/formats.md, "Library reports").

#include <iostream>

#include "commands.hpp"
#include "fcregions/figure.hpp"
#include "report/library_report.hpp"
#include "write_whole.hpp"

namespace fcregions::cli {

int run_report(const ReportArgs& args) {
  check_output(args.html);
  const report::LibraryReportOptions options{figure_options(args.figure, "", {})};  // inline SVG: no PNG
  // Without figures (a build without cairo) no line is drawn.
  const std::size_t top = figures_available() ? static_cast<std::size_t>(args.top) : 0;
  const report::LibraryData data = report::read_library_data(args.library, args.object, top);
  for (const std::string& warning : data.warnings) std::cerr << "warning: " << args.library << ": " << warning << "\n";
  write_output(args.html, report::library_report_html(data, options));
  std::cerr << "report: " << data.lines.size() << " lines, " << data.drawn.size() << " drawn"
            << (args.html == "-" ? "" : ", in " + args.html) << "\n";
  return 0;
}

}  // namespace fcregions::cli
