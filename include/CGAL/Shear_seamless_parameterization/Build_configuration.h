// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_BUILD_CONFIGURATION_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_BUILD_CONFIGURATION_H

/// \file Build_configuration.h
/// The package version and what the including program was compiled with (TBB, CHOLMOD, libpng,
/// the default linear solver), queried at run time with `build_configuration()`.

#include <CGAL/Shear_seamless_parameterization/Linear_solver_traits.h>

#include <cstddef>
#include <string>

/// \ingroup PkgShearSeamlessParameterizationEnums
/// The major version of the package.
#define CGAL_SSP_VERSION_MAJOR 0
/// \ingroup PkgShearSeamlessParameterizationEnums
/// The minor version of the package.
#define CGAL_SSP_VERSION_MINOR 1
/// \ingroup PkgShearSeamlessParameterizationEnums
/// The package version as a string, `"MAJOR.MINOR"`; the same as `project(VERSION)` in the
/// top `CMakeLists.txt` and the version of the installed CMake package (a configure-time check
/// and the CTest `package_version_matches_header` keep them in sync).
#define CGAL_SSP_VERSION_STRING "0.1"

namespace CGAL {
namespace Shear_seamless_parameterization {

/// \ingroup PkgShearSeamlessParameterizationEnums
/// What the calling translation unit was compiled with, as returned by `build_configuration()`.
/// The optional dependencies are switched on by compile definitions, which the CMake targets
/// set when the library is found: `SSP::Shear_seamless_parameterization` defines
/// `CGAL_LINKED_WITH_TBB` (TBB, through `CGAL::TBB_support`) and `CGAL_SSP_USE_CHOLMOD`
/// (CHOLMOD, package libsuitesparse-dev), `SSP::Rendering` defines `CGAL_SSP_USE_PNG` (libpng).
/// Without them the element evaluation runs sequentially and every linear system is solved with
/// Eigen's `SimplicialLDLT`.
struct Build_configuration
{
  int version_major = CGAL_SSP_VERSION_MAJOR;         ///< the package's major version
  int version_minor = CGAL_SSP_VERSION_MINOR;         ///< the package's minor version
  std::string version = CGAL_SSP_VERSION_STRING;      ///< the package version, `"MAJOR.MINOR"`
  bool tbb = false;        ///< parallel element evaluation with TBB (`CGAL_LINKED_WITH_TBB`)
  bool cholmod = false;    ///< CHOLMOD's supernodal Cholesky factorization available (`CGAL_SSP_USE_CHOLMOD`)
  bool png = false;        ///< PNG output of the pictures available (`CGAL_SSP_USE_PNG`, target `SSP::Rendering`)
  /// the name of `Default_solver_traits`' choice: `"Eigen SimplicialLDLT"` without CHOLMOD, else
  /// `"Eigen SimplicialLDLT below N unknowns, CHOLMOD supernodal (METIS) from N"`
  std::string default_solver;
  /// `Default_solver_traits::threshold()`: the number of unknowns from which CHOLMOD is used
  /// (also with CHOLMOD off, where it has no effect)
  std::ptrdiff_t supernodal_threshold = 0;

  /// a one-line summary, e.g.
  /// `"Shear_seamless_parameterization 0.1: TBB on, CHOLMOD on, PNG off; default solver: ..."`
  std::string to_string() const
  {
    auto on_off = [](bool b) { return b ? std::string("on") : std::string("off"); };
    return "Shear_seamless_parameterization " + version + ": TBB " + on_off(tbb) + ", CHOLMOD " +
           on_off(cholmod) + ", PNG " + on_off(png) + "; default solver: " + default_solver;
  }
};

/// \ingroup PkgShearSeamlessParameterizationEnums
/// returns the package version and the optional dependencies the calling translation unit was
/// compiled with (TBB, CHOLMOD, libpng) and the default linear solver. The answer is decided by
/// the compile definitions of the translation unit that calls it (header-only package).
inline Build_configuration build_configuration()
{
  Build_configuration c;
#if defined(CGAL_LINKED_WITH_TBB)
  c.tbb = true;
#endif
#if defined(CGAL_SSP_USE_CHOLMOD)
  c.cholmod = true;
#endif
#if defined(CGAL_SSP_USE_PNG)
  c.png = true;
#endif
  c.supernodal_threshold = static_cast<std::ptrdiff_t>(Default_solver_traits::threshold());
  const std::string n = std::to_string(c.supernodal_threshold);
  c.default_solver = c.cholmod ? "Eigen SimplicialLDLT below " + n + " unknowns, CHOLMOD supernodal (METIS) from " + n
                               : std::string("Eigen SimplicialLDLT");
  return c;
}

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_BUILD_CONFIGURATION_H
