# Install rules: `cmake --install BUILD [--prefix P]` puts
#   P/include/CGAL/...                                              the headers
#   P/share/cmake/Shear_seamless_parameterization/                  the config files
#   P/share/doc/Shear_seamless_parameterization/LICENSE
# and then an outside project does find_package(Shear_seamless_parameterization) and links
# SSP::Shear_seamless_parameterization (and SSP::Rendering for the pictures, when libpng is found).
# The config finds CGAL, Eigen, and the optional TBB, CHOLMOD and libpng again on the user's
# machine (cmake/SSP_dependencies.cmake); the exported target carries only the include folder.
# As a subproject (add_subdirectory) nothing is installed unless -DSSP_INSTALL=ON.

option(SSP_INSTALL "Install the headers and the CMake package" ${SSP_IS_TOP_LEVEL})
if(NOT SSP_INSTALL)
  return()
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# header-only: the CMake files are architecture independent
set(SSP_INSTALL_CMAKEDIR "${CMAKE_INSTALL_DATADIR}/cmake/Shear_seamless_parameterization"
    CACHE STRING "Where the package's CMake config files are installed (relative to the prefix)")
mark_as_advanced(SSP_INSTALL_CMAKEDIR)

install(DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/include/CGAL"
        DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}"
        FILES_MATCHING PATTERN "*.h")
install(FILES "${CMAKE_CURRENT_SOURCE_DIR}/LICENSE"
        DESTINATION "${CMAKE_INSTALL_DATADIR}/doc/Shear_seamless_parameterization")

install(TARGETS Shear_seamless_parameterization EXPORT Shear_seamless_parameterizationTargets)
install(EXPORT Shear_seamless_parameterizationTargets
        NAMESPACE SSP::
        FILE Shear_seamless_parameterizationTargets.cmake
        DESTINATION "${SSP_INSTALL_CMAKEDIR}")

configure_package_config_file(
  "${CMAKE_CURRENT_SOURCE_DIR}/cmake/Shear_seamless_parameterizationConfig.cmake.in"
  "${CMAKE_CURRENT_BINARY_DIR}/Shear_seamless_parameterizationConfig.cmake"
  INSTALL_DESTINATION "${SSP_INSTALL_CMAKEDIR}")
write_basic_package_version_file(
  "${CMAKE_CURRENT_BINARY_DIR}/Shear_seamless_parameterizationConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}"
  COMPATIBILITY SameMinorVersion     # 0.x: a new minor version may break the interface
  ARCH_INDEPENDENT)
install(FILES
  "${CMAKE_CURRENT_BINARY_DIR}/Shear_seamless_parameterizationConfig.cmake"
  "${CMAKE_CURRENT_BINARY_DIR}/Shear_seamless_parameterizationConfigVersion.cmake"
  "${CMAKE_CURRENT_SOURCE_DIR}/cmake/SSP_dependencies.cmake"
  DESTINATION "${SSP_INSTALL_CMAKEDIR}")
