find_package(benchmark QUIET)
fcregions_require(benchmark_FOUND libbenchmark-dev)
# One benchmark program per source file: fcregions_add_bench(NAME FILE).
function(fcregions_add_bench name file)
  add_executable(${name} ${file})
  fcregions_target_settings(${name})
  target_link_libraries(${name} PRIVATE fcregions::fcregions benchmark::benchmark)
endfunction()
fcregions_add_bench(bench_subspaces bench_subspaces.cpp)
fcregions_add_bench(bench_baseline bench_baseline.cpp)
target_compile_definitions(bench_baseline PRIVATE FCREGIONS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")  # the 12-gon object
fcregions_add_bench(bench_global bench_global.cpp)
fcregions_add_bench(bench_methods bench_methods.cpp)
target_compile_definitions(bench_methods PRIVATE FCREGIONS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
