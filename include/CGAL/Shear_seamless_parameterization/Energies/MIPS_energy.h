// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_ENERGIES_MIPS_ENERGY_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_ENERGIES_MIPS_ENERGY_H

#include <CGAL/Shear_seamless_parameterization/Energies/Energy_element.h>

namespace CGAL {
namespace Shear_seamless_parameterization {

/// \ingroup PkgShearSeamlessParameterizationEnergies
/// The conformal MIPS energy (paper, eq. 4):
/// \f$ E_{conf}(J) = \sigma_1/\sigma_2 + \sigma_2/\sigma_1 = \|J\|_F^2 / \det J \f$.
///
/// Its minimum, 2, is reached by similarities. It is scale invariant and \f$+\infty\f$ where
/// \f$\det J \le 0\f$.
///
/// \cgalModels `SeamlessEnergy`
class MIPS_energy : public internal::Face_energy_base<MIPS_energy>
{
public:
  /// the element the energy is defined on
  static constexpr Element_kind kind = Element_kind::Face;
  /// whether `E(sJ) = E(J)` for every `s > 0`
  static constexpr bool is_scale_invariant = true;

  /// returns `E(J)` and writes its gradient and Hessian with respect to `vec(J)` where the
  /// pointers are not null. Returns \f$+\infty\f$ (and zero derivatives) if `det J <= 0`.
  double evaluate(const Eigen::Matrix2d& J, const Face_data&,
                  Gradient* gradient, Hessian* hessian) const
  {
    const internal::Vector4 v = internal::vec(J);
    const internal::Invariant<4> q[2] = {internal::invariant_frobenius(v), internal::invariant_det(v)};
    const double a = q[0].value, d = q[1].value;
    if(!(d > 0.)) return infinite(gradient, hessian);
    const double d2 = d * d;
    const Eigen::Vector2d dphi(1. / d, -a / d2);
    Eigen::Matrix2d hphi;
    hphi << 0., -1. / d2, -1. / d2, 2. * a / (d2 * d);
    internal::compose<4, 2>(q, dphi, hphi, gradient, hessian);
    return a / d;
  }
};

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_ENERGIES_MIPS_ENERGY_H
