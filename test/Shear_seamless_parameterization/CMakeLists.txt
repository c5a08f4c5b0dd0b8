find_package(GTest REQUIRED)
include(GoogleTest)

# Meshes: CGAL's demo data (SSP_DEMO_MESH_DIR, always there after scripts/setup.sh) for the
# tests of the README's test command; tests whose name starts with "shared_" read
# ../shared/data/meshes and carry the CTest label "shared" (run by .ci/run in addition).
set(SSP_TEST_DEFINITIONS CGAL_DEBUG SSP_SHARED_MESH_DIR="${SSP_SHARED_MESH_DIR}"
    SSP_DEMO_MESH_DIR="${SSP_DEMO_MESH_DIR}")

# Few, fat test executables: CGAL headers compile slowly.
function(ssp_gtest name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE SSP::Shear_seamless_parameterization GTest::gtest_main $<TARGET_NAME_IF_EXISTS:SSP::Rendering>)
  target_compile_definitions(${name} PRIVATE ${SSP_TEST_DEFINITIONS})
  gtest_discover_tests(${name} TEST_FILTER "-*.shared_*" DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1200)
  gtest_discover_tests(${name} TEST_FILTER "*.shared_*" DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 1200 LABELS shared)
endfunction()

ssp_gtest(test_energies test_energies.cpp)
if(TARGET SSP::Rendering)
  ssp_gtest(test_mesh_io test_mesh_io.cpp test_rendering.cpp)
else()  # the pictures need libpng
  ssp_gtest(test_mesh_io test_mesh_io.cpp)
endif()
ssp_gtest(test_field_cut test_field_cut.cpp test_prescribed_cones.cpp)
ssp_gtest(test_layout test_layout.cpp test_given_map.cpp test_library_api.cpp test_quads.cpp)

# The programs, as a user runs them: one CTest per case of test_programs.sh (each case checks
# what one option changes, or that a bad input or output is refused with a named reason and no file).
set(SSP_PROGRAMS_ENV "SSP_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}" "SSP_DEMO=${SSP_DEMO_MESH_DIR}"
    "SSP_SHARED=${SSP_SHARED_MESH_DIR}")
function(ssp_program_test case)
  add_test(NAME program_${case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_programs.sh ${case}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(program_${case} PROPERTIES ENVIRONMENT "${SSP_PROGRAMS_ENV}" TIMEOUT 1200 ${ARGN})
endfunction()
file(STRINGS test_programs.sh _ssp_cases REGEX "^case_[a-z0-9_]+\\(\\)")
if(NOT TARGET ssp_parameterize)  # skipped without libpng
  message(STATUS "program tests skipped: ssp_parameterize is not built (no libpng)")
  set(_ssp_cases "")
endif()
foreach(line ${_ssp_cases})
  string(REGEX REPLACE "^case_([a-z0-9_]+)\\(\\).*" "\\1" c "${line}")
  if(c MATCHES "^shared_")
    ssp_program_test(${c} LABELS shared)
  else()
    ssp_program_test(${c})
  endif()
endforeach()
# re-run CMake when a case is added
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS test_programs.sh)
