# Example programs. ssp_parameterize is the package's main program (README's first command).
add_executable(ssp_parameterize ssp_parameterize.cpp)
target_link_libraries(ssp_parameterize PRIVATE SSP::Shear_seamless_parameterization)
target_compile_definitions(ssp_parameterize PRIVATE SSP_DEFAULT_MESH="${SSP_DEFAULT_MESH}")
