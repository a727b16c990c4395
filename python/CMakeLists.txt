# The Python package `fcregions` (pybind11), built into
# ${CMAKE_BINARY_DIR}/python/fcregions/ and installed into the interpreter's
# site-packages (dist-packages on Debian). See docs/python.md.
#
# Built against Debian's interpreter /usr/bin/python3 and its packages
# (python3-dev, pybind11-dev, python3-numpy), never whatever `python3` comes
# first on PATH (on some machines a pyenv interpreter without them). Choose
# another with -DPython3_EXECUTABLE=...

if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The interpreter the Python package is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)  # uses the Python3 found above
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy" RESULT_VARIABLE fcregions_no_numpy
                  OUTPUT_QUIET ERROR_QUIET)
endif()

set(fcregions_python_missing "")
if(NOT Python3_FOUND)
  set(fcregions_python_missing "python3-dev (the interpreter's headers)")
elseif(NOT pybind11_FOUND)
  set(fcregions_python_missing "pybind11-dev")
elseif(fcregions_no_numpy)
  set(fcregions_python_missing "python3-numpy (for ${Python3_EXECUTABLE})")
endif()
# An instrumented module would not load into an uninstrumented interpreter.
set(fcregions_python_default ON)
if(fcregions_python_missing OR FCREGIONS_SANITIZE OR FCREGIONS_FUZZ)
  set(fcregions_python_default OFF)
endif()
option(FCREGIONS_PYTHON "Build the Python package (needs pybind11-dev, python3-dev, python3-numpy)"
       ${fcregions_python_default})
if(NOT FCREGIONS_PYTHON)
  if(fcregions_python_missing)
    message(STATUS "fcregions: not building the Python package: ${fcregions_python_missing} not found")
  else()
    message(STATUS "fcregions: not building the Python package (FCREGIONS_PYTHON is OFF)")
  endif()
  return()
endif()
if(fcregions_python_missing)
  message(FATAL_ERROR "FCREGIONS_PYTHON is ON but ${fcregions_python_missing} was not found: "
                      "apt-get install pybind11-dev python3-dev python3-numpy")
endif()
message(STATUS "fcregions: Python package for ${Python3_EXECUTABLE} (Python ${Python3_VERSION})")

# The static library (and so every module's objects) goes into a shared module.
set_target_properties(fcregions PROPERTIES POSITION_INDEPENDENT_CODE ON)
get_property(fcregions_modules GLOBAL PROPERTY FCREGIONS_MODULES)
foreach(module IN LISTS fcregions_modules)
  get_target_property(type fcregions_${module} TYPE)
  if(type STREQUAL "OBJECT_LIBRARY")
    set_target_properties(fcregions_${module} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  endif()
endforeach()

set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/fcregions)
# NO_EXTRAS: no link-time optimisation (the work is in the static library, built without it).
# fcregions.query runs the library's query of an SQLite library (src/library/library_query.cpp,
# in the module library_stores), and fcregions.compare the CLI's comparison (the module report),
# both linked into the module.
pybind11_add_module(fcregions_python MODULE NO_EXTRAS
  _core.cpp
  _query.cpp
  bind_compare.cpp
  bind_errors.cpp
  bind_fc.cpp
  bind_libraries.cpp
  bind_problems.cpp
  bind_solve.cpp
  bind_tradeoff.cpp
  shared.cpp
)
set_target_properties(fcregions_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${package_dir})
fcregions_target_settings(fcregions_python)
# pybind11's headers are most of what each bind_*.cpp costs to compile: parsed once.
target_precompile_headers(fcregions_python PRIVATE <pybind11/pybind11.h> <pybind11/stl.h> <pybind11/numpy.h>
                                                   <pybind11/stl/filesystem.h> <nlohmann/json.hpp>)
target_compile_definitions(fcregions_python PRIVATE FCREGIONS_VERSION="${PROJECT_VERSION}")
# glp_free_env() for the threads Python starts (see shared.hpp).
target_include_directories(fcregions_python PRIVATE ${GLPK_INCLUDE_DIR})
target_link_libraries(fcregions_python PRIVATE fcregions_report fcregions_library_stores fcregions::fcregions fcregions_internal ${GLPK_LIBRARY}
                                               SQLite::SQLite3)

set(package_files __init__.py __init__.pyi _outline.py _plot.py dask.py outline.py py.typed)
foreach(file IN LISTS package_files)
  configure_file(fcregions/${file} ${package_dir}/${file} COPYONLY)
endforeach()

# Where the interpreter looks for packages under the install prefix:
# Debian's lib/python3.X/dist-packages (its posix_prefix scheme still says
# site-packages, which Debian's interpreter does not search), else the
# interpreter's own scheme.
execute_process(
  COMMAND ${Python3_EXECUTABLE} -c
          "import sysconfig; p = sysconfig.get_path('platlib', 'posix_prefix', vars={'base': '', 'platbase': ''}).lstrip('/'); print(p.replace('site-packages', 'dist-packages') if 'deb_system' in sysconfig.get_scheme_names() else p)"
  OUTPUT_VARIABLE fcregions_python_platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
set(FCREGIONS_PYTHON_INSTALL_DIR "${fcregions_python_platlib}" CACHE STRING
    "Where the Python package is installed, relative to CMAKE_INSTALL_PREFIX")
install(TARGETS fcregions_python LIBRARY DESTINATION ${FCREGIONS_PYTHON_INSTALL_DIR}/fcregions)
list(TRANSFORM package_files PREPEND fcregions/)
install(FILES ${package_files} DESTINATION ${FCREGIONS_PYTHON_INSTALL_DIR}/fcregions)

if(FCREGIONS_BUILD_TESTS)
  # What the tests import, and the Debian package it comes from.
  foreach(module_package pytest:python3-pytest distributed:python3-distributed matplotlib:python3-matplotlib)
    string(REPLACE ":" ";" module_package ${module_package})
    list(GET module_package 0 module)
    list(GET module_package 1 package)
    execute_process(COMMAND ${Python3_EXECUTABLE} -c "import ${module}" RESULT_VARIABLE missing OUTPUT_QUIET ERROR_QUIET)
    if(missing)
      set(found FALSE)
    else()
      set(found TRUE)
    endif()
    fcregions_require(found ${package})
  endforeach()
  # The suite runs against the installed package (.ci/python-install, which CI runs), not here:
  # ctest has only test_install.py (`cmake --install`), unless FCREGIONS_PYTHON_CTEST is ON,
  # which registers every file, one ctest test each, run against this build tree.
  option(FCREGIONS_PYTHON_CTEST "Register the whole Python suite in ctest, against the build tree" OFF)
  set(fcregions_python_tests install)
  if(FCREGIONS_PYTHON_CTEST)
    list(APPEND fcregions_python_tests problem solve results random fc library query tradeoff dask plot exact_needles
         field_typos threads outline)
  endif()
  foreach(name IN LISTS fcregions_python_tests)
    add_test(NAME python_${name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_${name}.py)
    set_tests_properties(python_${name} PROPERTIES TIMEOUT 300 ENVIRONMENT
      "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg;FCREGIONS_CLI=$<TARGET_FILE:fcregions_cli>;FCREGIONS_BUILD_DIR=${CMAKE_BINARY_DIR};FCREGIONS_PYTHON_INSTALL_DIR=${FCREGIONS_PYTHON_INSTALL_DIR};CMAKE_COMMAND=${CMAKE_COMMAND}")
  endforeach()
endif()
