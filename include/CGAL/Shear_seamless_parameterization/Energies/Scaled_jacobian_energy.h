// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_ENERGIES_SCALED_JACOBIAN_ENERGY_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_ENERGIES_SCALED_JACOBIAN_ENERGY_H

#include <CGAL/Shear_seamless_parameterization/Energies/Energy_element.h>

#include <cmath>

namespace CGAL {
namespace Shear_seamless_parameterization {

/// \ingroup PkgShearSeamlessParameterizationEnergies
/// An energy on the scaled Jacobian (paper, eq. 10), for comparisons with the shear energy:
/// \f$ E_{jac}(J) = (1 - s)^2 \f$ with the scaled Jacobian of the pulled-back UV axes
/// \f$ s = |J^{-1}| / (\|\hat j_1\| \|\hat j_2\|) = \sin\zeta = \det J / \sqrt{m_{11} m_{22}} \f$.
///
/// It is scale invariant. `s` is signed, so the energy is finite (and large, up to 4) on
/// inverted faces; it is \f$+\infty\f$ only where a row of `J` vanishes.
///
/// \cgalModels `SeamlessEnergy`
class Scaled_jacobian_energy : public internal::Face_energy_base<Scaled_jacobian_energy>
{
public:
  /// the element the energy is defined on
  static constexpr Element_kind kind = Element_kind::Face;
  /// whether `E(sJ) = E(J)` for every `s > 0`
  static constexpr bool is_scale_invariant = true;

  /// returns `E(J)` and writes its gradient and Hessian with respect to `vec(J)` where the
  /// pointers are not null.
  double evaluate(const Eigen::Matrix2d& J, const Face_data&,
                  Gradient* gradient, Hessian* hessian) const
  {
    const internal::Vector4 v = internal::vec(J);
    const internal::Invariant<4> q[3] = {internal::invariant_m11(v), internal::invariant_m22(v),
                                         internal::invariant_det(v)};
    const double m11 = q[0].value, m22 = q[1].value, d = q[2].value;
    const double p = m11 * m22;
    if(!(p > 0.)) return infinite(gradient, hessian);
    const double rp = 1. / std::sqrt(p);
    const double s = d * rp;
    // partial derivatives of s with respect to (m11, m22, d)
    const Eigen::Vector3d ds(-s / (2. * m11), -s / (2. * m22), rp);
    Eigen::Matrix3d hs;
    hs << 3. * s / (4. * m11 * m11), s / (4. * p), -rp / (2. * m11),
          s / (4. * p), 3. * s / (4. * m22 * m22), -rp / (2. * m22),
          -rp / (2. * m11), -rp / (2. * m22), 0.;
    const double r = 1. - s;
    const Eigen::Vector3d dphi = -2. * r * ds;
    const Eigen::Matrix3d hphi = 2. * ds * ds.transpose() - 2. * r * hs;
    internal::compose<4, 3>(q, dphi, hphi, gradient, hessian);
    return r * r;
  }
};

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_ENERGIES_SCALED_JACOBIAN_ENERGY_H
