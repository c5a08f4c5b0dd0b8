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
  add_test(NAME ssp_parameterize_default COMMAND ssp_parameterize --quiet)
  set_tests_properties(ssp_parameterize_default PROPERTIES PASS_REGULAR_EXPRESSION "\\| iso\\+shear \\|[^\n]*\\| 0 \\|")
  # the pictures: written, and decodable PNGs (the PNG signature)
  add_test(NAME ssp_parameterize_pictures
           COMMAND sh -c "rm -f fig.png cb.png th.png uv.png; $<TARGET_FILE:ssp_parameterize> --quiet --compare --max-iterations 20 --image-size 300 --figure fig.png --checkerboard cb.png --theta-map th.png --uv-layout uv.png && for f in fig cb th uv; do head -c 8 $f.png | od -An -tx1 | grep -q '89 50 4e 47 0d 0a 1a 0a' || exit 1; done && echo pictures-ok"
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(ssp_parameterize_pictures PROPERTIES PASS_REGULAR_EXPRESSION "pictures-ok")
endif()
if(EXISTS "${SSP_SHARED_MESH_DIR}/camelhead.off")
  add_test(NAME ssp_parameterize_camelhead COMMAND ssp_parameterize ${SSP_SHARED_MESH_DIR}/camelhead.off --quiet)
  # the table row of the result, ending with 0 flipped faces
  set_tests_properties(ssp_parameterize_camelhead PROPERTIES PASS_REGULAR_EXPRESSION "\\| iso\\+shear \\|[^\n]*\\| 0 \\|")
  add_test(NAME ssp_parameterize_rejects_nonmanifold
           COMMAND ssp_parameterize ${SSP_SHARED_MESH_DIR}/nonmanifold/dragon_vrip_res4.ply)
  set_tests_properties(ssp_parameterize_rejects_nonmanifold PROPERTIES WILL_FAIL TRUE)
endif()
add_test(NAME ssp_parameterize_rejects_missing_file COMMAND ssp_parameterize /nonexistent/mesh.off)
set_tests_properties(ssp_parameterize_rejects_missing_file PROPERTIES WILL_FAIL TRUE)
# bad input leaves no output file behind (the script fails if the program succeeds or a file is left)
add_test(NAME ssp_parameterize_bad_input_leaves_no_file
         COMMAND sh -c "rm -f bad_out.obj bad_out.json; printf 'OFF\\n4 1 0\\n0 0 0\\n1 0 0\\n1 1 0\\n0 1 0\\n4 0 1 2 3\\n' > quad.off; if $<TARGET_FILE:ssp_parameterize> quad.off -o bad_out.obj --json bad_out.json; then exit 1; fi; test ! -e bad_out.obj && test ! -e bad_out.json"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME ssp_initial_layout_writes_obj
         COMMAND sh -c "$<TARGET_FILE:ssp_initial_layout> ${SSP_SHARED_MESH_DIR}/elephant.off -o elephant_init.obj && grep -c '^vt ' elephant_init.obj"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(ssp_initial_layout_writes_obj PROPERTIES PASS_REGULAR_EXPRESSION "16674")

add_executable(test_field_cut test_field_cut.cpp)
target_link_libraries(test_field_cut PRIVATE SSP::Shear_seamless_parameterization GTest::gtest_main)
target_compile_definitions(test_field_cut PRIVATE CGAL_DEBUG SSP_SHARED_MESH_DIR="${SSP_SHARED_MESH_DIR}")
gtest_discover_tests(test_field_cut DISCOVERY_TIMEOUT 60)

add_executable(test_layout test_layout.cpp)
target_link_libraries(test_layout PRIVATE SSP::Shear_seamless_parameterization GTest::gtest_main)
target_compile_definitions(test_layout PRIVATE CGAL_DEBUG SSP_SHARED_MESH_DIR="${SSP_SHARED_MESH_DIR}")
gtest_discover_tests(test_layout DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1200)
