// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_ENERGIES_WEIGHTED_SUM_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_ENERGIES_WEIGHTED_SUM_H

#include <CGAL/Shear_seamless_parameterization/Energies/Energy_element.h>

#include <array>
#include <limits>
#include <tuple>
#include <type_traits>
#include <utility>

namespace CGAL {
namespace Shear_seamless_parameterization {

namespace internal {

// the slot of a term in a sum's per-element data: the term's data on its own element kind,
// nothing on the other
struct No_element_data {};
template <Element_kind K, class E>
using element_data_of = std::conditional_t<E::kind == K, typename E::Element_data, No_element_data>;

template <class E, class Context, class = void>
struct has_element_data_maker : std::false_type {};
template <class E, class Context>
struct has_element_data_maker<E, Context, std::void_t<decltype(std::declval<const E&>().element_data(std::declval<const Context&>()))>>
  : std::true_type {};

// the data an energy makes for an element: its `element_data(context)` if it has one (the
// optional member of SeamlessEnergy), a default-constructed `Element_data` otherwise
template <class E, class Context>
typename E::Element_data make_element_data(const E& e, const Context& c)
{
  if constexpr(has_element_data_maker<E, Context>::value)
    return e.element_data(c);
  else
  {
    (void)e;
    (void)c;
    return typename E::Element_data();
  }
}

} // namespace internal

/// \ingroup PkgShearSeamlessParameterizationEnergies
/// A weighted combination of energy policies, e.g. `10 * shear + iso` as
/// `Weighted_sum<Shear_energy, Symmetric_Dirichlet_energy>({10., 1.})`.
///
/// The terms are a compile-time list, the weights run-time values, so the optimizer is one
/// template instantiation per combination. Face terms are summed per face and hinge terms per
/// hinge; the sum (not each term) is projected to PSD, which keeps the projected Hessian as
/// close to the exact one as the projection allows. A term of weight 0 is not evaluated.
///
/// \tparam Energies models of `SeamlessEnergy`
/// \cgalModels `SeamlessEnergy` (for each element kind it has terms of)
template <class... Energies>
class Weighted_sum
{
public:
  /// number of terms
  static constexpr std::size_t size = sizeof...(Energies);
  /// whether some term is a face energy
  static constexpr bool has_face_terms = ((Energies::kind == Element_kind::Face) || ...);
  /// whether some term is a hinge energy
  static constexpr bool has_hinge_terms = ((Energies::kind == Element_kind::Hinge) || ...);

  /// gradient of the face terms with respect to `vec(J)`
  using Face_gradient = Eigen::Matrix<double, 4, 1>;
  /// Hessian of the face terms
  using Face_hessian = Eigen::Matrix<double, 4, 4>;
  /// gradient of the hinge terms with respect to `(vec(J1), vec(J2))`
  using Hinge_gradient = Eigen::Matrix<double, 8, 1>;
  /// Hessian of the hinge terms
  using Hinge_hessian = Eigen::Matrix<double, 8, 8>;
  /// the per-face data of the face terms (each term's `Element_data`, in term order; an empty
  /// slot for hinge terms), made by `element_data(const Face_context&)`
  using Face_element_data = std::tuple<internal::element_data_of<Element_kind::Face, Energies>...>;
  /// the per-hinge data of the hinge terms, made by `element_data(const Hinge_context&)`
  using Hinge_element_data = std::tuple<internal::element_data_of<Element_kind::Hinge, Energies>...>;

  /// creates the sum with the given weights (one per term) and default-constructed energies
  explicit Weighted_sum(const std::array<double, size>& weights)
    : m_weights(weights)
  {}

  /// creates the sum with the given weights (one per term) and energy objects
  Weighted_sum(const std::array<double, size>& weights, Energies... energies)
    : m_weights(weights), m_energies(std::move(energies)...)
  {}

  /// creates the sum with all weights equal to 1
  Weighted_sum() { m_weights.fill(1.); }

  /// returns the weights
  const std::array<double, size>& weights() const { return m_weights; }
  /// returns whether the sum is invariant to a scaling of the map (`J -> s J`): whether every
  /// term of nonzero weight is (its constant `is_scale_invariant`; a term without one is taken
  /// as not invariant); the optimizer then fixes the scale
  bool scale_invariant() const { return scale_invariant(std::make_index_sequence<size>()); }
  /// sets the weight of term `i`
  void set_weight(std::size_t i, double w) { m_weights[i] = w; }
  /// returns term `I`
  template <std::size_t I>
  const auto& term() const { return std::get<I>(m_energies); }

  /// returns the face terms' data for a face: each face term's `element_data(context)` (or
  /// its default `Element_data` if it has no such member)
  Face_element_data element_data(const Face_context& context) const
  {
    return make_data<Element_kind::Face, Face_element_data>(context, std::index_sequence_for<Energies...>());
  }
  /// returns the hinge terms' data for a hinge
  Hinge_element_data element_data(const Hinge_context& context) const
  {
    return make_data<Element_kind::Hinge, Hinge_element_data>(context, std::index_sequence_for<Energies...>());
  }

  /// returns the weighted sum of the face terms at `J`, adding their weighted gradients and
  /// (exact) Hessians into the outputs where the pointers are not null (they are set, not accumulated).
  double evaluate_face(const Eigen::Matrix2d& J, const Face_element_data& data,
                       Face_gradient* gradient, Face_hessian* hessian) const
  {
    return evaluate_kind<Element_kind::Face>(J, data, gradient, hessian,
                                             std::index_sequence_for<Energies...>());
  }

  /// same for the hinge terms
  double evaluate_hinge(const Jacobian_pair& x, const Hinge_element_data& data,
                        Hinge_gradient* gradient, Hinge_hessian* hessian) const
  {
    return evaluate_kind<Element_kind::Hinge>(x, data, gradient, hessian,
                                              std::index_sequence_for<Energies...>());
  }

  /// `evaluate_face()` with the data of the built-in energies (the face's frame) for every
  /// term whose data is a `Face_data` (the others get their default data)
  template <class D = Face_element_data, class = std::enable_if_t<!std::is_same<D, Face_data>::value>>
  double evaluate_face(const Eigen::Matrix2d& J, const Face_data& data, Face_gradient* gradient, Face_hessian* hessian) const
  {
    Face_context c;
    c.frame = data.frame;
    return evaluate_face(J, element_data(c), gradient, hessian);
  }
  /// `evaluate_hinge()` with the data of the built-in energies for every term whose data is a `Hinge_data`
  template <class D = Hinge_element_data, class = std::enable_if_t<!std::is_same<D, Hinge_data>::value>>
  double evaluate_hinge(const Jacobian_pair& x, const Hinge_data& data, Hinge_gradient* gradient, Hinge_hessian* hessian) const
  {
    Hinge_context c;
    c.geometry = data;
    return evaluate_hinge(x, element_data(c), gradient, hessian);
  }

  /// returns the PSD projection of the face terms' Hessian at `J`
  Face_hessian projected_face_hessian(const Eigen::Matrix2d& J, const Face_data& data) const
  {
    Face_gradient g;
    Face_hessian H;
    evaluate_face(J, data, &g, &H);
    return internal::project_to_psd<4>(H);
  }

  /// returns the PSD projection of the hinge terms' Hessian
  Hinge_hessian projected_hinge_hessian(const Jacobian_pair& x, const Hinge_data& data) const
  {
    Hinge_gradient g;
    Hinge_hessian H;
    evaluate_hinge(x, data, &g, &H);
    return internal::project_to_psd<8>(H);
  }

private:
  template <Element_kind K, class Data, class Context, std::size_t... I>
  Data make_data(const Context& c, std::index_sequence<I...>) const
  {
    return Data(make_slot<K, I>(c)...);
  }
  template <Element_kind K, std::size_t I, class Context>
  auto make_slot(const Context& c) const
  {
    using E = std::tuple_element_t<I, std::tuple<Energies...>>;
    if constexpr(E::kind == K)
      return internal::make_element_data(std::get<I>(m_energies), c);
    else
      return internal::No_element_data();
  }

  template <Element_kind K, class Input, class Data, class G, class H, std::size_t... I>
  double evaluate_kind(const Input& x, const Data& data, G* gradient, H* hessian,
                       std::index_sequence<I...>) const
  {
    if(gradient != nullptr) gradient->setZero();
    if(hessian != nullptr) hessian->setZero();
    double value = 0.;
    (add_term<K, I>(x, data, gradient, hessian, value), ...);
    return value;
  }

  template <Element_kind K, std::size_t I, class Input, class Data, class G, class H>
  void add_term(const Input& x, const Data& data, G* gradient, H* hessian, double& value) const
  {
    using E = std::tuple_element_t<I, std::tuple<Energies...>>;
    if constexpr(E::kind == K)
    {
      const double w = m_weights[I];
      if(w == 0.) return;
      G g;
      H h;
      const double e = std::get<I>(m_energies).evaluate(x, std::get<I>(data), gradient ? &g : nullptr,
                                                        hessian ? &h : nullptr);
      if(!(e < std::numeric_limits<double>::infinity()))
      {
        value = std::numeric_limits<double>::infinity();
        return;
      }
      value += w * e;
      if(gradient != nullptr) *gradient += w * g;
      if(hessian != nullptr) *hessian += w * h;
    }
  }

  template <std::size_t... I>
  bool scale_invariant(std::index_sequence<I...>) const
  {
    return ((m_weights[I] == 0. || internal::is_scale_invariant_energy(std::get<I>(m_energies))) && ...);
  }

  std::array<double, size> m_weights;
  std::tuple<Energies...> m_energies;
};

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_ENERGIES_WEIGHTED_SUM_H
