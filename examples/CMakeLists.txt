# Programs that use an installed fcregions exactly as a user would:
#   cmake --install build --prefix PREFIX
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build-examples
# CI builds and runs them against a fresh install (.ci/consumer).
cmake_minimum_required(VERSION 3.16)
project(fcregions_examples LANGUAGES CXX)

find_package(fcregions REQUIRED)

add_executable(solve_and_certify solve_and_certify.cpp)
target_link_libraries(solve_and_certify PRIVATE fcregions::fcregions)

add_executable(best_assignment best_assignment.cpp)
target_link_libraries(best_assignment PRIVATE fcregions::fcregions)

add_executable(draw_figure draw_figure.cpp)
target_link_libraries(draw_figure PRIVATE fcregions::fcregions)
