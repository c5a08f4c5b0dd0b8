// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_ENERGIES_CHECK_DERIVATIVES_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_ENERGIES_CHECK_DERIVATIVES_H

#include <CGAL/Shear_seamless_parameterization/Energies/Energy_element.h>
#include <CGAL/Shear_seamless_parameterization/Jacobian_invariants.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>

namespace CGAL {
namespace Shear_seamless_parameterization {

/// \ingroup PkgShearSeamlessParameterizationEnergies
/// What `check_derivatives()` found: the largest differences between an energy's analytic
/// derivatives and central finite differences, relative to the derivatives' size.
struct Derivative_check
{
  double value = 0.;             ///< the energy at the point
  double gradient_error = 0.;    ///< `max_i |g_i - FD_i| / (1 + |g|_inf)`
  double hessian_error = 0.;     ///< `max_ij |H_ij - FD_ij| / (1 + |H|_inf)` (finite differences of the gradient)
  double symmetry_error = 0.;    ///< `max_ij |H_ij - H_ji| / (1 + |H|_inf)`
  bool finite = true;            ///< whether the value and every derivative are finite at and around the point

  /// whether both errors are below `tolerance` (and everything finite)
  bool passed(double tolerance = 1e-5) const
  {
    return finite && gradient_error <= tolerance && hessian_error <= tolerance && symmetry_error <= tolerance;
  }
};

namespace internal {

template <int N>
struct Energy_input;
template <>
struct Energy_input<4>
{
  typedef Eigen::Matrix2d type;
  static type from(const Eigen::Matrix<double, 4, 1>& v) { return unvec(v); }
  static Eigen::Matrix<double, 4, 1> to(const type& J) { return vec(J); }
};
template <>
struct Energy_input<8>
{
  typedef Jacobian_pair type;
  static type from(const Eigen::Matrix<double, 8, 1>& v)
  {
    type p;
    p.J1 = unvec(v.template head<4>());
    p.J2 = unvec(v.template tail<4>());
    return p;
  }
  static Eigen::Matrix<double, 8, 1> to(const type& p)
  {
    Eigen::Matrix<double, 8, 1> v;
    v << vec(p.J1), vec(p.J2);
    return v;
  }
};

} // namespace internal

/// \ingroup PkgShearSeamlessParameterizationEnergies
/// checks the analytic gradient and Hessian of an energy (a model of `SeamlessEnergy`) at one
/// point against central finite differences of its value and of its gradient, with step
/// `h` times `(1 + |x|_inf)`: the test every new energy should pass at a few random points
/// (the package's energies pass it with errors around 1e-8).
/// \tparam Energy a model of `SeamlessEnergy` (face or hinge)
/// \param energy the energy
/// \param x the point: a Jacobian (`Eigen::Matrix2d`) for a face energy, a `Jacobian_pair` for a hinge energy
/// \param data the element data (e.g. `Face_data` with a frame)
/// \param h the relative step
template <class Energy>
Derivative_check check_derivatives(const Energy& energy, const typename Energy::Input& x,
                                   const typename Energy::Element_data& data = typename Energy::Element_data(),
                                   double h = 1e-6)
{
  constexpr int N = (Energy::kind == Element_kind::Face) ? 4 : 8;
  typedef internal::Energy_input<N> In;
  typedef Eigen::Matrix<double, N, 1> Vector;
  typedef Eigen::Matrix<double, N, N> Matrix;
  Derivative_check c;
  const Vector v = In::to(x);
  Vector g;
  Matrix H;
  c.value = energy.evaluate(x, data, &g, &H);
  c.finite = std::isfinite(c.value) && g.allFinite() && H.allFinite();
  if(!c.finite) return c;
  const double step = h * (1. + v.cwiseAbs().maxCoeff());
  const double g_scale = 1. + g.cwiseAbs().maxCoeff(), H_scale = 1. + H.cwiseAbs().maxCoeff();
  for(int i = 0; i < N; ++i)
  {
    Vector a = v, b = v;
    a[i] += step;
    b[i] -= step;
    Vector ga, gb;
    const double ea = energy.evaluate(In::from(a), data, &ga, nullptr);
    const double eb = energy.evaluate(In::from(b), data, &gb, nullptr);
    if(!std::isfinite(ea) || !std::isfinite(eb) || !ga.allFinite() || !gb.allFinite())
    {
      c.finite = false;
      return c;
    }
    c.gradient_error = (std::max)(c.gradient_error, std::abs((ea - eb) / (2. * step) - g[i]) / g_scale);
    const Vector column = (ga - gb) / (2. * step);
    for(int j = 0; j < N; ++j)
    {
      c.hessian_error = (std::max)(c.hessian_error, std::abs(column[j] - H(j, i)) / H_scale);
      c.symmetry_error = (std::max)(c.symmetry_error, std::abs(H(i, j) - H(j, i)) / H_scale);
    }
  }
  return c;
}

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_ENERGIES_CHECK_DERIVATIVES_H
