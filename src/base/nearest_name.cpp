#include "base/nearest_name.hpp"

#include <algorithm>

namespace fcregions {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  // d[i][j]: the distance between the first i characters of a and the first j of b.
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] != b[j - 1])});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])  // two neighbours swapped
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

std::vector<std::string> nearest_names(const std::string& word, const std::vector<std::string>& names) {
  std::vector<std::string> nearest;
  std::size_t best = 3;
  for (const std::string& name : names) {
    const std::size_t d = edit_distance(word, name), most = name.size() <= 3 ? 1 : 2;
    if (d > most || d > best || std::find(nearest.begin(), nearest.end(), name) != nearest.end()) continue;
    if (d < best) nearest.clear();
    best = d;
    nearest.push_back(name);
  }
  return nearest;
}

std::string unknown_name_message(const std::string& word, const std::vector<std::string>& names,
                                 const std::string& what) {
  const std::vector<std::string> nearest = nearest_names(word, names);
  std::string message = "unknown " + what;
  for (std::size_t k = 0; k < nearest.size(); ++k)
    message += (k == 0 ? " (did you mean \"" : k + 1 == nearest.size() ? " or \"" : ", \"") + nearest[k] + "\"";
  return nearest.empty() ? message : message + "?)";
}

}  // namespace fcregions
