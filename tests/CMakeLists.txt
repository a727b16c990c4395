include(Catch)
add_executable(fcregions_tests
  main.cpp
  support/random_problems.cpp
  support/reference_closure.cpp
  support/closed_forms.cpp
  support/transforms.cpp
  test_polygon.cpp
  test_problem.cpp
  test_closure.cpp
  test_problem_files.cpp
  test_cli.cpp
)
fcregions_target_settings(fcregions_tests)
target_include_directories(fcregions_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fcregions_tests PRIVATE fcregions::fcregions Catch2::Catch2)
target_compile_definitions(fcregions_tests PRIVATE
  FCREGIONS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FCREGIONS_CLI="$<TARGET_FILE:fcregions_cli>")
catch_discover_tests(fcregions_tests)
