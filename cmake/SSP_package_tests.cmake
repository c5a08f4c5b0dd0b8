# CTests of the CMake package (label "package"; they need neither ../shared nor GoogleTest):
#   package_version_matches_header  project(VERSION) == CGAL_SSP_VERSION_STRING of Build_configuration.h
#   package_find_package            cmake --install into build/package_test/prefix, then the outside
#                                   project test/package configured, built and run against it
#   package_add_subdirectory        a parent project add_subdirectory()s the package: nothing of
#                                   the parent changed, a small program builds and runs
set(_ssp_pkg "${CMAKE_CURRENT_SOURCE_DIR}/test/package")

add_test(NAME package_version_matches_header
  COMMAND ${CMAKE_COMMAND} "-DSSP_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/cmake/SSP_version.cmake")

if(SSP_INSTALL)
  add_test(NAME package_find_package
    COMMAND ${CMAKE_COMMAND} "-DSSP_BUILD_DIR=${CMAKE_BINARY_DIR}"
            "-DSSP_WORK_DIR=${CMAKE_BINARY_DIR}/package_test/find_package"
            "-DSSP_MESH=${SSP_DEMO_MESH_DIR}/elephant.off"
            "-DSSP_GENERATOR=${CMAKE_GENERATOR}" "-DSSP_CXX_COMPILER=${CMAKE_CXX_COMPILER}"
            -P "${_ssp_pkg}/run_find_package_test.cmake")
  set_tests_properties(package_find_package PROPERTIES LABELS package TIMEOUT 1800)   # one CGAL TU; slow on a busy machine
endif()

add_test(NAME package_add_subdirectory
  COMMAND ${CMAKE_COMMAND} "-DSSP_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}"
          "-DSSP_WORK_DIR=${CMAKE_BINARY_DIR}/package_test/add_subdirectory"
          "-DSSP_GENERATOR=${CMAKE_GENERATOR}" "-DSSP_CXX_COMPILER=${CMAKE_CXX_COMPILER}"
          "-DSSP_EXTRA_ARGS=-DSSP_WITH_PNG=${SSP_WITH_PNG}"
          -P "${_ssp_pkg}/run_add_subdirectory_test.cmake")
set_tests_properties(package_version_matches_header package_add_subdirectory PROPERTIES LABELS package TIMEOUT 1800)
unset(_ssp_pkg)
