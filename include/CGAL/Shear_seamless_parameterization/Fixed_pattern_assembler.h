// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_FIXED_PATTERN_ASSEMBLER_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_FIXED_PATTERN_ASSEMBLER_H

#include <CGAL/Shear_seamless_parameterization/Seamless_space.h>

#include <Eigen/Sparse>

#include <algorithm>
#include <array>
#include <complex>
#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Shear_seamless_parameterization {

/// \ingroup PkgShearSeamlessParameterizationOptimizer
/// The fixed sparsity pattern of the Hessian in the unknowns `y` of a problem (lower triangle)
/// and, for every element (face, then hinge), where each of its Hessian entries lands in the
/// pattern's value array. It depends on the problem only (its wedges and the space's terms), not
/// on the energy: `Seamless_problem::assembly_pattern()` builds it once and every objective on
/// that problem (Poisson layout, untangling, Newton) shares it (horse.ply, 97k faces: 0.3 s per
/// build, six builds in a run before).
struct Assembly_pattern
{
  /// the matrix type (lower triangle stored)
  typedef Eigen::SparseMatrix<double> Matrix;
  Matrix pattern;                                 ///< the pattern, compressed, values 1
  std::vector<std::size_t> entry_offset;          ///< face `i`'s entries: `[entry_offset[i], entry_offset[i + 1])` of `entry_position`
  std::vector<std::size_t> hinge_entry_offset;    ///< hinge `k`'s first entry in `entry_position`
  std::vector<std::size_t> entry_position;        ///< position in the value array, in the order of `Fixed_pattern_assembler`'s visit
  std::vector<std::size_t> diagonal;              ///< position of each diagonal entry

  /// For the corners' wedges `w` (3 for a face, 6 for a hinge), visits the Hessian entries
  /// (y-row >= y-col) in a fixed order, calling `f(row, col, a, r, b, s, ca, cb)` with corner a,
  /// component r, corner b, component s, and the 2x2 blocks' complex coefficients.
  template <std::size_t N, class SeamlessSpace, class F>
  static void for_each_entry(const SeamlessSpace& space, const std::array<std::size_t, N>& w, F&& f)
  {
    for(int a = 0; a < int(N); ++a)
      for(const auto& ta : space.terms(w[a]))
        for(int b = 0; b < int(N); ++b)
          for(const auto& tb : space.terms(w[b]))
            for(int r = 0; r < 2; ++r)
              for(int s = 0; s < 2; ++s)
              {
                const std::size_t row = 2 * ta.first + std::size_t(r), col = 2 * tb.first + std::size_t(s);
                if(row >= col) f(row, col, a, r, b, s, ta.second, tb.second);
              }
  }

  /// builds it for `problem` (a `Seamless_problem`: its faces' and hinges' wedges)
  template <class Problem>
  static std::shared_ptr<const Assembly_pattern> build(const Problem& problem)
  {
    auto result = std::make_shared<Assembly_pattern>();
    Assembly_pattern& p = *result;
    const auto& space = problem.space();
    const Eigen::Index n = Eigen::Index(problem.dimension());
    const std::size_t nf = problem.face_count(), nh = problem.hinge_count();
    // count first: no reallocation of the (about 20 per face) entries
    std::size_t count = std::size_t(n);
    auto counter = [&](std::size_t, std::size_t, int, int, int, int, std::complex<double>, std::complex<double>) { ++count; };
    for(std::size_t i = 0; i < nf; ++i) for_each_entry<3>(space, problem.wedges(i), counter);
    for(std::size_t k = 0; k < nh; ++k) for_each_entry<6>(space, problem.hinge_wedges(k), counter);
    std::vector<Eigen::Triplet<double>> triplets;
    triplets.reserve(count);
    auto add = [&](std::size_t row, std::size_t col, int, int, int, int, std::complex<double>, std::complex<double>) {
      triplets.emplace_back(int(row), int(col), 1.);
    };
    for(std::size_t i = 0; i < nf; ++i) for_each_entry<3>(space, problem.wedges(i), add);
    for(std::size_t k = 0; k < nh; ++k) for_each_entry<6>(space, problem.hinge_wedges(k), add);
    for(Eigen::Index k = 0; k < n; ++k) triplets.emplace_back(int(k), int(k), 1.);
    p.pattern.resize(n, n);
    p.pattern.setFromTriplets(triplets.begin(), triplets.end());
    p.pattern.makeCompressed();
    for(Eigen::Index k = 0; k < p.pattern.nonZeros(); ++k) p.pattern.valuePtr()[k] = 1.;
    std::vector<Eigen::Triplet<double>>().swap(triplets);
    auto position = [&](std::size_t row, std::size_t col) {
      const int* begin = p.pattern.innerIndexPtr() + p.pattern.outerIndexPtr()[col];
      const int* end = p.pattern.innerIndexPtr() + p.pattern.outerIndexPtr()[col + 1];
      return std::size_t(std::lower_bound(begin, end, int(row)) - p.pattern.innerIndexPtr());
    };
    p.entry_offset.assign(nf + 1, 0);
    p.entry_position.reserve(count - std::size_t(n));
    auto record = [&](std::size_t row, std::size_t col, int, int, int, int, std::complex<double>, std::complex<double>) {
      p.entry_position.push_back(position(row, col));
    };
    for(std::size_t i = 0; i < nf; ++i)
    {
      for_each_entry<3>(space, problem.wedges(i), record);
      p.entry_offset[i + 1] = p.entry_position.size();
    }
    p.hinge_entry_offset.assign(nh, 0);
    for(std::size_t k = 0; k < nh; ++k)
    {
      p.hinge_entry_offset[k] = p.entry_position.size();
      for_each_entry<6>(space, problem.hinge_wedges(k), record);
    }
    p.diagonal.resize(std::size_t(n));
    for(Eigen::Index k = 0; k < n; ++k) p.diagonal[std::size_t(k)] = position(std::size_t(k), std::size_t(k));
    return result;
  }
};

namespace internal {
template <class T, class = void>
struct has_assembly_pattern : std::false_type {};
template <class T>
struct has_assembly_pattern<T, std::void_t<decltype(std::declval<const T&>().assembly_pattern())>> : std::true_type {};
} // namespace internal

/// \ingroup PkgShearSeamlessParameterizationOptimizer
/// Assembles gradients and Hessians in the unknowns `y` of a `Seamless_space` from element
/// gradients and Hessians in the UVs of the elements' wedges (3 for a face, 6 for a hinge),
/// into a sparsity pattern computed once (an `Assembly_pattern`): each wedge is a short
/// combination of free complex unknowns (`Seamless_space::terms()`), so every element Hessian
/// entry has a fixed position in the value array of the (lower-triangular) Hessian. Assembling
/// is then a scatter (no sorting, no allocation), in element order, so the result does not
/// depend on how (or in which order, or on how many threads) the elements were evaluated.
///
/// Usage: `begin()`, `add_face()` for every face in order (and `add_hinge()` for every hinge),
/// `finish()`. The assembler owns the value array: it is not shared between threads.
/// \tparam SeamlessSpace a `Seamless_space`
template <class SeamlessSpace>
class Fixed_pattern_assembler
{
public:
  /// the matrix type (lower triangle stored)
  typedef Eigen::SparseMatrix<double> Matrix;

  /// takes the pattern of `problem` (a `Seamless_problem`: the one it shares, see
  /// `Seamless_problem::assembly_pattern()`; another problem type: built here)
  template <class Problem>
  explicit Fixed_pattern_assembler(const Problem& problem) : m_space(&problem.space())
  {
    if constexpr(internal::has_assembly_pattern<Problem>::value) m_layout = problem.assembly_pattern();
    else m_layout = Assembly_pattern::build(problem);
    m_values.assign(std::size_t(m_layout->pattern.nonZeros()), 0.);
  }

  /// returns the fixed sparsity pattern of the Hessian (lower triangle), for the symbolic analysis
  const Matrix& pattern() const { return m_layout->pattern; }

  /// starts an assembly: the gradient (of the pattern's dimension) and the values set to zero
  void begin(Eigen::VectorXd& gradient)
  {
    gradient.setZero(m_layout->pattern.rows());
    std::fill(m_values.begin(), m_values.end(), 0.);
  }

  /// adds the gradient `gx` and Hessian `Hx` of face `i` (in the UVs of its 3 wedges `w`)
  void add_face(std::size_t i, const std::array<std::size_t, 3>& w, const Eigen::Matrix<double, 6, 1>& gx,
                const Eigen::Matrix<double, 6, 6>& Hx, Eigen::VectorXd& gradient)
  {
    scatter<3>(w, m_layout->entry_offset[i], gx, Hx, gradient);
  }

  /// adds the gradient and Hessian of hinge `k` (in the UVs of its 6 wedges)
  void add_hinge(std::size_t k, const std::array<std::size_t, 6>& w, const Eigen::Matrix<double, 12, 1>& gx,
                 const Eigen::Matrix<double, 12, 12>& Hx, Eigen::VectorXd& gradient)
  {
    scatter<6>(w, m_layout->hinge_entry_offset[k], gx, Hx, gradient);
  }

  /// ends the assembly: adds `regularization` times the mean diagonal to the diagonal (the
  /// global rotation, and the scale for scale-invariant energies, is a null direction of the
  /// energy) and writes the Hessian
  void finish(Matrix& hessian, double regularization)
  {
    const std::vector<std::size_t>& diagonal = m_layout->diagonal;
    double mean_diagonal = 0.;
    for(std::size_t k : diagonal) mean_diagonal += m_values[k];
    mean_diagonal /= double((std::max<std::size_t>)(diagonal.size(), 1));
    for(std::size_t k : diagonal) m_values[k] += regularization * mean_diagonal;
    hessian = m_layout->pattern;
    std::copy(m_values.begin(), m_values.end(), hessian.valuePtr());
  }

private:
  // entry of the real 2x2 block of complex coefficient c: [Re -Im; Im Re]
  static double block(std::complex<double> c, int r, int s)
  {
    if(r == s) return c.real();
    return (r == 0) ? -c.imag() : c.imag();
  }

  template <std::size_t N>
  void scatter(const std::array<std::size_t, N>& w, std::size_t offset, const Eigen::Matrix<double, 2 * N, 1>& gx,
               const Eigen::Matrix<double, 2 * N, 2 * N>& Hx, Eigen::VectorXd& gradient)
  {
    // gradient: g_y(2j + s) += sum_r B(c)(r, s) g_x(corner, r)
    for(int a = 0; a < int(N); ++a)
      for(const auto& t : m_space->terms(w[a]))
        for(int s = 0; s < 2; ++s)
          gradient[Eigen::Index(2 * t.first + std::size_t(s))] +=
              block(t.second, 0, s) * gx[2 * a] + block(t.second, 1, s) * gx[2 * a + 1];
    // Hessian: H_y(2j + r, 2k + s) += sum_{p,q} B(ca)(p, r) Hx(2a + p, 2b + q) B(cb)(q, s)
    std::size_t k = offset;
    const std::size_t* position = m_layout->entry_position.data();
    Assembly_pattern::for_each_entry<N>(*m_space, w, [&](std::size_t, std::size_t, int a, int r, int b, int s,
                                                         std::complex<double> ca, std::complex<double> cb) {
      double v = 0.;
      for(int p = 0; p < 2; ++p)
        for(int q = 0; q < 2; ++q) v += block(ca, p, r) * Hx(2 * a + p, 2 * b + q) * block(cb, q, s);
      m_values[position[k++]] += v;
    });
  }

  const SeamlessSpace* m_space;
  std::shared_ptr<const Assembly_pattern> m_layout;
  std::vector<double> m_values;
};

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_FIXED_PATTERN_ASSEMBLER_H
