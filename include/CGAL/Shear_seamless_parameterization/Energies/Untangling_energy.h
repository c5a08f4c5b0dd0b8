// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_ENERGIES_UNTANGLING_ENERGY_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_ENERGIES_UNTANGLING_ENERGY_H

#include <CGAL/Shear_seamless_parameterization/Energies/Energy_element.h>

#include <cmath>

namespace CGAL {
namespace Shear_seamless_parameterization {

/// \ingroup PkgShearSeamlessParameterizationEnergies
/// The barrier-free untangling energy of Garanzha, Kaporin, Kudryavtseva, Protais, Ray and
/// Sokolov 2021 ("Foldover-free maps in 50 lines of code"):
/// \f$ F_\varepsilon(J) = (1 - \lambda) \frac{\|J\|_F^2}{\chi(\det J, \varepsilon)}
///   + \lambda \frac{\det^2 J + 1}{\chi(\det J, \varepsilon)} \f$, with the regularized
/// determinant \f$\chi(D, \varepsilon) = (D + \sqrt{\varepsilon^2 + D^2})/2 > 0\f$.
///
/// It is finite and smooth for every `J`, inverted ones included; as \f$\varepsilon \to 0\f$
/// its minimizers have \f$\det J > 0\f$ everywhere. `Initial_layout` decreases
/// \f$\varepsilon\f$ as the map improves.
///
/// \cgalModels `SeamlessEnergy`
class Untangling_energy : public internal::Face_energy_base<Untangling_energy>
{
public:
  /// the element the energy is defined on
  static constexpr Element_kind kind = Element_kind::Face;
  /// whether `E(sJ) = E(J)` for every `s > 0`
  static constexpr bool is_scale_invariant = false;

  /// creates it with regularization `epsilon > 0` and area weight `lambda` in [0, 1]
  explicit Untangling_energy(double epsilon = 1., double lambda = 0.5)
    : m_epsilon(epsilon), m_lambda(lambda) {}

  /// returns \f$\varepsilon\f$
  double epsilon() const { return m_epsilon; }
  /// sets \f$\varepsilon\f$
  void set_epsilon(double e) { m_epsilon = e; }

  /// returns \f$\chi(D, \varepsilon)\f$, computed without cancellation for \f$D < 0\f$
  static double chi(double D, double epsilon)
  {
    const double s = std::sqrt(epsilon * epsilon + D * D);
    return D >= 0. ? 0.5 * (D + s) : 0.5 * epsilon * epsilon / (s - D);
  }

  /// returns `F(J)` and writes its gradient and Hessian with respect to `vec(J)` where the
  /// pointers are not null.
  double evaluate(const Eigen::Matrix2d& J, const Face_data&, Gradient* gradient, Hessian* hessian) const
  {
    const internal::Vector4 v = internal::vec(J);
    const internal::Invariant<4> q[2] = {internal::invariant_frobenius(v), internal::invariant_det(v)};
    const double a = q[0].value, d = q[1].value, e = m_epsilon, l = m_lambda;
    const double s = std::sqrt(e * e + d * d);
    const double c = chi(d, e);
    const double c1 = c / s;                       // chi'
    const double c2 = 0.5 * e * e / (s * s * s);   // chi''
    const double N = (1. - l) * a + l * (d * d + 1.);  // numerator
    const double Na = 1. - l, Nd = 2. * l * d, Ndd = 2. * l;
    const double value = N / c;
    // phi(a, d) = N(a, d) / chi(d)
    const Eigen::Vector2d dphi(Na / c, Nd / c - N * c1 / (c * c));
    Eigen::Matrix2d hphi;
    hphi(0, 0) = 0.;
    hphi(0, 1) = hphi(1, 0) = -Na * c1 / (c * c);
    hphi(1, 1) = Ndd / c - 2. * Nd * c1 / (c * c) - N * c2 / (c * c) + 2. * N * c1 * c1 / (c * c * c);
    internal::compose<4, 2>(q, dphi, hphi, gradient, hessian);
    return value;
  }

private:
  double m_epsilon;
  double m_lambda;
};

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_ENERGIES_UNTANGLING_ENERGY_H
