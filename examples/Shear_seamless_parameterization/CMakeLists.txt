# Example programs. ssp_parameterize is the package's main program (README's first command).
add_executable(ssp_parameterize ssp_parameterize.cpp)
target_link_libraries(ssp_parameterize PRIVATE SSP::Shear_seamless_parameterization)
target_compile_definitions(ssp_parameterize PRIVATE SSP_DEFAULT_MESH="${SSP_DEFAULT_MESH}")

add_executable(ssp_field_and_cut ssp_field_and_cut.cpp)
target_link_libraries(ssp_field_and_cut PRIVATE SSP::Shear_seamless_parameterization)
target_compile_definitions(ssp_field_and_cut PRIVATE SSP_DEFAULT_MESH="${SSP_DEFAULT_MESH}")

add_executable(ssp_initial_layout ssp_initial_layout.cpp)
target_link_libraries(ssp_initial_layout PRIVATE SSP::Shear_seamless_parameterization)
target_compile_definitions(ssp_initial_layout PRIVATE SSP_DEFAULT_MESH="${SSP_DEFAULT_MESH}")
