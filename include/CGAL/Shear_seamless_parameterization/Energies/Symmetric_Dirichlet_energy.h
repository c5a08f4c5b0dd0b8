// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_ENERGIES_SYMMETRIC_DIRICHLET_ENERGY_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_ENERGIES_SYMMETRIC_DIRICHLET_ENERGY_H

#include <CGAL/Shear_seamless_parameterization/Energies/Energy_element.h>

namespace CGAL {
namespace Shear_seamless_parameterization {

/// \ingroup PkgShearSeamlessParameterizationEnergies
/// The isometric symmetric Dirichlet energy (paper, eq. 3):
/// \f$ E_{iso}(J) = \sigma_1^2 + \sigma_1^{-2} + \sigma_2^2 + \sigma_2^{-2}
///   = \|J\|_F^2 (1 + \det(J)^{-2}) \f$.
///
/// Its minimum, 4, is reached by rotations. It is not scale invariant (it fixes the scale of
/// the map) but optimal-scale invariant (paper, Sec. 6). It is \f$+\infty\f$ where
/// \f$\det J \le 0\f$, which makes it a barrier against inverted faces.
///
/// \cgalModels `SeamlessEnergy`
class Symmetric_Dirichlet_energy
  : public internal::Face_energy_base<Symmetric_Dirichlet_energy>
{
public:
  /// the element the energy is defined on
  static constexpr Element_kind kind = Element_kind::Face;
  /// whether `E(sJ) = E(J)` for every `s > 0`
  static constexpr bool is_scale_invariant = false;

  /// returns `E(J)` and writes its gradient and Hessian with respect to `vec(J)` where the
  /// pointers are not null. Returns \f$+\infty\f$ (and zero derivatives) if `det J <= 0`.
  double evaluate(const Eigen::Matrix2d& J, const Face_data&,
                  Gradient* gradient, Hessian* hessian) const
  {
    const internal::Vector4 v = internal::vec(J);
    const internal::Invariant<4> q[2] = {internal::invariant_frobenius(v), internal::invariant_det(v)};
    const double a = q[0].value, d = q[1].value;
    if(!(d > 0.)) return infinite(gradient, hessian);
    const double d2 = d * d, d3 = d2 * d;
    const Eigen::Vector2d dphi(1. + 1. / d2, -2. * a / d3);
    Eigen::Matrix2d hphi;
    hphi << 0., -2. / d3, -2. / d3, 6. * a / (d2 * d2);
    internal::compose<4, 2>(q, dphi, hphi, gradient, hessian);
    return a * (1. + 1. / d2);
  }
};

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_ENERGIES_SYMMETRIC_DIRICHLET_ENERGY_H
