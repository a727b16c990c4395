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
  if(FCREGIONS_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-sanitize-recover=undefined
                                              -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
  if(FCREGIONS_FUZZ)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
endfunction()

add_library(fcregions
  src/polygon.cpp
  src/problem.cpp
  src/wrench.cpp
  src/closure.cpp
  src/dependent_sets.cpp
  src/subspaces.cpp
  src/box_lp.cpp
  src/algorithm2.cpp
  src/lp.cpp
  src/heuristic.cpp
  src/optimize.cpp
  src/limit_polish.cpp
  src/nlopt_program.cpp
  src/fast_closure.cpp
  src/quality.cpp
  src/grow.cpp
  src/simplex.cpp
  src/pair_lp.cpp
  src/global.cpp
  src/solve.cpp
  src/limits.cpp
  src/result.cpp
  src/result_io.cpp
  src/library.cpp
  src/construction.cpp
  src/kinematics.cpp
  src/fixed_ends.cpp
  src/method_details_io.cpp
  src/kinematic_limits.cpp
  src/quality_frame.cpp
  src/quality_bound.cpp
  src/quality_regions.cpp
  src/tradeoff.cpp
  src/tradeoff_io.cpp
)
if(FCREGIONS_FIGURES)
  target_sources(fcregions PRIVATE src/figure.cpp src/figure_paint.cpp src/tradeoff_figure.cpp)
  target_include_directories(fcregions PRIVATE ${CAIRO_INCLUDE_DIR})
  target_link_libraries(fcregions PRIVATE ${CAIRO_LIBRARY})
else()
  target_sources(fcregions PRIVATE src/figure_unavailable.cpp)
endif()
add_library(fcregions::fcregions ALIAS fcregions)
fcregions_target_settings(fcregions)
target_include_directories(fcregions PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
# The public headers use none of Eigen, nlohmann-json, GLPK or NLopt: all
# four are private. The static library's users still link GLPK and NLopt;
# the header-only two are build-only, so the installed package does not
# name them at all.
target_link_libraries(fcregions PRIVATE $<BUILD_INTERFACE:Eigen3::Eigen> $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>
                                        ${GLPK_LIBRARY} NLopt::nlopt_cxx)
target_include_directories(fcregions PRIVATE ${GLPK_INCLUDE_DIR})
# The internal headers (src/fcregions/: the methods, their LPs, the size
# limits, the JSON forms of problems, results and library lines, the Eigen
# forms of wrenches) are not installed; the library and the programs built
# with it in this tree (CLI, tests, Python module, benchmarks, fuzzer) see
# them, and Eigen and nlohmann-json, through fcregions_internal.
add_library(fcregions_internal INTERFACE)
target_include_directories(fcregions_internal INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src>)
target_link_libraries(fcregions_internal INTERFACE Eigen3::Eigen nlohmann_json::nlohmann_json)
target_include_directories(fcregions PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)

add_executable(fcregions_cli
  src/cli/main.cpp
  src/cli/cmd_fc.cpp
  src/cli/cmd_check.cpp
  src/cli/cmd_subspaces.cpp
  src/cli/cmd_solve.cpp
  src/cli/cmd_library.cpp
  src/cli/library_jsonl.cpp
  src/cli/library_sqlite.cpp
  src/cli/library_query.cpp
  src/cli/cmd_query.cpp
  src/cli/cmd_library_merge.cpp
  src/cli/cmd_tradeoff.cpp
)
set_target_properties(fcregions_cli PROPERTIES OUTPUT_NAME fcregions)
fcregions_target_settings(fcregions_cli)
find_package(SQLite3 REQUIRED)  # Debian's libsqlite3-dev: SQLite libraries (docs/library.md)
target_link_libraries(fcregions_cli PRIVATE fcregions::fcregions fcregions_internal CLI11::CLI11 SQLite::SQLite3)

if(FCREGIONS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FCREGIONS_FUZZ)
  add_executable(fcregions_fuzz tests/fuzz/fuzz_problem.cpp)
  fcregions_target_settings(fcregions_fuzz)
  target_compile_options(fcregions_fuzz PRIVATE -fsanitize=fuzzer)
  target_link_options(fcregions_fuzz PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fcregions_fuzz PRIVATE fcregions::fcregions fcregions_internal)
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
