# Dependencies of the package, shared by the top CMakeLists.txt (build tree, add_subdirectory)
# and the installed Shear_seamless_parameterizationConfig.cmake (find_package).
#
# Expects CGAL (>= 5.5) and Eigen3 to be found already (CGAL::CGAL, CGAL::Eigen3_support after
# include(CGAL_Eigen3_support)). Everything here only reads and sets variables of the calling
# directory and creates targets; it never writes the cache of a parent project, except for the
# three options below, which are declared only when the caller has not set them:
#
#   SSP_WITH_TBB      parallel element evaluation with TBB (CGAL::TBB_support, CGAL_LINKED_WITH_TBB)
#   SSP_WITH_CHOLMOD  CHOLMOD supernodal Cholesky (libsuitesparse-dev), compile definition CGAL_SSP_USE_CHOLMOD
#   SSP_WITH_PNG      the rendering target (libpng), compile definition CGAL_SSP_USE_PNG
#
# ssp_find_optional_dependencies() sets SSP_HAVE_TBB, SSP_HAVE_CHOLMOD, SSP_HAVE_PNG,
# SSP_CHOLMOD_INCLUDE_DIR, SSP_CHOLMOD_LIBRARY.
# ssp_link_dependencies(<core>) links CGAL, Eigen and the optional TBB and CHOLMOD to the
# INTERFACE (or IMPORTED INTERFACE) target <core>; ssp_link_rendering_dependencies(<rendering>)
# links PNG::PNG and defines CGAL_SSP_USE_PNG (when libpng was found).
# ssp_report_dependencies() prints which optional ones are on.

include_guard(DIRECTORY)

macro(ssp_find_optional_dependencies)
  if(NOT DEFINED SSP_WITH_TBB)
    option(SSP_WITH_TBB "Parallel element evaluation with TBB when found" ON)
  endif()
  if(NOT DEFINED SSP_WITH_CHOLMOD)
    option(SSP_WITH_CHOLMOD "Use CHOLMOD (libsuitesparse-dev) when found" ON)
  endif()
  if(NOT DEFINED SSP_WITH_PNG)
    option(SSP_WITH_PNG "Pictures (target SSP::Rendering) with libpng when found" ON)
  endif()

  set(SSP_HAVE_TBB OFF)
  if(SSP_WITH_TBB)
    if(NOT TARGET CGAL::TBB_support)
      find_package(TBB QUIET)
      include(CGAL_TBB_support)
    endif()
    if(TARGET CGAL::TBB_support)
      set(SSP_HAVE_TBB ON)
    endif()
  endif()

  set(SSP_HAVE_CHOLMOD OFF)
  if(SSP_WITH_CHOLMOD)
    find_path(SSP_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
    find_library(SSP_CHOLMOD_LIBRARY cholmod)
    mark_as_advanced(SSP_CHOLMOD_INCLUDE_DIR SSP_CHOLMOD_LIBRARY)
    if(SSP_CHOLMOD_INCLUDE_DIR AND SSP_CHOLMOD_LIBRARY)
      set(SSP_HAVE_CHOLMOD ON)
    endif()
  endif()

  set(SSP_HAVE_PNG OFF)
  if(SSP_WITH_PNG)
    if(NOT TARGET PNG::PNG)
      find_package(PNG QUIET)
    endif()
    if(TARGET PNG::PNG)
      set(SSP_HAVE_PNG ON)
    endif()
  endif()
endmacro()

function(ssp_link_dependencies core)
  target_link_libraries(${core} INTERFACE CGAL::CGAL CGAL::Eigen3_support)
  if(SSP_HAVE_TBB)
    target_link_libraries(${core} INTERFACE CGAL::TBB_support)
  endif()
  if(SSP_HAVE_CHOLMOD)
    target_include_directories(${core} INTERFACE "${SSP_CHOLMOD_INCLUDE_DIR}")
    # CMAKE_DL_LIBS: dlsym, for the single-threaded CHOLMOD calls (libc itself from glibc 2.34 on)
    target_link_libraries(${core} INTERFACE "${SSP_CHOLMOD_LIBRARY}" ${CMAKE_DL_LIBS})
    target_compile_definitions(${core} INTERFACE CGAL_SSP_USE_CHOLMOD)
  endif()
endfunction()

function(ssp_link_rendering_dependencies rendering)
  if(SSP_HAVE_PNG)
    target_link_libraries(${rendering} INTERFACE PNG::PNG)
    target_compile_definitions(${rendering} INTERFACE CGAL_SSP_USE_PNG)
  endif()
endfunction()

function(ssp_report_dependencies)
  set(on "")
  set(off "")
  foreach(d TBB CHOLMOD PNG)
    if(SSP_HAVE_${d})
      if(d STREQUAL "CHOLMOD")
        list(APPEND on "CHOLMOD (${SSP_CHOLMOD_LIBRARY})")
      else()
        list(APPEND on ${d})
      endif()
    else()
      list(APPEND off ${d})
    endif()
  endforeach()
  foreach(l on off)
    string(REPLACE ";" ", " ${l} "${${l}}")
    if(${l} STREQUAL "")
      set(${l} "none")
    endif()
  endforeach()
  message(STATUS "Shear_seamless_parameterization: optional dependencies on: ${on}; off: ${off}"
                 " (switches: SSP_WITH_TBB, SSP_WITH_CHOLMOD, SSP_WITH_PNG)")
  if(NOT SSP_HAVE_PNG)
    message(STATUS "Shear_seamless_parameterization: libpng not found or SSP_WITH_PNG=OFF: no target SSP::Rendering")
  endif()
endfunction()
