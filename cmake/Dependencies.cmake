# Every dependency comes from a Debian package; a missing one stops the
# configure step with the name of the package to install.
macro(fcregions_require found package)
  if(NOT ${found})
    message(FATAL_ERROR "fcregions needs the Debian package '${package}': apt-get install ${package}")
  endif()
endmacro()

find_package(Eigen3 3.3 QUIET NO_MODULE)
fcregions_require(Eigen3_FOUND libeigen3-dev)
find_package(nlohmann_json 3 QUIET)
fcregions_require(nlohmann_json_FOUND nlohmann-json3-dev)
find_package(CLI11 QUIET)
fcregions_require(CLI11_FOUND libcli11-dev)
find_package(NLopt QUIET PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx NO_DEFAULT_PATH)
if(NOT NLopt_FOUND)
  find_package(NLopt QUIET)
endif()
fcregions_require(NLopt_FOUND libnlopt-cxx-dev)

# GLPK ships neither a CMake config nor a pkg-config file on Debian.
find_path(GLPK_INCLUDE_DIR glpk.h)
find_library(GLPK_LIBRARY glpk)
if(GLPK_INCLUDE_DIR AND GLPK_LIBRARY)
  set(GLPK_FOUND TRUE)
endif()
fcregions_require(GLPK_FOUND libglpk-dev)

# Cairo draws the figures (SVG, PNG, PDF); found like GLPK, without pkg-config.
# Figures are optional: FCREGIONS_FIGURES defaults to ON where cairo is found.
find_path(CAIRO_INCLUDE_DIR cairo.h PATH_SUFFIXES cairo)
find_library(CAIRO_LIBRARY cairo)
if(CAIRO_INCLUDE_DIR AND CAIRO_LIBRARY)
  set(CAIRO_FOUND TRUE)
else()
  set(CAIRO_FOUND FALSE)
endif()
option(FCREGIONS_FIGURES "Build the figure output (needs cairo)" ${CAIRO_FOUND})
if(FCREGIONS_FIGURES)
  fcregions_require(CAIRO_FOUND libcairo2-dev)
endif()

if(FCREGIONS_BUILD_TESTS)
  find_package(Catch2 2 QUIET)
  fcregions_require(Catch2_FOUND catch2)
  if(FCREGIONS_FIGURES)
    find_package(EXPAT QUIET)  # comes with libcairo2-dev (via libfontconfig-dev); tests read SVGs back
    fcregions_require(EXPAT_FOUND libexpat1-dev)
  endif()
endif()
