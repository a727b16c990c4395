// Test runner: Catch2's own, plus --cases to scale the number of seeded
// random cases of the property tests (default: the FCREGIONS_CASES
// environment variable, else 1; CI runs fewer under the sanitizers).
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>
#include <cstdlib>

#include "support/random_problems.hpp"

int main(int argc, char* argv[]) {
  if (const char* env = std::getenv("FCREGIONS_CASES")) fcregions::test::case_scale = std::atof(env);
  Catch::Session session;
  using Catch::clara::Opt;
  auto cli = session.cli() |
             Opt(fcregions::test::case_scale, "scale")["--cases"]("multiply the number of random cases (default 1)");
  session.cli(cli);
  if (const int rc = session.applyCommandLine(argc, argv); rc != 0) return rc;
  return session.run();
}
