# Benchmarks (off by default: -DSSP_BUILD_BENCHMARKS=ON). They read ../shared/data/meshes.
foreach(name benchmark_field_cut benchmark_head_to_head benchmark_tables)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE SSP::Shear_seamless_parameterization)
  target_compile_definitions(${name} PRIVATE SSP_SHARED_MESH_DIR="${SSP_SHARED_MESH_DIR}")
endforeach()

# Google Benchmark micro-benchmarks of the per-iteration phases (libbenchmark-dev)
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(benchmark_phases benchmark_phases.cpp)
  target_link_libraries(benchmark_phases PRIVATE SSP::Shear_seamless_parameterization benchmark::benchmark)
  target_compile_definitions(benchmark_phases PRIVATE SSP_SHARED_MESH_DIR="${SSP_SHARED_MESH_DIR}")
endif()
