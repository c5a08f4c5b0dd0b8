# The CTest package_add_subdirectory (cmake -P): configures the parent project
# test/package/add_subdirectory (which checks at configure time that add_subdirectory() of the
# package changed nothing of it), builds its one small program and runs it.
#   cmake -DSSP_SOURCE_DIR=<repository> -DSSP_WORK_DIR=<scratch> [-DSSP_GENERATOR=<generator>]
#         [-DSSP_CXX_COMPILER=<c++>] [-DSSP_EXTRA_ARGS=<args;...>] -P run_add_subdirectory_test.cmake
foreach(v SSP_SOURCE_DIR SSP_WORK_DIR)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "${v} is not set")
  endif()
endforeach()

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}): ${ARGN}")
  endif()
endfunction()

file(REMOVE_RECURSE "${SSP_WORK_DIR}")
# no CMAKE_BUILD_TYPE on purpose: the subproject must not set one
set(configure "${CMAKE_COMMAND}" -S "${CMAKE_CURRENT_LIST_DIR}/add_subdirectory" -B "${SSP_WORK_DIR}"
    "-DSSP_SOURCE_DIR=${SSP_SOURCE_DIR}" ${SSP_EXTRA_ARGS})
if(SSP_GENERATOR)
  list(APPEND configure -G "${SSP_GENERATOR}")
endif()
if(SSP_CXX_COMPILER)
  list(APPEND configure "-DCMAKE_CXX_COMPILER=${SSP_CXX_COMPILER}")
endif()
run("configure" ${configure})
run("build" "${CMAKE_COMMAND}" --build "${SSP_WORK_DIR}" --target ssp_parent_app)
run("run" "${SSP_WORK_DIR}/ssp_parent_app")
