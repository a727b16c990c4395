include(Catch)
# The helpers every test file shares (random problems, reference
# implementations, the CLI runner): compiled like the library, since the
# random cases spend their time in them.
add_library(fcregions_test_support STATIC
  support/random_problems.cpp
  support/shipped_problems.cpp
  support/reference_closure.cpp
  support/closed_forms.cpp
  support/transforms.cpp
  support/run_cli.cpp
  support/independent_search.cpp
  support/wrench_hull.cpp
  support/refuted_box.cpp
  support/face_checks.cpp
)
fcregions_target_settings(fcregions_test_support)
target_include_directories(fcregions_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The paths only tests/support is compiled with (support/run_cli.hpp: the test
# files ask it, so they compile the same in every checkout).
target_compile_definitions(fcregions_test_support PRIVATE
  FCREGIONS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FCREGIONS_CLI="$<TARGET_FILE:fcregions_cli>")
# qhull (Debian's libqhull-dev, tests and benchmarks only): the independent hull of support/wrench_hull.cpp.
find_package(Qhull QUIET)
fcregions_require(Qhull_FOUND libqhull-dev)
target_link_libraries(fcregions_test_support PUBLIC fcregions::fcregions fcregions_internal Catch2::Catch2
                                             PRIVATE Qhull::qhull_r)

add_executable(fcregions_tests
  main.cpp
  test_subspaces.cpp
  test_paper_methods.cpp
  test_box_lp.cpp
  test_lp.cpp
  test_heuristic.cpp
  test_optimize.cpp
  test_library.cpp
  test_library_scale.cpp
  test_library_readers.cpp
  test_library_faces.cpp
  test_replace_file.cpp
  test_suite_names.cpp
  test_large_array.cpp
  test_radix_sort.cpp
  test_polygon.cpp
  test_problem.cpp
  test_closure.cpp
  test_fast_closure.cpp
  test_global.cpp
  test_global_search.cpp
  test_problem_files.cpp
  test_cli.cpp
  test_cli_strict.cpp
  test_cli_parse.cpp
  test_metamorphic.cpp
  test_stress.cpp
  test_limits.cpp
  test_translation.cpp
  test_extreme_input.cpp
  test_simplex.cpp
  test_quality.cpp
  test_kinematics.cpp
  test_method_details.cpp
  test_result_io.cpp
  test_kinematic_limits.cpp
  test_hand.cpp
  test_quality_regions.cpp
  test_quality_exact.cpp
  test_tradeoff.cpp
  test_tolerance_boundaries.cpp
  test_field_typos.cpp
  test_faces.cpp
  test_face_certificate.cpp
  test_exact_stage.cpp
  test_boundary_search.cpp
  test_report.cpp
  test_compare.cpp
  test_certificate_margins.cpp
  test_certificate_oracle.cpp
  test_quality_oracle.cpp
  test_constraint_boxes.cpp
  test_support_oracle.cpp
  test_hull_surface.cpp
  test_certificate_envelope.cpp
  test_set_finder.cpp
  test_global_on_demand.cpp
  test_bound_order.cpp
  test_constraint_results.cpp
  test_exact_frictionless.cpp
  test_ball_bound.cpp
  test_lp_start.cpp
)
fcregions_target_settings(fcregions_tests)
# The test files themselves only build inputs and compare answers; their
# time goes to the library. FCREGIONS_TEST_FLAGS compiles them with other
# flags than the library: .ci/run's Release build passes -O1 (measured:
# test_library.cpp in 9.9 s of CPU at -O1 against 14.7 s at -O3). At -O0
# they compile faster still, but the property tests' own loops then run
# 15-60 % slower under the sanitizers, which eats the gain.
set(FCREGIONS_TEST_FLAGS "" CACHE STRING "Extra compile flags for the test files (not the library, not tests/support)")
separate_arguments(fcregions_test_flags UNIX_COMMAND "${FCREGIONS_TEST_FLAGS}")
target_compile_options(fcregions_tests PRIVATE ${fcregions_test_flags})
# The CLI's grammar, for test_cli_parse.cpp.
target_link_libraries(fcregions_tests PRIVATE fcregions_test_support fcregions_cli_parse)
# Catch2's single header and nlohmann-json are most of what a test file
# costs to compile (and far more under the sanitizers): parsed once, into a
# precompiled header. main.cpp defines CATCH_CONFIG_RUNNER before its include,
# so it compiles without it.
target_precompile_headers(fcregions_tests PRIVATE <catch2/catch.hpp> <nlohmann/json.hpp> <algorithm> <cmath>
                                                  <filesystem> <fstream> <optional> <string> <vector>)
set_source_files_properties(main.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
# solvers/glpk_simplex.hpp, the library's private way of running GLPK, is tested directly.
target_link_libraries(fcregions_tests PRIVATE ${GLPK_LIBRARY})
target_link_libraries(fcregions_tests PRIVATE fcregions::fcregions fcregions_internal Catch2::Catch2)
# test_library.cpp edits an SQLite library's meta as an older build wrote it;
# test_library_scale.cpp sorts the SQLite row writer's buffer.
target_link_libraries(fcregions_tests PRIVATE SQLite::SQLite3 fcregions_library_stores)
if(FCREGIONS_FIGURES)
  target_sources(fcregions_tests PRIVATE test_figure.cpp)
  target_link_libraries(fcregions_tests PRIVATE EXPAT::EXPAT ${CAIRO_LIBRARY})  # test_figure reads SVG and PNG back
  target_include_directories(fcregions_tests PRIVATE ${CAIRO_INCLUDE_DIR})
endif()
# One ctest a test case, or (FCREGIONS_TESTS_PER_FILE, the sanitizer build's:
# .ci/setup-sanitize) one a test file, its cases selected by Catch2's file-name
# tag (not the hidden ones, which discovery leaves out too). A sanitized process costs about 0.1 s to start and to check for leaks
# at exit (0.01 s unsanitized), 50 s over the 500 test cases; and a file's
# cases then share what they build once a process (test_library_scale's
# baseline libraries). The two files longest under the sanitizers start first
# (COST), so that neither is the last to end.
option(FCREGIONS_TESTS_PER_FILE "One ctest per test file instead of per test case" OFF)
set(fcregions_test_environment "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
if(FCREGIONS_TESTS_PER_FILE)
  get_target_property(fcregions_test_sources fcregions_tests SOURCES)
  foreach(source IN LISTS fcregions_test_sources)
    get_filename_component(stem "${source}" NAME_WE)
    if(NOT stem MATCHES "^test_")
      continue()
    endif()
    add_test(NAME ${stem} COMMAND fcregions_tests "-#" "[#${stem}]~[.]")
    set_tests_properties(${stem} PROPERTIES ENVIRONMENT "${fcregions_test_environment}")
  endforeach()
  set_tests_properties(test_quality_regions test_library_scale PROPERTIES COST 1000)
else()
  catch_discover_tests(fcregions_tests PROPERTIES ENVIRONMENT "${fcregions_test_environment}")
endif()

# Shipped problems and every file the CLI writes against schema/ (docs/formats.md), with Debian's
# python3-jsonschema: /usr/bin/python3 explicitly, since a python3 earlier on PATH may lack it.
find_program(FCREGIONS_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
set(FCREGIONS_JSONSCHEMA 1)
if(FCREGIONS_SYSTEM_PYTHON)
  execute_process(COMMAND ${FCREGIONS_SYSTEM_PYTHON} -c "import jsonschema"
                  RESULT_VARIABLE FCREGIONS_JSONSCHEMA OUTPUT_QUIET ERROR_QUIET)
endif()
if(FCREGIONS_JSONSCHEMA EQUAL 0)
  add_test(NAME schema_validate_outputs
           COMMAND ${FCREGIONS_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/schema/validate_outputs.py
                   --cli $<TARGET_FILE:fcregions_cli> --source ${PROJECT_SOURCE_DIR})
  set_tests_properties(schema_validate_outputs PROPERTIES
                       ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
else()
  message(STATUS "schema_validate_outputs skipped: /usr/bin/python3 cannot import jsonschema "
                 "(Debian package python3-jsonschema)")
endif()
# `fcregions --version`'s commit: "unknown" outside a git checkout (a tarball), HEAD at a checkout's top.
find_package(Git QUIET)
if(GIT_FOUND)
  add_test(NAME version_git_commit
           COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/git-commit-test
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/version/git_commit.cmake)
endif()
# The library report in headless Chromium (tests/browser/report_in_browser.py):
# not in the sanitizer build (the page, not the library, is under test), and
# skipped (exit 77, naming what is missing) without Chromium, its driver or Selenium.
if(FCREGIONS_SYSTEM_PYTHON AND FCREGIONS_FIGURES AND NOT FCREGIONS_SANITIZE)
  add_test(NAME browser_library_report
           COMMAND ${FCREGIONS_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/browser/report_in_browser.py
                   --cli $<TARGET_FILE:fcregions_cli> --source ${PROJECT_SOURCE_DIR}
                   --scratch ${CMAKE_CURRENT_BINARY_DIR}/browser)
  set_tests_properties(browser_library_report PROPERTIES SKIP_RETURN_CODE 77)
endif()
add_subdirectory(layers)
