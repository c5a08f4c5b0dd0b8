# Example programs. ssp_parameterize is the package's main program (README's first command).
# It writes pictures (PNG): it needs SSP::Rendering (libpng) and is skipped without it.
if(TARGET SSP::Rendering)
  add_executable(ssp_parameterize ssp_parameterize.cpp)
  target_link_libraries(ssp_parameterize PRIVATE SSP::Rendering)
  target_compile_definitions(ssp_parameterize PRIVATE SSP_DEFAULT_MESH="${SSP_DEFAULT_MESH}")
else()
  message(STATUS "ssp_parameterize skipped: it needs libpng (target SSP::Rendering)")
endif()

add_executable(ssp_field_and_cut ssp_field_and_cut.cpp)
target_link_libraries(ssp_field_and_cut PRIVATE SSP::Shear_seamless_parameterization)
target_compile_definitions(ssp_field_and_cut PRIVATE SSP_DEFAULT_MESH="${SSP_DEFAULT_MESH}")

add_executable(ssp_initial_layout ssp_initial_layout.cpp)
target_link_libraries(ssp_initial_layout PRIVATE SSP::Shear_seamless_parameterization)
target_compile_definitions(ssp_initial_layout PRIVATE SSP_DEFAULT_MESH="${SSP_DEFAULT_MESH}")

# Examples that teach the API, one short program each (see the manual's examples page). Each is
# one translation unit; with testing on, each runs as the CTest example_<name> on a small demo
# mesh (CGAL::data_file_path() finds the demo meshes extracted at configure time).
set(SSP_EXAMPLES
  default_pipeline   # parameterize(), write an OBJ with UVs
  field_and_seam_mesh  # compute_start() up to the seamless space, a CGAL::Seam_mesh of the cut
  user_cones         # prescribed cones (Map_use::Input)
  user_seams         # the seams of one run given to a second run with another energy
  start_from_obj     # a map read from an OBJ file (vt) as the start
  custom_energy      # an energy of your own, written with the chain-rule kit
  custom_solver      # solver traits of your own (a model of NewtonSolverTraits)
  quad_mesh)         # parameterization_options_for_quads(), write_quads_of_seamless_map()
set(SSP_EXAMPLE_MESH_default_pipeline elephant.off)
set(SSP_EXAMPLE_MESH_field_and_seam_mesh eight.off)
set(SSP_EXAMPLE_MESH_user_cones blobby.off)
set(SSP_EXAMPLE_MESH_user_seams elephant.off)
set(SSP_EXAMPLE_MESH_start_from_obj elephant.off)
set(SSP_EXAMPLE_MESH_custom_energy elephant.off)
set(SSP_EXAMPLE_MESH_custom_solver elephant.off)
set(SSP_EXAMPLE_MESH_quad_mesh fandisk.off)
foreach(name IN LISTS SSP_EXAMPLES)
  add_executable(example_${name} example_${name}.cpp)
  target_link_libraries(example_${name} PRIVATE SSP::Shear_seamless_parameterization)
  target_compile_definitions(example_${name} PRIVATE CGAL_DATA_DIR="${CMAKE_BINARY_DIR}/data")
  if(BUILD_TESTING)
    add_test(NAME example_${name}
             COMMAND example_${name} "${SSP_DEMO_MESH_DIR}/${SSP_EXAMPLE_MESH_${name}}"
             WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
    set_tests_properties(example_${name} PROPERTIES LABELS example TIMEOUT 120)
  endif()
endforeach()
