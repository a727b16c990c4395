include(Catch)
add_executable(fcregions_tests
  main.cpp
)
fcregions_target_settings(fcregions_tests)
target_link_libraries(fcregions_tests PRIVATE fcregions::fcregions Catch2::Catch2)
target_compile_definitions(fcregions_tests PRIVATE FCREGIONS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catch_discover_tests(fcregions_tests)
