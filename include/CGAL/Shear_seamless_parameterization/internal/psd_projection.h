// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INTERNAL_PSD_PROJECTION_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INTERNAL_PSD_PROJECTION_H

#include <Eigen/Dense>

namespace CGAL {
namespace Shear_seamless_parameterization {

/// \ingroup PkgShearSeamlessParameterizationOptimizer
/// How the element Hessians (4x4 per face, 8x8 per hinge, in J-space) are made positive
/// semi-definite before they are assembled (`Newton_options::projection`).
enum class Hessian_projection
{
  /// negative eigenvalues set to 0 (Teran et al. 2005): the default
  Clamp,
  /// negative eigenvalues replaced by their absolute values (the "abs" filter of Chen et al.
  /// 2024, "Trust-region eigenvalue filtering for projected Newton"): keeps curvature along
  /// the directions of negative curvature, a more conservative model
  Absolute,
  /// Chen et al. 2024's switch: `Absolute` while the quadratic model predicts the energy
  /// decrease badly (trust-region ratio below `Newton_options::adaptive_projection_ratio`),
  /// `Clamp` once it predicts it well; starts with `Absolute`
  Adaptive,
  /// `Clamp`, but once the quadratic model predicted the last step well (trust-region ratio
  /// at least `Newton_options::adaptive_projection_ratio`), first try the exact (unprojected)
  /// Hessian and take its Newton step when the assembled Hessian is positive definite (its
  /// factorization succeeds); otherwise fall back to `Clamp`. Plain Newton near the minimum:
  /// quadratic instead of linear convergence where element Hessians stay indefinite at the
  /// minimum (the shear term)
  Exact_when_definite,
  /// `Clamp` for the factorization, then the direction is refined towards the exact Newton
  /// step by conjugate gradients on the exact Hessian, preconditioned by that factorization
  /// and truncated at negative curvature (Steihaug 1983): the exact model where it is convex
  /// along the Krylov directions, without a second factorization
  /// (`Newton_options::cg_max_iterations`, `cg_forcing`)
  Preconditioned_exact
};

/// \ingroup PkgShearSeamlessParameterizationOptimizer
/// What one evaluation of a `NewtonProblem` does with the negative eigenvalues of its element
/// Hessians (the optimizer chooses it per iteration from `Hessian_projection`).
enum class Eigenvalue_filter
{
  Clamp,     ///< set to 0
  Absolute,  ///< replaced by their absolute values
  None       ///< kept (the exact Hessian, which may be indefinite)
};

namespace internal {

typedef Eigenvalue_filter Psd_filter;

// Projects a small symmetric matrix to the cone of positive semi-definite matrices by clamping
// its negative eigenvalues to zero (projected Newton, Teran et al. 2005). A matrix that is already
// PSD is returned unchanged, bit for bit, so the projection is exact where nothing is to be done.
// With Psd_filter::Absolute, negative eigenvalues are replaced by their absolute values
// instead; with Psd_filter::None, H is returned as it is.
template <int N>
Eigen::Matrix<double, N, N> project_to_psd(const Eigen::Matrix<double, N, N>& H, Psd_filter filter = Psd_filter::Clamp)
{
  using Matrix = Eigen::Matrix<double, N, N>;
  if(filter == Psd_filter::None) return H;
  Eigen::SelfAdjointEigenSolver<Matrix> eig(H);
  if(eig.info() != Eigen::Success)
    return Matrix::Zero();
  auto lambda = eig.eigenvalues();
  if(lambda.minCoeff() >= 0.)
    return H;
  for(int i = 0; i < N; ++i)
    if(lambda[i] < 0.) lambda[i] = (filter == Psd_filter::Absolute) ? -lambda[i] : 0.;
  return eig.eigenvectors() * lambda.asDiagonal() * eig.eigenvectors().transpose();
}

} // namespace internal
} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INTERNAL_PSD_PROJECTION_H
