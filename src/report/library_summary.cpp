// The numbers of a library report's summary (library_report.hpp).
#include <algorithm>

#include "report/library_report.hpp"

namespace fcregions::report {

LibrarySummary summarise(const LibraryData& data) {
  LibrarySummary s;
  std::vector<double> lengths;
  for (const LineSummary& line : data.lines) {
    ++s.lines;
    s.found += line.status == 'f';
    s.certified += line.status == 'f' && line.certified;
    s.none += line.status == 'n' || line.status == 'p';
    s.pruned += line.status == 'p';
    s.refused += line.status == 'r';
    s.seconds += line.seconds;
    s.slowest = std::max(s.slowest, line.seconds);
    if (line.status == 'f') lengths.push_back(line.min_length);
    if (line.quality) {
      s.worst_quality = std::min(s.worst_quality.value_or(*line.quality), *line.quality);
      s.best_quality = std::max(s.best_quality.value_or(*line.quality), *line.quality);
    }
  }
  if (!lengths.empty()) {
    std::sort(lengths.begin(), lengths.end());
    const std::size_t n = lengths.size();
    s.best = lengths.back();
    s.median = n % 2 ? lengths[n / 2] : (lengths[n / 2 - 1] + lengths[n / 2]) / 2;
  }
  return s;
}

}  // namespace fcregions::report
