// Solve a problem file with the global method and certify the regions again
// with the library's exact LP certificate.
//   solve_and_certify PROBLEM.json
#include <fcregions/fcregions.hpp>
#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: solve_and_certify PROBLEM.json\n";
    return 2;
  }
  try {
    const fcregions::Problem problem = fcregions::load_problem(argv[1]);
    const fcregions::Result result = fcregions::solve(problem, fcregions::Method::global);
    if (result.status != fcregions::Status::found) {
      std::cout << "no regions: " << result.reason << "\n";
      return 1;
    }
    for (const fcregions::Region& r : result.regions)
      std::cout << "finger " << r.finger << "  edge " << problem.fingers[r.finger].edge << "  s [" << r.s.lo
                << ", " << r.s.hi << "]\n";
    const fcregions::ClosureVerdict verdict =
        fcregions::certify_box(fcregions::build_grasp_model(problem), fcregions::box_of(result.regions));
    std::cout << "min length " << result.min_length() << ", " << fcregions::to_string(verdict.closure) << "\n";
    return verdict.closure == fcregions::Closure::not_fc ? 3 : 0;
  } catch (const fcregions::InputError& e) {
    std::cerr << "error: " << argv[1] << ": " << e.what() << "\n";
    return 2;
  }
}
