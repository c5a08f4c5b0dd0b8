// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_SEAMLESS_OBJECTIVE_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_SEAMLESS_OBJECTIVE_H

#include <CGAL/Shear_seamless_parameterization/Energies/Energy_element.h>
#include <CGAL/Shear_seamless_parameterization/Energies/Weighted_sum.h>
#include <CGAL/Shear_seamless_parameterization/Fixed_pattern_assembler.h>
#include <CGAL/Shear_seamless_parameterization/Line_search.h>
#include <CGAL/Shear_seamless_parameterization/Seamless_problem.h>
#include <CGAL/Shear_seamless_parameterization/internal/psd_projection.h>

#include <CGAL/tags.h>

#if defined(CGAL_LINKED_WITH_TBB)
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#endif

#include <limits>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Shear_seamless_parameterization {

namespace internal {

// whether E is a combination of energies (Weighted_sum-like: face and hinge terms) rather than
// a single model of SeamlessEnergy
template <class E, class = void>
struct is_energy_combination : std::false_type {};
template <class E>
struct is_energy_combination<E, std::void_t<decltype(E::has_face_terms)>> : std::true_type {};

template <class E, class Input, class Data, class = void>
struct has_projected_hessian : std::false_type {};
template <class E, class Input, class Data>
struct has_projected_hessian<E, Input, Data, std::void_t<decltype(std::declval<const E&>().projected_hessian(
                                                 std::declval<const Input&>(), std::declval<const Data&>()))>>
  : std::true_type {};

// One view of an energy for the objective: the face and hinge parts of a combination, or the
// one element kind of a single energy.
template <class E, bool = is_energy_combination<E>::value>
struct Energy_view
{
  static constexpr bool has_faces = E::has_face_terms;
  static constexpr bool has_hinges = E::has_hinge_terms;
  typedef typename E::Face_element_data Face_data_type;
  typedef typename E::Hinge_element_data Hinge_data_type;
  static constexpr bool own_face_projection = false;  // the sum is projected, not each term
  static constexpr bool own_hinge_projection = false;
  static Face_data_type face_data(const E& e, const Face_context& c) { return e.element_data(c); }
  static Hinge_data_type hinge_data(const E& e, const Hinge_context& c) { return e.element_data(c); }
  static double face(const E& e, const Eigen::Matrix2d& J, const Face_data_type& d, Eigen::Matrix<double, 4, 1>* g,
                     Eigen::Matrix<double, 4, 4>* H)
  { return e.evaluate_face(J, d, g, H); }
  static double hinge(const E& e, const Jacobian_pair& J, const Hinge_data_type& d, Eigen::Matrix<double, 8, 1>* g,
                      Eigen::Matrix<double, 8, 8>* H)
  { return e.evaluate_hinge(J, d, g, H); }
  static Eigen::Matrix<double, 4, 4> face_projection(const E&, const Eigen::Matrix2d&, const Face_data_type&)
  { return Eigen::Matrix<double, 4, 4>::Zero(); }
  static Eigen::Matrix<double, 8, 8> hinge_projection(const E&, const Jacobian_pair&, const Hinge_data_type&)
  { return Eigen::Matrix<double, 8, 8>::Zero(); }
};

template <class E>
struct Energy_view<E, false>
{
  static constexpr bool has_faces = E::kind == Element_kind::Face;
  static constexpr bool has_hinges = E::kind == Element_kind::Hinge;
  typedef std::conditional_t<has_faces, typename E::Element_data, No_element_data> Face_data_type;
  typedef std::conditional_t<has_hinges, typename E::Element_data, No_element_data> Hinge_data_type;
  static constexpr bool own_face_projection = has_faces && has_projected_hessian<E, Eigen::Matrix2d, Face_data_type>::value;
  static constexpr bool own_hinge_projection = has_hinges && has_projected_hessian<E, Jacobian_pair, Hinge_data_type>::value;
  static Face_data_type face_data(const E& e, const Face_context& c)
  {
    if constexpr(has_faces) return make_element_data(e, c);
    else return Face_data_type();
  }
  static Hinge_data_type hinge_data(const E& e, const Hinge_context& c)
  {
    if constexpr(has_hinges) return make_element_data(e, c);
    else return Hinge_data_type();
  }
  static double face(const E& e, const Eigen::Matrix2d& J, const Face_data_type& d, Eigen::Matrix<double, 4, 1>* g,
                     Eigen::Matrix<double, 4, 4>* H)
  {
    if constexpr(has_faces) return e.evaluate(J, d, g, H);
    else return 0.;
  }
  static double hinge(const E& e, const Jacobian_pair& J, const Hinge_data_type& d, Eigen::Matrix<double, 8, 1>* g,
                      Eigen::Matrix<double, 8, 8>* H)
  {
    if constexpr(has_hinges) return e.evaluate(J, d, g, H);
    else return 0.;
  }
  static Eigen::Matrix<double, 4, 4> face_projection(const E& e, const Eigen::Matrix2d& J, const Face_data_type& d)
  {
    if constexpr(own_face_projection) return e.projected_hessian(J, d);
    else return Eigen::Matrix<double, 4, 4>::Zero();
  }
  static Eigen::Matrix<double, 8, 8> hinge_projection(const E& e, const Jacobian_pair& J, const Hinge_data_type& d)
  {
    if constexpr(own_hinge_projection) return e.projected_hessian(J, d);
    else return Eigen::Matrix<double, 8, 8>::Zero();
  }
};

// f(i) for i in [0, n): in parallel chunks of `grain` with TBB for Parallel_tag (and
// Parallel_if_available_tag when TBB is linked), else in order
template <class ConcurrencyTag, class F>
void for_each_element(std::size_t n, std::size_t grain, const F& f)
{
#if defined(CGAL_LINKED_WITH_TBB)
  if constexpr(!std::is_same<ConcurrencyTag, CGAL::Sequential_tag>::value)
  {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain), [&](const tbb::blocked_range<std::size_t>& r) {
      for(std::size_t i = r.begin(); i != r.end(); ++i) f(i);
    });
    return;
  }
#else
  static_assert(!std::is_same<ConcurrencyTag, CGAL::Parallel_tag>::value,
                "CGAL::Parallel_tag needs TBB (CGAL_LINKED_WITH_TBB)");
#endif
  (void)grain;
  for(std::size_t i = 0; i < n; ++i) f(i);
}

} // namespace internal

/// \ingroup PkgShearSeamlessParameterizationOptimizer
/// The objective of eq. 13 for one energy over a `Seamless_problem`: a model of `NewtonProblem`.
/// `E(y) = sum_f w_f E_face(J_f(T y)) + sum_e w_e E_hinge(J_f1, J_f2)`, `w_f = A_f / A` times
/// an optional per-face factor (the initial layout's stiffening).
///
/// The energy makes its own per-element data once, at construction (`element_data()` of the
/// `SeamlessEnergy` concept: the built-in energies take the face's frame, the hinge's
/// connection). Per evaluation: per-element energies, J-space gradients and Hessians (the
/// energy's own `projected_hessian()` when it has one and the filter is
/// `Eigenvalue_filter::Clamp`, else the exact Hessian projected by eigen-decomposition), pulled
/// back to the elements' UVs (in parallel with `CGAL::Parallel_tag`, or
/// `CGAL::Parallel_if_available_tag` when TBB is linked), then assembled sequentially in
/// element order by a `Fixed_pattern_assembler`: the result is bit-identical whatever the
/// concurrency.
/// \tparam TriangleMesh the mesh type of the problem
/// \tparam Energy a model of `SeamlessEnergy` or a `Weighted_sum` of such models
/// \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
///         `CGAL::Parallel_if_available_tag` (the default)
/// \cgalModels `NewtonProblem`
template <class TriangleMesh, class Energy, class ConcurrencyTag = CGAL::Parallel_if_available_tag>
class Seamless_objective
{
  typedef internal::Energy_view<Energy> View;
  typedef Eigen::Matrix<double, 6, 1> Gradient6;
  typedef Eigen::Matrix<double, 6, 6> Hessian6;
  typedef Eigen::Matrix<double, 12, 1> Gradient12;
  typedef Eigen::Matrix<double, 12, 12> Hessian12;

public:
  /// the matrix type of the Hessian (lower triangle stored)
  typedef Eigen::SparseMatrix<double> Matrix;
  /// the vector type
  typedef Eigen::VectorXd Vector;
  /// the problem type
  typedef Seamless_problem<TriangleMesh> Problem;

  /// binds `energy` (copied) to `problem` (referenced: it must outlive the objective); the
  /// pattern includes the problem's hinges if it has any
  Seamless_objective(const Problem& problem, const Energy& energy)
    : m_problem(problem), m_energy(energy), m_assembler(problem), m_factor(problem.face_count(), 1.)
  {
    static_assert(View::has_faces || View::has_hinges, "the energy has no term");
    if constexpr(View::has_faces)
      for(std::size_t i = 0; i < problem.face_count(); ++i)
        m_face_data.push_back(View::face_data(m_energy, problem.face_context(i)));
    if constexpr(View::has_hinges)
    {
      CGAL_precondition(problem.hinge_count() > 0 || problem.face_count() <= 1);
      for(std::size_t k = 0; k < problem.hinge_count(); ++k)
        m_hinge_data.push_back(View::hinge_data(m_energy, problem.hinge_context(k)));
    }
  }

  /// replaces the energy (same type: e.g. a new epsilon of the untangling energy) and remakes
  /// the per-element data; the pattern (and a solver's analysis of it) stays valid
  void set_energy(const Energy& energy)
  {
    m_energy = energy;
    for(std::size_t i = 0; i < m_face_data.size(); ++i) m_face_data[i] = View::face_data(m_energy, m_problem.face_context(i));
    for(std::size_t k = 0; k < m_hinge_data.size(); ++k) m_hinge_data[k] = View::hinge_data(m_energy, m_problem.hinge_context(k));
  }

  /// returns the problem
  const Problem& problem() const { return m_problem; }
  /// returns the energy
  const Energy& energy_terms() const { return m_energy; }
  /// returns whether the energy is invariant to scaling the map (`y -> s y`: the map is linear
  /// in `y`, one wedge pinned at the origin), e.g. MIPS + shear: then `E` is constant along the
  /// ray through `y`, its exact Hessian is singular at the minimum, and `Newton_optimizer`
  /// keeps one unknown fixed to fix the scale
  bool scale_invariant() const { return internal::is_scale_invariant_energy(m_energy); }
  /// returns the number of unknowns
  std::size_t dimension() const { return m_problem.dimension(); }
  /// returns the fixed sparsity pattern of the Hessian (lower triangle)
  const Matrix& pattern() const { return m_assembler.pattern(); }

  /// sets the factor of face `i`'s weight (1 by default): the initial layout's stiffening
  /// pulls badly fitted faces towards their frames with it (Bommes et al. 2009)
  void set_face_weight_factor(std::size_t i, double s) { m_factor[i] = s; }
  /// returns the factor of face `i`'s weight
  double face_weight_factor(std::size_t i) const { return m_factor[i]; }
  /// sets every face weight factor to 1
  void reset_face_weight_factors() { std::fill(m_factor.begin(), m_factor.end(), 1.); }
  /// returns the weight of face `i` in the objective: `A_f / A` times its factor
  double face_weight(std::size_t i) const { return m_problem.weight(i) * m_factor[i]; }

  /// returns `E(y)`, `+infinity` if some element is infinite (e.g. a flipped face for a barrier energy)
  double energy(const Vector& y) const
  {
    const Vector xx = m_problem.x(y);
    double e = 0.;
    if constexpr(View::has_faces)
      for(std::size_t i = 0; i < m_problem.face_count(); ++i)
      {
        const double fe = View::face(m_energy, m_problem.jacobian(i, xx), m_face_data[i], nullptr, nullptr);
        if(!(fe < std::numeric_limits<double>::infinity())) return std::numeric_limits<double>::infinity();
        e += face_weight(i) * fe;
      }
    if constexpr(View::has_hinges)
      for(std::size_t k = 0; k < m_problem.hinge_count(); ++k)
      {
        const auto& hg = m_problem.hinge(k);
        Jacobian_pair p;
        p.J1 = m_problem.jacobian(hg.f1, xx);
        p.J2 = m_problem.jacobian(hg.f2, xx);
        const double he = View::hinge(m_energy, p, m_hinge_data[k], nullptr, nullptr);
        if(!(he < std::numeric_limits<double>::infinity())) return std::numeric_limits<double>::infinity();
        e += hg.weight * he;
      }
    return e;
  }

  /// computes `E(y)`, its gradient in `y` and the Hessian in `y` (lower triangle, fixed
  /// pattern) with the element Hessians' negative eigenvalues treated by `filter`, plus
  /// `regularization` times the mean diagonal on the diagonal; returns the energy,
  /// `+infinity` if an element is infinite (the gradient and Hessian are then not meaningful)
  double evaluate(const Vector& y, Vector& gradient, Matrix& hessian, Eigenvalue_filter filter = Eigenvalue_filter::Clamp,
                  double regularization = 1e-9)
  {
    return evaluate_impl(y, gradient, hessian, nullptr, filter, regularization);
  }

  /// same as `evaluate()`, and writes the exact Hessian (no filter, same regularization) into
  /// `exact_hessian`: one element evaluation for both, for `Hessian_projection::Preconditioned_exact`
  /// (an optional member of `NewtonProblem`)
  double evaluate_with_exact(const Vector& y, Vector& gradient, Matrix& hessian, Matrix& exact_hessian,
                             Eigenvalue_filter filter, double regularization = 1e-9)
  {
    return evaluate_impl(y, gradient, hessian, &exact_hessian, filter, regularization);
  }

private:
  double evaluate_impl(const Vector& y, Vector& gradient, Matrix& hessian, Matrix* exact_hessian, Eigenvalue_filter filter,
                       double regularization)
  {
    const bool with_exact = exact_hessian != nullptr && filter != Eigenvalue_filter::None;
    const Vector xx = m_problem.x(y);
    // Element evaluation (the costly part: J-space derivatives, 4x4 eigen-decomposition, chain
    // rule) is independent per element: it runs (maybe in parallel) into per-element buffers;
    // the sums and the scatter stay sequential in element order, so the result is bit-identical.
    const std::size_t nf = View::has_faces ? m_problem.face_count() : 0;
    m_face_value.resize(nf);
    m_face_gradient.resize(nf);
    m_face_hessian.resize(nf);
    m_face_exact.resize(with_exact ? nf : 0);
    if constexpr(View::has_faces)
    {
      auto element = [&](std::size_t i) {
        Eigen::Matrix<double, 4, 1> gJ;
        Eigen::Matrix<double, 4, 4> HJ;
        const Eigen::Matrix2d J = m_problem.jacobian(i, xx);
        const bool own = View::own_face_projection && filter == Eigenvalue_filter::Clamp;
        const double fe = View::face(m_energy, J, m_face_data[i], &gJ, own && !with_exact ? nullptr : &HJ);
        m_face_value[i] = fe;
        if(!(fe < std::numeric_limits<double>::infinity())) return;
        const double w = face_weight(i);
        const Triangle_jacobian& t = m_problem.triangle(i);
        m_face_gradient[i] = w * t.pull_back_gradient(gJ);
        m_face_hessian[i] = w * t.pull_back_hessian(own ? View::face_projection(m_energy, J, m_face_data[i])
                                                        : internal::project_to_psd<4>(HJ, filter));
        if(with_exact) m_face_exact[i] = w * t.pull_back_hessian(HJ);
      };
      internal::for_each_element<ConcurrencyTag>(nf, 1024, element);
    }
    const std::size_t nh = View::has_hinges ? m_problem.hinge_count() : 0;
    m_hinge_value.resize(nh);
    m_hinge_gradient.resize(nh);
    m_hinge_hessian.resize(nh);
    m_hinge_exact.resize(with_exact ? nh : 0);
    if constexpr(View::has_hinges)
    {
      auto hinge = [&](std::size_t k) {
        const auto& hg = m_problem.hinge(k);
        Eigen::Matrix<double, 8, 1> g8;
        Eigen::Matrix<double, 8, 8> H8;
        Jacobian_pair p;
        p.J1 = m_problem.jacobian(hg.f1, xx);
        p.J2 = m_problem.jacobian(hg.f2, xx);
        const bool own = View::own_hinge_projection && filter == Eigenvalue_filter::Clamp;
        const double he = View::hinge(m_energy, p, m_hinge_data[k], &g8, own && !with_exact ? nullptr : &H8);
        m_hinge_value[k] = he;
        if(!(he < std::numeric_limits<double>::infinity())) return;
        const Eigen::Matrix<double, 8, 8> P = own ? View::hinge_projection(m_energy, p, m_hinge_data[k])
                                                  : internal::project_to_psd<8>(H8, filter);
        Eigen::Matrix<double, 8, 12> D = Eigen::Matrix<double, 8, 12>::Zero();
        D.template block<4, 6>(0, 0) = m_problem.triangle(hg.f1).DJ();
        D.template block<4, 6>(4, 6) = m_problem.triangle(hg.f2).DJ();
        m_hinge_gradient[k] = hg.weight * D.transpose() * g8;
        m_hinge_hessian[k] = hg.weight * D.transpose() * P * D;
        if(with_exact) m_hinge_exact[k] = hg.weight * D.transpose() * H8 * D;
      };
      internal::for_each_element<ConcurrencyTag>(nh, 512, hinge);
    }
    // assembly, in element order
    m_assembler.begin(gradient);
    double e = 0.;
    for(std::size_t i = 0; i < nf; ++i)
    {
      if(!(m_face_value[i] < std::numeric_limits<double>::infinity())) return std::numeric_limits<double>::infinity();
      e += face_weight(i) * m_face_value[i];
      m_assembler.add_face(i, m_problem.wedges(i), m_face_gradient[i], m_face_hessian[i], gradient);
    }
    for(std::size_t k = 0; k < nh; ++k)
    {
      if(!(m_hinge_value[k] < std::numeric_limits<double>::infinity())) return std::numeric_limits<double>::infinity();
      e += m_problem.hinge(k).weight * m_hinge_value[k];
      m_assembler.add_hinge(k, m_problem.hinge_wedges(k), m_hinge_gradient[k], m_hinge_hessian[k], gradient);
    }
    m_assembler.finish(hessian, regularization);
    if(exact_hessian != nullptr)
    {
      if(!with_exact) *exact_hessian = hessian;  // the filter was None: the same matrix
      else
      {
        // the same gradient again (into a scratch vector) and the exact element Hessians
        m_assembler.begin(m_scratch_gradient);
        for(std::size_t i = 0; i < nf; ++i)
          m_assembler.add_face(i, m_problem.wedges(i), m_face_gradient[i], m_face_exact[i], m_scratch_gradient);
        for(std::size_t k = 0; k < nh; ++k)
          m_assembler.add_hinge(k, m_problem.hinge_wedges(k), m_hinge_gradient[k], m_hinge_exact[k], m_scratch_gradient);
        m_assembler.finish(*exact_hessian, regularization);
      }
    }
    return e;
  }

public:

  /// returns the largest step `t` in (0, `t_max`] along `p` from `y` before some face's
  /// `det J` reaches 0 (`max_injective_step()`)
  double max_step(const Vector& y, const Vector& p, double t_max = std::numeric_limits<double>::infinity()) const
  {
    return max_injective_step(m_problem, m_problem.x(y), m_problem.x(p), t_max);
  }
  /// returns the norm of the change of the UVs that the change `p` of the unknowns makes (`|T p|`)
  double change_norm(const Vector& p) const { return m_problem.x(p).norm(); }

private:
  const Problem& m_problem;
  Energy m_energy;
  Fixed_pattern_assembler<Seamless_space<TriangleMesh>> m_assembler;
  std::vector<double> m_factor;
  std::vector<typename View::Face_data_type> m_face_data;
  std::vector<typename View::Hinge_data_type> m_hinge_data;
  std::vector<double> m_face_value, m_hinge_value;
  std::vector<Gradient6, Eigen::aligned_allocator<Gradient6>> m_face_gradient;
  std::vector<Hessian6, Eigen::aligned_allocator<Hessian6>> m_face_hessian;
  std::vector<Gradient12, Eigen::aligned_allocator<Gradient12>> m_hinge_gradient;
  std::vector<Hessian12, Eigen::aligned_allocator<Hessian12>> m_hinge_hessian;
  // the exact element Hessians, pulled back (evaluate_with_exact() only)
  std::vector<Hessian6, Eigen::aligned_allocator<Hessian6>> m_face_exact;
  std::vector<Hessian12, Eigen::aligned_allocator<Hessian12>> m_hinge_exact;
  Vector m_scratch_gradient;
};

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_SEAMLESS_OBJECTIVE_H
