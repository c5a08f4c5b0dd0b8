// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INTERNAL_JACOBIAN_INVARIANTS_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INTERNAL_JACOBIAN_INVARIANTS_H

#include <Eigen/Dense>

namespace CGAL {
namespace Shear_seamless_parameterization {
namespace internal {

// Every energy of the paper is a function phi(q_1, ..., q_K) of a few invariants q_k of the
// Jacobian(s) that are linear or quadratic in vec(J): the entries m11, m12, m22 of M = J J^T,
// det J, ||J||_F^2, <J, A>, ... Their gradients are linear in vec(J) and their Hessians constant,
// so the exact chain rule is
//   grad E = sum_k phi_k grad q_k,
//   Hess E = sum_{k,l} phi_kl grad q_k grad q_l^T + sum_k phi_k Hess q_k.
// An energy only supplies phi's partial derivatives (the paper's D phi(m), H phi(m)).
//
// vec(J) is the column stack (J00, J10, J01, J11), as in the paper.

template <int N>
struct Invariant
{
  double value = 0.;
  Eigen::Matrix<double, N, 1> gradient = Eigen::Matrix<double, N, 1>::Zero();
  Eigen::Matrix<double, N, N> hessian = Eigen::Matrix<double, N, N>::Zero();  // constant
};

using Vector4 = Eigen::Matrix<double, 4, 1>;

inline Vector4 vec(const Eigen::Matrix2d& J) { return Vector4(J(0, 0), J(1, 0), J(0, 1), J(1, 1)); }

inline Eigen::Matrix2d unvec(const Vector4& v)
{
  Eigen::Matrix2d J;
  J << v[0], v[2], v[1], v[3];
  return J;
}

// m11 = J00^2 + J01^2 (squared norm of the first row of J)
inline Invariant<4> invariant_m11(const Vector4& v)
{
  Invariant<4> q;
  q.value = v[0] * v[0] + v[2] * v[2];
  q.gradient << 2. * v[0], 0., 2. * v[2], 0.;
  q.hessian(0, 0) = q.hessian(2, 2) = 2.;
  return q;
}

// m22 = J10^2 + J11^2 (squared norm of the second row of J)
inline Invariant<4> invariant_m22(const Vector4& v)
{
  Invariant<4> q;
  q.value = v[1] * v[1] + v[3] * v[3];
  q.gradient << 0., 2. * v[1], 0., 2. * v[3];
  q.hessian(1, 1) = q.hessian(3, 3) = 2.;
  return q;
}

// m12 = J00 J10 + J01 J11 (dot product of the rows of J)
inline Invariant<4> invariant_m12(const Vector4& v)
{
  Invariant<4> q;
  q.value = v[0] * v[1] + v[2] * v[3];
  q.gradient << v[1], v[0], v[3], v[2];
  q.hessian(0, 1) = q.hessian(1, 0) = 1.;
  q.hessian(2, 3) = q.hessian(3, 2) = 1.;
  return q;
}

// ||J||_F^2
inline Invariant<4> invariant_frobenius(const Vector4& v)
{
  Invariant<4> q;
  q.value = v.squaredNorm();
  q.gradient = 2. * v;
  q.hessian = 2. * Eigen::Matrix4d::Identity();
  return q;
}

// det J = J00 J11 - J01 J10
inline Invariant<4> invariant_det(const Vector4& v)
{
  Invariant<4> q;
  q.value = v[0] * v[3] - v[2] * v[1];
  q.gradient << v[3], -v[2], -v[1], v[0];
  q.hessian(0, 3) = q.hessian(3, 0) = 1.;
  q.hessian(1, 2) = q.hessian(2, 1) = -1.;
  return q;
}

// <J, B> (Frobenius product with a constant matrix B)
inline Invariant<4> invariant_dot(const Vector4& v, const Eigen::Matrix2d& B)
{
  Invariant<4> q;
  q.gradient = vec(B);
  q.value = q.gradient.dot(v);
  return q;
}

// <adj J, B>, adj J = [J11 -J01; -J10 J00] (so that J^-1 = adj J / det J)
inline Invariant<4> invariant_adjugate_dot(const Vector4& v, const Eigen::Matrix2d& B)
{
  Invariant<4> q;
  const Vector4 b = vec(B);
  q.gradient << b[3], -b[1], -b[2], b[0];
  q.value = q.gradient.dot(v);
  return q;
}

// Embeds a 4-variable invariant of the Jacobian block starting at `offset` into N variables.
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
// the K invariants; gradient and Hessian are written when the pointers are not null.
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

} // namespace internal
} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INTERNAL_JACOBIAN_INVARIANTS_H
