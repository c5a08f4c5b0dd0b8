// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_SUBSPACE_PROBLEM_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_SUBSPACE_PROBLEM_H

// A NewtonProblem restricted to a linear subspace y = N z of its unknowns: how constraints
// that are not seam constraints (feature curves on iso-lines, real-valued and so outside the
// complex elimination of Seamless_space) enter the optimizer without a penalty.

#include <CGAL/Shear_seamless_parameterization/Linear_subspace.h>
#include <CGAL/Shear_seamless_parameterization/Newton_optimizer.h>

#include <Eigen/Sparse>

#include <algorithm>
#include <cstddef>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Shear_seamless_parameterization {

namespace internal {

// lower triangle of A (square), compressed
inline Eigen::SparseMatrix<double> lower_part(const Eigen::SparseMatrix<double>& A)
{
  Eigen::SparseMatrix<double> L = A.triangularView<Eigen::Lower>();
  L.makeCompressed();
  return L;
}

} // namespace internal

/// \ingroup PkgShearSeamlessParameterizationOptimizer
/// A model of `NewtonProblem`: `Problem` (a `NewtonProblem`, e.g. a `Seamless_objective`) on the
/// subspace `y = N z` of a `Linear_subspace`. Gradient `N^T g`, Hessian `N^T H N` (PSD where `H`
/// is), the step bound and the change norm of `N p`. The Hessian's pattern is fixed (that of
/// `N^T P N` for the problem's pattern `P`), so the solver's analysis is done once.
template <class Problem>
class Subspace_problem
{
public:
  /// `Eigen::SparseMatrix<double>`
  typedef Eigen::SparseMatrix<double> Matrix;
  /// `Eigen::VectorXd`
  typedef Eigen::VectorXd Vector;

  /// wraps `problem` (kept by reference) on `subspace` (kept by reference)
  Subspace_problem(Problem& problem, const Linear_subspace& subspace)
    : m_problem(problem), m_subspace(subspace), m_Nt(subspace.N.transpose())
  {
    Matrix ones = problem.pattern();
    for(Eigen::Index k = 0; k < ones.nonZeros(); ++k) ones.valuePtr()[k] = 1.;
    m_pattern = reduce(ones);
    build_plan(problem.pattern());
  }

  /// returns `dim(z)`
  std::size_t dimension() const { return m_subspace.dimension(); }
  /// returns the Hessian's pattern (lower triangle)
  const Matrix& pattern() const { return m_pattern; }
  /// returns the energy at `N z`
  double energy(const Vector& z) const { return m_problem.energy(m_subspace.y(z)); }
  /// returns the energy at `N z`, its gradient and Hessian in `z`
  double evaluate(const Vector& z, Vector& gradient, Matrix& hessian, Eigenvalue_filter filter, double regularization)
  {
    const double e = m_problem.evaluate(m_subspace.y(z), m_g, m_H, filter, regularization);
    gradient = m_Nt * m_g;
    hessian = reduce(m_H);
    return e;
  }
  /// same, with the exact Hessian (when `Problem` has `evaluate_with_exact()`; else it
  /// evaluates twice)
  double evaluate_with_exact(const Vector& z, Vector& gradient, Matrix& hessian, Matrix& exact_hessian,
                             Eigenvalue_filter filter, double regularization)
  {
    const Vector y = m_subspace.y(z);
    double e = 0.;
    if constexpr(internal::has_evaluate_with_exact<std::decay_t<Problem>>::value)
      e = m_problem.evaluate_with_exact(y, m_g, m_H, m_H_exact, filter, regularization);
    else
    {
      Vector g_exact;
      m_problem.evaluate(y, g_exact, m_H_exact, Eigenvalue_filter::None, regularization);
      e = m_problem.evaluate(y, m_g, m_H, filter, regularization);
    }
    gradient = m_Nt * m_g;
    hessian = reduce(m_H);
    exact_hessian = reduce(m_H_exact);
    return e;
  }
  /// returns the largest valid step along `p` (in `z`) from `z`
  double max_step(const Vector& z, const Vector& p, double t_max) const
  {
    return m_problem.max_step(m_subspace.y(z), m_subspace.direction(p), t_max);
  }
  /// returns the norm of the change `N p`
  double change_norm(const Vector& p) const { return m_problem.change_norm(m_subspace.direction(p)); }
  /// returns whether the problem is scale invariant (on a linear subspace, when the problem is;
  /// never on an affine one: scaling `z` does not scale `y`)
  bool scale_invariant() const
  {
    if(m_subspace.is_affine()) return false;
    if constexpr(internal::has_scale_invariance<std::decay_t<Problem>>::value)
      return m_problem.scale_invariant();
    else
      return false;
  }

private:
  // The plan of N^T H N for H in the problem's fixed pattern: each entry (i, j) of H's lower
  // triangle adds H_ij N_ia N_jb to entry (a, b) of the result and, off the diagonal, the same
  // to (b, a): the lower triangle gets it once, twice on its diagonal. Precomputed once, a
  // reduction is then one pass over the plan instead of a general sparse product per
  // evaluation (fandisk, 698 iso-line edges: 87 -> 74 ms per Newton iteration).
  struct Plan_entry { Eigen::Index from, to; double c; };
  void build_plan(const Matrix& H_pattern)
  {
    m_plan.clear();
    m_plan_nonzeros = H_pattern.nonZeros();
    const Eigen::SparseMatrix<double, Eigen::RowMajor> N(m_subspace.N);
    // a plan much larger than H (long rows of N: many crossing iso-lines through cones) costs
    // more to build than the general products it saves: keep those
    {
      double size = 0.;
      for(Eigen::Index col = 0; col < H_pattern.outerSize(); ++col)
        for(Eigen::Index k = H_pattern.outerIndexPtr()[col]; k < H_pattern.outerIndexPtr()[col + 1]; ++k)
          size += double(N.outerIndexPtr()[H_pattern.innerIndexPtr()[k] + 1] - N.outerIndexPtr()[H_pattern.innerIndexPtr()[k]]) *
                  double(N.outerIndexPtr()[col + 1] - N.outerIndexPtr()[col]);
      if(size > 4. * double(H_pattern.nonZeros()) + 1e5) return;
    }
    auto position = [&](int a, int b, Eigen::Index& at) {  // of (max, min) in m_pattern
      const int r = (std::max)(a, b), c = (std::min)(a, b);
      const int* begin = m_pattern.innerIndexPtr() + m_pattern.outerIndexPtr()[c];
      const int* end = m_pattern.innerIndexPtr() + m_pattern.outerIndexPtr()[c + 1];
      const int* pos = std::lower_bound(begin, end, r);
      if(pos == end || *pos != r) return false;
      at = Eigen::Index(pos - m_pattern.innerIndexPtr());
      return true;
    };
    for(Eigen::Index col = 0; col < H_pattern.outerSize(); ++col)
      for(Eigen::Index k = H_pattern.outerIndexPtr()[col]; k < H_pattern.outerIndexPtr()[col + 1]; ++k)
      {
        const Eigen::Index i = H_pattern.innerIndexPtr()[k], j = col;  // lower: i >= j
        if(i < j) continue;
        for(Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator ia(N, i); ia; ++ia)
          for(Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator jb(N, j); jb; ++jb)
          {
            // H_ij N_ia N_jb at (a, b), and for i != j the transposed entry H_ji = H_ij at (b, a)
            Eigen::Index at = 0;
            const double c = ia.value() * jb.value();
            const int a = int(ia.col()), b = int(jb.col());
            // a diagonal entry of H gives R_ab = R_ba: the lower one once (visited as (a, b) and (b, a))
            if(i == j && a < b) continue;
            if(i != j && a == b) { if(position(a, b, at)) m_plan.push_back({k, at, 2. * c}); continue; }
            if(position(a, b, at)) m_plan.push_back({k, at, c});
          }
      }
  }

  // lower triangle of N^T H N, H given by its lower triangle, written into m_pattern's pattern
  Matrix reduce(const Matrix& H_lower) const
  {
    if(!m_plan.empty() && H_lower.nonZeros() == m_plan_nonzeros && H_lower.isCompressed())
    {
      Matrix out = m_pattern;
      double* v = out.valuePtr();
      for(Eigen::Index k = 0; k < out.nonZeros(); ++k) v[k] = 0.;
      const double* h = H_lower.valuePtr();
      for(const Plan_entry& e : m_plan) v[e.to] += e.c * h[e.from];
      return out;
    }
    const Matrix H = H_lower.template selfadjointView<Eigen::Lower>();
    Matrix R = internal::lower_part(Matrix(m_Nt * H * m_subspace.N));
    if(m_pattern.nonZeros() == 0) return R;  // building the pattern
    // the product's structure can lose entries that cancel: scatter into the fixed pattern
    Matrix out = m_pattern;
    for(Eigen::Index k = 0; k < out.nonZeros(); ++k) out.valuePtr()[k] = 0.;
    for(Eigen::Index c = 0; c < R.outerSize(); ++c)
    {
      const int* begin = out.innerIndexPtr() + out.outerIndexPtr()[c];
      const int* end = out.innerIndexPtr() + out.outerIndexPtr()[c + 1];
      for(Matrix::InnerIterator it(R, c); it; ++it)
      {
        const int* pos = std::lower_bound(begin, end, int(it.row()));
        if(pos != end && *pos == int(it.row())) out.valuePtr()[pos - out.innerIndexPtr()] = it.value();
      }
    }
    return out;
  }

  Problem& m_problem;
  const Linear_subspace& m_subspace;
  Matrix m_Nt;
  Matrix m_pattern;
  std::vector<Plan_entry> m_plan;
  Eigen::Index m_plan_nonzeros = 0;
  Vector m_g;
  Matrix m_H, m_H_exact;
};

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_SUBSPACE_PROBLEM_H
