// The lines of a library report as its script reads them (library_report.hpp).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "report/library_report.hpp"

namespace fcregions::report {
namespace {

// A JSON number of `digits` significant digits, or null when not finite.
void number(std::string& out, double x, int digits) {
  if (!std::isfinite(x)) {
    out += "null";
    return;
  }
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, x);
  out += buffer;
}

template <class Each>
void array(std::string& out, const char* name, const std::vector<LineSummary>& lines, Each each) {
  out += ",\"";
  out += name;
  out += "\":[";
  bool first = true;
  for (const LineSummary& line : lines) each(line, first);
  out += "]";
}

}  // namespace

std::string library_blob(const LibraryData& data) {
  std::string out = "{\"fingers\":" + std::to_string(data.fingers);
  out.reserve(64 * data.lines.size());
  auto comma = [&](bool& first) {
    if (!first) out += ",";
    first = false;
  };
  array(out, "edges", data.lines, [&](const LineSummary& line, bool& first) {
    for (std::size_t e : line.edges) comma(first), out += std::to_string(e);
  });
  out += ",\"status\":\"";
  for (const LineSummary& line : data.lines) out += line.status;
  out += "\"";
  // Lengths to 7 digits, what the table shows; quality and region ends to 4; whole microseconds.
  array(out, "length", data.lines, [&](const LineSummary& line, bool& first) { comma(first), number(out, line.min_length, 7); });
  array(out, "quality", data.lines, [&](const LineSummary& line, bool& first) {
    comma(first);
    line.quality ? number(out, *line.quality, 4) : void(out += "null");
  });
  array(out, "us", data.lines, [&](const LineSummary& line, bool& first) {
    comma(first), out += std::to_string(std::llround(1e6 * std::max(line.seconds, 0.0)));
  });
  array(out, "regions", data.lines, [&](const LineSummary& line, bool& first) {
    for (const Interval& r : line.regions) comma(first), number(out, r.lo, 4), out += ",", number(out, r.hi, 4);
  });
  out += ",\"figures\":[";
  for (std::size_t k = 0; k < data.drawn.size(); ++k) out += (k ? "," : "") + std::to_string(data.drawn[k].rank);
  return out + "]}";
}

}  // namespace fcregions::report
