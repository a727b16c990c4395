// Solve a problem file with every method and draw each answer the way the
// paper's Fig. 5 does: the polygon, the regions, the friction cones at the
// region ends and the construction that produced them.
//   draw_figure PROBLEM.json OUT_PREFIX
// writes OUT_PREFIX-heuristic.svg, -optimize.svg, -lp.svg and -global.svg
// (the extension chooses the format: .svg, .png or .pdf).
#include <fcregions/fcregions.hpp>
#include <iostream>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: draw_figure PROBLEM.json OUT_PREFIX\n";
    return 2;
  }
  if (!fcregions::figures_available()) {
    std::cerr << "error: this fcregions was built without figures (FCREGIONS_FIGURES=OFF)\n";
    return 2;
  }
  try {
    const fcregions::Problem problem = fcregions::load_problem(argv[1]);
    for (fcregions::Method method : fcregions::kAllMethods) {
      const fcregions::Result result = fcregions::solve(problem, method);
      const std::string path = std::string(argv[2]) + "-" + fcregions::to_string(method) + ".svg";
      fcregions::write_figure(problem, result, path);
      std::cout << path << ": " << fcregions::to_string(result.status);
      if (result.status == fcregions::Status::found) std::cout << ", min length " << result.min_length();
      std::cout << "\n";
    }
    return 0;
  } catch (const fcregions::InputError& e) {
    std::cerr << "error: " << argv[1] << ": " << e.what() << "\n";
    return 2;
  } catch (const fcregions::Error& e) {  // a figure that cannot be written (OutputError)
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}
