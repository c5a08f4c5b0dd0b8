// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_JACOBIAN_INVARIANTS_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_JACOBIAN_INVARIANTS_H

#include <Eigen/Dense>

namespace CGAL {
namespace Shear_seamless_parameterization {

/// \defgroup PkgShearSeamlessParameterizationInvariants Chain-rule kit for writing an energy
/// \ingroup PkgShearSeamlessParameterizationEnergies
/// Every energy of the paper is a function \f$\phi(q_1, \dots, q_K)\f$ of a few invariants
/// \f$q_k\f$ of the Jacobian(s) that are linear or quadratic in \f$\mathrm{vec}(J)\f$: the
/// entries m11, m12, m22 of \f$M = J J^T\f$, \f$\det J\f$, \f$\|J\|_F^2\f$,
/// \f$\langle J, A\rangle\f$, ... Their gradients are linear in \f$\mathrm{vec}(J)\f$ and
/// their Hessians constant, so the exact chain rule is
/// \f$\nabla E = \sum_k \phi_k \nabla q_k\f$,
/// \f$\nabla^2 E = \sum_{k,l} \phi_{kl} \nabla q_k \nabla q_l^T + \sum_k \phi_k \nabla^2 q_k\f$
/// (`compose()`). A new energy only supplies \f$\phi\f$'s partial derivatives (the paper's
/// D phi(m), H phi(m)). \f$\mathrm{vec}(J)\f$ is the column stack (J00, J10, J01, J11), as in
/// the paper.
/// @{

/// An invariant of `N` variables (4: one Jacobian, 8: the two of a hinge): its value, gradient
/// and (constant) Hessian.
template <int N>
struct Invariant
{
  double value = 0.;  ///< value
  Eigen::Matrix<double, N, 1> gradient = Eigen::Matrix<double, N, 1>::Zero();  ///< gradient
  Eigen::Matrix<double, N, N> hessian = Eigen::Matrix<double, N, N>::Zero();   ///< Hessian (constant)
};

/// the column stack of a 2x2 matrix
using Vector4 = Eigen::Matrix<double, 4, 1>;

/// returns the column stack `(J00, J10, J01, J11)`
inline Vector4 vec(const Eigen::Matrix2d& J) { return Vector4(J(0, 0), J(1, 0), J(0, 1), J(1, 1)); }

/// returns the matrix of a column stack
inline Eigen::Matrix2d unvec(const Vector4& v)
{
  Eigen::Matrix2d J;
  J << v[0], v[2], v[1], v[3];
  return J;
}

/// m11 = J00^2 + J01^2 (squared norm of the first row of J)
inline Invariant<4> invariant_m11(const Vector4& v)
{
  Invariant<4> q;
  q.value = v[0] * v[0] + v[2] * v[2];
  q.gradient << 2. * v[0], 0., 2. * v[2], 0.;
  q.hessian(0, 0) = q.hessian(2, 2) = 2.;
  return q;
}

/// m22 = J10^2 + J11^2 (squared norm of the second row of J)
inline Invariant<4> invariant_m22(const Vector4& v)
{
  Invariant<4> q;
  q.value = v[1] * v[1] + v[3] * v[3];
  q.gradient << 0., 2. * v[1], 0., 2. * v[3];
  q.hessian(1, 1) = q.hessian(3, 3) = 2.;
  return q;
}

/// m12 = J00 J10 + J01 J11 (dot product of the rows of J)
inline Invariant<4> invariant_m12(const Vector4& v)
{
  Invariant<4> q;
  q.value = v[0] * v[1] + v[2] * v[3];
  q.gradient << v[1], v[0], v[3], v[2];
  q.hessian(0, 1) = q.hessian(1, 0) = 1.;
  q.hessian(2, 3) = q.hessian(3, 2) = 1.;
  return q;
}

/// ||J||_F^2
inline Invariant<4> invariant_frobenius(const Vector4& v)
{
  Invariant<4> q;
  q.value = v.squaredNorm();
  q.gradient = 2. * v;
  q.hessian = 2. * Eigen::Matrix4d::Identity();
  return q;
}

/// det J = J00 J11 - J01 J10
inline Invariant<4> invariant_det(const Vector4& v)
{
  Invariant<4> q;
  q.value = v[0] * v[3] - v[2] * v[1];
  q.gradient << v[3], -v[2], -v[1], v[0];
  q.hessian(0, 3) = q.hessian(3, 0) = 1.;
  q.hessian(1, 2) = q.hessian(2, 1) = -1.;
  return q;
}

/// <J, B> (Frobenius product with a constant matrix B)
inline Invariant<4> invariant_dot(const Vector4& v, const Eigen::Matrix2d& B)
{
  Invariant<4> q;
  q.gradient = vec(B);
  q.value = q.gradient.dot(v);
  return q;
}

/// <adj J, B>, adj J = [J11 -J01; -J10 J00] (so that J^-1 = adj J / det J)
inline Invariant<4> invariant_adjugate_dot(const Vector4& v, const Eigen::Matrix2d& B)
{
  Invariant<4> q;
  const Vector4 b = vec(B);
  q.gradient << b[3], -b[1], -b[2], b[0];
  q.value = q.gradient.dot(v);
  return q;
}

/// Embeds a 4-variable invariant of the Jacobian block starting at `offset` into N variables.
template <int N>
Invariant<N> embed(const Invariant<4>& q, int offset)
{
  Invariant<N> r;
  r.value = q.value;
  r.gradient.template segment<4>(offset) = q.gradient;
  r.hessian.template block<4, 4>(offset, offset) = q.hessian;
  return r;
}

// Applies the chain rule above. `dphi` and `hphi` are phi's gradient and Hessian with respect to
/// the K invariants; gradient and Hessian are written when the pointers are not null.
template <int N, int K>
void compose(const Invariant<N> (&q)[K],
             const Eigen::Matrix<double, K, 1>& dphi,
             const Eigen::Matrix<double, K, K>& hphi,
             Eigen::Matrix<double, N, 1>* gradient,
             Eigen::Matrix<double, N, N>* hessian)
{
  Eigen::Matrix<double, N, K> G;
  for(int k = 0; k < K; ++k) G.col(k) = q[k].gradient;
  if(gradient != nullptr) *gradient = G * dphi;
  if(hessian != nullptr)
  {
    *hessian = G * hphi * G.transpose();
    for(int k = 0; k < K; ++k)
      if(dphi[k] != 0.) *hessian += dphi[k] * q[k].hessian;
  }
}

/// @}

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_JACOBIAN_INVARIANTS_H
