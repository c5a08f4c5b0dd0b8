// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_ENERGIES_FRAME_ALIGNMENT_ENERGY_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_ENERGIES_FRAME_ALIGNMENT_ENERGY_H

#include <CGAL/Shear_seamless_parameterization/Energies/Energy_element.h>

namespace CGAL {
namespace Shear_seamless_parameterization {

/// \ingroup PkgShearSeamlessParameterizationEnergies
/// The symmetric frame-alignment energy (paper, eq. 6), which is also the measure \f$\xi\f$:
/// \f$ E_{frame}(J) = \frac12 (\|J - A\|_F^2 + \|J^{-1} - A^{-1}\|_F^2) \f$, with the target
/// frame `A` of the face taken from `Face_data::frame`.
///
/// Zero exactly when `J = A`. It is \f$+\infty\f$ where \f$\det J \le 0\f$.
/// It is written with the invariants \f$\|J\|^2\f$, \f$\det J\f$, \f$\langle J, A\rangle\f$ and
/// \f$\langle \mathrm{adj} J, A^{-1}\rangle\f$, since \f$J^{-1} = \mathrm{adj} J / \det J\f$.
///
/// \cgalModels `SeamlessEnergy`
class Frame_alignment_energy : public internal::Face_energy_base<Frame_alignment_energy>
{
public:
  /// the element the energy is defined on
  static constexpr Element_kind kind = Element_kind::Face;
  /// whether `E(sJ) = E(J)` for every `s > 0`
  static constexpr bool is_scale_invariant = false;

  /// returns `E(J)` and writes its gradient and Hessian with respect to `vec(J)` where the
  /// pointers are not null. Returns \f$+\infty\f$ (and zero derivatives) if `det J <= 0`
  /// or if the frame is singular.
  double evaluate(const Eigen::Matrix2d& J, const Face_data& data,
                  Gradient* gradient, Hessian* hessian) const
  {
    const Eigen::Matrix2d& A = data.frame;
    const double det_A = A.determinant();
    if(det_A == 0.) return infinite(gradient, hessian);
    const Eigen::Matrix2d A_inv = A.inverse();
    const internal::Vector4 v = internal::vec(J);
    const internal::Invariant<4> q[4] = {internal::invariant_frobenius(v), internal::invariant_det(v),
                                         internal::invariant_dot(v, A),
                                         internal::invariant_adjugate_dot(v, A_inv)};
    const double a = q[0].value, d = q[1].value, p = q[2].value, r = q[3].value;
    if(!(d > 0.)) return infinite(gradient, hessian);
    const double d2 = d * d, d3 = d2 * d;
    // phi(a, d, p, r) = 1/2 (a - 2p + |A|^2 + a/d^2 - 2r/d + |A^-1|^2)
    const double phi = 0.5 * (a - 2. * p + A.squaredNorm() + a / d2 - 2. * r / d + A_inv.squaredNorm());
    Eigen::Vector4d dphi(0.5 * (1. + 1. / d2), -a / d3 + r / d2, -1., -1. / d);
    Eigen::Matrix4d hphi = Eigen::Matrix4d::Zero();
    hphi(0, 1) = hphi(1, 0) = -1. / d3;
    hphi(1, 1) = 3. * a / (d2 * d2) - 2. * r / d3;
    hphi(1, 3) = hphi(3, 1) = 1. / d2;
    internal::compose<4, 4>(q, dphi, hphi, gradient, hessian);
    return phi;
  }
};

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_ENERGIES_FRAME_ALIGNMENT_ENERGY_H
