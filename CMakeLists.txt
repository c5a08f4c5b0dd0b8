cmake_minimum_required(VERSION 3.16)
# Keep VERSION in sync with CGAL_SSP_VERSION_STRING in
# include/CGAL/Shear_seamless_parameterization/Build_configuration.h (checked below and by the
# CTest package_version_matches_header).
project(Shear_seamless_parameterization VERSION 0.1 LANGUAGES CXX)

# Top level (the README's build) or a subproject (add_subdirectory): as a subproject nothing of
# the parent is changed (no cache flags, no build type, no tests, examples, docs or data).
# PROJECT_IS_TOP_LEVEL needs CMake 3.21.
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  set(SSP_IS_TOP_LEVEL ON)
else()
  set(SSP_IS_TOP_LEVEL OFF)
endif()

include("${CMAKE_CURRENT_SOURCE_DIR}/cmake/SSP_version.cmake")
ssp_check_header_version("${CMAKE_CURRENT_SOURCE_DIR}" "${PROJECT_VERSION}")

if(SSP_IS_TOP_LEVEL)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    # CGAL is very slow in Debug. -O2 keeps compile times of the fat test executables modest.
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
  # -O2 instead of CMake's -O3 for this project's own programs: a directory variable that
  # shadows the cache entry (the cache, and so a user's -DCMAKE_CXX_FLAGS_RELEASE, is untouched).
  string(REPLACE "-O3" "-O2" CMAKE_CXX_FLAGS_RELEASE "${CMAKE_CXX_FLAGS_RELEASE}")
  include(CTest)                 # must come before find_package(CGAL), which declares BUILD_TESTING OFF
else()
  # find_package(CGAL) declares option(BUILD_TESTING OFF): with a parent that has not decided
  # yet (no include(CTest) so far), that cache entry would later win over the parent's
  # include(CTest). A directory variable makes CGAL's option() a no-op (policy CMP0077).
  if(NOT DEFINED BUILD_TESTING)
    set(BUILD_TESTING OFF)
    set(_ssp_unset_build_testing ON)
  endif()
endif()

find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED)
include(CGAL_Eigen3_support)
if(_ssp_unset_build_testing)
  unset(BUILD_TESTING)
  unset(_ssp_unset_build_testing)
endif()
include("${CMAKE_CURRENT_SOURCE_DIR}/cmake/SSP_dependencies.cmake")
ssp_find_optional_dependencies()

# The core target: headers, CGAL, Eigen, TBB and CHOLMOD when found; no libpng.
add_library(Shear_seamless_parameterization INTERFACE)
add_library(SSP::Shear_seamless_parameterization ALIAS Shear_seamless_parameterization)
target_include_directories(Shear_seamless_parameterization INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(Shear_seamless_parameterization INTERFACE cxx_std_17)
# The dependencies go through a target of the build tree only: the installed config finds them
# again on the user's machine (cmake/Shear_seamless_parameterizationConfig.cmake.in).
add_library(Shear_seamless_parameterization_dependencies INTERFACE)
ssp_link_dependencies(Shear_seamless_parameterization_dependencies)
target_link_libraries(Shear_seamless_parameterization INTERFACE
  $<BUILD_INTERFACE:Shear_seamless_parameterization_dependencies>)

# Pictures (checkerboard, theta map, UV layout) as PNG, with libpng: IO/png.h and Rendering/.
if(SSP_HAVE_PNG)
  add_library(Shear_seamless_parameterization_rendering INTERFACE)
  add_library(SSP::Rendering ALIAS Shear_seamless_parameterization_rendering)
  target_link_libraries(Shear_seamless_parameterization_rendering INTERFACE Shear_seamless_parameterization)
  add_library(Shear_seamless_parameterization_rendering_dependencies INTERFACE)
  ssp_link_rendering_dependencies(Shear_seamless_parameterization_rendering_dependencies)
  target_link_libraries(Shear_seamless_parameterization_rendering INTERFACE
    $<BUILD_INTERFACE:Shear_seamless_parameterization_rendering_dependencies>)
endif()
ssp_report_dependencies()

# Installation: headers, LICENSE, the exported target SSP::Shear_seamless_parameterization and
# the config files for find_package(Shear_seamless_parameterization).
include("${CMAKE_CURRENT_SOURCE_DIR}/cmake/SSP_install.cmake")

if(NOT SSP_IS_TOP_LEVEL)
  return()
endif()

# ---- Top level only: data, programs, tests, benchmarks, documentation ----

# Real meshes for the default run and the self-contained tests: CGAL's own data (Debian's
# libcgal-demo, installed by scripts/setup.sh), the folder data/meshes extracted at configure time.
set(SSP_CGAL_DATA_TARBALL "/usr/share/doc/libcgal-dev/data.tar.gz" CACHE FILEPATH
    "CGAL's data tarball (package libcgal-demo)")
set(SSP_DEMO_MESH_DIR "${CMAKE_BINARY_DIR}/data/meshes")
set(SSP_DEFAULT_MESH "${SSP_DEMO_MESH_DIR}/mannequin-devil.off")
if(NOT EXISTS "${SSP_DEMO_MESH_DIR}/refined_elephant.off" AND EXISTS "${SSP_CGAL_DATA_TARBALL}")
  file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}")
  execute_process(COMMAND ${CMAKE_COMMAND} -E tar xzf "${SSP_CGAL_DATA_TARBALL}" data/meshes
                  WORKING_DIRECTORY "${CMAKE_BINARY_DIR}" RESULT_VARIABLE _ssp_tar_rc)
endif()
if(NOT EXISTS "${SSP_DEFAULT_MESH}")
  message(WARNING "CGAL's demo meshes not found (install libcgal-demo); the main program then needs an input argument and the real-mesh tests fail.")
endif()

# Meshes shared with the team, read by tests and the benchmark (never copied into the repository).
get_filename_component(SSP_SHARED_MESH_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data/meshes" ABSOLUTE)
set(SSP_SHARED_MESH_DIR "${SSP_SHARED_MESH_DIR}" CACHE PATH "Folder of the shared real meshes")

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

add_subdirectory(examples/Shear_seamless_parameterization)
if(BUILD_TESTING)
  add_subdirectory(test/Shear_seamless_parameterization)   # needs GoogleTest
  include("${CMAKE_CURRENT_SOURCE_DIR}/cmake/SSP_package_tests.cmake")  # install + find_package, add_subdirectory
endif()
option(SSP_BUILD_BENCHMARKS "Build benchmarks" OFF)
if(SSP_BUILD_BENCHMARKS)
  add_subdirectory(benchmark/Shear_seamless_parameterization)
endif()

# API documentation: `cmake --build build --target ssp_doc`. Zero warnings is a CTest test.
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  # (into doc/html of the source tree, as the README says; the Doxyfile's OUTPUT_DIRECTORY is
  # $(SSP_DOC_OUTPUT), empty = the working folder)
  add_custom_target(ssp_doc
    COMMAND ${CMAKE_COMMAND} -E env SSP_DOC_OUTPUT=${CMAKE_CURRENT_SOURCE_DIR}/doc
            ${DOXYGEN_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/doc/Shear_seamless_parameterization/Doxyfile
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
    COMMENT "Doxygen API documentation")
  if(BUILD_TESTING)
    add_test(NAME doxygen_zero_warnings
      COMMAND ${CMAKE_COMMAND} -E env SSP_DOC_OUTPUT=${CMAKE_BINARY_DIR}/doc
              ${DOXYGEN_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/doc/Shear_seamless_parameterization/Doxyfile
      WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  endif()
endif()
