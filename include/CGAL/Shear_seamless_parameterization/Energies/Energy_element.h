// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_ENERGIES_ENERGY_ELEMENT_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_ENERGIES_ENERGY_ELEMENT_H

#include <CGAL/Shear_seamless_parameterization/internal/jacobian_invariants.h>
#include <CGAL/Shear_seamless_parameterization/internal/psd_projection.h>

#include <Eigen/Dense>

#include <limits>
#include <type_traits>
#include <utility>

namespace CGAL {
namespace Shear_seamless_parameterization {

/// \ingroup PkgShearSeamlessParameterizationEnergies
/// tells on which mesh element an energy is defined.
enum class Element_kind
{
  Face,  ///< a function of the Jacobian `J` of one face (4 variables: `vec(J)`)
  Hinge  ///< a function of the Jacobians of the two faces of an interior edge (8 variables)
};

/// \ingroup PkgShearSeamlessParameterizationEnergies
/// per-face data an energy may need besides the Jacobian.
struct Face_data
{
  /// the target frame `A` of the face (frame alignment, eq. 6), in the face's local basis;
  /// it must be invertible. The identity by default.
  Eigen::Matrix2d frame = Eigen::Matrix2d::Identity();
};

/// \ingroup PkgShearSeamlessParameterizationEnergies
/// per-hinge data of the smoothness energy (paper, Appendix C): the second face's Jacobian `J2`
/// is brought into the first face's frame as `R_m^T J2 R_kappa^T`.
struct Hinge_data
{
  /// the connection: rotates vectors of the first face's local basis into the second face's one
  Eigen::Matrix2d R_kappa = Eigen::Matrix2d::Identity();
  /// the matching: rotation by a multiple of 90 degrees in the UV plane (period jump)
  Eigen::Matrix2d R_m = Eigen::Matrix2d::Identity();
};

/// \ingroup PkgShearSeamlessParameterizationEnergies
/// returns the rotation by `quarter_turns` times 90 degrees, exactly (no trigonometry).
inline Eigen::Matrix2d quarter_turn_rotation(int quarter_turns)
{
  const int r = ((quarter_turns % 4) + 4) % 4;
  const double c[4] = {1., 0., -1., 0.};
  const double s[4] = {0., 1., 0., -1.};
  Eigen::Matrix2d R;
  R << c[r], -s[r], s[r], c[r];
  return R;
}

/// \ingroup PkgShearSeamlessParameterizationEnergies
/// What the problem knows of a face when an energy makes its per-face data
/// (`element_data(const Face_context&)`, an optional member of `SeamlessEnergy`).
struct Face_context
{
  std::size_t index = 0;  ///< the face's index (its position in `Seamless_space::faces_in_order()`)
  /// the target frame of the face (the combed cross field), in the face's local basis: a rotation
  Eigen::Matrix2d frame = Eigen::Matrix2d::Identity();
  double area = 0.;       ///< the face's area
  /// the face's rest shape: the 2x2 matrix `P` whose columns are the edges from its first
  /// corner in the local basis (`J = Q P^-1`, see `Triangle_jacobian`)
  Eigen::Matrix2d rest_edges = Eigen::Matrix2d::Identity();
};

/// \ingroup PkgShearSeamlessParameterizationEnergies
/// What the problem knows of a hinge (interior edge) when an energy makes its per-hinge data.
struct Hinge_context
{
  std::size_t index = 0;   ///< the hinge's index
  std::size_t face1 = 0;   ///< index of the first face (`face(halfedge(e))`)
  std::size_t face2 = 0;   ///< index of the second face
  /// the connection and the matching across the edge (paper, Appendix C)
  Hinge_data geometry;
};

namespace internal {

// whether E tells its scale invariance at run time (a combination: it depends on the weights)
// or as the constant `is_scale_invariant` (a single energy; an energy without it is not)
template <class E, class = void>
struct has_scale_invariant_function : std::false_type {};
template <class E>
struct has_scale_invariant_function<E, std::void_t<decltype(std::declval<const E&>().scale_invariant())>> : std::true_type {};
template <class E, class = void>
struct has_scale_invariant_constant : std::false_type {};
template <class E>
struct has_scale_invariant_constant<E, std::void_t<decltype(E::is_scale_invariant)>> : std::true_type {};

template <class E>
bool is_scale_invariant_energy(const E& e)
{
  if constexpr(has_scale_invariant_function<E>::value) return e.scale_invariant();
  else if constexpr(has_scale_invariant_constant<E>::value) return bool(E::is_scale_invariant);
  else { (void)e; return false; }
}


// Shared plumbing of the energy policies: value(), gradient(), hessian() and clamped_hessian()
// from evaluate(), and the data of the built-in energies (element_data()).
// Derived::evaluate(input, data, gradient*, hessian*) returns the value; it returns +infinity
// and leaves zero derivatives where the energy is not defined (never NaN).
template <class Derived, int N, class InputType, class Data>
class Energy_base
{
public:
  static constexpr int dimension = N;
  using Gradient = Eigen::Matrix<double, N, 1>;
  using Hessian = Eigen::Matrix<double, N, N>;
  using Element_data = Data;
  using Input = InputType;

  double value(const Input& x, const Data& data = Data()) const
  {
    return static_cast<const Derived&>(*this).evaluate(x, data, nullptr, nullptr);
  }

  Gradient gradient(const Input& x, const Data& data = Data()) const
  {
    Gradient g;
    static_cast<const Derived&>(*this).evaluate(x, data, &g, nullptr);
    return g;
  }

  Hessian hessian(const Input& x, const Data& data = Data()) const
  {
    Gradient g;
    Hessian H;
    static_cast<const Derived&>(*this).evaluate(x, data, &g, &H);
    return H;
  }

  // the exact Hessian with its negative eigenvalues clamped to 0 (a convenience, not the
  // concept's optional `projected_hessian()`, which the assembler would call instead)
  Hessian clamped_hessian(const Input& x, const Data& data = Data()) const
  {
    return project_to_psd<N>(hessian(x, data));
  }

  // the data of the built-in energies: the face's target frame, the hinge's connection
  Face_data element_data(const Face_context& c) const
  {
    Face_data d;
    d.frame = c.frame;
    return d;
  }
  Hinge_data element_data(const Hinge_context& c) const { return c.geometry; }

protected:
  static double infinite(Gradient* g, Hessian* H)
  {
    if(g != nullptr) g->setZero();
    if(H != nullptr) H->setZero();
    return std::numeric_limits<double>::infinity();
  }
};

template <class Derived>
using Face_energy_base = Energy_base<Derived, 4, Eigen::Matrix2d, Face_data>;

} // namespace internal

/// \ingroup PkgShearSeamlessParameterizationEnergies
/// the two Jacobians of a hinge (the faces of an interior edge), each in its own face's basis.
struct Jacobian_pair
{
  Eigen::Matrix2d J1 = Eigen::Matrix2d::Identity(); ///< Jacobian of the first face
  Eigen::Matrix2d J2 = Eigen::Matrix2d::Identity(); ///< Jacobian of the second face
};

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_ENERGIES_ENERGY_ELEMENT_H
