// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INTERNAL_PSD_PROJECTION_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INTERNAL_PSD_PROJECTION_H

#include <Eigen/Dense>

namespace CGAL {
namespace Shear_seamless_parameterization {
namespace internal {

// Projects a small symmetric matrix to the cone of positive semi-definite matrices by clamping
// its negative eigenvalues to zero (projected Newton, Teran et al. 2005). A matrix that is already
// PSD is returned unchanged, bit for bit, so the projection is exact where nothing is to be done.
template <int N>
Eigen::Matrix<double, N, N> project_to_psd(const Eigen::Matrix<double, N, N>& H)
{
  using Matrix = Eigen::Matrix<double, N, N>;
  Eigen::SelfAdjointEigenSolver<Matrix> eig(H);
  if(eig.info() != Eigen::Success)
    return Matrix::Zero();
  auto lambda = eig.eigenvalues();
  if(lambda.minCoeff() >= 0.)
    return H;
  for(int i = 0; i < N; ++i)
    if(lambda[i] < 0.) lambda[i] = 0.;
  return eig.eigenvectors() * lambda.asDiagonal() * eig.eigenvectors().transpose();
}

} // namespace internal
} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INTERNAL_PSD_PROJECTION_H
