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
