// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_ENERGIES_SHEAR_ENERGY_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_ENERGIES_SHEAR_ENERGY_H

#include <CGAL/Shear_seamless_parameterization/Energies/Energy_element.h>

namespace CGAL {
namespace Shear_seamless_parameterization {

/// \ingroup PkgShearSeamlessParameterizationEnergies
/// The shear energy of the paper (eq. 8):
/// \f$ E_{shear}(J) = \phi(m) = m_{12}^2 / (m_{11} m_{22}) \f$, where
/// \f$ M = J J^T \f$. It is the squared cosine of the angle between the columns of
/// \f$J^{-1}\f$ (the UV axes pulled back to the surface), so it vanishes exactly when the
/// checkerboard's cells are rectangles. It equals \f$ 1 - \f$ (scaled Jacobian)\f$^2\f$ (eq. 11).
///
/// It is scale invariant, invariant to rotations on the right (`J R`), and not invariant to
/// rotations on the left (`R J`), which is the point: it measures shear with respect to the
/// UV axes. It does not divide by `det J`: it is finite for inverted faces and \f$+\infty\f$
/// only where a row of `J` vanishes (`m11 m22 = 0`), where the angle is undefined.
///
/// \cgalModels `SeamlessEnergy`
class Shear_energy : public internal::Face_energy_base<Shear_energy>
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
    const internal::Invariant<4> q[3] = {internal::invariant_m11(v), internal::invariant_m12(v),
                                         internal::invariant_m22(v)};
    Eigen::Vector3d dphi;
    Eigen::Matrix3d hphi;
    const double phi = phi_derivatives(q[0].value, q[1].value, q[2].value, dphi, hphi);
    if(!(phi < std::numeric_limits<double>::infinity())) return infinite(gradient, hessian);
    internal::compose<4, 3>(q, dphi, hphi, gradient, hessian);
    return phi;
  }

  /// returns \f$\phi(m) = m_{12}^2/(m_{11} m_{22})\f$ and writes its gradient `D phi(m)` and
  /// Hessian `H phi(m)` with respect to `m = (m11, m12, m22)`: the paper's Appendix B.
  static double phi_derivatives(double m11, double m12, double m22,
                                Eigen::Vector3d& dphi, Eigen::Matrix3d& hphi)
  {
    const double p = m11 * m22;
    if(!(p > 0.))
    {
      dphi.setZero();
      hphi.setZero();
      return std::numeric_limits<double>::infinity();
    }
    const double c2 = m12 * m12;
    dphi << -c2 / (m11 * p), 2. * m12 / p, -c2 / (m22 * p);
    hphi << 2. * c2 / (m11 * m11 * p), -2. * m12 / (m11 * p), c2 / (p * p),
            -2. * m12 / (m11 * p), 2. / p, -2. * m12 / (m22 * p),
            c2 / (p * p), -2. * m12 / (m22 * p), 2. * c2 / (m22 * m22 * p);
    return c2 / p;
  }
};

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_ENERGIES_SHEAR_ENERGY_H
