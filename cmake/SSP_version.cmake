# The package version is written twice: project(VERSION) in the top CMakeLists.txt and
# CGAL_SSP_VERSION_STRING in include/CGAL/Shear_seamless_parameterization/Build_configuration.h.
#
# ssp_check_header_version(<source dir> <version>): FATAL_ERROR unless the header says <version>.
# As a script (the CTest package_version_matches_header):
#   cmake -DSSP_SOURCE_DIR=<source dir> -P cmake/SSP_version.cmake
# reads both files (not the configured value) and fails unless they agree.

function(ssp_header_version source_dir out_var)
  set(header "${source_dir}/include/CGAL/Shear_seamless_parameterization/Build_configuration.h")
  file(STRINGS "${header}" line REGEX "^#define CGAL_SSP_VERSION_STRING \"[0-9.]+\"")
  if(NOT line MATCHES "\"([0-9.]+)\"")
    message(FATAL_ERROR "no #define CGAL_SSP_VERSION_STRING \"X.Y\" in ${header}")
  endif()
  set(${out_var} "${CMAKE_MATCH_1}" PARENT_SCOPE)
endfunction()

function(ssp_check_header_version source_dir version)
  ssp_header_version("${source_dir}" header_version)
  if(NOT header_version STREQUAL version)
    message(FATAL_ERROR "package version mismatch: project(VERSION ${version}) in CMakeLists.txt, "
                        "CGAL_SSP_VERSION_STRING \"${header_version}\" in Build_configuration.h: keep them in sync")
  endif()
  # re-run CMake (and so this check) when the header changes
  set_property(DIRECTORY "${source_dir}" APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
               "${source_dir}/include/CGAL/Shear_seamless_parameterization/Build_configuration.h")
endfunction()

if(CMAKE_SCRIPT_MODE_FILE STREQUAL CMAKE_CURRENT_LIST_FILE)
  file(STRINGS "${SSP_SOURCE_DIR}/CMakeLists.txt" project_line
       REGEX "^project\\(Shear_seamless_parameterization VERSION [0-9.]+")
  if(NOT project_line MATCHES "VERSION ([0-9.]+)")
    message(FATAL_ERROR "no project(Shear_seamless_parameterization VERSION X.Y ...) in ${SSP_SOURCE_DIR}/CMakeLists.txt")
  endif()
  set(project_version "${CMAKE_MATCH_1}")
  ssp_header_version("${SSP_SOURCE_DIR}" header_version)
  if(NOT header_version STREQUAL project_version)
    message(FATAL_ERROR "package version mismatch: CMakeLists.txt says ${project_version}, "
                        "Build_configuration.h says ${header_version}")
  endif()
  message(STATUS "package version ${project_version} in CMakeLists.txt and Build_configuration.h")
endif()
