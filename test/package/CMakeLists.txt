# An outside project that uses the installed package (the CTest package_find_package builds it
# against `cmake --install` of the package's build into a temporary prefix):
#   cmake -S test/package -B B -DCMAKE_PREFIX_PATH=<prefix> && cmake --build B && B/ssp_package_app [MESH]
cmake_minimum_required(VERSION 3.16)
project(ssp_package_app LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)   # CGAL is very slow in Debug
endif()

find_package(Shear_seamless_parameterization 0.1 REQUIRED)

# the test: the package must come from the prefix it was installed to, not from a build tree
if(SSP_EXPECTED_PREFIX)
  get_filename_component(_dir "${Shear_seamless_parameterization_DIR}" REALPATH)
  get_filename_component(_prefix "${SSP_EXPECTED_PREFIX}" REALPATH)
  string(FIND "${_dir}" "${_prefix}/" _at)
  if(NOT _at EQUAL 0)
    message(FATAL_ERROR "Shear_seamless_parameterization found in ${_dir}, not under ${_prefix}")
  endif()
endif()

add_executable(ssp_package_app main.cpp)
target_link_libraries(ssp_package_app PRIVATE SSP::Shear_seamless_parameterization)
# the found package's version, checked against CGAL_SSP_VERSION_STRING of the installed header
target_compile_definitions(ssp_package_app PRIVATE
  SSP_EXPECTED_VERSION="${Shear_seamless_parameterization_VERSION}")
