cmake_minimum_required(VERSION 3.16)
project(fcregions VERSION 0.1.0 LANGUAGES CXX)

option(FCREGIONS_BUILD_TESTS "Build the Catch2 test suite" ON)
option(FCREGIONS_BUILD_BENCH "Build the Google Benchmark programs" OFF)
option(FCREGIONS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FCREGIONS_FUZZ "Build the libFuzzer target (needs clang)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(cmake/Dependencies.cmake)

# Settings every target of this project shares.
function(fcregions_target_settings target)
  target_compile_features(${target} PUBLIC cxx_std_17)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
  # No a * b + c fused into one fma unless the code says so: the copies for
  # FMA processors (base/fma_clones.hpp) must compute what the others do.
  target_compile_options(${target} PRIVATE -ffp-contract=off)
  if(FCREGIONS_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-sanitize-recover=undefined
                                              -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
  if(FCREGIONS_FUZZ)
    # Edge coverage for libFuzzer everywhere: inline counters cost the tests
    # almost nothing (measured: 5.47 s against 5.32 s of CPU on a property
    # test under the sanitizers), so one build serves the sanitized tests
    # and the fuzzers. Comparison tracing (-fsanitize=fuzzer-no-link), which
    # lets the fuzzer guess the bytes a parser compares against but made the
    # same test take 30.7 s, only where input is parsed: FCREGIONS_FUZZ_PARSERS.
    target_compile_options(${target} PRIVATE -fsanitize-coverage=inline-8bit-counters,pc-table)
  endif()
endfunction()
# The sources that parse what the fuzzers feed (set_source_files_properties
# below gives them comparison tracing); paths under src/.
set(FCREGIONS_FUZZ_PARSERS model/problem_json.cpp model/field_checks.cpp model/known_fields.cpp
    io/result_json.cpp io/method_details_json.cpp cli/app.cpp cli/validators.cpp library/library_json.cpp
    library/library_jsonl.cpp library/library_query_jsonl.cpp library/library_meta.cpp)

include(cmake/Modules.cmake)

# The modules, from the bottom layer up (docs/architecture.md has the
# picture). DEPENDS names the modules directly below that a module uses.
fcregions_module(base
  SOURCES base/error.cpp base/nearest_name.cpp base/replace_file.cpp
  HEADERS base/tolerance.hpp base/number_text.hpp base/file_error.hpp base/nearest_name.hpp base/replace_file.hpp base/large_array.hpp base/radix_sort.hpp base/lazy.hpp base/fma_clones.hpp
  PUBLIC_HEADERS error.hpp)
fcregions_module(geometry
  SOURCES geometry/geometry.cpp geometry/kinematics.cpp geometry/hull_surface.cpp
  HEADERS geometry/kinematics.hpp geometry/directions.hpp geometry/hull_surface.hpp
  PUBLIC_HEADERS geometry.hpp
  DEPENDS base)
fcregions_module(model
  SOURCES model/problem.cpp model/problem_json.cpp model/field_checks.cpp model/known_fields.cpp model/wrench.cpp
          model/dependent_sets.cpp model/set_finder.cpp model/set_cursor.cpp model/result.cpp model/face.cpp
          model/smooth_faces.cpp
  HEADERS model/face.hpp model/smooth_faces.hpp model/problem_json.hpp model/field_checks.hpp model/known_fields.hpp model/wrench_vectors.hpp model/affine.hpp model/dependent_sets.hpp model/set_numbers.hpp model/side_table.hpp model/set_finder.hpp model/set_cursor.hpp
  PUBLIC_HEADERS problem.hpp result.hpp
  DEPENDS geometry)
fcregions_module(io
  SOURCES io/result_json.cpp io/method_details_json.cpp
  HEADERS io/result_json.hpp io/method_details_json.hpp
  DEPENDS model)
fcregions_module(solvers
  SOURCES solvers/simplex.cpp solvers/nlopt_program.cpp solvers/region_program.cpp
  HEADERS solvers/simplex.hpp solvers/glpk_simplex.hpp solvers/nlopt_program.hpp solvers/region_program.hpp
  DEPENDS model
  LIBRARIES NLopt::nlopt_cxx)
target_include_directories(fcregions_solvers PUBLIC ${GLPK_INCLUDE_DIR})
fcregions_module(constraints
  SOURCES constraints/constraints.cpp
  HEADERS constraints/constraints.hpp
  DEPENDS model)
fcregions_module(closure
  SOURCES closure/closure.cpp closure/closure_model.cpp closure/certificate.cpp
  HEADERS closure/closure_model.hpp closure/certificate.hpp closure/deciding_sets.hpp
  PUBLIC_HEADERS closure.hpp
  DEPENDS constraints solvers)
fcregions_module(quality
  SOURCES quality/quality.cpp quality/quality_frame.cpp quality/quality_bound.cpp quality/ball_bound.cpp
  HEADERS quality/quality.hpp quality/quality_frame.hpp quality/quality_bound.hpp quality/boundary_search.hpp quality/ball_bound.hpp
  DEPENDS closure)
# Regions on faces: the edge problems of a problem on faces and the
# certificate of every combination of pieces.
fcregions_module(faces
  SOURCES faces/face_problem.cpp faces/face_certificate.cpp
  HEADERS faces/face_problem.hpp faces/face_certificate.hpp
  DEPENDS quality)
fcregions_module(subspaces
  SOURCES subspaces/subspaces.cpp subspaces/algorithm2.cpp subspaces/algorithm2_bounds.cpp
          subspaces/convex_polygon.cpp subspaces/placement.cpp subspaces/box_lp.cpp subspaces/grow.cpp
  HEADERS subspaces/subspaces.hpp subspaces/algorithm2.hpp subspaces/algorithm2_roles.hpp
          subspaces/convex_polygon.hpp subspaces/placement.hpp subspaces/box_lp.hpp subspaces/grow.hpp
  DEPENDS closure)
# What every method shares: the outcome and context types, and the polish
# within distance limits. Each method is a module of its own, so that no
# method can include another.
fcregions_module(method
  SOURCES methods/polish.cpp
  HEADERS methods/method.hpp methods/polish.hpp
  DEPENDS closure)
fcregions_module(heuristic
  SOURCES methods/heuristic.cpp
  HEADERS methods/heuristic.hpp
  DEPENDS method subspaces)
fcregions_module(optimize
  SOURCES methods/optimize.cpp methods/subspace_program.cpp
  HEADERS methods/optimize.hpp methods/subspace_program.hpp
  DEPENDS method subspaces quality)
fcregions_module(lp
  SOURCES methods/lp.cpp
  HEADERS methods/lp.hpp
  DEPENDS method subspaces)
fcregions_module(global
  SOURCES global/global.cpp global/pair_lp.cpp global/bound_order.cpp
  HEADERS global/global.hpp global/pair_lp.hpp global/bound_order.hpp global/set_table.hpp
  DEPENDS method subspaces)
fcregions_module(pipeline
  SOURCES pipeline/solve.cpp pipeline/dispatch.cpp pipeline/dominance.cpp pipeline/size_limits.cpp
          pipeline/hand_limits.cpp pipeline/threshold.cpp pipeline/threshold_search.cpp
          pipeline/threshold_starts.cpp pipeline/threshold_refine.cpp pipeline/threshold_exact.cpp pipeline/threshold_first.cpp
          pipeline/face_solve.cpp
  HEADERS pipeline/face_solve.hpp pipeline/dispatch.hpp pipeline/dominance.hpp pipeline/size_limits.hpp pipeline/hand_limits.hpp
          pipeline/threshold.hpp pipeline/threshold_search.hpp pipeline/threshold_starts.hpp
          pipeline/threshold_refine.hpp pipeline/threshold_exact.hpp pipeline/threshold_first.hpp
  PUBLIC_HEADERS solve.hpp
  DEPENDS heuristic optimize lp global quality io faces)
fcregions_module(tradeoff
  SOURCES tradeoff/tradeoff.cpp tradeoff/tradeoff_json.cpp tradeoff/best_grasp.cpp tradeoff/grasp_search.cpp
          tradeoff/binding.cpp tradeoff/q_max_bound.cpp
  HEADERS tradeoff/grasp_search.hpp tradeoff/binding.hpp tradeoff/q_max_bound.hpp
  PUBLIC_HEADERS tradeoff.hpp
  DEPENDS pipeline)
fcregions_module(library
  SOURCES library/library.cpp library/library_json.cpp library/library_options.cpp
  HEADERS library/library_json.hpp library/library_options.hpp
  PUBLIC_HEADERS library.hpp
  DEPENDS pipeline)
if(FCREGIONS_FIGURES)
  set(fcregions_figure_sources figures/figure.cpp figures/figure_paint.cpp figures/figure_scene.cpp
      figures/figure_object.cpp figures/figure_construction.cpp figures/figure_limits.cpp
      figures/figure_quality.cpp figures/figure_legend.cpp figures/figure_navigation.cpp figures/figure_hand.cpp
      figures/tradeoff_figure.cpp)
else()
  set(fcregions_figure_sources figures/figure_unavailable.cpp)
endif()
fcregions_module(figures
  SOURCES figures/construction.cpp figures/fixed_ends.cpp ${fcregions_figure_sources}
  HEADERS figures/figure_paint.hpp figures/figure_scene.hpp figures/figure_object.hpp
          figures/figure_construction.hpp figures/figure_limits.hpp figures/figure_quality.hpp
          figures/figure_legend.hpp figures/figure_navigation.hpp figures/figure_hand.hpp
  PUBLIC_HEADERS figure.hpp
  DEPENDS tradeoff)
if(FCREGIONS_FIGURES)
  target_include_directories(fcregions_figures PRIVATE ${CAIRO_INCLUDE_DIR})
endif()
# The library's stores (JSON Lines, SQLite) and the query of a library
# (either format): for the front ends (the CLI, the Python module), not in
# libfcregions.a, which needs no SQLite.
find_package(SQLite3 REQUIRED)  # Debian's libsqlite3-dev: SQLite libraries (docs/library.md)
fcregions_module(library_stores NOT_IN_LIBRARY
  SOURCES library/library_jsonl.cpp library/library_sqlite.cpp library/library_query.cpp
          library/library_query_sqlite.cpp library/library_query_jsonl.cpp library/library_lock.cpp
          library/library_meta.cpp library/sqlite_row_writer.cpp
  HEADERS library/library_store.hpp library/library_sqlite.hpp library/sqlite.hpp library/library_query.hpp
          library/library_query_readers.hpp library/library_lock.hpp library/library_meta.hpp
          library/sqlite_row_writer.hpp
  DEPENDS library
  LIBRARIES SQLite::SQLite3)
# The HTML reports (docs/formats.md, "Library reports" and "Comparison
# reports"): a library's, from its stores' readers, and a comparison of the
# methods, with the figures; for the CLI, not in libfcregions.a.
fcregions_module(report NOT_IN_LIBRARY
  SOURCES report/svg_writer.cpp report/plot_axes.cpp report/object_chart.cpp report/histogram_chart.cpp
          report/scatter_chart.cpp report/html_page.cpp report/report_style.cpp report/library_data.cpp
          report/library_summary.cpp report/library_blob.cpp report/library_script.cpp report/library_report.cpp
          report/strip_chart.cpp report/comparison.cpp report/comparison_json.cpp report/inline_svg.cpp
          report/comparison_report.cpp report/glyph_pool.cpp
  HEADERS report/svg_writer.hpp report/plot_axes.hpp report/charts.hpp report/html_page.hpp
          report/library_data.hpp report/library_report.hpp report/comparison.hpp
          report/glyph_pool.hpp
  DEPENDS library_stores figures)

get_property(fcregions_objects GLOBAL PROPERTY FCREGIONS_MODULE_OBJECTS)
add_library(fcregions STATIC ${fcregions_objects})
add_library(fcregions::fcregions ALIAS fcregions)
fcregions_target_settings(fcregions)
target_include_directories(fcregions PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
# The public headers use none of Eigen, nlohmann-json, GLPK or NLopt: all
# four are private. The static library's users still link GLPK and NLopt;
# the header-only two are build-only, so the installed package does not
# name them at all.
target_link_libraries(fcregions PRIVATE ${GLPK_LIBRARY} NLopt::nlopt_cxx)
if(FCREGIONS_FIGURES)
  target_link_libraries(fcregions PRIVATE ${CAIRO_LIBRARY})
endif()
# The modules' headers are not installed; the programs built with the
# library in this tree (CLI, tests, Python module, benchmarks, fuzzer) see
# every module's, and Eigen and nlohmann-json, through fcregions_internal.
add_library(fcregions_internal INTERFACE)
get_property(fcregions_modules GLOBAL PROPERTY FCREGIONS_MODULES)
foreach(module IN LISTS fcregions_modules)
  target_include_directories(fcregions_internal INTERFACE "${FCREGIONS_MODULE_ROOTS}/${module}")
endforeach()
target_include_directories(fcregions_internal INTERFACE ${GLPK_INCLUDE_DIR})
target_link_libraries(fcregions_internal INTERFACE Eigen3::Eigen nlohmann_json::nlohmann_json NLopt::nlopt_cxx)

# The command line's grammar (src/cli/app.hpp: the subcommands, their
# options and validators, parsed without running anything): the CLI's and
# the options fuzzer's, so that both parse the same way.
add_library(fcregions_cli_parse STATIC
  src/cli/app.cpp
  src/cli/validators.cpp
  src/cli/version.cpp
)
# `fcregions --version`: the commit, found now ("unknown" in a tarball), on version.cpp only.
include(cmake/GitCommit.cmake)
fcregions_git_commit(${PROJECT_SOURCE_DIR} FCREGIONS_GIT_COMMIT)
set_source_files_properties(src/cli/version.cpp PROPERTIES COMPILE_DEFINITIONS
  "FCREGIONS_VERSION=\"${PROJECT_VERSION}\";FCREGIONS_GIT_COMMIT=\"${FCREGIONS_GIT_COMMIT}\"")
fcregions_target_settings(fcregions_cli_parse)
target_include_directories(fcregions_cli_parse PUBLIC ${PROJECT_SOURCE_DIR}/src/cli)
target_link_libraries(fcregions_cli_parse PUBLIC CLI11::CLI11 fcregions::fcregions fcregions_internal)

add_executable(fcregions_cli
  src/cli/main.cpp
  src/cli/cmd_fc.cpp
  src/cli/cmd_check.cpp
  src/cli/cmd_subspaces.cpp
  src/cli/cmd_solve.cpp
  src/cli/cmd_library.cpp
  src/cli/cmd_query.cpp
  src/cli/cmd_library_merge.cpp
  src/cli/cmd_tradeoff.cpp
  src/cli/cmd_faces.cpp
  src/cli/cmd_report.cpp
  src/cli/cmd_compare.cpp
  src/cli/figure_args.cpp
)
set_target_properties(fcregions_cli PROPERTIES OUTPUT_NAME fcregions)
fcregions_target_settings(fcregions_cli)
target_link_libraries(fcregions_cli PRIVATE fcregions_cli_parse fcregions_report fcregions_library_stores fcregions::fcregions
                                            fcregions_internal CLI11::CLI11 SQLite::SQLite3)

# Under the sanitizers, the modules whose time is Eigen's fixed-size
# arithmetic (3-vectors and small matrices in tight loops) keep
# AddressSanitizer and UndefinedBehaviorSanitizer's arithmetic checks
# (signed overflow, shifts, division, float casts, bounds of arrays) but
# not the five checks on pointers and objects: pointer-overflow,
# object-size, alignment, null and vptr. Those turned every inlined Eigen
# accessor into an out-of-line call (39 Eigen functions left out of line in
# quality.cpp at -O1, none without them), which made the threshold tests
# 2.5 times slower (test_quality_regions alone 50.8 s against 21.4 s with
# geometry, closure and quality so built; the whole sanitizer stage, these
# modules so built, 130 s against 158 s); what they
# would catch here, AddressSanitizer catches too (an access out of bounds,
# a null dereference as a SEGV with its stack), and these modules have no
# virtual calls.
if(FCREGIONS_SANITIZE)
  foreach(module geometry closure quality subspaces global heuristic optimize lp pipeline tradeoff solvers)
    target_compile_options(fcregions_${module} PRIVATE -fno-sanitize=pointer-overflow,object-size,alignment,null,vptr)
  endforeach()
endif()
if(FCREGIONS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FCREGIONS_FUZZ)
  list(TRANSFORM FCREGIONS_FUZZ_PARSERS PREPEND "${PROJECT_SOURCE_DIR}/src/")
  # Without the modules' precompiled headers, which clang refuses for a
  # translation unit of other sanitizer flags.
  set_source_files_properties(${FCREGIONS_FUZZ_PARSERS} PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link
                                                                   SKIP_PRECOMPILE_HEADERS ON)
  # The libFuzzer targets (.ci/fuzz runs each): a problem file through every
  # method; the CLI's command line through its parser; a JSON Lines library
  # through resume and query. Each links a static library, so it gets only
  # the objects it uses.
  function(fcregions_fuzz_target target source)
    add_executable(${target} ${source})
    fcregions_target_settings(${target})
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(${target} PRIVATE ${ARGN} fcregions::fcregions fcregions_internal)
  endfunction()
  fcregions_fuzz_target(fcregions_fuzz tests/fuzz/fuzz_problem.cpp)
  fcregions_fuzz_target(fcregions_fuzz_options tests/fuzz/fuzz_options.cpp fcregions_cli_parse)
  fcregions_fuzz_target(fcregions_fuzz_library tests/fuzz/fuzz_library.cpp fcregions_library_stores)
  # Its run's object: problems/regular-12gon.json.
  target_compile_definitions(fcregions_fuzz_library PRIVATE FCREGIONS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # The three at once, for .ci/fuzz.
  add_custom_target(fcregions_fuzzers DEPENDS fcregions_fuzz fcregions_fuzz_options fcregions_fuzz_library)
endif()
if(FCREGIONS_BUILD_BENCH)
  add_subdirectory(bench)
endif()
add_subdirectory(python)  # the Python package, when FCREGIONS_PYTHON (defined there) is ON

include(GNUInstallDirs)
install(TARGETS fcregions EXPORT fcregionsTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS fcregions_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT fcregionsTargets NAMESPACE fcregions:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fcregions)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/fcregionsConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/fcregionsConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fcregions)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/fcregionsConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/fcregionsConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/fcregionsConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fcregions)
