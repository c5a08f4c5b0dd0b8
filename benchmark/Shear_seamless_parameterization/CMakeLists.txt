# Benchmarks (off by default: -DSSP_BUILD_BENCHMARKS=ON). They read ../shared/data/meshes.
add_executable(benchmark_field_cut benchmark_field_cut.cpp)
target_link_libraries(benchmark_field_cut PRIVATE SSP::Shear_seamless_parameterization)
target_compile_definitions(benchmark_field_cut PRIVATE SSP_SHARED_MESH_DIR="${SSP_SHARED_MESH_DIR}")

add_executable(benchmark_head_to_head benchmark_head_to_head.cpp)
target_link_libraries(benchmark_head_to_head PRIVATE SSP::Shear_seamless_parameterization)
target_compile_definitions(benchmark_head_to_head PRIVATE SSP_SHARED_MESH_DIR="${SSP_SHARED_MESH_DIR}")

add_executable(benchmark_tables benchmark_tables.cpp)
target_link_libraries(benchmark_tables PRIVATE SSP::Shear_seamless_parameterization)
target_compile_definitions(benchmark_tables PRIVATE SSP_SHARED_MESH_DIR="${SSP_SHARED_MESH_DIR}")

# Google Benchmark micro-benchmarks of the per-iteration phases (libbenchmark-dev)
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(benchmark_phases benchmark_phases.cpp)
  target_link_libraries(benchmark_phases PRIVATE SSP::Shear_seamless_parameterization benchmark::benchmark)
  target_compile_definitions(benchmark_phases PRIVATE SSP_SHARED_MESH_DIR="${SSP_SHARED_MESH_DIR}")
endif()
