find_package(GTest REQUIRED)
include(GoogleTest)

# Few, fat test executables: CGAL headers compile slowly.
add_executable(test_energies test_energies.cpp)
target_link_libraries(test_energies PRIVATE SSP::Shear_seamless_parameterization GTest::gtest_main)
target_compile_definitions(test_energies PRIVATE CGAL_DEBUG)
gtest_discover_tests(test_energies DISCOVERY_TIMEOUT 60)

add_executable(test_mesh_io test_mesh_io.cpp)
target_link_libraries(test_mesh_io PRIVATE SSP::Shear_seamless_parameterization GTest::gtest_main)
target_compile_definitions(test_mesh_io PRIVATE CGAL_DEBUG SSP_SHARED_MESH_DIR="${SSP_SHARED_MESH_DIR}")
gtest_discover_tests(test_mesh_io DISCOVERY_TIMEOUT 60)

# The main program on its default input and on a shared disk mesh; bad input must fail cleanly.
if(EXISTS "${SSP_DEFAULT_MESH}")
  add_test(NAME ssp_parameterize_default COMMAND ssp_parameterize)
  set_tests_properties(ssp_parameterize_default PROPERTIES PASS_REGULAR_EXPRESSION "theta")
endif()
if(EXISTS "${SSP_SHARED_MESH_DIR}/camelhead.off")
  add_test(NAME ssp_parameterize_camelhead COMMAND ssp_parameterize ${SSP_SHARED_MESH_DIR}/camelhead.off)
  set_tests_properties(ssp_parameterize_camelhead PROPERTIES PASS_REGULAR_EXPRESSION "theta +[0-9.]+ +[0-9.]+")
  add_test(NAME ssp_parameterize_rejects_nonmanifold
           COMMAND ssp_parameterize ${SSP_SHARED_MESH_DIR}/nonmanifold/dragon_vrip_res4.ply)
  set_tests_properties(ssp_parameterize_rejects_nonmanifold PROPERTIES WILL_FAIL TRUE)
endif()
add_test(NAME ssp_parameterize_rejects_missing_file COMMAND ssp_parameterize /nonexistent/mesh.off)
set_tests_properties(ssp_parameterize_rejects_missing_file PROPERTIES WILL_FAIL TRUE)

add_executable(test_field_cut test_field_cut.cpp)
target_link_libraries(test_field_cut PRIVATE SSP::Shear_seamless_parameterization GTest::gtest_main)
target_compile_definitions(test_field_cut PRIVATE CGAL_DEBUG SSP_SHARED_MESH_DIR="${SSP_SHARED_MESH_DIR}")
gtest_discover_tests(test_field_cut DISCOVERY_TIMEOUT 60)

add_executable(test_layout test_layout.cpp)
target_link_libraries(test_layout PRIVATE SSP::Shear_seamless_parameterization GTest::gtest_main)
target_compile_definitions(test_layout PRIVATE CGAL_DEBUG SSP_SHARED_MESH_DIR="${SSP_SHARED_MESH_DIR}")
gtest_discover_tests(test_layout DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1200)
