# The CTest package_find_package (cmake -P): installs the package's build into a temporary
# prefix, then configures, builds and runs the outside project test/package against it.
#   cmake -DSSP_BUILD_DIR=<package build> -DSSP_WORK_DIR=<scratch> [-DSSP_MESH=<mesh>]
#         [-DSSP_GENERATOR=<generator>] [-DSSP_CXX_COMPILER=<c++>] -P run_find_package_test.cmake
foreach(v SSP_BUILD_DIR SSP_WORK_DIR)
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

set(prefix "${SSP_WORK_DIR}/prefix")
set(build "${SSP_WORK_DIR}/build")
file(REMOVE_RECURSE "${SSP_WORK_DIR}")

run("install" "${CMAKE_COMMAND}" --install "${SSP_BUILD_DIR}" --prefix "${prefix}")
foreach(f include/CGAL/Shear_seamless_parameterization.h
          include/CGAL/Shear_seamless_parameterization/Build_configuration.h
          include/CGAL/Shear_seamless_parameterization/internal/psd_projection.h
          share/cmake/Shear_seamless_parameterization/Shear_seamless_parameterizationConfig.cmake
          share/cmake/Shear_seamless_parameterization/Shear_seamless_parameterizationConfigVersion.cmake
          share/cmake/Shear_seamless_parameterization/Shear_seamless_parameterizationTargets.cmake
          share/doc/Shear_seamless_parameterization/LICENSE)
  if(NOT EXISTS "${prefix}/${f}")
    message(FATAL_ERROR "not installed: ${prefix}/${f}")
  endif()
endforeach()

set(configure "${CMAKE_COMMAND}" -S "${CMAKE_CURRENT_LIST_DIR}" -B "${build}"
    "-DCMAKE_PREFIX_PATH=${prefix}" "-DSSP_EXPECTED_PREFIX=${prefix}" -DCMAKE_BUILD_TYPE=Release
    # a test of the installed package's CMake files, not of speed: -O1 instead of CMake's -O3
    # (its one CGAL translation unit took 146 s of the CI's 30 minutes at -O3)
    "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -DNDEBUG"
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
if(SSP_GENERATOR)
  list(APPEND configure -G "${SSP_GENERATOR}")
endif()
if(SSP_CXX_COMPILER)
  list(APPEND configure "-DCMAKE_CXX_COMPILER=${SSP_CXX_COMPILER}")
endif()
run("configure" ${configure})
run("build" "${CMAKE_COMMAND}" --build "${build}")
set(app "${build}/ssp_package_app")
if(SSP_MESH AND EXISTS "${SSP_MESH}")
  run("run" "${app}" "${SSP_MESH}")
else()
  run("run" "${app}")
endif()
