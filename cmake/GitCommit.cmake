# The git commit a build is made from, for `fcregions --version`.
#
# fcregions_git_commit(SOURCE_DIR OUT_VAR) sets OUT_VAR to the 12-digit
# abbreviation of HEAD (`git rev-parse`) when SOURCE_DIR is the top of a git
# checkout, and to "unknown" otherwise: a tarball's sources (even one
# unpacked inside another repository), or no git on the machine. It also
# makes CMake run again when HEAD moves (a commit, a checkout), so that the
# version never names an older commit than the build's.
function(fcregions_git_commit source_dir out_var)
  set(commit "unknown")
  find_package(Git QUIET)
  if(GIT_FOUND)
    execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --show-toplevel --short=12 HEAD
                    WORKING_DIRECTORY ${source_dir} RESULT_VARIABLE failed OUTPUT_VARIABLE out ERROR_QUIET
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(NOT failed)
      string(REPLACE "\n" ";" out "${out}")
      list(GET out 0 top)
      list(GET out 1 head)
      get_filename_component(top "${top}" REALPATH)
      get_filename_component(source "${source_dir}" REALPATH)
      if(top STREQUAL source)
        set(commit ${head})
        fcregions_rerun_when_head_moves(${source_dir})
      endif()
    endif()
  endif()
  set(${out_var} ${commit} PARENT_SCOPE)
endfunction()

# HEAD, and the branch it points to, as configure dependencies (the files
# that exist: a packed branch has none of its own).
function(fcregions_rerun_when_head_moves source_dir)
  if(CMAKE_SCRIPT_MODE_FILE)  # cmake -P (tests/version): nothing to configure
    return()
  endif()
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --symbolic-full-name HEAD
                  WORKING_DIRECTORY ${source_dir} OUTPUT_VARIABLE ref ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
  foreach(name HEAD ${ref} packed-refs)
    execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --path-format=absolute --git-path ${name}
                    WORKING_DIRECTORY ${source_dir} OUTPUT_VARIABLE path ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(path AND EXISTS "${path}")
      set_property(DIRECTORY ${CMAKE_SOURCE_DIR} APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${path}")
    endif()
  endforeach()
endfunction()
