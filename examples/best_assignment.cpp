// Build a grasp library for an object and pick its best assignment: every
// way of putting FINGERS interchangeable fingers on the object's edges,
// solved with the global method, ranked by the length of the shortest
// region; the first entry is the best.
//   best_assignment OBJECT.json FINGERS
#include <fcregions/fcregions.hpp>
#include <iostream>
#include <string>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: best_assignment OBJECT.json FINGERS\n";
    return 2;
  }
  const std::string count = argv[2];
  if (count.empty() || count.size() > 2 || count.find_first_not_of("0123456789") != std::string::npos ||
      count == "0" || count == "00") {
    std::cerr << "error: FINGERS: '" << count << "' is not a count from 1 to 99\n";
    return 2;
  }
  const std::size_t fingers = std::stoul(count);
  try {
    const fcregions::Problem object = fcregions::load_object(argv[1]);
    // This example holds every entry in memory (the CLI's `library` streams them).
    const std::uint64_t count_of_assignments = fcregions::assignment_count(object.polygon.size(), fingers);
    if (count_of_assignments > 100000) {
      std::cerr << "error: FINGERS: " << count_of_assignments << " assignments; this example solves at most 100000\n";
      return 2;
    }
    const std::vector<fcregions::Assignment> assignments =
        fcregions::edge_assignments(object.polygon.size(), fingers);
    const std::vector<fcregions::LibraryEntry> ranked =
        fcregions::solve_library(object, assignments, fcregions::LibraryOptions{});
    std::size_t found = 0;
    for (const fcregions::LibraryEntry& e : ranked) found += e.result.status == fcregions::Status::found;
    std::cout << assignments.size() << " assignments, " << found << " with regions\n";
    if (found == 0) return 1;
    const fcregions::LibraryEntry& best = ranked.front();
    std::cout << "best: edges";
    for (std::size_t edge : best.edges) std::cout << " " << edge;
    std::cout << ", min length " << best.result.min_length() << "\n";
    for (const fcregions::Region& r : best.result.regions)
      std::cout << "  finger " << r.finger << "  edge " << best.edges[r.finger] << "  s [" << r.s.lo << ", "
                << r.s.hi << "]\n";
    return 0;
  } catch (const fcregions::InputError& e) {
    std::cerr << "error: " << argv[1] << ": " << e.what() << "\n";
    return 2;
  }
}
