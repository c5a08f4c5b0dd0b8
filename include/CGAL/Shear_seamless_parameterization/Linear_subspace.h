// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_LINEAR_SUBSPACE_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_LINEAR_SUBSPACE_H

#include <Eigen/Sparse>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Shear_seamless_parameterization {

/// \ingroup PkgShearSeamlessParameterizationCutting
/// A linear subspace `y = N z` of the unknowns `y` of a `Seamless_space`, made by eliminating
/// homogeneous linear constraints: every entry of `z` is one entry of `y` (`z = y[free]`), the
/// other entries of `y` are combinations of those. `compute_iso_line_subspace()` makes one.
/// With an `offset` it is the affine subspace `y = N z + offset` (inhomogeneous constraints:
/// the integers of an integer-grid map fixed, `reoptimize_integer_grid_map()`); the offset is
/// zero on the free entries, so `z = y[free]` still.
struct Linear_subspace
{
  /// the real sparse matrix type of `N`
  typedef Eigen::SparseMatrix<double> Sparse_matrix;
  Sparse_matrix N;                          ///< `dim(y) x dim(z)`
  std::vector<Eigen::Index> free;           ///< the entry of `y` that entry `k` of `z` is
  Eigen::VectorXd offset;                   ///< empty (linear) or `dim(y)`, zero on the free entries (affine)

  /// returns `dim(z)`
  std::size_t dimension() const { return free.size(); }
  /// returns whether it is the whole space (no constraint): `N` is empty
  bool is_whole_space() const { return N.size() == 0; }
  /// returns whether it is affine (has an offset)
  bool is_affine() const { return offset.size() > 0; }
  /// returns the point `y = N z + offset`
  Eigen::VectorXd y(const Eigen::VectorXd& z) const
  {
    if(is_affine()) return N * z + offset;
    return N * z;
  }
  /// returns the direction `N p` in `y` of a direction `p` in `z` (no offset: steps, changes)
  Eigen::VectorXd direction(const Eigen::VectorXd& p) const { return N * p; }
  /// returns `z = y[free]` (exact for a `y` in the subspace)
  Eigen::VectorXd z(const Eigen::VectorXd& y) const
  {
    Eigen::VectorXd r(Eigen::Index(free.size()));
    for(std::size_t k = 0; k < free.size(); ++k) r[Eigen::Index(k)] = y[free[k]];
    return r;
  }
  /// returns the largest constraint violation `|y - N z(y)|_inf` relative to `|y|_inf` (0 in the subspace)
  double residual(const Eigen::VectorXd& y) const
  {
    if(is_whole_space() || y.size() == 0) return 0.;
    const double scale = (std::max)(y.cwiseAbs().maxCoeff(), 1e-300);
    return (this->y(z(y)) - y).cwiseAbs().maxCoeff() / scale;
  }
};

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_LINEAR_SUBSPACE_H
