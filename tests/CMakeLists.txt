include(Catch)
add_executable(fcregions_tests
  main.cpp
  support/random_problems.cpp
  support/shipped_problems.cpp
  test_subspaces.cpp
  test_paper_methods.cpp
  test_box_lp.cpp
  test_lp.cpp
  test_heuristic.cpp
  test_optimize.cpp
  support/reference_closure.cpp
  support/closed_forms.cpp
  support/transforms.cpp
  support/run_cli.cpp
  test_library.cpp
  test_figure.cpp
  test_polygon.cpp
  test_problem.cpp
  test_closure.cpp
  test_fast_closure.cpp
  test_global.cpp
  test_problem_files.cpp
  test_cli.cpp
  test_metamorphic.cpp
  test_stress.cpp
  test_limits.cpp
)
fcregions_target_settings(fcregions_tests)
target_include_directories(fcregions_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fcregions_tests PRIVATE fcregions::fcregions Catch2::Catch2)
target_link_libraries(fcregions_tests PRIVATE EXPAT::EXPAT ${CAIRO_LIBRARY})  # test_figure reads SVG and PNG back
target_include_directories(fcregions_tests PRIVATE ${CAIRO_INCLUDE_DIR})
target_compile_definitions(fcregions_tests PRIVATE
  FCREGIONS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FCREGIONS_CLI="$<TARGET_FILE:fcregions_cli>")
catch_discover_tests(fcregions_tests PROPERTIES ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
