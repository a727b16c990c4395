# The library's modules (docs/architecture.md): one object library per
# module, linked only to the modules below it, so that an include of a
# module that is not below fails to compile.
#
# How: each module gets an include root of its own in the build tree,
# holding links to its own headers only (its private headers from src/, its
# public ones from include/fcregions/). A module sees the roots of the
# modules it links, and of theirs, and nothing else; so `#include
# "pipeline/solve.hpp"` in a method finds no file. (Write includes with the
# module's folder, "model/affine.hpp", never a bare "affine.hpp": the
# compiler looks beside the including file first.)

set(FCREGIONS_MODULE_ROOTS "${CMAKE_BINARY_DIR}/module-roots")
# The headers most of the library's files parse (nlohmann-json and Eigen
# cost a second or two each per file): precompiled once, by the first
# module with sources, and reused by every other.
set(FCREGIONS_PRECOMPILED <algorithm> <cmath> <optional> <string> <vector> <Eigen/Core> <nlohmann/json.hpp>)
set(FCREGIONS_PCH_TARGET "")
set_property(GLOBAL PROPERTY FCREGIONS_MODULES "")
set_property(GLOBAL PROPERTY FCREGIONS_MODULE_OBJECTS "")

# fcregions_module(NAME
#   [SOURCES files...]          under src/
#   [HEADERS files...]          private headers, under src/ ("model/affine.hpp")
#   [PUBLIC_HEADERS names...]   public headers, in include/fcregions/
#   [DEPENDS modules...]        the modules directly below that it uses
#   [LIBRARIES targets...]      other libraries it uses (their usage requirements)
#   [NOT_IN_LIBRARY])           its objects are not part of libfcregions.a (the front ends link it)
function(fcregions_module name)
  cmake_parse_arguments(M "NOT_IN_LIBRARY" "" "SOURCES;HEADERS;PUBLIC_HEADERS;DEPENDS;LIBRARIES" ${ARGN})
  set(root "${FCREGIONS_MODULE_ROOTS}/${name}")
  file(REMOVE_RECURSE "${root}")
  foreach(header IN LISTS M_HEADERS)
    if(NOT EXISTS "${PROJECT_SOURCE_DIR}/src/${header}")
      message(FATAL_ERROR "module ${name}: no header src/${header}")
    endif()
    get_filename_component(dir "${root}/${header}" DIRECTORY)
    file(MAKE_DIRECTORY "${dir}")
    file(CREATE_LINK "${PROJECT_SOURCE_DIR}/src/${header}" "${root}/${header}" SYMBOLIC)
  endforeach()
  foreach(header IN LISTS M_PUBLIC_HEADERS)
    if(NOT EXISTS "${PROJECT_SOURCE_DIR}/include/fcregions/${header}")
      message(FATAL_ERROR "module ${name}: no public header include/fcregions/${header}")
    endif()
    file(MAKE_DIRECTORY "${root}/fcregions")
    file(CREATE_LINK "${PROJECT_SOURCE_DIR}/include/fcregions/${header}" "${root}/fcregions/${header}" SYMBOLIC)
  endforeach()
  file(MAKE_DIRECTORY "${root}")
  set(target fcregions_${name})
  list(TRANSFORM M_SOURCES PREPEND "${PROJECT_SOURCE_DIR}/src/")
  if(M_SOURCES)
    add_library(${target} OBJECT ${M_SOURCES})
    fcregions_target_settings(${target})
    target_include_directories(${target} PUBLIC "${root}")
    # Eigen and nlohmann-json are header-only and private to the library:
    # any module may use them (no public header does: .ci/consumer checks).
    target_link_libraries(${target} PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
                                           ${M_LIBRARIES})
    if(NOT FCREGIONS_PCH_TARGET)
      target_precompile_headers(${target} PRIVATE ${FCREGIONS_PRECOMPILED})
      set(FCREGIONS_PCH_TARGET ${target} PARENT_SCOPE)
    else()
      target_precompile_headers(${target} REUSE_FROM ${FCREGIONS_PCH_TARGET})
    endif()
    if(NOT M_NOT_IN_LIBRARY)
      set_property(GLOBAL APPEND PROPERTY FCREGIONS_MODULE_OBJECTS "$<TARGET_OBJECTS:${target}>")
    endif()
  else()
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE "${root}")
  endif()
  foreach(dep IN LISTS M_DEPENDS)
    if(NOT TARGET fcregions_${dep})
      message(FATAL_ERROR "module ${name} depends on ${dep}, which is not defined before it")
    endif()
    if(M_SOURCES)
      target_link_libraries(${target} PUBLIC fcregions_${dep})
    else()
      target_link_libraries(${target} INTERFACE fcregions_${dep})
    endif()
  endforeach()
  if(NOT M_SOURCES)
    target_link_libraries(${target} INTERFACE ${M_LIBRARIES})
  endif()
  set_property(GLOBAL APPEND PROPERTY FCREGIONS_MODULES ${name})
endfunction()
