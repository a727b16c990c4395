find_package(benchmark QUIET)
fcregions_require(benchmark_FOUND libbenchmark-dev)
# One benchmark program per source file: fcregions_add_bench(NAME FILE).
function(fcregions_add_bench name file)
  add_executable(${name} ${file})
  fcregions_target_settings(${name})
  target_link_libraries(${name} PRIVATE fcregions::fcregions benchmark::benchmark)
endfunction()
