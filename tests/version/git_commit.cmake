# What cmake/GitCommit.cmake finds, run as `cmake -DSOURCE=... -DSCRATCH=... -P`
# (ctest -R version_git_commit): "unknown" in a folder outside any checkout
# (sources from a tarball) and in a folder inside another repository's
# checkout (a tarball unpacked there), the 12-digit HEAD at a checkout's top.
include(${SOURCE}/cmake/GitCommit.cmake)

function(expect folder want)
  fcregions_git_commit(${folder} commit)
  if(NOT commit MATCHES "^${want}$")
    message(FATAL_ERROR "fcregions_git_commit(${folder}) is '${commit}', want ${want}")
  endif()
  message(STATUS "${folder}: ${commit}")
endfunction()

file(REMOVE_RECURSE ${SCRATCH})
file(MAKE_DIRECTORY ${SCRATCH}/tarball ${SCRATCH}/checkout/unpacked)
expect(${SCRATCH}/tarball "unknown")

find_package(Git REQUIRED)
execute_process(COMMAND ${GIT_EXECUTABLE} init -q WORKING_DIRECTORY ${SCRATCH}/checkout RESULT_VARIABLE failed)
if(NOT failed)
  execute_process(COMMAND ${GIT_EXECUTABLE} -c user.name=test -c user.email=test@example.org commit -q
                          --allow-empty -m "a commit" WORKING_DIRECTORY ${SCRATCH}/checkout RESULT_VARIABLE failed)
endif()
if(failed)
  message(FATAL_ERROR "cannot make a git checkout in ${SCRATCH}/checkout")
endif()
expect(${SCRATCH}/checkout "[0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f]")
expect(${SCRATCH}/checkout/unpacked "unknown")
file(REMOVE_RECURSE ${SCRATCH})
