# The CTest package_add_subdirectory: a parent project that add_subdirectory()s the package and
# checks that it changed nothing of the parent (cache flags, build type, BUILD_TESTING, no
# tests/examples/docs targets, no target `doc`), then builds a small program against it.
#   cmake -S test/package/add_subdirectory -B B -DSSP_SOURCE_DIR=<repository> && cmake --build B
cmake_minimum_required(VERSION 3.16)
project(ssp_parent LANGUAGES CXX)

if(NOT SSP_SOURCE_DIR)
  get_filename_component(SSP_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../../.." ABSOLUTE)
endif()

set(_watched CMAKE_BUILD_TYPE CMAKE_CXX_FLAGS CMAKE_CXX_FLAGS_RELEASE CMAKE_CXX_FLAGS_DEBUG
             CMAKE_CXX_STANDARD CMAKE_RUNTIME_OUTPUT_DIRECTORY BUILD_TESTING CMAKE_MODULE_PATH)
function(ssp_snapshot out)
  set(s "")
  foreach(v ${_watched})
    get_property(in_cache CACHE ${v} PROPERTY VALUE SET)
    get_property(cache_value CACHE ${v} PROPERTY VALUE)
    if(DEFINED ${v})
      set(d "defined")
    else()
      set(d "undefined")
    endif()
    string(APPEND s "${v}: variable ${d} '${${v}}', cache set '${in_cache}' '${cache_value}'\n")
  endforeach()
  set(${out} "${s}" PARENT_SCOPE)
endfunction()

ssp_snapshot(before)
add_subdirectory("${SSP_SOURCE_DIR}" ssp)
ssp_snapshot(after)
if(NOT before STREQUAL after)
  message(FATAL_ERROR "add_subdirectory changed the parent:\nbefore:\n${before}after:\n${after}")
endif()
message(STATUS "the parent's variables and cache are unchanged:\n${after}")

if(NOT TARGET SSP::Shear_seamless_parameterization)
  message(FATAL_ERROR "no target SSP::Shear_seamless_parameterization")
endif()
foreach(t doc ssp_doc ssp_parameterize test_energies test_mesh_io)
  if(TARGET ${t})
    message(FATAL_ERROR "the subproject defines the target ${t}")
  endif()
endforeach()
get_property(_tests DIRECTORY "${SSP_SOURCE_DIR}" PROPERTY TESTS)
if(_tests)
  message(FATAL_ERROR "the subproject defines tests: ${_tests}")
endif()

# the parent decides on testing after the subproject: CGAL's option(BUILD_TESTING OFF) must
# not have been left in the cache, so include(CTest) gives its default ON
include(CTest)
if(NOT BUILD_TESTING)
  message(FATAL_ERROR "BUILD_TESTING is OFF after include(CTest): the subproject left it in the cache")
endif()

add_executable(ssp_parent_app main.cpp)
target_link_libraries(ssp_parent_app PRIVATE SSP::Shear_seamless_parameterization)
if(TARGET SSP::Rendering)
  target_link_libraries(ssp_parent_app PRIVATE SSP::Rendering)
  target_compile_definitions(ssp_parent_app PRIVATE SSP_EXPECT_PNG)
endif()
