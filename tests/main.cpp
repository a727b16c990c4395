// Test runner: Catch2's own, plus --cases to scale the number of seeded
// random cases of the property tests (CI may run more than the default).
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include "support/random_problems.hpp"

int main(int argc, char* argv[]) {
  Catch::Session session;
  using Catch::clara::Opt;
  auto cli = session.cli() |
             Opt(fcregions::test::case_scale, "scale")["--cases"]("multiply the number of random cases (default 1)");
  session.cli(cli);
  if (const int rc = session.applyCommandLine(argc, argv); rc != 0) return rc;
  return session.run();
}
