// The suite's own names. ctest learns the test cases from
// catch_discover_tests, which cuts a name at ';' (a CMake list separator):
// the cut name then matches no test case, so ctest runs nothing for it and
// reports it passed. Four test cases were lost that way; this keeps the
// next one out.

#include <catch2/catch.hpp>
#include <string>

TEST_CASE("no test case's name holds a semicolon, which ctest would cut and then run nothing for it") {
  const auto& tests = Catch::getRegistryHub().getTestCaseRegistry().getAllTests();
  REQUIRE(tests.size() > 400);  // the registry is the whole suite's
  for (const Catch::TestCase& test : tests) {
    CAPTURE(test.name);
    CHECK(test.name.find(';') == std::string::npos);
  }
}
