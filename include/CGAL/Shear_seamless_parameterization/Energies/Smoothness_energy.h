// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_ENERGIES_SMOOTHNESS_ENERGY_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_ENERGIES_SMOOTHNESS_ENERGY_H

#include <CGAL/Shear_seamless_parameterization/Energies/Energy_element.h>

namespace CGAL {
namespace Shear_seamless_parameterization {

/// \ingroup PkgShearSeamlessParameterizationEnergies
/// The scale-invariant second-order smoothness energy of the paper (eq. 12, Appendix C), on the
/// hinge of two faces sharing an interior edge:
/// \f$ \psi(J_1, J_2) = \eta / \det J_1 + \eta / \det J_2 \f$ with
/// \f$ \eta = \|J_1 - R_m^T J_2 R_\kappa^T\|_F^2 \f$, the second Jacobian brought into the first
/// face's frame by the connection \f$R_\kappa\f$ and the matching \f$R_m\f$ (`Hinge_data`).
///
/// Variables: `(vec(J1), vec(J2))`, 8 of them, each Jacobian in its own face's basis.
/// Zero exactly when the transported Jacobians agree. Scale invariant; \f$+\infty\f$ where
/// either determinant is \f$\le 0\f$. The mesh energy of a face sums \f$\psi\f$ over its
/// neighbours (eq. 12), so a hinge enters eq. 13 with the weight \f$A_1 + A_2\f$.
///
/// \cgalModels `SeamlessEnergy`
class Smoothness_energy
  : public internal::Energy_base<Smoothness_energy, 8, Jacobian_pair, Hinge_data>
{
public:
  /// the element the energy is defined on
  static constexpr Element_kind kind = Element_kind::Hinge;
  /// whether `E(sJ) = E(J)` for every `s > 0`
  static constexpr bool is_scale_invariant = true;

  /// returns the 4x4 matrix `T` with `vec(R_m^T J2 R_kappa^T) = T vec(J2)`
  static Eigen::Matrix4d transport(const Hinge_data& h)
  {
    // vec(A B C) = (C^T kron A) vec(B) with A = R_m^T, C = R_kappa^T
    const Eigen::Matrix2d Rm_t = h.R_m.transpose();
    Eigen::Matrix4d T;
    for(int i = 0; i < 2; ++i)
      for(int j = 0; j < 2; ++j)
        T.block<2, 2>(2 * i, 2 * j) = h.R_kappa(i, j) * Rm_t;
    return T;
  }

  /// returns \f$\psi\f$ and writes its gradient and Hessian with respect to
  /// `(vec(J1), vec(J2))` where the pointers are not null.
  double evaluate(const Jacobian_pair& x, const Hinge_data& h,
                  Gradient* gradient, Hessian* hessian) const
  {
    const internal::Vector4 v1 = internal::vec(x.J1), v2 = internal::vec(x.J2);
    const Eigen::Matrix4d T = transport(h);
    const internal::Vector4 alpha = v1 - T * v2;
    internal::Invariant<8> q[3];
    // eta = ||v1 - T v2||^2
    q[0].value = alpha.squaredNorm();
    q[0].gradient << 2. * alpha, -2. * T.transpose() * alpha;
    q[0].hessian.block<4, 4>(0, 0) = 2. * Eigen::Matrix4d::Identity();
    q[0].hessian.block<4, 4>(0, 4) = -2. * T;
    q[0].hessian.block<4, 4>(4, 0) = -2. * T.transpose();
    q[0].hessian.block<4, 4>(4, 4) = 2. * T.transpose() * T;
    q[1] = internal::embed<8>(internal::invariant_det(v1), 0);
    q[2] = internal::embed<8>(internal::invariant_det(v2), 4);
    const double eta = q[0].value, d1 = q[1].value, d2 = q[2].value;
    if(!(d1 > 0.) || !(d2 > 0.)) return infinite(gradient, hessian);
    const Eigen::Vector3d dphi(1. / d1 + 1. / d2, -eta / (d1 * d1), -eta / (d2 * d2));
    Eigen::Matrix3d hphi;
    hphi << 0., -1. / (d1 * d1), -1. / (d2 * d2),
            -1. / (d1 * d1), 2. * eta / (d1 * d1 * d1), 0.,
            -1. / (d2 * d2), 0., 2. * eta / (d2 * d2 * d2);
    internal::compose<8, 3>(q, dphi, hphi, gradient, hessian);
    return eta / d1 + eta / d2;
  }
};

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_ENERGIES_SMOOTHNESS_ENERGY_H
