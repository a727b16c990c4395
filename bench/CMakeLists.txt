find_package(benchmark QUIET)
fcregions_require(benchmark_FOUND libbenchmark-dev)
find_package(Qhull QUIET)
fcregions_require(Qhull_FOUND libqhull-dev)

# Extra flags for every benchmark file: CI compiles the programs only to keep
# them compiling (-O1 there, a third less work than Release's -O3);
# bench/bench_report.sh builds its own Release tree to run them.
set(FCREGIONS_BENCH_FLAGS "" CACHE STRING "Extra compile flags for the benchmark programs")
separate_arguments(fcregions_bench_flags UNIX_COMMAND "${FCREGIONS_BENCH_FLAGS}")

# What users would pick instead of fcregions, written here from their
# published descriptions: qhull's hull test of GraspIt! and Dex-Net (shared
# with the tests, tests/support/wrench_hull.hpp), and the search-zone method
# of icrcpp.
add_library(fcregions_bench_alternatives STATIC ${PROJECT_SOURCE_DIR}/tests/support/wrench_hull.cpp search_zones.cpp)
fcregions_target_settings(fcregions_bench_alternatives)
target_compile_options(fcregions_bench_alternatives PRIVATE ${fcregions_bench_flags})
target_include_directories(fcregions_bench_alternatives PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(fcregions_bench_alternatives PUBLIC fcregions::fcregions fcregions_internal Qhull::qhull_r)

# One benchmark program per source file bench_NAME.cpp; all read the
# instances in problems/bench/ (bench_instances.hpp).
foreach(name bench_global bench_closure bench_baseline bench_subspaces bench_methods bench_library bench_quality
             bench_kinematics)
  add_executable(${name} ${name}.cpp)
  fcregions_target_settings(${name})
  target_compile_options(${name} PRIVATE ${fcregions_bench_flags})
  target_link_libraries(${name} PRIVATE fcregions_bench_alternatives benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE FCREGIONS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()

# The library's stores alone (bench/bench_library_formats.sh runs it): not
# a Google Benchmark program, since each call writes a whole library.
add_executable(bench_library_stores bench_library_stores.cpp)
fcregions_target_settings(bench_library_stores)
target_compile_options(bench_library_stores PRIVATE ${fcregions_bench_flags})
target_link_libraries(bench_library_stores PRIVATE fcregions_library_stores fcregions::fcregions fcregions_internal
                                                   SQLite::SQLite3)
